//! a Chebyshev-Galerkin solution of the normal-contact equation, independent of the Nystrom
//! discretisation of [`super::solve_normal`] (it shares only the kernel transform $F$, the
//! linear solve with its residual check and the pressure formula).
//!
//! # the method
//! $G$ is even, so the equation is equivalently, on $[-1, 1]$,
//! $$ G(s) + \frac{\lambda}{\pi}\int_{-1}^{1} F(\lambda(s-t))\,G(t)\,dt = f(s),
//!    \qquad f = 1 \text{ or } s^2 . $$
//! $G$ is expanded in even Chebyshev polynomials, $G(s) = \sum_{j=0}^{m-1} a_j T_{2j}(s)$, and
//! the residual is made orthogonal to $T_{2i}$, $i < m$, in the Chebyshev-weighted inner
//! product $\langle u, v\rangle = \int_{-1}^1 u v\,(1-s^2)^{-1/2}ds$ (chosen because the
//! $T_{2i}$ are orthogonal in it, with $\langle T_0, T_0\rangle = \pi$ and
//! $\langle T_{2i}, T_{2i}\rangle = \pi/2$, so the system is the identity plus a compact part
//! and the right-hand sides are exact: $1 = T_0$, $s^2 = \tfrac12 T_0 + \tfrac12 T_2$):
//! $$ a_i + \frac{\lambda}{\pi d_i}\sum_j K_{ij} a_j = f_i, \qquad
//!    K_{ij} = \int_{-1}^{1}\frac{T_{2i}(s)}{\sqrt{1-s^2}}\int_{-1}^{1}F(\lambda(s-t))\,T_{2j}(t)
//!    \,dt\,ds, $$
//! $d_0 = \pi$, $d_i = \pi/2$. The double integrals are sums of low rank,
//! $K \approx A^{\mathsf T}\Phi B$: Gauss-Chebyshev in $s$ ($N_s$ nodes, weights $\pi/N_s$) and
//! Fejér's first rule in $t$ ($N_t$ Chebyshev nodes), both folded onto their positive halves
//! by parity, $\Phi_{kl} = F(\lambda(s_k - t_l)) + F(\lambda(s_k + t_l))$. The integrands (in
//! $t$ at fixed $s$; the inner integrals in $s$ conservatively) are analytic inside the
//! Bernstein ellipse of parameter $\ln\rho = \operatorname{asinh}(2/\lambda)$ (the strip
//! $|\Im s| < 2/\lambda$ of $F(\lambda\,\cdot)$) times polynomials of degree
//! $< 2m$, so $N_s = m + \lceil 20/\ln\rho\rceil + 16$ (Gauss: error $\sim\rho^{2m-2N_s}$) and
//! $N_t = 2m + \lceil 40/\ln\rho\rceil + 16$ (Fejér: error $\sim\rho^{2m-N_t}$) put the
//! quadrature error below $e^{-40}$; for large $\lambda$ that is about $10\lambda$ and
//! $20\lambda$ points.
//!
//! then $C_1 = G_2(1)/G_1(1)$ with $G_k(1) = \sum_j a^{(k)}_j$, $G = C_1G_1 - G_2$ with
//! coefficients $c_j$, $\int_0^1 G = \sum_j c_j/(1-4j^2)$ and $C_2 = \pi/(4\int_0^1 G)$.
//! The returned $G$ and $G'$ (and so the pressure and $C_3$, by the same formula and maximiser
//! as the Nystrom solver) are the iterated (Sloan) Galerkin solution
//! $$ \tilde G(\sigma) = C_1 - \sigma^2 - \frac{\lambda}{\pi}\int_{-1}^{1}F(\lambda(\sigma-t))
//!    \sum_j c_j T_{2j}(t)\,dt, \qquad
//!    \tilde G'(\sigma) = -2\sigma - \frac{\lambda^2}{\pi}\int_{-1}^{1}F'(\lambda(\sigma-t))
//!    \sum_j c_j T_{2j}(t)\,dt, $$
//! by the $t$ rule above, sampled at Chebyshev-Lobatto points of $[0, 1]$ (about
//! $\sqrt2\,m + 17$ of them, as many as resolve what the $m$ terms do on $[-1, 1]$):
//! differentiating the expansion term by term amplifies the rounding of the $c_j$ like
//! $(2m)^2$ ($10^{-9}$ in $C_3$ at $m = 480$, $\lambda = 20$), the integral does not.
//!
//! # accuracy control
//! the shared loop of [`crate::fredholm::adaptive`]: $m$ starts where the Nystrom solver
//! does and grows by half until $C_1, C_2, C_3$ of $m$ agree with the next $m$ to the
//! tolerance; the solution at $m$ is returned, and that change is its error (the error falls
//! geometrically in $m$, so the finer solution is far more accurate than the returned one).

