//! the Chebyshev-Galerkin solver against the Nystrom solver: two discretisations of the same
//! equation (they share only the kernel transform), on the paper's tables and off them; Hertz
//! limits; and the Galerkin error estimate against the true error.

use std::time::Instant;

use coated_contact::limits::hertz;
use coated_contact::normal::{solve_normal, solve_normal_galerkin, NormalOptions, NormalSolution};
use coated_contact::reference::paper;
use coated_contact::reproduction::table_materials;
use coated_contact::Materials;

/// (max abs, max rel) difference of $C_1, C_2, C_3$.
fn diff(a: &NormalSolution, b: &NormalSolution) -> (f64, f64) {
    [(a.c1, b.c1), (a.c2, b.c2), (a.c3, b.c3)]
        .iter()
        .fold((0.0f64, 0.0f64), |(da, dr), &(x, y)| {
            (da.max((x - y).abs()), dr.max((x - y).abs() / y.abs()))
        })
}

fn compare(cases: &[(Materials, f64)], limit: f64) {
    let opts = NormalOptions::default();
    let (mut worst_abs, mut worst_rel) = (0.0f64, 0.0f64);
    let mut failures = Vec::new();
    for &(m, lam) in cases {
        let g = solve_normal_galerkin(&m, lam, &opts)
            .unwrap_or_else(|e| panic!("{m:?} a/H {lam}: Galerkin failed: {e}"));
        let n = solve_normal(&m, lam, &opts)
            .unwrap_or_else(|e| panic!("{m:?} a/H {lam}: Nystrom failed: {e}"));
        let (da, dr) = diff(&g, &n);
        println!(
            "Gamma {:>6} nu1 {:.2} nu0 {:.2} a/H {lam:>4}: m {:>3} (est {:.1e}) vs n {:>4} (est {:.1e}): \
             max abs {da:.2e}, max rel {dr:.2e}",
            m.mu_ratio, m.nu1, m.nu0, g.nodes, g.error_estimate, n.nodes, n.error_estimate
        );
        worst_abs = worst_abs.max(da);
        worst_rel = worst_rel.max(dr);
        if !(dr <= limit) {
            failures.push(format!(
                "{m:?} a/H {lam}: max abs {da:.2e}, max rel {dr:.2e}"
            ));
        }
    }
    println!("over all cases: max abs diff {worst_abs:.2e}, max rel diff {worst_rel:.2e}");
    assert!(
        failures.is_empty(),
        "Galerkin and Nystrom differ by more than {limit:.0e} (max abs {worst_abs:.2e}, max rel \
         {worst_rel:.2e}):\n{}",
        failures.join("\n")
    );
}

#[test]
fn galerkin_agrees_with_nystrom_on_tables_1_and_2() {
    let p = paper();
    let mut cases = Vec::new();
    for name in ["table1", "table2"] {
        let t = p.table(name).unwrap();
        let m = table_materials(t).unwrap();
        for row in &t.rows {
            cases.push((m, row.a_over_h.unwrap()));
        }
    }
    assert_eq!(cases.len(), 20);
    compare(&cases, 1e-9);
}

#[test]
fn galerkin_agrees_with_nystrom_off_the_paper() {
    let mut cases = Vec::new();
    for &g in &[0.0, 0.1, 1.5, 10.0, 100.0] {
        for &nu1 in &[0.0, 0.25, 0.49] {
            for &lam in &[0.5, 7.0, 20.0] {
                cases.push((Materials::new(g, nu1, 0.3).unwrap(), lam));
            }
        }
    }
    compare(&cases, 1e-9);
}
