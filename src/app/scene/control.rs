//! load and depth control: the contact radius of a pair under a given normal load, or at a
//! given approach (an indentation depth), through the pair's coefficients.
//!
//! with $s_N = \sum_i (1-\nu_i)/\mu_i$, $R$ the effective radius and $H$ the thinnest coating,
//! the coefficients of [`crate::normal`] give
//! $$ P_z = \frac{\pi a^3}{C_2(a/H)\,s_N R}, \qquad \delta = C_1(a/H)\,\frac{a^2}{R}, $$
//! both increasing with $a$. In $x = \ln a$ the equations $3x - \ln(C_2 s_N P_z R/\pi) = 0$ and
//! $2x + \ln C_1 - \ln(\delta R) = 0$ have slopes between about 2 and 4 ($C_1$, $C_2$ vary
//! slowly with $a/H$), so a safeguarded secant iteration from the Hertz radius (or from the
//! previous points of a curve, [`extrapolate`]) meets them to $10^{-3}$ of the normal solves'
//! target in two to four normal solves per point. Without coating the
//! closed forms of Hertz apply: $a^3 = 3s_NP_zR/8$, $\delta = a^2/R$.

use std::f64::consts::PI;

use crate::error::{Error, Result};
use crate::kernels::{ContactScales, PairCompliance};
use crate::normal::Method;
use crate::solver::Solver;

/// one contact state of a pair (SI units).
#[derive(Debug, Clone)]
pub struct Contact {
    /// contact radius $a$ (m).
    pub contact_radius: f64,
    /// normal load $P_z$ (N).
    pub load: f64,
    /// relative approach $\delta$ of the two bodies (m): the indentation depth of a rigid
    /// indenter on a flat.
    pub approach: f64,
    /// peak pressure (Pa).
    pub peak_pressure: f64,
    /// $(C_1, C_2, C_3)$ at $a/H$.
    pub coefficients: [f64; 3],
    /// $a/H$, when a body is coated.
    pub a_over_h: Option<f64>,
    /// the solver that gave the coefficients, as the plan names it (`hertz (closed form)`,
    /// `dense: ...`, `fast: ...`, `chebyshev-galerkin`).
    pub route: String,
    /// relative error estimate of the outputs: the normal solve's, or the control's when
    /// larger.
    pub error_estimate: f64,
}

/// a pair ready for load or depth control; successive controls (a curve) start from the slope
/// the previous one measured.
pub struct Controlled<'a> {
    solver: &'a Solver,
    method: Method,
    pair: &'a PairCompliance,
    scales: &'a ContactScales,
    /// the slope $dg/dx$ of the last solve's equation, per target kind (load, depth).
    slopes: std::cell::Cell<[Option<f64>; 2]>,
}

/// the contact radius at `target` (a load or a depth) extrapolated from the last points of
/// a curve, `(target, contact radius)`: quadratic in $\ln a$ against $\ln$ target through the
/// last three (a good start makes the secant iteration end after two solves), the power law
/// `exponent` (Hertz's: 1/3 for loads, 1/2 for depths) from a single point.
pub fn extrapolate(previous: &[(f64, f64)], target: f64, exponent: f64) -> Option<f64> {
    let ln = |p: &(f64, f64)| (p.0.ln(), p.1.ln());
    let t = target.ln();
    match previous {
        [.., p0, p1, p2] => {
            let [(x0, y0), (x1, y1), (x2, y2)] = [ln(p0), ln(p1), ln(p2)];
            if x0 == x1 || x1 == x2 || x0 == x2 {
                return Some(p2.1 * (target / p2.0).powf(exponent));
            }
            let l0 = (t - x1) * (t - x2) / ((x0 - x1) * (x0 - x2));
            let l1 = (t - x0) * (t - x2) / ((x1 - x0) * (x1 - x2));
            let l2 = (t - x0) * (t - x1) / ((x2 - x0) * (x2 - x1));
            Some((l0 * y0 + l1 * y1 + l2 * y2).exp()).filter(|a| a.is_finite() && *a > 0.0)
        }
        [.., p1] => Some(p1.1 * (target / p1.0).powf(exponent)),
        [] => None,
    }
}

/// which quantity is controlled.
#[derive(Debug, Clone, Copy)]
enum Target {
    Load(f64),
    Depth(f64),
}

impl<'a> Controlled<'a> {
    /// the control of `pair` (with its `scales`) by `solver`, the normal problem by `method`.
    pub fn new(
        solver: &'a Solver,
        method: Method,
        pair: &'a PairCompliance,
        scales: &'a ContactScales,
    ) -> Self {
        Controlled {
            solver,
            method,
            pair,
            scales,
            slopes: std::cell::Cell::new([None, None]),
        }
    }

    fn state(&self, a: f64, p: &Point) -> Contact {
        let c = p.c;
        let (s_n, r) = (self.scales.normal_compliance, self.scales.radius);
        let load = PI * a.powi(3) / (c[1] * s_n * r);
        Contact {
            contact_radius: a,
            load,
            approach: c[0] * a * a / r,
            peak_pressure: c[2] * load / (PI * a * a),
            coefficients: c,
            a_over_h: self
                .scales
                .thickness
                .filter(|_| !self.pair.is_homogeneous())
                .map(|h| a / h),
            error_estimate: p.estimate,
            route: p.route.clone(),
        }
    }

    /// the contact under normal load `load` (N); `guess` a nearby contact radius (m).
    pub fn at_load(&self, load: f64, guess: Option<f64>) -> Result<Contact> {
        self.solve(Target::Load(load), guess)
    }

    /// the contact at approach `depth` (m); `guess` a nearby contact radius (m).
    pub fn at_depth(&self, depth: f64, guess: Option<f64>) -> Result<Contact> {
        self.solve(Target::Depth(depth), guess)
    }

