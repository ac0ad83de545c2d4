//! the coupled Nystrom solution of the tangential no-slip equations, with the Volterra term
//! integrated exactly through the Legendre interpolant of $X$.

use std::f64::consts::PI;

use faer::Mat;

use super::kernels::TangentialKernels;
use super::shape::EvenLegendre;
use crate::accuracy::Accuracy;
use crate::error::{Error, Result};
use crate::fredholm::adaptive::refine;
use crate::fredholm::nystrom::{half_range_rule, solve_system};
use crate::kernels::PairCompliance;
use crate::materials::check_non_negative;
use crate::normal::solve::{N_MAX, N_START};
use crate::transform::TransformCache;

/// a converged no-slip tangential solution.
#[derive(Debug, Clone)]
pub struct TangentialSolution {
    /// the pair's compliance.
    pub pair: PairCompliance,
    /// $\lambda = a/H$.
    pub a_over_h: f64,
    /// the paper's Table 3 quantity $C_x\mu_1 a = 2\Delta\mu_1 a/P_x$.
    pub compliance: f64,
    /// relative error of the compliance: its change against the next finer resolution (the
    /// returned solution is the coarser one), at least the rounding floor.
    pub error_estimate: f64,
    /// half-range nodes of the returned solution.
    pub nodes: usize,
    /// nodes $\sigma_i$.
    pub sigma: Vec<f64>,
    /// $X(\sigma_i)$.
    pub x: Vec<f64>,
    /// $Y(\sigma_i)$.
    pub y: Vec<f64>,
    pub(crate) x_shape: EvenLegendre,
    pub(crate) y_shape: EvenLegendre,
    pub(crate) h_shape: EvenLegendre,
}

/// $P_0 .. P_{m-1}$ at `x`.
fn legendre_all(m: usize, x: f64) -> Vec<f64> {
    let mut p = vec![0.0; m];
    crate::numerics::legendre(x, &mut p, None);
    p
}

/// the matrix $V$ with $(VX)_i = \sigma_i^{-1}\int_0^{\sigma_i} X$ for the even interpolant of
/// $X$ through the half-range nodes: $X = \sum_{k\ {\rm even}} c_k P_k$,
/// $c_k = (2k+1)\sum_j w_j P_k(\sigma_j) X_j$, $\int_0^\sigma P_0 = \sigma$,
/// $\int_0^\sigma P_k = (P_{k+1}(\sigma) - P_{k-1}(\sigma))/(2k+1)$ for even $k \ge 2$.
pub(crate) fn volterra_matrix(s: &[f64], w: &[f64]) -> Mat<f64> {
    let n = s.len();
    let m = 2 * n; // P_0 .. P_{2n-1}; even ones up to 2n - 2
    let at_nodes: Vec<Vec<f64>> = s.iter().map(|&x| legendre_all(m + 1, x)).collect();
    Mat::<f64>::from_fn(n, n, |i, j| {
        let pi = &at_nodes[i];
        let pj = &at_nodes[j];
        let mut v = 0.0;
        for k in (0..m).step_by(2) {
            let integral = if k == 0 {
                s[i]
            } else {
                (pi[k + 1] - pi[k - 1]) / (2 * k + 1) as f64
            };
            v += integral * (2 * k + 1) as f64 * w[j] * pj[k];
        }
        v / s[i]
    })
}

struct Level {
    compliance: f64,
    sigma: Vec<f64>,
    x: Vec<f64>,
    y: Vec<f64>,
}

fn solve_level(
    nu: f64,
    lambda: f64,
    kernels: Option<&TangentialKernels>,
    n: usize,
) -> Result<Level> {
    let (s, w) = half_range_rule(n);
    let f = 2.0 * lambda / PI;
    let v = volterra_matrix(&s, &w);
    let mut a = Mat::<f64>::zeros(2 * n, 2 * n);
    for i in 0..n {
        a[(i, i)] = 2.0 - nu;
        a[(n + i, n + i)] = 4.0 * (1.0 - nu) / (2.0 - nu);
        a[(n + i, i)] = -nu;
        for j in 0..n {
            a[(n + i, j)] += nu * v[(i, j)];
        }
    }
    if let Some(k) = kernels {
        for i in 0..n {
            let p = lambda * s[i];
            for j in 0..n {
                let q = lambda * s[j];
                let [xx, xy, yx, yy] = k.operator(p, q);
                a[(i, j)] += f * w[j] * xx;
                a[(i, n + j)] += f * w[j] * xy;
                a[(n + i, j)] += f * w[j] * yx;
                a[(n + i, n + j)] += f * w[j] * yy;
            }
        }
    }
    let rhs = Mat::<f64>::from_fn(2 * n, 1, |i, _| if i < n { 1.0 } else { 0.0 });
    let sol = solve_system("tangential Nystrom system", &a, &rhs)?;
    let x: Vec<f64> = (0..n).map(|i| sol[(i, 0)]).collect();
    let y: Vec<f64> = (0..n).map(|i| sol[(n + i, 0)]).collect();
    let integral_x: f64 = (0..n).map(|i| w[i] * x[i]).sum();
    if !(integral_x.is_finite() && integral_x > 0.0) {
        return Err(Error::not_converged(
            "tangential solution",
            format!("non-physical result: integral of X = {integral_x}"),
        ));
    }
    Ok(Level {
        compliance: 1.0 / (4.0 * integral_x),
        sigma: s,
        x,
        y,
    })
}

