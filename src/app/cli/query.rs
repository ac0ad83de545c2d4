//! the dimensionless queries of `coefficients`, one function per query, each returning its
//! JSON member: the Python package (`python/`) answers through these. They make the same
//! library calls as `coefficients` (kept beside it rather than moved out of it while that
//! file is being changed elsewhere), so keys and values are the same for the same inputs,
//! which `python/tests` checks against the binary. Inputs are checked here with the names the
//! Python package uses (`mu_ratio`, `a_over_h`, ...).

use super::coefficients::{NormalJson, SlipJson, TangentialJson};
use super::fretting::{FrettingArgs, FrettingJson};
use super::parse::TOLERANCE;
use crate::error::{Error, Result};
use crate::materials::CoatedHalfSpace;
use crate::normal::Method;
use crate::slip::{Approximation, SlipProblem};
use crate::thin::route::{NormalCoefficients, TangentialCompliance};
use crate::{Accuracy, Solver};

fn finite_check(name: &str, v: f64) -> Result<f64> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(Error::not_converged(name, "the result is not finite"))
    }
}

/// $a/H$: a finite number $\ge 0$.
pub fn check_a_over_h(a_over_h: f64) -> Result<f64> {
    crate::materials::check_non_negative("a_over_h", a_over_h)
}

/// a target accuracy in [`TOLERANCE`].
pub fn check_tolerance(tolerance: f64) -> Result<f64> {
    let (lo, hi) = TOLERANCE;
    if (lo..=hi).contains(&tolerance) {
        Ok(tolerance)
    } else {
        Err(Error::invalid(
            "tolerance",
            tolerance,
            &format!("a number in [{lo:e}, {hi:e}]"),
        ))
    }
}

/// a ratio strictly between 0 and 1 (`stick_ratio`, `cycle_amplitude`).
pub fn check_unit_open(field: &str, v: f64) -> Result<f64> {
    if v > 0.0 && v < 1.0 {
        Ok(v)
    } else {
        Err(Error::invalid(
            field,
            v,
            "a number strictly between 0 and 1",
        ))
    }
}

/// the solver of a query at target `tolerance` (checked).
pub fn solver(tolerance: f64) -> Result<Solver> {
    Ok(Solver::new(Accuracy::with_tolerance(check_tolerance(
        tolerance,
    )?)))
}

/// the `normal` member: $C_1, C_2, C_3$ of two identical spheres of `m` at $a/H$ by
/// `method` (Nystrom by the route the size calls for: dense, or the fast thin-coating solver).
pub fn normal(
    solver: &Solver,
    m: &CoatedHalfSpace,
    a_over_h: f64,
    method: Method,
) -> Result<NormalJson> {
    check_a_over_h(a_over_h)?;
    let (c, route) = match method {
        Method::Nystrom => {
            let (c, plan) = solver.coefficients(*m, a_over_h)?;
            (c, plan.name)
        }
        Method::Galerkin => (
            NormalCoefficients::from(&solver.normal(*m, a_over_h, method)?),
            "chebyshev-galerkin".to_string(),
        ),
    };
    let j = NormalJson {
        c1: c.c1,
        c2: c.c2,
        c3: c.c3,
        error_estimate: c.error_estimate,
        peak_location: c.peak_location,
        nodes: c.nodes,
        method: method.name().to_string(),
        route,
    };
    for (n, v) in [("C1", j.c1), ("C2", j.c2), ("C3", j.c3)] {
        finite_check(n, v)?;
    }
    Ok(j)
}

/// the `tangential` member: the no-slip compliance $C_x\mu_1 a$ by `method`.
pub fn tangential(
    solver: &Solver,
    m: &CoatedHalfSpace,
    a_over_h: f64,
    method: Method,
) -> Result<TangentialJson> {
    check_a_over_h(a_over_h)?;
    let (t, route) = match method {
        Method::Nystrom => {
            let (t, plan) = solver.tangential_compliance(*m, a_over_h)?;
            (t, plan.name)
        }
        Method::Galerkin => (
            TangentialCompliance::from(&solver.tangential(*m, a_over_h, method)?),
            "chebyshev-galerkin".to_string(),
        ),
    };
    let j = TangentialJson {
        compliance: t.compliance,
        error_estimate: t.error_estimate,
        nodes: t.nodes,
        route,
    };
    finite_check("tangential compliance", j.compliance)?;
    Ok(j)
}

/// the `slip` member: micro-slip at stick ratio $c/a$ in `approximation` (solved by Nystrom
/// to `tolerance`, at least 1e-12).
pub fn slip(
    m: &CoatedHalfSpace,
    a_over_h: f64,
    stick_ratio: f64,
    approximation: Approximation,
    tolerance: f64,
) -> Result<SlipJson> {
    check_unit_open("stick_ratio", stick_ratio)?;
    slip_of(
        &slip_problem(m, a_over_h, tolerance)?,
        stick_ratio,
        approximation,
    )
}

/// the micro-slip problem of `m` at $a/H$ behind [`slip`] (its normal solution and kernels),
/// shared by every stick ratio.
pub fn slip_problem(m: &CoatedHalfSpace, a_over_h: f64, tolerance: f64) -> Result<SlipProblem> {
    check_a_over_h(a_over_h)?;
    let o = Accuracy::with_tolerance(check_tolerance(tolerance)?.max(1e-12));
    SlipProblem::new(*m, a_over_h, &o)
}

/// [`slip`] on a prepared problem (one normal solve shared by several stick ratios; the
/// same numbers as a fresh one).
pub fn slip_of(
    problem: &SlipProblem,
    stick_ratio: f64,
    approximation: Approximation,
) -> Result<SlipJson> {
    check_unit_open("stick_ratio", stick_ratio)?;
    let r = problem.solve(stick_ratio, approximation)?;
    for v in [
        r.px_over_f_pz,
        r.delta_mu1_a_over_px,
        r.center_symmetric_shear,
    ] {
        finite_check("micro-slip output", v)?;
    }
    Ok(super::coefficients::slip_json(
        &r,
        problem.plan().name.clone(),
    ))
}

/// the `fretting` member: the cycle between $\pm Q^*$, `cycle_amplitude` $= Q^*/(fP_z)$.
pub fn fretting(
    m: &CoatedHalfSpace,
    a_over_h: f64,
    cycle_amplitude: f64,
    approximation: Approximation,
    tolerance: f64,
) -> Result<FrettingJson> {
    check_a_over_h(a_over_h)?;
    check_unit_open("cycle_amplitude", cycle_amplitude)?;
    let args = FrettingArgs {
        cycle_amplitude: Some(cycle_amplitude),
    };
    super::fretting::fretting(
        &args,
        m,
        a_over_h,
        approximation,
        check_tolerance(tolerance)?,
    )?
    .ok_or_else(|| Error::invalid("cycle_amplitude", cycle_amplitude, "a number in (0, 1)"))
}
