//! the fast normal solver (`thin::normal`) against its twin, the dense Nystrom solver, on the
//! overlap a/H = 10 .. 200; against the thin-layer asymptotics at a/H = 1e3 and 1e4 (Winkler
//! with its first-order edge correction measured by Richardson extrapolation of dense solves,
//! and the substrate's Hertz contact); hard cases; the memory budget and the route.

use coated_contact::kernels::complex::{BodyKernel, Response};
use coated_contact::kernels::LayeredBody;
use coated_contact::limits::hertz::substrate_coefficients;
use coated_contact::limits::thin_layer::winkler_coefficients;
use coated_contact::normal::solve_normal;
use coated_contact::thin::route::{normal_coefficients, plan, Problem, Route};
use coated_contact::thin::{solve_normal_fast, FastNormal, FastOptions, WideTransform};
use coated_contact::transform::TransformCache;
use coated_contact::Accuracy;
use coated_contact::CoatedHalfSpace;
use coated_contact::PairCompliance;

mod common;

fn fast(m: &CoatedHalfSpace, lam: f64, tol: f64) -> FastNormal {
    let body = LayeredBody::new(m);
    let t = WideTransform::new(&BodyKernel::new(&body, Response::Normal), 2.0 * lam).unwrap();
    let o = FastOptions {
        tolerance: tol,
        ..FastOptions::default()
    };
    solve_normal_fast(&t, lam, &o).unwrap_or_else(|e| panic!("{m:?} a/H {lam}: {e}"))
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// both solvers at target 1e-10 (floor 100 eps (1 + a/H) <= 4.5e-12): C1, C2, C3 agree to 1e-9
/// relative (the brief's criterion; the measured differences are printed).
#[test]
fn dense_twin_agrees_on_the_overlap() {
    let pairs = [
        CoatedHalfSpace::rigid_substrate(0.3).unwrap(),
        CoatedHalfSpace::new(1e-3, 0.3, 0.3).unwrap(),
        CoatedHalfSpace::new(2.0, 0.3, 0.28).unwrap(),
        CoatedHalfSpace::new(1e3, 0.3, 0.3).unwrap(),
    ];
    let mut worst = 0.0f64;
    for m in pairs {
        for lam in [10.0, 30.0, 100.0, 200.0] {
            let f = fast(&m, lam, 1e-10);
            let d = solve_normal(
                m,
                lam,
                &Accuracy {
                    tolerance: 1e-10,
                    ..Accuracy::default()
                },
            )
            .unwrap();
            let diffs = [
                (f.c1 - d.c1).abs(),
                (f.c2 - d.c2).abs(),
                (f.c3 - d.c3).abs(),
            ];
            let rels = [rel(f.c1, d.c1), rel(f.c2, d.c2), rel(f.c3, d.c3)];
            let r = rels.iter().fold(0.0f64, |a, &b| a.max(b));
            println!(
                "Gamma {:>6} a/H {lam:>5}: C1 {:.12} C2 {:.12} C3 {:.12}; max abs {:.1e} rel \
                 {r:.1e} (fast est {:.1e}, {} nodes, {} CG; dense est {:.1e}, {} nodes)",
                m.mu_ratio,
                f.c1,
                f.c2,
                f.c3,
                diffs.iter().fold(0.0f64, |a, &b| a.max(b)),
                f.error_estimate,
                f.nodes,
                f.iterations,
                d.error_estimate,
                d.nodes
            );
            worst = worst.max(r);
        }
    }
    assert!(worst < 1e-9, "max rel difference {worst:.1e}");
}

/// $\lambda(C_1 - 1/2)$, $\lambda(1 - C_2/C_2^W)$, $\lambda(2 - C_3)$ on a rigid base.
fn deviations(c: [f64; 3], lam: f64, nu: f64) -> [f64; 3] {
    let (_, w2, _) = winkler_coefficients(nu, lam);
    [
        lam * (c[0] - 0.5),
        lam * (1.0 - c[1] / w2),
        lam * (2.0 - c[2]),
    ]
}

/// on a rigid base $C_1 = \tfrac12 + e_1 H/a + e_2 (H/a)^2 + \dots$ (likewise $C_2$, $C_3$):
/// $e_1, e_2$ from dense solves at a/H = 20, 40, 80 (quadratic fit in H/a, i.e. two Richardson
/// steps); the fast solves at a/H = 1e3 and 1e4 must match $e_1 + e_2 H/a$ within the fit's
/// uncertainty (the change from the linear to the quadratic fit) plus their own error times
/// a/H.
#[test]
fn rigid_base_is_winkler_with_its_edge_correction() {
    let nu = 0.3;
    let m = CoatedHalfSpace::rigid_substrate(nu).unwrap();
    let lams = [20.0, 40.0, 80.0];
    let devs: Vec<[f64; 3]> = lams
        .iter()
        .map(|&lam| {
            let d = solve_normal(
                m,
                lam,
                &Accuracy {
                    tolerance: 1e-11,
                    ..Accuracy::default()
                },
            )
            .unwrap();
            deviations([d.c1, d.c2, d.c3], lam, nu)
        })
        .collect();
    let names = ["C1 - 1/2", "1 - C2/C2_Winkler", "2 - C3"];
    for (q, name) in names.iter().enumerate() {
        let y = [devs[0][q], devs[1][q], devs[2][q]];
        let (e1, e2, e1_lin) = common::richardson(lams, y);
        let uncertainty = (e1 - e1_lin).abs();
        println!(
            "{name}: edge coefficient e1 = {e1:.6} (linear Richardson {e1_lin:.6}), e2 = {e2:.4}, \
             uncertainty {uncertainty:.1e}"
        );
        for lam in [1e3, 1e4] {
            let f = fast(&m, lam, 1e-9);
            let dev = deviations([f.c1, f.c2, f.c3], lam, nu)[q];
            let pred = e1 + e2 / lam;
            let own = lam * 2.0 * f.error_estimate * 2.0;
            println!(
                "  a/H {lam}: fast {dev:.7}, predicted {pred:.7}, difference {:.1e} (bound \
                 {:.1e}; fast est {:.1e}, {} nodes)",
                (dev - pred).abs(),
                uncertainty + own,
                f.error_estimate,
                f.nodes
            );
            assert!(
                (dev - pred).abs() <= uncertainty + own,
                "{name} at a/H {lam}: {dev} vs {pred}"
            );
        }
    }
}

/// with an elastic substrate the pair tends to the substrate's Hertz contact; the deviations
/// at a/H = 1e3 and 1e4 shrink at the observed first-order rate (ratio about 10; measured and
/// printed, bounded to [5, 20] per decade).
#[test]
fn elastic_substrate_tends_to_its_hertz_contact() {
    for m in [
        CoatedHalfSpace::new(2.0, 0.3, 0.28).unwrap(),
        CoatedHalfSpace::new(0.33, 0.33, 0.28).unwrap(),
    ] {
        let (h1, h2, h3) = substrate_coefficients(m.mu_ratio, m.nu1, m.nu0);
        let dev = |lam: f64| {
            let f = fast(&m, lam, 1e-8);
            [rel(f.c1, h1), rel(f.c2, h2), rel(f.c3, h3)]
        };
        let (a, b) = (dev(1e3), dev(1e4));
        for q in 0..3 {
            let ratio = a[q] / b[q];
            println!(
                "Gamma {}: C{} deviation from substrate Hertz {:.3e} (1e3), {:.3e} (1e4), \
                 ratio {ratio:.2}",
                m.mu_ratio,
                q + 1,
                a[q],
                b[q]
            );
            assert!((5.0..20.0).contains(&ratio), "ratio {ratio}");
        }
    }
}

/// soft (Gamma 1e-3) and stiff (1e3) layers and nu1 = 0.499 at a/H = 1e3: finite, converged,
/// physically ordered (C2 grows with Gamma), no panic.
#[test]
fn hard_cases_stay_stable() {
    let mut prev = 0.0;
    for m in [
        CoatedHalfSpace::rigid_substrate(0.499).unwrap(),
        CoatedHalfSpace::new(1e-3, 0.499, 0.3).unwrap(),
        CoatedHalfSpace::new(1e-3, 0.3, 0.3).unwrap(),
        CoatedHalfSpace::new(1.0, 0.3, 0.2).unwrap(),
        CoatedHalfSpace::new(1e3, 0.3, 0.3).unwrap(),
        CoatedHalfSpace::new(1e3, 0.0, 0.499).unwrap(),
    ] {
        let f = fast(&m, 1e3, 1e-8);
        println!(
            "{m:?}: C1 {:.10} C2 {:.10e} C3 {:.10} est {:.1e} CG {}",
            f.c1, f.c2, f.c3, f.error_estimate, f.iterations
        );
        assert!(f.c1.is_finite() && f.c2 > 0.0 && f.c3 > 0.0 && f.error_estimate <= 1e-8);
        if m.nu1 == 0.3 {
            assert!(f.c2 > prev, "C2 grows with Gamma");
            prev = f.c2;
        }
    }
}

/// a request beyond the memory budget is refused before allocating, naming the input and
/// the limit; the route is dense below a/H = 30 and fast above, with its name.
#[test]
fn budget_and_route() {
    let m = CoatedHalfSpace::rigid_substrate(0.3).unwrap();
    let tight = FastOptions {
        memory_budget: 1 << 20,
        ..FastOptions::default()
    };
    let clock = std::time::Instant::now();
    let cache = TransformCache::new();
    let pair = PairCompliance::identical(&m);
    let tight_acc = Accuracy {
        memory_budget: 1 << 20,
        ..Accuracy::default()
    };
    let e = normal_coefficients(&cache, &pair, 1e4, &tight_acc)
        .unwrap_err()
        .to_string();
    println!("refusal in {:.3} s: {e}", clock.elapsed().as_secs_f64());
    assert!(
        e.contains("a_over_h") && e.contains("memory budget of 1 MB"),
        "{e}"
    );
    let body = LayeredBody::new(&m);
    let t = WideTransform::new(&BodyKernel::new(&body, Response::Normal), 2e4).unwrap();
    let e = solve_normal_fast(&t, 1e4, &tight).unwrap_err().to_string();
    assert!(e.contains("a_over_h") && e.contains("memory budget"), "{e}");
    let o = FastOptions::default();
    assert_eq!(plan(Problem::Normal, 5.0, &o).unwrap().route, Route::Dense);
    let p = plan(Problem::Normal, 1e3, &o).unwrap();
    assert_eq!(p.route, Route::Fast);
    assert!(p.name.starts_with("fast:"), "{}", p.name);
    let acc = Accuracy::default();
    let (c, p) = normal_coefficients(&cache, &pair, 50.0, &acc).unwrap();
    println!("a/H 50: {} -> C1 {:.10}", p.name, c.c1);
    assert!(
        normal_coefficients(&cache, &pair, f64::NAN, &acc).is_err()
            && normal_coefficients(&cache, &pair, -1.0, &acc).is_err()
    );
    assert!(
        solve_normal_fast(&t, 2e4, &o).is_err(),
        "range of the transform"
    );
}

/// the estimate is the measured error: at targets 1e-4, 1e-6, 1e-8 the true error against a
/// far-refined solve (fast at 1e-11) is below the target and within a factor 10 of the
/// estimate, or the estimate sits at the rounding floor (a bound only).
#[test]
fn estimates_are_the_true_error() {
    let mut measured = 0;
    for (m, lam) in [
        (CoatedHalfSpace::rigid_substrate(0.3).unwrap(), 100.0),
        (CoatedHalfSpace::new(2.0, 0.3, 0.28).unwrap(), 300.0),
        (CoatedHalfSpace::new(1e3, 0.3, 0.3).unwrap(), 60.0),
    ] {
        let r = fast(&m, lam, 1e-11);
        let floor = coated_contact::normal::rounding_floor(lam);
        for tol in [1e-4, 1e-6, 1e-8] {
            let s = fast(&m, lam, tol);
            let true_err = rel(s.c1, r.c1).max(rel(s.c2, r.c2)).max(rel(s.c3, r.c3));
            let ratio = true_err / s.error_estimate;
            println!(
                "Gamma {} a/H {lam} target {tol:.0e}: estimate {:.2e}, true error {true_err:.2e}, \
                 ratio {ratio:.2}, {} nodes",
                m.mu_ratio, s.error_estimate, s.nodes
            );
            assert!(true_err <= tol && s.error_estimate <= tol);
            assert!(
                true_err <= 10.0 * s.error_estimate.max(floor),
                "understated"
            );
            if ratio >= 0.1 {
                measured += 1;
            } else {
                assert!(
                    s.error_estimate <= 10.0 * floor || true_err < 10.0 * r.error_estimate,
                    "overstated: ratio {ratio}"
                );
            }
        }
    }
    assert!(measured >= 3, "only {measured} estimates were measurable");
}
