//! the paper's coefficients on grid sequences: $C_1, C_2, C_3$ (Tables 1-2) and the no-slip
//! compliance $C_x\mu_1a$ (Table 3) of two identical coated spheres, from the surface solver
//! alone (the `--method surface` of `coated-contact coefficients`).
//!
//! the pair has $R = 1$, $\mu_1 = 1$, $H = 1/\lambda$ ($\lambda = a/H$); the load is the one the
//! axisymmetric solution gives for $a = 1$ (only to place the contact: every output uses the
//! grid's own contact radius $a_g$, fitted to the pressure's projections,
//! [`super::sphere::contact_radius`]), so the coefficients belong to $a_g/H = \lambda a_g$, within
//! about $10^{-5}$ of $\lambda$ (a shift that moves them by less than $10^{-5}$ of their value).
//! $C_1 = \delta/a_g^2$, $C_2 = \pi a_g^3/(2(1-\nu_1)P_z)$, $C_3 = p_{\max}\pi a_g^2/P_z$ (the largest
//! cell pressure), $C_x\mu_1a = \delta_x a_g/P_x$ under full stick.
//!
//! accuracy ([`super::refine`]): the approach and the peak pressure converge like $h^2$ and are
//! Richardson-extrapolated over the finest grids; the fitted radius carries the staircase
//! noise of the contact edge ($2\cdot10^{-5}$ at 255 cells, not monotone), so the finest grid's
//! value is used with its scatter as estimate (and a floor of $0.02h$, the fit's measured
//! bias); the full-stick compliance, whose traction has an inverse-square-root edge on a
//! staircase boundary, converges irregularly like $h$: a least-squares fit of
//! $v_0 + c\,h$ over the finest grids with its spread as estimate
//! ([`super::refine::fit_extrapolate`]).

use crate::error::{Error, Result};
use crate::materials::CoatedHalfSpace;
use crate::normal::solve_normal;
use crate::Accuracy;

use super::normal::IterationControls;
use super::refine::{extrapolate, finest_with_scatter, fit_extrapolate, Extrapolated};
use super::sphere::{LevelOutputs, Request, SphereContact};
use super::{FftPlanner, SurfaceBody, SurfacePair};

/// cells per side of the grid sequence (the contact diameter spans about 0.9 of the side).
pub const CELLS: [usize; 5] = [63, 91, 127, 181, 255];

/// the no-slip compliance from the grids.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SurfaceCompliance {
    /// $C_x\mu_1a$.
    pub compliance: f64,
    /// relative error estimate.
    pub error_estimate: f64,
    /// operator products of the finest full-stick solve.
    pub iterations: usize,
}

/// the coefficients from the grids.
#[derive(Debug, Clone, PartialEq)]
pub struct SurfaceCoefficients {
    /// $C_1$.
    pub c1: f64,
    /// $C_2$.
    pub c2: f64,
    /// $C_3$.
    pub c3: f64,
    /// $r/a$ of the largest cell pressure (to within one cell).
    pub peak_location: f64,
    /// the largest relative error estimate of the three.
    pub error_estimate: f64,
    /// relative estimates of $C_1, C_2, C_3$.
    pub estimates: [f64; 3],
    /// cells across the contact diameter on the finest grid ($2a_g/h$, rounded).
    pub cells_across: usize,
    /// the no-slip compliance, when asked for.
    pub tangential: Option<SurfaceCompliance>,
    /// every grid's outputs, coarse to fine.
    pub levels: Vec<LevelOutputs>,
}

fn relative(e: &Extrapolated) -> f64 {
    e.estimate / e.value.abs().max(f64::MIN_POSITIVE)
}

