//! the indicators: Hertz's classical maxima, and for coated bodies the error estimates against
//! far-refined solves (solver tolerance 1e-12, finer rules, a finer search grid).

use coated_contact::fields::{
    first_yield, indicators, CopsonRule, Extremum, FieldRule, IndicatorOptions, Layer,
    SurfaceTraction,
};
use coated_contact::limits::hertz::huber_field;
use coated_contact::normal::solve_normal;
use coated_contact::poisson::PoissonRule;
use coated_contact::transform::BetaRule;
use coated_contact::Accuracy;
use coated_contact::CoatedHalfSpace;

/// the maximum of |sigma_z - sigma_r| on the axis of Huber's field (the von Mises stress
/// there, sigma_theta = sigma_r), over p0, by golden section on the closed form.
fn huber_axis_von_mises_max(nu: f64) -> (f64, f64) {
    let f = |z: f64| {
        let [rr, _, zz, _] = huber_field(0.0, z, nu);
        (zz - rr).abs()
    };
    coated_contact::extremum::maximize(f, 0.05, 2.0, 400)
}

#[test]
fn hertz_classical_maxima() {
    let nu = 0.3;
    let m = CoatedHalfSpace::homogeneous(nu).unwrap();
    let ind = indicators(
        &m,
        0.0,
        &SurfaceTraction::hertz(),
        &IndicatorOptions::default(),
    )
    .unwrap();
    let (z_ref, vm_ref) = huber_axis_von_mises_max(nu);
    let vm = ind.coating_von_mises;
    let p0 = 1.5; // the traction's unit is the mean pressure
    println!(
        "Hertz nu = 0.3: max von Mises {:.4} p0 at r = {:.2e}, z = {:.4} a (Huber's axis: {:.10} p0 at z = {:.10}); estimate {:.1e}",
        vm.value / p0, vm.x, vm.depth, vm_ref, z_ref, vm.error_estimate
    );
    // the search converges to the closed form's maximum (values to rounding, the location
    // to 1e-6: the golden section stops at 1e-8 in z, the coordinate search at 1e-7)
    assert!(
        (vm.value / p0 - vm_ref).abs() < 1e-12,
        "{} vs {vm_ref}",
        vm.value / p0
    );
    assert!(
        (vm.depth - z_ref).abs() < 1e-5 && vm.x.hypot(vm.y) < 1e-5,
        "{vm:?}"
    );
    // the classical numbers to 4 digits: 0.62 p0 at z = 0.48 a
    assert_eq!(format!("{:.2}", vm.value / p0), "0.62");
    assert_eq!(format!("{:.2}", vm.depth), "0.48");
    // the surface radial tension at the edge, (1 - 2 nu) p0 / 3 at r = a
    let t = ind.coating_max_principal;
    let want = (1.0 - 2.0 * nu) / 3.0;
    println!(
        "Hertz nu = 0.3: max principal {:.4} p0 at r = {:.6}, z = {} (exact (1-2nu)/3 = {want:.4})",
        t.value / p0,
        t.x,
        t.depth
    );
    assert!((t.value / p0 - want).abs() < 1e-12, "{t:?}");
    assert!((t.x - 1.0).abs() < 1e-9 && t.depth == 0.0, "{t:?}");
}

/// rules well beyond the refined ones.
fn far_rule() -> FieldRule {
    FieldRule {
        beta: BetaRule {
            gauss_points: 32,
            panel_phase: 4.0,
        },
        poisson: PoissonRule {
            theta_factor: 3.0,
            degree: 40,
            moment_factor: 3,
        },
        copson: CopsonRule {
            gauss_points: 32,
            per_degree: 3.0,
        },
    }
}

fn extrema(ind: &coated_contact::fields::Indicators) -> Vec<(&'static str, Extremum)> {
    let mut v = vec![
        ("coating von Mises", ind.coating_von_mises),
        ("coating max principal", ind.coating_max_principal),
    ];
    for (name, e) in [
        ("substrate von Mises", ind.substrate_von_mises),
        ("substrate max principal", ind.substrate_max_principal),
        ("interface shear", ind.interface_shear),
    ] {
        if let Some(e) = e {
            v.push((name, e));
        }
    }
    v
}

