//! the fast normal-contact solver: the Copson equation on Gauss panels of width $\sim 1/\lambda$,
//! a block-Toeplitz operator applied by FFT, conjugate gradients with the block-circulant
//! preconditioner, refined in the panel width until $C_1, C_2, C_3$ agree to the target.
//!
//! the even extension turns the equation of [`crate::normal`] into a convolution on $[-1, 1]$,
//! $G(\sigma) + \frac\lambda\pi\int_{-1}^1 F(\lambda(\sigma-\tau))G(\tau)\,d\tau = C_1 - \sigma^2$.
//! With the Gauss weights $w$, the scaled unknowns $W^{1/2}G$ make the Nystrom matrix symmetric
//! positive definite (the symbol $1 + K_N(\beta)$ is a compliance ratio, positive); the even
//! unknowns live on the positive panels. Derivation and measurements: `docs/thin.md`.

use std::f64::consts::PI;

use super::grid::Grid;
use super::krylov::pcg;
use super::toeplitz::{smooth_length, BlockToeplitz, Plans};
use super::{check_budget, FastOptions};
use crate::error::{Error, Result};
use crate::extremum::maximize;
use crate::fredholm::adaptive::refine;
use crate::quadrature::gauss_legendre_on;
use crate::transform::far::WideTransform;

/// a converged fast normal solution.
#[derive(Debug, Clone)]
pub struct FastNormal {
    /// $\lambda = a/H$.
    pub a_over_h: f64,
    /// $C_1 = \delta R/a^2$.
    pub c1: f64,
    /// $C_2 = \pi/(4\int_0^1 G)$.
    pub c2: f64,
    /// $C_3$, peak pressure over the mean pressure.
    pub c3: f64,
    /// $r/a$ of the peak.
    pub peak_location: f64,
    /// the largest relative change of $C_1, C_2, C_3$ against the finer level (at least the
    /// rounding floor): the error of the returned (coarser) level.
    pub error_estimate: f64,
    /// half-range nodes of the returned level.
    pub nodes: usize,
    /// conjugate-gradient iterations of the returned level (both right-hand sides).
    pub iterations: usize,
    pub(crate) level: NormalLevel,
}

impl FastNormal {
    /// $G(\sigma)$ on $[0, 1]$ (panel interpolant of the node values).
    pub fn copson(&self, sigma: f64) -> f64 {
        self.level.interpolate(&self.level.g, sigma)
    }

    /// $G'(\sigma)$ on $[0, 1]$.
    pub fn copson_derivative(&self, sigma: f64) -> f64 {
        self.level.interpolate_fine(sigma)
    }

    /// $\int_0^1 G$.
    pub fn copson_integral(&self) -> f64 {
        self.level.integral_g
    }

    /// the pressure over the mean pressure at $\rho = r/a$.
    pub fn pressure(&self, rho: f64) -> f64 {
        self.level.pressure(rho)
    }

    /// the nodes, weights and values of $G$ on $(0, 1)$.
    pub fn nodes_weights_values(&self) -> (&[f64], &[f64], &[f64]) {
        (&self.level.sigma, &self.level.w, &self.level.g)
    }
}

/// one resolution of the fast normal solver.
#[derive(Debug, Clone)]
pub(crate) struct NormalLevel {
    pub(crate) grid: Grid,
    /// the pressure's grid: the same panels, $2m$ nodes each, where $G'$ is held.
    fine: Grid,
    fine_nodes: Vec<f64>,
    pub(crate) c1: f64,
    pub(crate) c2: f64,
    c3: f64,
    peak: f64,
    pub(crate) integral_g: f64,
    pub(crate) sigma: Vec<f64>,
    pub(crate) w: Vec<f64>,
    pub(crate) g: Vec<f64>,
    pub(crate) dg: Vec<f64>,
    iterations: usize,
}

/// bytes one level needs: the operator's symbol and its factor, then the derivative operator
/// (built after the first is freed), and the Krylov vectors.
pub(crate) fn level_bytes(half_panels: usize, m: usize) -> usize {
    let p = 2 * half_panels;
    (2 * BlockToeplitz::symbol_bytes(p, m, m)).max(BlockToeplitz::symbol_bytes(p, 2 * m, m))
        + 3 * p * m * m * 8
        + 16 * p * m * 8
}

