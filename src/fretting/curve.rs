//! the monotonic loading curve $s_l(q)$ of a pair at one $a/H$ in one approximation, from the
//! slip solver's answers at interior Chebyshev stick ratios.
//!
//! each slip solve at $\gamma = c/a$ gives $q = P_x/(fP_z)$ and $D = \Delta\mu_1a/P_x$; the
//! curve is held as two polynomials in $\gamma$ that carry its known end $\gamma = 1$ ($q = 0$,
//! $s = 0$) exactly:
//! $$ q = (1-\gamma)\,g(\gamma),\qquad d = \frac{\Delta\mu_1a}{fP_z} = qD = (1-\gamma)\,h(\gamma), $$
//! $g$ and $h$ interpolated at [`super::nodes`] ($n - 1$ solves; for homogeneous pairs
//! $g = 1 + \gamma + \gamma^2$ and $h = \tfrac{3(2-\nu)}{16}(1+\gamma)$, reproduced exactly). The
//! relative displacement is $s = 2d$; its slope at $q = 0$ is $2D_1$, $D_1 = h(1)/g(1)$, the
//! approximation's own no-slip value ($C_x\mu_1a/2$ in the stiff approximation; the soft one
//! replaces $u_y = 0$ by $\tau_{zy} = 0$ even in the stick circle and is softer there by
//! $10^{-4}$-$10^{-3}$, `docs/fretting.md`).
//!
//! # accuracy
//! $n = 8, 16, 32, \dots$ until the interpolant of $n$ nodes meets the $2n$-node values at the
//! new nodes to the problem's tolerance; the coarser one is used, and every output is also
//! evaluated on the finer one (the change is its interpolation error) and on two copies of the
//! coarser one whose node values are moved by their solves' error estimates in alternating
//! signs (the worst case of node errors between the nodes). Each node is solved two orders
//! tighter than the target, but not below twenty times its rounding floor
//! ([`crate::slip::rounding_floor`], which grows like $a/c$).
//!
//! # the premise checked
//! the superposition needs slip annuli that grow monotonically with the load: $q$ and $d$ must
//! fall monotonically as $\gamma$ grows (checked at 1001 points of both interpolants, to ten
//! times the curve's error estimate: near $\gamma = 0$, where $q = 1 - O(\gamma^3)$ is flat, a
//! loose target leaves wiggles of that size); a curve that does not is refused.

use crate::error::{Error, Result};
use crate::kernels::PairCompliance;
use crate::normal::Method;
use crate::quadrature::gauss_legendre;
use crate::slip::{rounding_floor, Approximation, SlipProblem};
use crate::transform::ChebSeries;
use crate::Solver;

use super::nodes::{interior_nodes, interpolant, lebesgue_bound};

/// one node's $g$, $h$ and the error estimate of its slip solve.
#[derive(Debug, Clone, Copy)]
struct Node {
    g: f64,
    h: f64,
    estimate: f64,
}

/// a level of the refinement: $n$, its nodes, its interpolant.
type Level = (usize, Vec<Node>, Shape);

/// the first and the largest node count $n$ ($n - 1$ solves).
const N_START: usize = 8;
const N_MAX: usize = 128;

/// one interpolated curve: $g$, $h$ and their derivatives.
#[derive(Debug, Clone)]
pub(crate) struct Shape {
    g: ChebSeries,
    dg: ChebSeries,
    h: ChebSeries,
    dh: ChebSeries,
    /// $D_1 = h(1)/g(1)$, one body's $\Delta\mu_1a/P_x$ at $q \to 0$.
    initial: f64,
}

/// a point of the curve, with $u = 1 - \gamma$ kept to full relative accuracy.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Point {
    /// $\gamma = c/a$.
    pub stick: f64,
    /// $1 - \gamma$.
    pub u: f64,
}

impl Shape {
    fn new(n: usize, g: &[f64], h: &[f64]) -> Self {
        let g = interpolant(n, g);
        let h = interpolant(n, h);
        let initial = h.eval(1.0) / g.eval(1.0);
        Shape {
            dg: g.derivative(),
            dh: h.derivative(),
            g,
            h,
            initial,
        }
    }

    /// $q$ at a point.
    pub fn load(&self, p: Point) -> f64 {
        p.u * self.g.eval(p.stick)
    }

    /// $dq/du = -dq/d\gamma$.
    fn load_rate(&self, p: Point) -> f64 {
        self.g.eval(p.stick) - p.u * self.dg.eval(p.stick)
    }

    /// $d = \Delta\mu_1a/(fP_z)$ of one body at a point.
    pub fn displacement(&self, p: Point) -> f64 {
        p.u * self.h.eval(p.stick)
    }

