//! a Chebyshev-Galerkin solution of the micro-slip equations, independent of the Nystrom
//! discretisation of [`SlipProblem::solve`] (it shares only the normal solution, the kernels
//! of [`TangentialKernels`] and the linear solve with its residual check).
//!
//! # the method
//! in the stick circle, with $u = \sigma/\gamma$,
//! $X_1(\gamma u) = \sum_{j<m} a_jT_{2j}(u)$ and $\Psi_1(\gamma u) = u^2\sum_{j<m} b_jT_{2j}(u)$
//! (so $\Psi_1 = O(\sigma^2)$ exactly and $\int_0^\gamma\Psi_1/\tau^2$ is finite). The
//! stick-circle equations (41a,b) (those of [`SlipProblem::solve`]: the no-slip equations on
//! $0 < \sigma < \gamma$ with the annulus parts $X_1 = -2f\Phi_0$, $\Psi_1 = \delta t^2\Phi_0$
//! as known shapes times the unknowns $f$, $\delta$) are even in $u$ and are made orthogonal to
//! $T_{2i}$, $i < m$, in $\int_{-1}^1 uv\,(1-s^2)^{-1/2}ds$, each projection divided by
//! $d_i = \langle T_{2i}, T_{2i}\rangle$. The stick-circle double integrals use Gauss-Chebyshev
//! in $s$ and Fejér's first rule in $v$ (sizes as in [`crate::tangential`]'s Galerkin solver,
//! at the effective $\lambda\gamma$); the annulus integrals a Gauss-Legendre rule on panels of
//! $[\gamma, 1]$ doubling in width from $\gamma$ and no wider than $1/\lambda$; the Volterra
//! term is exact ($V_{ij}$ in closed form). The auxiliary conditions are the expansions at
//! $u = 1$: (42a) $\sum_ja_j + 2f\Phi_0(\gamma) = 0$, (42b) $\sum_jb_j - \delta\gamma^2\Phi_0(\gamma) = 0$.
//! Soft approximation: $b = 0$, $\delta = 0$, $m + 1$ unknowns ($a$, $f$); stiff: $2m + 2$.
//!
//! # outputs
//! as for the Nystrom solver, with the stick-circle integrals exact for the expansions:
//! $\int_0^\gamma X_1 = \gamma\sum_ja_j/(1-4j^2)$, $\int_0^\gamma\Psi_1/\tau^2 = \gamma^{-1}\sum_j b_j/(1-4j^2)$,
//! $\Psi_1(\gamma) = \sum_jb_j$, $\int_0^\gamma X_1'/\tau = \gamma^{-1}\int_0^1\sum_ja_jT_{2j}'(u)/u\,du$
//! (Gauss-Legendre, exact for the polynomial).
//!
//! # accuracy control
//! the shared loop of [`crate::fredholm::adaptive`]: $m$ starts at
//! $\max(m_{\rm start}, \lceil4\lambda\gamma\rceil)$ and grows by half (the annulus rule
//! refined with it) until the outputs of $m$ agree with the next $m$ to the tolerance
//! (relative; $\delta/f$ absolute); the solution at $m$ is returned with that change as its
//! error. More than $m_{\rm max}$ terms fail with [`Error::NotConverged`]. The default
//! tolerance, $10^{-8}$, is that of [`super::SlipOptions::default`].

use std::f64::consts::PI;

use faer::Mat;

use super::solve::{
    level_outputs, output_change, rounding_floor, Approximation, SlipProblem, SlipSolution,
};
use crate::accuracy::Accuracy;
use crate::error::{Error, Result};
use crate::fredholm::adaptive::refine;
use crate::fredholm::chebyshev::{even, fejer_half, half_angles, volterra_coefficients};
use crate::fredholm::nystrom::solve_system;
use crate::quadrature::gauss_legendre_on;
use crate::tangential::TangentialKernels;
use crate::transform::TransformCache;

/// the slip Galerkin solver's default first number of Chebyshev terms per unknown.
const M_START: usize = 8;
/// its default resolution limit.
const M_MAX: usize = 512;

/// one resolution: the outputs of [`level_outputs`].
struct Level {
    outputs: [f64; 4],
}

