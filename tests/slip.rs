//! micro-slip: Cattaneo-Mindlin for homogeneous pairs, the no-slip limit c -> a, convergence,
//! load control and refusals.

use coated_contact::limits::cattaneo_mindlin as cm;
use coated_contact::slip::{Approximation, LoadState, SlipProblem};
use coated_contact::tangential::solve_tangential;
use coated_contact::transform::BetaRule;
use coated_contact::Accuracy;
use coated_contact::CoatedHalfSpace;

/// Cattaneo-Mindlin: $(P_x/fP_z,\ \Delta\mu a/P_x,$ centre shear$)$ (`limits::cattaneo_mindlin`).
fn cattaneo_mindlin(nu: f64, g: f64) -> (f64, f64, f64) {
    (
        cm::load_ratio(g),
        cm::displacement(nu, g),
        cm::centre_shear(g),
    )
}

#[test]
fn homogeneous_pairs_give_cattaneo_mindlin_in_both_approximations() {
    let mut worst = 0.0f64;
    for (m, lam) in [
        (CoatedHalfSpace::homogeneous(0.3).unwrap(), 3.0),
        (CoatedHalfSpace::new(2.0, 0.25, 0.3).unwrap(), 0.0),
    ] {
        // the issue asks for agreement to 1e-12 (the solve's own tolerance set to 1e-11: the
        // resolution at which a/H = 0 reaches rounding in every output)
        let opts = Accuracy {
            tolerance: 1e-11,
            ..Accuracy::default()
        };
        let p = SlipProblem::new(m, lam, &opts).unwrap();
        for g in [0.05, 0.3, 0.6, 0.9, 0.98] {
            let (px, d, c) = cattaneo_mindlin(m.nu1, g);
            for ap in [Approximation::Stiff, Approximation::Soft] {
                let s = p.solve(g, ap).unwrap();
                // 1e-12 as the issue asks; at c/a = 0.05 the centre stress differentiates the
                // stick-zone interpolant, which amplifies rounding by (a/c)^2: 5e-12 there
                let allowed = if g < 0.1 { 5e-12 } else { 1e-12 };
                let diff = (s.px_over_f_pz - px)
                    .abs()
                    .max((s.delta_mu1_a_over_px - d).abs())
                    .max((s.center_symmetric_shear - c).abs())
                    .max(s.delta_over_f.abs());
                assert!(
                    diff < allowed,
                    "{m:?} a/H {lam} c/a {g} {ap:?}: {s:?} (max abs diff {diff:.1e})"
                );
                worst = worst.max(diff);
            }
        }
    }
    println!("max abs difference from Cattaneo-Mindlin: {worst:.2e}");
}

#[test]
fn full_stick_recovers_the_no_slip_compliance() {
    // Delta mu1 a / P_x -> C_x mu1 a / 2 as c -> a, the gap shrinking like (1 - c/a)
    for m in [
        CoatedHalfSpace::rigid_substrate(0.3).unwrap(),
        CoatedHalfSpace::new(2.0, 0.3, 0.28).unwrap(),
    ] {
        let lam = 2.0;
        let half = solve_tangential(m, lam, &Default::default())
            .unwrap()
            .compliance
            / 2.0;
        let p = SlipProblem::new(m, lam, &Accuracy::default()).unwrap();
        let mut prev = f64::INFINITY;
        for g in [0.9, 0.95, 0.975, 0.9875] {
            let s = p.solve(g, Approximation::Stiff).unwrap();
            let gap = (s.delta_mu1_a_over_px - half).abs();
            println!(
                "{}: c/a {g}: Delta mu1 a/Px {:.6} vs C_x mu1 a/2 {half:.6}",
                m.mu_ratio, s.delta_mu1_a_over_px
            );
            assert!(gap < prev && gap < 0.5 * (1.0 - g), "gap {gap:.2e}");
            prev = gap;
        }
    }
}

#[test]
fn table_outputs_converge_in_nodes_and_beta_rule() {
    let mut worst = 0.0f64;
    for (g, n1, n0) in [(0.0, 0.3, 0.0), (2.0, 0.3, 0.28)] {
        let m = CoatedHalfSpace::new(g, n1, n0).unwrap();
        let a = SlipProblem::new(m, 5.0, &Accuracy::default()).unwrap();
        let b = SlipProblem::new(
            m,
            5.0,
            &Accuracy {
                tolerance: 1e-11,
                beta_rule: BetaRule::refined(),
                ..Default::default()
            },
        )
        .unwrap();
        for c in [0.2, 0.6, 0.8] {
            for ap in [Approximation::Stiff, Approximation::Soft] {
                let (x, y) = (a.solve(c, ap).unwrap(), b.solve(c, ap).unwrap());
                assert!(x.error_estimate < 1e-8);
                for (u, v) in [
                    (x.px_over_f_pz, y.px_over_f_pz),
                    (x.delta_mu1_a_over_px, y.delta_mu1_a_over_px),
                    (x.center_symmetric_shear, y.center_symmetric_shear),
                    (x.delta_over_f, y.delta_over_f),
                ] {
                    worst = worst.max((u - v).abs() / v.abs().max(1e-3));
                }
            }
        }
    }
    println!("max rel difference between resolutions and beta rules: {worst:.2e}");
    assert!(worst < 1e-7);
}

