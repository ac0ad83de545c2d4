//! the cost study: error against time for Nystrom and Chebyshev-Galerkin (figures/accuracy_vs_time.svg).
fn main() -> std::process::ExitCode {
    coated_contact::reproduction::run_figure(
        "accuracy_vs_time",
        coated_contact::reproduction::accuracy_study,
    )
}
