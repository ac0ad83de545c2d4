//! the Nystrom solution of the normal-contact equation, adaptive in the number of nodes.

use std::f64::consts::PI;
use std::sync::Arc;

use faer::Mat;

use crate::accuracy::Accuracy;
use crate::error::{Error, Result};
use crate::extremum::maximize;
use crate::fredholm::adaptive::refine;
use crate::fredholm::nystrom::{half_range_rule, solve_system};
use crate::kernels::{LayeredBody, PairCompliance};
use crate::materials::check_non_negative;
use crate::quadrature::gauss_legendre_on;
use crate::transform::{ChebSeries, CosineTransform, Response, TransformCache};

/// the normal solvers' default first resolution (half-range nodes or Chebyshev terms; the
/// start also grows with $a/H$, see `start_resolution`).
pub(crate) const N_START: usize = 8;
/// the normal solvers' default resolution limit.
pub(crate) const N_MAX: usize = 2048;

/// a converged normal-contact solution for one pair and $\lambda = a/H$.
#[derive(Debug, Clone)]
pub struct NormalSolution {
    /// the pair's compliance.
    pub pair: PairCompliance,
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
    /// relative error of $C_1, C_2, C_3$: their largest change against the next finer
    /// resolution (the returned solution is the coarser one), at least the rounding floor.
    pub error_estimate: f64,
    /// half-range Nystrom nodes of the returned solution.
    pub nodes: usize,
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