#[test]
fn error_estimates_bound_the_error_of_far_refined_solves() {
    let mut ratios = Vec::new();
    for (m, lam) in [
        (CoatedHalfSpace::rigid_substrate(0.3).unwrap(), 2.0),
        (CoatedHalfSpace::new(2.0, 0.3, 0.28).unwrap(), 1.0),
        (CoatedHalfSpace::new(2.0, 0.3, 0.28).unwrap(), 5.0),
        (CoatedHalfSpace::new(0.33, 0.33, 0.28).unwrap(), 2.0),
    ] {
        let s = solve_normal(m, lam, &Accuracy::default()).unwrap();
        let ind = indicators(&m, lam, &s.traction(), &IndicatorOptions::default()).unwrap();
        let tight = solve_normal(
            m,
            lam,
            &Accuracy {
                tolerance: 1e-12,
                ..Accuracy::default()
            },
        )
        .unwrap();
        let far = indicators(
            &m,
            lam,
            &tight.traction(),
            &IndicatorOptions {
                rule: far_rule(),
                check_rule: far_rule(),
                step: 0.025,
                depth_step: 0.025,
                ..IndicatorOptions::default()
            },
        )
        .unwrap();
        for ((name, e), (_, f)) in extrema(&ind).into_iter().zip(extrema(&far)) {
            let err = (e.value - f.value).abs();
            println!(
                "Gamma {} a/H {lam} {name}: {:.12} at ({:.6}, {:.6}) ; far {:.12} at ({:.6}, {:.6}); error {err:.1e}, estimate {:.1e}",
                m.mu_ratio, e.value, e.x, e.depth, f.value, f.x, f.depth, e.error_estimate
            );
            // honest: the estimate bounds the error (the traction's error included)
            assert!(
                err <= e.error_estimate,
                "Gamma {} a/H {lam} {name}: error {err:.2e} > estimate {:.2e}",
                m.mu_ratio,
                e.error_estimate
            );
            // the same maximum: a shared location (a flat maximum moves by sqrt(error))
            let moved = (e.x - f.x).hypot(e.depth - f.depth);
            assert!(moved < 1e-3, "{name}: moved by {moved:.1e}");
            ratios.push(err / e.error_estimate);
        }
    }
    let worst = ratios.iter().fold(0.0f64, |a, &b| a.max(b));
    println!("true error / estimate: max {worst:.2}");
}

#[test]
fn first_yield_of_a_homogeneous_body_under_hertz_scaling() {
    // Hertz: the mean pressure grows like a; take p_m(a/H) = a/H (H fixed): the largest von
    // Mises stress 0.930061... p_m (0.62004 p0) reaches Y at a/H = Y/0.930061...; with H
    // below 0.48 a it sits in the "substrate" (same material below the fictitious interface)
    let nu = 0.3;
    let m = CoatedHalfSpace::homogeneous(nu).unwrap();
    let (_, vm_ref) = huber_axis_von_mises_max(nu);
    let per_mean = 1.5 * vm_ref;
    for (y, layer) in [(1.0, Layer::Coating), (4.0, Layer::Substrate)] {
        let fy = first_yield(
            &m,
            y,
            y,
            &|lam: f64| lam,
            (0.2, 10.0),
            &Accuracy::default(),
            &IndicatorOptions::default(),
        )
        .unwrap();
        let want = y / per_mean;
        println!(
            "first yield at Y = {y}: a/H = {:.10} (Hertz: {want:.10}) in the {:?} at z/a = {:.4}",
            fy.a_over_h, fy.layer, fy.at.depth
        );
        assert!((fy.a_over_h - want).abs() < 1e-8 * want, "{fy:?}");
        assert_eq!(fy.layer, layer);
    }
}

#[test]
fn bad_input_is_refused() {
    let m = CoatedHalfSpace::homogeneous(0.3).unwrap();
    let t = SurfaceTraction::hertz();
    for o in [
        IndicatorOptions {
            radius: 0.0,
            ..IndicatorOptions::default()
        },
        IndicatorOptions {
            step: f64::NAN,
            ..IndicatorOptions::default()
        },
    ] {
        assert!(indicators(&m, 1.0, &t, &o).is_err());
    }
    assert!(indicators(&m, -1.0, &t, &IndicatorOptions::default()).is_err());
    // the no-slip shear is singular at the edge: refused with an explanation
    let s =
        coated_contact::tangential::solve_tangential(m, 1.0, &coated_contact::Accuracy::default())
            .unwrap();
    let e = indicators(&m, 1.0, &s.traction(), &IndicatorOptions::default()).unwrap_err();
    println!("no-slip traction refused: {e}");
}
