//! every Table 1-2 entry is converged to 1e-8 relative: N against 2N (the solver's estimate),
//! a second beta rule, and the estimate checked against the true error of a coarse solve.

use coated_contact::normal::{solve_normal, NormalOptions};
use coated_contact::reference::paper;
use coated_contact::reproduction::table_materials;
use coated_contact::transform::BetaRule;
use coated_contact::Materials;

#[test]
fn table_entries_are_converged_in_nodes_and_in_the_beta_rule() {
    let p = paper();
    let mut worst_est = 0.0f64;
    let mut worst_rule = 0.0f64;
    for name in ["table1", "table2"] {
        let t = p.table(name).unwrap();
        let m = table_materials(t).unwrap();
        for row in &t.rows {
            let lam = row.a_over_h.unwrap();
            let a = solve_normal(&m, lam, &NormalOptions::default()).unwrap();
            let refined = NormalOptions {
                beta_rule: BetaRule::refined(),
                tolerance: 1e-12,
                ..NormalOptions::default()
            };
            let b = solve_normal(&m, lam, &refined).unwrap();
            for (x, y) in [(a.c1, b.c1), (a.c2, b.c2), (a.c3, b.c3)] {
                worst_rule = worst_rule.max((x - y).abs() / y.abs());
            }
            worst_est = worst_est.max(a.error_estimate);
        }
    }
    println!(
        "max error estimate {worst_est:.2e}; max rel diff between beta rules {worst_rule:.2e}"
    );
    assert!(worst_est < 1e-8, "estimate {worst_est:.2e}");
    assert!(worst_rule < 1e-8, "beta rules differ by {worst_rule:.2e}");
}

#[test]
fn error_estimate_bounds_the_true_error_of_a_coarse_solve() {
    // a solve at tolerance 1e-5 against a far-refined reference (tolerance 1e-12, refined rule)
    for (m, lam) in [
        (Materials::rigid_substrate(0.3).unwrap(), 5.0),
        (Materials::new(2.0, 0.3, 0.28).unwrap(), 20.0),
        (Materials::new(0.33, 0.33, 0.28).unwrap(), 0.2),
    ] {
        let coarse = NormalOptions {
            tolerance: 1e-5,
            ..NormalOptions::default()
        };
        let fine = NormalOptions {
            tolerance: 1e-12,
            beta_rule: BetaRule::refined(),
            ..NormalOptions::default()
        };
        let c = solve_normal(&m, lam, &coarse).unwrap();
        let f = solve_normal(&m, lam, &fine).unwrap();
        let true_err = [(c.c1, f.c1), (c.c2, f.c2), (c.c3, f.c3)]
            .iter()
            .map(|(x, y)| (x - y).abs() / y.abs())
            .fold(0.0, f64::max);
        println!(
            "a/H {lam}: estimate {:.2e}, true error {true_err:.2e}",
            c.error_estimate
        );
        assert!(c.error_estimate <= 1e-5);
        assert!(
            true_err <= c.error_estimate.max(1e-13),
            "estimate is not a bound"
        );
    }
}

#[test]
fn large_a_over_h_stays_finite_and_converged() {
    for m in [
        Materials::rigid_substrate(0.3).unwrap(),
        Materials::new(2.0, 0.3, 0.28).unwrap(),
    ] {
        let s = solve_normal(&m, 20.0, &NormalOptions::default()).unwrap();
        assert!(s.c1.is_finite() && s.c2 > 0.0 && s.c3 > 1.0 && s.error_estimate < 1e-8);
    }
}
