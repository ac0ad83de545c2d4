//! the fast no-slip tangential solver (`thin::tangential`) against its twin, the dense
//! Nystrom solver, on a/H = 10 .. 100; against the shear spring on a rigid base (with its
//! first-order edge coefficient from Richardson extrapolation of dense solves) and the
//! substrate's Mindlin compliance at a/H = 1e3 and 1e4; hard cases.

use coated_contact::kernels::complex::{BodyKernel, Response};
use coated_contact::kernels::LayeredBody;
use coated_contact::tangential::solve_tangential;
use coated_contact::thin::route::{plan, tangential_compliance, Problem, Route};
use coated_contact::thin::{
    solve_tangential_fast, FastOptions, FastTangential, TangentialTransforms, WideTransform,
};
use coated_contact::Accuracy;
use coated_contact::CoatedHalfSpace;
use std::f64::consts::PI;

mod common;

fn fast(m: &CoatedHalfSpace, lam: f64, tol: f64) -> FastTangential {
    let body = LayeredBody::new(m);
    let fl =
        WideTransform::new(&BodyKernel::new(&body, Response::Longitudinal), 2.0 * lam).unwrap();
    let ft = WideTransform::new(&BodyKernel::new(&body, Response::Transverse), 2.0 * lam).unwrap();
    let o = FastOptions {
        tolerance: tol,
        ..FastOptions::default()
    };
    let tr = TangentialTransforms {
        longitudinal: &fl,
        transverse: &ft,
    };
    solve_tangential_fast(&tr, m.nu1, lam, &o).unwrap_or_else(|e| panic!("{m:?} a/H {lam}: {e}"))
}

fn dense(m: &CoatedHalfSpace, lam: f64, tol: f64) -> f64 {
    solve_tangential(
        m,
        lam,
        &Accuracy {
            tolerance: tol,
            ..Accuracy::default()
        },
    )
    .unwrap()
    .compliance
}

/// both at target 1e-10: the compliance agrees to 1e-9 relative.
#[test]
fn dense_twin_agrees_on_the_overlap() {
    let mut worst = 0.0f64;
    for m in [
        CoatedHalfSpace::rigid_substrate(0.3).unwrap(),
        CoatedHalfSpace::new(1e-3, 0.3, 0.3).unwrap(),
        CoatedHalfSpace::new(0.33, 0.33, 0.28).unwrap(),
        CoatedHalfSpace::new(2.0, 0.3, 0.28).unwrap(),
        CoatedHalfSpace::new(1e3, 0.3, 0.3).unwrap(),
    ] {
        for lam in [10.0, 30.0, 100.0] {
            let f = fast(&m, lam, 1e-10);
            let d = dense(&m, lam, 1e-10);
            let r = (f.compliance - d).abs() / d;
            println!(
                "Gamma {:>6} a/H {lam:>4}: fast {:.12} dense {d:.12}: abs {:.1e} rel {r:.1e} \
                 (fast est {:.1e}, {} nodes, {} GMRES)",
                m.mu_ratio,
                f.compliance,
                (f.compliance - d).abs(),
                f.error_estimate,
                f.nodes,
                f.iterations
            );
            worst = worst.max(r);
        }
    }
    assert!(worst < 1e-9, "max rel difference {worst:.1e}");
}

/// on a rigid base $C_x\mu_1a = \frac2\pi\frac Ha[1 - s_1 H/a - s_2 (H/a)^2 \dots]$: $s_1, s_2$
/// from dense solves at a/H = 20, 40, 80 (quadratic fit); the fast solves at 1e3 and 1e4
/// match $s_1 + s_2 H/a$ within the fit's uncertainty plus their own error times a/H.
#[test]
fn rigid_base_is_the_shear_spring_with_its_edge_correction() {
    let m = CoatedHalfSpace::rigid_substrate(0.3).unwrap();
    let dev = |c: f64, lam: f64| lam * (1.0 - c * PI * lam / 2.0);
    let lams = [20.0, 40.0, 80.0];
    let y = lams.map(|l| dev(dense(&m, l, 1e-11), l));
    let (s1, s2, lin) = common::richardson(lams, y);
    let uncertainty = (s1 - lin).abs();
    println!(
        "shear spring edge coefficient s1 = {s1:.6} (linear Richardson {lin:.6}), s2 = {s2:.4}"
    );
    for (lam, tol) in [(1e3, 1e-9), (1e4, 1e-9)] {
        let f = fast(&m, lam, tol);
        let d = dev(f.compliance, lam);
        let pred = s1 + s2 / lam;
        let own = 2.0 * lam * f.error_estimate * 2.0;
        println!(
            "  a/H {lam}: fast {d:.7}, predicted {pred:.7}, difference {:.1e} (bound {:.1e}; est \
             {:.1e}, {} nodes, {} GMRES)",
            (d - pred).abs(),
            uncertainty + own,
            f.error_estimate,
            f.nodes,
            f.iterations
        );
        assert!(
            (d - pred).abs() <= uncertainty + own,
            "a/H {lam}: {d} vs {pred}"
        );
    }
}

/// with an elastic substrate the compliance tends to the substrate's Mindlin value
/// $\Gamma(2-\nu_0)/4$; the deviation shrinks like $(H/a)\ln(a/H)$ (ratio about 7.5 per decade
/// from 1e3 to 1e4; bounded to [5, 12]).
#[test]
fn elastic_substrate_tends_to_its_mindlin_compliance() {
    let m = CoatedHalfSpace::new(2.0, 0.3, 0.28).unwrap();
    let limit = m.mu_ratio * (2.0 - m.nu0) / 4.0;
    let a = (fast(&m, 1e3, 1e-8).compliance - limit).abs() / limit;
    let b = (fast(&m, 1e4, 1e-8).compliance - limit).abs() / limit;
    println!(
        "deviation from substrate Mindlin {a:.3e} (1e3), {b:.3e} (1e4), ratio {:.2}",
        a / b
    );
    assert!((5.0..12.0).contains(&(a / b)), "ratio {}", a / b);
}

/// soft and stiff layers and nu1 = 0.499 at a/H = 300: finite, converged; the route names.
#[test]
fn hard_cases_and_route() {
    for m in [
        CoatedHalfSpace::rigid_substrate(0.499).unwrap(),
        CoatedHalfSpace::new(1e-3, 0.45, 0.3).unwrap(),
        CoatedHalfSpace::new(1e3, 0.3, 0.3).unwrap(),
        CoatedHalfSpace::new(1e3, 0.0, 0.49).unwrap(),
    ] {
        let f = fast(&m, 300.0, 1e-8);
        println!(
            "{m:?}: compliance {:.10e} est {:.1e} GMRES {}",
            f.compliance, f.error_estimate, f.iterations
        );
        assert!(f.compliance.is_finite() && f.compliance > 0.0 && f.error_estimate <= 1e-8);
    }
    let o = FastOptions::default();
    assert_eq!(
        plan(Problem::Tangential, 5.0, &o).unwrap().route,
        Route::Dense
    );
    let (t, p) = tangential_compliance(
        &coated_contact::transform::TransformCache::new(),
        &coated_contact::PairCompliance::identical(&CoatedHalfSpace::rigid_substrate(0.3).unwrap()),
        60.0,
        &coated_contact::Accuracy::default(),
    )
    .unwrap();
    println!(
        "a/H 60: {} -> {:.10} (est {:.1e})",
        p.name, t.compliance, t.error_estimate
    );
    assert!(p.name.contains("GMRES") && t.error_estimate <= 1e-8);
}