/// $\int_0^1 T_{2j}'(u)/u\,du$ for $j < m$ (Gauss-Legendre, exact: the integrand is an even
/// polynomial of degree $2j - 2$; $T_n' = nU_{n-1}$).
fn derivative_over_u_integrals(m: usize) -> Vec<f64> {
    let (x, w) = gauss_legendre_on(2 * m + 8, 0.0, 1.0);
    let mut out = vec![0.0; m];
    for (&u, &wu) in x.iter().zip(&w) {
        // U_0 .. U_{2m}
        let mut uk = vec![0.0; 2 * m + 1];
        uk[0] = 1.0;
        if uk.len() > 1 {
            uk[1] = 2.0 * u;
        }
        for k in 2..uk.len() {
            uk[k] = 2.0 * u * uk[k - 1] - uk[k - 2];
        }
        for (j, o) in out.iter_mut().enumerate().skip(1) {
            *o += wu * (2 * j) as f64 * uk[2 * j - 1] / u;
        }
    }
    out
}

/// the annulus rule on $[\gamma, 1]$: panels doubling in width from $\gamma$, split to widths
/// $\le 1/\lambda$, `per_panel` Gauss points each.
fn annulus_rule(gamma: f64, lambda: f64, per_panel: usize) -> (Vec<f64>, Vec<f64>) {
    let mut breaks = vec![gamma];
    while breaks.last().copied().unwrap_or(1.0) * 2.0 < 1.0 {
        let b = breaks.last().copied().unwrap_or(1.0) * 2.0;
        breaks.push(b);
    }
    if breaks.len() > 1 && 1.0 - breaks.last().copied().unwrap_or(0.0) < 0.5 * gamma {
        breaks.pop();
    }
    breaks.push(1.0);
    let wmax = if lambda > 1.0 { 1.0 / lambda } else { 1.0 };
    let (mut t, mut w) = (Vec::new(), Vec::new());
    for p in breaks.windows(2) {
        let pieces = ((p[1] - p[0]) / wmax).ceil().max(1.0) as usize;
        let h = (p[1] - p[0]) / pieces as f64;
        for k in 0..pieces {
            let a = p[0] + k as f64 * h;
            let (x, v) = gauss_legendre_on(per_panel, a, a + h);
            t.extend(x);
            w.extend(v);
        }
    }
    (t, w)
}

/// the four weighted kernels $(K_{xx}, K_{xy}, K_{yx}, K_{yy})$ of (41a,b) at $(p, q)$ (with
/// the factor $2/\pi$; `need_all = false` computes $K_{xx}$ only).
fn kernel4(k: &TangentialKernels, p: f64, q: f64, need_all: bool) -> [f64; 4] {
    let two_pi = 2.0 / PI;
    if need_all {
        k.operator(p, q).map(|v| two_pi * v)
    } else {
        [two_pi * k.operator_xx(p, q), 0.0, 0.0, 0.0]
    }
}

