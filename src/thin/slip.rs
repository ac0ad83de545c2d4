//! the fast micro-slip solver: the paper's (41a,b), (42a,b) on Gauss panels aligned with the
//! stick circle, block-Toeplitz FFT products, GMRES on the bordered system with a
//! block-circulant and Schur-complement preconditioner; both approximations.
//!
//! # method (derivation: `docs/thin.md` section 8)
//! for the stick ratio $\gamma$ and a resolution of $K$ stick panels, the panel width is
//! $h = \gamma/K$ and the uniform panels continue through the annulus as far as they fit
//! before $\sigma = 1$; the rest, $[Uh, 1]$ with $0 < 1 - Uh \le h$, is one end panel of its own
//! $m$ Gauss nodes. On this grid:
//! * the normal problem is solved again (its uniform part block Toeplitz, the end panel's
//!   rows and columns dense, conjugate gradients preconditioned by the circulant and the end
//!   block's inverse): $\Phi_0 = G$ is then known at every annulus node with the
//!   discretisation's own accuracy (no interpolation between grids);
//! * the no-slip operator of [`super::tangential`] on the uniform panels, restricted to the
//!   stick panels, acts on the unknowns $X_1, \Psi_1$; the annulus parts
//!   $X_1 = -2f\Phi_0$, $\Psi_1 = \delta\tau^2\Phi_0$ enter as two known columns (the same
//!   operator applied to the annulus shapes, plus the end panel by blocks);
//! * (42a,b) are the Nystrom interpolants of the two equations at the panel boundary
//!   $\sigma = \gamma$, direct sums over all nodes.
//!
//! The bordered system (stiff: $2n + 2$ unknowns; soft: $X_1$ and $f$, $n + 1$) is solved by
//! GMRES, right-preconditioned by the block LU factorisation whose leading block is the
//! circulant inverse (the exact inverse of the bordered system when the circulant is the
//! operator). Refinement: the shared loop over $K$ (×1.5), the coarser level returned with
//! the measured change of the outputs as its estimate.

use std::f64::consts::PI;
use std::sync::Arc;

use super::grid::{panel_rule, Grid};
use super::krylov::{gmres, pcg};
use super::tangential::{division_free_rules, Kernels, TangentialOperator, RESTART};
use super::toeplitz::{smooth_length, BlockToeplitz, Blocks, Plans};
use super::{check_budget, FastOptions};
use crate::error::{Error, Result};
use crate::fredholm::adaptive::refine;
use crate::slip::{level_outputs, output_change, Approximation};
use crate::transform::far::WideTransform;

/// a converged fast micro-slip solution (the outputs of [`crate::slip::SlipSolution`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FastSlip {
    /// $c/a$.
    pub stick_ratio: f64,
    /// the approximation.
    pub approximation: Approximation,
    /// $P_x/(fP_z)$.
    pub px_over_f_pz: f64,
    /// $\Delta\mu_1a/P_x$ of one body.
    pub delta_mu1_a_over_px: f64,
    /// $\tfrac12[\tau_{zr}^{(1)} - \tau_{z\theta}^{(1)}]$ at $r = 0$ over $P_x/(\pi a^2)$.
    pub center_symmetric_shear: f64,
    /// $\delta/f$ (0 for the soft approximation).
    pub delta_over_f: f64,
    /// the outputs' largest change against the finer level (relative; $\delta/f$ absolute),
    /// at least the rounding floor.
    pub error_estimate: f64,
    /// stick-circle nodes (on $(0, \gamma)$) of the returned level.
    pub nodes: usize,
    /// GMRES iterations of the returned level.
    pub iterations: usize,
}

/// the transforms of $K_N$, $K_L$, $K_T$ of one pair, covering $|x| \le 2a/H$.
#[derive(Debug, Clone)]
pub struct FastSlipProblem {
    normal: Arc<WideTransform>,
    longitudinal: Arc<WideTransform>,
    transverse: Arc<WideTransform>,
    nu: f64,
    a_over_h: f64,
    options: FastOptions,
}

/// the grid of one level: $K$ stick panels of width $h = \gamma/K$, $U$ uniform panels in
/// all, and the end panel $[Uh, 1]$ (when $1 - Uh$ is not below $10^{-12}h$).
struct SlipGrid {
    grid: Grid,
    /// end-panel nodes, weights, and offsets from the centre $(U + \frac12)h$ of the panel
    /// the uniform grid would have next.
    end: (Vec<f64>, Vec<f64>, Vec<f64>),
}

impl SlipGrid {
    fn new(gamma: f64, stick: usize, m: usize) -> Self {
        let h = gamma / stick as f64;
        let mut uniform = stick + ((1.0 - gamma) / h).floor() as usize;
        // the end panel's width in (0, h]
        while uniform as f64 * h > 1.0 && uniform > stick {
            uniform -= 1;
        }
        if 1.0 - uniform as f64 * h > h {
            uniform += 1;
        }
        let e = 1.0 - uniform as f64 * h;
        let end = if e > 1e-12 * h {
            let (o, w) = panel_rule(m, e);
            let centre = uniform as f64 * h + 0.5 * e;
            let nodes = o.iter().map(|o| centre + o).collect();
            let shifted = o.iter().map(|o| o + 0.5 * (e - h)).collect();
            (nodes, w, shifted)
        } else {
            (vec![], vec![], vec![])
        };
        SlipGrid {
            grid: Grid::with_width(uniform, m, h),
            end,
        }
    }

