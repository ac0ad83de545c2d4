//! the steady cycle between $\pm q^*$: its hysteresis loop, the energy it dissipates (two
//! ways), the stiffnesses at reversal and the slip annulus at the peaks.
//!
//! with $s_l$ the loading curve ([`super::LoadingCurve`]) the branches are
//! $s_u(q) = s_l(q^*) - 2s_l(\tfrac{q^*-q}{2})$ from $q^*$ down to $-q^*$ and
//! $s_r(q) = -s_u(-q)$ back up; the loop closes after one cycle ($s_u(-q^*) = -s_l(q^*)$,
//! $s_r(q^*) = s_l(q^*)$) and repeats. The loop's area, in the relative displacement $s = 2d$
//! of one body's $d = \Delta\mu_1a/(fP_z)$, is
//! $$ W = \oint q\,ds = \int_{-q^*}^{q^*}(s_u - s_r)\,dq = 8q^*d(q^*) - 16\int_0^{q^*}d\,dq
//!      = 8q^*r(q^*) - 16\int_0^{q^*}r\,dq, $$
//! $r = d - D_1q$ the part slip adds (the linear part cancels), in units of
//! $f^2P_z^2/(\mu_1a)$: [`Cycle::energy_per_cycle`]. [`Cycle::energy_by_branches`] integrates
//! $s_u - s_r$ over the load by Gauss-Legendre instead, each point through its own inversion of
//! the curve.

use crate::error::{Error, Result};
use crate::quadrature::gauss_legendre_on;
use crate::slip::Approximation;

use super::curve::{LoadingCurve, Point, Shape};

/// one branch of a loop: its points $(q, s)$ in order.
pub type Branch = Vec<(f64, f64)>;

/// a cycle between $\pm q^*$ on a loading curve.
#[derive(Debug, Clone, Copy)]
pub struct Cycle<'a> {
    curve: &'a LoadingCurve,
    amplitude: f64,
    point: Point,
}

/// the numbers of a cycle, each in the units of [`crate::fretting`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CycleOutputs {
    /// the approximation of the loading curve.
    pub approximation: Approximation,
    /// $q^* = Q^*/(fP_z)$.
    pub amplitude: f64,
    /// $c^*/a$ at the peaks: the slip annulus $c^* < r < a$ opens and closes every half cycle.
    pub stick_ratio: f64,
    /// $s^* = 2\Delta^*\mu_1a/(fP_z)$, the relative displacement at the peaks.
    pub displacement_amplitude: f64,
    /// $W$ over $f^2P_z^2/(\mu_1a)$.
    pub energy_per_cycle: f64,
    /// $Q^*/(2\Delta^*)$ over $\mu_1a$.
    pub secant_stiffness: f64,
    /// $dP_x/d(2\Delta)$ at reversal over $\mu_1a$: the no-slip stiffness $1/(C_x\mu_1a)$ (the
    /// whole contact sticks at a reversal).
    pub reversal_stiffness: f64,
    /// the slope of this approximation's loop at reversal, $1/(2D_1)$: equal to
    /// `reversal_stiffness` in the stiff approximation, $10^{-4}$-$10^{-3}$ below it in the soft
    /// one (which is not exact under full stick).
    pub loop_tangent_stiffness: f64,
    /// the largest relative error estimate of the outputs above.
    pub error_estimate: f64,
}

impl LoadingCurve {
    /// the cycle between $\pm q^*$, `amplitude` $= q^* \in (0, 1)$.
    pub fn cycle(&self, amplitude: f64) -> Result<Cycle<'_>> {
        if !(amplitude.is_finite() && amplitude > 0.0 && amplitude < 1.0) {
            return Err(Error::invalid(
                "cycle_amplitude",
                amplitude,
                "Q*/(f P_z) strictly between 0 and 1 (1 is gross sliding)",
            ));
        }
        Ok(Cycle {
            curve: self,
            amplitude,
            point: self.coarse.point(amplitude),
        })
    }
}

/// the closed-form energy on one shape.
fn energy_on(shape: &Shape, amplitude: f64, rule: &(Vec<f64>, Vec<f64>)) -> f64 {
    shape.energy(shape.point(amplitude), rule)
}

/// $s^*$ on one shape.
fn amplitude_on(shape: &Shape, amplitude: f64) -> f64 {
    2.0 * shape.displacement(shape.point(amplitude))
}

