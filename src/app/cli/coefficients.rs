//! `coated-contact coefficients`: the dimensionless answers for two identical coated spheres.

use clap::ValueEnum;
use serde::Serialize;

use super::fretting::{FrettingArgs, FrettingJson};
use super::parse;
use crate::error::{Error, Result};
use crate::materials::CoatedHalfSpace;
use crate::normal::Method;
use crate::slip::{Approximation, LoadState, SlipProblem};
use crate::surface::coefficients::surface_coefficients;
use crate::surface::exact::{Refinement, SlipGrids};
use crate::thin::route::{NormalCoefficients, TangentialCompliance};
use crate::{Accuracy, Solver};

/// the micro-slip approximations of `--approx`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum ApproxArg {
    /// B: the friction law exact in the slip annulus.
    #[value(alias = "b")]
    Soft,
    /// A: no slip exact in the stick circle.
    #[value(alias = "a")]
    Stiff,
    /// the exact solution: the vector Coulomb law on a grid (surface solver, needs
    /// --load-ratio).
    Exact,
}

impl ApproxArg {
    /// the approximation of the axisymmetric slip solvers (`None` for exact).
    pub fn model(self) -> Option<Approximation> {
        match self {
            ApproxArg::Soft => Some(Approximation::Soft),
            ApproxArg::Stiff => Some(Approximation::Stiff),
            ApproxArg::Exact => None,
        }
    }
}

/// the discretisations of `--method`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum MethodArg {
    /// Gauss-Legendre Nystrom.
    Nystrom,
    /// Chebyshev-Galerkin.
    Galerkin,
    /// the surface solver: piecewise-constant tractions on grids of 63..255 cells per side,
    /// extrapolated (normal and no-slip problems).
    Surface,
}

/// arguments of `coefficients`.
#[derive(Debug, clap::Args)]
pub struct CoefficientsArgs {
    /// Gamma = mu1/mu0, layer over substrate shear modulus (0: rigid substrate).
    #[arg(long = "mu-ratio", allow_hyphen_values = true, value_parser = parse::mu_ratio)]
    pub mu_ratio: f64,
    /// Poisson ratio of the layer, in (-1, 0.5).
    #[arg(long, allow_hyphen_values = true, value_parser = parse::poisson)]
    pub nu1: f64,
    /// Poisson ratio of the substrate, in (-1, 0.5) (not needed when --mu-ratio is 0).
    #[arg(long, allow_hyphen_values = true, value_parser = parse::poisson)]
    pub nu0: Option<f64>,
    /// a/H, contact radius over layer thickness (>= 0).
    #[arg(long = "a-over-h", allow_hyphen_values = true, value_parser = parse::non_negative)]
    pub a_over_h: f64,
    /// target relative accuracy of the coefficients, in [1e-13, 1e-2].
    #[arg(long, default_value = "1e-8", allow_hyphen_values = true, value_parser = parse::tolerance)]
    pub tolerance: f64,
    /// also solve the no-slip tangential problem (initial compliance, paper section 3).
    #[arg(long)]
    pub tangential: bool,
    /// c/a, stick circle over contact radius, in (0, 1): adds the micro-slip solution
    /// (paper section 4; implies --tangential).
    #[arg(long = "stick-ratio", allow_hyphen_values = true, value_parser = parse::unit_open)]
    pub stick_ratio: Option<f64>,
    /// P_x/(f P_z), tangential over limiting friction load, in (0, 1): adds the micro-slip
    /// solution under load control (implies --tangential).
    #[arg(long = "load-ratio", allow_hyphen_values = true, value_parser = parse::load_ratio,
          conflicts_with = "stick_ratio")]
    pub load_ratio: Option<f64>,
    /// the micro-slip approximation (exact: with --load-ratio, to a relative accuracy of
    /// max(--tolerance, 1e-3)).
    #[arg(long = "approx", value_enum, default_value = "soft")]
    pub approx: ApproxArg,
    /// discretisation of the normal and the no-slip tangential problems (the slip problem is
    /// solved by Nystrom unless --approx exact).
    #[arg(long, value_enum, default_value = "nystrom")]
    pub method: MethodArg,
    /// print one JSON object instead of a table.
    #[arg(long)]
    pub json: bool,
    /// the stresses inside (`--subsurface`, `--sliding-friction`).
    #[command(flatten)]
    pub subsurface: super::subsurface::SubsurfaceArgs,
    /// fretting cycles (--cycle-amplitude).
    #[command(flatten)]
    pub fretting: FrettingArgs,
}

