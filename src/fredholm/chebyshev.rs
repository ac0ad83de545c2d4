//! even-Chebyshev tools shared by the Chebyshev-Galerkin solvers (normal, tangential,
//! micro-slip): Fejér's first rule on the positive half, the Volterra operator in closed form,
//! and the quadrature sizes for a kernel analytic in $|\Im\sigma| < 2/\lambda$.

use std::f64::consts::PI;

use faer::Mat;

/// the next even number $\ge n$.
pub(crate) fn even(n: usize) -> usize {
    n + n % 2
}

/// the quadrature sizes $(N_s, N_t)$ on $[-1, 1]$ for `m` unknowns at $\lambda$: the
/// Bernstein ellipse of a kernel analytic in $|\Im\sigma| < 2/\lambda$ has
/// $\ln\rho = \operatorname{asinh}(2/\lambda)$, and the margins $20/\ln\rho$, $40/\ln\rho$ put the
/// aliasing below rounding.
pub(crate) fn quadrature_sizes(lambda: f64, m: usize) -> (usize, usize) {
    let log_rho = (2.0 / lambda).asinh();
    let ns = m + (20.0 / log_rho).ceil() as usize + 16;
    let nt = 2 * m + (40.0 / log_rho).ceil() as usize + 16;
    (even(ns), even(nt))
}

/// the angles $\theta_k = (2k+1)\pi/(2n)$, $k < n/2$, of the positive half of the `n`-point
/// Chebyshev (Gauss-Chebyshev and Fejér) nodes $\cos\theta_k$.
pub(crate) fn half_angles(n: usize) -> Vec<f64> {
    (0..n / 2)
        .map(|k| (2 * k + 1) as f64 * PI / (2 * n) as f64)
        .collect()
}

/// the positive half of Fejér's first rule with `n` (even) nodes on $[-1, 1]$: angles
/// $\theta_l = (2l+1)\pi/(2n)$, $l < n/2$ (nodes $\cos\theta_l$), and weights
/// $\frac2n\big[1 - 2\sum_{j=1}^{n/2}\cos(2j\theta_l)/(4j^2-1)\big]$; each weight stands for
/// the pair $\pm\cos\theta_l$, so $\sum_l w_l f(\cos\theta_l) = \int_0^1 f$ for even $f$.
pub(crate) fn fejer_half(n: usize) -> (Vec<f64>, Vec<f64>) {
    let half = n / 2;
    let theta = half_angles(n);
    let w = theta
        .iter()
        .map(|&th| {
            let s: f64 = (1..=half)
                .map(|j| {
                    let jf = j as f64;
                    (2.0 * jf * th).cos() / (4.0 * jf * jf - 1.0)
                })
                .sum();
            2.0 / n as f64 * (1.0 - 2.0 * s)
        })
        .collect();
    (theta, w)
}

/// $V_{ij}$: the $T_{2i}$ coefficient of $u^{-1}\int_0^u T_{2j}$, an even polynomial of degree
/// $2j$ (closed form: no division by $u$, no cancellation).
pub(crate) fn volterra_coefficients(m: usize) -> Mat<f64> {
    Mat::<f64>::from_fn(m, m, |i, j| {
        if i > j {
            0.0
        } else if j == 0 {
            1.0
        } else if i == j {
            1.0 / (2 * j + 1) as f64
        } else {
            let jf = j as f64;
            let sign = if (i + j) % 2 == 0 { 1.0 } else { -1.0 };
            let e = if i == 0 { 1.0 } else { 2.0 };
            sign * e * 2.0 * jf / (4.0 * jf * jf - 1.0)
        }
    })
}

/// [`fejer_half`] with the nodes $\cos\theta_l$ in place of the angles.
pub(crate) fn fejer_half_nodes(n: usize) -> (Vec<f64>, Vec<f64>) {
    let (theta, w) = fejer_half(n);
    (theta.iter().map(|t| t.cos()).collect(), w)
}
