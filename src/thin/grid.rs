//! the uniform panel grid of the fast solvers on $[-1, 1]$.
//!
//! $P$ (even) panels of width $h$ ($2/P$ on $[-1, 1]$), $m$ Gauss-Legendre nodes each:
//! $\sigma_{I,a} = (I - P/2 + \tfrac12)h + o_a$. The grid is symmetric about $\sigma = 0$ (a
//! panel boundary), so the even solutions are carried by the $P/2$ positive panels, and
//! mirroring maps panel $I$ to $P - 1 - I$ and node $a$ to $m - 1 - a$ (the FFT products of
//! [`super::toeplitz`] extend half-range vectors by that symmetry).

use crate::quadrature::gauss_legendre;

/// the panel grid.
#[derive(Debug, Clone)]
pub struct Grid {
    /// panels (even), symmetric about $\sigma = 0$.
    pub panels: usize,
    /// nodes per panel.
    pub m: usize,
    /// panel width ($2/P$ on $[-1, 1]$).
    pub h: f64,
    /// node offsets from the panel centre.
    pub offsets: Vec<f64>,
    /// Gauss weights on one panel.
    pub weights: Vec<f64>,
}

/// the `m`-point Gauss rule on a panel of width `h` about its centre, exactly mirror
/// symmetric ($o_{m-1-a} = -o_a$, $w_{m-1-a} = w_a$: the FFT products store half the symbol
/// on that symmetry).
pub fn panel_rule(m: usize, h: f64) -> (Vec<f64>, Vec<f64>) {
    let (x, w) = gauss_legendre(m);
    let offsets = (0..m).map(|a| 0.25 * h * (x[a] - x[m - 1 - a])).collect();
    let weights = (0..m).map(|a| 0.25 * h * (w[a] + w[m - 1 - a])).collect();
    (offsets, weights)
}

impl Grid {
    /// `half_panels` panels on $[0, 1]$ with `m` nodes each.
    pub fn new(half_panels: usize, m: usize) -> Self {
        Self::with_width(half_panels, m, 1.0 / half_panels.max(1) as f64)
    }

    /// `half_panels` panels of width `h` on $[0, h\cdot$`half_panels`$]$ with `m` nodes each.
    pub fn with_width(half_panels: usize, m: usize, h: f64) -> Self {
        let panels = 2 * half_panels.max(1);
        let (offsets, weights) = panel_rule(m, h);
        Grid {
            panels,
            m,
            h,
            offsets,
            weights,
        }
    }

    /// positive panels.
    pub fn half_panels(&self) -> usize {
        self.panels / 2
    }

    /// nodes on $(0, 1)$, panel-major.
    pub fn half_nodes(&self) -> Vec<f64> {
        (0..self.half_panels())
            .flat_map(|k| {
                let c = (k as f64 + 0.5) * self.h;
                self.offsets.iter().map(move |o| c + o)
            })
            .collect()
    }

    /// the weights of [`Self::half_nodes`].
    pub fn half_weights(&self) -> Vec<f64> {
        (0..self.half_panels())
            .flat_map(|_| self.weights.iter().copied())
            .collect()
    }

    /// the left end of positive panel `k`.
    pub fn half_panel_start(&self, k: usize) -> f64 {
        k as f64 * self.h
    }

    /// the value at $\sigma$ in positive panel `k` of the polynomial through the panel's node
    /// values `v` (barycentric Lagrange formula on the Gauss nodes).
    pub fn interpolate(&self, k: usize, v: &[f64], sigma: f64) -> f64 {
        let c = self.half_panel_start(k) + 0.5 * self.h;
        let x = sigma - c;
        let (mut num, mut den) = (0.0, 0.0);
        for (a, (&o, &w)) in self.offsets.iter().zip(&self.weights).enumerate() {
            let d = x - o;
            if d == 0.0 {
                return v[a];
            }
            // barycentric weights of Gauss nodes: (-1)^a sqrt((1 - t^2) w)
            let t = 2.0 * o / self.h;
            let bw = if a % 2 == 0 { 1.0 } else { -1.0 } * ((1.0 - t * t) * w).sqrt();
            num += bw / d * v[a];
            den += bw / d;
        }
        num / den
    }
}
