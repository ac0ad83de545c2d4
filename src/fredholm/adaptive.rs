//! the resolution loop every solver shares: accuracy is chosen by the user, not by $N$.
//!
//! a solver is refined through $N_0 < N_1 < \dots$, $N_{k+1} = \lceil 3N_k/2\rceil$ (even),
//! and the solution at $N_k$ is **returned** once its change against $N_{k+1}$ is below the
//! target. Convergence is geometric, $e_N \approx C\rho^N$, so the finer solution is more
//! accurate by $\rho^{N_k/2}$ (already $10^{-4}$ when $e_{N_k} \approx 10^{-8}$) and the change
//! $|x_{N_k} - x_{N_{k+1}}| = e_{N_k}(1 + O(\rho^{N_k/2}))$ *is* the error of the returned
//! solution, not a bound far above it. (Returning the finer solution with this change as its
//! estimate overstates the error by orders of magnitude.)
//!
//! below a rounding floor the change is noise: the estimate is $\max(\text{change},
//! \text{floor})$, with the floor of each solver measured in the cost study
//! (`figures/accuracy_vs_time.csv`), and a change that stalls near the floor ends the loop with
//! an error that says the target is below what the case attains. A change that has not
//! fallen below its smallest value for [`STALL_LEVELS`] refinements in a row (3.4 times the
//! resolution: geometric convergence would have divided it by far more) ends the loop the same
//! way, wherever the floor is thought to be: noise above the floor (an ill-conditioned case)
//! must not refine on until the resolution limit.

use crate::error::{Error, Result};

/// the resolution after `n`: $\lceil 3n/2\rceil$ rounded up to even, at least $n + 2$.
pub fn next_resolution(n: usize) -> usize {
    let m = (3 * n).div_ceil(2).max(n + 2);
    m + m % 2
}

/// the accepted solution and the finer one that measured its error.
#[derive(Debug)]
pub struct Accepted<L> {
    /// the returned level.
    pub level: L,
    /// its resolution.
    pub n: usize,
    /// the finer level it was compared with.
    pub check: L,
    /// the finer resolution.
    pub check_n: usize,
    /// $\max(\text{change}, \text{floor})$.
    pub estimate: f64,
}

/// refinements without a new smallest change after which the loop reports a stall.
pub const STALL_LEVELS: usize = 3;

/// the target accuracy must be a positive finite number.
pub fn check_tolerance(tolerance: f64) -> Result<f64> {
    if tolerance.is_finite() && tolerance > 0.0 && tolerance < 1.0 {
        Ok(tolerance)
    } else {
        Err(Error::invalid(
            "tolerance",
            tolerance,
            "a relative accuracy in (0, 1), e.g. 1e-8",
        ))
    }
}

