//! the Nystrom solution of the normal-contact equation, adaptive in the number of nodes.

use std::f64::consts::PI;
use std::sync::Arc;

use faer::Mat;

use crate::error::{Error, Result};
use crate::extremum::maximize;
use crate::fredholm::nystrom::{half_range_rule, solve_system};
use crate::kernels::LayeredBody;
use crate::materials::{check_non_negative, Materials};
use crate::quadrature::gauss_legendre_on;
use crate::transform::{BetaRule, ChebSeries, CosineTransform};

/// accuracy controls of [`solve_normal`].
#[derive(Debug, Clone, Copy)]
pub struct NormalOptions {
    /// target relative accuracy of $C_1, C_2, C_3$.
    pub tolerance: f64,
    /// first number of (half-range) Nystrom nodes; doubled until converged.
    pub n_start: usize,
    /// largest number of nodes tried before giving up.
    pub n_max: usize,
    /// the $\beta$ quadrature of the kernel transform.
    pub beta_rule: BetaRule,
}

impl Default for NormalOptions {
    fn default() -> Self {
        NormalOptions {
            tolerance: 1e-10,
            n_start: 8,
            n_max: 2048,
            beta_rule: BetaRule::default(),
        }
    }
}

/// a converged normal-contact solution for one material pair and $\lambda = a/H$.
#[derive(Debug, Clone)]
pub struct NormalSolution {
    /// the materials.
    pub materials: Materials,
    /// $\lambda = a/H$.
    pub a_over_h: f64,
    /// $C_1 = \delta R / a^2$ (relative approach).
    pub c1: f64,
    /// $C_2$: $a/R = C_2\,[2(1-\nu_1)P_z/(\pi a^2 \mu_1)]$.
    pub c2: f64,
    /// $C_3$: peak pressure over $P_z/(\pi a^2)$.
    pub c3: f64,
    /// $r/a$ where the pressure peaks.
    pub peak_location: f64,
    /// largest relative change of $C_1, C_2, C_3$ between the last two resolutions.
    pub error_estimate: f64,
    /// half-range Nystrom nodes of the returned solution.
    pub nodes: usize,
    pub(crate) body: LayeredBody,
    /// $G(\sigma)$ on $[0, 1]$.
    pub(crate) g: ChebSeries,
    /// $G'(\sigma)$ on $[0, 1]$.
    pub(crate) dg: ChebSeries,
    /// $\int_0^1 G$.
    pub(crate) integral_g: f64,
}

impl NormalSolution {
    /// $G(\sigma)$, Copson's function in units of $\mu_1 a^2/(\pi(1-\nu_1)R)$.
    pub fn copson(&self, sigma: f64) -> f64 {
        self.g.eval(sigma)
    }

    /// $\int_0^1 G$; $P_z = 2\mu_1 a^3/((1-\nu_1)R) \int_0^1 G$.
    pub fn copson_integral(&self) -> f64 {
        self.integral_g
    }

    /// surface pressure over the mean pressure $P_z/(\pi a^2)$ at $\rho = r/a$ (0 outside).
    pub fn pressure(&self, rho: f64) -> f64 {
        pressure_from(&self.dg, self.integral_g, rho)
    }

    /// the layered body of the solution.
    pub fn body(&self) -> &LayeredBody {
        &self.body
    }
}

/// $\hat p(\rho) = -\frac{1}{2\int G}\int_0^{\sqrt{1-\rho^2}} G'(\tau)/\tau\,du$,
/// $\tau = \sqrt{\rho^2 + u^2}$ (the substitution removes the inverse square root).
fn pressure_from(dg: &ChebSeries, integral_g: f64, rho: f64) -> f64 {
    if !(0.0..1.0).contains(&rho.abs()) {
        return 0.0;
    }
    let rho = rho.abs();
    let n = dg.coeffs().len() + 16;
    let (u, w) = gauss_legendre_on(n, 0.0, (1.0 - rho * rho).sqrt());
    let s: f64 = u
        .iter()
        .zip(&w)
        .map(|(&u, &w)| {
            let t = (rho * rho + u * u).sqrt();
            w * dg.eval(t) / t
        })
        .sum();
    -s / (2.0 * integral_g)
}