    fn uniform(&self) -> usize {
        self.grid.half_panels()
    }
}

/// bytes of one level with $U$ uniform half panels: the larger of the normal phase (its
/// symbol and circulant, the end columns) and the tangential phase (seven symbols, two
/// circulants, the GMRES basis), and the vectors.
pub(crate) fn level_bytes(uniform: usize, m: usize) -> usize {
    let p = 2 * uniform;
    let normal = 2 * BlockToeplitz::symbol_bytes(p, m, m) + 2 * uniform * m * m * 8;
    normal.max(super::tangential::level_bytes(uniform, m)) + 24 * uniform * m * 8
}

/// the matrix $k(\lambda(\sigma_i - \tau_e)) \pm k(\lambda(\sigma_i + \tau_e))$ (row $i$, column
/// $e$) between the nodes $\sigma_i$ of the first `rows` uniform panels and the end panel's
/// nodes $\tau_e$, by blocks (far blocks from Chebyshev expansions).
fn end_blocks(
    sg: &SlipGrid,
    lambda: f64,
    rows: usize,
    smooth: Option<(f64, f64)>,
    kernel: &dyn Fn(f64) -> f64,
    sign: f64,
) -> Vec<f64> {
    let (m, h, u) = (sg.grid.m, sg.grid.h, sg.uniform());
    let (_, _, shifted) = &sg.end;
    let q = shifted.len();
    let mut out = vec![0.0; rows * m * q];
    if q == 0 {
        return out;
    }
    let mirrored: Vec<f64> = shifted.iter().map(|o| -o).collect();
    let k = |x: f64| kernel(lambda * x);
    let minus = Blocks::new(h, &sg.grid.offsets, shifted, smooth);
    let plus = Blocks::new(h, &sg.grid.offsets, &mirrored, smooth);
    let mut blk = vec![0.0; m * q];
    for i in 0..rows {
        // sigma - tau_e = (i - U) h + o_a - o'_e; sigma + tau_e = (i + U + 1) h + o_a + o'_e
        let rows_i = &mut out[i * m * q..(i + 1) * m * q];
        minus.block((i as f64 - u as f64) * h, &k, &mut blk);
        rows_i.copy_from_slice(&blk);
        plus.block((i + u + 1) as f64 * h, &k, &mut blk);
        for (o, b) in rows_i.iter_mut().zip(&blk) {
            *o += sign * b;
        }
    }
    out
}

/// [`end_blocks`] applied to the end-panel vector `v`.
fn end_sums(
    sg: &SlipGrid,
    lambda: f64,
    rows: usize,
    smooth: Option<(f64, f64)>,
    kernel: &dyn Fn(f64) -> f64,
    v: &[f64],
    sign: f64,
) -> Vec<f64> {
    let q = v.len();
    end_blocks(sg, lambda, rows, smooth, kernel, sign)
        .chunks(q.max(1))
        .map(|row| row.iter().zip(v).map(|(a, b)| a * b).sum())
        .collect()
}

/// the normal problem on a slip grid.
struct NormalOnGrid {
    /// $G$ at the uniform half nodes, then at the end nodes.
    g: Vec<f64>,
    /// $G(\gamma)$ by the Nystrom formula.
    g_gamma: f64,
}

/// the Nystrom sum $\frac\lambda\pi\sum_jw_j[F(\lambda(x - \tau_j)) + F(\lambda(x + \tau_j))]v_j$.
fn nystrom_sum(t: &WideTransform, lambda: f64, x: f64, s: &[f64], w: &[f64], v: &[f64]) -> f64 {
    let mut sum = 0.0;
    for j in 0..s.len() {
        sum += w[j] * v[j] * (t.value(lambda * (x - s[j])) + t.value(lambda * (x + s[j])));
    }
    lambda / PI * sum
}

/// Cholesky factor (lower, row-major) of a small symmetric positive definite matrix.
fn cholesky(a: &[f64], n: usize) -> Option<Vec<f64>> {
    let mut l = vec![0.0; n * n];
    for i in 0..n {
        for j in 0..=i {
            let s: f64 = a[i * n + j] - (0..j).map(|k| l[i * n + k] * l[j * n + k]).sum::<f64>();
            if i == j {
                // a NaN fails too
                if s.is_nan() || s <= 0.0 {
                    return None;
                }
                l[i * n + i] = s.sqrt();
            } else {
                l[i * n + j] = s / l[j * n + j];
            }
        }
    }
    Some(l)
}

fn cholesky_solve(l: &[f64], n: usize, b: &[f64]) -> Vec<f64> {
    let mut y = b.to_vec();
    for i in 0..n {
        for k in 0..i {
            y[i] -= l[i * n + k] * y[k];
        }
        y[i] /= l[i * n + i];
    }
    for i in (0..n).rev() {
        for k in i + 1..n {
            y[i] -= l[k * n + i] * y[k];
        }
        y[i] /= l[i * n + i];
    }
    y
}

