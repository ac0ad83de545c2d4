//! regenerates the paper's Table 4 (micro-slip bounds A and B) and compares it with the
//! printed values.
fn main() -> std::process::ExitCode {
    coated_contact::reproduction::run_slip_table("table4")
}
