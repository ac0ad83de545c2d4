//! quadrature rules: Gauss-Legendre nodes and weights, composite rules on panels.
//!
//! every integral the solvers need is over a finite interval of a smooth integrand (the
//! semi-infinite $\beta$ integrals are truncated where the layered kernels have decayed below
//! rounding, see [`crate::transform`]).

mod composite;
mod gauss_legendre;

pub use composite::{composite_rule, Rule};
pub use gauss_legendre::{gauss_legendre, gauss_legendre_on};
