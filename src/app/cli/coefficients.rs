//! `coated-contact coefficients`: the dimensionless answers for two identical coated spheres.

use clap::ValueEnum;
use serde::Serialize;

use super::fretting::{FrettingArgs, FrettingJson};
use super::parse;
use crate::error::{Error, Result};
use crate::materials::CoatedHalfSpace;
use crate::normal::Method;
use crate::thin::route::{NormalCoefficients, TangentialCompliance};
use crate::slip::{Approximation, SlipProblem};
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
}

impl From<ApproxArg> for Approximation {
    fn from(a: ApproxArg) -> Self {
        match a {
            ApproxArg::Soft => Approximation::Soft,
            ApproxArg::Stiff => Approximation::Stiff,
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
}

impl From<MethodArg> for Method {
    fn from(m: MethodArg) -> Self {
        match m {
            MethodArg::Nystrom => Method::Nystrom,
            MethodArg::Galerkin => Method::Galerkin,
        }
    }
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
    /// the micro-slip approximation.
    #[arg(long = "approx", value_enum, default_value = "soft")]
    pub approx: ApproxArg,
    /// discretisation of the normal and the no-slip tangential problems (the slip problem is
    /// solved by Nystrom in either case).
    #[arg(long, value_enum, default_value = "nystrom")]
    pub method: MethodArg,
    /// print one JSON object instead of a table.
    #[arg(long)]
    pub json: bool,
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
    /// the micro-slip result, when `--stick-ratio` is given.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub slip: Option<SlipJson>,
    /// the fretting cycle, when `--cycle-amplitude` is given.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub fretting: Option<FrettingJson>,
}

/// the `slip` member of the JSON answer.
#[derive(Debug, Serialize)]
pub struct SlipJson {
    /// $c/a$.
    pub stick_ratio: f64,
    /// `soft` or `stiff`.
    pub approximation: &'static str,
    /// $P_x/(fP_z)$.
    pub px_over_f_pz: f64,
    /// $\Delta\mu_1 a/P_x$ (one body).
    pub delta_mu1_a_over_px: f64,
    /// $\tfrac12[\tau_{zr}^{(1)} - \tau_{z\theta}^{(1)}]$ at $r = 0$ over $P_x/(\pi a^2)$.
    pub center_symmetric_shear: f64,
    /// $\delta/f$ (0 for soft).
    pub delta_over_f: f64,
    /// relative error estimate.
    pub error_estimate: f64,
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
    let method = Method::from(args.method);
    let solver = Solver::new(Accuracy::with_tolerance(tolerance));
    // Nystrom takes the route the size calls for (dense, or the fast thin-coating solver)
    let (s, route) = match method {
        Method::Nystrom => {
            let (c, plan) = solver.coefficients(materials, a_over_h)?;
            (c, plan.name)
        }
        Method::Galerkin => {
            let g = solver.normal(materials, a_over_h, method)?;
            let c = NormalCoefficients {
                c1: g.c1,
                c2: g.c2,
                c3: g.c3,
                peak_location: g.peak_location,
                error_estimate: g.error_estimate,
                nodes: g.nodes,
            };
            (c, "chebyshev-galerkin".to_string())
        }
    };
    for (n, v) in [("C1", s.c1), ("C2", s.c2), ("C3", s.c3)] {
        finite_check(n, v)?;
    }
    // nothing tangential is computed unless asked for; --stick-ratio implies it
    let t = if args.tangential || args.stick_ratio.is_some() {
        let (t, route) = match method {
            Method::Nystrom => {
                let (t, plan) = solver.tangential_compliance(materials, a_over_h)?;
                (t, plan.name)
            }
            Method::Galerkin => {
                let g = solver.tangential(materials, a_over_h, method)?;
                let t = TangentialCompliance {
                    compliance: g.compliance,
                    error_estimate: g.error_estimate,
                    nodes: g.nodes,
                };
                (t, "chebyshev-galerkin".to_string())
            }
        };
        finite_check("tangential compliance", t.compliance)?;
        Some((t, route))
    } else {
        None
    };
    let slip = match args.stick_ratio {
        Some(c) => {
            let o = Accuracy::with_tolerance(tolerance.max(1e-12));
            let r = SlipProblem::new(materials, a_over_h, &o)?.solve(c, args.approx.into())?;
            for v in [
                r.px_over_f_pz,
                r.delta_mu1_a_over_px,
                r.center_symmetric_shear,
            ] {
                finite_check("micro-slip output", v)?;
            }
            Some(r)
        }
        None => None,
    };
    let fretting = super::fretting::fretting(
        &args.fretting,
        &materials,
        a_over_h,
        args.approx.into(),
        tolerance,
    )?;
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
                method: method.name().to_string(),
                route: route.clone(),
            },
            tangential: t.as_ref().map(|(t, route)| TangentialJson {
                compliance: t.compliance,
                error_estimate: t.error_estimate,
                nodes: t.nodes,
                route: route.clone(),
            }),
            slip: slip.as_ref().map(|r| SlipJson {
                stick_ratio: r.stick_ratio,
                approximation: r.approximation.name(),
                px_over_f_pz: r.px_over_f_pz,
                delta_mu1_a_over_px: r.delta_mu1_a_over_px,
                center_symmetric_shear: r.center_symmetric_shear,
                delta_over_f: r.delta_over_f,
                error_estimate: r.error_estimate,
            }),
            fretting,
        };
        Ok(serde_json::to_string_pretty(&j).unwrap_or_default())
    } else {
        let unit = match method {
            Method::Galerkin => "Chebyshev terms",
            Method::Nystrom => "Nystrom nodes",
        };
        let mut text = coefficient_table(&materials, a_over_h, &s, &format!("{unit}; {route}"));
        if let Some((t, _)) = &t {
            text.push_str(&format!(
                "\ntangential, no slip: C_x mu1 a = 2 Delta mu1 a / P_x = {:.10}   (relative error estimate {:.1e})\n",
                t.compliance, t.error_estimate
            ));
        }
        if let Some(r) = &slip {
            text.push_str(&format!(
                "micro-slip ({} approximation), c/a = {}:\n  P_x/(f P_z) = {:.10}\n  Delta mu1 a / P_x = {:.10}   (one body)\n  (1/2)[tau_zr - tau_ztheta](0) / (P_x/(pi a^2)) = {:.10}\n  delta/f = {:.10}\n  relative error estimate {:.1e}\n",
                r.approximation.name(),
                r.stick_ratio,
                r.px_over_f_pz,
                r.delta_mu1_a_over_px,
                r.center_symmetric_shear,
                r.delta_over_f,
                r.error_estimate
            ));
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
