//! the uniform panel grid of the fast solvers on $[-1, 1]$, and the even/odd extension of
//! half-range vectors.
//!
//! $P$ (even) panels of width $h = 2/P$, $m$ Gauss-Legendre nodes each:
//! $\sigma_{I,a} = -1 + (I + \tfrac12)h + o_a$. The grid is symmetric about $\sigma = 0$ (a
//! panel boundary), so the even solutions are carried by the $P/2$ positive panels; a
//! full-range vector holds `channels` values per panel (one group of $m$ per unknown
//! function), and mirroring maps panel $I$ to $P - 1 - I$ and node $a$ to $m - 1 - a$ within
//! each group.

use crate::quadrature::gauss_legendre;

/// the panel grid.
#[derive(Debug, Clone)]
pub struct Grid {
    /// panels on $[-1, 1]$ (even).
    pub panels: usize,
    /// nodes per panel.
    pub m: usize,
    /// panel width $2/P$.
    pub h: f64,
    /// node offsets from the panel centre.
    pub offsets: Vec<f64>,
    /// Gauss weights on one panel.
    pub weights: Vec<f64>,
}

impl Grid {
    /// `half_panels` panels on $[0, 1]$ with `m` nodes each.
    pub fn new(half_panels: usize, m: usize) -> Self {
        let panels = 2 * half_panels.max(1);
        let h = 2.0 / panels as f64;
        let (x, w) = gauss_legendre(m);
        Grid {
            panels,
            m,
            h,
            offsets: x.iter().map(|t| 0.5 * h * t).collect(),
            weights: w.iter().map(|v| 0.5 * h * v).collect(),
        }
    }

    /// positive panels.
    pub fn half_panels(&self) -> usize {
        self.panels / 2
    }

    /// nodes on $(0, 1)$, panel-major.
    pub fn half_nodes(&self) -> Vec<f64> {
        (self.half_panels()..self.panels)
            .flat_map(|i| {
                let c = -1.0 + (i as f64 + 0.5) * self.h;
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

    /// the full-range vector (`channels` per panel) of a half-range one, extended with
    /// `parity` ($+1$ even, $-1$ odd).
    pub fn extend(&self, half: &[f64], channels: usize, parity: f64) -> Vec<f64> {
        let (p, m, hp) = (self.panels, self.m, self.half_panels());
        let mut full = vec![0.0; p * channels];
        for k in 0..hp {
            for c in 0..channels {
                let v = half[k * channels + c];
                full[(hp + k) * channels + c] = v;
                let mirror = (c / m) * m + (m - 1 - c % m);
                full[(hp - 1 - k) * channels + mirror] = parity * v;
            }
        }
        full
    }

    /// the positive half of a full-range vector.
    pub fn restrict(&self, full: &[f64], channels: usize) -> Vec<f64> {
        full[self.half_panels() * channels..].to_vec()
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
