//! a coated half-space in the paper's dimensionless form: a layer (shear modulus $\mu_1$, Poisson
//! ratio $\nu_1$, thickness $H$, the unit of length) bonded to a substrate ($\mu_0$, $\nu_0$),
//! described by $\Gamma = \mu_1/\mu_0$.
//!
//! $\Gamma = 0$ is a rigid substrate (then $\nu_0$ plays no part); $\Gamma = 1$ with
//! $\nu_1 = \nu_0$ is a homogeneous body.

use super::check_poisson;
use crate::error::Error;
use crate::error::Result;

/// the largest layer-over-substrate modulus ratio $\Gamma$ solved: beyond it the coating is a
/// plate on a foundation whose bending length $\sim H\Gamma^{1/3}$ narrows the kernel's
/// long-wave feature below what the transforms resolve in bounded time and memory (measured:
/// $\Gamma = 10^6$ at $a/H = 5$ in 0.4 s, $10^8$ in 11 s and 670 MB, $10^{12}$ does not
/// converge).
pub const MU_RATIO_MAX: f64 = 1e6;

/// checks $\Gamma \in [0,$ [`MU_RATIO_MAX`]$]$; `field` names it in the message.
pub fn check_mu_ratio(field: &str, mu_ratio: f64) -> Result<f64> {
    if mu_ratio.is_finite() && (0.0..=MU_RATIO_MAX).contains(&mu_ratio) {
        Ok(mu_ratio)
    } else {
        Err(Error::invalid(
            field,
            mu_ratio,
            &format!(
                "a layer-over-substrate shear modulus ratio in [0, {MU_RATIO_MAX:e}] (0: a rigid \
                 substrate; a coating more than {MU_RATIO_MAX:e} times stiffer than its substrate is \
                 a plate on a foundation)"
            ),
        ))
    }
}

/// one coated body's material in the paper's dimensionless form (the thickness is the unit of
/// length, the layer's shear modulus the unit of stress).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CoatedHalfSpace {
    /// $\Gamma = \mu_1 / \mu_0$, layer over substrate shear modulus; 0 is a rigid substrate.
    pub mu_ratio: f64,
    /// $\nu_1$, Poisson ratio of the layer.
    pub nu1: f64,
    /// $\nu_0$, Poisson ratio of the substrate (ignored when `mu_ratio == 0`).
    pub nu0: f64,
}

impl CoatedHalfSpace {
    /// validated constructor; `mu_ratio = 0` is the rigid substrate and `nu0` is then ignored
    /// (pass any value, for example `0.0`).
    pub fn new(mu_ratio: f64, nu1: f64, nu0: f64) -> Result<Self> {
        check_mu_ratio("mu_ratio", mu_ratio)?;
        check_poisson("nu1", nu1)?;
        let nu0 = if mu_ratio == 0.0 {
            0.0
        } else {
            check_poisson("nu0", nu0)?
        };
        Ok(CoatedHalfSpace { mu_ratio, nu1, nu0 })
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
