//! the no-slip tangential solution's surface traction as data for [`crate::fields`].

use super::TangentialSolution;
use crate::fields::{Piece, Spectrum, SurfaceTraction, TractionPart};
use crate::transform::legendre::LegendreSeries;

impl TangentialSolution {
    /// the surface shear $q_x + iq_y = q_0 + q_2e^{2i\theta}$ on the body over $P_x/(\pi a^2)$,
    /// lengths over $a$ ([`crate::tangential`]): with $h = Y/\sigma^2$ and
    /// $\int Y\,\mathrm{qf}(\kappa t) = \kappa^{-1}\int th\sin\kappa t - \int t^2h\cos\kappa t$,
    /// $$ Q_0 = \frac{1}{2\int_0^1X}\Big[\int_0^1(X + \varepsilon t^2h)\cos\kappa t - \frac\varepsilon\kappa\int_0^1 th\sin\kappa t\Big],\quad
    ///    Q_2 = \frac{1}{2\int_0^1X}\Big[-\int_0^1 t^2h\cos\kappa t + \frac1\kappa\int_0^1 th\sin\kappa t\Big], $$
    /// $\varepsilon = \nu_1/(2-\nu_1)$, from the even Legendre series of $X$ and $h$ (exact
    /// products by $t$), with the solution's `error_estimate`. The traction is singular like
    /// $(1-\rho^2)^{-1/2}$ at the edge (no slip).
    pub fn traction(&self) -> SurfaceTraction {
        let eps = self.pair.nu() / (2.0 - self.pair.nu());
        let scale = 1.0 / (2.0 * self.integral_x_of_shape());
        let x = self.x_shape.coeffs().to_vec();
        let th = LegendreSeries {
            coeffs: self.h_shape.coeffs().to_vec(),
        }
        .times_t();
        let t2h = th.times_t();
        let n = x.len().max(t2h.coeffs.len());
        let at = |v: &[f64], k: usize| v.get(k).copied().unwrap_or(0.0);
        let q0_cos: Vec<f64> = (0..n)
            .map(|k| scale * (at(&x, k) + eps * at(&t2h.coeffs, k)))
            .collect();
        let q0_sin: Vec<f64> = th.coeffs.iter().map(|c| -scale * eps * c).collect();
        let q2_cos: Vec<f64> = t2h.coeffs.iter().map(|c| -scale * c).collect();
        let q2_sin: Vec<f64> = th.coeffs.iter().map(|c| scale * c).collect();
        SurfaceTraction {
            parts: vec![TractionPart::Shear {
                symmetric: Spectrum {
                    pieces: vec![Piece::centred(1.0, q0_cos, q0_sin)],
                },
                asymmetric: Spectrum {
                    pieces: vec![Piece::centred(1.0, q2_cos, q2_sin)],
                },
            }],
            error_estimate: self.error_estimate,
        }
    }

    /// $\int_0^1 X = 1/(4C_x\mu_1a)$.
    fn integral_x_of_shape(&self) -> f64 {
        1.0 / (4.0 * self.compliance)
    }
}
