//! fretting loops and the energy per cycle of the paper's three coated pairs (issue 14), SVG and CSV.
fn main() -> std::process::ExitCode {
    coated_contact::reproduction::run_figure(
        "fretting",
        coated_contact::reproduction::fretting_figures,
    )
}
