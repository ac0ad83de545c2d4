//! regenerates the paper's Fig. 8 (micro-slip, soft approximation) as SVG and CSV.
fn main() -> std::process::ExitCode {
    coated_contact::reproduction::run_figure("fig8", coated_contact::reproduction::figure8)
}
