//! the normal solution's surface traction as data for [`crate::fields`].

use super::NormalSolution;
use crate::fields::{Piece, Spectrum, SurfaceTraction, TractionPart};
use crate::fredholm::nystrom::half_range_rule;
use crate::tangential::shape::EvenLegendre;

impl NormalSolution {
    /// the contact pressure over the mean pressure $P_z/(\pi a^2)$, lengths over $a$: the
    /// spectrum $P(\kappa) = \frac1{2\int_0^1G}\int_0^1 G(t)\cos\kappa t\,dt$ with Copson's function
    /// $G$ as the even polynomial through its values at the $m$ positive nodes of a $2m$-point
    /// Gauss rule, $m$ = (terms of its Chebyshev series on $[0, 1]$) + 16. $G$ is even and
    /// analytic, so this series converges geometrically (the projection of the even extension
    /// of the Chebyshev series on $[0, 1]$, whose odd derivatives at 0 are not exactly zero,
    /// has a tail of $10^{-10}$ at $a/H = 5$). Carries the solution's `error_estimate`; at
    /// $a/H = 0$ it is Hertz's pressure.
    pub fn traction(&self) -> SurfaceTraction {
        let m = self.g.coeffs().len() + 16;
        let (s, w) = half_range_rule(m);
        let values: Vec<f64> = s.iter().map(|&x| self.g.eval(x)).collect();
        let scale = 1.0 / (2.0 * self.integral_g);
        let g = EvenLegendre::through(&s, &w, &values);
        SurfaceTraction {
            parts: vec![TractionPart::Pressure(Spectrum {
                pieces: vec![Piece::centred(
                    1.0,
                    g.coeffs().iter().map(|c| c * scale).collect(),
                    vec![],
                )],
            })],
            error_estimate: self.error_estimate,
        }
    }
}
