//! the cosine transform of a layered-body kernel, computed once per case and reused by every
//! matrix entry:
//! $$ F(x) = \int_0^\infty K(\beta)\cos(\beta x)\,d\beta, \qquad 0 \le x \le x_{\max}, $$
//! with $F'(x)$, $F_1(x) = \int_0^x F$ and $F_2(x) = \int_0^x F_1$.
//!
//! every kernel of the contact integral equations is a combination of these at
//! $\lambda(\sigma \pm \tau)$ (products of cosines are sums of cosines; the $\sin x / x$ parts
//! become antiderivatives).
//!
//! # method
//! $K$ decays like $\beta^2 e^{-2\beta}$, so $F$ is analytic in the strip $|\Im x| < 2$.
//! The integral is truncated at $\beta_{\max}$, where $|K|(1+\beta)$ has fallen below
//! $10^{-18}$ of its scale, and computed by a composite 16-point Gauss-Legendre rule (panels
//! graded towards $\beta = 0$, then of width $\le \min(1, 12/x_{\max})$ so that no panel holds
//! more than two periods of $\cos\beta x$). On unit panels of $[0, x_{\max}]$, $F$ is kept as
//! its degree-20 Chebyshev series, whose coefficients come straight from the Jacobi-Anger
//! expansion of each $\cos\beta x$ ([`jacobi_anger`]: Bessel values once per node, one
//! `sin_cos` per node and panel, no sampling), and which are differentiated and integrated
//! exactly. The slow twin is [`direct`]: adaptive double-exponential quadrature
//! at one point.

mod cache;
mod chebyshev;
pub mod far;
pub mod jacobi_anger;
pub mod legendre;

pub use chebyshev::{ChebSeries, PiecewiseCheb};

use crate::quadrature::Rule;

/// degree of the Chebyshev series on each unit panel of $x$.
const DEGREE: usize = 20;
/// Gauss points per $\beta$ panel.
const GAUSS_PER_PANEL: usize = 16;

/// the $\beta$ quadrature of a transform: Gauss points per panel and the largest phase
/// $\beta x_{\max}$ one panel may span. The default is (16, 12); [`BetaRule::refined`] is the
/// second rule the convergence tests compare against.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BetaRule {
    /// Gauss-Legendre points per panel.
    pub gauss_points: usize,
    /// largest phase range of $\cos\beta x$ over one panel (radians).
    pub panel_phase: f64,
}

impl Default for BetaRule {
    fn default() -> Self {
        BetaRule {
            gauss_points: GAUSS_PER_PANEL,
            panel_phase: 12.0,
        }
    }
}

impl BetaRule {
    /// a different, finer rule (24 points, half the panel width).
    pub fn refined() -> Self {
        BetaRule {
            gauss_points: 24,
            panel_phase: 6.0,
        }
    }
}

/// the truncation point $\beta_{\max}$ of the $\beta$ integrals of `kernel`: the first integer
/// $B \ge 4$ with $|K(\beta)|(1 + \beta) \le 10^{-18}\,\max(1, \max|K|)$ at $B$, $B + 1/2$ and
/// $B + 1$ (capped at 400, where $e^{-2\beta}$ underflows).
pub fn truncation_point(kernel: &dyn Fn(f64) -> f64) -> f64 {
    let mut scale = 1.0f64;
    let mut b = 0.0;
    while b < 4.0 {
        scale = scale.max(kernel(b).abs());
        b += 0.25;
    }
    let mut b = 4.0;
    while b < 400.0 {
        let small = [b, b + 0.5, b + 1.0]
            .iter()
            .all(|&x| kernel(x).abs() * (1.0 + x) <= 1e-18 * scale);
        if small {
            return b;
        }
        scale = scale.max(kernel(b).abs());
        b += 1.0;
    }
    400.0
}

/// the composite rule for $\int_0^{\beta_{\max}} K(\beta)\cos(\beta x)\,d\beta$,
/// $x \le x_{\max}$: panels no wider than $\min(1, 12/x_{\max})$ (two periods of the cosine),
/// split further wherever the 16-point rule for $K$ alone disagrees with its two halves by more
/// than $10^{-17}$ of $\int|K|$ (this resolves the sharp features of very stiff layers near
/// $\beta = 0$).
pub fn beta_rule(kernel: &dyn Fn(f64) -> f64, beta_max: f64, x_max: f64) -> Rule {
    beta_rule_with(kernel, beta_max, x_max, BetaRule::default())
}

