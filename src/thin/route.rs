//! the automatic choice between the dense solvers ([`crate::normal`], [`crate::tangential`])
//! and the fast ones of [`crate::thin`], with an estimate of each one's memory made before
//! anything is allocated, and a name for the plan.
//!
//! the dense solvers need about $3.6\lambda$ half-range nodes for $10^{-8}$ (times 1.5 for the
//! check level), a dense matrix and its LU factor, and an $O(\lambda^2)$ transform table; the
//! fast ones need memory linear in $\lambda$ and time about linear. Below
//! [`FAST_FROM`] the dense solvers are as fast and need no far transform; above it the fast
//! ones win (measured: `docs/thin.md`). A request neither fits in the budget is refused.

use super::{normal::level_bytes, FastOptions};
use crate::accuracy::Accuracy;
use crate::error::{Error, Result};
use crate::kernels::{PairCompliance, Response};
use crate::transform::TransformCache;

/// the $a/H$ from which the fast route is chosen.
pub const FAST_FROM: f64 = 30.0;

/// the largest $a/H$ solved: beyond it the solves take tens of seconds and the rounding floor
/// $100\varepsilon(1 + a/H)$ passes $4\cdot10^{-10}$, while the coating changes the contact
/// by only about $(H/a)\ln(a/H) < 5\cdot10^{-4}$ (the uncoated contact is then the answer
/// to that accuracy).
pub const A_OVER_H_MAX: f64 = 2e4;

/// which solver.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Route {
    /// dense Nystrom (LU of the full matrix).
    Dense,
    /// panels, block-Toeplitz FFT products, preconditioned Krylov.
    Fast,
}

/// which problem a plan is for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Problem {
    /// normal contact (one real unknown function).
    Normal,
    /// no-slip tangential loading (two coupled unknown functions).
    Tangential,
    /// micro-slip (the no-slip unknowns on the stick circle, bordered by $f$ and $\delta$).
    Slip,
}

/// the chosen route, its name and the memory estimates behind the choice.
#[derive(Debug, Clone, PartialEq)]
pub struct Plan {
    /// the route.
    pub route: Route,
    /// a human-readable name, e.g. `"fast: 10-node Gauss panels, FFT block-Toeplitz, CG"`.
    pub name: String,
    /// estimated bytes of the dense solve (its check level).
    pub dense_bytes: usize,
    /// estimated bytes of the fast solve (its check level).
    pub fast_bytes: usize,
}

/// bytes of the dense solve's check level: matrix and LU factor of $1.5 \cdot 3.6\lambda$
/// half-range nodes per unknown function.
pub fn dense_bytes(problem: Problem, a_over_h: f64) -> usize {
    let per = match problem {
        Problem::Normal => 1.0,
        Problem::Tangential | Problem::Slip => 2.0,
    };
    let n = per * 1.5 * (3.6 * a_over_h + 8.0);
    (2.0 * 8.0 * n * n).min(usize::MAX as f64 / 2.0) as usize
}

/// bytes of the fast solve's check level (the finer of the first two levels).
pub fn fast_bytes(problem: Problem, a_over_h: f64, options: &FastOptions) -> usize {
    let half = (1.5 * a_over_h / 2.0).ceil() as usize + 8;
    let one = level_bytes(half, options.nodes_per_panel);
    match problem {
        Problem::Normal => one,
        Problem::Tangential => super::tangential::level_bytes(half, options.nodes_per_panel),
        Problem::Slip => super::slip::level_bytes(half, options.nodes_per_panel),
    }
}