/// the Nystrom sum $\frac\lambda\pi\sum_j w_j[F(\lambda(x-\tau_j)) + F(\lambda(x+\tau_j))]v_j$.
fn nystrom_sum(t: &WideTransform, lambda: f64, x: f64, s: &[f64], w: &[f64], v: &[f64]) -> f64 {
    let mut sum = 0.0;
    for j in 0..s.len() {
        sum += w[j] * v[j] * (t.value(lambda * (x - s[j])) + t.value(lambda * (x + s[j])));
    }
    lambda / PI * sum
}

pub(crate) fn solve_level(
    t: &WideTransform,
    lambda: f64,
    half_panels: usize,
    options: &FastOptions,
) -> Result<NormalLevel> {
    let m = options.nodes_per_panel;
    // a 2-3-5 smooth panel count makes the FFT length 2P = 4 half_panels itself smooth
    let half_panels = super::toeplitz::smooth_count(half_panels);
    check_budget("normal", lambda, level_bytes(half_panels, m), options)?;
    let grid = Grid::new(half_panels, m);
    let (p, h) = (grid.panels, grid.h);
    let plans = Plans::new(smooth_length(2 * p));
    let sigma = grid.half_nodes();
    let w = grid.half_weights();
    let sw: Vec<f64> = grid.weights.iter().map(|v| v.sqrt()).collect();
    let (o, factor) = (&grid.offsets, lambda / PI);
    let smooth = t.sector().map(|(x0, sin_phi)| (x0 / lambda, sin_phi));
    let scaled: Vec<f64> = sw.iter().map(|s| factor.sqrt() * s).collect();
    let op = BlockToeplitz::convolution(
        p,
        &plans,
        h,
        (o, &scaled),
        (o, &scaled),
        1.0,
        1.0,
        smooth,
        |x| t.value(lambda * x),
    );
    let pre = op.circulant()?;
    // the operator and the preconditioner on even (parity +1) or odd (-1) half-range vectors
    let apply_with = |y: &[f64], parity: f64| op.apply_half(y, parity);
    let precondition_with = |r: &[f64], parity: f64| pre.apply_half(r, parity);
    let n = sigma.len();
    let scaled_sqrt_w: Vec<f64> = (0..n).map(|i| sw[i % m]).collect();
    // the residual an FFT product can certify is about eps log(L) kappa, kappa ~ lambda on a
    // rigid base (4.4e-12 was the floor at a/H = 1e4)
    let krylov_tol = (1e-3 * options.tolerance).max(2e-15 * (1.0 + lambda));
    let mut iterations = 0;
    let mut solve = |rhs: Vec<f64>, parity: f64| -> Result<Vec<f64>> {
        let b: Vec<f64> = rhs.iter().zip(&scaled_sqrt_w).map(|(f, s)| f * s).collect();
        let (y, conv) = pcg(
            "fast normal-contact system",
            &|y: &[f64]| apply_with(y, parity),
            &|r: &[f64]| precondition_with(r, parity),
            &b,
            (
                krylov_tol,
                (1e-2 * options.tolerance).max(1e-14 * (1.0 + lambda)),
            ),
            options.max_iterations,
        )?;
        iterations += conv.iterations;
        Ok(y.iter().zip(&scaled_sqrt_w).map(|(y, s)| y / s).collect())
    };
    let g1 = solve(vec![1.0; n], 1.0)?;
    let g2 = solve(sigma.iter().map(|s| s * s).collect(), 1.0)?;
    // G' solves the same equation with the right-hand side -2 sigma (differentiate and
    // integrate by parts with G(1) = 0): as accurate as G, where the Nystrom formula with
    // F' would lose a factor lambda
    let dg_nodes = solve(sigma.iter().map(|s| -2.0 * s).collect(), -1.0)?;
    drop(pre);
    drop(op);
    let g1_edge = 1.0 - nystrom_sum(t, lambda, 1.0, &sigma, &w, &g1);
    let g2_edge = 1.0 - nystrom_sum(t, lambda, 1.0, &sigma, &w, &g2);
    let c1 = g2_edge / g1_edge;
    let g: Vec<f64> = (0..n).map(|i| c1 * g1[i] - g2[i]).collect();
    let integral_g: f64 = g.iter().zip(&w).map(|(g, w)| g * w).sum();
    if !(c1.is_finite() && integral_g.is_finite() && integral_g > 0.0) {
        return Err(Error::not_converged(
            "fast normal-contact solution",
            format!("non-physical result: C1 = {c1:e}, integral of G = {integral_g:e}"),
        ));
    }
    // G' at 2m Gauss points per panel (the pressure's grid, whose panel interpolant is
    // accurate to the square of the m-point one) by the Nystrom formula of that equation,
    // G'(x) = -2x - (lambda/pi) int F(lambda(x - tau)) G'(tau) dtau
    let fine = Grid::new(half_panels, 2 * m);
    let ones = vec![-factor; 2 * m];
    let dop = BlockToeplitz::convolution(
        p,
        &plans,
        h,
        (&fine.offsets, &ones),
        (o, &grid.weights),
        1.0,
        0.0,
        smooth,
        |x| t.value(lambda * x),
    );
    let fine_nodes = fine.half_nodes();
    let dg: Vec<f64> = dop
        .apply_half(&dg_nodes, -1.0)
        .iter()
        .zip(&fine_nodes)
        .map(|(v, s)| v - 2.0 * s)
        .collect();
    Ok(NormalLevel {
        grid,
        fine,
        fine_nodes,
        c1,
        c2: PI / (4.0 * integral_g),
        c3: f64::NAN,
        peak: f64::NAN,
        integral_g,
        sigma,
        w,
        g,
        dg,
        iterations,
    })
}

