//! `coefficients --subsurface`: the stresses inside the coating and the substrate of the
//! query's pair (two identical coated spheres), their maxima with locations, in the
//! dimensionless units of the query.
//!
//! # the load case
//! the normal pressure of the dense normal solution at $a/H$, over the mean pressure
//! $p_m = P_z/(\pi a^2)$, and on top of it:
//! * `--stick-ratio c`: the micro-slip shear at $c/a$ (approximation `--approx`), whose unit
//!   is $P_x/(\pi a^2)$; it is superposed with its load ratio
//!   $P_x/P_z = f\,[P_x/(fP_z)]$, $P_x/(fP_z)$ the slip solution's and $f$ the friction
//!   coefficient: `--sliding-friction F` when given (the annulus then slides with $q = Fp$),
//!   else $f = 1$ (the stresses of the shear part are then per unit friction coefficient);
//! * `--load-ratio Q` (soft or stiff): as `--stick-ratio` at the stick ratio the
//!   approximation's load control finds for $P_x/(fP_z) = Q$ (exact is refused: its traction
//!   lives on a grid);
//! * `--sliding-friction F` alone: the fully sliding shear $Fp$ along $+x$ ($P_x = FP_z$);
//! * `--tangential` alone: refused. The no-slip shear is the limit of micro-slip at
//!   $P_x/(fP_z) \to 0$, where its share of the load vanishes; at a finite load ratio it is
//!   singular like $(1 - r^2/a^2)^{-1/2}$ at the contact edge (infinite friction), and the
//!   coating's maxima do not exist. `--stick-ratio` or `--sliding-friction` give a bounded
//!   traction.
//!
//! the shear acts along $+x$ on the body described (the other sphere carries it along $-x$:
//! its field is the mirror image $x \to -x$, with the same maxima). Stresses over $p_m$,
//! tension positive; positions over $a$, $z$ from the surface into the body.

use serde::Serialize;

use super::coefficients::{CoefficientsArgs, MethodArg};
use super::parse;
use crate::error::{Error, Result};
use crate::fields::{
    indicators, Extremum, IndicatorOptions, Indicators, INDICATORS_FROM, INDICATORS_UP_TO,
};
use crate::materials::CoatedHalfSpace;
use crate::normal::Method;
use crate::slip::{Approximation, LoadState, SlipProblem};
use crate::{Accuracy, Solver};

/// the options of `coefficients` that ask for the stresses inside.
#[derive(Debug, Clone, Copy, clap::Args)]
pub struct SubsurfaceArgs {
    /// also the stresses inside coating and substrate: the largest von Mises and principal
    /// (tensile) stress of each with its location, the peak interface shear and the interface
    /// sigma_zz at the centre (over the mean pressure P_z/(pi a^2), positions over a); with
    /// --stick-ratio the micro-slip shear is superposed at P_x/P_z = f P_x/(f P_z)
    /// (f = --sliding-friction, else 1).
    #[arg(long)]
    pub subsurface: bool,
    /// with --subsurface: the friction coefficient F of a fully sliding contact (the shear F
    /// times the pressure along x is superposed), or with --stick-ratio the friction
    /// coefficient of the micro-slip load case.
    #[arg(long = "sliding-friction", allow_hyphen_values = true, value_parser = parse::non_negative)]
    pub sliding_friction: Option<f64>,
}

/// one layer's maxima in the `subsurface` member.
#[derive(Debug, Clone, Serialize)]
pub struct LayerJson {
    /// the largest von Mises stress over $p_m$.
    pub max_von_mises: f64,
    /// its location $[x, y, z]$ over $a$.
    pub max_von_mises_at: [f64; 3],
    /// the largest principal stress over $p_m$ (tension positive).
    pub max_tension: f64,
    /// its location $[x, y, z]$ over $a$.
    pub max_tension_at: [f64; 3],
}

/// the interface in the `subsurface` member.
#[derive(Debug, Clone, Serialize)]
pub struct InterfaceJson {
    /// the largest shear $\sqrt{\sigma_{xz}^2 + \sigma_{yz}^2}$ at $z = H$ over $p_m$.
    pub max_shear: f64,
    /// its location $[x, y]$ over $a$.
    pub max_shear_at: [f64; 2],
    /// $\sigma_{zz}$ at $(0, 0, H)$ over $p_m$ (negative: compression).
    pub center_normal: f64,
}

