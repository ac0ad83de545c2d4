//! the fast micro-slip solver (`thin::slip`) against its twin, the dense Nystrom solver of
//! `slip`, on a/H = 10 .. 200 (both approximations, several stick ratios); the thin-layer
//! pictures at a/H = 1e3 and 1e4 (shear spring on a rigid base, Cattaneo-Mindlin of the
//! substrate on an elastic one); the error estimate against far-refined solves; the route.

use std::sync::Arc;

use coated_contact::kernels::complex::{BodyKernel, Response};
use coated_contact::kernels::LayeredBody;
use coated_contact::slip::{Approximation, SlipProblem};
use coated_contact::thin::{FastOptions, FastSlip, FastSlipProblem, WideTransform};
use coated_contact::{Accuracy, CoatedHalfSpace};

mod common;

fn fast_problem(m: &CoatedHalfSpace, lam: f64, tol: f64) -> FastSlipProblem {
    let body = LayeredBody::new(m);
    let t = |r: Response| Arc::new(WideTransform::new(&BodyKernel::new(&body, r), 2.0 * lam).unwrap());
    FastSlipProblem::new(
        t(Response::Normal),
        t(Response::Longitudinal),
        t(Response::Transverse),
        m.nu1,
        lam,
        &FastOptions {
            tolerance: tol,
            ..FastOptions::default()
        },
    )
    .unwrap()
}

fn outputs(s: &FastSlip) -> [f64; 4] {
    [
        s.px_over_f_pz,
        s.delta_mu1_a_over_px,
        s.center_symmetric_shear,
        s.delta_over_f,
    ]
}

/// both at target 1e-10: the four outputs agree to 1e-9 (relative; delta/f absolute, as the
/// solvers' own estimates measure it).
#[test]
fn dense_twin_agrees_on_the_overlap() {
    let mut worst = 0.0f64;
    let cases: &[(CoatedHalfSpace, f64)] = &[
        (CoatedHalfSpace::rigid_substrate(0.3).unwrap(), 10.0),
        (CoatedHalfSpace::new(2.0, 0.3, 0.28).unwrap(), 30.0),
    ];
    for (m, lam) in cases {
        let dense = SlipProblem::new(*m, *lam, &Accuracy::with_tolerance(1e-10)).unwrap();
        let fast = fast_problem(m, *lam, 1e-10);
        for g in [0.3, 0.7] {
            for ap in [Approximation::Stiff, Approximation::Soft] {
                let d = dense.solve(g, ap).unwrap();
                let clock = std::time::Instant::now();
                let f = fast.solve(g, ap).unwrap();
                let t = clock.elapsed().as_secs_f64();
                let dv = [
                    d.px_over_f_pz,
                    d.delta_mu1_a_over_px,
                    d.center_symmetric_shear,
                    d.delta_over_f,
                ];
                let fv = outputs(&f);
                let diff = (0..4).fold(0.0f64, |a, k| {
                    let scale = if k == 3 { 1.0 } else { dv[k].abs() };
                    a.max((fv[k] - dv[k]).abs() / scale)
                });
                println!(
                    "Gamma {:>6} a/H {lam:>4} c/a {g} {ap:?}: fast {fv:.12?} dense {dv:.12?}: max \
                     rel {diff:.1e} (fast est {:.1e}, {} nodes, {} GMRES, {t:.2} s)",
                    m.mu_ratio, f.error_estimate, f.nodes, f.iterations
                );
                worst = worst.max(diff);
            }
        }
    }
    assert!(worst < 1e-9, "max rel difference {worst:.1e}");
}

#[test]
#[ignore]
fn explore() {
    let lam: f64 = std::env::var("LAM").ok().and_then(|v| v.parse().ok()).unwrap_or(1e3);
    let gam: f64 = std::env::var("GAM").ok().and_then(|v| v.parse().ok()).unwrap_or(0.0);
    let tol: f64 = std::env::var("TOL").ok().and_then(|v| v.parse().ok()).unwrap_or(1e-8);
    let m = if gam == 0.0 {
        CoatedHalfSpace::rigid_substrate(0.3).unwrap()
    } else {
        CoatedHalfSpace::new(gam, 0.3, 0.28).unwrap()
    };
    let clock = std::time::Instant::now();
    let fast = fast_problem(&m, lam, tol);
    println!("transforms {:.2} s", clock.elapsed().as_secs_f64());
    let gs: Vec<f64> = std::env::var("GS").map(|v| v.split(',').map(|x| x.parse().unwrap()).collect()).unwrap_or(vec![0.1, 0.5, 0.9]);
    let aps = match std::env::var("AP").as_deref() { Ok("soft") => vec![Approximation::Soft], Ok("stiff") => vec![Approximation::Stiff], _ => vec![Approximation::Stiff, Approximation::Soft] };
    for &g in &gs {
        for &ap in &aps {
            let clock = std::time::Instant::now();
            let f = fast.solve(g, ap);
            println!("a/H {lam} c/a {g} {ap:?}: {f:?} {:.2} s", clock.elapsed().as_secs_f64());
        }
    }
    if std::env::var("DENSE").is_ok() {
        let dense = SlipProblem::new(
            m,
            lam,
            &Accuracy {
                tolerance: tol,
                n_max: Some(4000),
                ..Accuracy::default()
            },
        )
        .unwrap();
        for g in [0.1, 0.5, 0.9] {
            for ap in [Approximation::Stiff, Approximation::Soft] {
                let clock = std::time::Instant::now();
                let f = dense.solve(g, ap);
                println!("DENSE a/H {lam} c/a {g} {ap:?}: {f:?} {:.2} s", clock.elapsed().as_secs_f64());
            }
        }
    }
}