/// the `normal` member of the JSON answer.
#[derive(Debug, Serialize)]
pub struct NormalJson {
    /// $C_1$.
    pub c1: f64,
    /// $C_2$.
    pub c2: f64,
    /// $C_3$.
    pub c3: f64,
    /// relative error estimate of the three.
    pub error_estimate: f64,
    /// $r/a$ of the peak pressure.
    pub peak_location: f64,
    /// Nystrom nodes or Chebyshev terms used.
    pub nodes: usize,
    /// `nystrom` or `galerkin`.
    pub method: String,
    /// the solver that ran (for `nystrom`: the dense solver, or the fast thin-coating one
    /// from a/H = 30).
    pub route: String,
}

/// the JSON answer of `coefficients`.
#[derive(Debug, Serialize)]
pub struct CoefficientsJson {
    /// echo of the inputs.
    pub mu_ratio: f64,
    /// echo.
    pub nu1: f64,
    /// echo (null for a rigid substrate).
    pub nu0: Option<f64>,
    /// echo.
    pub a_over_h: f64,
    /// the normal-contact coefficients.
    pub normal: NormalJson,
    /// the tangential no-slip result, when `--tangential` is given.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub tangential: Option<TangentialJson>,
    /// the micro-slip result, when `--stick-ratio` or `--load-ratio` is given.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub slip: Option<SlipJson>,
    /// the fretting cycle, when `--cycle-amplitude` is given.
    /// the stresses inside, when `--subsurface` is given.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub subsurface: Option<super::subsurface::SubsurfaceJson>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub fretting: Option<FrettingJson>,
}

/// the `slip` member of the JSON answer.
#[derive(Debug, Serialize)]
pub struct SlipJson {
    /// $c/a$ (exact: the area-equivalent radius $\sqrt{A_{\rm stick}/\pi}/a$).
    pub stick_ratio: f64,
    /// the stick zone's extent along the load over that across it (1 for A and B).
    pub stick_aspect: f64,
    /// `soft`, `stiff` or `exact`.
    pub approximation: &'static str,
    /// $P_x/(fP_z)$.
    pub px_over_f_pz: f64,
    /// $\Delta\mu_1 a/P_x$ (one body).
    pub delta_mu1_a_over_px: f64,
    /// $\tfrac12[\tau_{zr}^{(1)} - \tau_{z\theta}^{(1)}]$ at $r = 0$ over $P_x/(\pi a^2)$.
    pub center_symmetric_shear: f64,
    /// $\delta/f$ (0 for soft; absent for exact).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub delta_over_f: Option<f64>,
    /// relative error estimate (exact: the largest of the four outputs', the aspect's
    /// relative to 1).
    pub error_estimate: f64,
    /// exact: cells across the contact diameter on the finest grid.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub grid: Option<usize>,
    /// soft and stiff: stick-circle nodes of the returned level.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub nodes: Option<usize>,
    /// the solver that ran (the dense solver, the fast thin-coating one from a/H = 30, or the
    /// surface grid for exact).
    pub route: String,
}

/// the `tangential` member of the JSON answer.
#[derive(Debug, Serialize)]
pub struct TangentialJson {
    /// $C_x\mu_1 a = 2\Delta\mu_1 a/P_x$ (the paper's Table 3 quantity).
    pub compliance: f64,
    /// relative error estimate.
    pub error_estimate: f64,
    /// Nystrom nodes used (per unknown function).
    pub nodes: usize,
    /// the solver that ran.
    pub route: String,
}