fn normal_on_grid(
    t: &WideTransform,
    lambda: f64,
    gamma: f64,
    sg: &SlipGrid,
    options: &FastOptions,
) -> Result<NormalOnGrid> {
    let grid = &sg.grid;
    let (m, h, p) = (grid.m, grid.h, grid.panels);
    let plans = Plans::new(smooth_length(2 * p));
    let smooth = t.sector().map(|(x0, s)| (x0 / lambda, s));
    let factor = lambda / PI;
    let sw: Vec<f64> = grid.weights.iter().map(|v| (factor * v).sqrt()).collect();
    let op = BlockToeplitz::convolution(
        p,
        &plans,
        h,
        (&grid.offsets, &sw),
        (&grid.offsets, &sw),
        1.0,
        1.0,
        smooth,
        |x| t.value(lambda * x),
    );
    let pre = op.circulant()?;
    let (tau_e, w_e, _) = &sg.end;
    let (nu_, q) = (grid.half_panels() * m, tau_e.len());
    let sigma = grid.half_nodes();
    let w = grid.half_weights();
    // the end columns B (n x q) of the scaled operator, and the end block D (q x q)
    let se: Vec<f64> = w_e.iter().map(|v| (factor * v).sqrt()).collect();
    let mut b = end_blocks(sg, lambda, grid.half_panels(), smooth, &|x| t.value(x), 1.0);
    for i in 0..nu_ {
        for e in 0..q {
            b[i * q + e] *= sw[i % m] * se[e];
        }
    }
    let mut d = vec![0.0; q * q];
    for e in 0..q {
        for f in 0..q {
            let k =
                t.value(lambda * (tau_e[e] - tau_e[f])) + t.value(lambda * (tau_e[e] + tau_e[f]));
            d[e * q + f] = if e == f { 1.0 } else { 0.0 } + se[e] * se[f] * k;
        }
    }
    let d_factor = if q > 0 {
        cholesky(&d, q).ok_or_else(|| {
            Error::not_converged(
                "fast micro-slip normal system",
                "the end block is not positive",
            )
        })?
    } else {
        vec![]
    };
    let apply = |y: &[f64]| -> Vec<f64> {
        let (yu, ye) = y.split_at(nu_);
        let mut out = op.apply_half(yu, 1.0);
        for i in 0..nu_ {
            out[i] += (0..q).map(|e| b[i * q + e] * ye[e]).sum::<f64>();
        }
        for e in 0..q {
            let s: f64 = (0..nu_).map(|i| b[i * q + e] * yu[i]).sum::<f64>()
                + (0..q).map(|f| d[e * q + f] * ye[f]).sum::<f64>();
            out.push(s);
        }
        out
    };
    let precondition = |r: &[f64]| -> Vec<f64> {
        let (ru, re) = r.split_at(nu_);
        let mut out = pre.apply_half(ru, 1.0);
        if q > 0 {
            out.extend(cholesky_solve(&d_factor, q, re));
        }
        out
    };
    let nodes: Vec<f64> = sigma.iter().chain(tau_e.iter()).copied().collect();
    let weights: Vec<f64> = w.iter().chain(w_e.iter()).copied().collect();
    // the unknowns of the symmetric system are sqrt(w) G
    let scale: Vec<f64> = weights.iter().map(|v| v.sqrt()).collect();
    let krylov_tol = (1e-3 * options.tolerance).max(2e-15 * (1.0 + lambda));
    let accept = (1e-2 * options.tolerance).max(1e-14 * (1.0 + lambda));
    let solve = |rhs: &dyn Fn(f64) -> f64| -> Result<Vec<f64>> {
        let b: Vec<f64> = nodes.iter().zip(&scale).map(|(s, c)| rhs(*s) * c).collect();
        let (y, _) = pcg(
            "fast micro-slip normal system",
            &apply,
            &precondition,
            &b,
            (krylov_tol, accept),
            options.max_iterations,
        )?;
        Ok(y.iter().zip(&scale).map(|(y, c)| y / c).collect())
    };
    let g1 = solve(&|_| 1.0)?;
    let g2 = solve(&|s| s * s)?;
    let edge = |g: &[f64]| 1.0 - nystrom_sum(t, lambda, 1.0, &nodes, &weights, g);
    let c1 = edge(&g2) / edge(&g1);
    let g: Vec<f64> = g1.iter().zip(&g2).map(|(a, b)| c1 * a - b).collect();
    let g_gamma = c1 - gamma * gamma - nystrom_sum(t, lambda, gamma, &nodes, &weights, &g);
    let integral: f64 = g.iter().zip(&weights).map(|(g, w)| g * w).sum();
    if !(c1.is_finite() && integral.is_finite() && integral > 0.0 && g_gamma.is_finite()) {
        return Err(Error::not_converged(
            "fast micro-slip normal solution",
            format!("non-physical result: C1 = {c1:e}, integral of G = {integral:e}"),
        ));
    }
    Ok(NormalOnGrid { g, g_gamma })
}

/// one level's outputs `[px_over_f_pz, delta_mu1_a_over_px, center, delta_over_f]`.
struct Level {
    outputs: [f64; 4],
    nodes: usize,
    iterations: usize,
}

