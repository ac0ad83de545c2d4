//! the fast no-slip tangential solver: the coupled equations of [`crate::tangential`] on the
//! panel grid of [`super::grid`], every kernel a convolution after diagonal scalings, GMRES
//! preconditioned by the block-circulant inverses of the diagonal convolution blocks.
//!
//! with $X$, $Y$ even, $\hat Y = Y/\tau$ odd, $T_K v(\sigma) = \int_{-1}^1 K(\lambda(\sigma-\tau))
//! v(\tau)\,d\tau$ and $\mathcal G = F_2 - xF_1$ (`docs/thin.md` derives the reduction from
//! $\mathcal C$, $\mathcal Q$, $\mathcal D$):
//! $$ (2-\nu)X + \tfrac\lambda\pi T_{F_A}X + c_\nu\tfrac\lambda\pi T_{F_{L-T}}Y
//!    \; + \tfrac{c_\nu}{\pi}T_{F_{1,L-T}}\hat Y = 1, $$
//! $$ \tfrac{4(1-\nu)}{2-\nu}Y - \nu X + \tfrac\nu\sigma\int_0^\sigma X + \tfrac\lambda\pi T_{F_B}X
//!    \; - \tfrac{1}{\pi\sigma}T_{F_{1,B}}X + c_\nu\tfrac\lambda\pi T_{F_{L+T}}Y
//!    \; - \tfrac{c_\nu}{\pi\lambda\sigma}T_{\mathcal G_{L+T}}\hat Y = 0. $$
//! The Volterra term is a cumulative sum of panel integrals (the partial panel by the Gauss
//! interpolant). The preconditioner inverts the circulants of the diagonal convolution
//! blocks with their identities; the coupling, the $1/\sigma$ and $\hat Y$
//! terms (bounded, of Hardy type) are left to GMRES. Only the diagonal blocks $T_{F_A}$,
//! $T_{F_{L+T}}$ are inverted (the coupled $2\times2$ circulant took 15 instead of 17 GMRES
//! iterations at a/H = 1e3 but twice the memory and more time).

use std::f64::consts::PI;

use super::grid::Grid;
use super::krylov::gmres;
use super::toeplitz::{smooth_count, smooth_length, BlockToeplitz, Plans};
use super::{check_budget, FastOptions};
use crate::error::{Error, Result};
use crate::fredholm::adaptive::refine;
use crate::quadrature::gauss_legendre;
use crate::transform::far::WideTransform;

/// the transforms of $K_L$ and $K_T$ the tangential equations are made of.
pub struct TangentialTransforms<'a> {
    /// $F$ of $K_L$.
    pub longitudinal: &'a WideTransform,
    /// $F$ of $K_T$.
    pub transverse: &'a WideTransform,
}

/// a converged fast tangential solution.
#[derive(Debug, Clone)]
pub struct FastTangential {
    /// $\lambda = a/H$.
    pub a_over_h: f64,
    /// $C_x\mu_1a = 1/(4\int_0^1X)$.
    pub compliance: f64,
    /// its relative change against the finer level (at least the rounding floor).
    pub error_estimate: f64,
    /// half-range nodes per unknown function.
    pub nodes: usize,
    /// GMRES iterations of the returned level.
    pub iterations: usize,
    /// nodes on $(0, 1)$, their weights, $X$ and $Y$ there.
    pub sigma: Vec<f64>,
    /// weights of `sigma`.
    pub weights: Vec<f64>,
    /// $X(\sigma_i)$.
    pub x: Vec<f64>,
    /// $Y(\sigma_i)$.
    pub y: Vec<f64>,
}

/// bytes of one level: seven convolution symbols, the two preconditioner blocks, the GMRES
/// basis and the convolution tables.
pub(crate) fn level_bytes(half_panels: usize, m: usize) -> usize {
    let p = 2 * half_panels;
    9 * BlockToeplitz::symbol_bytes(p, m, m) + (RESTART + 12) * 2 * half_panels * m * 8
        + p * m * m * 8
}

const RESTART: usize = 25;

/// $\int_{-1}^{x_a}\ell_b$ for the Lagrange basis $\ell_b$ of the `m` Gauss nodes on $[-1, 1]$
/// (Gauss rule of `m` points on each $[-1, x_a]$: exact for the degree $m - 1$ basis).
fn partial_integrals(m: usize) -> Vec<f64> {
    let (x, w) = gauss_legendre(m);
    let lagrange = |b: usize, t: f64| -> f64 {
        (0..m)
            .filter(|&c| c != b)
            .map(|c| (t - x[c]) / (x[b] - x[c]))
            .product()
    };
    let mut out = vec![0.0; m * m];
    for a in 0..m {
        let (c, r) = (0.5 * (x[a] - 1.0), 0.5 * (x[a] + 1.0));
        for b in 0..m {
            out[a * m + b] = (0..m).map(|k| r * w[k] * lagrange(b, c + r * x[k])).sum();
        }
    }
    out
}

