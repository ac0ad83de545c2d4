//! a solver: the accuracy it works to and the kernel transforms it has built.
//!
//! every solve needs the cosine transforms of its pair's kernels; building them dominates a
//! cold solve. A [`Solver`] owns a [`TransformCache`], so a table, a figure sweep or one
//! thread of a design sweep builds each transform once. The free functions
//! ([`crate::normal::solve_normal`] and its siblings) are the same solves with a fresh cache.

use crate::accuracy::Accuracy;
use crate::error::Result;
use crate::kernels::PairCompliance;
use crate::normal::{solve_normal_galerkin_with, solve_normal_with, Method, NormalSolution};
use crate::slip::SlipProblem;
use crate::tangential::{
    solve_tangential_galerkin_with, solve_tangential_with, TangentialSolution,
};
use crate::transform::TransformCache;

/// solves to one [`Accuracy`], reusing the transforms it has built.
#[derive(Debug, Default)]
pub struct Solver {
    /// the accuracy every solve works to.
    pub accuracy: Accuracy,
    transforms: TransformCache,
}

impl Solver {
    /// a solver with an empty cache.
    pub fn new(accuracy: Accuracy) -> Self {
        Solver {
            accuracy,
            transforms: TransformCache::new(),
        }
    }

    /// the transforms built so far.
    pub fn transforms(&self) -> &TransformCache {
        &self.transforms
    }

    /// frictionless normal contact of `pair` at $a/H$ by `method`
    /// ([`crate::normal::solve_normal`], [`crate::normal::solve_normal_galerkin`]).
    pub fn normal(
        &self,
        pair: impl Into<PairCompliance>,
        a_over_h: f64,
        method: Method,
    ) -> Result<NormalSolution> {
        let pair = pair.into();
        match method {
            Method::Nystrom => solve_normal_with(&self.transforms, &pair, a_over_h, &self.accuracy),
            Method::Galerkin => {
                solve_normal_galerkin_with(&self.transforms, &pair, a_over_h, &self.accuracy)
            }
        }
    }

    /// tangential loading without slip ([`crate::tangential::solve_tangential`],
    /// [`crate::tangential::solve_tangential_galerkin`]).
    pub fn tangential(
        &self,
        pair: impl Into<PairCompliance>,
        a_over_h: f64,
        method: Method,
    ) -> Result<TangentialSolution> {
        let pair = pair.into();
        match method {
            Method::Nystrom => {
                solve_tangential_with(&self.transforms, &pair, a_over_h, &self.accuracy)
            }
            Method::Galerkin => {
                solve_tangential_galerkin_with(&self.transforms, &pair, a_over_h, &self.accuracy)
            }
        }
    }

    /// the normal coefficients of `pair` at $a/H$ by the route the size of the problem calls
    /// for ([`crate::thin::route`]: the dense Nystrom solver, or the fast thin-coating solver
    /// from $a/H = 30$ on), with the plan naming it; refused before allocating when neither fits.
    pub fn coefficients(
        &self,
        pair: impl Into<PairCompliance>,
        a_over_h: f64,
    ) -> Result<(crate::thin::route::NormalCoefficients, crate::thin::Plan)> {
        crate::thin::route::normal_coefficients(
            &self.transforms,
            &pair.into(),
            a_over_h,
            &self.accuracy,
        )
    }

    /// the no-slip tangential compliance $C_x\mu^*a$ and its error estimate by the route the
    /// size of the problem calls for, with the plan.
    pub fn tangential_compliance(
        &self,
        pair: impl Into<PairCompliance>,
        a_over_h: f64,
    ) -> Result<(crate::thin::route::TangentialCompliance, crate::thin::Plan)> {
        crate::thin::route::tangential_compliance(
            &self.transforms,
            &pair.into(),
            a_over_h,
            &self.accuracy,
        )
    }

    /// the micro-slip problem at $a/H$ (its normal solution and kernels, shared by every stick
    /// ratio).
    pub fn slip(&self, pair: impl Into<PairCompliance>, a_over_h: f64) -> Result<SlipProblem> {
        SlipProblem::new_with(&self.transforms, &pair.into(), a_over_h, &self.accuracy)
    }
}
