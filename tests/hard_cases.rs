//! hard cases stay numerically stable: very thin layers (a/H = 100), near-incompressible
//! coatings (nu1 = 0.499), extreme modulus ratios (Gamma from 1e-6 to 1e4), stick ratios from
//! 0.02 to 0.98; and where a resolution limit is hit the solver says so.

use coated_contact::limits::thin_layer::winkler_coefficients;
use coated_contact::normal::solve_normal;
use coated_contact::slip::{Approximation, SlipProblem};
use coated_contact::tangential::solve_tangential;
use coated_contact::Accuracy;
use coated_contact::CoatedHalfSpace;

#[test]
fn very_thin_layers_on_a_rigid_base_follow_the_thin_layer_asymptotics() {
    // the deviations from the Winkler layer halve as a/H doubles (tests/normal_limits.rs up to
    // 40): at 100 they are 40/100 of those at 40 to within 10%
    let m = CoatedHalfSpace::rigid_substrate(0.3).unwrap();
    let dev = |lam: f64| {
        let s = solve_normal(m, lam, &Accuracy::default()).unwrap();
        assert!(s.error_estimate < 1e-8);
        let (w1, _, w3) = winkler_coefficients(0.3, lam);
        (s.c1 - w1, w3 - s.c3)
    };
    let (a1, a3) = dev(40.0);
    let (b1, b3) = dev(100.0);
    for (x, y) in [(a1, b1), (a3, b3)] {
        let ratio = y / x;
        assert!(
            (ratio - 0.4).abs() < 0.04,
            "deviation ratio {ratio:.3} (expected about 0.4)"
        );
    }
    // tangential at a/H = 100 (456 nodes, about 4 s in release): the shear-spring deviation
    // 1.17 H/a of tests/tangential.rs gives about 0.0117; the bound 0.0025 is a fifth of it
    // (the higher-order terms, like (H/a) ln(a/H) for the substrate limit, are not known)
    let t = solve_tangential(m, 100.0, &Accuracy::default()).unwrap();
    assert!(t.error_estimate < 1e-8);
    let spring = 2.0 / std::f64::consts::PI / 100.0;
    let dev = 1.0 - t.compliance / spring;
    println!("tangential a/H = 100: deviation from the shear spring {dev:.5}");
    assert!(
        dev > 0.0 && (dev - 1.17 / 100.0).abs() < 0.0025,
        "deviation {dev:.4}"
    );
}

#[test]
fn near_incompressible_coatings_stay_finite_and_continuous_in_nu() {
    // on a rigid base the layer stiffens without bound as nu1 -> 1/2 (Winkler stiffness
    // ~ 1/(1 - 2 nu1)): the coefficients must change smoothly between 0.49, 0.499 and 0.4999
    for lam in [1.0, 5.0, 20.0] {
        let c: Vec<f64> = [0.49, 0.499, 0.4999]
            .iter()
            .map(|&nu| {
                let s = solve_normal(
                    CoatedHalfSpace::rigid_substrate(nu).unwrap(),
                    lam,
                    &Accuracy::default(),
                )
                .unwrap();
                assert!(s.c1.is_finite() && s.c2 > 0.0 && s.c3 > 0.0 && s.error_estimate < 1e-8);
                s.c2
            })
            .collect();
        // monotone and converging: the last step is far smaller than the first
        assert!(
            c[0] > c[1] && c[1] > c[2] || c[0] < c[1] && c[1] < c[2],
            "a/H {lam}: {c:?}"
        );
        assert!(
            (c[2] - c[1]).abs() < 0.2 * (c[1] - c[0]).abs(),
            "a/H {lam}: {c:?}"
        );
        let t = solve_tangential(
            CoatedHalfSpace::rigid_substrate(0.499).unwrap(),
            lam,
            &Accuracy::default(),
        )
        .unwrap();
        assert!(t.compliance.is_finite() && t.compliance > 0.0);
    }
}

#[test]
fn extreme_modulus_ratios_converge() {
    // Gamma = 1e4: a very stiff layer acts as a plate; C2 grows with Gamma, stays finite
    let mut prev = 0.0;
    for g in [10.0, 1e2, 1e3, 1e4] {
        let m = CoatedHalfSpace::new(g, 0.3, 0.3).unwrap();
        let s = solve_normal(m, 5.0, &Accuracy::default()).unwrap();
        assert!(
            s.error_estimate < 1e-8 && s.c2 > prev,
            "Gamma {g}: C2 {}",
            s.c2
        );
        prev = s.c2;
        let t = solve_tangential(m, 5.0, &Accuracy::default()).unwrap();
        assert!(t.compliance.is_finite() && t.error_estimate < 1e-8);
    }
    // Gamma -> 0 approaches the rigid base linearly
    let rigid = solve_normal(
        CoatedHalfSpace::rigid_substrate(0.3).unwrap(),
        3.0,
        &Accuracy::default(),
    )
    .unwrap();
    for g in [1e-3, 1e-6] {
        let s = solve_normal(
            CoatedHalfSpace::new(g, 0.3, 0.3).unwrap(),
            3.0,
            &Accuracy::default(),
        )
        .unwrap();
        let d = (s.c2 - rigid.c2).abs() / rigid.c2;
        assert!(d < 10.0 * g && d > 0.0, "Gamma {g}: rel diff {d:.1e}");
    }
}

#[test]
fn stick_ratios_from_002_to_098_are_stable() {
    let m = CoatedHalfSpace::new(2.0, 0.3, 0.28).unwrap();
    let p = SlipProblem::new(m, 5.0, &Accuracy::default()).unwrap();
    let mut prev = f64::INFINITY;
    for c in [0.02, 0.1, 0.3, 0.5, 0.7, 0.9, 0.98] {
        for ap in [Approximation::Soft, Approximation::Stiff] {
            let s = p.solve(c, ap).unwrap();
            assert!(s.error_estimate < 1e-8, "c/a {c} {ap:?}: {s:?}");
            if ap == Approximation::Soft {
                assert!(s.px_over_f_pz < prev, "P_x/(f P_z) falls with c/a");
                prev = s.px_over_f_pz;
            }
        }
    }
    // the small stick circle: P_x/(f P_z) = 1 - O(c^3)
    let s = p.solve(0.02, Approximation::Soft).unwrap();
    assert!(1.0 - s.px_over_f_pz < 1e-4, "{}", s.px_over_f_pz);
}

#[test]
fn an_unreachable_accuracy_is_reported_not_returned() {
    let m = CoatedHalfSpace::rigid_substrate(0.3).unwrap();
    let tight = Accuracy {
        n_max: Some(16),
        ..Accuracy::default()
    };
    let e = solve_normal(m, 20.0, &tight).unwrap_err().to_string();
    assert!(
        e.contains("did not converge") && e.contains("limit of 16"),
        "{e}"
    );
    let e = solve_tangential(
        m,
        20.0,
        &Accuracy {
            n_max: Some(16),
            ..Default::default()
        },
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("did not converge"), "{e}");
}
