//! a Chebyshev-Galerkin solution of the coupled no-slip tangential equations, independent of
//! the Nystrom discretisation of [`super::solve_tangential`] (it shares only the kernels of
//! [`TangentialKernels`], i.e. the transform tables, and the linear solve with its residual
//! check).
//!
//! # the method
//! all kernels $\mathcal C$, $\mathcal Q$, $\mathcal D$ are even in both arguments and
//! $\frac1\sigma\int_0^\sigma X$ is even for even $X$, so the equations of [`super`] hold as
//! equations between even functions on $[-1, 1]$. $X$ and $Y$ are expanded in even Chebyshev
//! polynomials, $X = \sum_{j<m} a_jT_{2j}$, $Y = \sum_{j<m} b_jT_{2j}$ ($Y = O(\sigma^2)$ is
//! not imposed; the expansion approaches it as $m$ grows), and both residuals are made
//! orthogonal to $T_{2i}$, $i < m$, in $\langle u, v\rangle = \int_{-1}^1 uv\,(1-s^2)^{-1/2}ds$
//! ($\langle T_0, T_0\rangle = d_0 = \pi$, $\langle T_{2i}, T_{2i}\rangle = d_i = \pi/2$), as for
//! the normal problem ([`crate::normal::solve_normal_galerkin`]). With $f = 2\lambda/\pi$,
//! $$ (2-\nu)a_i + \frac{f}{d_i}\sum_j\big(K^{A}_{ij}a_j - c_\nu K^{Q}_{ij}b_j\big) = \delta_{i0},$$
//! $$ \frac{4(1-\nu)}{2-\nu}b_i - \nu a_i + \nu\sum_j V_{ij}a_j +
//!    \frac{f}{d_i}\sum_j\big(-K^{B}_{ij}a_j + c_\nu K^{D}_{ij}b_j\big) = 0, $$
//! $K^{k}_{ij} = \int_{-1}^1\frac{T_{2i}(s)}{\sqrt{1-s^2}}\int_0^1k(\lambda s,\lambda t)
//! T_{2j}(t)\,dt\,ds$ for $k = \mathcal C[A](p,q)$, $\mathcal Q[K_L-K_T](p,q)$,
//! $\mathcal Q[B](q,p)$, $\mathcal D[K_L+K_T](p,q)$. The double integrals are
//! $A^{\mathsf T}\Phi_k B$ with Gauss-Chebyshev in $s$ and Fejér's first rule in $t$, both on
//! their positive halves by parity, of the sizes the normal solver uses (the kernels are built
//! from $F$, $F_1$, $F_2$ at $\lambda(s\pm t)$, analytic in the same strip
//! $|\Im s| < 2/\lambda$): $N_s = m + \lceil 20/\ln\rho\rceil + 16$,
//! $N_t = 2m + \lceil 40/\ln\rho\rceil + 16$, $\ln\rho = \operatorname{asinh}(2/\lambda)$.
//!
//! the Volterra term is exact for the expansion: $g_j(\sigma) = \frac1\sigma\int_0^\sigma T_{2j}$
//! is an even polynomial of degree $2j$, $g_0 = 1$ and, from
//! $\int_0^\sigma T_{2j} = \frac12\big[\frac{T_{2j+1}}{2j+1} - \frac{T_{2j-1}}{2j-1}\big]$ and
//! $T_{2k+1}(\sigma)/\sigma = (-1)^k\big[1 + 2\sum_{l=1}^k(-1)^lT_{2l}\big]$,
//! $$ g_j = \frac{T_{2j}}{2j+1} + \frac{2j}{4j^2-1}\sum_{l<j}(-1)^{j+l}\,e_l\,T_{2l},
//!    \qquad e_0 = 1,\ e_l = 2, $$
//! so $V_{ij}$, the $T_{2i}$ coefficient of $g_j$, is known in closed form (upper triangular, no
//! division by $\sigma$, no cancellation; checked against quadrature on points avoiding
//! $\sigma = 0$ in the unit tests).
//!
//! then $\int_0^1 X = \sum_j a_j/(1-4j^2)$ and $C_x\mu_1a = 1/(4\int_0^1 X)$.
//!
//! # accuracy control
//! the shared loop of [`crate::fredholm::adaptive`]: $m$ starts where the Nystrom solver does
//! and grows by half until the compliance of $m$ agrees with the next $m$ to the tolerance;
//! the solution at $m$ is returned with that change as its error (it falls geometrically in
//! $m$). More than $n_{\rm max}$ terms fail with [`Error::NotConverged`].
//!
//! # the result
//! a [`TangentialSolution`] (so the surface and interface stresses work on it unchanged):
//! `compliance`, `error_estimate`, `nodes` = the final number $m$ of terms per unknown, and
//! $X$, $Y$ at the $m$ positive nodes of the $2m$-point Gauss-Legendre rule, through which the
//! even Legendre shapes reproduce the degree-$(2m-2)$ expansions exactly.