fn finite_check(name: &str, v: f64) -> Result<f64> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(Error::not_converged(name, "the result is not finite"))
    }
}

/// the `slip` member of a solution of the approximations, solved by `route`.
pub(super) fn slip_json(r: &crate::slip::SlipSolution, route: String) -> SlipJson {
    SlipJson {
        stick_ratio: r.stick_ratio,
        stick_aspect: 1.0,
        approximation: r.approximation.name(),
        px_over_f_pz: r.px_over_f_pz,
        delta_mu1_a_over_px: r.delta_mu1_a_over_px,
        center_symmetric_shear: r.center_symmetric_shear,
        delta_over_f: Some(r.delta_over_f),
        error_estimate: r.error_estimate,
        grid: None,
        nodes: Some(r.nodes),
        route,
    }
}

use crate::surface::exact::TARGET_FLOOR as EXACT_TARGET_FLOOR;

fn slip_answer(
    args: &CoefficientsArgs,
    materials: CoatedHalfSpace,
    a_over_h: f64,
    tolerance: f64,
) -> Result<Option<SlipJson>> {
    let o = Accuracy::with_tolerance(tolerance.max(1e-12));
    let values = match (args.stick_ratio, args.load_ratio, args.approx.model()) {
        (None, None, None) => {
            return Err(Error::invalid(
                "--approx",
                "exact",
                "--approx exact with --load-ratio Q (the exact solution is load-controlled)",
            ))
        }
        (None, None, Some(_)) => return Ok(None),
        (Some(_), _, None) => {
            return Err(Error::invalid(
                "--approx",
                "exact",
                "soft or stiff with --stick-ratio (the exact stick zone is not a circle: give --load-ratio instead)",
            ))
        }
        (Some(c), _, Some(ap)) => {
            let problem = SlipProblem::new(materials, a_over_h, &o)?;
            slip_json(&problem.solve(c, ap)?, problem.plan().name.clone())
        }
        (None, Some(q), Some(ap)) => {
            let problem = SlipProblem::new(materials, a_over_h, &o)?;
            match problem.stick_ratio_for_load(q, ap)? {
                LoadState::PartialSlip(r) => slip_json(&r, problem.plan().name.clone()),
                LoadState::GrossSliding => {
                    return Err(Error::invalid(
                        "--load-ratio",
                        q,
                        "P_x/(f P_z) strictly between 0 and 1 (1 is gross sliding)",
                    ))
                }
            }
        }
        (None, Some(q), None) => {
            let normal = crate::normal::solve_normal(materials, a_over_h, &Accuracy::default())?;
            let mut grids = SlipGrids::new(&normal)?;
            let refinement = Refinement {
                target: tolerance.max(EXACT_TARGET_FLOOR),
                ..Refinement::default()
            };
            let (e, _) = grids.refine(q, &refinement)?;
            SlipJson {
                stick_ratio: e.stick_ratio,
                stick_aspect: e.stick_aspect,
                approximation: "exact",
                px_over_f_pz: e.px_over_f_pz,
                delta_mu1_a_over_px: e.delta_mu1_a_over_px,
                center_symmetric_shear: e.center_symmetric_shear,
                delta_over_f: None,
                error_estimate: e.error_estimate,
                grid: Some(e.grid),
                nodes: None,
                route: "surface grid (dc-fft), semismooth Newton, extrapolated".to_string(),
            }
        }
    };
    for v in [
        values.stick_ratio,
        values.stick_aspect,
        values.px_over_f_pz,
        values.delta_mu1_a_over_px,
        values.center_symmetric_shear,
        values.error_estimate,
    ] {
        finite_check("micro-slip output", v)?;
    }
    Ok(Some(values))
}

