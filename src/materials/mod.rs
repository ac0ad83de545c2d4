//! what the bodies are made of and how they are shaped.
//!
//! two levels, one per use:
//! * physical, SI units: an isotropic [`Elastic`] material, a [`Body`] (a sphere or a flat, made
//!   rigid, homogeneous, or coated on an elastic or rigid substrate) and a [`Pair`] of two bodies;
//! * dimensionless, as the integral equations see one coated body: [`CoatedHalfSpace`]
//!   ($\Gamma = \mu_1/\mu_0$, $\nu_1$, $\nu_0$; the coating thickness is the unit of length).
//!
//! the combined surface response of a pair, in the units of the integral equations, is
//! [`crate::kernels::PairCompliance`].

mod body;
mod coated;
mod elastic;
mod pair;

pub use body::{Body, BodyMaterial, Shape, Substrate};
pub use coated::{check_mu_ratio, CoatedHalfSpace, MU_RATIO_MAX};
pub use elastic::Elastic;
pub use pair::Pair;

use crate::error::{Error, Result};

/// the valid range of a Poisson ratio, as printed in messages.
pub const NU_RANGE: &str = "a finite number in (-1, 0.5)";

/// checks a Poisson ratio.
pub fn check_poisson(field: &str, nu: f64) -> Result<f64> {
    if nu.is_finite() && nu > -1.0 && nu < 0.5 {
        Ok(nu)
    } else {
        Err(Error::invalid(field, nu, NU_RANGE))
    }
}

/// checks a non-negative finite number.
pub fn check_non_negative(field: &str, x: f64) -> Result<f64> {
    if x.is_finite() && x >= 0.0 {
        Ok(x)
    } else {
        Err(Error::invalid(field, x, "a finite number >= 0"))
    }
}

/// checks a positive finite number; `unit` is appended to the range in messages.
pub fn check_positive(field: &str, x: f64, unit: &str) -> Result<f64> {
    if x.is_finite() && x > 0.0 {
        Ok(x)
    } else {
        let range = if unit.is_empty() {
            "a finite number > 0".to_string()
        } else {
            format!("a finite number > 0 ({unit})")
        };
        Err(Error::invalid(field, x, &range))
    }
}
