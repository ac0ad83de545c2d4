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
use super::toeplitz::{smooth_count, smooth_length, BlockToeplitz, Circulant, Plans};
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
    9 * BlockToeplitz::symbol_bytes(p, m, m)
        + (RESTART + 12) * 2 * half_panels * m * 8
        + p * m * m * 8
}

pub(crate) const RESTART: usize = 25;

/// $\int_{-1}^{x_a}\ell_b$ for the Lagrange basis $\ell_b$ of the `m` Gauss nodes on $[-1, 1]$
/// (Gauss rule of `m` points on each $[-1, x_a]$: exact for the degree $m - 1$ basis).
pub(crate) fn partial_integrals(m: usize) -> Vec<f64> {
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

/// the seven kernels of the tangential equations from the transforms of $K_L$, $K_T$.
#[derive(Clone, Copy)]
pub(crate) struct Kernels<'a> {
    pub(crate) fl: &'a WideTransform,
    pub(crate) ft: &'a WideTransform,
    pub(crate) nu: f64,
    /// the 1- to 12-point Gauss rules of the division-free forms.
    rules: &'a [(Vec<f64>, Vec<f64>)],
    /// the sector of both transforms (largest $x_0$, smallest $\sin\varphi$).
    sector: Option<(f64, f64)>,
}

/// the rules of [`Kernels`]: Gauss with 1 to 12 points on $[-1, 1]$.
pub(crate) fn division_free_rules() -> Vec<(Vec<f64>, Vec<f64>)> {
    (1..=12).map(gauss_legendre).collect()
}

impl<'a> Kernels<'a> {
    /// the kernels of `fl`, `ft` for the layer's $\nu$ with the division-free `rules`.
    pub(crate) fn new(
        fl: &'a WideTransform,
        ft: &'a WideTransform,
        nu: f64,
        rules: &'a [(Vec<f64>, Vec<f64>)],
    ) -> Self {
        let sector = fl
            .sector()
            .zip(ft.sector())
            .map(|((x0, s0), (x1, s1))| (x0.max(x1), s0.min(s1)));
        Kernels {
            fl,
            ft,
            nu,
            rules,
            sector,
        }
    }

    pub(crate) fn f_a(&self, x: f64) -> f64 {
        (1.0 - self.nu) * self.fl.value(x) + self.ft.value(x)
    }
    pub(crate) fn f_b(&self, x: f64) -> f64 {
        (1.0 - self.nu) * self.fl.value(x) - self.ft.value(x)
    }
    pub(crate) fn f_lmt(&self, x: f64) -> f64 {
        self.fl.value(x) - self.ft.value(x)
    }
    pub(crate) fn f_lpt(&self, x: f64) -> f64 {
        self.fl.value(x) + self.ft.value(x)
    }
    pub(crate) fn f1_lmt(&self, x: f64) -> f64 {
        self.fl.first_integral(x) - self.ft.first_integral(x)
    }
    pub(crate) fn f1_b(&self, x: f64) -> f64 {
        (1.0 - self.nu) * self.fl.first_integral(x) - self.ft.first_integral(x)
    }
    /// $\mathcal G_{L+T} = F_2 - xF_1$ of $K_L + K_T$.
    pub(crate) fn g_lpt(&self, x: f64) -> f64 {
        let g = |t: &WideTransform| t.second_integral(x) - x * t.first_integral(x);
        g(self.fl) + g(self.ft)
    }

    /// $c_\nu = 2(1-\nu)/(2-\nu)$.
    pub(crate) fn c_nu(&self) -> f64 {
        2.0 * (1.0 - self.nu) / (2.0 - self.nu)
    }

