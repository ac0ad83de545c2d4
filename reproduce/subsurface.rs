//! the stresses inside the paper's three coated pairs (issue 12): maps, indicators and the design figure, SVG and CSV.
fn main() -> std::process::ExitCode {
    coated_contact::reproduction::run_figure(
        "subsurface",
        coated_contact::reproduction::subsurface_figures,
    )
}