impl FastSlipProblem {
    /// the problem of a pair with transforms `normal`, `longitudinal`, `transverse` of $K_N$,
    /// $K_L$, $K_T$ (covering $|x| \le 2a/H$), the layer's $\nu$ and $a/H$.
    pub fn new(
        normal: Arc<WideTransform>,
        longitudinal: Arc<WideTransform>,
        transverse: Arc<WideTransform>,
        nu: f64,
        a_over_h: f64,
        options: &FastOptions,
    ) -> Result<Self> {
        if !(a_over_h.is_finite() && a_over_h > 0.0) {
            return Err(Error::invalid("a_over_h", a_over_h, "a finite number > 0"));
        }
        crate::materials::check_poisson("nu1", nu)?;
        for t in [&normal, &longitudinal, &transverse] {
            if t.x_max() < 2.0 * a_over_h * (1.0 - 1e-12) {
                return Err(Error::invalid(
                    "transform range",
                    t.x_max(),
                    &format!("at least 2 a/H = {}", 2.0 * a_over_h),
                ));
            }
        }
        Ok(FastSlipProblem {
            normal,
            longitudinal,
            transverse,
            nu,
            a_over_h,
            options: *options,
        })
    }

    /// $a/H$.
    pub fn a_over_h(&self) -> f64 {
        self.a_over_h
    }

    /// the target accuracy of [`Self::solve`].
    pub fn tolerance(&self) -> f64 {
        self.options.tolerance
    }

    /// solves for the stick ratio $\gamma = c/a \in (0, 1)$ in `approximation`.
    pub fn solve(&self, stick_ratio: f64, approximation: Approximation) -> Result<FastSlip> {
        self.solve_to(stick_ratio, approximation, self.options.tolerance)
    }

    /// [`Self::solve`] to the target `tolerance`.
    pub fn solve_to(
        &self,
        stick_ratio: f64,
        approximation: Approximation,
        tolerance: f64,
    ) -> Result<FastSlip> {
        let gamma = stick_ratio;
        if !(gamma.is_finite() && gamma > 0.0 && gamma < 1.0) {
            return Err(Error::invalid(
                "stick_ratio",
                gamma,
                "a number strictly between 0 and 1",
            ));
        }
        let lambda = self.a_over_h;
        let o = &self.options;
        let start =
            ((gamma * super::normal::start_panels(lambda, o) as f64).ceil() as usize).max(2);
        let limit = ((gamma * o.max_half_panels as f64) as usize).max(2);
        let acc = refine(
            "fast micro-slip solution",
            start,
            limit,
            tolerance,
            crate::slip::rounding_floor(lambda, gamma),
            |k| self.level(gamma, approximation, k, tolerance),
            |a: &mut Level, b: &mut Level| {
                Ok(fast_output_change(a.outputs, b.outputs, approximation))
            },
        )?;
        let l = acc.level;
        let estimate = acc.estimate;
        Ok(FastSlip {
            stick_ratio,
            approximation,
            px_over_f_pz: l.outputs[0],
            delta_mu1_a_over_px: l.outputs[1],
            center_symmetric_shear: l.outputs[2],
            delta_over_f: l.outputs[3],
            error_estimate: estimate,
            nodes: l.nodes,
            iterations: l.iterations,
        })
    }