    /// the coefficients of $(X(\tau), Y(\tau))$ at one node $\tau$ of weight `w` in the two
    /// rows at $\sigma$ (the integral terms only: no identity, no Volterra term), for even
    /// $X, Y$: `[[xx, xy], [yx, yy]]`, $\hat Y = Y/\tau$ folded into the $Y$ columns. Rows with
    /// $\lambda\sigma < \tfrac12$ use the division-free forms
    /// $[F_1(q+p) - F_1(q-p)]/p = \int_{-1}^1F(q+ps)ds$ (12-point Gauss in $s$).
    pub(crate) fn entries(&self, lambda: f64, sigma: f64, tau: f64, w: f64) -> [[f64; 2]; 2] {
        let (lp, c) = (lambda / PI, self.c_nu());
        let (p, q) = (lambda * sigma, lambda * tau);
        let (dm, dp) = (p - q, p + q);
        let (sx, sy) = self.over_sigma(lambda, sigma, tau, w);
        let yx = lp * w * (self.f_b(dm) + self.f_b(dp)) + sx;
        let yy = c * lp * w * (self.f_lpt(dm) + self.f_lpt(dp)) + sy;
        [self.first_row(lambda, sigma, tau, w), [yx, yy]]
    }

    /// the first row of [`Self::entries`] alone.
    pub(crate) fn first_row(&self, lambda: f64, sigma: f64, tau: f64, w: f64) -> [f64; 2] {
        let (lp, c) = (lambda / PI, self.c_nu());
        let (p, q) = (lambda * sigma, lambda * tau);
        let (dm, dp) = (p - q, p + q);
        let xx = lp * w * (self.f_a(dm) + self.f_a(dp));
        let xy = c * lp * w * (self.f_lmt(dm) + self.f_lmt(dp))
            + c / PI * w * (self.f1_lmt(dm) - self.f1_lmt(dp)) / tau;
        [xx, xy]
    }

    /// the sector of both transforms: beyond $x_0$ they are analytic in discs of radius
    /// $x\sin\varphi$ (largest $x_0$, smallest $\sin\varphi$).
    pub(crate) fn sector(&self) -> Option<(f64, f64)> {
        self.sector
    }

    /// the $1/\sigma$ parts of the second row's entries of [`Self::entries`].
    pub(crate) fn over_sigma(&self, lambda: f64, sigma: f64, tau: f64, w: f64) -> (f64, f64) {
        let (lp, c) = (lambda / PI, self.c_nu());
        let (p, q) = (lambda * sigma, lambda * tau);
        let (dm, dp) = (p - q, p + q);
        if p < 0.5 {
            // beyond the sector's x0 the integrand is analytic in |Im s| < b = (q - p) sin(phi)/p:
            // Gauss with n points converges like rho^-2n, rho = b + sqrt(b^2 + 1); n for 1e-16
            let n = self.sector.map_or(12, |(x0, sin_phi)| {
                if q - p <= x0 || p == 0.0 {
                    return if p == 0.0 { 1 } else { 12 };
                }
                let b = (q - p) * sin_phi / p;
                let rho = b + (b * b + 1.0).sqrt();
                ((18.5 / rho.ln()).ceil() as usize).clamp(2, 12)
            });
            let (gs, gw) = &self.rules[n - 1];
            let (mut ib, mut ig) = (0.0, 0.0);
            for (s, ws) in gs.iter().zip(gw) {
                let x = q + p * s;
                ib += ws * self.f_b(x);
                ig += ws * x * self.f_lpt(x);
            }
            (-lp * w * ib, -c / PI * w * ig / tau)
        } else {
            (
                -w / (PI * sigma) * (self.f1_b(dm) + self.f1_b(dp)),
                -c / (PI * lambda * sigma) * w * (self.g_lpt(dm) - self.g_lpt(dp)) / tau,
            )
        }
    }
}

/// the operator of the no-slip equations on the half nodes of a uniform grid (any panel
/// width: the slip solver uses it on a grid aligned with the stick circle), with its
/// preconditioner.
pub(crate) struct TangentialOperator {
    pub(crate) grid: Grid,
    pub(crate) sigma: Vec<f64>,
    pub(crate) w: Vec<f64>,
    nu: f64,
    xx: BlockToeplitz,
    xy: BlockToeplitz,
    x_yhat: BlockToeplitz,
    yx: BlockToeplitz,
    yx_s: BlockToeplitz,
    yy: BlockToeplitz,
    y_yhat_s: BlockToeplitz,
    pre_x: Circulant,
    pre_y: Circulant,
    partial: Vec<f64>,
    /// rows with $\lambda\sigma < \tfrac12$ and their direct coefficients of $X$ and $Y$ in
    /// the $1/\sigma$ terms.
    direct: Vec<(usize, Vec<f64>, Vec<f64>)>,
}