    /// $dd/du$.
    fn displacement_rate(&self, p: Point) -> f64 {
        self.h.eval(p.stick) - p.u * self.dh.eval(p.stick)
    }

    /// $r = d - D_1q$, the part of the displacement that slip adds.
    fn nonlinear(&self, p: Point) -> f64 {
        p.u * (self.h.eval(p.stick) - self.initial * self.g.eval(p.stick))
    }

    /// $D_1$.
    pub fn initial(&self) -> f64 {
        self.initial
    }

    /// the point where $q$ = `load` $\in [0, 1)$: Newton in $u$ from Cattaneo-Mindlin's
    /// $u = 1 - (1-q)^{1/3}$, safeguarded by bisection; $\gamma = 0$ when `load` is at or above
    /// the curve's end $g(0)$ (gross sliding).
    pub fn point(&self, load: f64) -> Point {
        let at = |u: f64| Point { stick: 1.0 - u, u };
        if load <= 0.0 {
            return at(0.0);
        }
        if load >= self.g.eval(0.0) {
            return at(1.0);
        }
        let (mut lo, mut hi) = (0.0f64, 1.0f64);
        let mut u = (-(-load).ln_1p() / 3.0).exp_m1().abs().clamp(1e-300, 1.0);
        for _ in 0..100 {
            let p = at(u);
            let phi = self.load(p) - load;
            if phi == 0.0 {
                break;
            }
            if phi < 0.0 {
                lo = lo.max(u);
            } else {
                hi = hi.min(u);
            }
            let rate = self.load_rate(p);
            let mut next = u - phi / rate;
            if !(rate > 0.0 && next > lo && next < hi) {
                next = 0.5 * (lo + hi);
            }
            let step = (next - u).abs();
            u = next;
            if step <= 4.0 * f64::EPSILON * u || hi - lo <= 4.0 * f64::EPSILON * hi {
                break;
            }
        }
        at(u)
    }

    /// $\int_0^{q^*} r\,dq = \int_0^{u^*} r\,\frac{dq}{du}\,du$ by Gauss-Legendre (`rule` on
    /// $[-1, 1]$, exact for the polynomial integrand).
    fn nonlinear_work(&self, p: Point, rule: &(Vec<f64>, Vec<f64>)) -> f64 {
        let half = 0.5 * p.u;
        rule.0
            .iter()
            .zip(&rule.1)
            .map(|(&x, &w)| {
                let u = half * (1.0 + x);
                let q = Point { stick: 1.0 - u, u };
                w * self.nonlinear(q) * self.load_rate(q)
            })
            .sum::<f64>()
            * half
    }

    /// the energy per cycle between $\pm q^*$ through the loading curve,
    /// $W = 8q^*r(q^*) - 16\int_0^{q^*}r\,dq$ (the linear part of $d$ cancels exactly).
    pub fn energy(&self, p: Point, rule: &(Vec<f64>, Vec<f64>)) -> f64 {
        8.0 * self.load(p) * self.nonlinear(p) - 16.0 * self.nonlinear_work(p, rule)
    }

    /// $ds/dq$ at a point (relative displacement).
    pub fn compliance(&self, p: Point) -> f64 {
        2.0 * self.displacement_rate(p) / self.load_rate(p)
    }
}

/// the no-slip tangential solution the curve is compared with.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NoSlip {
    /// $C_x\mu_1a = 2\Delta\mu_1a/P_x$ (Table 3).
    pub compliance: f64,
    /// its relative error estimate.
    pub error_estimate: f64,
}

/// the loading curve of one pair at one $a/H$ in one approximation (module docs).
#[derive(Debug, Clone)]
pub struct LoadingCurve {
    approximation: Approximation,
    a_over_h: f64,
    pub(crate) coarse: Shape,
    pub(crate) fine: Shape,
    pub(crate) perturbed: [Shape; 2],
    no_slip: NoSlip,
    nodes: usize,
    solves: usize,
    node_error: f64,
    interpolation_error: f64,
    pub(crate) rule: (Vec<f64>, Vec<f64>),
}

impl LoadingCurve {
    /// the curve of `pair` at $a/H$ with `solver`'s accuracy and transforms (its slip problem
    /// and its no-slip tangential solution by Nystrom).
    pub fn new(
        solver: &Solver,
        pair: impl Into<PairCompliance>,
        a_over_h: f64,
        approximation: Approximation,
    ) -> Result<Self> {
        let pair = pair.into();
        let problem = solver.slip(pair.clone(), a_over_h)?;
        let t = solver.tangential(pair, a_over_h, Method::Nystrom)?;
        Self::from_problem(
            &problem,
            approximation,
            NoSlip {
                compliance: t.compliance,
                error_estimate: t.error_estimate,
            },
        )
    }

