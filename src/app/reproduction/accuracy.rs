//! the cost study: error against time for both discretisations.

use super::*;
use crate::error::Error;
use crate::Accuracy;

/// the cases of the cost study: (label, materials, a/H).
pub fn accuracy_cases() -> Vec<(String, CoatedHalfSpace, f64)> {
    let rigid = CoatedHalfSpace::rigid_substrate(0.3).expect("valid");
    let hard = CoatedHalfSpace::new(2.0, 0.3, 0.28).expect("valid");
    vec![
        ("rigid, a/H = 0.2".to_string(), rigid, 0.2),
        ("rigid, a/H = 5".to_string(), rigid, 5.0),
        ("rigid, a/H = 20".to_string(), rigid, 20.0),
        ("Gamma = 2, a/H = 5".to_string(), hard, 5.0),
        ("Gamma = 2, a/H = 20".to_string(), hard, 20.0),
    ]
}

/// one point of the cost study.
#[derive(Debug, Clone)]
pub struct CostPoint {
    /// the case.
    pub case: String,
    /// the method.
    pub method: Method,
    /// resolution (half-range nodes or Chebyshev terms).
    pub n: usize,
    /// largest relative error of $C_1, C_2, C_3$ against the reference.
    pub error: f64,
    /// median wall time of a cold solve (transform included), seconds.
    pub seconds: f64,
}

/// `reproduce_accuracy`: error against time for both methods over a sweep of resolutions,
/// cold solves (the transform cache is cleared before each), the reference a Nystrom solve at
/// tolerance 1e-12 with the refined beta rule. Writes `accuracy_vs_time.csv` and `.svg` and
/// prints the cheapest resolution reaching 1e-8 and 1e-12 for each case and method.
pub fn accuracy_study(out: &Path) -> Result<Vec<String>> {
    let (points, mut findings) = measure_costs()?;
    findings.extend(write_costs(&points, out)?);
    Ok(findings)
}

/// the sweep of [`accuracy_study`]: every point, and the cheapest resolutions per case.
pub fn measure_costs() -> Result<(Vec<CostPoint>, Vec<String>)> {
    let mut points = Vec::new();
    let mut findings = Vec::new();
    for (label, m, lam) in accuracy_cases() {
        let reference = solve_normal(
            m,
            lam,
            &Accuracy {
                tolerance: 1e-12,
                beta_rule: BetaRule::refined(),
                ..Accuracy::default()
            },
        )?;
        let r = [reference.c1, reference.c2, reference.c3];
        for method in [Method::Nystrom, Method::Galerkin] {
            let top = (12.0 * lam).ceil() as usize + 32;
            let mut n = 2usize;
            let mut best8: Option<(usize, f64)> = None;
            let mut best12: Option<(usize, f64)> = None;
            while n <= top {
                let mut times = Vec::new();
                let mut c = [f64::NAN; 3];
                for _ in 0..3 {
                    // a cold solve: the transform is built inside the timing
                    let cache = crate::transform::TransformCache::new();
                    let t = std::time::Instant::now();
                    match coefficients_at_resolution(&cache, m, lam, n, method, BetaRule::default())
                    {
                        Ok(v) => c = v,
                        Err(_) => c = [f64::NAN; 3],
                    }
                    times.push(t.elapsed().as_secs_f64());
                }
                times.sort_by(f64::total_cmp);
                let error =
                    (0..3)
                        .map(|k| (c[k] - r[k]).abs() / r[k].abs())
                        .fold(
                            0.0f64,
                            |a, b| if b.is_nan() { f64::INFINITY } else { a.max(b) },
                        );
                let seconds = times[1];
                if error <= 1e-8 && best8.is_none() {
                    best8 = Some((n, seconds));
                }
                if error <= 1e-12 && best12.is_none() {
                    best12 = Some((n, seconds));
                }
                points.push(CostPoint {
                    case: label.clone(),
                    method,
                    n,
                    error,
                    seconds,
                });
                n = if n < 8 { n + 2 } else { n * 3 / 2 };
            }
            let fmt = |b: Option<(usize, f64)>| {
                b.map_or("not reached".to_string(), |(n, s)| {
                    format!("n = {n} in {:.3} ms", s * 1e3)
                })
            };
            findings.push(format!(
                "{label}, {}: error <= 1e-8 at {}; <= 1e-12 at {}",
                method.name(),
                fmt(best8),
                fmt(best12)
            ));
        }
    }
    Ok((points, findings))
}

/// the committed measurement, `figures/accuracy_vs_time.csv` (written by
/// `reproduce_accuracy` on the machine the README describes).
pub fn committed_costs_path() -> std::path::PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("figures/accuracy_vs_time.csv")
}