    /// the layered body whose interface the stress routes compute
    /// ([`PairCompliance::interface_layer`]); a homogeneous pair's body when there is none.
    pub fn interface_layer(&self) -> LayeredBody {
        self.pair.interface_layer()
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

/// one resolution: `n` half-range nodes. $C_1$, $C_2$ and the node values come from the
/// solve; the interpolants of $G$, $G'$ and $C_3$ are completed on demand ([`Level::shape`],
/// [`Level::peak`]), since only the returned level and its check need them.
pub(crate) struct Level {
    pub(crate) c1: f64,
    pub(crate) c2: f64,
    pub(crate) c3: f64,
    pub(crate) peak: f64,
    pub(crate) integral_g: f64,
    lambda: f64,
    nodes: Vec<f64>,
    weights: Vec<f64>,
    /// $G$ at the nodes.
    values: Vec<f64>,
    shape: Option<(ChebSeries, ChebSeries)>,
}

impl Level {
    /// the interpolants $(G, G')$ on $[0, 1]$, from the Nystrom interpolation formula
    /// $G(x) = C_1 - x^2 - (\lambda/\pi)\sum_j w_j k(x, \tau_j) G(\tau_j)$ at
    /// $n + 16$ Chebyshev-Lobatto points.
    pub(crate) fn shape(
        &mut self,
        transform: Option<&CosineTransform>,
    ) -> &(ChebSeries, ChebSeries) {
        if self.shape.is_none() {
            let (lambda, n) = (self.lambda, self.nodes.len());
            let factor = lambda / PI;
            let degree = (n + 16).max(24);
            let xs = ChebSeries::lobatto_points(0.0, 1.0, degree);
            let mut gv = Vec::with_capacity(xs.len());
            let mut dgv = Vec::with_capacity(xs.len());
            for &x in &xs {
                let (mut sum, mut dsum) = (0.0, 0.0);
                if let Some(t) = transform {
                    for j in 0..n {
                        let (xm, xp) = (lambda * (x - self.nodes[j]), lambda * (x + self.nodes[j]));
                        let (a, b) = t.value_pair(xm, xp);
                        let (da, db) = t.derivative_pair(xm, xp);
                        let wg = self.weights[j] * self.values[j];
                        sum += wg * (a + b);
                        dsum += wg * (da + db);
                    }
                }
                gv.push(self.c1 - x * x - factor * sum);
                dgv.push(-2.0 * x - factor * lambda * dsum);
            }
            self.shape = Some((
                ChebSeries::from_lobatto_values(0.0, 1.0, &gv),
                ChebSeries::from_lobatto_values(0.0, 1.0, &dgv),
            ));
        }
        self.shape.as_ref().expect("built above")
    }

    /// $C_3$ and its radius (computed once).
    pub(crate) fn peak(&mut self, transform: Option<&CosineTransform>) -> (f64, f64) {
        if self.c3.is_nan() {
            let integral_g = self.integral_g;
            let (peak, c3) = peak_pressure(&self.shape(transform).1, integral_g);
            self.peak = peak;
            self.c3 = c3;
        }
        (self.peak, self.c3)
    }

    /// the pressure over the mean pressure at one $\rho$, without building the interpolants:
    /// $G'$ by the Nystrom formula at the Gauss points of the pressure integral of
    /// [`pressure_from`] (as many as it uses for the interpolant of this level).
    pub(crate) fn pressure(&self, transform: Option<&CosineTransform>, rho: f64) -> f64 {
        if !(0.0..1.0).contains(&rho.abs()) {
            return 0.0;
        }
        let (lambda, n) = (self.lambda, self.nodes.len());
        let rho = rho.abs();
        let q = (n + 16).max(24) + 17;
        let (u, w) = gauss_legendre_on(q, 0.0, (1.0 - rho * rho).sqrt());
        let mut sum = 0.0;
        for (&u, &wu) in u.iter().zip(&w) {
            let t = (rho * rho + u * u).sqrt();
            let mut dsum = 0.0;
            if let Some(tr) = transform {
                for j in 0..n {
                    let (da, db) = tr.derivative_pair(
                        lambda * (t - self.nodes[j]),
                        lambda * (t + self.nodes[j]),
                    );
                    dsum += self.weights[j] * self.values[j] * (da + db);
                }
            }
            let dg = -2.0 * t - lambda / PI * lambda * dsum;
            sum += wu * dg / t;
        }
        -sum / (2.0 * self.integral_g)
    }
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
    // Nystrom interpolant at sigma = 1: G_k(1) = f_k(1) - (lambda/pi) sum_j w_j k(1, tau_j) G_k(tau_j)
    let (mut k1, mut k2) = (0.0, 0.0);
    for j in 0..n {
        let kw = factor * w[j] * kern(1.0, s[j]);
        k1 += kw * g1[j];
        k2 += kw * g2[j];
    }
    let c1 = (1.0 - k2) / (1.0 - k1);
    // G = C1 G1 - G2 at the nodes
    let values: Vec<f64> = (0..n).map(|i| c1 * g1[i] - g2[i]).collect();
    let integral_g: f64 = (0..n).map(|i| w[i] * values[i]).sum();
    if !(c1.is_finite() && integral_g.is_finite() && integral_g > 0.0) {
        return Err(Error::not_converged(
            "normal-contact solution",
            format!("non-physical result: C1 = {c1}, integral of G = {integral_g}"),
        ));
    }
    Ok(Level {
        c1,
        c2: PI / (4.0 * integral_g),
        c3: f64::NAN,
        peak: f64::NAN,
        integral_g,
        lambda,
        nodes: s,
        weights: w,
        values,
        shape: None,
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

/// the kernel transform of a case: $F$ of the pair's $K$ on $[0, 2\lambda]$; `None` when the
/// kernel vanishes (no coated body) or $\lambda = 0$.
pub(crate) fn normal_transform(
    cache: &TransformCache,
    pair: &PairCompliance,
    lambda: f64,
    accuracy: &Accuracy,
) -> Option<Arc<CosineTransform>> {
    cache.transform(pair, Response::Normal, accuracy.beta_rule, 2.0 * lambda)
}

/// the rounding floor of the normal solvers, $100\,\varepsilon\,(1 + \lambda)$: where the
/// cost study's errors level off (1e-15..4e-15 at $a/H = 0.2$, up to 1.5e-13 at 5 and 4e-13 at
/// 20, `figures/accuracy_vs_time.csv`). Estimates are never below it.
pub fn rounding_floor(a_over_h: f64) -> f64 {
    100.0 * f64::EPSILON * (1.0 + a_over_h)
}

/// the first resolution of the adaptive normal solvers: the cost study needs about
/// $3.6\lambda$ half-range nodes for $10^{-8}$ at $a/H = 5$ and 20; start just below that.
pub(crate) fn start_resolution(a_over_h: f64, n_start: usize) -> usize {
    n_start.max((3.0 * a_over_h).ceil() as usize + 4)
}

/// the largest relative change of $C_1, C_2, C_3$ between two levels; the costly peak search
/// runs only once $C_1$ and $C_2$ agree (on the returned level, with the finer level's
/// pressure at the same radius).
pub(crate) fn level_change(
    a: &mut Level,
    b: &mut Level,
    transform: Option<&CosineTransform>,
    tolerance: f64,
) -> f64 {
    let rel = |x: f64, y: f64| (x - y).abs() / y.abs().max(f64::MIN_POSITIVE);
    let d = rel(a.c1, b.c1).max(rel(a.c2, b.c2));
    if d > tolerance {
        return d;
    }
    let (peak, c3) = a.peak(transform);
    d.max(rel(c3, b.pressure(transform, peak)))
}

/// solves the normal contact problem of `pair` (an identical pair from a
/// [`crate::materials::CoatedHalfSpace`], or any [`PairCompliance`]) at $\lambda = a/H$ to the
/// relative accuracy `accuracy.tolerance`: the Nystrom resolution grows by half
/// ([`crate::fredholm::adaptive`]) until $C_1, C_2, C_3$ agree with the next resolution, and
/// that (coarser) solution is returned with the measured change as its `error_estimate`.
/// Builds its kernel transform afresh: to reuse transforms across solves, use a
/// [`crate::Solver`].
pub fn solve_normal(
    pair: impl Into<PairCompliance>,
    a_over_h: f64,
    accuracy: &Accuracy,
) -> Result<NormalSolution> {
    solve_normal_with(&TransformCache::new(), &pair.into(), a_over_h, accuracy)
}

/// [`solve_normal`] with the transforms of `cache`.
pub(crate) fn solve_normal_with(
    cache: &TransformCache,
    pair: &PairCompliance,
    a_over_h: f64,
    options: &Accuracy,
) -> Result<NormalSolution> {
    check_non_negative("a_over_h", a_over_h)?;
    crate::trace::bump(|c| c.normal += 1);
    let transform = normal_transform(cache, pair, a_over_h, options);
    let t = transform.as_deref();
    let tol = options.tolerance;
    let mut acc = refine(
        "normal-contact solution",
        start_resolution(a_over_h, options.start_or(N_START)),
        options.max_or(N_MAX),
        tol,
        rounding_floor(a_over_h),
        |n| solve_level(a_over_h, t, n),
        |a, b| Ok(level_change(a, b, t, tol)),
    )?;
    let (peak, c3) = acc.level.peak(t);
    let (g, dg) = acc.level.shape(t).clone();
    Ok(NormalSolution {
        pair: pair.clone(),
        a_over_h,
        c1: acc.level.c1,
        c2: acc.level.c2,
        c3,
        peak_location: peak,
        error_estimate: acc.estimate,
        nodes: acc.n,
        g,
        dg,
        integral_g: acc.level.integral_g,
    })
}
