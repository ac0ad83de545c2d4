//! indentation curves: the load-approach relation of a scene's pair over a list of loads,
//! beside the two Hertz bounds (every coated body all substrate, and all coating).

use std::path::Path;

use serde::Serialize;

use super::control::{extrapolate, Contact, Controlled};
use super::{Plan, Scene, Step};
use crate::accuracy::Accuracy;
use crate::error::{Error, Result};
use crate::kernels::PairCompliance;
use crate::materials::{Body, BodyMaterial, Pair, Substrate};
use crate::plot::{write_csv, Chart, Curve, Scale};
use crate::solver::Solver;

/// one point of an indentation curve (SI units; JSON keys are public).
#[derive(Debug, Clone, Serialize)]
pub struct IndentPoint {
    /// normal load $P_z$ (N).
    pub load: f64,
    /// relative approach of the bodies (m): the indentation depth of a rigid indenter on a
    /// flat.
    pub approach: f64,
    /// contact radius (m).
    pub contact_radius: f64,
    /// peak pressure (Pa).
    pub peak_pressure: f64,
    /// $a/H$ of the thinnest coating (`null` without coating).
    pub a_over_h: Option<f64>,
    /// relative error estimate.
    pub error_estimate: f64,
}

/// an indentation curve and its bounds.
#[derive(Debug, Clone, Serialize)]
pub struct Indentation {
    /// the points, in the order of the loads given.
    pub curve: Vec<IndentPoint>,
    /// the approach of Hertz's contact with every coating replaced by its substrate (m), per
    /// load; `null` when that leaves two rigid bodies (a coating on a rigid base).
    pub hertz_substrate: Option<Vec<f64>>,
    /// the approach of Hertz's contact with every coated body made of its coating (m).
    pub hertz_coating: Option<Vec<f64>>,
    /// what was simulated.
    pub plan: Plan,
    /// the largest relative error estimate.
    pub error_estimate: f64,
    /// files written.
    pub files: Vec<String>,
}

/// the pair with every coated body replaced by its substrate (`substrate = true`) or by
/// its coating material throughout; `None` when nothing deformable is left.
pub fn stripped(pair: &Pair, substrate: bool) -> Option<Pair> {
    let strip = |b: &Body| Body {
        shape: b.shape,
        material: match b.material.reduced() {
            BodyMaterial::Coated {
                coating,
                substrate: sub,
                ..
            } => match (substrate, sub) {
                (true, Substrate::Elastic(s)) => BodyMaterial::Homogeneous(s),
                (true, Substrate::Rigid) => BodyMaterial::Rigid,
                (false, _) => BodyMaterial::Homogeneous(coating),
            },
            m => m,
        },
    };
    Pair::new(strip(&pair.body1), strip(&pair.body2)).ok()
}

/// Hertz's approach (m) of a homogeneous pair under `load` (N): $\delta = a^2/R$,
/// $a^3 = 3s_NP_zR/8$.
fn hertz_approach(pair: &Pair, load: f64) -> Option<f64> {
    let (_, s) = PairCompliance::of(pair).ok()?;
    let a = (3.0 * s.normal_compliance * load * s.radius / 8.0).cbrt();
    Some(a * a / s.radius)
}

/// the list of loads: finite, positive, at most 10 000.
pub fn check_loads(loads: &[f64]) -> Result<()> {
    if loads.is_empty() || loads.len() > 10_000 {
        return Err(Error::invalid(
            "--loads",
            format!("{} loads", loads.len()),
            "1 to 10000 loads (N), comma-separated",
        ));
    }
    for &p in loads {
        if !(p.is_finite() && p > 0.0) {
            return Err(Error::invalid("--loads", p, "finite loads > 0 (N)"));
        }
    }
    Ok(())
}