/// reads a cost-study CSV back (the columns [`write_costs`] writes).
pub fn read_costs(path: &Path) -> Result<Vec<CostPoint>> {
    let bad = |why: String| Error::invalid("accuracy_vs_time.csv", path.display(), &why);
    let text = std::fs::read_to_string(path).map_err(|e| bad(format!("a readable file ({e})")))?;
    let cases = accuracy_cases();
    let mut points = Vec::new();
    for (k, line) in text.lines().enumerate().skip(1) {
        let v: Vec<f64> = line
            .split(',')
            .map(|x| x.trim().parse::<f64>())
            .collect::<std::result::Result<_, _>>()
            .map_err(|e| bad(format!("numbers on line {} ({e})", k + 1)))?;
        let ok = v.len() == 5 && (v[0] as usize) < cases.len() && (v[1] == 0.0 || v[1] == 1.0);
        if !ok {
            return Err(bad(format!(
                "5 columns with a known case on line {}",
                k + 1
            )));
        }
        points.push(CostPoint {
            case: cases[v[0] as usize].0.clone(),
            method: if v[1] == 0.0 {
                Method::Nystrom
            } else {
                Method::Galerkin
            },
            n: v[2] as usize,
            error: v[3],
            seconds: v[4],
        });
    }
    Ok(points)
}

/// `reproduce_all`'s cost figure: re-plotted from the committed measurement (timings are
/// measurements of a machine, not results to recompute on every run; `reproduce_accuracy`
/// re-measures). Checks that every case and method reached 1e-8 in the data.
pub fn accuracy_replot(out: &Path) -> Result<Vec<String>> {
    let path = committed_costs_path();
    let points = read_costs(&path)?;
    let mut findings = Vec::new();
    for (label, _, _) in accuracy_cases() {
        for method in [Method::Nystrom, Method::Galerkin] {
            let reached = points
                .iter()
                .filter(|p| p.case == label && p.method == method)
                .find(|p| p.error <= 1e-8);
            match reached {
                Some(p) => findings.push(format!(
                    "{label}, {}: 1e-8 at n = {} in {:.3} ms (measured)",
                    method.name(),
                    p.n,
                    p.seconds * 1e3
                )),
                None => {
                    return Err(Error::not_converged(
                        "cost study data",
                        format!(
                            "{label}, {}: no point reaches 1e-8 in {}",
                            method.name(),
                            path.display()
                        ),
                    ))
                }
            }
        }
    }
    findings.extend(write_costs(&points, out)?);
    Ok(findings)
}

/// writes `accuracy_vs_time.csv` and `.svg` from the points.
pub fn write_costs(points: &[CostPoint], out: &Path) -> Result<Vec<String>> {
    let mut findings = Vec::new();
    let rows: Vec<Vec<f64>> = points
        .iter()
        .map(|p| {
            let case = accuracy_cases()
                .iter()
                .position(|c| c.0 == p.case)
                .unwrap_or(0) as f64;
            let method = if p.method == Method::Nystrom {
                0.0
            } else {
                1.0
            };
            vec![case, method, p.n as f64, p.error, p.seconds]
        })
        .collect();
    write_csv(
        &out.join("accuracy_vs_time.csv"),
        &[
            "case_index",
            "method_0_nystrom_1_galerkin",
            "n",
            "max_rel_error",
            "seconds",
        ],
        &rows,
    )?;
    let mut curves = Vec::new();
    for (label, _, _) in accuracy_cases() {
        for method in [Method::Nystrom, Method::Galerkin] {
            curves.push(Curve {
                label: format!("{label}, {}", method.name()),
                points: points
                    .iter()
                    .filter(|p| p.case == label && p.method == method)
                    .map(|p| (p.seconds * 1e3, p.error.max(1e-16)))
                    .collect(),
                dashed: method == Method::Galerkin,
            });
        }
    }
    Chart {
        title: "what accuracy costs: normal contact, cold solves",
        x_label: "time per solve (ms)",
        y_label: "max relative error of C1, C2, C3",
        x_scale: Scale::Log10,
        y_scale: Scale::Log10,
        curves,
        markers: vec![],
    }
    .write_svg(&out.join("accuracy_vs_time.svg"))?;
    let cases: Vec<String> = accuracy_cases()
        .iter()
        .enumerate()
        .map(|(i, c)| format!("{i} = {}", c.0))
        .collect();
    findings.push(format!("case_index in the CSV: {}", cases.join("; ")));
    Ok(findings)
}
