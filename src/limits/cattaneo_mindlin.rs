//! Cattaneo-Mindlin partial slip of two identical homogeneous spheres, in the paper's
//! Table 4-6 normalisation ($\gamma = c/a$, $\Delta$ the tangential displacement of one body).
//!
//! the stick circle of radius $c$ under $P_x < fP_z$ has $P_x/(fP_z) = 1 - \gamma^3$ and
//! $\Delta\mu a/P_x = \frac{3(2-\nu)(1-\gamma^2)}{16(1-\gamma^3)}$ (Mindlin's no-slip
//! $(2-\nu)/8$ at $\gamma \to 1$); the symmetric shear at the centre over $P_x/(\pi a^2)$ is
//! $-\tfrac32(1-\gamma)/(1-\gamma^3) = -\tfrac32/(1+\gamma+\gamma^2)$.

/// $P_x/(fP_z)$ at stick ratio $\gamma$.
pub fn load_ratio(stick_ratio: f64) -> f64 {
    1.0 - stick_ratio.powi(3)
}

/// the stick ratio $\gamma = (1 - P_x/(fP_z))^{1/3}$ of a load ratio in $[0, 1]$.
pub fn stick_ratio(load_ratio: f64) -> f64 {
    (1.0 - load_ratio).cbrt()
}

/// $\Delta\mu a/P_x$ at stick ratio $\gamma$ (Poisson ratio `nu`).
pub fn displacement(nu: f64, stick_ratio: f64) -> f64 {
    let g = stick_ratio;
    3.0 * (2.0 - nu) * (1.0 - g * g) / (16.0 * (1.0 - g * g * g))
}

/// the symmetric surface shear $\tfrac12[\tau_{zr} - \tau_{z\theta}]$ at $r = 0$ over
/// $P_x/(\pi a^2)$.
pub fn centre_shear(stick_ratio: f64) -> f64 {
    let g = stick_ratio;
    -1.5 / (1.0 + g + g * g)
}

#[cfg(test)]
mod tests {
    /// the limits the formulas must have: full stick is Mindlin's compliance and Hertz-like
    /// centre shear -1/2, and load ratio and stick ratio invert each other.
    #[test]
    fn limits_and_inverse() {
        let nu = 0.3;
        assert!((super::displacement(nu, 1.0 - 1e-9) - (2.0 - nu) / 8.0).abs() < 1e-8);
        assert!((super::centre_shear(1.0) + 0.5).abs() < 1e-15);
        for g in [0.1, 0.5, 0.9] {
            assert!((super::stick_ratio(super::load_ratio(g)) - g).abs() < 1e-14);
        }
    }
}
