//! the thin bonded layer on a rigid base as a Winkler foundation.
//!
//! when $H \ll a$ the layer, bonded to a rigid base and loaded without shear, deforms in
//! uniaxial strain: $p = k\,w$ with $k = 2\mu_1(1-\nu_1)/((1-2\nu_1)H)$. With
//! $w = \tfrac12(\delta - r^2/(2R))$ the pressure is parabolic and vanishes at $r = a$, so
//! $\delta = a^2/(2R)$, $P_z = \pi k a^4/(8R)$ and
//! $$ C_1 = \tfrac12, \qquad C_3 = 2, \qquad C_2\,\frac{a}{H} = \frac{2(1-2\nu_1)}{(1-\nu_1)^2}. $$
//! (for $\nu_1 \to \tfrac12$ the foundation stiffens without bound and the limit changes
//! character: the layer then squeezes out sideways.)

/// $(C_1, C_2, C_3)$ of the Winkler limit at $\lambda = a/H$.
pub fn winkler_coefficients(nu1: f64, a_over_h: f64) -> (f64, f64, f64) {
    (
        0.5,
        2.0 * (1.0 - 2.0 * nu1) / ((1.0 - nu1) * (1.0 - nu1) * a_over_h),
        2.0,
    )
}

/// the Winkler stiffness $k H/\mu_1 = 2(1-\nu_1)/(1-2\nu_1)$.
pub fn winkler_stiffness(nu1: f64) -> f64 {
    2.0 * (1.0 - nu1) / (1.0 - 2.0 * nu1)
}
