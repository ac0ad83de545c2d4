//! the layered remainder in real space: radial Hankel transforms of the corrections
//! $k(\beta)$ of [`super::response`], tabulated once per body, grid extent and component.
//!
//! the correction of a body's compliance over the homogeneous half-space of its surface
//! material is $k(|\xi|H)/|\xi|$ (times $\cos 2\varphi$ for the deviatoric tangential part), and
//! its point response is, with $x = r/H$,
//! $$ R_n(r) = \frac{1}{2\pi H}\int_0^\infty k(\beta)\,J_n(\beta x)\,d\beta, \qquad n = 0, 2, $$
//! (the $\cos2\varphi$ factor of a symbol becomes $-\cos2\theta\,R_2$ in real space, because
//! $\int_0^{2\pi}\cos2\varphi\, e^{i\xi r\cos(\varphi-\theta)}d\varphi = -2\pi J_2(\xi r)\cos2\theta$).
//! $k$ decays like $\beta^2e^{-2\beta}$, so the integral converges absolutely, and $R_n$ is
//! bounded and analytic: near $r = 0$ on the scale $H$, for $r \gg H$ it tends to
//! $k(0)/(2\pi r)$ (the long-range part, the difference of the substrate's and the layer's
//! compliance), smooth in $\ln r$.
//!
//! the table: Chebyshev interpolants through 25 Lobatto points on the panels
//! $[0, \tfrac12], [\tfrac12, 1]$ and then geometric panels of ratio $3/2$ in $x$ up to
//! $x_{\max}$; each node value by composite Gauss-Legendre quadrature in $\beta$ on the
//! crate's adaptive $\beta$ rule ([`crate::transform::beta_rule_values`], panels no wider than
//! 12 radians of the largest phase of the panel, split where $k$ has sharp features). Its
//! accuracy is measured against the independent adaptive Clenshaw-Curtis route
//! [`hankel_direct`] in `tests/surface_influence.rs`.

use crate::quadrature::gauss_legendre;
use crate::transform::{beta_rule_values, truncation_point, BetaRule, ChebSeries};

/// Lobatto points per panel of the table.
const NODES: usize = 25;

/// $J_n(x)$ for $n = 0, 1, 2$ (libm).
pub fn bessel(order: u32, x: f64) -> f64 {
    match order {
        0 => libm::j0(x),
        1 => libm::j1(x),
        n => libm::jn(n as i32, x),
    }
}

/// a tabulated radial Hankel transform $R_n(r)$ (see the module docs).
#[derive(Debug, Clone)]
pub struct RadialTable {
    order: u32,
    thickness: f64,
    panels: Vec<ChebSeries>,
    x_max: f64,
    /// $k(0)/(2\pi)$: $R_n(r) \approx$ this over $r$ beyond the table.
    far: f64,
}

impl RadialTable {
    /// tabulates $R_n$ of `kernel` for $0 \le r \le$ `r_max` (layer thickness `thickness`).
    pub fn build(kernel: &dyn Fn(f64) -> f64, order: u32, thickness: f64, r_max: f64) -> Self {
        let x_max = (r_max / thickness).max(1.0);
        let beta_max = truncation_point(kernel);
        let mut breaks = vec![0.0, 0.5, 1.0];
        while *breaks.last().unwrap_or(&1.0) < x_max {
            let b = breaks[breaks.len() - 1] * 1.5;
            breaks.push(b);
        }
        let scale = 1.0 / (2.0 * std::f64::consts::PI * thickness);
        let panels = breaks
            .windows(2)
            .map(|p| {
                let (rule, values) = beta_rule_values(kernel, beta_max, p[1], BetaRule::default());
                let xs = ChebSeries::lobatto_points(p[0], p[1], NODES);
                let vals: Vec<f64> = xs
                    .iter()
                    .map(|&x| {
                        scale
                            * rule
                                .nodes
                                .iter()
                                .zip(&rule.weights)
                                .zip(&values)
                                .map(|((&b, &w), &k)| w * k * bessel(order, b * x))
                                .sum::<f64>()
                    })
                    .collect();
                ChebSeries::from_lobatto_values(p[0], p[1], &vals)
            })
            .collect();
        RadialTable {
            order,
            thickness,
            panels,
            x_max: breaks[breaks.len() - 1],
            far: kernel(0.0) / (2.0 * std::f64::consts::PI),
        }
    }

