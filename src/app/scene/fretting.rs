//! fretting in a scene: `[load] tangential_amplitude` (N) with `friction` cycles the tangential
//! load between $\pm Q^*$ at the constant normal load; `solve --json` then reports
//! `energy_per_cycle` (J), `displacement_amplitude` (m, the relative $2\Delta^*$) and
//! `reversal_stiffness` (N/m), and `[output] fretting_loop = true` draws the loop (SVG + CSV)
//! with the Mindlin-Deresiewicz loop of the uncoated pair (each coated body replaced by its
//! substrate) under the same loads. Homogeneous pairs use the closed form; coated ones the
//! superposition of the slip solver's loading curve ([`crate::fretting`]).

use std::path::Path;

use super::pipeline::{uncoated_pair, SceneResult, Step};
use super::Scene;
use crate::error::{Error, Result};
use crate::fretting::LoadingCurve;
use crate::kernels::{ContactScales, PairCompliance};
use crate::limits::mindlin_deresiewicz as md;
use crate::plot::{write_csv, Chart, Curve, Scale};
use crate::{Accuracy, Solver};

/// the validated amplitude: finite, $> 0$, with a friction coefficient and below $fP_z$;
/// `fretting_loop` only with it.
pub(super) fn check(
    amplitude: Option<f64>,
    friction: Option<f64>,
    normal: f64,
    fretting_loop: bool,
) -> Result<Option<f64>> {
    let Some(q) = amplitude else {
        if fretting_loop {
            return Err(Error::invalid(
                "output.fretting_loop",
                true,
                "true only together with load.tangential_amplitude",
            ));
        }
        return Ok(None);
    };
    if !(q.is_finite() && q > 0.0) {
        return Err(Error::invalid(
            "load.tangential_amplitude",
            q,
            "a finite number > 0 (N)",
        ));
    }
    let f = friction.ok_or_else(|| {
        Error::invalid(
            "load.tangential_amplitude",
            q,
            "an amplitude together with load.friction (the cycles slip only with friction)",
        )
    })?;
    if q >= f * normal {
        return Err(Error::invalid(
            "load.tangential_amplitude",
            q,
            &format!(
                "an amplitude below friction x load.normal = {} N (at f P_z the contact slides as \
                 a whole and the cycle is no longer load-controlled)",
                f * normal
            ),
        ));
    }
    Ok(Some(q))
}

/// the plan's steps for the cycles (`kernel`: the method words of the pair's solves,
/// `uncoupled`: the dissimilar-pair note).
pub(super) fn plan(scene: &Scene, closed: bool, kernel: &str, uncoupled: &str) -> Vec<Step> {
    let Some(_) = scene.tangential_amplitude else {
        return vec![];
    };
    let method = if closed {
        format!("mindlin-deresiewicz (closed form){uncoupled}")
    } else {
        format!(
            "mindlin-deresiewicz superposition of the {} approximation's loading curve \
             (chebyshev in c/a), {kernel}{uncoupled}",
            scene.approximation.name()
        )
    };
    let mut steps = vec![Step {
        effect: "fretting: tangential load cycling between +-amplitude (hysteresis loop, energy \
                 per cycle, stiffness at reversal)"
            .to_string(),
        method,
    }];
    if scene.fretting_loop {
        steps.push(Step {
            effect: "fretting loop figure".to_string(),
            method: "svg + csv, with the uncoated pair's mindlin-deresiewicz loop".to_string(),
        });
    }
    steps
}

/// the loop $P_x(2\Delta)$ in SI units along unloading then reloading.
struct Loop {
    load: Vec<f64>,
    displacement: Vec<f64>,
}

impl Loop {
    /// from the unloading branch `down` at the symmetric `loads` ($q^*$ to $-q^*$, over
    /// $fP_z$), the reloading being $s_r(q) = -s_u(-q)$; `force`, `length` the units.
    fn from_unloading(loads: &[f64], down: &[f64], force: f64, length: f64) -> Self {
        Loop {
            load: loads
                .iter()
                .chain(loads.iter().rev())
                .map(|p| p * force)
                .collect(),
            displacement: down
                .iter()
                .map(|s| s * length)
                .chain(down.iter().map(|s| -s * length))
                .collect(),
        }
    }
}