/// the rounding floor of the tangential solvers, $100\,\varepsilon\,(1 + \lambda)$, as for the
/// normal ones ([`crate::normal::rounding_floor`]); `tests/error_estimates.rs` measures the
/// errors that reach it.
pub fn rounding_floor(a_over_h: f64) -> f64 {
    crate::normal::rounding_floor(a_over_h)
}

/// the first resolution of the adaptive tangential solvers, as for the normal ones: the
/// coupled kernels reach $10^{-8}$ from about $3\lambda + 4$ half-range nodes.
pub(crate) fn start_resolution(a_over_h: f64, n_start: usize) -> usize {
    crate::normal::solve::start_resolution(a_over_h, n_start)
}

/// solves the no-slip tangential problem at $\lambda = a/H$ to the relative accuracy
/// `options.tolerance` of the compliance: the resolution grows by half
/// ([`crate::fredholm::adaptive`]) until the compliance agrees with the next resolution, and
/// that (coarser) solution is returned with the measured change as its estimate.
pub fn solve_tangential(
    pair: impl Into<PairCompliance>,
    a_over_h: f64,
    accuracy: &Accuracy,
) -> Result<TangentialSolution> {
    solve_tangential_with(&TransformCache::new(), &pair.into(), a_over_h, accuracy)
}

/// [`solve_tangential`] with the transforms of `cache`.
pub(crate) fn solve_tangential_with(
    cache: &TransformCache,
    pair: &PairCompliance,
    a_over_h: f64,
    options: &Accuracy,
) -> Result<TangentialSolution> {
    check_non_negative("a_over_h", a_over_h)?;
    crate::trace::bump(|c| c.tangential += 1);
    let kernels = TangentialKernels::for_pair(cache, pair, a_over_h, options.beta_rule);
    let nu = pair.nu();
    let acc = refine(
        "tangential solution",
        start_resolution(a_over_h, options.start_or(N_START)),
        options.max_or(N_MAX),
        options.tolerance,
        rounding_floor(a_over_h),
        |n| solve_level(nu, a_over_h, kernels.as_ref(), n),
        |a: &mut Level, b: &mut Level| Ok((a.compliance - b.compliance).abs() / b.compliance),
    )?;
    let l = acc.level;
    let w = half_range_rule(acc.n).1;
    Ok(TangentialSolution::from_nodes(
        pair.clone(),
        a_over_h,
        (l.compliance, acc.estimate, acc.n),
        l.sigma,
        &w,
        l.x,
        l.y,
    ))
}

impl TangentialSolution {
    /// a solution from $X$, $Y$ at the half-range nodes `sigma` (Gauss weights `w`), with
    /// `(compliance, error_estimate, nodes)`; the even Legendre shapes of $X$, $Y$ and
    /// $h = Y/\sigma^2$ go through the node values.
    pub(crate) fn from_nodes(
        pair: PairCompliance,
        a_over_h: f64,
        (compliance, error_estimate, nodes): (f64, f64, usize),
        sigma: Vec<f64>,
        w: &[f64],
        x: Vec<f64>,
        y: Vec<f64>,
    ) -> Self {
        let h: Vec<f64> = sigma.iter().zip(&y).map(|(s, y)| y / (s * s)).collect();
        TangentialSolution {
            x_shape: EvenLegendre::through(&sigma, w, &x),
            y_shape: EvenLegendre::through(&sigma, w, &y),
            h_shape: EvenLegendre::through(&sigma, w, &h),
            pair,
            a_over_h,
            compliance,
            error_estimate,
            nodes,
            sigma,
            x,
            y,
        }
    }
}