fn solve_level(
    problem: &SlipProblem,
    kernels: Option<&TangentialKernels>,
    gamma: f64,
    approx: Approximation,
    m: usize,
) -> Result<Level> {
    let normal = problem.normal()?;
    let nu = normal.pair.nu();
    let lam = normal.a_over_h;
    let eps = nu / (2.0 - nu);
    let stiff = approx == Approximation::Stiff;
    let lg = lam * gamma;
    // quadrature sizes on [-1, 1] (the Psi basis has degree 2m)
    let log_rho = (2.0 / lg).asinh();
    let ns = even(m + 1 + (20.0 / log_rho).ceil() as usize + 16);
    let nt = even(2 * (m + 1) + (40.0 / log_rho).ceil() as usize + 16);
    let theta_s = half_angles(ns);
    let s: Vec<f64> = theta_s.iter().map(|t| t.cos()).collect();
    let ws = 2.0 * PI / ns as f64;
    let (theta_t, wt) = fejer_half(nt);
    let v: Vec<f64> = theta_t.iter().map(|t| t.cos()).collect();
    let (hs, ht) = (ns / 2, nt / 2);
    // projection rows: A[k][i] = ws T_{2i}(s_k) / d_i
    let proj = Mat::<f64>::from_fn(m, hs, |i, k| {
        let d = if i == 0 { PI } else { 0.5 * PI };
        ws * (2.0 * i as f64 * theta_s[k]).cos() / d
    });
    // annulus rule and the Copson function
    let per_panel = 16 + m / 4;
    let (ta, wa) = annulus_rule(gamma, lam, per_panel);
    let phi = |x: f64| normal.copson(x);
    let phi_a: Vec<f64> = ta.iter().map(|&x| phi(x)).collect();
    let phi_g = phi(gamma);

    let nunk = if stiff { 2 * m + 2 } else { m + 1 };
    let (fcol, dcol) = if stiff {
        (2 * m, 2 * m + 1)
    } else {
        (m, usize::MAX)
    };
    let neq_x = m;
    let mut g = Mat::<f64>::zeros(nunk, nunk);
    let mut rhs = Mat::<f64>::zeros(nunk, 1);
    let c0 = -4.0 * (2.0 / PI).sqrt();
    // local terms
    for i in 0..m {
        g[(i, i)] += 2.0 - nu;
    }
    rhs[(0, 0)] = c0;
    if stiff {
        let vv = volterra_coefficients(m);
        // projection of u^2 T_{2j} onto T_{2i} (closed form: u^2 T_{2j} =
        // T_{2j}/2 + (T_{2j+2} + T_{|2j-2|})/4; a quadrature would alias at degree 4m)
        let mpsi = Mat::<f64>::from_fn(m, m, |i, j| {
            if i == j {
                0.5
            } else if i == j + 1 {
                if j == 0 {
                    0.5
                } else {
                    0.25
                }
            } else if i + 1 == j {
                0.25
            } else {
                0.0
            }
        });
        let cy = 4.0 * (1.0 - nu) / (2.0 - nu);
        for i in 0..m {
            let r = neq_x + i;
            g[(r, i)] -= nu;
            for j in 0..m {
                g[(r, j)] += nu * vv[(i, j)];
                g[(r, m + j)] += cy * mpsi[(i, j)];
            }
        }
    }
    if let Some(k) = kernels {
        let nk = if stiff { 4 } else { 1 };
        // stick-circle kernel tables at (lambda gamma s_k, lambda gamma v_l)
        let mut tab: Vec<Mat<f64>> = (0..nk).map(|_| Mat::<f64>::zeros(hs, ht)).collect();
        // annulus integrals per s node: [K f_shape, K d_shape] for each kernel
        let mut ann_f: Vec<Vec<f64>> = vec![vec![0.0; hs]; nk];
        let mut ann_d: Vec<Vec<f64>> = vec![vec![0.0; hs]; nk];
        for kk in 0..hs {
            let p = lg * s[kk];
            for l in 0..ht {
                let q = lg * v[l];
                let kv = kernel4(k, p, q, stiff);
                for (c, t) in tab.iter_mut().enumerate() {
                    t[(kk, l)] = kv[c];
                }
            }
            for l in 0..ta.len() {
                let q = lam * ta[l];
                let kv = kernel4(k, p, q, stiff);
                let wf = lam * wa[l] * (-2.0 * phi_a[l]);
                let wd = lam * wa[l] * ta[l] * ta[l] * phi_a[l];
                for c in 0..nk {
                    ann_f[c][kk] += kv[c] * wf;
                    ann_d[c][kk] += kv[c] * wd;
                }
            }
        }
        // columns: lambda gamma wt_l T_{2j}(v_l) (X) and lambda gamma wt_l v_l^2 T_{2j}(v_l) (Psi)
        let bx = Mat::<f64>::from_fn(ht, m, |l, j| {
            lg * wt[l] * (2.0 * j as f64 * theta_t[l]).cos()
        });
        let kxx = &proj * (&tab[0] * &bx);
        for i in 0..m {
            for j in 0..m {
                g[(i, j)] += kxx[(i, j)];
            }
            g[(i, fcol)] += (0..hs).map(|kk| proj[(i, kk)] * ann_f[0][kk]).sum::<f64>();
        }
        if stiff {
            let bp = Mat::<f64>::from_fn(ht, m, |l, j| {
                lg * wt[l] * v[l] * v[l] * (2.0 * j as f64 * theta_t[l]).cos()
            });
            let kxy = &proj * (&tab[1] * &bp);
            let kyx = &proj * (&tab[2] * &bx);
            let kyy = &proj * (&tab[3] * &bp);
            let pr = |c: &[f64], i: usize| (0..hs).map(|kk| proj[(i, kk)] * c[kk]).sum::<f64>();
            for i in 0..m {
                let r = neq_x + i;
                for j in 0..m {
                    g[(i, m + j)] += kxy[(i, j)];
                    g[(r, j)] += kyx[(i, j)];
                    g[(r, m + j)] += kyy[(i, j)];
                }
                g[(i, dcol)] += pr(&ann_d[1], i);
                g[(r, fcol)] += pr(&ann_f[2], i);
                g[(r, dcol)] += pr(&ann_d[3], i);
            }
        }
    }
    // (42a), (42b) at u = 1
    let row_a = if stiff { 2 * m } else { m };
    for j in 0..m {
        g[(row_a, j)] = 1.0;
    }
    g[(row_a, fcol)] = 2.0 * phi_g;
    if stiff {
        for j in 0..m {
            g[(row_a + 1, m + j)] = 1.0;
        }
        g[(row_a + 1, dcol)] = -gamma * gamma * phi_g;
    }
    let what = if stiff {
        "micro-slip Galerkin (stiff) system"
    } else {
        "micro-slip Galerkin (soft) system"
    };
    let z = solve_system(what, &g, &rhs)?;
    let a: Vec<f64> = (0..m).map(|j| z[(j, 0)]).collect();
    let b: Vec<f64> = if stiff {
        (0..m).map(|j| z[(m + j, 0)]).collect()
    } else {
        vec![0.0; m]
    };
    let f = z[(fcol, 0)];
    let delta = if stiff { z[(dcol, 0)] } else { 0.0 };

    // outputs
    let cheb_int = |c: &[f64]| -> f64 {
        c.iter()
            .enumerate()
            .map(|(j, cj)| cj / (1.0 - 4.0 * (j * j) as f64))
            .sum()
    };
    let int_x1 = gamma * cheb_int(&a);
    let int_phi_annulus: f64 = phi_a.iter().zip(&wa).map(|(p, w)| p * w).sum();
    let px = -(2.0 * PI).sqrt() * (int_x1 - 2.0 * f * int_phi_annulus);
    let pz = 4.0 * (PI / 2.0).sqrt() * normal.copson_integral();
    let dints = derivative_over_u_integrals(m);
    let i_x: f64 = a.iter().zip(&dints).map(|(a, d)| a * d).sum::<f64>() / gamma;
    let i_phi = -phi_g / gamma
        + ta.iter()
            .zip(&wa)
            .zip(&phi_a)
            .map(|((t, w), p)| w * p / (t * t))
            .sum::<f64>();
    let psi_g: f64 = b.iter().sum();
    let i_psi = 2.0 * cheb_int(&b) / gamma + psi_g / gamma;
    let i_phi3 = -gamma * phi_g + 2.0 * int_phi_annulus;
    let tau0 = -(i_x - 2.0 * f * i_phi + eps * i_psi + eps * delta * i_phi3) / (2.0 * PI).sqrt();
    Ok(Level {
        outputs: level_outputs("micro-slip Galerkin solution", px, pz, f, tau0, delta)?,
    })
}

