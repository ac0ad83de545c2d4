//! interface stresses under tangential load: the fast route (Poisson's integral over
//! Chebyshev tables, `interface_stresses`) against its slow twin (the Bessel sums over the
//! same spectrum, `interface_stresses_direct`), the convergence of its rule, and the peaks
//! against a dense search of the slow twin. The closed forms (Cerruti-Mindlin, equilibrium)
//! are in `tests/tangential.rs`.

mod common;

use coated_contact::poisson::PoissonRule;
use coated_contact::tangential::{solve_tangential, TangentialInterfaceStress};
use coated_contact::Accuracy;
use coated_contact::CoatedHalfSpace;

use common::{radii, stress_cases as cases, worst_components};

fn parts(s: &TangentialInterfaceStress) -> [f64; 3] {
    [s.symmetric, s.asymmetric, s.normal]
}

/// largest differences (abs, and relative to the largest |component| of `b`).
fn worst(a: &[TangentialInterfaceStress], b: &[TangentialInterfaceStress]) -> (f64, f64) {
    let all = |v: &[TangentialInterfaceStress]| -> Vec<[f64; 3]> { v.iter().map(parts).collect() };
    worst_components(&all(a), &all(b))
}

#[test]
fn fast_route_equals_the_bessel_sums() {
    // as for the normal load (tests/interface_stresses.rs): the routes share the spectrum and
    // differ by the theta rule and the tables (measured below 3e-15 of the peak by
    // `theta_rule_and_tables_are_converged`) and by rounding; 1e-13 of the peak is the
    // measured maximum with a factor ~30 of margin
    let mut overall: f64 = 0.0;
    for (k, (m, lam)) in cases().into_iter().enumerate() {
        let s = solve_tangential(m, lam, &Accuracy::default()).unwrap();
        let rho = radii(lam, 29 + k as u64);
        let fast = s.interface_stresses(&rho);
        let slow = s.interface_stresses_direct(&rho);
        let (abs, rel) = worst(&fast, &slow);
        println!(
            "Gamma {} a/H {lam}: max abs {abs:.2e}, rel to peak {rel:.2e}",
            m.mu_ratio
        );
        assert!(
            rel < 1e-13,
            "Gamma {} a/H {lam}: fast vs Bessel sums max abs {abs:.2e}, rel to peak {rel:.2e}",
            m.mu_ratio
        );
        overall = overall.max(rel);
    }
    println!("fast vs slow: max rel difference {overall:.2e} of the peak");
}

#[test]
fn theta_rule_and_tables_are_converged() {
    // default rule against (twice the theta intervals, degree 36) and against twice the theta
    // intervals alone: the difference is the error of the default rule
    let mut overall: f64 = 0.0;
    for (k, (m, lam)) in cases().into_iter().enumerate() {
        let s = solve_tangential(m, lam, &Accuracy::default()).unwrap();
        let rho = radii(lam, 131 + k as u64);
        let base = s.interface_stresses_with_rule(&rho, PoissonRule::default());
        let fine = s.interface_stresses_with_rule(&rho, PoissonRule::refined());
        let theta = s.interface_stresses_with_rule(
            &rho,
            PoissonRule {
                theta_factor: 2.0,
                ..PoissonRule::default()
            },
        );
        let (a1, r1) = worst(&base, &fine);
        let (a2, r2) = worst(&base, &theta);
        println!(
            "Gamma {} a/H {lam}: vs refined max abs {a1:.2e} (rel {r1:.2e}); vs doubled theta rule {a2:.2e} (rel {r2:.2e})",
            m.mu_ratio
        );
        // rounding level, with the margin of `fast_route_equals_the_bessel_sums`
        assert!(
            r1.max(r2) < 1e-13,
            "Gamma {} a/H {lam}: rule not converged: {r1:.2e}, {r2:.2e}",
            m.mu_ratio
        );
        overall = overall.max(r1).max(r2);
    }
    println!("theta rule / tables: max rel change {overall:.2e} of the peak");
}

#[test]
fn refined_peaks_equal_a_dense_search_of_the_bessel_sums() {
    // the slow twin on an 801-point grid refined by golden section on the slow twin itself
    // (values fixed to ~1e-16 at a smooth maximum, locations to ~1e-7): the new peaks must
    // agree to the route difference (1e-13 of the peak) and to 1e-5 in rho
    for (m, lam) in [
        (CoatedHalfSpace::rigid_substrate(0.3).unwrap(), 0.5),
        (CoatedHalfSpace::new(2.0, 0.3, 0.28).unwrap(), 2.0),
        (CoatedHalfSpace::rigid_substrate(0.3).unwrap(), 5.0),
    ] {
        let s = solve_tangential(m, lam, &Accuracy::default()).unwrap();
        let peaks = s.peak_interface_stresses();
        let rho_max = 1.0 + 4.0 / lam;
        for (c, &(r, p)) in peaks.iter().enumerate() {
            let (sr, sp) = coated_contact::extremum::maximize(
                |x| parts(&s.interface_stresses_direct(&[x])[0])[c].abs(),
                0.0,
                rho_max,
                801,
            );
            println!(
                "Gamma {} a/H {lam} component {c}: peak {p} at {r} vs slow {sp} at {sr}",
                m.mu_ratio
            );
            assert!(
                (p - sp).abs() <= 1e-13 * sp.abs(),
                "Gamma {} a/H {lam} component {c}: peak {p} vs slow {sp} (rel {:.2e})",
                m.mu_ratio,
                (p - sp).abs() / sp.abs()
            );
            assert!((r - sr).abs() <= 1e-5, "location {r} vs {sr}");
        }
    }
}