impl TangentialOperator {
    /// the operator of the kernels `k` at $\lambda$ on `grid`.
    pub(crate) fn new(k: Kernels, lambda: f64, grid: Grid) -> Result<Self> {
        let nu = k.nu;
        let (p, h, m) = (grid.panels, grid.h, grid.m);
        let plans = Plans::new(smooth_length(2 * p));
        let sigma = grid.half_nodes();
        let w = grid.half_weights();
        let n = sigma.len();
        let o = &grid.offsets;
        let c_nu = k.c_nu();
        let sector = k.sector.map(|(x0, s)| (x0 / lambda, s));
        // a convolution with kernel f(lambda x), column weights times `scale`
        let ones = vec![1.0; m];
        let conv = |parity: f64, diagonal: f64, scale: f64, f: &dyn Fn(f64) -> f64| {
            let cols: Vec<f64> = grid.weights.iter().map(|v| scale * v).collect();
            BlockToeplitz::convolution(
                p,
                &plans,
                h,
                (o, &ones),
                (o, &cols),
                parity,
                diagonal,
                sector,
                |x| f(lambda * x),
            )
        };
        let lp = lambda / PI;
        let xx = conv(1.0, 2.0 - nu, lp, &|x| k.f_a(x));
        let xy = conv(1.0, 0.0, c_nu * lp, &|x| k.f_lmt(x));
        let x_yhat = conv(-1.0, 0.0, c_nu / PI, &|x| k.f1_lmt(x));
        let yx = conv(1.0, -nu, lp, &|x| k.f_b(x));
        let yx_s = conv(-1.0, 0.0, -1.0 / PI, &|x| k.f1_b(x));
        let yy = conv(1.0, 4.0 * (1.0 - nu) / (2.0 - nu), c_nu * lp, &|x| {
            k.f_lpt(x)
        });
        let y_yhat_s = conv(1.0, 0.0, -c_nu / (PI * lambda), &|x| k.g_lpt(x));
        // the block-diagonal part (X-X and Y-Y circulants): half the memory of the coupled
        // 2 x 2 circulant
        let (pre_x, pre_y) = (xx.circulant()?, yy.circulant()?);
        // rows with lambda sigma < 1/2: the 1/sigma terms directly in forms without division
        // by sigma (an FFT product's rounding, divided by a small sigma, dominated the
        // residual at a/H = 1e4)
        let direct = (0..n)
            .filter(|&i| lambda * sigma[i] < 0.5)
            .map(|i| {
                let (mut rx, mut ry) = (vec![0.0; n], vec![0.0; n]);
                for j in 0..n {
                    (rx[j], ry[j]) = k.over_sigma(lambda, sigma[i], sigma[j], w[j]);
                }
                (i, rx, ry)
            })
            .collect();
        Ok(TangentialOperator {
            partial: partial_integrals(m),
            grid,
            sigma,
            w,
            nu,
            xx,
            xy,
            x_yhat,
            yx,
            yx_s,
            yy,
            y_yhat_s,
            pre_x,
            pre_y,
            direct,
        })
    }

    /// half-range nodes per unknown function.
    pub(crate) fn len(&self) -> usize {
        self.sigma.len()
    }

