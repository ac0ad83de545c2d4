//! the stress figures a scene asks for: surface and interface stresses, SVG + CSV.

use std::f64::consts::PI;
use std::path::Path;

use super::Scene;
use crate::error::Result;
use crate::normal::NormalSolution;
use crate::plot::{write_csv, Chart, Curve, Scale};
use crate::slip::SlipProblem;
use crate::tangential::TangentialSolution;

/// the stress figures of a scene: surface pressure and interface stresses, in Pa, against
/// r (m); under a tangential load the surface shear, without slip, or with partial slip (the
/// soft approximation's $\tau_{zx}$ at the stick ratio found, with the friction bound $fp$,
/// as in the paper's Fig. 7; `slip` holds the problem, $c/a$ and $f$).
pub(super) fn stress_files(
    scene: &Scene,
    s: &NormalSolution,
    a: f64,
    tangential: Option<&TangentialSolution>,
    slip: Option<&(SlipProblem, f64, f64)>,
    out_dir: &Path,
    stem: &str,
) -> Result<Vec<String>> {
    let pm = scene.normal_load / (PI * a * a);
    let mut files = Vec::new();
    let tangential = match (scene.tangential_load, tangential) {
        (Some(px), Some(t)) if px > 0.0 => Some((px, t)),
        _ => None,
    };
    if scene.surface_stresses {
        let rho: Vec<f64> = (0..=98).map(|k| k as f64 / 100.0).collect();
        let p: Vec<f64> = rho.iter().map(|&r| s.pressure(r) * pm).collect();
        let mut curves = vec![Curve {
            label: "pressure".to_string(),
            points: rho.iter().map(|r| r * a).zip(p.iter().copied()).collect(),
            dashed: false,
        }];
        let mut rows: Vec<Vec<f64>> = rho.iter().zip(&p).map(|(r, p)| vec![r * a, *p]).collect();
        let mut header = vec!["r_m", "pressure_pa"];
        if let Some((px, t)) = &tangential {
            let sh = t.surface_shear(&rho);
            let qm = px / (PI * a * a);
            if slip.is_none() {
                curves.push(Curve {
                    label: "shear without slip, symmetric part".to_string(),
                    points: sh.iter().map(|v| (v.rho * a, -v.symmetric * qm)).collect(),
                    dashed: true,
                });
            }
            for (row, v) in rows.iter_mut().zip(&sh) {
                row.push(v.symmetric * qm);
                row.push(v.asymmetric * qm);
            }
            header.push("shear_no_slip_symmetric_pa");
            header.push("shear_no_slip_asymmetric_pa");
        }
        if let Some((problem, stick_ratio, f)) = slip {
            // tau_zx over f P_z/(pi a^2); in the slip annulus it is f times the pressure
            let tau = problem.soft_shear_profile(*stick_ratio, &rho)?;
            let fm = f * pm;
            curves.push(Curve {
                label: format!(
                    "|tau_zx| with slip, soft approximation (c = {:.3e} m)",
                    stick_ratio * a
                ),
                points: rho
                    .iter()
                    .zip(&tau)
                    .map(|(r, v)| (r * a, v.abs() * fm))
                    .collect(),
                dashed: true,
            });
            curves.push(Curve {
                label: "friction bound f p".to_string(),
                points: rho.iter().zip(&p).map(|(r, p)| (r * a, f * p)).collect(),
                dashed: false,
            });
            for (row, v) in rows.iter_mut().zip(&tau) {
                row.push(v * fm);
            }
            header.push("shear_with_slip_tau_zx_pa");
        }
        files.extend(write_stress_figure(
            out_dir,
            &format!("{stem}_surface"),
            "surface stresses",
            curves,
            &header,
            &rows,
        )?);
    }
    if scene.interface_stresses && scene.is_coated() {
        let rho: Vec<f64> = (0..=150).map(|k| k as f64 / 50.0).collect();
        let st = s.interface_stresses(&rho);
        let mut curves = vec![
            Curve {
                label: "sigma_zz (normal load)".to_string(),
                points: st.iter().map(|v| (v.rho * a, v.normal * pm)).collect(),
                dashed: false,
            },
            Curve {
                label: "sigma_rz (normal load)".to_string(),
                points: st.iter().map(|v| (v.rho * a, v.shear * pm)).collect(),
                dashed: false,
            },
        ];
        let mut rows: Vec<Vec<f64>> = st
            .iter()
            .map(|v| vec![v.rho * a, v.normal * pm, v.shear * pm])
            .collect();
        let mut header = vec!["r_m", "sigma_zz_pa", "sigma_rz_pa"];
        if let Some((px, t)) = &tangential {
            let qm = px / (PI * a * a);
            let ts = t.interface_stresses(&rho);
            curves.push(Curve {
                label: "tau_zx symmetric (tangential load)".to_string(),
                points: ts.iter().map(|v| (v.rho * a, v.symmetric * qm)).collect(),
                dashed: true,
            });
            for (row, v) in rows.iter_mut().zip(&ts) {
                row.push(v.symmetric * qm);
                row.push(v.asymmetric * qm);
                row.push(v.normal * qm);
            }
            header.extend([
                "tau_symmetric_pa",
                "tau_asymmetric_pa",
                "sigma_zz_over_cos_pa",
            ]);
        }
        files.extend(write_stress_figure(
            out_dir,
            &format!("{stem}_interface"),
            "interface stresses (z = H)",
            curves,
            &header,
            &rows,
        )?);
    }
    Ok(files)
}

/// writes `<name>.svg` (stresses in Pa against r in m) and `<name>.csv`; returns both paths.
pub(super) fn write_stress_figure(
    out_dir: &Path,
    name: &str,
    title: &str,
    curves: Vec<Curve>,
    header: &[&str],
    rows: &[Vec<f64>],
) -> Result<[String; 2]> {
    let svg = out_dir.join(format!("{name}.svg"));
    let csv = out_dir.join(format!("{name}.csv"));
    Chart {
        title,
        x_label: "r (m)",
        y_label: "stress (Pa)",
        x_scale: Scale::Linear,
        y_scale: Scale::Linear,
        curves,
        markers: vec![],
    }
    .write_svg(&svg)?;
    write_csv(&csv, header, rows)?;
    Ok([svg.display().to_string(), csv.display().to_string()])
}