    /// the Bessel order $n$.
    pub fn order(&self) -> u32 {
        self.order
    }

    /// $R_n(r)$; beyond the tabulated range the long-range term $k(0)/(2\pi r)$.
    pub fn value(&self, r: f64) -> f64 {
        let x = r.abs() / self.thickness;
        if x >= self.x_max {
            return self.far / r.abs();
        }
        // panels: [0, .5], [.5, 1], then [1.5^k, 1.5^(k+1)]
        let k = if x < 0.5 {
            0
        } else if x < 1.0 {
            1
        } else {
            2 + (x.ln() / 1.5f64.ln()).floor() as usize
        };
        self.panels[k.min(self.panels.len() - 1)].eval(x)
    }
}

/// the slow twin of [`RadialTable`]: $R_n(r)$ by adaptive Clenshaw-Curtis quadrature (crate
/// `quadrature`) on intervals of a quarter period of $J_n(\beta r/H)$ (with three graded
/// intervals at 0), absolute tolerance `tol` each.
pub fn hankel_direct(
    kernel: &dyn Fn(f64) -> f64,
    order: u32,
    thickness: f64,
    r: f64,
    tol: f64,
) -> f64 {
    let x = r / thickness;
    let beta_max = truncation_point(kernel);
    let pieces = (beta_max * x.max(1.0) / 1.5).ceil() as usize;
    let h = beta_max / pieces as f64;
    let mut edges = vec![0.0, h / 1000.0, h / 100.0, h / 10.0];
    edges.extend((1..=pieces).map(|i| h * i as f64));
    let sum: f64 = edges
        .windows(2)
        .map(|p| {
            quadrature::clenshaw_curtis::integrate(
                |b| kernel(b) * bessel(order, b * x),
                p[0],
                p[1],
                tol,
            )
            .integral
        })
        .sum();
    sum / (2.0 * std::f64::consts::PI * thickness)
}

/// the integrals over a square cell (side $h$, centre $(x, y)$ from the field point) of the
/// `N` functions `f(u, v)`, by a 4 x 4 Gauss rule on $s \times s$ sub-cells with $s$ chosen so
/// that a sub-cell is at most half the local length scale $\max(d, \ell/2)$ ($d$ the distance
/// from the field point to the cell, $\ell$ the kernel's own scale, the layer thickness); a
/// 3 x 3 rule beyond eight cells and four thicknesses.
pub fn cell_quadrature<const N: usize>(
    x: f64,
    y: f64,
    h: f64,
    scale: f64,
    mut f: impl FnMut(f64, f64) -> [f64; N],
) -> [f64; N] {
    let dx = (x.abs() - 0.5 * h).max(0.0);
    let dy = (y.abs() - 0.5 * h).max(0.0);
    let d = dx.hypot(dy).max(0.5 * scale);
    let s = ((2.0 * h / d).ceil() as usize).clamp(1, 256);
    // beyond eight cells and four thicknesses the remainder is smooth on the scale d: a 3 x 3
    // rule (relative error about (h/2d)^6/2e3, below 1e-10 there)
    let far = dx.hypot(dy) > 8.0 * h && dx.hypot(dy) > 4.0 * scale;
    let (g, w) = gauss_legendre(if far { 3 } else { 4 });
    let sub = h / s as f64;
    let mut sum = [0.0; N];
    for a in 0..s {
        let ca = x - 0.5 * h + (a as f64 + 0.5) * sub;
        for b in 0..s {
            let cb = y - 0.5 * h + (b as f64 + 0.5) * sub;
            for (gi, wi) in g.iter().zip(&w) {
                for (gj, wj) in g.iter().zip(&w) {
                    let v = f(ca + 0.5 * sub * gi, cb + 0.5 * sub * gj);
                    for k in 0..N {
                        sum[k] += wi * wj * v[k];
                    }
                }
            }
        }
    }
    sum.map(|v| v * 0.25 * sub * sub)
}
