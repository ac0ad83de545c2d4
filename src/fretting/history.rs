//! any tangential load history at constant normal load, by the rules that the superposition
//! gives (Mindlin & Deresiewicz 1953; Masing's rules):
//! * from rest the virgin curve $s = \mathrm{sign}(q)\,s_l(|q|)$;
//! * a reversal at $(q_r, s_r)$ starts the branch $s = s_r + \mathrm{sign}(q - q_r)\,
//!   2s_l(|q - q_r|/2)$: the increment is the loading problem with twice the friction
//!   coefficient;
//! * a branch that reaches the reversal point its own parent branch started from closes that
//!   loop and the parent branch continues (memory): the first branch after leaving the virgin
//!   curve at $q_1$ rejoins it at $-q_1$.
//!
//! loads are $q = P_x/(fP_z)$, displacements the relative $s = 2\Delta\mu_1a/(fP_z)$;
//! $|q| < 1$ throughout (at $|q| = 1$ the contact slides as a whole).

use crate::error::{Error, Result};

use super::LoadingCurve;

/// a load history on a loading curve: the current state and the reversal points remembered.
#[derive(Debug, Clone)]
pub struct LoadHistory<'a> {
    curve: &'a LoadingCurve,
    load: f64,
    displacement: f64,
    /// $+1$ loading up, $-1$ down, $0$ at rest.
    direction: f64,
    /// the reversal points $(q_r, s_r)$ of the open branches, oldest first.
    reversals: Vec<(f64, f64)>,
}

impl<'a> LoadHistory<'a> {
    /// at rest: no load, no displacement.
    pub fn new(curve: &'a LoadingCurve) -> Self {
        LoadHistory {
            curve,
            load: 0.0,
            displacement: 0.0,
            direction: 0.0,
            reversals: Vec::new(),
        }
    }

    /// the current load $q$.
    pub fn load(&self) -> f64 {
        self.load
    }

    /// the current relative displacement $s$.
    pub fn displacement(&self) -> f64 {
        self.displacement
    }

    /// the reversal points remembered (oldest first).
    pub fn reversals(&self) -> &[(f64, f64)] {
        &self.reversals
    }

    /// the displacement on the current branch at load `q`.
    fn branch(&self, q: f64) -> f64 {
        match self.reversals.last() {
            None => q.signum() * self.curve.virgin(q.abs()),
            Some(&(qr, sr)) => {
                sr + (q - qr).signum() * 2.0 * self.curve.virgin(0.5 * (q - qr).abs())
            }
        }
    }

    /// where the current branch ends (its loop closes), if it does before gross sliding.
    fn limit(&self) -> Option<f64> {
        match self.reversals.len() {
            0 => None,
            1 => Some(-self.reversals[0].0),
            k => Some(self.reversals[k - 2].0),
        }
    }

    /// moves the load monotonically to `q` ($|q| < 1$) and returns the displacement there.
    pub fn go_to(&mut self, q: f64) -> Result<f64> {
        if !(q.is_finite() && q.abs() < 1.0) {
            return Err(Error::invalid(
                "load_ratio",
                q,
                "P_x/(f P_z) strictly between -1 and 1 (|P_x| = f P_z is gross sliding)",
            ));
        }
        if q == self.load {
            return Ok(self.displacement);
        }
        let dir = (q - self.load).signum();
        if self.direction != 0.0 && dir != self.direction {
            self.reversals.push((self.load, self.displacement));
        }
        self.direction = dir;
        while let Some(end) = self.limit() {
            if (q - end) * dir <= 0.0 {
                break;
            }
            // the loop closes at `end`: forget its two reversals (one from the virgin curve)
            let k = self.reversals.len();
            self.reversals.truncate(if k == 1 { 0 } else { k - 2 });
            self.load = end;
        }
        self.load = q;
        self.displacement = self.branch(q);
        Ok(self.displacement)
    }

    /// moves to `q` through `points` evenly spaced loads, returning every $(q, s)$ passed
    /// (the start excluded).
    pub fn trace(&mut self, q: f64, points: usize) -> Result<Vec<(f64, f64)>> {
        let start = self.load;
        let m = points.max(1);
        (1..=m)
            .map(|j| {
                let x = start + (q - start) * j as f64 / m as f64;
                self.go_to(x).map(|s| (x, s))
            })
            .collect()
    }
}

impl LoadingCurve {
    /// a load history from rest on this curve.
    pub fn history(&self) -> LoadHistory<'_> {
        LoadHistory::new(self)
    }
}