/// [`beta_rule`] with an explicit [`BetaRule`].
pub fn beta_rule_with(
    kernel: &dyn Fn(f64) -> f64,
    beta_max: f64,
    x_max: f64,
    spec: BetaRule,
) -> Rule {
    beta_rule_values(kernel, beta_max, x_max, spec).0
}

/// one Gauss panel of the adaptive $\beta$ rule with its kernel values.
struct Panel {
    a: f64,
    b: f64,
    values: Vec<f64>,
    depth: usize,
}

/// [`beta_rule_with`] and the kernel at its nodes: each kernel value is computed once (the
/// halves that test a panel become its children when it is split).
pub(crate) fn beta_rule_values(
    kernel: &dyn Fn(f64) -> f64,
    beta_max: f64,
    x_max: f64,
    spec: BetaRule,
) -> (Rule, Vec<f64>) {
    let (gx, gw) = crate::quadrature::gauss_legendre(spec.gauss_points);
    let eval = |a: f64, b: f64| -> Vec<f64> {
        let (c, h) = (0.5 * (a + b), 0.5 * (b - a));
        gx.iter().map(|&x| kernel(c + h * x)).collect()
    };
    let integral = |a: f64, b: f64, v: &[f64]| -> f64 {
        0.5 * (b - a) * gw.iter().zip(v).map(|(&w, &k)| w * k).sum::<f64>()
    };
    let h = (spec.panel_phase / x_max.max(1e-300)).min(1.0);
    let n = (beta_max / h).ceil().max(1.0) as usize;
    let h = beta_max / n as f64;
    let mut coarse = vec![0.0, h / 64.0, h / 16.0, h / 4.0];
    for i in 1..=n {
        coarse.push(h * i as f64);
    }
    let mut stack: Vec<Panel> = coarse
        .windows(2)
        .rev()
        .map(|p| Panel {
            a: p[0],
            b: p[1],
            values: eval(p[0], p[1]),
            depth: 0,
        })
        .collect();
    let scale: f64 = stack
        .iter()
        .map(|p| {
            let abs: Vec<f64> = p.values.iter().map(|v| v.abs()).collect();
            integral(p.a, p.b, &abs)
        })
        .sum::<f64>()
        .max(f64::MIN_POSITIVE);
    let mut rule = Rule::default();
    let mut values = Vec::new();
    while let Some(p) = stack.pop() {
        let m = 0.5 * (p.a + p.b);
        let (left, right) = (eval(p.a, m), eval(m, p.b));
        let whole = integral(p.a, p.b, &p.values);
        let halves = integral(p.a, m, &left) + integral(m, p.b, &right);
        if (whole - halves).abs() <= 1e-17 * scale || p.depth >= 40 {
            let (c, hw) = (0.5 * (p.a + p.b), 0.5 * (p.b - p.a));
            for ((&x, &w), &v) in gx.iter().zip(&gw).zip(&p.values) {
                rule.nodes.push(c + hw * x);
                rule.weights.push(hw * w);
                values.push(v);
            }
        } else {
            let depth = p.depth + 1;
            stack.push(Panel {
                a: m,
                b: p.b,
                values: right,
                depth,
            });
            stack.push(Panel {
                a: p.a,
                b: m,
                values: left,
                depth,
            });
        }
    }
    (rule, values)
}

/// $F$, $F'$, $F_1$, $F_2$ of one kernel on $[0, x_{\max}]$, extended to negative $x$ by parity
/// ($F$, $F_2$ even; $F'$, $F_1$ odd).
#[derive(Debug, Clone)]
pub struct CosineTransform {
    value: PiecewiseCheb,
    derivative: PiecewiseCheb,
    first: PiecewiseCheb,
    second: PiecewiseCheb,
    beta_max: f64,
    samples: usize,
}

impl CosineTransform {
    /// tabulates the transform of `kernel` for $|x| \le x_{\max}$ (`x_max > 0`).
    pub fn new(kernel: impl Fn(f64) -> f64, x_max: f64) -> Self {
        Self::with_rule(kernel, x_max, BetaRule::default())
    }