    /// the curve from a prepared slip problem and the pair's no-slip solution.
    pub fn from_problem(
        problem: &SlipProblem,
        approximation: Approximation,
        no_slip: NoSlip,
    ) -> Result<Self> {
        if !(no_slip.compliance.is_finite() && no_slip.compliance > 0.0) {
            return Err(Error::invalid(
                "no_slip.compliance",
                no_slip.compliance,
                "a finite number > 0 (C_x mu1 a)",
            ));
        }
        let lam = problem.a_over_h();
        let tol = problem.accuracy().tolerance;
        let node_tol = |gamma: f64| {
            (1e-2 * tol)
                .max(1e-12)
                .max(20.0 * rounding_floor(lam, gamma))
        };
        // node values (g, h, estimate) at each level
        let mut solves = 0;
        let mut n = N_START;
        let mut previous: Option<Level> = None;
        loop {
            let nodes = interior_nodes(n);
            let mut next = Vec::with_capacity(n - 1);
            for (k, &gamma) in nodes.iter().enumerate() {
                // node k + 1 of n is node (k + 1)/2 of n/2 when k + 1 is even
                if let (Some((_, old, _)), true) = (&previous, (k + 1) % 2 == 0) {
                    next.push(old[k / 2]);
                    continue;
                }
                let s = problem.solve_to(gamma, approximation, node_tol(gamma))?;
                solves += 1;
                let u = 1.0 - gamma;
                let q = s.px_over_f_pz;
                next.push(Node {
                    g: q / u,
                    h: q * s.delta_mu1_a_over_px / u,
                    estimate: s.error_estimate,
                });
            }
            let values = next;
            let (g, h): (Vec<f64>, Vec<f64>) = values.iter().map(|v| (v.g, v.h)).unzip();
            let shape = Shape::new(n, &g, &h);
            if let Some((m, old, coarse)) = previous.take() {
                // the coarser interpolant at the new nodes
                let change = nodes
                    .iter()
                    .zip(&values)
                    .enumerate()
                    .filter(|(k, _)| (k + 1) % 2 == 1)
                    .map(|(_, (&gamma, v))| {
                        let dg = (coarse.g.eval(gamma) - v.g).abs() / v.g.abs();
                        let dh = (coarse.h.eval(gamma) - v.h).abs() / v.h.abs();
                        dg.max(dh)
                    })
                    .fold(0.0, f64::max);
                if !change.is_finite() {
                    return Err(Error::not_converged(
                        "fretting loading curve",
                        "a non-finite slip solution",
                    ));
                }
                if change <= tol {
                    let node_error = old.iter().map(|v| v.estimate).fold(0.0, f64::max);
                    let perturb = |sign: f64| {
                        let (g, h): (Vec<f64>, Vec<f64>) = old
                            .iter()
                            .enumerate()
                            .map(|(k, v)| {
                                let s = if k % 2 == 0 { sign } else { -sign };
                                (v.g * (1.0 + s * v.estimate), v.h * (1.0 - s * v.estimate))
                            })
                            .unzip();
                        Shape::new(m, &g, &h)
                    };
                    let curve = LoadingCurve {
                        approximation,
                        a_over_h: lam,
                        perturbed: [perturb(1.0), perturb(-1.0)],
                        coarse,
                        fine: shape,
                        no_slip,
                        nodes: m - 1,
                        solves,
                        node_error,
                        interpolation_error: change,
                        rule: gauss_legendre(n + 4),
                    };
                    curve.check_monotonic()?;
                    return Ok(curve);
                }
                if 2 * n > N_MAX {
                    return Err(Error::not_converged(
                        "fretting loading curve",
                        format!(
                            "the interpolant in c/a of {} stick ratios still changes by {change:.1e} \
                             (target {tol:.0e}) at {} stick ratios",
                            m - 1,
                            n - 1
                        ),
                    ));
                }
            }
            previous = Some((n, values.clone(), shape));
            n *= 2;
        }
    }