impl NormalLevel {
    /// the panel interpolant of node values `v` at $\sigma \in [0, 1]$.
    pub(crate) fn interpolate(&self, v: &[f64], sigma: f64) -> f64 {
        let m = self.grid.m;
        let k = ((sigma.abs() / self.grid.h) as usize).min(self.grid.half_panels() - 1);
        self.grid
            .interpolate(k, &v[k * m..(k + 1) * m], sigma.abs())
    }

    /// the panel interpolant of $G'$ (held at $2m$ nodes per panel) at $\sigma \in [0, 1]$.
    pub(crate) fn interpolate_fine(&self, sigma: f64) -> f64 {
        let q = self.fine.m;
        let k = ((sigma.abs() / self.fine.h) as usize).min(self.fine.half_panels() - 1);
        self.fine
            .interpolate(k, &self.dg[k * q..(k + 1) * q], sigma.abs())
    }

    /// $\hat p(\rho) = -\frac{1}{2\int G}\int_\rho^1 G'(\tau)(\tau^2-\rho^2)^{-1/2}d\tau$:
    /// the Gauss nodes on panels from $\rho + h$ on (the singularity is a panel away), the
    /// substitution $\tau = \sqrt{\rho^2 + u^2}$ with the panel interpolant of $G'/\tau$ on the
    /// panels closer to $\rho$ (graded in $u$ at multiples $2^k\rho$).
    pub(crate) fn pressure(&self, rho: f64) -> f64 {
        if !(0.0..1.0).contains(&rho.abs()) {
            return 0.0;
        }
        let rho = rho.abs();
        let (q, h) = (self.fine.m, self.fine.h);
        let mut sum = 0.0;
        for k in 0..self.fine.half_panels() {
            let (lo, hi) = (
                self.fine.half_panel_start(k),
                self.fine.half_panel_start(k) + h,
            );
            if hi <= rho {
                continue;
            }
            if lo >= rho + h {
                for a in 0..q {
                    let (t, i) = (self.fine_nodes[k * q + a], k * q + a);
                    sum += self.fine.weights[a] * self.dg[i] / (t * t - rho * rho).sqrt();
                }
                continue;
            }
            // the interpolant of the smooth G'(tau)/tau (G' is odd), not of G' (whose
            // interpolation error at tau = 0 the division would magnify)
            let v: Vec<f64> = (0..q)
                .map(|a| self.dg[k * q + a] / self.fine_nodes[k * q + a])
                .collect();
            let (u0, u1) = (
                (lo.max(rho).powi(2) - rho * rho).max(0.0).sqrt(),
                (hi * hi - rho * rho).sqrt(),
            );
            let mut breaks = vec![u0];
            let mut b = rho;
            while rho > 0.0 && b < u1 {
                if b > u0 {
                    breaks.push(b);
                }
                b *= 2.0;
            }
            breaks.push(u1);
            for seg in breaks.windows(2) {
                let (us, uw) = gauss_legendre_on(q + 8, seg[0], seg[1]);
                for (&u, &wu) in us.iter().zip(&uw) {
                    let tau = (rho * rho + u * u).sqrt();
                    sum += wu * self.fine.interpolate(k, &v, tau);
                }
            }
        }
        -sum / (2.0 * self.integral_g)
    }

