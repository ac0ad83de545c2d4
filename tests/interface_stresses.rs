//! interface stresses under normal load: for a homogeneous pair the "interface" at z = H is
//! a plane inside a half-space, where Huber's closed-form Hertz stresses hold.

mod common;

use coated_contact::limits::hertz::huber_stresses;
use coated_contact::normal::solve_normal;
use coated_contact::Accuracy;
use coated_contact::CoatedHalfSpace;

#[test]
fn homogeneous_interface_stresses_are_hubers() {
    let m = CoatedHalfSpace::homogeneous(0.3).unwrap();
    let mut worst = 0.0f64;
    for lam in [0.5, 1.0, 2.0, 5.0] {
        let s = solve_normal(m, lam, &Accuracy::default()).unwrap();
        let rho: Vec<f64> = (0..=30).map(|k| 0.1 * k as f64).collect();
        let got = s.interface_stresses(&rho);
        for g in &got {
            // Huber is over p0 = 1.5 x mean pressure
            let (zz, rz) = huber_stresses(g.rho, 1.0 / lam);
            let (zz, rz) = (1.5 * zz, 1.5 * rz);
            let d = (g.normal - zz).abs().max((g.shear - rz).abs());
            assert!(
                d < 1e-9,
                "a/H {lam} r/a {}: ({}, {}) vs Huber ({zz}, {rz})",
                g.rho,
                g.normal,
                g.shear
            );
            worst = worst.max(d);
        }
    }
    println!("max abs difference from Huber: {worst:.2e} (mean-pressure units)");
}

// ---- the fast route (Poisson's integral over Chebyshev tables) against its slow twin (the
// Bessel sums over the same spectrum) ----

use coated_contact::poisson::PoissonRule;

use common::{radii, stress_cases as cases, worst_components};

/// largest differences (abs, and relative to the larger peak of |sigma_zz|, |sigma_rz|).
fn worst(
    a: &[coated_contact::normal::InterfaceStress],
    b: &[coated_contact::normal::InterfaceStress],
) -> (f64, f64) {
    let parts = |v: &[coated_contact::normal::InterfaceStress]| -> Vec<[f64; 2]> {
        v.iter().map(|s| [s.normal, s.shear]).collect()
    };
    worst_components(&parts(a), &parts(b))
}

#[test]
fn fast_route_equals_the_bessel_sums() {
    // the two routes sum the same spectrum; they differ by the theta rule and the table
    // interpolation (both sized for 1e-18 of sum |a_m|; `theta_rule_and_tables_are_converged`
    // measures them below 2e-15 of the peak) and by the rounding of sums of ~600 terms: the
    // measured difference is <= 3.6e-15 of the peak over these cases (a/H 0.2 .. 20, both
    // pairs); 1e-13 is that rounding level with a factor ~30 of margin, and 1e3 times below
    // the 1e-10 the figures need.
    let mut overall: f64 = 0.0;
    for (k, (m, lam)) in cases().into_iter().enumerate() {
        let s = solve_normal(m, lam, &Accuracy::default()).unwrap();
        let rho = radii(lam, 17 + k as u64);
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
    // the estimate (default rule) against twice the theta intervals with degree-36 tables, and
    // against twice the theta intervals alone: both differences are the error of the default
    // rule (the refined one being far smaller), to be at rounding level
    let mut overall: f64 = 0.0;
    for (k, (m, lam)) in cases().into_iter().enumerate() {
        let s = solve_normal(m, lam, &Accuracy::default()).unwrap();
        let rho = radii(lam, 101 + k as u64);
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
        // measured <= 1.9e-15 of the peak (rounding of the theta sums); the bound 1e-13 is the
        // same rounding margin as in `fast_route_equals_the_bessel_sums`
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
fn peaks_equal_a_dense_search_of_the_bessel_sums() {
    // the slow twin on an 801-point grid, refined by golden section on the slow twin itself:
    // the refinement stops at 1e-8 in rho, which fixes the value to ~1e-16 relative at a smooth
    // maximum; the location is only fixed to ~sqrt(rounding / curvature) ~ 1e-7, so values are
    // compared to the route difference (1e-13 of the peak, above) and locations to 1e-5
    for (m, lam) in [
        (CoatedHalfSpace::rigid_substrate(0.3).unwrap(), 0.5),
        (CoatedHalfSpace::new(2.0, 0.3, 0.28).unwrap(), 2.0),
        (CoatedHalfSpace::rigid_substrate(0.3).unwrap(), 5.0),
    ] {
        let s = solve_normal(m, lam, &Accuracy::default()).unwrap();
        let ((rn, pn), (rs, ps)) = s.peak_interface_stresses();
        let rho_max = 1.0 + 4.0 / lam;
        let slow_n = coated_contact::extremum::maximize(
            |r| -s.interface_stresses_direct(&[r])[0].normal,
            0.0,
            rho_max,
            801,
        );
        let slow_s = coated_contact::extremum::maximize(
            |r| s.interface_stresses_direct(&[r])[0].shear.abs(),
            0.0,
            rho_max,
            801,
        );
        println!(
            "Gamma {} a/H {lam}: normal peak {pn} at {rn} vs slow {} at {}; shear {ps} at {rs} vs slow {} at {}",
            m.mu_ratio, slow_n.1, slow_n.0, slow_s.1, slow_s.0
        );
        for ((r, p), (sr, sp)) in [((rn, pn), slow_n), ((rs, ps), slow_s)] {
            assert!(
                (p - sp).abs() <= 1e-13 * sp.abs(),
                "Gamma {} a/H {lam}: peak {p} vs slow {sp} (rel {:.2e})",
                m.mu_ratio,
                (p - sp).abs() / sp.abs()
            );
            assert!((r - sr).abs() <= 1e-5, "location {r} vs {sr}");
        }
    }
}