    /// refuses a curve along which the load or the displacement does not grow monotonically as
    /// the stick circle shrinks (the premise of the superposition).
    fn check_monotonic(&self) -> Result<()> {
        let m = 1000;
        for shape in [&self.coarse, &self.fine] {
            let mut last = (f64::INFINITY, f64::INFINITY);
            for i in 0..=m {
                let u = i as f64 / m as f64;
                let p = Point { stick: 1.0 - u, u };
                let (q, d) = (shape.load(p), shape.displacement(p));
                // a fall within the curve's own accuracy is no evidence
                let slack = 1e-13 + 10.0 * self.error_estimate() * q.max(d);
                if i > 0 && (q < last.0 - slack || d < last.1 - slack) {
                    return Err(Error::not_converged(
                        "fretting loading curve",
                        format!(
                            "P_x/(f P_z) or the displacement falls as c/a decreases through {:.4} \
                             ({} approximation): the slip annulus does not grow monotonically \
                             with the load, and the Mindlin-Deresiewicz superposition does not apply",
                            1.0 - u,
                            self.approximation.name()
                        ),
                    ));
                }
                last = (q, d);
            }
        }
        Ok(())
    }

    /// the approximation.
    pub fn approximation(&self) -> Approximation {
        self.approximation
    }

    /// $a/H$.
    pub fn a_over_h(&self) -> f64 {
        self.a_over_h
    }

    /// stick ratios of the interpolant used (its slip solves), and all slip solves run.
    pub fn nodes(&self) -> (usize, usize) {
        (self.nodes, self.solves)
    }

    /// the largest error estimate of the slip solves behind the interpolant.
    pub fn node_error(&self) -> f64 {
        self.node_error
    }

    /// the measured interpolation error (relative, at the finer nodes).
    pub fn interpolation_error(&self) -> f64 {
        self.interpolation_error
    }

    /// the no-slip solution.
    pub fn no_slip(&self) -> NoSlip {
        self.no_slip
    }

    /// $q = P_x/(fP_z)$ at the stick ratio $\gamma \in [0, 1]$.
    pub fn load_ratio(&self, stick_ratio: f64) -> Result<f64> {
        let g = check_unit("stick_ratio", stick_ratio)?;
        Ok(self.coarse.load(Point {
            stick: g,
            u: 1.0 - g,
        }))
    }

    /// the stick ratio $c/a$ under monotonic loading to $q = P_x/(fP_z) \in [0, 1]$.
    pub fn stick_ratio(&self, load_ratio: f64) -> Result<f64> {
        Ok(self
            .coarse
            .point(check_unit("load_ratio", load_ratio)?)
            .stick)
    }

    /// the relative displacement $s_l = 2\Delta\mu_1a/(fP_z)$ under monotonic loading to
    /// $q \in [-1, 1]$ (odd in $q$).
    pub fn relative_displacement(&self, load_ratio: f64) -> Result<f64> {
        let q = check_unit("load_ratio", load_ratio.abs())?;
        Ok(load_ratio.signum() * self.virgin(q))
    }

    /// $s_l(q)$ for $q \in [0, 1]$ on the coarse shape (no checks).
    pub(crate) fn virgin(&self, q: f64) -> f64 {
        2.0 * self.coarse.displacement(self.coarse.point(q))
    }

    /// $dP_x/d(2\Delta)$ at $P_x = 0$ of this approximation's curve, over $\mu_1a$: $1/(2D_1)$.
    pub fn initial_stiffness(&self) -> f64 {
        0.5 / self.coarse.initial()
    }

    /// the no-slip stiffness $dP_x/d(2\Delta) = 1/(C_x\mu_1a)$, over $\mu_1a$: the tangent at
    /// every reversal, where the whole contact sticks again.
    pub fn no_slip_stiffness(&self) -> f64 {
        1.0 / self.no_slip.compliance
    }

    /// the relative displacement at the onset of gross sliding ($c/a \to 0$).
    pub fn gross_sliding_displacement(&self) -> f64 {
        2.0 * self.coarse.h.eval(0.0)
    }

    /// the energy per cycle in the limit $q^* \to 1$ (gross sliding):
    /// $8d(1) - 16\int_0^1 d\,dq$ at the curve's end $c/a = 0$.
    pub fn gross_sliding_energy(&self) -> f64 {
        self.coarse.energy(Point { stick: 0.0, u: 1.0 }, &self.rule)
    }

    /// the relative error estimate of the curve's values: the interpolation error plus the
    /// node errors amplified by the interpolation's Lebesgue constant.
    pub fn error_estimate(&self) -> f64 {
        self.interpolation_error + lebesgue_bound(self.nodes + 1) * self.node_error
    }
}

/// `v` in $[0, 1]$, or the refusal naming `field`.
pub(crate) fn check_unit(field: &str, v: f64) -> Result<f64> {
    if v.is_finite() && (0.0..=1.0).contains(&v) {
        Ok(v)
    } else {
        Err(Error::invalid(field, v, "a number in [0, 1]"))
    }
}