/// the `subsurface` member of the JSON answer (keys are public).
#[derive(Debug, Clone, Serialize)]
pub struct SubsurfaceJson {
    /// the coating's maxima (at $a/H = 0$: the body, an infinitely thick coating).
    pub coating: LayerJson,
    /// the substrate's maxima; absent for a rigid substrate and at $a/H = 0$.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub substrate: Option<LayerJson>,
    /// the interface; absent at $a/H = 0$.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub interface: Option<InterfaceJson>,
    /// the largest absolute error estimate of the values above, over $p_m$.
    pub error_estimate: f64,
    /// the load case: `normal`, `normal + sliding`, `normal + micro-slip`.
    pub load_case: String,
    /// $P_x/P_z$ of the superposed shear (0 for the normal load alone).
    pub px_over_pz: f64,
    /// the friction coefficient of the shear part (absent for the normal load alone).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub friction: Option<f64>,
}

/// a position over $a$; $|y| < 10^{-8}$ (the search's noise off the plane of symmetry) is 0.
fn at(e: &Extremum) -> [f64; 3] {
    let y = if e.y.abs() < 1e-8 { 0.0 } else { e.y };
    [e.x + 0.0, y, e.depth]
}

fn layer(vm: &Extremum, t: &Extremum) -> LayerJson {
    LayerJson {
        max_von_mises: vm.value,
        max_von_mises_at: at(vm),
        max_tension: t.value,
        max_tension_at: at(t),
    }
}

/// refuses, before anything is solved, what `--subsurface` cannot answer.
pub(super) fn check(args: &CoefficientsArgs) -> Result<()> {
    let s = &args.subsurface;
    if !s.subsurface {
        if let Some(f) = s.sliding_friction {
            return Err(Error::invalid(
                "--sliding-friction",
                f,
                "a friction coefficient only together with --subsurface",
            ));
        }
        return Ok(());
    }
    if args.a_over_h > INDICATORS_UP_TO {
        return Err(Error::invalid(
            "--a-over-h",
            args.a_over_h,
            &format!(
                "at most {INDICATORS_UP_TO} with --subsurface: the field inside needs the dense \
                 normal solution and a wavenumber rule that grows like (a/H)^2"
            ),
        ));
    }
    if args.a_over_h > 0.0 && args.a_over_h < INDICATORS_FROM {
        return Err(Error::invalid(
            "--a-over-h",
            args.a_over_h,
            &format!(
                "0 (a homogeneous body) or at least {INDICATORS_FROM} with --subsurface: a \
                 thinner contact puts the substrate beyond {}a, where its search costs like a/H",
                1.0 / INDICATORS_FROM
            ),
        ));
    }
    if matches!(args.method, MethodArg::Surface) {
        return Err(Error::invalid(
            "--method",
            "surface",
            "nystrom or galerkin with --subsurface (the stresses inside take the axisymmetric \
             solvers' tractions)",
        ));
    }
    if args.approx.model().is_none() && (args.stick_ratio.is_some() || args.load_ratio.is_some()) {
        return Err(Error::invalid(
            "--approx",
            "exact",
            "soft or stiff with --subsurface (the exact micro-slip traction lives on a grid the \
             stresses inside do not take yet)",
        ));
    }
    if args.tangential
        && args.stick_ratio.is_none()
        && args.load_ratio.is_none()
        && s.sliding_friction.is_none()
    {
        return Err(Error::invalid(
            "--tangential",
            "with --subsurface and neither --stick-ratio nor --sliding-friction",
            "--stick-ratio c/a (micro-slip) or --sliding-friction F (full sliding): the \
             no-slip shear is singular like (1 - r^2/a^2)^(-1/2) at the contact edge, so the \
             coating's maxima do not exist",
        ));
    }
    Ok(())
}

