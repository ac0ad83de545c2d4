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
    /// has a tail of $10^{-10}$ at $a/H = 5$). The edge value $G(1)$ the solve's tolerance
    /// leaves is removed through $P_2$ (no load) and added to the solution's `error_estimate`,
    /// which the traction carries; at
    /// $a/H = 0$ it is Hertz's pressure.
    pub fn traction(&self) -> SurfaceTraction {
        let m = self.g.coeffs().len() + 16;
        let (s, w) = half_range_rule(m);
        let values: Vec<f64> = s.iter().map(|&x| self.g.eval(x)).collect();
        let scale = 1.0 / (2.0 * self.integral_g);
        let g = EvenLegendre::through(&s, &w, &values);
        let mut cos: Vec<f64> = g.coeffs().iter().map(|c| c * scale).collect();
        // the edge value G(1), zero in exact arithmetic, is left by the solve's tolerance
        // (1e-13 of the peak at tolerance 1e-8): removed through P_2 (P_2(1) = 1, no load),
        // so that the pressure vanishes at the edge and its fields stay bounded there
        let edge: f64 = cos.iter().sum();
        if cos.len() > 2 {
            cos[2] -= edge;
        }
        let peak = cos
            .iter()
            .map(|c| c.abs())
            .sum::<f64>()
            .max(f64::MIN_POSITIVE);
        SurfaceTraction {
            parts: vec![TractionPart::Pressure(Spectrum {
                pieces: vec![Piece::centred(1.0, cos, vec![])],
            })],
            error_estimate: self.error_estimate + edge.abs() / peak,
        }
    }
}