#[test]
fn load_control_finds_the_stick_ratio_and_reports_gross_sliding() {
    let m = CoatedHalfSpace::rigid_substrate(0.3).unwrap();
    let p = SlipProblem::new(m, 2.0, &Accuracy::default()).unwrap();
    for target in [0.1, 0.5, 0.9, 0.999] {
        match p.stick_ratio_for_load(target, Approximation::Soft).unwrap() {
            LoadState::PartialSlip(s) => {
                assert!((s.px_over_f_pz - target).abs() < 1e-9, "{target}: {s:?}");
                assert!(s.stick_ratio > 0.0 && s.stick_ratio < 1.0);
            }
            LoadState::GrossSliding => panic!("{target} is partial slip"),
        }
    }
    assert_eq!(
        p.stick_ratio_for_load(1.0, Approximation::Soft).unwrap(),
        LoadState::GrossSliding
    );
    assert_eq!(
        p.stick_ratio_for_load(1.7, Approximation::Stiff).unwrap(),
        LoadState::GrossSliding
    );
    assert!(p.stick_ratio_for_load(-0.1, Approximation::Soft).is_err());
    assert!(p
        .stick_ratio_for_load(f64::NAN, Approximation::Soft)
        .is_err());
}

#[test]
fn bad_stick_ratios_are_refused() {
    let p = SlipProblem::new(
        CoatedHalfSpace::rigid_substrate(0.3).unwrap(),
        1.0,
        &Accuracy::default(),
    )
    .unwrap();
    for c in [0.0, 1.0, -0.2, 1.5, f64::NAN, f64::INFINITY] {
        let e = p.solve(c, Approximation::Soft).unwrap_err().to_string();
        assert!(
            e.contains("stick_ratio") && e.contains("between 0 and 1"),
            "{e}"
        );
    }
}

#[test]
fn soft_shear_profile_is_continuous_and_meets_the_friction_bound() {
    // homogeneous: Cattaneo-Mindlin's shear over f p_mean is -(3/2)[sqrt(1 - rho^2) - sqrt(g^2 - rho^2)]
    // inside the stick circle and -(3/2) sqrt(1 - rho^2) outside
    let m = CoatedHalfSpace::homogeneous(0.3).unwrap();
    let p = SlipProblem::new(m, 1.0, &Accuracy::default()).unwrap();
    let g = 0.6;
    let rho: Vec<f64> = (0..20).map(|k| 0.05 * k as f64).collect();
    let prof = p.soft_shear_profile(g, &rho).unwrap();
    for (r, v) in rho.iter().zip(&prof) {
        let stick = if *r < g { (g * g - r * r).sqrt() } else { 0.0 };
        let exact = -1.5 * ((1.0 - r * r).sqrt() - stick);
        assert!((v - exact).abs() < 1e-9, "rho {r}: {v} vs {exact}");
    }
    // layered: the profile is continuous at c and never exceeds the friction bound
    let m = CoatedHalfSpace::new(2.0, 0.3, 0.28).unwrap();
    let p = SlipProblem::new(m, 5.0, &Accuracy::default()).unwrap();
    // the stick-side shear meets the friction bound like sqrt(c - r) (as in Cattaneo's
    // solution): at 1e-8 from c the gap is about 2 sqrt(2c 1e-8) ~ 2e-4
    let fine: Vec<f64> = [0.4 - 1e-8, 0.4 + 1e-8].to_vec();
    let v = p.soft_shear_profile(0.4, &fine).unwrap();
    assert!((v[0] - v[1]).abs() < 1e-3, "jump at c: {v:?}");
    let rho: Vec<f64> = (0..40).map(|k| 0.025 * k as f64).collect();
    for (r, v) in rho.iter().zip(p.soft_shear_profile(0.4, &rho).unwrap()) {
        assert!(
            v.abs() <= p.normal().unwrap().pressure(*r) + 1e-9,
            "rho {r}: |{v}| exceeds the bound"
        );
    }
}
