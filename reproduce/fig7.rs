//! regenerates the paper's Fig. 7 (micro-slip, soft approximation) as SVG and CSV.
fn main() -> std::process::ExitCode {
    coated_contact::reproduction::run_figure("fig7", coated_contact::reproduction::figure7)
}