use std::f64::consts::PI;

use faer::Mat;

use super::kernels::TangentialKernels;
use super::solve::{rounding_floor, start_resolution, TangentialSolution};
use crate::accuracy::Accuracy;
use crate::error::{Error, Result};
use crate::fredholm::adaptive::refine;
use crate::fredholm::chebyshev::{
    fejer_half, half_angles, quadrature_sizes, volterra_coefficients,
};
use crate::fredholm::nystrom::{half_range_rule, solve_system};
use crate::kernels::PairCompliance;
use crate::materials::check_non_negative;
use crate::normal::solve::{N_MAX, N_START};
use crate::transform::TransformCache;

/// one resolution: `m` even Chebyshev polynomials for each of $X$, $Y$.
struct Level {
    compliance: f64,
    /// coefficients of $X$.
    a: Vec<f64>,
    /// coefficients of $Y$.
    b: Vec<f64>,
}

/// the four Galerkin kernel matrices of [`TangentialKernels::operator`] for `m` unknowns.
fn kernel_matrices(lambda: f64, k: &TangentialKernels, m: usize) -> [Mat<f64>; 4] {
    let (ns, nt) = quadrature_sizes(lambda, m);
    // s: positive half of the ns-point Gauss-Chebyshev rule, weight 2 pi / ns per node (the
    // integrand is even in s)
    let theta_s = half_angles(ns);
    let ws = 2.0 * PI / ns as f64;
    let (theta_t, wt) = fejer_half(nt);
    let (hs, ht) = (ns / 2, nt / 2);
    let mut phi = [
        Mat::<f64>::zeros(hs, ht),
        Mat::<f64>::zeros(hs, ht),
        Mat::<f64>::zeros(hs, ht),
        Mat::<f64>::zeros(hs, ht),
    ];
    for (r, th_s) in theta_s.iter().enumerate() {
        let p = lambda * th_s.cos();
        for (c, th_t) in theta_t.iter().enumerate() {
            let q = lambda * th_t.cos();
            for (f, v) in phi.iter_mut().zip(k.operator(p, q)) {
                f[(r, c)] = v;
            }
        }
    }
    // T_{2j}(cos theta) = cos(2 j theta)
    let b = Mat::<f64>::from_fn(ht, m, |l, j| wt[l] * (2.0 * j as f64 * theta_t[l]).cos());
    let a = Mat::<f64>::from_fn(hs, m, |k, i| ws * (2.0 * i as f64 * theta_s[k]).cos());
    phi.map(|f| a.transpose() * (&f * &b))
}

/// the $2m\times2m$ Galerkin matrix (rows: projections of the two equations divided by $d_i$;
/// columns: $a$, then $b$).
fn galerkin_matrix(
    nu: f64,
    lambda: f64,
    kernels: Option<&TangentialKernels>,
    m: usize,
) -> Mat<f64> {
    let v = volterra_coefficients(m);
    let mut g = Mat::<f64>::zeros(2 * m, 2 * m);
    for i in 0..m {
        g[(i, i)] = 2.0 - nu;
        g[(m + i, m + i)] = 4.0 * (1.0 - nu) / (2.0 - nu);
        g[(m + i, i)] = -nu;
        for j in i..m {
            g[(m + i, j)] += nu * v[(i, j)];
        }
    }
    if let Some(k) = kernels {
        let [kxx, kxy, kyx, kyy] = kernel_matrices(lambda, k, m);
        let f = 2.0 * lambda / PI;
        for i in 0..m {
            let fi = f / if i == 0 { PI } else { 0.5 * PI };
            for j in 0..m {
                g[(i, j)] += fi * kxx[(i, j)];
                g[(i, m + j)] += fi * kxy[(i, j)];
                g[(m + i, j)] += fi * kyx[(i, j)];
                g[(m + i, m + j)] += fi * kyy[(i, j)];
            }
        }
    }
    g
}

