//! regenerates the paper's Fig. 2 (normal loading) as SVG and CSV and checks the paper's text.
fn main() -> std::process::ExitCode {
    coated_contact::reproduction::run_figure("fig2", coated_contact::reproduction::figure2)
}
