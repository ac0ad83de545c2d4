//! Hertz contact of two identical homogeneous spheres, in the paper's normalisation
//! ($R$ the effective radius of the pair, coefficients over the layer's $\mu_1, \nu_1$).
//!
//! a homogeneous pair has $\delta = a^2/R$, $a^3 = 3(1-\nu)P_zR/(4\mu)$ and the pressure
//! $p = \tfrac32 \frac{P_z}{\pi a^2}\sqrt{1 - r^2/a^2}$, hence $C_1 = 1$, $C_2 = 3\pi/8$,
//! $C_3 = 3/2$.

use std::f64::consts::PI;

/// $(C_1, C_2, C_3)$ of a homogeneous pair: $(1, 3\pi/8, 3/2)$.
pub fn coefficients() -> (f64, f64, f64) {
    (1.0, 3.0 * PI / 8.0, 1.5)
}

/// the coefficients of a pair whose response is that of the substrate alone (a vanishing
/// layer, $a/H \to \infty$ with $\Gamma > 0$), still in the layer's normalisation:
/// $C_1 = 1$, $C_2 = \tfrac{3\pi}{8}\,\Gamma(1-\nu_0)/(1-\nu_1)$, $C_3 = 3/2$.
pub fn substrate_coefficients(mu_ratio: f64, nu1: f64, nu0: f64) -> (f64, f64, f64) {
    (
        1.0,
        3.0 * PI / 8.0 * mu_ratio * (1.0 - nu0) / (1.0 - nu1),
        1.5,
    )
}

/// Hertz pressure over the mean pressure at $\rho = r/a$: $\tfrac32\sqrt{1-\rho^2}$.
pub fn pressure(rho: f64) -> f64 {
    if rho.abs() < 1.0 {
        1.5 * (1.0 - rho * rho).sqrt()
    } else {
        0.0
    }
}

/// Huber's (1904) closed-form stresses below a Hertz contact, over the peak pressure $p_0$:
/// $(\sigma_{zz}, \sigma_{rz})$ at $(r/a, z/a)$, $z$ into the body, compression negative.
///
/// with $u$ the positive root of $r^2/(a^2+u) + z^2/u = 1$ (lengths over $a$):
/// $\sigma_{zz}/p_0 = -(z/\sqrt u)^3\, u/(u^2 + z^2)$ and
/// $\sigma_{rz}/p_0 = -\frac{r z^2}{u^2 + z^2}\frac{\sqrt u}{1 + u}$ (Johnson, *Contact
/// Mechanics*, eqs 3.45).
pub fn huber_stresses(rho: f64, depth: f64) -> (f64, f64) {
    let (r2, z2) = (rho * rho, depth * depth);
    // u^2 - (r^2 + z^2 - 1) u - z^2 = 0
    let b = r2 + z2 - 1.0;
    let u = 0.5 * (b + (b * b + 4.0 * z2).sqrt());
    let su = u.sqrt();
    let zz = -(depth / su).powi(3) * u / (u * u + z2);
    let rz = -rho * z2 / (u * u + z2) * su / (1.0 + u);
    (zz, rz)
}
