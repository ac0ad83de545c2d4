//! regenerates every table and figure and prints one summary line per item.
fn main() -> std::process::ExitCode {
    coated_contact::reproduction::run_all()
}