fn solve_level(
    nu: f64,
    lambda: f64,
    kernels: Option<&TangentialKernels>,
    m: usize,
) -> Result<Level> {
    let g = galerkin_matrix(nu, lambda, kernels, m);
    // <1, T_{2i}> / d_i = delta_{i0}
    let rhs = Mat::<f64>::from_fn(2 * m, 1, |i, _| if i == 0 { 1.0 } else { 0.0 });
    let sol = solve_system("tangential Galerkin system", &g, &rhs)?;
    let a: Vec<f64> = (0..m).map(|j| sol[(j, 0)]).collect();
    let b: Vec<f64> = (0..m).map(|j| sol[(m + j, 0)]).collect();
    // int_0^1 T_{2j} = 1/(1 - 4 j^2)
    let integral_x: f64 = a
        .iter()
        .enumerate()
        .map(|(j, &aj)| aj / (1.0 - 4.0 * (j * j) as f64))
        .sum();
    if !(integral_x.is_finite() && integral_x > 0.0) {
        return Err(Error::not_converged(
            "tangential Galerkin solution",
            format!("non-physical result: integral of X = {integral_x}"),
        ));
    }
    Ok(Level {
        compliance: 1.0 / (4.0 * integral_x),
        a,
        b,
    })
}

/// $\sum_j c_jT_{2j}(\sigma)$ (Clenshaw in $T_2(\sigma) = 2\sigma^2 - 1$, as
/// $T_{2j}(\sigma) = T_j(T_2(\sigma))$).
fn even_cheb_eval(c: &[f64], sigma: f64) -> f64 {
    crate::numerics::clenshaw(c, 2.0 * sigma * sigma - 1.0)
}

/// solves the no-slip tangential problem at $\lambda = a/H$ by the Chebyshev-Galerkin method
/// of the module doc, growing the number $m$ of even Chebyshev polynomials per unknown by half
/// ([`crate::fredholm::adaptive`], from the Nystrom solver's start) until the compliance of
/// $m$ agrees with the next $m$ to `options.tolerance`; the solution at $m$ is returned with
/// that change as its estimate. `nodes` of the result is $m$.
pub fn solve_tangential_galerkin(
    pair: impl Into<PairCompliance>,
    a_over_h: f64,
    accuracy: &Accuracy,
) -> Result<TangentialSolution> {
    solve_tangential_galerkin_with(&TransformCache::new(), &pair.into(), a_over_h, accuracy)
}

/// [`solve_tangential_galerkin`] with the transforms of `cache`.
pub(crate) fn solve_tangential_galerkin_with(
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
        "tangential Galerkin solution",
        start_resolution(a_over_h, options.start_or(N_START)),
        options.max_or(N_MAX),
        options.tolerance,
        rounding_floor(a_over_h),
        |m| solve_level(nu, a_over_h, kernels.as_ref(), m),
        |a: &mut Level, b: &mut Level| Ok((a.compliance - b.compliance).abs() / b.compliance),
    )?;
    let l = acc.level;
    let (s, w) = half_range_rule(acc.n);
    let x: Vec<f64> = s.iter().map(|&t| even_cheb_eval(&l.a, t)).collect();
    let y: Vec<f64> = s.iter().map(|&t| even_cheb_eval(&l.b, t)).collect();
    Ok(TangentialSolution::from_nodes(
        pair.clone(),
        a_over_h,
        (l.compliance, acc.estimate, acc.n),
        s,
        &w,
        x,
        y,
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn volterra_coefficients_match_quadrature_away_from_zero() {
        // project sigma^{-1} int_0^sigma T_{2j} onto T_{2i} by Gauss-Chebyshev on an even
        // number of nodes (none at sigma = 0), the integral from the antiderivative
        let m = 40;
        let v = volterra_coefficients(m);
        let n = 4 * m;
        let mut worst = 0.0f64;
        for j in 0..m {
            let g = |s: f64| -> f64 {
                let th = s.acos();
                let n2 = 2 * j;
                let int = if j == 0 {
                    s
                } else {
                    0.5 * (((n2 + 1) as f64 * th).cos() / (n2 + 1) as f64
                        - ((n2 - 1) as f64 * th).cos() / (n2 - 1) as f64)
                };
                int / s
            };
            for i in 0..m {
                let q: f64 = (0..n)
                    .map(|k| {
                        let th = (2 * k + 1) as f64 * PI / (2 * n) as f64;
                        PI / n as f64 * g(th.cos()) * (2.0 * i as f64 * th).cos()
                    })
                    .sum();
                let d = if i == 0 { PI } else { 0.5 * PI };
                worst = worst.max((q / d - v[(i, j)]).abs());
            }
        }
        assert!(worst < 1e-11, "{worst:.1e}");
    }

    #[test]
    fn even_clenshaw_is_the_trigonometric_form() {
        let c = [0.3, -1.2, 0.7, 0.25, -0.4];
        for &s in &[0.0, 0.1, 0.5, 0.93, 1.0] {
            let th = f64::acos(s);
            let v: f64 = c
                .iter()
                .enumerate()
                .map(|(j, cj)| cj * (2.0 * j as f64 * th).cos())
                .sum();
            assert!((even_cheb_eval(&c, s) - v).abs() < 1e-14);
        }
    }
}
