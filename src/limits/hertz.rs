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

/// Huber's (1904) complete field below a Hertz contact (Johnson, *Contact Mechanics*, eqs
/// 3.44-3.45; the sign of $\sigma_\theta$'s second term checked by its axis and surface limits), over the peak pressure $p_0$: $(\sigma_r, \sigma_\theta, \sigma_z, \tau_{rz})$ at
/// $(r/a, z/a)$ for Poisson ratio `nu`, $z$ into the body, compression negative. With $u$ the
/// positive root of $r^2/(1+u) + z^2/u = 1$ and $s = z/\sqrt u$:
/// $$ \frac{\sigma_r}{p_0} = \frac{1-2\nu}{3r^2}(1 - s^3) + s^3\frac{u}{u^2+z^2} +
///    s\Big[\frac{(1-\nu)u}{1+u} + (1+\nu)\sqrt u\arctan\frac1{\sqrt u} - 2\Big], $$
/// $$ \frac{\sigma_\theta}{p_0} = -\frac{1-2\nu}{3r^2}(1 - s^3) -
///    s\Big[2\nu + \frac{(1-\nu)u}{1+u} - (1+\nu)\sqrt u\arctan\frac1{\sqrt u}\Big], $$
/// $\sigma_z$, $\tau_{rz}$ as in [`huber_stresses`]. The root is formed without cancellation
/// ($u = 2z^2/(\sqrt{b^2+4z^2} - b)$ for $b = r^2 + z^2 - 1 < 0$), and $(1 - s^3)/r^2 =
/// (1+s+s^2)/((1+u)(1+s))$ (from $1 - s^2 = r^2/(1+u)$), which is also the axis limit
/// ($\sigma_r = \sigma_\theta = -(1+\nu)(1 - z\arctan(1/z)) + \tfrac12(1+z^2)^{-1}$); on the
/// surface Johnson's 3.41: inside $\sigma_r = \frac{1-2\nu}{3r^2}[1 - (1-r^2)^{3/2}] - \sqrt{1-r^2}$,
/// $\sigma_\theta = -\frac{1-2\nu}{3r^2}[1 - (1-r^2)^{3/2}] - 2\nu\sqrt{1-r^2}$, outside
/// $\sigma_r = -\sigma_\theta = (1-2\nu)/(3r^2)$.
pub fn huber_field(rho: f64, depth: f64, nu: f64) -> [f64; 4] {
    let (r2, z2) = (rho * rho, depth * depth);
    if depth == 0.0 {
        if rho == 0.0 {
            return [-0.5 * (1.0 + 2.0 * nu), -0.5 * (1.0 + 2.0 * nu), -1.0, 0.0];
        }
        if rho < 1.0 {
            let root = (1.0 - r2).sqrt();
            let a = (1.0 - 2.0 * nu) / (3.0 * r2) * (1.0 - root * root * root);
            return [a - root, -a - 2.0 * nu * root, -root, 0.0];
        }
        let a = (1.0 - 2.0 * nu) / (3.0 * r2);
        return [a, -a, 0.0, 0.0];
    }
    let b = r2 + z2 - 1.0;
    let disc = (b * b + 4.0 * z2).sqrt();
    let u = if b >= 0.0 {
        0.5 * (b + disc)
    } else {
        2.0 * z2 / (disc - b)
    };
    let su = u.sqrt();
    let s = depth / su;
    let s3 = s * s * s;
    let zz = -s3 * u / (u * u + z2);
    let rz = -rho * z2 / (u * u + z2) * su / (1.0 + u);
    let atan = su * (1.0 / su).atan();
    // 1 - s^2 = r^2/(1 + u) exactly, so (1 - s^3)/r^2 = (1 + s + s^2)/((1 + u)(1 + s)): no
    // cancellation near the axis, and the axis limit is the same expression
    let a = (1.0 - 2.0 * nu) / 3.0 * (1.0 + s + s * s) / ((1.0 + u) * (1.0 + s));
    let rr = a + s3 * u / (u * u + z2) + s * ((1.0 - nu) * u / (1.0 + u) + (1.0 + nu) * atan - 2.0);
    let tt = -a - s * (2.0 * nu + (1.0 - nu) * u / (1.0 + u) - (1.0 + nu) * atan);
    [rr, tt, zz, rz]
}