/// refines from `start` until `change(level_n, level_next)` (the largest relative change of
/// the solver's outputs; it may complete lazy parts of both levels) is at most `tolerance`.
/// `what` names the solve in errors.
pub fn refine<L>(
    what: &str,
    start: usize,
    n_max: usize,
    tolerance: f64,
    floor: f64,
    mut level: impl FnMut(usize) -> Result<L>,
    mut change: impl FnMut(&mut L, &mut L) -> Result<f64>,
) -> Result<Accepted<L>> {
    check_tolerance(tolerance)?;
    let mut n = start.max(2);
    let mut current = level(n)?;
    let mut previous: Option<f64> = None;
    // the smallest change so far, its resolution, and the levels since
    let mut best: Option<(f64, usize)> = None;
    let mut since_best = 0usize;
    loop {
        let m = next_resolution(n);
        if m > n_max {
            return Err(Error::not_converged(
                what,
                match previous {
                    None => format!(
                        "the resolution this case needs from the start ({n}, set by a/H) leaves no \
                         room to measure the error below the limit of {n_max}: the contact is too \
                         many coating thicknesses wide for the dense solver (a thicker coating or a \
                         smaller load lowers a/H)"
                    ),
                    Some(d) => format!(
                        "the outputs still change by {d:.1e} at resolution {n} (target \
                         {tolerance:.0e}, limit {n_max}); relax the tolerance or raise the \
                         resolution limit (Accuracy::n_max)"
                    ),
                },
            ));
        }
        let mut finer = level(m)?;
        let d = change(&mut current, &mut finer)?;
        if d.is_finite() {
            let estimate = d.max(floor);
            if estimate <= tolerance {
                return Ok(Accepted {
                    level: current,
                    n,
                    check: finer,
                    check_n: m,
                    estimate,
                });
            }
            if let Some(p) = previous {
                if d > 0.5 * p && d < 1e3 * floor {
                    return Err(Error::not_converged(
                        what,
                        format!(
                            "the change between resolutions stalls at {d:.1e} near the rounding \
                             floor of this case ({floor:.0e}); the tolerance {tolerance:.0e} is \
                             below what it attains"
                        ),
                    ));
                }
            }
            match best {
                Some((b, _)) if d >= b => since_best += 1,
                _ => {
                    best = Some((d, n));
                    since_best = 0;
                }
            }
            if since_best >= STALL_LEVELS {
                let (b, bn) = best.unwrap_or((d, n));
                return Err(Error::not_converged(
                    what,
                    format!(
                        "the change between resolutions stalls at {d:.1e}: no smaller than its \
                         best {b:.1e} (resolution {bn}) for {STALL_LEVELS} refinements, so the \
                         target {tolerance:.0e} is below what this case attains (rounding or \
                         conditioning); relax the tolerance to about {:.0e}",
                        10.0 * b
                    ),
                ));
            }
            previous = Some(d);
        }
        current = finer;
        n = m;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// a model sequence $x_N = 1 + 0.5^N$: the returned level's true error is its estimate
    /// to within the finer level's error, and a target below the floor is refused.
    #[test]
    fn model_sequence_is_accepted_with_its_true_error() {
        let value = |n: usize| 1.0 + 0.5f64.powi(n as i32);
        let a = refine(
            "model",
            4,
            1000,
            1e-6,
            1e-15,
            |n| Ok(value(n)),
            |a, b| Ok((*a - *b).abs() / b.abs()),
        )
        .unwrap();
        let true_err = (a.level - 1.0).abs();
        assert!(a.estimate <= 1e-6);
        let ratio = true_err / a.estimate;
        assert!((0.99..1.01).contains(&ratio), "ratio {ratio}");
        let e = refine(
            "model",
            4,
            1000,
            1e-17,
            1e-13,
            |n| Ok(value(n) + 1e-13 * (n as f64).sin()),
            |a, b| Ok((*a - *b).abs() / b.abs()),
        )
        .unwrap_err();
        assert!(e.to_string().contains("stalls"), "{e}");
        // noise far above the stated floor: refused after STALL_LEVELS refinements without a
        // new smallest change, not refined up to the limit
        let calls = std::cell::Cell::new(0usize);
        let e = refine(
            "noisy model",
            4,
            1_000_000,
            1e-12,
            1e-16,
            |n| {
                calls.set(calls.get() + 1);
                Ok(1.0 + 0.5f64.powi(n as i32) + 1e-9 * (n as f64).sin())
            },
            |a, b| Ok((*a - *b).abs() / b.abs()),
        )
        .unwrap_err();
        assert!(e.to_string().contains("stalls"), "{e}");
        assert!(calls.get() < 30, "{} levels", calls.get());
        assert!(check_tolerance(0.0).is_err() && check_tolerance(f64::NAN).is_err());
    }

    #[test]
    fn resolutions_grow_by_half_and_stay_even() {
        assert_eq!(next_resolution(8), 12);
        assert_eq!(next_resolution(12), 18);
        assert_eq!(next_resolution(18), 28);
        assert_eq!(next_resolution(2), 4);
        assert_eq!(next_resolution(3), 6);
    }
}