/// the coefficients of the identical pair of `materials` at `a_over_h` on the grids of
/// [`CELLS`]; `tangential` adds the full-stick compliance.
pub fn surface_coefficients(
    materials: &CoatedHalfSpace,
    a_over_h: f64,
    tangential: bool,
) -> Result<SurfaceCoefficients> {
    if !(a_over_h.is_finite() && (0.0..=100.0).contains(&a_over_h)) {
        return Err(Error::invalid(
            "a_over_h",
            a_over_h,
            "a/H in [0, 100] for the surface solver (thinner coatings need more cells across \
             the layer than a grid of 255 cells has)",
        ));
    }
    let nystrom = solve_normal(materials, a_over_h, &Accuracy::default())?;
    let thickness = if a_over_h > 0.0 { 1.0 / a_over_h } else { 0.0 };
    let body = SurfaceBody::coated(1.0, thickness, materials)?;
    let pair = SurfacePair::identical(body)?;
    let nu1 = materials.nu1;
    let load = std::f64::consts::PI / (2.0 * (1.0 - nu1) * nystrom.c2);
    let problem = SphereContact::new(pair, 1.0, load)?;
    let mut planner = FftPlanner::new();
    let half_width = problem.half_width(&mut planner)?;
    let controls = IterationControls {
        tolerance: 1e-11,
        max_iterations: 20000,
    };
    let request = Request {
        stick: tangential,
        load_ratio: None,
    };
    let mut levels = Vec::new();
    let mut peak_location = 0.0;
    let mut cell_radius = Vec::new();
    for &n in &CELLS {
        let (out, fields) =
            problem.solve_level(n, half_width, &request, &controls, &mut planner)?;
        let p = &fields.normal.pressure;
        let k = (0..p.len())
            .max_by(|&i, &j| p[i].total_cmp(&p[j]))
            .unwrap_or(0);
        let (x, y) = fields.grid.centre(k);
        peak_location = x.hypot(y) / out.contact_radius;
        let cells_in = p.iter().filter(|&&v| v > 0.0).count();
        cell_radius.push((cells_in as f64 * fields.grid.cell_area() / std::f64::consts::PI).sqrt());
        levels.push(out);
    }
    let h: Vec<f64> = levels.iter().map(|l| l.h_over_a).collect();
    let series =
        |get: &dyn Fn(&LevelOutputs) -> f64| -> Vec<f64> { levels.iter().map(get).collect() };
    let h_fine = h[h.len() - 1];
    let approach = series(&|l| l.approach);
    let peak = series(&|l| l.peak_pressure);
    let radius = series(&|l| l.contact_radius);
    let d = extrapolate(&h, &approach, 2.0, 1e-9 * approach[approach.len() - 1])?;
    let pm = extrapolate(&h, &peak, 2.0, 1e-9 * peak[peak.len() - 1])?;
    let a = finest_with_scatter(&radius, 0.02 * h_fine * radius[radius.len() - 1])?;
    let (ra, rd, rp) = (relative(&a), relative(&d), relative(&pm));
    let pi = std::f64::consts::PI;
    let c1 = d.value / (a.value * a.value);
    let c2 = pi * a.value.powi(3) / (2.0 * (1.0 - nu1) * load);
    let c3 = pm.value * pi * a.value * a.value / load;
    let estimates = [rd + 2.0 * ra, 3.0 * ra, rp + 2.0 * ra];
    let error_estimate = estimates.iter().cloned().fold(0.0, f64::max);
    let tangential = if tangential {
        let v: Vec<f64> = levels
            .iter()
            .zip(&cell_radius)
            .map(|(l, &ac)| {
                l.compliance
                    .map(|c| c * ac / l.contact_radius)
                    .ok_or_else(|| {
                        Error::not_converged("full-stick compliance", "a grid returned none")
                    })
            })
            .collect::<Result<_>>()?;
        let e = fit_extrapolate(&h, &v, 1.0, 3, 1e-9 * v[v.len() - 1].abs())?;
        Some(SurfaceCompliance {
            compliance: e.value,
            error_estimate: relative(&e) + ra,
            iterations: levels[levels.len() - 1].iterations.1,
        })
    } else {
        None
    };
    for (name, v) in [
        ("C1", c1),
        ("C2", c2),
        ("C3", c3),
        ("error estimate", error_estimate),
    ] {
        if !v.is_finite() {
            return Err(Error::not_converged(
                "surface coefficients",
                format!("{name} is not finite"),
            ));
        }
    }
    Ok(SurfaceCoefficients {
        c1,
        c2,
        c3,
        peak_location,
        error_estimate,
        estimates,
        cells_across: (2.0 * a.value / h_fine).round() as usize,
        tangential,
        levels,
    })
}
