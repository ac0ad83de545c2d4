//! regenerates the paper's Fig. 4 (normal loading) as SVG and CSV and checks the paper's text.
fn main() -> std::process::ExitCode {
    coated_contact::reproduction::run_figure("fig4", coated_contact::reproduction::figure4)
}