/// the `subsurface` member (`None` without `--subsurface`), the traction solved to the query's
/// tolerance (the micro-slip one as the `slip` member's).
pub(super) fn subsurface(
    args: &CoefficientsArgs,
    materials: &CoatedHalfSpace,
    solver: &Solver,
) -> Result<Option<SubsurfaceJson>> {
    if !args.subsurface.subsurface {
        return Ok(None);
    }
    check(args)?;
    let lam = args.a_over_h;
    let friction = args.subsurface.sliding_friction;
    let approx = args.approx.model().unwrap_or(Approximation::Soft);
    let o = Accuracy::with_tolerance(args.tolerance.max(1e-12));
    // a load ratio is turned into its stick ratio by the approximation's own load control
    let stick_ratio = match (args.stick_ratio, args.load_ratio) {
        (Some(c), _) => Some(c),
        (None, Some(q)) => {
            match SlipProblem::new(*materials, lam, &o)?.stick_ratio_for_load(q, approx)? {
                LoadState::PartialSlip(r) => Some(r.stick_ratio),
                LoadState::GrossSliding => {
                    return Err(Error::invalid(
                        "--load-ratio",
                        q,
                        "P_x/(f P_z) strictly between 0 and 1 (1 is gross sliding)",
                    ))
                }
            }
        }
        (None, None) => None,
    };
    let (traction, load_case, px_over_pz, f) = match stick_ratio {
        Some(c) => {
            let f = friction.unwrap_or(1.0);
            let problem = SlipProblem::new(*materials, lam, &o)?;
            let sol = problem.solve(c, approx)?;
            let t = problem.load_case_traction(c, approx, f)?;
            let name = format!(
                "normal + micro-slip ({}, c/a = {c})",
                sol.approximation.name()
            );
            (t, name, f * sol.px_over_f_pz, Some(f))
        }
        None => {
            let method = match args.method {
                MethodArg::Galerkin => Method::Galerkin,
                _ => Method::Nystrom,
            };
            let normal = solver.normal(*materials, lam, method)?.traction();
            match friction {
                Some(f) => (
                    normal.with_sliding(f)?,
                    "normal + sliding".to_string(),
                    f,
                    Some(f),
                ),
                None => (normal, "normal".to_string(), 0.0, None),
            }
        }
    };
    let ind = indicators(materials, lam, &traction, &IndicatorOptions::default())?;
    Ok(Some(to_json(&ind, load_case, px_over_pz, f)?))
}

fn to_json(
    ind: &Indicators,
    load_case: String,
    px_over_pz: f64,
    friction: Option<f64>,
) -> Result<SubsurfaceJson> {
    let substrate = match (ind.substrate_von_mises, ind.substrate_max_principal) {
        (Some(v), Some(t)) => Some(layer(&v, &t)),
        _ => None,
    };
    let interface = match (ind.interface_shear, ind.interface_normal_at_centre) {
        (Some(s), Some((n, _))) => Some(InterfaceJson {
            max_shear: s.value,
            max_shear_at: [s.x, s.y],
            center_normal: n,
        }),
        _ => None,
    };
    let j = SubsurfaceJson {
        coating: layer(&ind.coating_von_mises, &ind.coating_max_principal),
        substrate,
        interface,
        error_estimate: ind.error_estimate(),
        load_case,
        px_over_pz,
        friction,
    };
    let mut values = vec![j.error_estimate, j.px_over_pz];
    for l in std::iter::once(&j.coating).chain(&j.substrate) {
        values.extend([l.max_von_mises, l.max_tension]);
        values.extend(l.max_von_mises_at.iter().chain(&l.max_tension_at));
    }
    if let Some(i) = &j.interface {
        values.extend([i.max_shear, i.center_normal]);
        values.extend(i.max_shear_at);
    }
    if values.iter().any(|v| !v.is_finite()) {
        return Err(Error::not_converged("subsurface", "a non-finite indicator"));
    }
    Ok(j)
}

impl SubsurfaceJson {
    /// the readable table of the member.
    pub fn table(&self) -> String {
        let row = |what: &str, v: f64, at: &[f64]| {
            let mut s = format!("  {what:<28} {v:>14.10}");
            for c in at {
                s.push_str(&format!(" {c:>10.6}"));
            }
            s.push('\n');
            s
        };
        let mut s = format!(
            "\nstresses inside ({}; P_x/P_z = {:.6}{}): over the mean pressure P_z/(pi a^2), \
             tension positive, positions over a\n  {:<28} {:>14} {:>10} {:>10} {:>10}\n",
            self.load_case,
            self.px_over_pz,
            self.friction
                .map_or(String::new(), |f| format!(", f = {f}")),
            "",
            "value",
            "x/a",
            "y/a",
            "z/a"
        );
        let c = &self.coating;
        s.push_str(&row(
            "coating: max von Mises",
            c.max_von_mises,
            &c.max_von_mises_at,
        ));
        s.push_str(&row(
            "coating: max tension",
            c.max_tension,
            &c.max_tension_at,
        ));
        if let Some(b) = &self.substrate {
            s.push_str(&row(
                "substrate: max von Mises",
                b.max_von_mises,
                &b.max_von_mises_at,
            ));
            s.push_str(&row(
                "substrate: max tension",
                b.max_tension,
                &b.max_tension_at,
            ));
        }
        if let Some(i) = &self.interface {
            s.push_str(&row("interface: max shear", i.max_shear, &i.max_shear_at));
            s.push_str(&row("interface: sigma_zz at centre", i.center_normal, &[]));
        }
        s.push_str(&format!(
            "  absolute error estimate {:.1e} (over the mean pressure)\n",
            self.error_estimate
        ));
        s
    }
}
