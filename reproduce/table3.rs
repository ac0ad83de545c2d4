//! regenerates the paper's Table 3 (initial tangential compliance) and compares it with the
//! printed values.
fn main() -> std::process::ExitCode {
    coated_contact::reproduction::run_tangential_table()
}