use std::f64::consts::PI;

use faer::Mat;

use crate::accuracy::Accuracy;
use crate::error::{Error, Result};
use crate::fredholm::chebyshev::{fejer_half, fejer_half_nodes, half_angles, quadrature_sizes};
use crate::fredholm::nystrom::solve_system;
use crate::kernels::PairCompliance;
use crate::materials::check_non_negative;
use crate::transform::{ChebSeries, CosineTransform, TransformCache};

use super::solve::{
    normal_transform, peak_pressure, rounding_floor, start_resolution, NormalSolution, N_MAX,
    N_START,
};
use crate::fredholm::adaptive::refine;

/// one resolution: `m` even Chebyshev polynomials.
pub(crate) struct Level {
    pub(crate) c1: f64,
    pub(crate) c2: f64,
    pub(crate) c3: f64,
    pub(crate) peak: f64,
    pub(crate) g: ChebSeries,
    pub(crate) dg: ChebSeries,
    pub(crate) integral_g: f64,
}

/// $\ln\rho$ of the Bernstein ellipse of $[-1, 1]$ through $z = x + iy$.
fn bernstein_log_rho(x: f64, y: f64) -> f64 {
    let a = 0.5 * ((x - 1.0).hypot(y) + (x + 1.0).hypot(y));
    (a + (a * a - 1.0).max(0.0).sqrt()).ln()
}

/// the degree of the series for $G$ on $[0, 1]$ that resolves what $m$ even terms on
/// $[-1, 1]$ do. The integral $\int_{-1}^1 F(\lambda(\sigma-t))G(t)\,dt$ is singular only
/// where a singularity $\sigma - t = \pm 2i/\lambda$ meets an end of the range, at
/// $\sigma = \pm1 \pm 2i/\lambda$; this point limits the coefficients to $\rho_1^{-2j}$
/// ($T_{2j}$ on $[-1, 1]$) and $\rho_2^{-d}$ (degree $d$ on $[0, 1]$, where it sits at
/// $1 + 4i/\lambda$ in the variable $2\sigma - 1$), so $d = 2m\ln\rho_1/\ln\rho_2 + 16$
/// (about $\sqrt2\,m + 16$ for large $\lambda$).
fn sample_degree(lambda: f64, m: usize) -> usize {
    if lambda == 0.0 {
        return 2 * m;
    }
    let b = 2.0 / lambda;
    let ratio = 2.0 * bernstein_log_rho(1.0, b) / bernstein_log_rho(1.0, 2.0 * b);
    (m as f64 * ratio).ceil() as usize + 16
}

/// the Galerkin matrix $I + \frac{\lambda}{\pi}D^{-1}K$ for `m` unknowns.
fn galerkin_matrix(lambda: f64, transform: Option<&CosineTransform>, m: usize) -> Mat<f64> {
    let Some(tr) = transform else {
        return Mat::<f64>::identity(m, m);
    };
    let (ns, nt) = quadrature_sizes(lambda, m);
    // s: positive half of the ns-point Gauss-Chebyshev rule (weight pi/ns per node, doubled
    // for the pair +-s_k: the inner integral is even in s)
    let theta_s = half_angles(ns);
    let ws = 2.0 * PI / ns as f64;
    let (theta_t, wt) = fejer_half(nt);
    let t: Vec<f64> = theta_t.iter().map(|th| th.cos()).collect();
    let phi = Mat::<f64>::from_fn(ns / 2, nt / 2, |k, l| {
        let s = theta_s[k].cos();
        tr.value(lambda * (s - t[l])) + tr.value(lambda * (s + t[l]))
    });
    // T_{2j}(cos theta) = cos(2 j theta)
    let b = Mat::<f64>::from_fn(nt / 2, m, |l, j| {
        wt[l] * (2.0 * j as f64 * theta_t[l]).cos()
    });
    let a = Mat::<f64>::from_fn(ns / 2, m, |k, i| ws * (2.0 * i as f64 * theta_s[k]).cos());
    let h = &phi * &b;
    let k = a.transpose() * &h;
    Mat::<f64>::from_fn(m, m, |i, j| {
        let d = if i == 0 { PI } else { 0.5 * PI };
        let delta = if i == j { 1.0 } else { 0.0 };
        delta + lambda / (PI * d) * k[(i, j)]
    })
}

/// $\int_{-1}^1 F(\lambda(x-t))\,G(t)\,dt$ and its $x$-derivative by the $t$ rule of a level,
/// for $G$ given at the rule's positive nodes (`wg[l]` $= v_l G(t_l)$).
fn kernel_sums(lambda: f64, tr: &CosineTransform, t: &[f64], wg: &[f64], x: f64) -> (f64, f64) {
    let (mut v, mut d) = (0.0, 0.0);
    for (&tl, &w) in t.iter().zip(wg) {
        v += w * (tr.value(lambda * (x - tl)) + tr.value(lambda * (x + tl)));
        d += w * (tr.derivative(lambda * (x - tl)) + tr.derivative(lambda * (x + tl)));
    }
    (v, lambda * d)
}