    fn level(
        &self,
        gamma: f64,
        approx: Approximation,
        stick: usize,
        tolerance: f64,
    ) -> Result<Level> {
        let (lambda, nu) = (self.a_over_h, self.nu);
        let o = &FastOptions {
            tolerance,
            ..self.options
        };
        let m = o.nodes_per_panel;
        let sg = SlipGrid::new(gamma, stick, m);
        check_budget("micro-slip", lambda, level_bytes(sg.uniform(), m), o)?;
        let normal = normal_on_grid(&self.normal, lambda, gamma, &sg, o)?;
        let rules = division_free_rules();
        let k = Kernels::new(&self.longitudinal, &self.transverse, nu, &rules);
        let op = TangentialOperator::new(k, lambda, sg.grid.clone())?;
        let stiff = approx == Approximation::Stiff;
        let (nu_, ns) = (op.len(), stick * m);
        let (tau_e, w_e, _) = &sg.end;
        let sigma = &op.sigma;
        let w = &op.w;
        let phi = &normal.g[..nu_];
        let phi_e = &normal.g[nu_..];
        let phi_g = normal.g_gamma;
        let c_nu = k.c_nu();
        let lp = lambda / PI;
        // the annulus shapes on the uniform nodes (zero on the stick panels)
        let af: Vec<f64> = (0..nu_)
            .map(|i| if i < ns { 0.0 } else { -2.0 * phi[i] })
            .collect();
        let ad: Vec<f64> = (0..nu_)
            .map(|i| {
                if i < ns {
                    0.0
                } else {
                    sigma[i] * sigma[i] * phi[i]
                }
            })
            .collect();
        let zeros = vec![0.0; nu_];
        let (mut r1f, mut r2f) = op.apply(&af, &zeros);
        let (mut r1d, mut r2d) = op.apply(&zeros, &ad);
        for v in [&mut r1f, &mut r2f, &mut r1d, &mut r2d] {
            v.truncate(ns);
        }
        // the end panel's part of the annulus columns on the stick rows
        if !tau_e.is_empty() {
            let smooth = k.sector().map(|(x0, s)| (x0 / lambda, s));
            let vf: Vec<f64> = (0..tau_e.len()).map(|e| -2.0 * w_e[e] * phi_e[e]).collect();
            let vd2: Vec<f64> = (0..tau_e.len())
                .map(|e| w_e[e] * tau_e[e] * tau_e[e] * phi_e[e])
                .collect();
            let vd1: Vec<f64> = (0..tau_e.len())
                .map(|e| w_e[e] * tau_e[e] * phi_e[e])
                .collect();
            let sum = |f: &dyn Fn(f64) -> f64, v: &[f64], sign: f64| {
                end_sums(&sg, lambda, stick, smooth, f, v, sign)
            };
            let a = sum(&|x| k.f_a(x), &vf, 1.0);
            let b = sum(&|x| k.f_b(x), &vf, 1.0);
            let b1 = sum(&|x| k.f1_b(x), &vf, 1.0);
            let direct: Vec<usize> = (0..ns).filter(|&i| lambda * sigma[i] < 0.5).collect();
            for i in 0..ns {
                r1f[i] += lp * a[i];
                r2f[i] += lp * b[i];
                if !direct.contains(&i) {
                    r2f[i] -= b1[i] / (PI * sigma[i]);
                }
            }
            if stiff {
                let lmt = sum(&|x| k.f_lmt(x), &vd2, 1.0);
                let lmt1 = sum(&|x| k.f1_lmt(x), &vd1, -1.0);
                let lpt = sum(&|x| k.f_lpt(x), &vd2, 1.0);
                let g = sum(&|x| k.g_lpt(x), &vd1, -1.0);
                for i in 0..ns {
                    r1d[i] += c_nu * lp * lmt[i] + c_nu / PI * lmt1[i];
                    r2d[i] += c_nu * lp * lpt[i];
                    if !direct.contains(&i) {
                        r2d[i] -= c_nu / (PI * lambda * sigma[i]) * g[i];
                    }
                }
            }
            // rows with lambda sigma < 1/2: the 1/sigma terms in division-free forms
            for &i in &direct {
                for e in 0..tau_e.len() {
                    let (sx, sy) = k.over_sigma(lambda, sigma[i], tau_e[e], w_e[e]);
                    r2f[i] += sx * (-2.0 * phi_e[e]);
                    r2d[i] += sy * tau_e[e] * tau_e[e] * phi_e[e];
                }
            }
        }
        // the Nystrom rows at sigma = gamma (both equations), over
        // all columns: stick columns kept, annulus columns contracted with the shapes
        let mut rho = RowsAt::new(ns);
        let h = sg.grid.h;
        let columns = (0..nu_)
            .map(|j| (sigma[j], w[j], if j < ns { None } else { Some(phi[j]) }, j))
            .chain((0..tau_e.len()).map(|e| (tau_e[e], w_e[e], Some(phi_e[e]), usize::MAX)));
        for (tau, wt, shape, j) in columns {
            let e = k.entries(lambda, gamma, tau, wt);
            match shape {
                None => {
                    rho.set(j, e);
                }
                Some(ph) => {
                    let (sf, sd) = (-2.0 * ph, tau * tau * ph);
                    rho.add_shapes(e, sf, sd);
                }
            }
        }
        let c0 = -4.0 * (2.0 / PI).sqrt();
        let kk = (2.0 - nu) / (4.0 * (1.0 - nu));
        // unknown scales: f = f~ / s, delta = delta~ / s, s the largest |Phi0|
        let s = normal
            .g
            .iter()
            .fold(0.0f64, |a, v| a.max(v.abs()))
            .max(f64::MIN_POSITIVE);
        let kappa = (ns as f64).sqrt();
        let pad = |v: &[f64]| -> Vec<f64> {
            let mut p = v.to_vec();
            p.resize(nu_, 0.0);
            p
        };
        let krylov_tol = (1e-3 * tolerance).max(2e-15 * (1.0 + lambda));
        let accept = (1e-2 * tolerance).max(1e-14 * (1.0 + lambda));
        // the condition rows: (42a) rho_x z + f (rho_x,f - 2(2 - nu) Phi0(g)) + delta rho_x,d = c0,
        // (42b) (nu/g) int X + rho_y z + f (rho_y,f + 2 nu Phi0(g)) + delta (rho_y,d + g^2 Phi0(g)/kk) = 0
        let d_a = [(rho.xf - 2.0 * (2.0 - nu) * phi_g) / s, rho.xd / s];
        let d_b = [
            (rho.yf + 2.0 * nu * phi_g) / s,
            (rho.yd + gamma * gamma * phi_g / kk) / s,
        ];
        let (x, y, f, delta, iterations) = if stiff {
            let n = 2 * ns;
            let size = n + 2;
            let apply = |z: &[f64]| -> Vec<f64> {
                let (xs, ys) = (&z[..ns], &z[ns..n]);
                let (ft, dt) = (z[n], z[n + 1]);
                let (mut e1, mut e2) = op.apply(&pad(xs), &pad(ys));
                e1.truncate(ns);
                e2.truncate(ns);
                for i in 0..ns {
                    e1[i] += (ft * r1f[i] + dt * r1d[i]) / s;
                    e2[i] += (ft * r2f[i] + dt * r2d[i]) / s;
                }
                let ca = rho.dot_x(xs, ys) + d_a[0] * ft + d_a[1] * dt;
                let cb = rho.dot_y(xs, ys)
                    + nu / gamma * (0..ns).map(|j| w[j] * xs[j]).sum::<f64>()
                    + d_b[0] * ft
                    + d_b[1] * dt;
                let mut out = e1;
                out.extend(e2);
                out.push(kappa * ca);
                out.push(kappa * cb);
                out
            };
            let cinv = |u: &[f64]| -> Vec<f64> {
                let (a, b) = op.precondition(&pad(&u[..ns]), &pad(&u[ns..n]));
                let mut out = a[..ns].to_vec();
                out.extend_from_slice(&b[..ns]);
                out
            };
            // the bordered columns and rows for the Schur complement
            let col_f: Vec<f64> = r1f.iter().chain(&r2f).map(|v| v / s).collect();
            let col_d: Vec<f64> = r1d.iter().chain(&r2d).map(|v| v / s).collect();
            let (wf, wd) = (cinv(&col_f), cinv(&col_d));
            let row = |z: &[f64]| -> [f64; 2] {
                let (xs, ys) = (&z[..ns], &z[ns..n]);
                [
                    kappa * rho.dot_x(xs, ys),
                    kappa
                        * (rho.dot_y(xs, ys)
                            + nu / gamma * (0..ns).map(|j| w[j] * xs[j]).sum::<f64>()),
                ]
            };
            let (rf, rd) = (row(&wf), row(&wd));
            let schur = [
                [kappa * d_a[0] - rf[0], kappa * d_a[1] - rd[0]],
                [kappa * d_b[0] - rf[1], kappa * d_b[1] - rd[1]],
            ];
            let det = schur[0][0] * schur[1][1] - schur[0][1] * schur[1][0];
            if !(det.is_finite() && det != 0.0) {
                return Err(Error::not_converged(
                    "fast micro-slip (stiff) system",
                    "the conditions at the stick boundary are singular",
                ));
            }
            let precondition = |r: &[f64]| -> Vec<f64> {
                let u0 = cinv(&r[..n]);
                let ru = row(&u0);
                let (c1, c2) = (r[n] - ru[0], r[n + 1] - ru[1]);
                let ft = (schur[1][1] * c1 - schur[0][1] * c2) / det;
                let dt = (schur[0][0] * c2 - schur[1][0] * c1) / det;
                let mut out: Vec<f64> = (0..n).map(|i| u0[i] - wf[i] * ft - wd[i] * dt).collect();
                out.push(ft);
                out.push(dt);
                out
            };
            let mut b = vec![c0; ns];
            b.resize(size, 0.0);
            b[n] = kappa * c0;
            let (z, conv) = gmres(
                "fast micro-slip (stiff) system",
                &apply,
                &precondition,
                &b,
                (krylov_tol, accept),
                RESTART,
                o.max_iterations,
            )?;
            (
                z[..ns].to_vec(),
                z[ns..n].to_vec(),
                z[n] / s,
                z[n + 1] / s,
                conv.iterations,
            )
        } else {
            let n = ns;
            let apply = |z: &[f64]| -> Vec<f64> {
                let ft = z[n];
                let mut e1 = op.apply_xx(&pad(&z[..n]));
                e1.truncate(n);
                for i in 0..n {
                    e1[i] += ft * r1f[i] / s;
                }
                let ca = rho.dot_x(&z[..n], &zeros[..n]) + d_a[0] * ft;
                e1.push(kappa * ca);
                e1
            };
            let cinv = |u: &[f64]| -> Vec<f64> { op.precondition_x(&pad(u))[..n].to_vec() };
            let col_f: Vec<f64> = r1f.iter().map(|v| v / s).collect();
            let wf = cinv(&col_f);
            let row = |z: &[f64]| kappa * rho.dot_x(z, &zeros[..n]);
            let schur = kappa * d_a[0] - row(&wf);
            if !(schur.is_finite() && schur != 0.0) {
                return Err(Error::not_converged(
                    "fast micro-slip (soft) system",
                    "the condition at the stick boundary is singular",
                ));
            }
            let precondition = |r: &[f64]| -> Vec<f64> {
                let u0 = cinv(&r[..n]);
                let ft = (r[n] - row(&u0)) / schur;
                let mut out: Vec<f64> = (0..n).map(|i| u0[i] - wf[i] * ft).collect();
                out.push(ft);
                out
            };
            let mut b = vec![c0; n];
            b.push(kappa * c0);
            let (z, conv) = gmres(
                "fast micro-slip (soft) system",
                &apply,
                &precondition,
                &b,
                (krylov_tol, accept),
                RESTART,
                o.max_iterations,
            )?;
            (
                z[..n].to_vec(),
                vec![0.0; n],
                z[n] / s,
                0.0,
                conv.iterations,
            )
        };
        // the outputs (the dense solver's formulas, `crate::slip`)
        let int_x1: f64 = (0..ns).map(|j| w[j] * x[j]).sum();
        let int_phi_annulus: f64 = (ns..nu_).map(|j| w[j] * phi[j]).sum::<f64>()
            + (0..tau_e.len()).map(|e| w_e[e] * phi_e[e]).sum::<f64>();
        let int_phi: f64 = int_phi_annulus + (0..ns).map(|j| w[j] * phi[j]).sum::<f64>();
        let px = -(2.0 * PI).sqrt() * (int_x1 - 2.0 * f * int_phi_annulus);
        let pz = 4.0 * (PI / 2.0).sqrt() * int_phi;
        // int_0^gamma X1'/tau: the first panel by its even Legendre interpolant, the others
        // by the derivative of their Lagrange interpolants (no values at panel ends, whose
        // division by h cost a factor a/H: the change stalled at 3e-10 at a/H = 100)
        let u: Vec<f64> = (0..m).map(|j| sigma[j] / h).collect();
        let dm = differentiation_matrix(&sg.grid.offsets, &sg.grid.weights, h);
        let i_x = centre_integral(&u, &x[..m])?.0 / h
            + (1..stick)
                .map(|k| {
                    (0..m)
                        .map(|a| {
                            let d: f64 = (0..m).map(|b| dm[a * m + b] * x[k * m + b]).sum();
                            w[k * m + a] * d / sigma[k * m + a]
                        })
                        .sum::<f64>()
                })
                .sum::<f64>();
        let i_phi = -phi_g / gamma
            + (ns..nu_)
                .map(|j| w[j] * phi[j] / (sigma[j] * sigma[j]))
                .sum::<f64>()
            + (0..tau_e.len())
                .map(|e| w_e[e] * phi_e[e] / (tau_e[e] * tau_e[e]))
                .sum::<f64>();
        let psi_g = delta * gamma * gamma * phi_g;
        // int_0^gamma Psi1/tau^2: Psi1(0) = 0, so the first panel is int (p - p(0))/tau^2 of
        // its even interpolant (the plain rule there grew like Psi1's rounding at the first
        // node over its square: the centre shear drifted by 1e-6 per level at Gamma = 1e3)
        // and the other stick panels with the same p(0) removed: Psi1's discrete value at 0 is
        // not 0 but the kernels' error (about 1e-10 on an elastic substrate, whose far field
        // is long), and int_h^gamma p(0)/tau^2 = p(0)(1/h - 1/gamma) grew like 1/h: at
        // Gamma = 2 the centre shear drifted by 1.5e-7, 2.1e-7, 3.2e-7 .. per level at a/H = 1e3
        let i_psi = if stiff {
            let (ci, jump, p0) = centre_integral(&u, &y[..m])?;
            2.0 * ((ci - jump) / h
                + (m..ns)
                    .map(|j| w[j] * (y[j] - p0) / (sigma[j] * sigma[j]))
                    .sum::<f64>())
                + psi_g / gamma
        } else {
            0.0
        };
        let i_phi3 = -gamma * phi_g + 2.0 * int_phi_annulus;
        let eps = nu / (2.0 - nu);
        let tau0 =
            -(i_x - 2.0 * f * i_phi + eps * i_psi + eps * delta * i_phi3) / (2.0 * PI).sqrt();
        Ok(Level {
            outputs: level_outputs("fast micro-slip solution", px, pz, f, tau0, delta)?,
            nodes: ns,
            iterations,
        })
    }
}

