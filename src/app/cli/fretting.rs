//! `coefficients ... --cycle-amplitude Q [--approx soft|stiff]`: the fretting cycle between
//! $\pm Q^*$, $Q = Q^*/(fP_z) \in (0, 1)$, at constant normal load ([`crate::fretting`]).

use serde::Serialize;

use super::parse;
use crate::error::Result;
use crate::fretting::LoadingCurve;
use crate::materials::CoatedHalfSpace;
use crate::slip::Approximation;
use crate::{Accuracy, Solver};

/// the fretting options of `coefficients`.
#[derive(Debug, Clone, Copy, clap::Args)]
pub struct FrettingArgs {
    /// Q = Q*/(f P_z) in (0, 1): the tangential load cycles between +Q* and -Q* at constant
    /// normal load; adds the member `fretting` (energy per cycle, displacement amplitude,
    /// stiffness at reversal) in the --approx approximation.
    #[arg(long = "cycle-amplitude", allow_hyphen_values = true, value_parser = parse::unit_open)]
    pub cycle_amplitude: Option<f64>,
}

/// the `fretting` member of the JSON answer.
#[derive(Debug, Clone, Serialize)]
pub struct FrettingJson {
    /// echo: $Q^*/(fP_z)$.
    pub cycle_amplitude: f64,
    /// `soft` or `stiff`.
    pub approximation: &'static str,
    /// $W\mu_1a/(fP_z)^2$, $W$ the work of $P_x$ on the relative displacement $2\Delta$ over one
    /// full cycle (the loop's area).
    pub energy_per_cycle: f64,
    /// $2\Delta^*\mu_1a/(fP_z)$, the relative displacement at the peaks.
    pub displacement_amplitude: f64,
    /// $dP_x/d(2\Delta)$ at reversal over $\mu_1a$: the no-slip stiffness $1/(C_x\mu_1a)$.
    pub reversal_stiffness: f64,
    /// $Q^*/(2\Delta^*)$ over $\mu_1a$.
    pub secant_stiffness: f64,
    /// $c^*/a$ at the peaks: the slip annulus $c^* < r < a$ opens and closes each half cycle.
    pub stick_ratio: f64,
    /// the largest relative error estimate of the numbers above.
    pub error_estimate: f64,
}

/// the `fretting` member when `--cycle-amplitude` is given (the slip solves to the target
/// `tolerance`, at least 1e-12 as for `--stick-ratio`).
pub fn fretting(
    args: &FrettingArgs,
    materials: &CoatedHalfSpace,
    a_over_h: f64,
    approximation: Approximation,
    tolerance: f64,
) -> Result<Option<FrettingJson>> {
    let Some(q) = args.cycle_amplitude else {
        return Ok(None);
    };
    let solver = Solver::new(Accuracy::with_tolerance(tolerance.max(1e-12)));
    let curve = LoadingCurve::new(&solver, *materials, a_over_h, approximation)?;
    let o = curve.cycle(q)?.outputs()?;
    Ok(Some(FrettingJson {
        cycle_amplitude: q,
        approximation: approximation.name(),
        energy_per_cycle: o.energy_per_cycle,
        displacement_amplitude: o.displacement_amplitude,
        reversal_stiffness: o.reversal_stiffness,
        secant_stiffness: o.secant_stiffness,
        stick_ratio: o.stick_ratio,
        error_estimate: o.error_estimate,
    }))
}

/// the readable lines of the member.
pub fn table(j: &FrettingJson) -> String {
    format!(
        "fretting, cycles between +-Q* = {} f P_z ({} approximation):\n  \
         W mu1 a/(f P_z)^2 = {:.10}   (energy per cycle, relative displacement 2 Delta)\n  \
         2 Delta* mu1 a/(f P_z) = {:.10}   (displacement amplitude)\n  \
         dP_x/d(2 Delta)/(mu1 a) = {:.10} at reversal (no slip), secant {:.10}\n  \
         c*/a = {:.10} at the peaks (slip annulus c* < r < a)\n  \
         relative error estimate {:.1e}\n",
        j.cycle_amplitude,
        j.approximation,
        j.energy_per_cycle,
        j.displacement_amplitude,
        j.reversal_stiffness,
        j.secant_stiffness,
        j.stick_ratio,
        j.error_estimate
    )
}
