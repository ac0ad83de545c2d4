//! the exact micro-slip of the paper's coated pairs beside the stiff (A) and soft (B)
//! approximations (issue 13), SVG and CSV; `--full` adds the long sweep of a/H and Gamma.
fn main() -> std::process::ExitCode {
    let full = coated_contact::reproduction::ReproduceArgs::get().full;
    coated_contact::reproduction::run_figure("exact_slip", |out| {
        coated_contact::reproduction::exact_slip_figures_with(out, full)
    })
}