/// the plan for `problem` at $a/H$ within `options.memory_budget`: dense below [`FAST_FROM`]
/// (unless it does not fit), fast above; refused when neither fits.
pub fn plan(problem: Problem, a_over_h: f64, options: &FastOptions) -> Result<Plan> {
    if !(a_over_h.is_finite() && a_over_h >= 0.0) {
        return Err(Error::invalid("a_over_h", a_over_h, "a finite number >= 0"));
    }
    if a_over_h > A_OVER_H_MAX {
        return Err(Error::invalid(
            "a_over_h",
            a_over_h,
            &format!(
                "at most {A_OVER_H_MAX:e}: a coating this thin against the contact changes it by \
                 about (H/a) ln(a/H) = {:.1e} only (the uncoated contact is the answer to that \
                 accuracy)",
                a_over_h.ln() / a_over_h
            ),
        ));
    }
    let (dense, fast) = (
        dense_bytes(problem, a_over_h),
        fast_bytes(problem, a_over_h, options),
    );
    let budget = options.memory_budget;
    let m = options.nodes_per_panel;
    let what = match problem {
        Problem::Normal => "CG",
        Problem::Tangential => "GMRES",
        Problem::Slip => {
            "GMRES on the stick circle (panels aligned with it) bordered by the edge conditions"
        }
    };
    let route = if dense <= budget && (a_over_h < FAST_FROM || fast > budget) {
        Route::Dense
    } else if fast <= budget {
        Route::Fast
    } else {
        return Err(Error::invalid(
            "a_over_h",
            a_over_h,
            &format!(
                "a value whose solve fits the memory budget of {} MB (dense needs {} MB, fast \
                 {} MB; both grow with a/H): a smaller a/H or a larger budget",
                budget >> 20,
                dense >> 20,
                fast >> 20
            ),
        ));
    };
    let name = match route {
        Route::Dense => "dense: Gauss-Legendre Nystrom, LU".to_string(),
        Route::Fast => format!(
            "fast: {m}-node Gauss panels, block-Toeplitz FFT products, block-circulant \
             preconditioned {what}"
        ),
    };
    Ok(Plan {
        route,
        name,
        dense_bytes: dense,
        fast_bytes: fast,
    })
}

/// the normal coefficients of any route.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NormalCoefficients {
    /// $C_1$.
    pub c1: f64,
    /// $C_2$.
    pub c2: f64,
    /// $C_3$.
    pub c3: f64,
    /// $r/a$ of the peak pressure.
    pub peak_location: f64,
    /// relative error estimate (the measured change against the finer level).
    pub error_estimate: f64,
    /// half-range nodes of the returned level.
    pub nodes: usize,
}

impl From<&crate::normal::NormalSolution> for NormalCoefficients {
    /// the coefficients of a dense (Nystrom or Galerkin) solution.
    fn from(s: &crate::normal::NormalSolution) -> Self {
        NormalCoefficients {
            c1: s.c1,
            c2: s.c2,
            c3: s.c3,
            peak_location: s.peak_location,
            error_estimate: s.error_estimate,
            nodes: s.nodes,
        }
    }
}

/// the fast solvers' controls at `accuracy`'s target.
pub fn fast_options(accuracy: &Accuracy) -> FastOptions {
    FastOptions {
        tolerance: accuracy.tolerance,
        memory_budget: accuracy.memory_budget,
        ..FastOptions::default()
    }
}

/// the first clause of an error, for a plan's name.
fn short(e: &Error) -> String {
    let text = e.to_string();
    text.split(':').take(2).collect::<Vec<_>>().join(":")
}

fn dense_plan(p: Plan) -> Plan {
    Plan {
        route: Route::Dense,
        name: "dense: Gauss-Legendre Nystrom, LU".into(),
        ..p
    }
}