    /// as [`Self::new`] with an explicit $\beta$ rule.
    pub fn with_rule(kernel: impl Fn(f64) -> f64, x_max: f64, spec: BetaRule) -> Self {
        let x_max = x_max.max(1e-6);
        let beta_max = truncation_point(&kernel);
        let (rule, values) = beta_rule_values(&kernel, beta_max, x_max, spec);
        let weighted: Vec<f64> = rule
            .weights
            .iter()
            .zip(&values)
            .map(|(w, k)| w * k)
            .collect();
        let panels = (x_max.ceil() as usize).max(1);
        let width = x_max * (1.0 + 1e-12) / panels as f64;
        let series: Vec<ChebSeries> =
            jacobi_anger::panel_coefficients(&rule.nodes, &weighted, 0.5 * width, panels, DEGREE)
                .into_iter()
                .enumerate()
                .map(|(i, c)| ChebSeries::from_coeffs(width * i as f64, width * (i + 1) as f64, c))
                .collect();
        let samples = panels * (DEGREE + 1);
        let value = PiecewiseCheb::new(width, series, vec![0.0; panels]);
        let derivative = value.derivative();
        let first = value.antiderivative();
        let second = first.antiderivative();
        CosineTransform {
            value,
            derivative,
            first,
            second,
            beta_max,
            samples,
        }
    }

    /// $F(x)$.
    pub fn value(&self, x: f64) -> f64 {
        self.value.eval(x.abs())
    }

    /// $(F(x), F(y))$ in one interleaved pass.
    pub fn value_pair(&self, x: f64, y: f64) -> (f64, f64) {
        self.value.eval_pair(x.abs(), y.abs())
    }

    /// $(F'(x), F'(y))$ in one interleaved pass.
    pub fn derivative_pair(&self, x: f64, y: f64) -> (f64, f64) {
        let (a, b) = self.derivative.eval_pair(x.abs(), y.abs());
        (x.signum() * a, y.signum() * b)
    }

    /// $(F_1(x), F_1(y))$ in one interleaved pass.
    pub fn first_integral_pair(&self, x: f64, y: f64) -> (f64, f64) {
        let (a, b) = self.first.eval_pair(x.abs(), y.abs());
        (x.signum() * a, y.signum() * b)
    }

    /// $(F_2(x), F_2(y))$ in one interleaved pass.
    pub fn second_integral_pair(&self, x: f64, y: f64) -> (f64, f64) {
        self.second.eval_pair(x.abs(), y.abs())
    }

    /// $F'(x)$.
    pub fn derivative(&self, x: f64) -> f64 {
        x.signum() * self.derivative.eval(x.abs())
    }

    /// $F_1(x) = \int_0^x F$.
    pub fn first_integral(&self, x: f64) -> f64 {
        x.signum() * self.first.eval(x.abs())
    }

    /// $F_2(x) = \int_0^x F_1$.
    pub fn second_integral(&self, x: f64) -> f64 {
        self.second.eval(x.abs())
    }

    /// the covered range $x_{\max}$.
    pub fn x_max(&self) -> f64 {
        self.value.x_max()
    }

    /// the truncation point of the $\beta$ integral.
    pub fn beta_max(&self) -> f64 {
        self.beta_max
    }

    /// number of Chebyshev coefficients tabulated (panels times 21), a measure of the table size.
    pub fn samples(&self) -> usize {
        self.samples
    }

    /// largest trailing Chebyshev coefficient: an estimate of the interpolation error.
    pub fn tail(&self) -> f64 {
        self.value.tail()
    }
}

/// the slow twin: $F(x)$ by adaptive Clenshaw-Curtis quadrature (crate `quadrature`) on short
/// intervals of $[0, \beta_{\max}]$, at absolute tolerance `tol` per interval. Returns the value
/// and the summed error estimate. Use `tol = 1e-16`: the crate's estimate is not a bound
/// (at `tol = 1e-15` it was seen to report 7e-15 for a true error of 3e-13).
pub fn direct(kernel: impl Fn(f64) -> f64, x: f64, tol: f64) -> (f64, f64) {
    let beta_max = truncation_point(&kernel);
    let pieces = (beta_max * x.abs().max(1.0) / 2.0).ceil() as usize;
    let h = beta_max / pieces as f64;
    let mut edges = vec![0.0, h / 1000.0, h / 100.0, h / 10.0];
    edges.extend((1..=pieces).map(|i| h * i as f64));
    let mut sum = 0.0;
    let mut err = 0.0;
    // the quadrature crate silently replaces non-finite values by 0: count them instead
    let bad = std::cell::Cell::new(0usize);
    for p in edges.windows(2) {
        let r = quadrature::clenshaw_curtis::integrate(
            |b| {
                let v = kernel(b) * (b * x).cos();
                if !v.is_finite() {
                    bad.set(bad.get() + 1);
                }
                v
            },
            p[0],
            p[1],
            tol,
        );
        sum += r.integral;
        err += r.error_estimate;
    }
    if bad.get() > 0 {
        return (f64::NAN, f64::INFINITY);
    }
    (sum, err)
}

pub use cache::{Response, TransformCache};
