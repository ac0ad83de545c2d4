//! the slow twin of [`super::stress`]: the whole field at one point as the ten Hankel sums of
//! [`super::spectral`] with the whole mode field (half-space included, no split) on a plain
//! wavenumber rule, summed against libm's Bessel functions.
//!
//! the integrands decay like $e^{-\kappa z}$ only, so the rule runs to $\kappa = 42/z$
//! ($e^{-42} \approx 6\cdot10^{-19}$) on Gauss panels of 24 points no wider than $\min(1/2,
//! 6/(1+\rho))$ (at most 6 radians of $\cos\kappa t\,J_n(\kappa\rho)$ per panel): many thousand
//! nodes per point, and nothing at the surface itself ($z > 0$ is required). It shares with
//! the fast route only the spectra ([`super::traction::Spectrum::value`]), the mode fields
//! ([`crate::kernels::depth`], tested against the raw-basis twin) and the assembly of the ten
//! sums (tested by Huber's and Hamilton's closed forms).

use crate::error::{Error, Result};
use crate::kernels::depth::half_space_mode;
use crate::kernels::{LayeredBody, ModeLoad};
use crate::quadrature::gauss_legendre;

use super::spectral::{assemble, bessel_0_to_3, combos, ORDERS};
use super::stress::{Region, Stress, StressField};

impl StressField {
    /// the slow twin: the stress at $(x, y, z)$, $z > 0$, in `region`, by direct Bessel sums of
    /// the whole field.
    pub fn stress_direct_in(&self, region: Region, x: f64, y: f64, depth: f64) -> Result<Stress> {
        if !(depth.is_finite() && depth > 0.0) {
            return Err(Error::invalid(
                "depth",
                depth,
                "a finite number > 0 (the direct sums do not converge at the surface)",
            ));
        }
        // the same region checks as the fast route
        let rho = x.hypot(y);
        self.stress_in(region, x, y, depth)?;
        let body = LayeredBody::new(self.materials());
        let lambda = self.a_over_h();
        let nu1 = self.materials().nu1;
        let kappa_max = 42.0 / depth;
        let width = (6.0 / (1.0 + rho)).min(0.5);
        let panels = (kappa_max / width).ceil() as usize;
        let h = kappa_max / panels as f64;
        let (gx, gw) = gauss_legendre(24);
        let depth_h = match region {
            Region::Coating => (depth * lambda).min(1.0),
            Region::Substrate => (depth * lambda).max(1.0),
        };
        let spectra = self.spectra();
        let mut sums = [0.0; 10];
        for p in 0..panels {
            let c = h * (p as f64 + 0.5);
            for (xg, wg) in gx.iter().zip(&gw) {
                let kappa = c + 0.5 * h * xg;
                let w = 0.5 * h * wg * kappa;
                let mode = |load: ModeLoad| {
                    if lambda == 0.0 {
                        half_space_mode(load, nu1, kappa * depth)
                    } else {
                        let s = body.mode_split_unchecked(
                            load,
                            kappa / lambda,
                            depth_h,
                            region == Region::Substrate,
                        );
                        s.half_space.add_scaled(1.0, &s.correction)
                    }
                };
                let co = combos(
                    &mode(ModeLoad::Pressure),
                    &mode(ModeLoad::Shear),
                    &mode(ModeLoad::Antiplane),
                );
                let ws = [0, 1, 2].map(|s| {
                    if spectra[s].is_empty() {
                        0.0
                    } else {
                        spectra[s].value(kappa)
                    }
                });
                let j = bessel_0_to_3(kappa * rho);
                for k in 0..10 {
                    let a: f64 = (0..3).map(|s| co[k][s] * ws[s]).sum();
                    sums[k] += w * a * j[ORDERS[k] as usize];
                }
            }
        }
        let s = Stress::from_array(assemble(&sums, y.atan2(x)));
        if s.to_array().iter().all(|v| v.is_finite()) {
            Ok(s)
        } else {
            Err(Error::not_converged(
                "direct stress sums",
                "a non-finite stress",
            ))
        }
    }

    /// [`Self::stress_direct_in`] in the region of the depth.
    pub fn stress_direct(&self, x: f64, y: f64, depth: f64) -> Result<Stress> {
        self.stress_direct_in(self.region_of(depth), x, y, depth)
    }
}