/// the normal problem of `pair` at $a/H$ by the route [`plan`] chooses (transforms from
/// `cache`), with the plan.
pub fn normal_coefficients(
    cache: &TransformCache,
    pair: &PairCompliance,
    a_over_h: f64,
    accuracy: &Accuracy,
) -> Result<(NormalCoefficients, Plan)> {
    let options = fast_options(accuracy);
    let p = plan(Problem::Normal, a_over_h, &options)?;
    if p.route == Route::Dense || pair.is_homogeneous() || a_over_h == 0.0 {
        let s = crate::normal::solve_normal_with(cache, pair, a_over_h, accuracy)?;
        return Ok((NormalCoefficients::from(&s), dense_plan(p)));
    }
    let t = match cache.wide(pair, Response::Normal, accuracy.beta_rule, 2.0 * a_over_h) {
        Ok(t) => t,
        // poles of the kernel near the real axis (very stiff coatings): the dense solver's
        // table covers the whole range, when it fits
        Err(e) if p.dense_bytes <= accuracy.memory_budget => {
            let s = crate::normal::solve_normal_with(cache, pair, a_over_h, accuracy)?;
            return Ok((NormalCoefficients::from(&s), fallback_plan(p, &e)));
        }
        Err(e) => return Err(e),
    };
    crate::trace::bump(|c| c.normal += 1);
    let s = super::solve_normal_fast(&t, a_over_h, &options)?;
    Ok((
        NormalCoefficients {
            c1: s.c1,
            c2: s.c2,
            c3: s.c3,
            peak_location: s.peak_location,
            error_estimate: s.error_estimate,
            nodes: s.nodes,
        },
        p,
    ))
}

/// the no-slip tangential compliance of any route.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TangentialCompliance {
    /// $C_x\mu^*a = 2\Delta\mu^*a/P_x$ (the paper's Table 3 quantity for identical pairs).
    pub compliance: f64,
    /// relative error estimate.
    pub error_estimate: f64,
    /// half-range nodes per unknown function of the returned level.
    pub nodes: usize,
}

impl From<&crate::tangential::TangentialSolution> for TangentialCompliance {
    /// the compliance of a dense (Nystrom or Galerkin) solution.
    fn from(s: &crate::tangential::TangentialSolution) -> Self {
        TangentialCompliance {
            compliance: s.compliance,
            error_estimate: s.error_estimate,
            nodes: s.nodes,
        }
    }
}

/// the dense plan taken because the fast route's wide transform failed with `e`.
fn fallback_plan(p: Plan, e: &Error) -> Plan {
    let mut plan = dense_plan(p);
    plan.name = format!(
        "{} (the fast route's wide transform failed: {})",
        plan.name,
        short(e)
    );
    plan
}

/// the no-slip tangential compliance $C_x\mu^*a$ and its error estimate by the route
/// [`plan`] chooses, with the plan.
pub fn tangential_compliance(
    cache: &TransformCache,
    pair: &PairCompliance,
    a_over_h: f64,
    accuracy: &Accuracy,
) -> Result<(TangentialCompliance, Plan)> {
    let options = fast_options(accuracy);
    let p = plan(Problem::Tangential, a_over_h, &options)?;
    if p.route == Route::Dense || pair.is_homogeneous() || a_over_h == 0.0 {
        let s = crate::tangential::solve_tangential_with(cache, pair, a_over_h, accuracy)?;
        return Ok((TangentialCompliance::from(&s), dense_plan(p)));
    }
    let x_max = 2.0 * a_over_h;
    let wide = cache
        .wide(pair, Response::Longitudinal, accuracy.beta_rule, x_max)
        .and_then(|fl| {
            Ok((
                fl,
                cache.wide(pair, Response::Transverse, accuracy.beta_rule, x_max)?,
            ))
        });
    let (fl, ft) = match wide {
        Ok(w) => w,
        Err(e) if p.dense_bytes <= accuracy.memory_budget => {
            let s = crate::tangential::solve_tangential_with(cache, pair, a_over_h, accuracy)?;
            return Ok((TangentialCompliance::from(&s), fallback_plan(p, &e)));
        }
        Err(e) => return Err(e),
    };
    crate::trace::bump(|c| c.tangential += 1);
    let s = super::solve_tangential_fast(
        &super::TangentialTransforms {
            longitudinal: &fl,
            transverse: &ft,
        },
        pair.nu(),
        a_over_h,
        &options,
    )?;
    let t = TangentialCompliance {
        compliance: s.compliance,
        error_estimate: s.error_estimate,
        nodes: s.nodes,
    };
    Ok((t, p))
}
