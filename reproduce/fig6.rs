//! regenerates the paper's Fig. 6 (tangential loading without slip) as SVG and CSV.
fn main() -> std::process::ExitCode {
    coated_contact::reproduction::run_figure("fig6", coated_contact::reproduction::figure6)
}