impl Cycle<'_> {
    /// $q^*$.
    pub fn amplitude(&self) -> f64 {
        self.amplitude
    }

    /// $c^*/a$ at the peaks.
    pub fn stick_ratio(&self) -> f64 {
        self.point.stick
    }

    /// $s^* = s_l(q^*)$.
    pub fn displacement_amplitude(&self) -> f64 {
        2.0 * self.curve.coarse.displacement(self.point)
    }

    /// the unloading branch $s_u(q)$, $q \in [-q^*, q^*]$.
    pub fn unloading(&self, q: f64) -> f64 {
        let q = q.clamp(-self.amplitude, self.amplitude);
        self.displacement_amplitude() - 2.0 * self.curve.virgin(0.5 * (self.amplitude - q))
    }

    /// the reloading branch $s_r(q) = -s_u(-q)$.
    pub fn reloading(&self, q: f64) -> f64 {
        -self.unloading(-q)
    }

    /// the two branches at `points` loads each, evenly spaced: unloading from $q^*$ to $-q^*$,
    /// then reloading back; each point is $(q, s)$. The last point of each branch is the
    /// first of the other (the loop closes).
    pub fn branches(&self, points: usize) -> (Branch, Branch) {
        let m = points.max(2) - 1;
        let q = |j: usize| self.amplitude * (1.0 - 2.0 * j as f64 / m as f64);
        let down: Branch = (0..=m).map(|j| (q(j), self.unloading(q(j)))).collect();
        let up: Branch = (0..=m).map(|j| (-q(j), self.reloading(-q(j)))).collect();
        (down, up)
    }

    /// $W$ through the loading curve (module docs).
    pub fn energy_per_cycle(&self) -> f64 {
        energy_on(&self.curve.coarse, self.amplitude, &self.curve.rule)
    }

    /// $W = \int_{-q^*}^{q^*}(s_u - s_r)\,dq$ by Gauss-Legendre on the branches, every point
    /// inverting the curve anew: `points` nodes on each panel, the panels halving towards both
    /// ends down to the width $1 - q^*$ (the branches inherit the loading curve's
    /// $(1 - q)^{2/3}$ behaviour at gross sliding, at a distance $2(1 - q^*)$ beyond the ends).
    pub fn energy_by_branches(&self, points: usize) -> f64 {
        let n = points.max(2);
        let q = self.amplitude;
        // breaks at q (1 - 2^-k) until the gap to the end is below 1 - q
        let mut breaks = vec![0.0];
        let mut gap = 0.5 * q;
        while gap > 1.0 - q && breaks.len() < 60 {
            breaks.push(q - gap);
            gap *= 0.5;
        }
        breaks.push(q);
        let mut w = 0.0;
        for pair in breaks.windows(2) {
            for (lo, hi) in [(pair[0], pair[1]), (-pair[1], -pair[0])] {
                let (x, wt) = gauss_legendre_on(n, lo, hi);
                w += x
                    .iter()
                    .zip(&wt)
                    .map(|(&p, &wp)| wp * (self.unloading(p) - self.reloading(p)))
                    .sum::<f64>();
            }
        }
        w
    }

    /// $Q^*/(2\Delta^*)$ over $\mu_1a$.
    pub fn secant_stiffness(&self) -> f64 {
        self.amplitude / self.displacement_amplitude()
    }

    /// the slope $dq/ds$ of the unloading branch at `q` (over $\mu_1a$ in physical terms):
    /// $ds_u/dq = s_l'(\tfrac{q^*-q}{2})$.
    pub fn unloading_stiffness(&self, q: f64) -> f64 {
        let shape = &self.curve.coarse;
        let q = q.clamp(-self.amplitude, self.amplitude);
        1.0 / shape.compliance(shape.point(0.5 * (self.amplitude - q)))
    }

    /// every output with its error estimate: each is also evaluated on the finer interpolant
    /// and on the two interpolants with perturbed nodes ([`super::curve`]).
    pub fn outputs(&self) -> Result<CycleOutputs> {
        let c = self.curve;
        let q = self.amplitude;
        let estimate = |f: &dyn Fn(&Shape) -> f64| -> (f64, f64) {
            let v = f(&c.coarse);
            let fine = (f(&c.fine) - v).abs();
            let nodes = c
                .perturbed
                .iter()
                .map(|p| (f(p) - v).abs())
                .fold(0.0, f64::max);
            (v, (fine + nodes) / v.abs().max(f64::MIN_POSITIVE))
        };
        let (s, e_s) = estimate(&|sh| amplitude_on(sh, q));
        let (w, e_w) = estimate(&|sh| energy_on(sh, q, &c.rule));
        // rounding: W is a difference of terms of size 16 q* d*
        let e_w = e_w + 1e-15 * 8.0 * q * s / w.abs().max(f64::MIN_POSITIVE);
        let (tangent, e_t) = estimate(&|sh| 0.5 / sh.initial());
        let no_slip = c.no_slip();
        let out = CycleOutputs {
            approximation: c.approximation(),
            amplitude: q,
            stick_ratio: self.stick_ratio(),
            displacement_amplitude: s,
            energy_per_cycle: w,
            secant_stiffness: q / s,
            reversal_stiffness: 1.0 / no_slip.compliance,
            loop_tangent_stiffness: tangent,
            error_estimate: e_s.max(e_w).max(e_t).max(no_slip.error_estimate),
        };
        let finite = [
            s,
            w,
            out.secant_stiffness,
            out.reversal_stiffness,
            tangent,
            out.error_estimate,
        ]
        .iter()
        .all(|v| v.is_finite());
        if !finite || w <= 0.0 {
            return Err(Error::not_converged(
                "fretting cycle",
                format!(
                    "energy per cycle {w:.3e}, displacement amplitude {s:.3e} at Q*/(f P_z) = {q}: \
                     not finite and positive"
                ),
            ));
        }
        Ok(out)
    }
}
