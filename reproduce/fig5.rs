//! regenerates the paper's Fig. 5 (tangential loading without slip) as SVG and CSV.
fn main() -> std::process::ExitCode {
    coated_contact::reproduction::run_figure("fig5", coated_contact::reproduction::figure5)
}