/// the coefficients $a^{(1)}, a^{(2)}$ (columns) of $G_1, G_2$ for `m` unknowns.
fn galerkin_coefficients(
    lambda: f64,
    transform: Option<&CosineTransform>,
    m: usize,
) -> Result<Mat<f64>> {
    let a = galerkin_matrix(lambda, transform, m);
    // right-hand sides' coefficients: 1 = T_0, s^2 = (T_0 + T_2)/2
    let rhs = Mat::<f64>::from_fn(m, 2, |i, c| match (c, i) {
        (0, 0) => 1.0,
        (1, 0) | (1, 1) => 0.5,
        _ => 0.0,
    });
    solve_system("normal-contact Galerkin system", &a, &rhs)
}

pub(crate) fn solve_level(
    lambda: f64,
    transform: Option<&CosineTransform>,
    m: usize,
) -> Result<Level> {
    let sol = galerkin_coefficients(lambda, transform, m)?;
    // T_{2j}(1) = 1
    let g1_at_1: f64 = (0..m).map(|j| sol[(j, 0)]).sum();
    let g2_at_1: f64 = (0..m).map(|j| sol[(j, 1)]).sum();
    let c1 = g2_at_1 / g1_at_1;
    let c: Vec<f64> = (0..m).map(|j| c1 * sol[(j, 0)] - sol[(j, 1)]).collect();
    // int_0^1 T_{2j} = 1/(1 - 4 j^2)
    let integral_g: f64 = c
        .iter()
        .enumerate()
        .map(|(j, &cj)| cj / (1.0 - 4.0 * (j * j) as f64))
        .sum();
    if !(c1.is_finite() && integral_g.is_finite() && integral_g > 0.0) {
        return Err(Error::not_converged(
            "normal-contact Galerkin solution",
            format!("non-physical result: C1 = {c1}, integral of G = {integral_g}"),
        ));
    }
    let xs = ChebSeries::lobatto_points(0.0, 1.0, sample_degree(lambda, m));
    // the iterated (Sloan) solution G = C1 - x^2 - (lambda/pi) int F G and its derivative,
    // with int F G by the t rule of the matrix: differentiating the expansion term by term
    // instead amplifies the rounding of the coefficients like m^2 (seen: 1e-9 in C3 at m = 480)
    let (t, wg) = match transform {
        Some(_) => {
            let (_, nt) = quadrature_sizes(lambda, m);
            let (t, wt) = fejer_half_nodes(nt);
            let wg: Vec<f64> = (0..nt / 2)
                .map(|l| {
                    // T_{2j}(cos theta) = cos(2 j theta)
                    let theta = (2 * l + 1) as f64 * PI / (2 * nt) as f64;
                    let g: f64 = c
                        .iter()
                        .enumerate()
                        .map(|(j, &cj)| cj * (2.0 * j as f64 * theta).cos())
                        .sum();
                    wt[l] * g
                })
                .collect();
            (t, wg)
        }
        None => (Vec::new(), Vec::new()),
    };
    let (gv, dgv): (Vec<f64>, Vec<f64>) = xs
        .iter()
        .map(|&x| {
            let (v, d) = match transform {
                Some(tr) => kernel_sums(lambda, tr, &t, &wg, x),
                None => (0.0, 0.0),
            };
            (c1 - x * x - lambda / PI * v, -2.0 * x - lambda / PI * d)
        })
        .unzip();
    let g = ChebSeries::from_lobatto_values(0.0, 1.0, &gv);
    let dg = ChebSeries::from_lobatto_values(0.0, 1.0, &dgv);
    let (peak, c3) = peak_pressure(&dg, integral_g);
    Ok(Level {
        c1,
        c2: PI / (4.0 * integral_g),
        c3,
        peak,
        g,
        dg,
        integral_g,
    })
}

/// solves the normal contact problem for `materials` at $\lambda = a/H$ by the
/// Chebyshev-Galerkin method of the module doc, growing the number $m$ of even Chebyshev
/// polynomials by half ([`crate::fredholm::adaptive`], from the Nystrom solver's start) until
/// $C_1, C_2, C_3$ of $m$ agree with the next $m$ to `options.tolerance`; the solution at $m$
/// is returned with that change as its estimate. `nodes` of the result is $m$.
pub fn solve_normal_galerkin(
    pair: impl Into<PairCompliance>,
    a_over_h: f64,
    accuracy: &Accuracy,
) -> Result<NormalSolution> {
    solve_normal_galerkin_with(&TransformCache::new(), &pair.into(), a_over_h, accuracy)
}