struct Level {
    compliance: f64,
    sigma: Vec<f64>,
    w: Vec<f64>,
    x: Vec<f64>,
    y: Vec<f64>,
    iterations: usize,
}

fn solve_level(
    tr: &TangentialTransforms,
    nu: f64,
    lambda: f64,
    half_panels: usize,
    options: &FastOptions,
) -> Result<Level> {
    let m = options.nodes_per_panel;
    let half_panels = smooth_count(half_panels);
    check_budget("tangential", lambda, level_bytes(half_panels, m), options)?;
    let grid = Grid::new(half_panels, m);
    let (p, h) = (grid.panels, grid.h);
    let plans = Plans::new(smooth_length(2 * p));
    let sigma = grid.half_nodes();
    let w = grid.half_weights();
    let n = sigma.len();
    let o = &grid.offsets;
    let c_nu = 2.0 * (1.0 - nu) / (2.0 - nu);
    let (fl, ft) = (tr.longitudinal, tr.transverse);
    let sector = fl
        .sector()
        .zip(ft.sector())
        .map(|((x0, s0), (x1, s1))| (x0.max(x1) / lambda, s0.min(s1)));
    // a convolution with kernel k(lambda x), column weights times `scale`
    let conv = |parity: f64, diagonal: f64, scale: f64, k: &dyn Fn(f64) -> f64| {
        let cols: Vec<f64> = grid.weights.iter().map(|v| scale * v).collect();
        let ones = vec![1.0; m];
        BlockToeplitz::convolution(
            p,
            &plans,
            h,
            (o, &ones),
            (o, &cols),
            parity,
            diagonal,
            sector,
            |x| k(lambda * x),
        )
    };
    let f_a = |x: f64| (1.0 - nu) * fl.value(x) + ft.value(x);
    let f_b = |x: f64| (1.0 - nu) * fl.value(x) - ft.value(x);
    let f_lmt = |x: f64| fl.value(x) - ft.value(x);
    let f_lpt = |x: f64| fl.value(x) + ft.value(x);
    let f1_lmt = |x: f64| fl.first_integral(x) - ft.first_integral(x);
    let f1_b = |x: f64| (1.0 - nu) * fl.first_integral(x) - ft.first_integral(x);
    let g_lpt = |x: f64| {
        let g = |t: &WideTransform| t.second_integral(x) - x * t.first_integral(x);
        g(fl) + g(ft)
    };
    let lp = lambda / PI;
    let xx = conv(1.0, 2.0 - nu, lp, &f_a);
    let xy = conv(1.0, 0.0, c_nu * lp, &f_lmt);
    let x_yhat = conv(-1.0, 0.0, c_nu / PI, &f1_lmt);
    let yx = conv(1.0, -nu, lp, &f_b);
    let yx_s = conv(-1.0, 0.0, -1.0 / PI, &f1_b);
    let yy = conv(1.0, 4.0 * (1.0 - nu) / (2.0 - nu), c_nu * lp, &f_lpt);
    let y_yhat_s = conv(1.0, 0.0, -c_nu / (PI * lambda), &g_lpt);
    // the preconditioner: the 2 x 2 circulant of the convolution blocks, 2m channels per panel
    // the block-diagonal part (X-X and Y-Y circulants): half the memory of the coupled 2 x 2
    // circulant
    let (pre_x, pre_y) = (xx.circulant()?, yy.circulant()?);
    let partial = partial_integrals(m);
    // rows with lambda sigma < 1/2: the 1/sigma terms directly in forms without division by
    // sigma (an FFT product's rounding, divided by a small sigma, dominated the residual at
    // a/H = 1e4): with p = lambda sigma_i, q_j = lambda tau_j,
    // -(1/(pi sigma)) T_{F1_B} X = -(lambda/pi) sum_j w_j X_j int_{-1}^1 F_B(q_j + p s) ds,
    // -(c/(pi lambda sigma)) T_G Yhat = -(c/pi) sum_j w_j (Y_j/tau_j) int (q_j + p s) F_{L+T}(q_j + p s) ds
    let (gs, gw) = gauss_legendre(12);
    let direct_rows: Vec<usize> = (0..n).filter(|&i| lambda * sigma[i] < 0.5).collect();
    let direct: Vec<(Vec<f64>, Vec<f64>)> = direct_rows
        .iter()
        .map(|&i| {
            let pi_ = lambda * sigma[i];
            let mut rx = vec![0.0; n];
            let mut ry = vec![0.0; n];
            for j in 0..n {
                let q = lambda * sigma[j];
                let (mut ib, mut ig) = (0.0, 0.0);
                for (s, ws) in gs.iter().zip(&gw) {
                    let x = q + pi_ * s;
                    ib += ws * f_b(x);
                    ig += ws * x * f_lpt(x);
                }
                rx[j] = -lp * w[j] * ib;
                ry[j] = -c_nu / PI * w[j] * ig / sigma[j];
            }
            (rx, ry)
        })
        .collect();
    let apply = |z: &[f64]| -> Vec<f64> {
        let (xh, yh) = z.split_at(n);
        let yhat: Vec<f64> = yh.iter().zip(&sigma).map(|(y, s)| y / s).collect();
        let (xf, yf, yhf) = (
            grid.extend(xh, m, 1.0),
            grid.extend(yh, m, 1.0),
            grid.extend(&yhat, m, -1.0),
        );
        let mut e1 = vec![0.0; p * m];
        xx.apply_add(&xf, &mut e1);
        xy.apply_add(&yf, &mut e1);
        x_yhat.apply_add(&yhf, &mut e1);
        let mut e2 = vec![0.0; p * m];
        yx.apply_add(&xf, &mut e2);
        yy.apply_add(&yf, &mut e2);
        let mut e2s = vec![0.0; p * m];
        yx_s.apply_add(&xf, &mut e2s);
        y_yhat_s.apply_add(&yhf, &mut e2s);
        let (e1, e2, e2s) = (grid.restrict(&e1, m), grid.restrict(&e2, m), grid.restrict(&e2s, m));
        // Volterra: (nu / sigma) int_0^sigma X
        let mut out = e1;
        let mut cum = 0.0;
        let mut second = vec![0.0; n];
        for k in 0..half_panels {
            for a in 0..m {
                let i = k * m + a;
                let part: f64 = (0..m)
                    .map(|b| 0.5 * h * partial[a * m + b] * xh[k * m + b])
                    .sum();
                second[i] = e2[i] + e2s[i] / sigma[i] + nu * (cum + part) / sigma[i];
            }
            cum += (0..m).map(|b| grid.weights[b] * xh[k * m + b]).sum::<f64>();
        }
        for (&i, (rx, ry)) in direct_rows.iter().zip(&direct) {
            let d: f64 = rx.iter().zip(xh).map(|(a, b)| a * b).sum::<f64>()
                + ry.iter().zip(yh).map(|(a, b)| a * b).sum::<f64>();
            second[i] += d - e2s[i] / sigma[i];
        }
        out.extend_from_slice(&second);
        out
    };
    let precondition = |r: &[f64]| -> Vec<f64> {
        let (rx, ry) = r.split_at(n);
        let mut out = grid.restrict(&pre_x.apply(&grid.extend(rx, m, 1.0)), m);
        out.extend(grid.restrict(&pre_y.apply(&grid.extend(ry, m, 1.0)), m));
        out
    };
    let mut b = vec![1.0; n];
    b.resize(2 * n, 0.0);
    let krylov_tol = (1e-3 * options.tolerance).max(2e-15 * (1.0 + lambda));
    let (z, conv_info) = gmres(
        "fast tangential system",
        &apply,
        &precondition,
        &b,
        (krylov_tol, (1e-2 * options.tolerance).max(1e-14 * (1.0 + lambda))),
        RESTART,
        options.max_iterations,
    )?;
    let (x, y) = z.split_at(n);
    let integral_x: f64 = x.iter().zip(&w).map(|(x, w)| x * w).sum();
    if !(integral_x.is_finite() && integral_x > 0.0) {
        return Err(Error::not_converged(
            "fast tangential solution",
            format!("non-physical result: integral of X = {integral_x:e}"),
        ));
    }
    Ok(Level {
        compliance: 1.0 / (4.0 * integral_x),
        sigma,
        w,
        x: x.to_vec(),
        y: y.to_vec(),
        iterations: conv_info.iterations,
    })
}