/// one resolution: `n` half-range nodes.
pub(crate) struct Level {
    pub(crate) c1: f64,
    pub(crate) c2: f64,
    pub(crate) c3: f64,
    pub(crate) peak: f64,
    pub(crate) g: ChebSeries,
    pub(crate) dg: ChebSeries,
    pub(crate) integral_g: f64,
}

pub(crate) fn solve_level(
    lambda: f64,
    transform: Option<&CosineTransform>,
    n: usize,
) -> Result<Level> {
    let (s, w) = half_range_rule(n);
    let factor = lambda / PI;
    let kern = |x: f64, y: f64| -> f64 {
        match transform {
            Some(t) => {
                let (a, b) = t.value_pair(lambda * (x - y), lambda * (x + y));
                a + b
            }
            None => 0.0,
        }
    };
    let a = Mat::<f64>::from_fn(n, n, |i, j| {
        let d = if i == j { 1.0 } else { 0.0 };
        d + factor * w[j] * kern(s[i], s[j])
    });
    let rhs = Mat::<f64>::from_fn(n, 2, |i, c| if c == 0 { 1.0 } else { s[i] * s[i] });
    let sol = solve_system("normal-contact Nystrom system", &a, &rhs)?;
    let g1: Vec<f64> = (0..n).map(|i| sol[(i, 0)]).collect();
    let g2: Vec<f64> = (0..n).map(|i| sol[(i, 1)]).collect();
    // Nystrom interpolant: G_k(x) = f_k(x) - (lambda/pi) sum_j w_j k(x, tau_j) G_k(tau_j)
    let sum_at = |x: f64, u: &[f64]| -> f64 {
        factor * (0..n).map(|j| w[j] * kern(x, s[j]) * u[j]).sum::<f64>()
    };
    let dkern = |x: f64, y: f64| -> f64 {
        match transform {
            Some(t) => {
                let (a, b) = t.derivative_pair(lambda * (x - y), lambda * (x + y));
                lambda * (a + b)
            }
            None => 0.0,
        }
    };
    let c1 = (1.0 - sum_at(1.0, &g2)) / (1.0 - sum_at(1.0, &g1));
    // G = C1 G1 - G2 at the nodes; its interpolant and derivative need one kernel sum each
    let g: Vec<f64> = (0..n).map(|i| c1 * g1[i] - g2[i]).collect();
    let integral_g: f64 = (0..n).map(|i| w[i] * g[i]).sum();
    if !(c1.is_finite() && integral_g.is_finite() && integral_g > 0.0) {
        return Err(Error::not_converged(
            "normal-contact solution",
            format!("non-physical result: C1 = {c1}, integral of G = {integral_g}"),
        ));
    }
    let degree = (n + 16).max(24);
    let xs = ChebSeries::lobatto_points(0.0, 1.0, degree);
    let gv: Vec<f64> = xs.iter().map(|&x| c1 - x * x - sum_at(x, &g)).collect();
    let dgv: Vec<f64> = xs
        .iter()
        .map(|&x| -2.0 * x - factor * (0..n).map(|j| w[j] * dkern(x, s[j]) * g[j]).sum::<f64>())
        .collect();
    let g = ChebSeries::from_lobatto_values(0.0, 1.0, &gv);
    let dg = ChebSeries::from_lobatto_values(0.0, 1.0, &dgv);
    Ok(Level {
        c1,
        c2: PI / (4.0 * integral_g),
        c3: f64::NAN,
        peak: f64::NAN,
        g,
        dg,
        integral_g,
    })
}

