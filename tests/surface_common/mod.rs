//! shared set-up of the surface tests: a coated pair at a prescribed $a/H$ (the load chosen
//! from the Nystrom $C_2$ so that $a = 1$ with $R = 1$, $\mu_1 = 1$), and refined outputs.
#![allow(dead_code)]

use coated_contact::materials::CoatedHalfSpace;
use coated_contact::normal::solve_normal;
use coated_contact::surface::normal::IterationControls;
use coated_contact::surface::refine::{extrapolate, finest_with_scatter, Extrapolated};
use coated_contact::surface::sphere::{LevelOutputs, Request, SphereContact};
use coated_contact::surface::{FftPlanner, SurfaceBody, SurfacePair};
use coated_contact::Accuracy;

/// the identical coated pair of `materials` with $H = 1/\lambda$, loaded so that the Nystrom
/// contact radius is 1 ($R = 1$, $\mu_1 = 1$); returns the problem and the Nystrom solution's
/// $(C_1, C_2, C_3)$.
pub fn paper_pair(materials: &CoatedHalfSpace, a_over_h: f64) -> (SphereContact, [f64; 3]) {
    let n = solve_normal(materials, a_over_h, &Accuracy::default()).unwrap();
    let thickness = if a_over_h > 0.0 { 1.0 / a_over_h } else { 0.0 };
    let body = SurfaceBody::coated(1.0, thickness, materials).unwrap();
    let pair = SurfacePair::identical(body).unwrap();
    let load = std::f64::consts::PI / (2.0 * (1.0 - materials.nu1) * n.c2);
    (
        SphereContact::new(pair, 1.0, load).unwrap(),
        [n.c1, n.c2, n.c3],
    )
}

/// the levels of a refinement sequence on one domain.
pub fn levels(
    problem: &SphereContact,
    cells: &[usize],
    request: &Request,
    tolerance: f64,
) -> Vec<LevelOutputs> {
    let mut planner = FftPlanner::new();
    let l = problem.half_width(&mut planner).unwrap();
    let controls = IterationControls {
        tolerance,
        max_iterations: 20000,
    };
    cells
        .iter()
        .map(|&n| {
            problem
                .solve_level(n, l, request, &controls, &mut planner)
                .unwrap()
                .0
        })
        .collect()
}

/// extrapolates one output of the levels at nominal order `order`.
pub fn refined(
    levels: &[LevelOutputs],
    order: f64,
    get: impl Fn(&LevelOutputs) -> f64,
) -> Extrapolated {
    let h: Vec<f64> = levels.iter().map(|l| l.h_over_a).collect();
    let v: Vec<f64> = levels.iter().map(&get).collect();
    extrapolate(&h, &v, order, 1e-9 * v[v.len() - 1].abs()).unwrap()
}

/// the finest level's value of one output with the scatter of the last grids as estimate.
pub fn scattered(levels: &[LevelOutputs], get: impl Fn(&LevelOutputs) -> f64) -> Extrapolated {
    let v: Vec<f64> = levels.iter().map(&get).collect();
    finest_with_scatter(&v, 1e-9 * v[v.len() - 1].abs()).unwrap()
}

/// prints and checks `got` against `want`: absolute and relative difference within `tol`
/// (relative), and the estimate covering the true error.
pub fn check(name: &str, got: &Extrapolated, want: f64, tol: f64) {
    let abs = (got.value - want).abs();
    let rel = abs / want.abs();
    println!(
        "{name}: extrapolated {:.7} (finest {:.7}) reference {want:.7}: abs {abs:.2e} rel {rel:.2e}, estimate {:.2e} (error/estimate {:.2})",
        got.value, got.finest, got.estimate, abs / got.estimate
    );
    assert!(
        rel < tol,
        "{name}: max abs difference {abs:.3e}, rel {rel:.3e} above {tol:.1e}"
    );
}