/// the change that estimates a level's error: [`output_change`], except that in the stiff
/// approximation the centre shear's change counts three times. Its term
/// $\int_0^\gamma\Psi_1/\tau^2$ carries the kernels' error in $\Psi_1$ near 0 divided by the
/// panel width, which the level's own $p(0)$ removes only to first order: there it converges
/// like $h$, and the change from $h$ to $h/1.5$ is a third of the error (measured: the plain
/// change was half the true error at $\Gamma = 2$, a/H = 300, c/a = 0.2).
fn fast_output_change(a: [f64; 4], b: [f64; 4], approximation: Approximation) -> f64 {
    let d = output_change(a, b, approximation);
    if approximation == Approximation::Stiff {
        d.max(3.0 * (a[2] - b[2]).abs() / b[2].abs().max(1e-300))
    } else {
        d
    }
}

/// the derivative matrix $D_{ab} = \ell_b'(o_a)$ of the Lagrange basis on the panel's Gauss
/// nodes `offsets` (barycentric form; `weights` the panel's Gauss weights, `h` its width).
fn differentiation_matrix(offsets: &[f64], weights: &[f64], h: f64) -> Vec<f64> {
    let m = offsets.len();
    let bw: Vec<f64> = (0..m)
        .map(|a| {
            let t = 2.0 * offsets[a] / h;
            (if a % 2 == 0 { 1.0 } else { -1.0 }) * ((1.0 - t * t) * weights[a]).sqrt()
        })
        .collect();
    let mut d = vec![0.0; m * m];
    for a in 0..m {
        let mut diag = 0.0;
        for b in 0..m {
            if a != b {
                let v = bw[b] / bw[a] / (offsets[a] - offsets[b]);
                d[a * m + b] = v;
                diag -= v;
            }
        }
        d[a * m + a] = diag;
    }
    d
}

