//! the micro-slip traction handed to the field module: Cattaneo-Mindlin for a homogeneous
//! pair, the slip solver's own centre shear and soft surface profile for coated pairs, its
//! load, and the indicators of a partially slipping load case.

use coated_contact::fields::{indicators, FieldRule, IndicatorOptions, StressField};
use coated_contact::slip::{Approximation, SlipProblem};
use coated_contact::Accuracy;
use coated_contact::CoatedHalfSpace;

#[test]
fn homogeneous_micro_slip_is_cattaneo_mindlin() {
    // q = 1.5 [sqrt(1 - r^2) - sqrt(gamma^2 - r^2)] / (1 - gamma^3) over P_x/(pi a^2)
    let m = CoatedHalfSpace::homogeneous(0.3).unwrap();
    let p = SlipProblem::new(m, 1.0, &Accuracy::default()).unwrap();
    let mut worst = 0.0f64;
    for approx in [Approximation::Soft, Approximation::Stiff] {
        for gamma in [0.2, 0.5, 0.8] {
            let t = p.traction(gamma, approx).unwrap();
            let f = StressField::new(&m, 1.0, &t, 2.0, FieldRule::default()).unwrap();
            for k in 0..40 {
                let r = 0.025 * k as f64 + 0.0123;
                let want = if r < 1.0 {
                    let inner = if r < gamma {
                        (gamma * gamma - r * r).sqrt()
                    } else {
                        0.0
                    };
                    1.5 * ((1.0 - r * r).sqrt() - inner) / (1.0 - gamma.powi(3))
                } else {
                    0.0
                };
                let c = std::f64::consts::FRAC_1_SQRT_2;
                let s = f.stress(r * c, r * c, 0.0).unwrap();
                let d = (s.xz + want).abs().max(s.yz.abs());
                // the slip solver's tolerance 1e-8 on its outputs; measured below
                assert!(
                    d < 1e-7,
                    "{approx:?} c/a {gamma} r {r}: sigma_xz {} vs -q {}",
                    s.xz,
                    -want
                );
                worst = worst.max(d);
            }
        }
    }
    println!("homogeneous micro-slip vs Cattaneo-Mindlin: max abs diff {worst:.2e}");
}

#[test]
fn coated_micro_slip_matches_the_slip_solver() {
    let mut worst = (0.0f64, 0.0f64, 0.0f64);
    for m in [
        CoatedHalfSpace::rigid_substrate(0.3).unwrap(),
        CoatedHalfSpace::new(2.0, 0.3, 0.28).unwrap(),
    ] {
        for lam in [1.0, 3.0] {
            let p = SlipProblem::new(m, lam, &Accuracy::default()).unwrap();
            for approx in [Approximation::Soft, Approximation::Stiff] {
                for gamma in [0.3, 0.7] {
                    let sol = p.solve(gamma, approx).unwrap();
                    let t = p.traction(gamma, approx).unwrap();
                    // the load: Q0(0) = int q0 rho d rho = 1/2 in units P_x/(pi a^2)
                    let (_, q0, _) = t.spectra();
                    let load = (q0.value(0.0) - 0.5).abs();
                    let f = StressField::new(&m, lam, &t, 2.0, FieldRule::default()).unwrap();
                    // the centre: sigma_xz(0, 0, 0) = (1/2)[tau_zr - tau_ztheta](0) of the solver
                    let centre = f.stress(0.0, 0.0, 0.0).unwrap().xz;
                    let dc = (centre - sol.center_symmetric_shear).abs();
                    assert!(
                        dc < 1e-8 && load < 1e-12,
                        "{m:?} a/H {lam} {approx:?} c/a {gamma}: centre {centre} vs {}, load {load:.1e}",
                        sol.center_symmetric_shear
                    );
                    worst.0 = worst.0.max(dc);
                    worst.1 = worst.1.max(load);
                    if approx == Approximation::Soft {
                        // the soft surface shear profile (over f P_z/(pi a^2))
                        let rho: Vec<f64> = (0..19).map(|k| 0.05 * k as f64 + 0.02).collect();
                        let prof = p.soft_shear_profile(gamma, &rho).unwrap();
                        for (r, w) in rho.iter().zip(&prof) {
                            let got = f.stress(*r, 0.0, 0.0).unwrap().xz * sol.px_over_f_pz;
                            let d = (got - w).abs();
                            assert!(d < 1e-8, "{m:?} a/H {lam} c/a {gamma} r {r}: {got} vs {w}");
                            worst.2 = worst.2.max(d);
                        }
                    }
                }
            }
        }
    }
    println!(
        "coated micro-slip: centre shear vs solver {:.2e}, load {:.2e}, soft profile {:.2e}",
        worst.0, worst.1, worst.2
    );
}

#[test]
fn partially_slipping_load_case_has_finite_indicators() {
    // a TiN-like hard coating: normal load plus micro-slip at P_x/(f P_z) of c/a = 0.5, f = 0.3
    let m = CoatedHalfSpace::new(2.0, 0.3, 0.28).unwrap();
    let lam = 2.0;
    let p = SlipProblem::new(m, lam, &Accuracy::default()).unwrap();
    let t = p.load_case_traction(0.5, Approximation::Soft, 0.3).unwrap();
    let ind = indicators(&m, lam, &t, &IndicatorOptions::default()).unwrap();
    println!("normal + micro-slip (c/a 0.5, f 0.3), Gamma 2, a/H 2: {ind:#?}");
    let normal_only = indicators(
        &m,
        lam,
        &p.normal().unwrap().traction(),
        &IndicatorOptions::default(),
    )
    .unwrap();
    // the shear raises the coating's tension (the ring-crack stress at the trailing edge)
    assert!(ind.coating_max_principal.value > normal_only.coating_max_principal.value);
    assert!(
        ind.coating_max_principal.x < 0.0,
        "the tension sits behind the contact: {:?}",
        ind.coating_max_principal
    );
    assert!(ind.error_estimate() < 1e-6);
}
