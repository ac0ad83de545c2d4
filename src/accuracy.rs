//! the one set of accuracy controls every solver takes.

use crate::transform::BetaRule;

/// what accuracy to solve to, and the resolution limits of the refinement loop
/// ([`crate::fredholm::adaptive`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Accuracy {
    /// target relative accuracy of the outputs (default $10^{-8}$); each solver refines until
    /// its outputs change by less than this against the next resolution.
    pub tolerance: f64,
    /// the $\beta$ quadrature of the kernel transforms.
    pub beta_rule: BetaRule,
    /// smallest first resolution (Nystrom nodes or Chebyshev terms); `None` takes the
    /// solver's own (which also grows with $a/H$).
    pub n_start: Option<usize>,
    /// largest resolution tried before the solve reports that it did not converge; `None`
    /// takes the solver's own.
    pub n_max: Option<usize>,
    /// bytes one solve may allocate (default 1 GiB): the size of a request is estimated
    /// before anything is allocated and a request beyond it is refused, naming the input that
    /// drives it ([`crate::thin::route`]).
    pub memory_budget: usize,
}

impl Default for Accuracy {
    fn default() -> Self {
        Accuracy {
            tolerance: 1e-8,
            beta_rule: BetaRule::default(),
            n_start: None,
            n_max: None,
            memory_budget: crate::thin::DEFAULT_MEMORY_BUDGET,
        }
    }
}

impl Accuracy {
    /// the default controls at target `tolerance`.
    pub fn with_tolerance(tolerance: f64) -> Self {
        Accuracy {
            tolerance,
            ..Accuracy::default()
        }
    }

    /// the first resolution, or the solver's default `d`.
    pub fn start_or(&self, d: usize) -> usize {
        self.n_start.unwrap_or(d)
    }

    /// the resolution limit, or the solver's default `d`.
    pub fn max_or(&self, d: usize) -> usize {
        self.n_max.unwrap_or(d)
    }
}