/// $\int_0^1 p'(u)/u\,du$ and $p(1) - p(0)$ for the even polynomial $p = \sum_{k<m}c_kP_{2k}$
/// through the values `v` at the points `u` of $(0, 1)$ (so that
/// $\int_0^1 (p - p(0))/u^2\,du = \int_0^1 p'/u\,du - p(1) + p(0)$ without cancellation),
/// and $p(0)$.
fn centre_integral(u: &[f64], v: &[f64]) -> Result<(f64, f64, f64)> {
    let m = u.len();
    let even = |x: f64| -> (Vec<f64>, Vec<f64>) {
        let (mut p, mut d) = (vec![0.0; 2 * m], vec![0.0; 2 * m]);
        crate::numerics::legendre(x, &mut p, Some(&mut d));
        (p, d)
    };
    // the collocation matrix P_2k(u_j), solved by elimination with partial pivoting
    let mut a: Vec<f64> = (0..m)
        .flat_map(|j| {
            let (p, _) = even(u[j]);
            (0..m).map(move |k| p[2 * k])
        })
        .collect();
    let mut c = v.to_vec();
    for col in 0..m {
        let piv = (col..m)
            .max_by(|&i, &j| a[i * m + col].abs().total_cmp(&a[j * m + col].abs()))
            .unwrap_or(col);
        if a[piv * m + col] == 0.0 {
            return Err(Error::not_converged(
                "centre shear",
                "a singular interpolation",
            ));
        }
        for k in 0..m {
            a.swap(col * m + k, piv * m + k);
        }
        c.swap(col, piv);
        for i in col + 1..m {
            let f = a[i * m + col] / a[col * m + col];
            for k in col..m {
                a[i * m + k] -= f * a[col * m + k];
            }
            c[i] -= f * c[col];
        }
    }
    for i in (0..m).rev() {
        let s: f64 = (i + 1..m).map(|k| a[i * m + k] * c[k]).sum();
        c[i] = (c[i] - s) / a[i * m + i];
    }
    // int_0^1 P'_2k(u)/u du: an even polynomial of degree 2k - 2, exact with m + 1 points
    let (x, w) = crate::quadrature::gauss_legendre_on(m + 1, 0.0, 1.0);
    let mut total = 0.0;
    for (&t, &wt) in x.iter().zip(&w) {
        let (_, d) = even(t);
        total += wt * (0..m).map(|k| c[k] * d[2 * k]).sum::<f64>() / t;
    }
    // p(1) - p(0): P_2k(1) = 1, P_2k(0) = (-1)^k (2k)! / (4^k (k!)^2)
    let (mut p0, mut pk0) = (0.0, 1.0);
    for (k, ck) in c.iter().enumerate() {
        p0 += ck * pk0;
        pk0 *= -((2 * k + 1) as f64) / ((2 * k + 2) as f64);
    }
    let p1: f64 = c.iter().sum();
    Ok((total, p1 - p0, p0))
}