/// solves the micro-slip problem at the stick ratio $\gamma = c/a \in (0, 1)$ by the
/// Chebyshev-Galerkin method of the module doc, to the problem's accuracy.
/// `nodes` of the result is the final number $m$ of Chebyshev terms per unknown.
pub fn solve_slip_galerkin(
    problem: &SlipProblem,
    stick_ratio: f64,
    approximation: Approximation,
) -> Result<SlipSolution> {
    solve_slip_galerkin_with(problem, stick_ratio, approximation, problem.accuracy())
}

/// [`solve_slip_galerkin`] with explicit accuracy controls (`n_start`, `n_max` count
/// Chebyshev terms per unknown; a $\beta$ rule other than the problem's rebuilds the kernels).
pub fn solve_slip_galerkin_with(
    problem: &SlipProblem,
    stick_ratio: f64,
    approximation: Approximation,
    options: &Accuracy,
) -> Result<SlipSolution> {
    if !(stick_ratio.is_finite() && stick_ratio > 0.0 && stick_ratio < 1.0) {
        return Err(Error::invalid(
            "stick_ratio",
            stick_ratio,
            "a number strictly between 0 and 1",
        ));
    }
    let lam = problem.normal()?.a_over_h;
    let rebuilt;
    let kernels = if options.beta_rule == problem.accuracy().beta_rule {
        problem.kernels()?
    } else {
        rebuilt = TangentialKernels::for_pair(
            &TransformCache::new(),
            &problem.normal()?.pair,
            lam,
            options.beta_rule,
        );
        rebuilt.as_ref()
    };
    let acc = refine(
        "micro-slip Galerkin solution",
        options
            .start_or(M_START)
            .max(2)
            .max((4.0 * lam * stick_ratio).ceil() as usize),
        options.max_or(M_MAX),
        options.tolerance,
        rounding_floor(lam, stick_ratio),
        |m| solve_level(problem, kernels, stick_ratio, approximation, m),
        |a: &mut Level, b: &mut Level| Ok(output_change(a.outputs, b.outputs, approximation)),
    )?;
    Ok(SlipSolution::from_outputs(
        acc.level.outputs,
        stick_ratio,
        approximation,
        acc.estimate,
        acc.n,
    ))
}