/// the maximum of the pressure over $0 \le \rho < 1$.
pub(crate) fn peak_pressure(dg: &ChebSeries, integral_g: f64) -> (f64, f64) {
    let p = |r: f64| pressure_from(dg, integral_g, r);
    // the pressure is even in rho, so rho = 0 is stationary; when it beats the whole grid
    // and a point close by, it is the maximum
    let m = 33;
    let centre = p(0.0);
    let grid_max = (1..m)
        .map(|k| p(k as f64 / m as f64))
        .fold(f64::NEG_INFINITY, f64::max);
    if centre >= grid_max && centre >= p(1e-3) {
        return (0.0, centre);
    }
    maximize(p, 0.0, 1.0 - 1e-9, m)
}

/// the kernel transform of a case: $F$ of $K_N$ on $[0, 2\lambda]$; `None` when the kernel
/// vanishes (homogeneous pair) or $\lambda = 0$.
pub(crate) fn normal_transform(
    body: &LayeredBody,
    lambda: f64,
    rule: BetaRule,
) -> Option<Arc<CosineTransform>> {
    if lambda == 0.0 || body.materials().is_homogeneous() {
        None
    } else {
        let m = body.materials();
        let key = crate::transform::cache::key(0, m.mu_ratio, m.nu1, m.nu0, rule);
        let b = *body;
        Some(crate::transform::cache::get_or_build(
            key,
            2.0 * lambda,
            move |x| CosineTransform::with_rule(move |beta| b.normal(beta), x, rule),
        ))
    }
}

/// solves the normal contact problem for `materials` at $\lambda = a/H$ to the accuracy of
/// `options`, doubling the Nystrom resolution until two successive resolutions agree.
pub fn solve_normal(
    materials: &Materials,
    a_over_h: f64,
    options: &NormalOptions,
) -> Result<NormalSolution> {
    check_non_negative("a_over_h", a_over_h)?;
    crate::trace::bump(|c| c.normal += 1);
    let body = LayeredBody::new(materials);
    let transform = normal_transform(&body, a_over_h, options.beta_rule);
    let t = transform.as_deref();
    // about 8 lambda nodes on [-1, 1] (4 lambda half-range nodes) resolve a kernel analytic
    // in |Im sigma| < 2/lambda; start a little below that
    let mut n = options.n_start.max((3.0 * a_over_h).ceil() as usize).max(2);
    let mut coarse = solve_level(a_over_h, t, n)?;
    loop {
        let fine_n = 2 * n;
        if fine_n > options.n_max {
            return Err(Error::not_converged(
                "normal-contact solution",
                format!(
                    "no agreement to {:.0e} up to {} nodes (a/H = {a_over_h})",
                    options.tolerance, options.n_max
                ),
            ));
        }
        let mut fine = solve_level(a_over_h, t, fine_n)?;
        let rel = |a: f64, b: f64| (a - b).abs() / b.abs().max(f64::MIN_POSITIVE);
        let mut est = rel(coarse.c1, fine.c1).max(rel(coarse.c2, fine.c2));
        // the peak search (the costly part) only once C1 and C2 have converged: C3 of the
        // fine level against the coarse pressure at the same radius
        if est <= options.tolerance {
            let (peak, c3) = peak_pressure(&fine.dg, fine.integral_g);
            fine.peak = peak;
            fine.c3 = c3;
            let coarse_there = pressure_from(&coarse.dg, coarse.integral_g, peak);
            est = est.max(rel(coarse_there, c3));
        }
        if est <= options.tolerance {
            return Ok(NormalSolution {
                materials: *materials,
                a_over_h,
                c1: fine.c1,
                c2: fine.c2,
                c3: fine.c3,
                peak_location: fine.peak,
                error_estimate: est,
                nodes: fine_n,
                body,
                g: fine.g,
                dg: fine.dg,
                integral_g: fine.integral_g,
            });
        }
        coarse = fine;
        n = fine_n;
    }
}
