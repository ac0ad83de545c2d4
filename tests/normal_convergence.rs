//! every Table 1-2 entry is converged to 1e-8 relative: against a far-refined solve, and in
//! the beta rule (the estimates themselves are tested in `tests/error_estimates.rs`).

use coated_contact::normal::solve_normal;
use coated_contact::reference::paper;
use coated_contact::reproduction::table_materials;
use coated_contact::transform::BetaRule;
use coated_contact::Accuracy;
use coated_contact::CoatedHalfSpace;

/// each entry at the default target (1e-8) against a far-refined solve (tolerance 1e-12,
/// refined beta rule): the true error is below the target; and the beta rule alone (both
/// rules at tolerance 1e-12) moves no entry by more than 1e-11, so the rule is not what
/// limits the digits.
#[test]
fn table_entries_are_converged_in_nodes_and_in_the_beta_rule() {
    let p = paper();
    let mut worst_default = 0.0f64;
    let mut worst_rule = 0.0f64;
    let tight = |rule| Accuracy {
        beta_rule: rule,
        tolerance: 1e-12,
        ..Accuracy::default()
    };
    for name in ["table1", "table2"] {
        let t = p.table(name).unwrap();
        let m = table_materials(t).unwrap();
        for row in &t.rows {
            let lam = row.a_over_h.unwrap();
            let d = solve_normal(m, lam, &Accuracy::default()).unwrap();
            let a = solve_normal(m, lam, &tight(BetaRule::default())).unwrap();
            let b = solve_normal(m, lam, &tight(BetaRule::refined())).unwrap();
            for ((x, y), z) in [(a.c1, b.c1), (a.c2, b.c2), (a.c3, b.c3)]
                .into_iter()
                .zip([d.c1, d.c2, d.c3])
            {
                worst_rule = worst_rule.max((x - y).abs() / y.abs());
                worst_default = worst_default.max((z - y).abs() / y.abs());
            }
        }
    }
    println!(
        "max rel error at the default target {worst_default:.2e}; max rel diff between beta \
         rules {worst_rule:.2e}"
    );
    assert!(
        worst_default < 1e-8,
        "default-target error {worst_default:.2e}"
    );
    assert!(worst_rule < 1e-11, "beta rules differ by {worst_rule:.2e}");
}

#[test]
fn large_a_over_h_stays_finite_and_converged() {
    for m in [
        CoatedHalfSpace::rigid_substrate(0.3).unwrap(),
        CoatedHalfSpace::new(2.0, 0.3, 0.28).unwrap(),
    ] {
        let s = solve_normal(m, 20.0, &Accuracy::default()).unwrap();
        assert!(s.c1.is_finite() && s.c2 > 0.0 && s.c3 > 1.0 && s.error_estimate < 1e-8);
    }
}
