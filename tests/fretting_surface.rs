//! the fretting loop by incremental load steps of the exact surface solver (each step from the
//! tractions the previous one left), as an independent check of the Mindlin-Deresiewicz
//! superposition: exact on the grid where the vector problem is scalar ($\nu = 0$), and how far
//! the exact vector problem departs from it otherwise; the loop's energy against the
//! superposition of the axisymmetric (Nystrom) loading curves. Grids are coarse (45 cells on
//! the contact's domain, 8 steps per branch, $q^* = 0.6$); their accuracy is stated per test.

mod surface_common;

use coated_contact::fretting::surface::{surface_cycle, SurfaceCycle};
use coated_contact::fretting::LoadingCurve;
use coated_contact::limits::mindlin_deresiewicz as md;
use coated_contact::materials::CoatedHalfSpace;
use coated_contact::slip::Approximation;
use coated_contact::surface::normal::IterationControls;
use coated_contact::surface::FftPlanner;
use coated_contact::{Accuracy, Solver};
use surface_common::paper_pair;

const AMPLITUDE: f64 = 0.6;
const STEPS: usize = 8;

fn traced(m: &CoatedHalfSpace, lam: f64, cells: usize, tolerance: f64) -> SurfaceCycle {
    let (problem, _) = paper_pair(m, lam);
    let mut planner = FftPlanner::new();
    let l = problem.half_width(&mut planner).unwrap();
    let controls = IterationControls {
        tolerance,
        max_iterations: 20000,
    };
    surface_cycle(
        &problem,
        cells,
        l,
        1.0,
        AMPLITUDE,
        STEPS,
        &controls,
        &mut planner,
    )
    .unwrap()
}

/// the largest difference, over the loop's amplitude, between the traced unloading branch and
/// the superposition of the same grid's loading points; and how far each branch ends from the
/// other's start (the closure).
fn deviation(c: &SurfaceCycle) -> (f64, f64) {
    let top = c.loading.last().unwrap().1;
    let sup = c.superposed_unloading();
    let d = c
        .unloading
        .iter()
        .zip(&sup)
        .map(|(a, b)| (a.1 - b.1).abs())
        .fold(0.0, f64::max);
    let closure = (c.unloading.last().unwrap().1 + top)
        .abs()
        .max((c.reloading.last().unwrap().1 - top).abs());
    (d / top, closure / top)
}

/// Simpson's rule for the loop of `unloading`, `reloading` at the surface cycle's step loads:
/// the same quadrature as [`SurfaceCycle::energy`], so the comparison sees the grid only.
fn simpson(unloading: impl Fn(f64) -> f64, reloading: impl Fn(f64) -> f64) -> f64 {
    let m = 2 * STEPS;
    let h = 2.0 * AMPLITUDE / m as f64;
    (0..=m)
        .map(|j| {
            let q = -AMPLITUDE + h * j as f64;
            let w = if j == 0 || j == m {
                1.0
            } else if j % 2 == 1 {
                4.0
            } else {
                2.0
            };
            w * (unloading(q) - reloading(q))
        })
        .sum::<f64>()
        * h
        / 3.0
}

/// $\nu = 0$: the tangential problem is scalar (no Cerruti cross term) and the discrete
/// Coulomb problem obeys the superposition exactly: the traced unloading branch equals
/// $s_l(q^*) - 2s_l((q^*-q)/2)$ of the grid's own loading points to the solves' tolerance
/// (1e-10; measured 1e-14), the loop closes, and Coulomb's law holds on every step. The loop's
/// area against Mindlin-Deresiewicz (same Simpson rule): the grid error of 45 cells, 2e-3.
#[test]
fn scalar_problem_obeys_the_superposition_exactly() {
    let m = CoatedHalfSpace::homogeneous(0.0).unwrap();
    let c = traced(&m, 0.0, 45, 1e-10);
    let (d, closure) = deviation(&c);
    let w = c.energy().unwrap();
    let want = simpson(
        |q| md::unloading(0.0, AMPLITUDE, q),
        |q| md::reloading(0.0, AMPLITUDE, q),
    );
    let r = (w / want - 1.0).abs();
    println!(
        "nu 0, 45 cells: superposition {d:.2e}, closure {closure:.2e} (of s*), stick slip {:.1e}, \
         W {w:.8} vs MD {want:.8} (rel {r:.2e}; MD exact {:.8}), c*/a {:.4} (MD {:.4}), {} iterations",
        c.worst_stick_slip,
        md::energy_per_cycle(0.0, AMPLITUDE),
        c.stick_ratio,
        (1.0f64 - AMPLITUDE).cbrt(),
        c.iterations
    );
    assert!(
        d < 1e-10 && closure < 1e-10,
        "superposition {d:.3e}, closure {closure:.3e}"
    );
    assert!(
        c.worst_stick_slip < 1e-8,
        "stick cells slip by {:.2e}",
        c.worst_stick_slip
    );
    assert!(r < 2e-3, "W {w} vs {want}: rel {r:.3e}");
}

/// the vector problem: $\nu = 0.3$ (homogeneous) and a hard coating ($\Gamma = 2$, a/H = 1).
/// The slip direction now turns with the traction (Cerruti's cross term), which the
/// superposition ignores: the traced branch departs from it by a few $10^{-5}$ of $s^*$ (and the
/// loop closes only to that), far below the grid error. The loop's area against the
/// superposition of the Nystrom curves in both approximations (same Simpson rule): within the
/// 45-cell grid's error, 1 % (measured 2e-3 .. 5e-3).
#[test]
fn vector_problem_departs_from_the_superposition_by_little() {
    let solver = Solver::new(Accuracy::default());
    for (label, m, lam) in [
        (
            "homogeneous nu 0.3",
            CoatedHalfSpace::homogeneous(0.3).unwrap(),
            0.0,
        ),
        (
            "hard coating a/H 1",
            CoatedHalfSpace::new(2.0, 0.3, 0.28).unwrap(),
            1.0,
        ),
    ] {
        let c = traced(&m, lam, 45, 1e-10);
        let (d, closure) = deviation(&c);
        let w = c.energy().unwrap();
        println!(
            "{label}, 45 cells: superposition {d:.2e}, closure {closure:.2e} (of s*), stick slip {:.1e}, c*/a {:.4}, W {w:.8}, {} iterations",
            c.worst_stick_slip, c.stick_ratio, c.iterations
        );
        assert!(
            d < 2e-4 && closure < 2e-4,
            "{label}: superposition {d:.3e}, closure {closure:.3e}"
        );
        assert!(
            d > 1e-7,
            "{label}: the vector problem should depart from the scalar superposition"
        );
        for ap in [Approximation::Stiff, Approximation::Soft] {
            let curve = LoadingCurve::new(&solver, m, lam, ap).unwrap();
            let cy = curve.cycle(AMPLITUDE).unwrap();
            let want = simpson(|q| cy.unloading(q), |q| cy.reloading(q));
            let r = (w / want - 1.0).abs();
            println!(
                "  {ap:?}: W {want:.8} (exact {:.8}), surface rel {r:.2e}",
                cy.energy_per_cycle()
            );
            assert!(r < 1e-2, "{label} {ap:?}: W {w} vs {want}: rel {r:.3e}");
        }
    }
}