/// [`solve_normal_galerkin`] with the transforms of `cache`.
pub(crate) fn solve_normal_galerkin_with(
    cache: &TransformCache,
    pair: &PairCompliance,
    a_over_h: f64,
    options: &Accuracy,
) -> Result<NormalSolution> {
    crate::trace::bump(|c| c.normal += 1);
    check_non_negative("a_over_h", a_over_h)?;
    let transform = normal_transform(cache, pair, a_over_h, options);
    let t = transform.as_deref();
    let rel = |a: f64, b: f64| (a - b).abs() / b.abs().max(f64::MIN_POSITIVE);
    let acc = refine(
        "normal-contact Galerkin solution",
        start_resolution(a_over_h, options.start_or(N_START)),
        options.max_or(N_MAX),
        options.tolerance,
        rounding_floor(a_over_h),
        |m| solve_level(a_over_h, t, m),
        |a: &mut Level, b: &mut Level| {
            Ok(rel(a.c1, b.c1).max(rel(a.c2, b.c2)).max(rel(a.c3, b.c3)))
        },
    )?;
    let l = acc.level;
    Ok(NormalSolution {
        pair: pair.clone(),
        a_over_h,
        c1: l.c1,
        c2: l.c2,
        c3: l.c3,
        peak_location: l.peak,
        error_estimate: acc.estimate,
        nodes: acc.n,
        g: l.g,
        dg: l.dg,
        integral_g: l.integral_g,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::materials::CoatedHalfSpace;

    /// $\sum_k e_k T_k(x)$ on $[-1, 1]$ (Clenshaw).
    fn cheb_eval(e: &[f64], x: f64) -> f64 {
        crate::numerics::clenshaw(e, x)
    }

    #[test]
    fn fejer_rule_integrates_polynomials_and_analytic_functions() {
        let (t, w) = fejer_half_nodes(20);
        // even monomials: int_{-1}^1 t^{2k} = 2/(2k+1), exact for degree < 20
        for k in 0..10i32 {
            let q: f64 = t
                .iter()
                .zip(&w)
                .map(|(&x, &v)| 2.0 * v * x.powi(2 * k))
                .sum();
            let exact = 2.0 / (2 * k + 1) as f64;
            assert!((q - exact).abs() < 1e-14, "t^{}: {q} vs {exact}", 2 * k);
        }
        let (t, w) = fejer_half_nodes(80);
        let q: f64 = t
            .iter()
            .zip(&w)
            .map(|(&x, &v)| 2.0 * v * (1.0 / (1.0 + x * x)))
            .sum();
        assert!((q - PI / 2.0).abs() < 1e-14, "{q}");
    }

    #[test]
    fn iterated_solution_matches_the_expansion_and_vanishes_at_the_edge() {
        // the Galerkin residual: the expansion and its Sloan iterate agree where both are
        // converged, and G(1) = 0
        for (m, lam, terms) in [
            (CoatedHalfSpace::rigid_substrate(0.3).unwrap(), 5.0, 60),
            (CoatedHalfSpace::new(10.0, 0.49, 0.3).unwrap(), 20.0, 120),
        ] {
            let t = normal_transform(
                &TransformCache::new(),
                &PairCompliance::identical(&m),
                lam,
                &Accuracy::default(),
            );
            let level = solve_level(lam, t.as_deref(), terms).unwrap();
            let sol = galerkin_coefficients(lam, t.as_deref(), terms).unwrap();
            let g1: f64 = (0..terms).map(|j| sol[(j, 0)]).sum();
            let g2: f64 = (0..terms).map(|j| sol[(j, 1)]).sum();
            let c1 = g2 / g1;
            let mut e = vec![0.0; 2 * terms - 1];
            for j in 0..terms {
                e[2 * j] = c1 * sol[(j, 0)] - sol[(j, 1)];
            }
            let scale = level.g.eval(0.0).abs();
            let worst = (0..=200)
                .map(|k| {
                    let x = k as f64 / 200.0;
                    (level.g.eval(x) - cheb_eval(&e, x)).abs()
                })
                .fold(0.0f64, f64::max);
            assert!(worst < 1e-12 * scale, "a/H {lam}: |G - G~| {worst:.1e}");
            assert!(level.g.eval(1.0).abs() < 1e-12 * scale);
        }
    }

    #[test]
    fn clenshaw_matches_the_trigonometric_form() {
        let e = [0.3, -1.2, 0.7, 0.25, -0.4];
        for &x in &[-0.9, -0.3, 0.1, 0.77] {
            let th: f64 = f64::acos(x);
            let v: f64 = e
                .iter()
                .enumerate()
                .map(|(k, c)| c * (k as f64 * th).cos())
                .sum();
            assert!((cheb_eval(&e, x) - v).abs() < 1e-14);
        }
    }
}