/// runs `coefficients`, returning the text to print.
pub fn coefficients(args: &CoefficientsArgs) -> Result<String> {
    let (mu_ratio, nu1, a_over_h, tolerance) =
        (args.mu_ratio, args.nu1, args.a_over_h, args.tolerance);
    let nu0 = if mu_ratio == 0.0 {
        None
    } else {
        Some(args.nu0.ok_or_else(|| {
            Error::invalid(
                "--nu0",
                "(missing)",
                "a finite number in (-1, 0.5); required unless --mu-ratio is 0",
            )
        })?)
    };
    let materials = CoatedHalfSpace::new(mu_ratio, nu1, nu0.unwrap_or(0.0))?;
    super::subsurface::check(args)?;
    let fretting_approx = match args.approx.model() {
        Some(ap) => ap,
        None if args.fretting.cycle_amplitude.is_some() => {
            return Err(Error::invalid(
                "--approx",
                "exact",
                "soft or stiff with --cycle-amplitude (fretting cycles use the approximations)",
            ))
        }
        None => Approximation::Soft,
    };
    let solver = Solver::new(Accuracy::with_tolerance(tolerance));
    // nothing tangential is computed unless asked for; a slip load implies it
    let want_tangential =
        args.tangential || args.stick_ratio.is_some() || args.load_ratio.is_some();
    let mut surface_cells = None;
    // Nystrom takes the route the size calls for (dense, or the fast thin-coating solver)
    let (s, route, t) = match args.method {
        MethodArg::Nystrom => {
            let (c, plan) = solver.coefficients(materials, a_over_h)?;
            (c, plan.name, None)
        }
        MethodArg::Galerkin => {
            let g = solver.normal(materials, a_over_h, Method::Galerkin)?;
            (
                NormalCoefficients::from(&g),
                "chebyshev-galerkin".to_string(),
                None,
            )
        }
        MethodArg::Surface => {
            let g = surface_coefficients(&materials, a_over_h, want_tangential)?;
            surface_cells = Some(g.cells_across);
            let c = NormalCoefficients {
                c1: g.c1,
                c2: g.c2,
                c3: g.c3,
                peak_location: g.peak_location,
                error_estimate: g.error_estimate,
                nodes: g.cells_across,
            };
            let cells = &crate::surface::coefficients::CELLS;
            let route = format!(
                "surface grid (dc-fft), {}..{} cells per side, extrapolated",
                cells[0],
                cells[cells.len() - 1]
            );
            let t = g.tangential.map(|t| {
                (
                    TangentialCompliance {
                        compliance: t.compliance,
                        error_estimate: t.error_estimate,
                        nodes: g.cells_across,
                    },
                    route.clone(),
                )
            });
            (c, route, t)
        }
    };
    for (n, v) in [("C1", s.c1), ("C2", s.c2), ("C3", s.c3)] {
        finite_check(n, v)?;
    }
    let t = if !want_tangential {
        None
    } else if t.is_some() {
        t
    } else {
        let (t, route) = match args.method {
            MethodArg::Galerkin => {
                let g = solver.tangential(materials, a_over_h, Method::Galerkin)?;
                (
                    TangentialCompliance::from(&g),
                    "chebyshev-galerkin".to_string(),
                )
            }
            _ => {
                let (t, plan) = solver.tangential_compliance(materials, a_over_h)?;
                (t, plan.name)
            }
        };
        Some((t, route))
    };
    if let Some((t, _)) = &t {
        finite_check("tangential compliance", t.compliance)?;
    }
    let slip = slip_answer(args, materials, a_over_h, tolerance)?;
    let subsurface = super::subsurface::subsurface(args, &materials, &solver)?;
    let fretting = super::fretting::fretting(
        &args.fretting,
        &materials,
        a_over_h,
        fretting_approx,
        tolerance,
    )?;
    let method_name = match args.method {
        MethodArg::Nystrom => Method::Nystrom.name(),
        MethodArg::Galerkin => Method::Galerkin.name(),
        MethodArg::Surface => "surface",
    };
    if args.json {
        let j = CoefficientsJson {
            mu_ratio,
            nu1,
            nu0,
            a_over_h,
            normal: NormalJson {
                c1: s.c1,
                c2: s.c2,
                c3: s.c3,
                error_estimate: s.error_estimate,
                peak_location: s.peak_location,
                nodes: s.nodes,
                method: method_name.to_string(),
                route: route.clone(),
            },
            tangential: t.as_ref().map(|(t, route)| TangentialJson {
                compliance: t.compliance,
                error_estimate: t.error_estimate,
                nodes: t.nodes,
                route: route.clone(),
            }),
            slip,
            subsurface,
            fretting,
        };
        Ok(serde_json::to_string_pretty(&j).unwrap_or_default())
    } else {
        let unit = match (args.method, surface_cells) {
            (MethodArg::Galerkin, _) => "Chebyshev terms".to_string(),
            (MethodArg::Surface, _) => "cells across the contact on the finest grid".to_string(),
            _ => "Nystrom nodes".to_string(),
        };
        let mut text = coefficient_table(&materials, a_over_h, &s, &format!("{unit}; {route}"));
        if let Some((t, _)) = &t {
            text.push_str(&format!(
                "\ntangential, no slip: C_x mu1 a = 2 Delta mu1 a / P_x = {:.10}   (relative error estimate {:.1e})\n",
                t.compliance, t.error_estimate
            ));
        }
        if let Some(r) = &slip {
            let given = if args.load_ratio.is_some() {
                format!("P_x/(f P_z) = {}", r.px_over_f_pz)
            } else {
                format!("c/a = {}", r.stick_ratio)
            };
            text.push_str(&format!(
                "micro-slip ({} {}), {given}:\n  P_x/(f P_z) = {:.10}\n  c/a = {:.10}{}\n  stick zone aspect (along the load over across it) = {:.6}\n  Delta mu1 a / P_x = {:.10}   (one body)\n  (1/2)[tau_zr - tau_ztheta](0) / (P_x/(pi a^2)) = {:.10}\n",
                r.approximation,
                if r.grid.is_some() { "solution" } else { "approximation" },
                r.px_over_f_pz,
                r.stick_ratio,
                if r.grid.is_some() { "   (area-equivalent radius)" } else { "" },
                r.stick_aspect,
                r.delta_mu1_a_over_px,
                r.center_symmetric_shear,
            ));
            if let Some(d) = r.delta_over_f {
                text.push_str(&format!("  delta/f = {d:.10}\n"));
            }
            if let Some(g) = r.grid {
                text.push_str(&format!(
                    "  grid: {g} cells across the contact diameter (finest)\n"
                ));
            }
            text.push_str(&format!(
                "  relative error estimate {:.1e}; {}\n",
                r.error_estimate, r.route
            ));
        }
        if let Some(sub) = &subsurface {
            text.push_str(&sub.table());
        }
        if let Some(f) = &fretting {
            text.push_str(&super::fretting::table(f));
        }
        Ok(text)
    }
}

/// a readable table of one solution; `resolution` names the unit of `s.nodes` (Nystrom nodes
/// or Chebyshev terms).
pub fn coefficient_table(
    m: &CoatedHalfSpace,
    a_over_h: f64,
    s: &NormalCoefficients,
    resolution: &str,
) -> String {
    let sub = if m.is_rigid_substrate() {
        "rigid substrate".to_string()
    } else {
        format!("nu0 = {}", m.nu0)
    };
    format!(
        "normal contact of two identical coated spheres\n\
         materials: mu1/mu0 = {}, nu1 = {}, {sub}; a/H = {}\n\
         \n\
         C1 (approach,       delta = C1 a^2/R)                     {:.10}\n\
         C2 (contact radius, a/R = C2 [2(1-nu1)Pz/(pi a^2 mu1)])   {:.10}\n\
         C3 (peak pressure,  p_max = C3 Pz/(pi a^2))               {:.10}   at r/a = {:.4}\n\
         relative error estimate {:.1e} ({} {resolution}; R is the effective radius of the pair)\n",
        m.mu_ratio, m.nu1, a_over_h, s.c1, s.c2, s.c3, s.peak_location, s.error_estimate, s.nodes
    )
}
