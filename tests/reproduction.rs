//! the reproduced tables: no entry differs from the paper by more than one unit of its last
//! printed digit unless the reference file explains it, and every explained entry really is
//! outside (a stale explanation would hide a change); the committed CSV is a regression
//! reference.

use coated_contact::normal::solve_normal;
use coated_contact::reference::paper;
use coated_contact::report::Verdict;
use coated_contact::reproduction::{normal_table, slip_table, table_materials, tangential_table};
use coated_contact::Accuracy;

/// every entry matches or is a recorded discrepancy, and every recorded discrepancy of the
/// table is still one (a stale explanation would hide a change).
fn check_entries(name: &str, entries: &[coated_contact::report::Entry]) {
    let mut known = 0;
    for e in entries {
        assert_ne!(
            e.verdict,
            Verdict::Mismatch,
            "{name} {} {}: {}",
            e.row,
            e.column,
            e.computed
        );
        if matches!(e.verdict, Verdict::KnownDiscrepancy(_)) {
            known += 1;
        }
    }
    let recorded = paper()
        .known_discrepancies
        .iter()
        .filter(|d| d.table == name)
        .count();
    assert_eq!(
        known, recorded,
        "{name}: every recorded discrepancy must still be one"
    );
}

#[test]
fn tables_1_and_2_have_no_unexplained_mismatch() {
    for name in ["table1", "table2"] {
        check_entries(
            name,
            &normal_table(name, &Accuracy::default()).unwrap().entries,
        );
    }
}

#[test]
fn table3_has_no_unexplained_mismatch() {
    check_entries(
        "table3",
        &tangential_table(&Accuracy::default()).unwrap().entries,
    );
}

#[test]
fn tables_4_to_6_have_no_unexplained_mismatch() {
    for name in ["table4", "table5", "table6"] {
        check_entries(
            name,
            &slip_table(name, &Accuracy::default()).unwrap().entries,
        );
    }
}

#[test]
fn committed_table_csv_is_reproduced() {
    // figures/table1.csv and table2.csv were written by reproduce_table1/2; both those and these
    // solutions are within their 1e-8 default tolerance of the converged values (the estimate
    // is the measured error, tests/error_estimates.rs), so rows agree to 2e-8 relative
    let p = paper();
    for name in ["table1", "table2"] {
        let path =
            std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("figures/{name}.csv"));
        let text = std::fs::read_to_string(&path).expect("committed CSV");
        let m = table_materials(p.table(name).unwrap()).unwrap();
        for line in text.lines().skip(1).step_by(17) {
            let v: Vec<f64> = line.split(',').map(|x| x.trim().parse().unwrap()).collect();
            let s = solve_normal(m, v[0], &Accuracy::default()).unwrap();
            for (k, x) in [(1, s.c1), (2, s.c2), (3, s.c3)] {
                assert!(
                    (v[k] - x).abs() <= 2e-8 * x.abs(),
                    "{name} a/H {}: col {k} {} vs {x}",
                    v[0],
                    v[k]
                );
            }
        }
    }
}