/// the cycles of `scene` (nothing unless `tangential_amplitude` is given): fills the three
/// outputs of `r`, draws the loop when asked; returns the error estimate.
#[allow(clippy::too_many_arguments)]
pub(super) fn run(
    scene: &Scene,
    solver: &Solver,
    pair: &PairCompliance,
    scales: &ContactScales,
    contact_radius: f64,
    out_dir: &Path,
    stem: &str,
    r: &mut SceneResult,
) -> Result<f64> {
    let (Some(amplitude), Some(f)) = (scene.tangential_amplitude, scene.friction) else {
        return Ok(0.0);
    };
    let pz = scene.normal_load;
    let q = amplitude / (f * pz);
    let (mu, nu, a) = (scales.shear_modulus, scales.poisson_ratio, contact_radius);
    // loads over f P_z, displacements over f P_z/(mu a), energies over (f P_z)^2/(mu a)
    let (force, length) = (f * pz, f * pz / (mu * a));
    let points = 101;
    let loads: Vec<f64> = (0..points)
        .map(|j| q * (1.0 - 2.0 * j as f64 / (points - 1) as f64))
        .collect();
    let (energy, s_star, stiffness, estimate, shape) = if pair.is_homogeneous() {
        let branch: Vec<f64> = loads.iter().map(|&p| md::unloading(nu, q, p)).collect();
        (
            md::energy_per_cycle(nu, q),
            md::loading(nu, q),
            md::reversal_stiffness(nu),
            0.0,
            branch,
        )
    } else {
        let own;
        let s = if solver.accuracy.tolerance >= 1e-12 {
            solver
        } else {
            own = Solver::new(Accuracy::with_tolerance(1e-12));
            &own
        };
        let lam = r.a_over_h.unwrap_or(0.0);
        let curve = LoadingCurve::new(s, pair.clone(), lam, scene.approximation)?;
        let cycle = curve.cycle(q)?;
        let o = cycle.outputs()?;
        let branch = loads.iter().map(|&p| cycle.unloading(p)).collect();
        (
            o.energy_per_cycle,
            o.displacement_amplitude,
            o.reversal_stiffness,
            o.error_estimate,
            branch,
        )
    };
    r.energy_per_cycle = Some(energy * force * length);
    r.displacement_amplitude = Some(s_star * length);
    r.reversal_stiffness = Some(stiffness * mu * a);
    if !pair.is_identical() && scene.tangential_load.is_none() {
        r.warnings.push(
            "dissimilar bodies: the fretting cycle uses Goodman's uncoupled approximation (the \
             pressure does not change with the tangential load), within which the \
             Mindlin-Deresiewicz superposition holds; the normal-tangential coupling it \
             neglects would make the loop depend on the path"
                .to_string(),
        );
    }
    let finite = [energy, s_star, stiffness].iter().all(|v| v.is_finite());
    if !finite {
        return Err(Error::not_converged(
            "fretting cycle",
            "a non-finite result",
        ));
    }
    if scene.fretting_loop {
        // the loop: unloading (q* .. -q*), then reloading s_r(p) = -s_u(-p)
        let coated = Loop::from_unloading(&loads, &shape, force, length);
        let baseline = uncoated_loop(scene, amplitude, f, &loads)?;
        r.files
            .extend(write_loop(out_dir, stem, &coated, baseline.as_ref())?);
        if baseline.is_none() {
            r.warnings.push(
                "the fretting loop has no uncoated comparison: without its coatings the pair \
                 is rigid"
                    .to_string(),
            );
        }
    }
    Ok(estimate)
}

/// the Mindlin-Deresiewicz loop of the uncoated pair under the same loads (`None` when that
/// leaves two rigid bodies), at the unloading loads `loads` over $fP_z$.
fn uncoated_loop(scene: &Scene, amplitude: f64, f: f64, loads: &[f64]) -> Result<Option<Loop>> {
    let Some(pair) = uncoated_pair(scene) else {
        return Ok(None);
    };
    let (_, sc) = PairCompliance::of(&pair)?;
    let pz = scene.normal_load;
    let a = (3.0 * sc.normal_compliance * pz * sc.radius / 8.0).cbrt();
    let (force, length) = (f * pz, f * pz / (sc.shear_modulus * a));
    let q = amplitude / force;
    let down: Vec<f64> = loads
        .iter()
        .map(|&p| md::unloading(sc.poisson_ratio, q, p))
        .collect();
    Ok(Some(Loop::from_unloading(loads, &down, force, length)))
}

/// writes `<stem>_fretting_loop.svg` ($P_x$ in N against $2\Delta$ in m) and `.csv`.
fn write_loop(
    out_dir: &Path,
    stem: &str,
    coated: &Loop,
    baseline: Option<&Loop>,
) -> Result<[String; 2]> {
    let name = format!("{stem}_fretting_loop");
    let svg = out_dir.join(format!("{name}.svg"));
    let csv = out_dir.join(format!("{name}.csv"));
    let curve = |l: &Loop, label: &str, dashed: bool| Curve {
        label: label.to_string(),
        points: l
            .displacement
            .iter()
            .copied()
            .zip(l.load.iter().copied())
            .collect(),
        dashed,
    };
    let mut curves = vec![curve(coated, "this pair", false)];
    let mut header = vec!["tangential_load_n", "relative_displacement_m"];
    if let Some(b) = baseline {
        curves.push(curve(b, "uncoated pair (Mindlin-Deresiewicz)", true));
        header.push("uncoated_relative_displacement_m");
    }
    Chart {
        title: "fretting loop: tangential load against relative displacement",
        x_label: "2 Delta (m)",
        y_label: "P_x (N)",
        x_scale: Scale::Linear,
        y_scale: Scale::Linear,
        curves,
        markers: vec![],
    }
    .write_svg(&svg)?;
    let rows: Vec<Vec<f64>> = (0..coated.load.len())
        .map(|i| {
            let mut row = vec![coated.load[i], coated.displacement[i]];
            if let Some(b) = baseline {
                row.push(b.displacement[i]);
            }
            row
        })
        .collect();
    write_csv(&csv, &header, &rows)?;
    Ok([svg.display().to_string(), csv.display().to_string()])
}

/// the report's lines for the cycles.
pub(super) fn report(scene: &Scene, r: &SceneResult) -> String {
    match (
        scene.tangential_amplitude,
        r.energy_per_cycle,
        r.displacement_amplitude,
        r.reversal_stiffness,
    ) {
        (Some(amp), Some(w), Some(s), Some(k)) => format!(
            "fretting cycles          +-{} (load ratio {:.4})\n\
             energy per cycle         {}\n\
             displacement amplitude   {}   (2 Delta at the peaks)\n\
             stiffness at reversal    {}   (no slip)\n",
            super::si(amp, "N"),
            amp / (scene.friction.unwrap_or(1.0) * scene.normal_load),
            super::si(w, "J"),
            super::si(s, "m"),
            super::si(k, "N/m"),
        ),
        _ => String::new(),
    }
}