    /// the two rows of the equations (identity, Volterra and integral terms) for $X$, $Y$
    /// at the half nodes.
    pub(crate) fn apply(&self, xh: &[f64], yh: &[f64]) -> (Vec<f64>, Vec<f64>) {
        let (n, m, p) = (self.len(), self.grid.m, self.grid.panels);
        let plans = self.xx.plans();
        let yhat: Vec<f64> = yh.iter().zip(&self.sigma).map(|(y, s)| y / s).collect();
        let (xs, ys, yhs) = (
            plans.spectra(xh, p, m, 1.0),
            plans.spectra(yh, p, m, 1.0),
            plans.spectra(&yhat, p, m, -1.0),
        );
        let mut e1 = plans.accumulator(m, 1.0);
        self.xx.multiply_add(&xs, &mut e1);
        self.xy.multiply_add(&ys, &mut e1);
        self.x_yhat.multiply_add(&yhs, &mut e1);
        let mut e2 = plans.accumulator(m, 1.0);
        self.yx.multiply_add(&xs, &mut e2);
        self.yy.multiply_add(&ys, &mut e2);
        let mut e2s = plans.accumulator(m, -1.0);
        self.yx_s.multiply_add(&xs, &mut e2s);
        self.y_yhat_s.multiply_add(&yhs, &mut e2s);
        for s in [xs, ys, yhs] {
            plans.recycle(s);
        }
        let (e1, e2, e2s) = (
            plans.synthesise(e1, p),
            plans.synthesise(e2, p),
            plans.synthesise(e2s, p),
        );
        // Volterra: (nu / sigma) int_0^sigma X
        let (h, nu) = (self.grid.h, self.nu);
        let mut cum = 0.0;
        let mut second = vec![0.0; n];
        for k in 0..self.grid.half_panels() {
            for a in 0..m {
                let i = k * m + a;
                let part: f64 = (0..m)
                    .map(|b| 0.5 * h * self.partial[a * m + b] * xh[k * m + b])
                    .sum();
                second[i] = e2[i] + e2s[i] / self.sigma[i] + nu * (cum + part) / self.sigma[i];
            }
            cum += (0..m)
                .map(|b| self.grid.weights[b] * xh[k * m + b])
                .sum::<f64>();
        }
        for (i, rx, ry) in &self.direct {
            let d: f64 = rx.iter().zip(xh).map(|(a, b)| a * b).sum::<f64>()
                + ry.iter().zip(yh).map(|(a, b)| a * b).sum::<f64>();
            second[*i] += d - e2s[*i] / self.sigma[*i];
        }
        (e1, second)
    }

    /// the first row's $X$ part alone, $(2-\nu)X + \frac\lambda\pi T_{F_A}X$ (the soft
    /// approximation's operator).
    pub(crate) fn apply_xx(&self, xh: &[f64]) -> Vec<f64> {
        self.xx.apply_half(xh, 1.0)
    }

    /// the circulant preconditioner of [`Self::apply_xx`].
    pub(crate) fn precondition_x(&self, rx: &[f64]) -> Vec<f64> {
        self.pre_x.apply_half(rx, 1.0)
    }

    /// the block-diagonal circulant preconditioner.
    pub(crate) fn precondition(&self, rx: &[f64], ry: &[f64]) -> (Vec<f64>, Vec<f64>) {
        (
            self.pre_x.apply_half(rx, 1.0),
            self.pre_y.apply_half(ry, 1.0),
        )
    }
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
    let rules = division_free_rules();
    let k = Kernels::new(tr.longitudinal, tr.transverse, nu, &rules);
    let op = TangentialOperator::new(k, lambda, Grid::new(half_panels, m))?;
    let n = op.len();
    let apply = |z: &[f64]| -> Vec<f64> {
        let (a, b) = op.apply(&z[..n], &z[n..]);
        let mut out = a;
        out.extend(b);
        out
    };
    let precondition = |r: &[f64]| -> Vec<f64> {
        let (a, b) = op.precondition(&r[..n], &r[n..]);
        let mut out = a;
        out.extend(b);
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
        (
            krylov_tol,
            (1e-2 * options.tolerance).max(1e-14 * (1.0 + lambda)),
        ),
        RESTART,
        options.max_iterations,
    )?;
    let (x, y) = z.split_at(n);
    let integral_x: f64 = x.iter().zip(&op.w).map(|(x, w)| x * w).sum();
    if !(integral_x.is_finite() && integral_x > 0.0) {
        return Err(Error::not_converged(
            "fast tangential solution",
            format!("non-physical result: integral of X = {integral_x:e}"),
        ));
    }
    Ok(Level {
        compliance: 1.0 / (4.0 * integral_x),
        sigma: op.sigma.clone(),
        w: op.w.clone(),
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
