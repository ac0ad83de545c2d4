//! regenerates the paper's Table 1 (normal loading) and compares it with the printed values.
fn main() -> std::process::ExitCode {
    coated_contact::reproduction::run_normal_table("table1")
}
