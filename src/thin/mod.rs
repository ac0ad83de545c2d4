//! fast solvers for thin coatings, $a/H$ from about 10 to $10^4$ and beyond: cost about
//! linear in $a/H$ (times logarithms), memory linear.
//!
//! # method (derivation and measurements: `docs/thin.md`)
//! * the kernel transform $F$ at $|x| \le 2\lambda$ without an $O(\lambda^2)$ table:
//!   [`crate::transform::far`] (table to $X_0 = 32$, a rotated contour beyond);
//! * the equations on $[-1, 1]$, where the even solutions turn the Toeplitz + Hankel kernels
//!   in $\sigma \mp \tau$ into convolutions, on uniform panels of width $\sim 2/\lambda$ with
//!   $m$ Gauss nodes each ([`grid`]): the matrix is block Toeplitz, applied by FFT
//!   ([`toeplitz`]) inside conjugate gradients or GMRES ([`krylov`]), preconditioned by the
//!   inverse of its own block-circulant embedding;
//! * accuracy by refinement of the panel width on the shared loop
//!   [`crate::fredholm::adaptive`]: the returned level is the coarser one, its estimate the
//!   measured change;
//! * bounded resources: each level's memory is estimated before anything is allocated
//!   and a request beyond [`FastOptions::memory_budget`] is refused naming the limit;
//! * [`route`] chooses between these and the dense solvers and names its choice.
//!
//! every solver takes the kernel's transform ([`WideTransform`]) and the few material
//! numbers its equations contain, not the materials: the compliance of a pair of different
//! bodies drops in as another kernel.

pub mod grid;
pub mod krylov;
pub mod normal;
pub mod route;
pub mod tangential;
pub mod toeplitz;

pub use normal::{solve_normal_fast, FastNormal};
pub use route::{plan, Plan, Problem, Route};
pub use tangential::{solve_tangential_fast, FastTangential, TangentialTransforms};

use crate::error::{Error, Result};
pub use crate::transform::far::WideTransform;

/// the default memory budget of one fast or dense solve: 1 GiB.
pub const DEFAULT_MEMORY_BUDGET: usize = 1 << 30;

/// accuracy and resource controls of the fast solvers.
#[derive(Debug, Clone, Copy)]
pub struct FastOptions {
    /// target relative accuracy of the outputs (default $10^{-8}$).
    pub tolerance: f64,
    /// Gauss nodes per panel (default 8: at a/H = 1e4, 0.9 s and 100 MB for the normal solve
    /// against 1.2 s with 10 and 0.7 s with 6, whose estimates are coarser).
    pub nodes_per_panel: usize,
    /// largest number of panels on $[0, 1]$ tried.
    pub max_half_panels: usize,
    /// largest number of Krylov iterations per solve.
    pub max_iterations: usize,
    /// bytes one level may allocate.
    pub memory_budget: usize,
}

impl Default for FastOptions {
    fn default() -> Self {
        FastOptions {
            tolerance: 1e-8,
            nodes_per_panel: 8,
            max_half_panels: 1 << 22,
            max_iterations: 2000,
            memory_budget: DEFAULT_MEMORY_BUDGET,
        }
    }
}

/// refuses a level of `bytes` beyond the budget, naming the input that drives it.
pub(crate) fn check_budget(
    what: &str,
    a_over_h: f64,
    bytes: usize,
    options: &FastOptions,
) -> Result<()> {
    if bytes > options.memory_budget {
        return Err(Error::invalid(
            "a_over_h",
            a_over_h,
            &format!(
                "a value whose fast {what} solve fits the memory budget of {} MB (this \
                 resolution needs {} MB; memory grows linearly in a/H and with the accuracy \
                 asked): a smaller a/H, a looser tolerance or a larger budget",
                options.memory_budget >> 20,
                bytes >> 20
            ),
        ));
    }
    Ok(())
}
