//! the coated pair: layer (shear modulus $\mu_1$, Poisson ratio $\nu_1$, thickness $H$) bonded to a
//! substrate ($\mu_0$, $\nu_0$), described by the dimensionless $\Gamma = \mu_1/\mu_0$.
//!
//! $\Gamma = 0$ is a rigid substrate (then $\nu_0$ plays no part); $\Gamma = 1$ with
//! $\nu_1 = \nu_0$ is a homogeneous body.

use crate::error::{Error, Result};

/// material data of one coated body, in the paper's dimensionless form.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Materials {
    /// $\Gamma = \mu_1 / \mu_0$, layer over substrate shear modulus; 0 is a rigid substrate.
    pub mu_ratio: f64,
    /// $\nu_1$, Poisson ratio of the layer.
    pub nu1: f64,
    /// $\nu_0$, Poisson ratio of the substrate (ignored when `mu_ratio == 0`).
    pub nu0: f64,
}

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

impl Materials {
    /// validated constructor; `mu_ratio = 0` is the rigid substrate and `nu0` is then ignored
    /// (pass any value, for example `0.0`).
    pub fn new(mu_ratio: f64, nu1: f64, nu0: f64) -> Result<Self> {
        check_non_negative("mu_ratio", mu_ratio)?;
        check_poisson("nu1", nu1)?;
        let nu0 = if mu_ratio == 0.0 {
            0.0
        } else {
            check_poisson("nu0", nu0)?
        };
        Ok(Materials { mu_ratio, nu1, nu0 })
    }

    /// a layer on a rigid substrate.
    pub fn rigid_substrate(nu1: f64) -> Result<Self> {
        Self::new(0.0, nu1, 0.0)
    }

    /// a homogeneous body (layer and substrate identical).
    pub fn homogeneous(nu: f64) -> Result<Self> {
        Self::new(1.0, nu, nu)
    }

    /// true for a rigid substrate.
    pub fn is_rigid_substrate(&self) -> bool {
        self.mu_ratio == 0.0
    }

    /// true when layer and substrate are the same material (the layered kernels vanish).
    pub fn is_homogeneous(&self) -> bool {
        self.mu_ratio == 1.0 && self.nu1 == self.nu0
    }

    /// $\kappa_1 = 3 - 4\nu_1$.
    pub fn kappa1(&self) -> f64 {
        3.0 - 4.0 * self.nu1
    }

    /// $\kappa_0 = 3 - 4\nu_0$.
    pub fn kappa0(&self) -> f64 {
        3.0 - 4.0 * self.nu0
    }
}