/// solves the no-slip tangential problem at $\lambda = a/H$ for a layer of Poisson ratio
/// `nu1`, from the transforms of $K_L$ and $K_T$ covering $|x| \le 2\lambda$.
pub fn solve_tangential_fast(
    transforms: &TangentialTransforms,
    nu1: f64,
    a_over_h: f64,
    options: &FastOptions,
) -> Result<FastTangential> {
    let lambda = a_over_h;
    if !(lambda.is_finite() && lambda > 0.0) {
        return Err(Error::invalid("a_over_h", lambda, "a finite number > 0"));
    }
    crate::materials::check_poisson("nu1", nu1)?;
    for t in [transforms.longitudinal, transforms.transverse] {
        if t.x_max() < 2.0 * lambda * (1.0 - 1e-12) {
            return Err(Error::invalid(
                "transform range",
                t.x_max(),
                &format!("at least 2 a/H = {}", 2.0 * lambda),
            ));
        }
    }
    let acc = refine(
        "fast tangential solution",
        super::normal::start_panels(lambda, options),
        options.max_half_panels,
        options.tolerance,
        crate::tangential::rounding_floor(lambda),
        |n| solve_level(transforms, nu1, lambda, n, options),
        |a: &mut Level, b: &mut Level| Ok((a.compliance - b.compliance).abs() / b.compliance),
    )?;
    let l = acc.level;
    Ok(FastTangential {
        a_over_h,
        compliance: l.compliance,
        error_estimate: acc.estimate,
        nodes: l.sigma.len(),
        iterations: l.iterations,
        sigma: l.sigma,
        weights: l.w,
        x: l.x,
        y: l.y,
    })
}