/// the indentation curve of `scene`'s pair at `loads` (N); with `out` the figure and table
/// are written there as `<stem>_indentation.svg` and `.csv`.
pub fn indentation_curve(
    scene: &Scene,
    loads: &[f64],
    out: Option<(&Path, &str)>,
) -> Result<Indentation> {
    check_loads(loads)?;
    let (pair, scales) = PairCompliance::of(&scene.pair)?;
    let solver = Solver::new(Accuracy::with_tolerance(scene.tolerance));
    let control = Controlled::new(&solver, scene.method, &pair, &scales);
    // the largest load first (its transform serves every other), each from the contact radii
    // before it, extrapolated (control::extrapolate)
    let mut order: Vec<usize> = (0..loads.len()).collect();
    order.sort_by(|&i, &j| loads[j].total_cmp(&loads[i]));
    let mut points: Vec<Option<Contact>> = vec![None; loads.len()];
    let mut previous: Vec<(f64, f64)> = Vec::new();
    let progress = crate::app::progress::Progress::start("indentation curve");
    for (k, i) in order.into_iter().enumerate() {
        progress.stage(&format!(
            "indentation curve: load {} of {}",
            k + 1,
            loads.len()
        ));
        let guess = extrapolate(&previous, loads[i], 1.0 / 3.0);
        let c = control.at_load(loads[i], guess)?;
        previous.push((loads[i], c.contact_radius));
        points[i] = Some(c);
    }
    let curve: Vec<IndentPoint> = points
        .into_iter()
        .map(|c| {
            let c = c.expect("every load solved");
            IndentPoint {
                load: c.load,
                approach: c.approach,
                contact_radius: c.contact_radius,
                peak_pressure: c.peak_pressure,
                a_over_h: c.a_over_h,
                error_estimate: c.error_estimate,
            }
        })
        .collect();
    let bound = |substrate: bool| -> Option<Vec<f64>> {
        let p = stripped(&scene.pair, substrate)?;
        loads.iter().map(|&l| hertz_approach(&p, l)).collect()
    };
    let mut plan = scene.plan()?;
    plan.truncate(1);
    plan[0].effect = format!(
        "normal contact at {} loads (indentation curve)",
        loads.len()
    );
    plan.push(Step {
        effect: "hertz bounds (all substrate, all coating)".into(),
        method: "closed form".into(),
    });
    let mut result = Indentation {
        error_estimate: curve.iter().map(|p| p.error_estimate).fold(0.0, f64::max),
        hertz_substrate: bound(true),
        hertz_coating: bound(false),
        curve,
        plan,
        files: vec![],
    };
    if let Some((dir, stem)) = out {
        result.files = write_indentation(&result, dir, stem)?;
    }
    Ok(result)
}

fn write_indentation(r: &Indentation, dir: &Path, stem: &str) -> Result<Vec<String>> {
    let mut order: Vec<usize> = (0..r.curve.len()).collect();
    order.sort_by(|&i, &j| r.curve[i].load.total_cmp(&r.curve[j].load));
    let line = |label: &str, depth: &dyn Fn(usize) -> f64, dashed: bool| Curve {
        label: label.to_string(),
        points: order.iter().map(|&i| (depth(i), r.curve[i].load)).collect(),
        dashed,
    };
    let mut curves = vec![line("computed", &|i| r.curve[i].approach, false)];
    let mut header = vec![
        "load_n",
        "approach_m",
        "contact_radius_m",
        "peak_pressure_pa",
    ];
    if let Some(b) = &r.hertz_substrate {
        curves.push(line("Hertz, all substrate", &|i| b[i], true));
        header.push("hertz_substrate_approach_m");
    }
    if let Some(b) = &r.hertz_coating {
        curves.push(line("Hertz, all coating", &|i| b[i], true));
        header.push("hertz_coating_approach_m");
    }
    let rows: Vec<Vec<f64>> = order
        .iter()
        .map(|&i| {
            let p = &r.curve[i];
            let mut row = vec![p.load, p.approach, p.contact_radius, p.peak_pressure];
            row.extend(r.hertz_substrate.as_ref().map(|b| b[i]));
            row.extend(r.hertz_coating.as_ref().map(|b| b[i]));
            row
        })
        .collect();
    let svg = dir.join(format!("{stem}_indentation.svg"));
    let csv = dir.join(format!("{stem}_indentation.csv"));
    Chart {
        title: "indentation curve: load against approach",
        x_label: "approach (m)",
        y_label: "load (N)",
        x_scale: Scale::Linear,
        y_scale: Scale::Linear,
        curves,
        markers: vec![],
    }
    .write_svg(&svg)?;
    write_csv(&csv, &header, &rows)?;
    Ok(vec![svg.display().to_string(), csv.display().to_string()])
}
