//! the hysteresis loop by incremental load steps of the exact surface solver
//! ([`crate::surface`]): each step starts from the tractions the previous one left
//! ([`crate::surface::slip::TractionState`]) and solves the vector Coulomb problem of the step
//! (stick where the slip increment vanishes, $|q| = fp$ and the traction along the slip
//! increment elsewhere). Nothing of the superposition is used: the loop it traces checks it.
//!
//! the cycle: $m$ equal steps from rest to $q^*$, $m$ down to $-q^*$, $m$ back up (loads over
//! $fP_z$; the solve uses $f = 1$, the problem being homogeneous in $f$). Because the unloading
//! loads $q_j = q^*(1 - 2j/m)$ have $(q^* - q_j)/2 = q^*j/m$, the loading steps are exactly the
//! points the superposition of this grid's own loading curve needs
//! ([`SurfaceCycle::superposed_unloading`]): the comparison is free of the discretisation error
//! common to both.

use crate::error::{Error, Result};
use crate::surface::influence::{InfluenceCoefficients, TangentialOperator};
use crate::surface::normal::IterationControls;
use crate::surface::slip::{kkt_report, solve_slip_step, TractionState};
use crate::surface::sphere::{Request, SphereContact};
use crate::surface::FftPlanner;

/// a cycle traced by the surface solver; points are $(q, s)$ with
/// $s = \delta_x\mu_1a/(fP_z)$ the relative displacement ($a$ the radius given).
#[derive(Debug, Clone)]
pub struct SurfaceCycle {
    /// $q^*$.
    pub amplitude: f64,
    /// from rest (included) to $q^*$.
    pub loading: Vec<(f64, f64)>,
    /// from $q^*$ (included) to $-q^*$.
    pub unloading: Vec<(f64, f64)>,
    /// from $-q^*$ (included) to $q^*$.
    pub reloading: Vec<(f64, f64)>,
    /// $\sqrt{A_{\text{stick}}/\pi}/a$ at the first peak, from the count of stick cells.
    pub stick_ratio: f64,
    /// the largest slip on stick cells over the step's shift, over all steps (Coulomb's law
    /// cell by cell, [`crate::surface::slip::KktReport`]).
    pub worst_stick_slip: f64,
    /// iterations of all steps.
    pub iterations: usize,
}

impl SurfaceCycle {
    /// the unloading branch the superposition predicts from this cycle's own loading points,
    /// $s_l(q^*) - 2s_l(q^*j/m)$ at $q_j = q^*(1 - 2j/m)$.
    pub fn superposed_unloading(&self) -> Vec<(f64, f64)> {
        let top = self.loading.last().map_or(0.0, |p| p.1);
        self.unloading
            .iter()
            .zip(&self.loading)
            .map(|(u, l)| (u.0, top - 2.0 * l.1))
            .collect()
    }

    /// the loop's area $\int(s_u - s_r)\,dq$ by composite Simpson on the step loads
    /// (`None` for an odd number of steps).
    pub fn energy(&self) -> Option<f64> {
        let m = self.unloading.len() - 1;
        if m % 2 == 1 || m == 0 {
            return None;
        }
        let h = 2.0 * self.amplitude / m as f64;
        let diff = |j: usize| self.unloading[j].1 - self.reloading[m - j].1;
        let inner: f64 = (1..m)
            .map(|j| if j % 2 == 1 { 4.0 } else { 2.0 } * diff(j))
            .sum();
        Some(h / 3.0 * (diff(0) + diff(m) + inner))
    }
}

/// traces the cycle between $\pm q^*$ (`amplitude` in $(0, 1)$) in `steps` steps per branch
/// on a grid of `cells` per side on $[-L, L]^2$ (`half_width`), displacements normalised with
/// the contact radius `radius` and the pair's reference shear modulus.
#[allow(clippy::too_many_arguments)]
pub fn surface_cycle(
    contact: &SphereContact,
    cells: usize,
    half_width: f64,
    radius: f64,
    amplitude: f64,
    steps: usize,
    controls: &IterationControls,
    planner: &mut FftPlanner,
) -> Result<SurfaceCycle> {
    if !(amplitude.is_finite() && amplitude > 0.0 && amplitude < 1.0) {
        return Err(Error::invalid(
            "cycle_amplitude",
            amplitude,
            "Q*/(f P_z) strictly between 0 and 1",
        ));
    }
    if steps == 0 {
        return Err(Error::invalid("steps", steps, "at least 1 step per branch"));
    }
    let (_, fields) =
        contact.solve_level(cells, half_width, &Request::default(), controls, planner)?;
    let grid = fields.grid;
    let coefficients = InfluenceCoefficients::new(&contact.pair, &grid);
    let mut op = TangentialOperator::new(&coefficients, planner);
    let bound = fields.normal.pressure;
    let pz = contact.normal_load;
    let (mu, _) = contact.pair.reference_material();
    let scale = mu * radius / pz;
    let mut state = TractionState::rest(grid.len());
    let mut worst: f64 = 0.0;
    let mut iterations = 0;
    let mut stick_ratio = 0.0;
    let m = steps as f64;
    let mut run = |loads: &mut dyn Iterator<Item = f64>,
                   state: &mut TractionState,
                   out: &mut Vec<(f64, f64)>,
                   peak: bool|
     -> Result<()> {
        for q in loads {
            let before = state.shift;
            let s = solve_slip_step(&mut op, &grid, &bound, (q * pz, 0.0), state, controls)?;
            worst = worst.max(kkt_report(&s, &bound, before).stick_slip);
            iterations += s.iterations;
            out.push((q, s.shift.0 * scale));
            if peak {
                let sticking = s.stick.iter().filter(|&&v| v).count() as f64;
                stick_ratio = (sticking * grid.cell_area() / std::f64::consts::PI).sqrt() / radius;
            }
            *state = s.state();
        }
        Ok(())
    };
    let mut loading = vec![(0.0, 0.0)];
    run(
        &mut (1..=steps).map(|j| amplitude * j as f64 / m),
        &mut state,
        &mut loading,
        true,
    )?;
    let top = loading[steps];
    let mut unloading = vec![top];
    run(
        &mut (1..=steps).map(|j| amplitude * (1.0 - 2.0 * j as f64 / m)),
        &mut state,
        &mut unloading,
        false,
    )?;
    let mut reloading = vec![unloading[steps]];
    run(
        &mut (1..=steps).map(|j| amplitude * (-1.0 + 2.0 * j as f64 / m)),
        &mut state,
        &mut reloading,
        false,
    )?;
    Ok(SurfaceCycle {
        amplitude,
        loading,
        unloading,
        reloading,
        stick_ratio,
        worst_stick_slip: worst,
        iterations,
    })
}