    fn solve(&self, target: Target, guess: Option<f64>) -> Result<Contact> {
        let (s_n, r) = (self.scales.normal_compliance, self.scales.radius);
        // Hertz's radius for the target: the start, and the answer without coating
        let hertz = match target {
            Target::Load(p) => (3.0 * s_n * p * r / 8.0).cbrt(),
            Target::Depth(d) => (d * r).sqrt(),
        };
        let h = match self.scales.thickness {
            Some(h) if !self.pair.is_homogeneous() => h,
            _ => {
                let hertz_point = Point {
                    c: [1.0, 3.0 * PI / 8.0, 1.5],
                    estimate: 0.0,
                    route: "hertz (closed form)".into(),
                };
                return Ok(self.state(hertz, &hertz_point));
            }
        };
        let solve = |a: f64| self.point(a / h);
        // the equation in x = ln a, and its slope: the last control's, else the typical value
        let kind = matches!(target, Target::Depth(_)) as usize;
        let (rhs, typical) = match target {
            Target::Load(p) => ((s_n * p * r / PI).ln(), 3.0),
            Target::Depth(d) => ((d * r).ln(), 2.0),
        };
        let slope = self.slopes.get()[kind].unwrap_or(typical);
        let g = |s: &Point, x: f64| match target {
            Target::Load(_) => 3.0 * x - s.c[1].ln() - rhs,
            Target::Depth(_) => 2.0 * x + s.c[0].ln() - rhs,
        };
        let mut x0 = guess
            .filter(|a| a.is_finite() && *a > 0.0)
            .unwrap_or(hertz)
            .ln();
        let s0 = solve(x0.exp())?;
        let mut g0 = g(&s0, x0);
        let mut best = (g0.abs(), x0, s0);
        // a bracket [lo, hi] with g(lo) < 0 < g(hi) once found
        let mut lo: Option<(f64, f64)> = None;
        let mut hi: Option<(f64, f64)> = None;
        let mut x1 = x0 - g0 / slope;
        // the load relation is met far inside the normal solves' accuracy (1e-3 of their
        // target); closer is noise: the adaptive resolution makes C1, C2 jump by up to the
        // target where it changes
        let tol = self.solver.accuracy.tolerance;
        let enough = 1e-3 * tol;
        for _ in 0..60 {
            if best.0 <= enough {
                break;
            }
            let s1 = solve(x1.exp())?;
            let g1 = g(&s1, x1);
            if !g1.is_finite() {
                return Err(Error::not_converged(
                    "contact radius",
                    format!("a non-finite load relation at a/H = {:.3e}", x1.exp() / h),
                ));
            }
            for (x, gx) in [(x0, g0), (x1, g1)] {
                if gx < 0.0 && lo.is_none_or(|(l, _)| x > l) {
                    lo = Some((x, gx));
                }
                if gx > 0.0 && hi.is_none_or(|(u, _)| x < u) {
                    hi = Some((x, gx));
                }
            }
            if g1.abs() < best.0 {
                best = (g1.abs(), x1, s1);
            }
            if let (Some((l, _)), Some((u, _))) = (lo, hi) {
                if (u - l).abs() <= 1e-13 {
                    break;
                }
            }
            // the secant step, kept inside the bracket (bisection when it leaves it)
            let secant = if g1 != g0 && x1 != x0 {
                let measured = (g1 - g0) / (x1 - x0);
                if measured.is_finite() && measured > 0.5 && measured < 8.0 {
                    let mut sl = self.slopes.get();
                    sl[kind] = Some(measured);
                    self.slopes.set(sl);
                }
                x1 - g1 * (x1 - x0) / (g1 - g0)
            } else {
                x1 - g1 / slope
            };
            let next = match (lo, hi) {
                (Some((l, _)), Some((u, _))) if !(secant > l.min(u) && secant < l.max(u)) => {
                    0.5 * (l + u)
                }
                (Some(_), None) | (None, Some(_)) => {
                    // no bracket yet: step by the secant, at most a factor e in a
                    x1 + (secant - x1).clamp(-1.0, 1.0)
                }
                _ => secant,
            };
            (x0, g0) = (x1, g1);
            x1 = next;
        }
        let (err, x, s) = best;
        if err.is_nan() || err > tol {
            return Err(Error::not_converged(
                "contact radius",
                format!(
                    "the load relation is met to {err:.1e} only (the normal solves' target is \
                     {:.0e}); tighten [solver] tolerance",
                    self.solver.accuracy.tolerance
                ),
            ));
        }
        let mut state = self.state(x.exp(), &s);
        state.error_estimate = state.error_estimate.max(err);
        Ok(state)
    }

    /// the coefficients at $a/H$: by the automatic route (dense or fast Nystrom) for
    /// `Method::Nystrom`, by Chebyshev-Galerkin otherwise.
    fn point(&self, a_over_h: f64) -> Result<Point> {
        match self.method {
            Method::Nystrom => {
                let (c, plan) = self.solver.coefficients(self.pair, a_over_h)?;
                Ok(Point {
                    c: [c.c1, c.c2, c.c3],
                    estimate: c.error_estimate,
                    route: plan.name,
                })
            }
            Method::Galerkin => {
                let s = self.solver.normal(self.pair, a_over_h, Method::Galerkin)?;
                Ok(Point {
                    c: [s.c1, s.c2, s.c3],
                    estimate: s.error_estimate,
                    route: "chebyshev-galerkin".into(),
                })
            }
        }
    }
}

/// the coefficients at one $a/H$ and the solver that gave them.
#[derive(Debug, Clone)]
struct Point {
    c: [f64; 3],
    estimate: f64,
    route: String,
}