    /// $C_3$ and its radius (computed once).
    fn peak(&mut self) -> (f64, f64) {
        if self.c3.is_nan() {
            let p = |r: f64| self.pressure(r);
            let grid_points = 65;
            let centre = p(0.0);
            let grid_max = (1..grid_points)
                .map(|k| p(k as f64 / grid_points as f64))
                .fold(f64::NEG_INFINITY, f64::max);
            let (r, c) = if centre >= grid_max && centre >= p(1e-3) {
                (0.0, centre)
            } else {
                maximize(p, 0.0, 1.0 - 1e-9, grid_points)
            };
            self.peak = r;
            self.c3 = c;
        }
        (self.peak, self.c3)
    }
}

/// the first half-panel count: panels of width $2.4/\lambda$ for $m = 10$ up to $a/H = 10^3$,
/// narrowing to $2/\lambda$ at $10^4$ (scaled with $m$), at least 4. At $a/H = 10^3$, $C_1$
/// changes by 5e-7 from width 3 to 2 and by 2e-11 from 2 to 1.33; at $10^4$ by 1e-8 from
/// 2.3 to 1.56 and 8e-13 from 1.56 to 1.04.
pub(crate) fn start_panels(lambda: f64, options: &FastOptions) -> usize {
    let narrowing = 0.4 * (lambda / 1e3).log10().clamp(0.0, 1.0);
    let width = (2.4 - narrowing) * (options.nodes_per_panel as f64 / 10.0);
    ((lambda / width).ceil() as usize).max(4)
}

/// solves the normal problem at $\lambda = a/H$ with the transform `t` of $K_N$ (or of any
/// compliance kernel: the solver uses nothing else), covering $|x| \le 2\lambda$.
pub fn solve_normal_fast(
    t: &WideTransform,
    a_over_h: f64,
    options: &FastOptions,
) -> Result<FastNormal> {
    let lambda = a_over_h;
    if !(lambda.is_finite() && lambda > 0.0) {
        return Err(Error::invalid("a_over_h", lambda, "a finite number > 0"));
    }
    if t.x_max() < 2.0 * lambda * (1.0 - 1e-12) {
        return Err(Error::invalid(
            "transform range",
            t.x_max(),
            &format!("at least 2 a/H = {}", 2.0 * lambda),
        ));
    }
    let tol = options.tolerance;
    let mut acc = refine(
        "fast normal-contact solution",
        start_panels(lambda, options),
        options.max_half_panels,
        tol,
        crate::normal::rounding_floor(lambda),
        |n| solve_level(t, lambda, n, options),
        |a: &mut NormalLevel, b: &mut NormalLevel| {
            let rel = |x: f64, y: f64| (x - y).abs() / y.abs().max(f64::MIN_POSITIVE);
            let d = rel(a.c1, b.c1).max(rel(a.c2, b.c2));
            if d > tol {
                return Ok(d);
            }
            let (peak, c3) = a.peak();
            Ok(d.max(rel(c3, b.pressure(peak))))
        },
    )?;
    let (peak, c3) = acc.level.peak();
    Ok(FastNormal {
        a_over_h,
        c1: acc.level.c1,
        c2: acc.level.c2,
        c3,
        peak_location: peak,
        error_estimate: acc.estimate,
        nodes: acc.level.sigma.len(),
        iterations: acc.level.iterations,
        level: acc.level,
    })
}
