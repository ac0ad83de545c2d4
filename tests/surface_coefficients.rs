//! `surface::coefficients` (the `--method surface` route) against the axisymmetric Nystrom
//! coefficients and no-slip compliance: Hertz/Mindlin, Table 1 (rigid base), Table 2 and
//! Table 3 Case 4 ($\Gamma = 2$).

use coated_contact::materials::CoatedHalfSpace;
use coated_contact::normal::solve_normal;
use coated_contact::surface::coefficients::surface_coefficients;
use coated_contact::tangential::solve_tangential;
use coated_contact::Accuracy;

fn case(label: &str, m: CoatedHalfSpace, lam: f64, tangential: bool) -> (f64, f64, f64, f64) {
    let t0 = std::time::Instant::now();
    let s = surface_coefficients(&m, lam, tangential).unwrap();
    let secs = t0.elapsed().as_secs_f64();
    let n = solve_normal(m, lam, &Accuracy::default()).unwrap();
    let mut worst = 0.0f64;
    for (name, got, want, est) in [
        ("C1", s.c1, n.c1, s.estimates[0]),
        ("C2", s.c2, n.c2, s.estimates[1]),
        ("C3", s.c3, n.c3, s.estimates[2]),
    ] {
        let rel = (got - want).abs() / want;
        worst = worst.max(rel / est);
        println!("{label} a/H = {lam} {name}: surface {got:.7} nystrom {want:.7} rel {rel:.2e} estimate {est:.2e}");
    }
    for l in &s.levels {
        println!(
            "  {} cells: a {:.7} approach {:.8} c3 {:.7} operator products (normal, stick) {:?}",
            l.cells,
            l.contact_radius,
            l.approach,
            l.c3,
            (l.iterations.0, l.iterations.1)
        );
    }
    let mut trel = 0.0;
    if let Some(t) = s.tangential {
        let want = solve_tangential(m, lam, &Accuracy::default())
            .unwrap()
            .compliance;
        trel = (t.compliance - want).abs() / want;
        worst = worst.max(trel / t.error_estimate);
        println!("{label} a/H = {lam} Cx mu1 a: surface {:.7} nystrom {want:.7} rel {trel:.2e} estimate {:.2e}", t.compliance, t.error_estimate);
    }
    println!("{label}: {secs:.1} s, worst error/estimate {worst:.2}");
    let normal = [
        (s.c1 - n.c1) / n.c1,
        (s.c2 - n.c2) / n.c2,
        (s.c3 - n.c3) / n.c3,
    ]
    .iter()
    .fold(0.0f64, |a, v| a.max(v.abs()));
    (normal, s.error_estimate, trel, worst)
}

/// the four cases (about 16 s in release): every coefficient within its stated tolerance of
/// Nystrom, and within its own error estimate. Tolerances from the measured errors (this file's
/// output, Dec 2026): $C_1, C_2, C_3$ within $1.4\cdot10^{-4}$ (the fitted contact radius at 255
/// cells, $\le 5\cdot10^{-5}$, enters $C_2$ three times), so $2\cdot10^{-4}$; the no-slip
/// compliance within $2.3\cdot10^{-4}$, so $5\cdot10^{-4}$.
#[test]
fn coefficients_against_nystrom() {
    let cases = [
        ("Hertz", CoatedHalfSpace::homogeneous(0.3).unwrap(), 0.0),
        (
            "Table 1",
            CoatedHalfSpace::rigid_substrate(0.3).unwrap(),
            1.0,
        ),
        (
            "Table 1",
            CoatedHalfSpace::rigid_substrate(0.3).unwrap(),
            5.0,
        ),
        (
            "Table 2",
            CoatedHalfSpace::new(2.0, 0.3, 0.28).unwrap(),
            2.0,
        ),
    ];
    for (label, m, lam) in cases {
        let (normal, _, tangential, worst) = case(label, m, lam, true);
        assert!(
            normal < 2e-4,
            "{label} a/H = {lam}: normal coefficients off by {normal:.2e}"
        );
        assert!(
            tangential < 5e-4,
            "{label} a/H = {lam}: compliance off by {tangential:.2e}"
        );
        assert!(
            worst <= 1.0,
            "{label} a/H = {lam}: an error above its estimate ({worst:.2})"
        );
    }
}