/// a Nystrom row pair at one $\sigma$: the coefficients of the stick unknowns and the annulus
/// shapes contracted.
struct RowsAt {
    xx: Vec<f64>,
    xy: Vec<f64>,
    yx: Vec<f64>,
    yy: Vec<f64>,
    /// the first row on the $f$ and $\delta$ shapes, the second likewise.
    xf: f64,
    xd: f64,
    yf: f64,
    yd: f64,
}

impl RowsAt {
    fn new(n: usize) -> Self {
        RowsAt {
            xx: vec![0.0; n],
            xy: vec![0.0; n],
            yx: vec![0.0; n],
            yy: vec![0.0; n],
            xf: 0.0,
            xd: 0.0,
            yf: 0.0,
            yd: 0.0,
        }
    }

    fn set(&mut self, j: usize, e: [[f64; 2]; 2]) {
        self.xx[j] = e[0][0];
        self.xy[j] = e[0][1];
        self.yx[j] = e[1][0];
        self.yy[j] = e[1][1];
    }

    fn add_shapes(&mut self, e: [[f64; 2]; 2], sf: f64, sd: f64) {
        self.xf += e[0][0] * sf;
        self.xd += e[0][1] * sd;
        self.yf += e[1][0] * sf;
        self.yd += e[1][1] * sd;
    }

    fn dot_x(&self, x: &[f64], y: &[f64]) -> f64 {
        x.iter().zip(&self.xx).map(|(a, b)| a * b).sum::<f64>()
            + y.iter().zip(&self.xy).map(|(a, b)| a * b).sum::<f64>()
    }

    fn dot_y(&self, x: &[f64], y: &[f64]) -> f64 {
        x.iter().zip(&self.yx).map(|(a, b)| a * b).sum::<f64>()
            + y.iter().zip(&self.yy).map(|(a, b)| a * b).sum::<f64>()
    }
}

/// solves the micro-slip problem at $\lambda = a/H$ and $\gamma = c/a$ from the transforms of
/// $K_N$, $K_L$, $K_T$ (see [`FastSlipProblem`]).
#[allow(clippy::too_many_arguments)]
pub fn solve_slip_fast(
    normal: Arc<WideTransform>,
    longitudinal: Arc<WideTransform>,
    transverse: Arc<WideTransform>,
    nu1: f64,
    a_over_h: f64,
    stick_ratio: f64,
    approximation: Approximation,
    options: &FastOptions,
) -> Result<FastSlip> {
    FastSlipProblem::new(normal, longitudinal, transverse, nu1, a_over_h, options)?
        .solve(stick_ratio, approximation)
}
