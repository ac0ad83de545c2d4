//! partial slip with the full vector Coulomb law, load-controlled by the tangential force.
//!
//! # the problem of one loading step
//! with $C$ the pair's tangential compliance on the grid, $g_i = fp_i$ the friction bound,
//! $q^0$ the traction before the step (zero from rest) and $Q$ the load over the cell area,
//! $$ \min_q \tfrac12 (q - q^0)\cdot C(q - q^0) \quad\text{subject to}\quad
//!    |q_i| \le g_i,\quad \textstyle\sum_i q_i = Q . $$
//! its KKT conditions, with $\Delta\delta$ the multiplier of the load and $\mu_i \ge 0$ those of
//! the discs, are $\Delta\delta - C(q - q^0)_i = \mu_i q_i$, $\mu_i(|q_i| - g_i) = 0$: the slip
//! increment $\Delta s = \Delta\delta - C(q - q^0)$ (of the second body relative to the first)
//! vanishes where $|q_i| < g_i$ (stick) and is parallel to $q_i$ where $|q_i| = g_i$ (slip),
//! i.e. the traction on the first body opposes its own slip: exactly Coulomb's law for the step
//! (`docs/surface.md`). From rest $q^0 = 0$ and the shift $\delta = \Delta\delta$.
//!
//! # the iteration
//! the semismooth Newton (primal-dual active-set) iteration of [`super::active_set`], each
//! step a preconditioned conjugate-gradient solve: about 4-11 steps and 30-110 operator
//! products whatever the grid (`benches/surface.rs`). It replaced accelerated projected
//! gradients (FISTA), which needed 250-5200 iterations on 255 x 255 cells. The returned
//! solution has passed the check that the natural residual (RMS over the contact) is below the
//! tolerance times $|\Delta\delta|$; [`KktReport`] gives the pointwise view of Coulomb's law.

use crate::error::Result;

use super::active_set::solve_slip_newton;
use super::grid::Grid;
use super::influence::TangentialOperator;
use super::normal::IterationControls;

/// a converged partial-slip step.
#[derive(Debug, Clone)]
pub struct SlipContact {
    /// traction on the first body, $x$ component per cell.
    pub traction_x: Vec<f64>,
    /// traction on the first body, $y$ component per cell.
    pub traction_y: Vec<f64>,
    /// the total shift $\delta$ (second body relative to the first, far field).
    pub shift: (f64, f64),
    /// the slip of this step, $\Delta s = \Delta\delta - C(q - q^0)$, $x$ per cell.
    pub slip_x: Vec<f64>,
    /// the slip of this step, $y$ per cell.
    pub slip_y: Vec<f64>,
    /// true for stick cells ($|q| < fp$) of the contact.
    pub stick: Vec<bool>,
    /// operator products used.
    pub iterations: usize,
    /// the relative natural residual reached.
    pub residual: f64,
}

/// the state a loading step starts from.
#[derive(Debug, Clone)]
pub struct TractionState {
    /// traction, $x$ per cell.
    pub traction_x: Vec<f64>,
    /// traction, $y$ per cell.
    pub traction_y: Vec<f64>,
    /// the shift $\delta$ reached.
    pub shift: (f64, f64),
}

impl TractionState {
    /// rest: no traction, no shift.
    pub fn rest(cells: usize) -> Self {
        TractionState {
            traction_x: vec![0.0; cells],
            traction_y: vec![0.0; cells],
            shift: (0.0, 0.0),
        }
    }
}

impl SlipContact {
    /// the state after this step (for the next step of a load history).
    pub fn state(&self) -> TractionState {
        TractionState {
            traction_x: self.traction_x.clone(),
            traction_y: self.traction_y.clone(),
            shift: self.shift,
        }
    }
}

/// the pointwise KKT view of a step: Coulomb's law cell by cell, relative to $|\Delta\delta|$.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct KktReport {
    /// largest slip magnitude on stick cells.
    pub stick_slip: f64,
    /// largest slip component across the traction on slip cells.
    pub slip_across: f64,
    /// largest slip component against the traction on slip cells (should be $\le 0$ in
    /// magnitude: the traction must not push along the slip of the first body).
    pub slip_against: f64,
    /// largest excess of $|q|$ over $fp$, relative to $\max fp$.
    pub bound_excess: f64,
    /// stick cells, slip cells.
    pub cells: (usize, usize),
}

/// the KKT report of a step.
#[allow(clippy::needless_range_loop)]
pub fn kkt_report(s: &SlipContact, bound: &[f64], previous_shift: (f64, f64)) -> KktReport {
    let d = (s.shift.0 - previous_shift.0).hypot(s.shift.1 - previous_shift.1);
    let d = d.max(f64::MIN_POSITIVE);
    let gmax = bound
        .iter()
        .cloned()
        .fold(0.0, f64::max)
        .max(f64::MIN_POSITIVE);
    let mut r = KktReport {
        stick_slip: 0.0,
        slip_across: 0.0,
        slip_against: 0.0,
        bound_excess: 0.0,
        cells: (0, 0),
    };
    for i in 0..bound.len() {
        if bound[i] <= 0.0 {
            continue;
        }
        let (qx, qy) = (s.traction_x[i], s.traction_y[i]);
        let (sx, sy) = (s.slip_x[i], s.slip_y[i]);
        let m = qx.hypot(qy);
        r.bound_excess = r.bound_excess.max((m - bound[i]) / gmax);
        if s.stick[i] {
            r.cells.0 += 1;
            r.stick_slip = r.stick_slip.max(sx.hypot(sy) / d);
        } else {
            r.cells.1 += 1;
            let (ux, uy) = (qx / m, qy / m);
            r.slip_across = r.slip_across.max((sx * uy - sy * ux).abs() / d);
            r.slip_against = r.slip_against.max(-(sx * ux + sy * uy) / d);
        }
    }
    r
}

/// solves one loading step from `previous` to the tangential force `load` with the friction
/// bound `bound` ($fp_i$ per cell; 0 outside the contact), from the full-stick traction of the
/// load change ([`super::active_set::solve_slip_newton`] without a warm start).
pub fn solve_slip_step(
    operator: &mut TangentialOperator,
    grid: &Grid,
    bound: &[f64],
    load: (f64, f64),
    previous: &TractionState,
    controls: &IterationControls,
) -> Result<SlipContact> {
    solve_slip_newton(operator, grid, bound, load, previous, None, controls).map(|(s, _)| s)
}
