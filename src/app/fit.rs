//! fitting a coating to a measured indentation curve: one unknown of a scene (a coating's
//! modulus or thickness, or a substrate's modulus) found by least squares on the loads at the
//! measured depths (crate `levenberg-marquardt`), with its standard error.
//!
//! # the model and the fit
//! for a trial value $\theta$ the load at each measured depth $\delta_i$ follows from depth
//! control ([`crate::scene::control`]): $P(\delta_i;\theta)$. The residuals are relative,
//! $r_i = P(\delta_i;\theta)/P_i - 1$ (a curve spans decades of load, and a load cell's
//! error is a fraction of the reading: unweighted residuals would let the largest loads alone
//! decide), minimised over $\ln\theta$ (so the value stays positive) by Levenberg-Marquardt
//! with a forward-difference Jacobian (step $10^{-5}$ in $\ln\theta$; the normal solves run at
//! $10^{-10}$, so the derivative's noise is about $10^{-5}$ of it).
//!
//! # the standard error
//! $\sigma_\theta = \sqrt{s^2/(J^TJ)}$ with $J_i = \partial r_i/\partial\theta$ at the optimum
//! and $s^2 = \sum r_i^2/(n - 1)$, the residual variance: the linearised 1-sigma error of
//! $\theta$ for independent load errors of equal relative size (tested against the scatter of
//! repeated fits of curves with 1 % noise). `residual_rms` is the absolute one, in N.

use std::cell::RefCell;
use std::path::Path;

use levenberg_marquardt::{LeastSquaresProblem, LevenbergMarquardt};
use nalgebra::{DVector, Dyn, OMatrix, Owned, U1};
use serde::Serialize;

use crate::accuracy::Accuracy;
use crate::error::{Error, Result};
use crate::kernels::PairCompliance;
use crate::materials::{Body, BodyMaterial, Elastic, Pair, Substrate};
use crate::plot::{write_csv, write_panels, Chart, Curve, Markers, Scale, CHART_SIZE};
use crate::scene::control::{extrapolate, Controlled};
use crate::scene::{Scene, Schema};
use crate::solver::Solver;

/// a measured curve: (depth (m), load (N)) pairs, sorted by depth.
pub type Curve2 = Vec<(f64, f64)>;

/// reads a CSV with columns `depth` (m) and `load` (N) (a header line naming them, in any
/// order; other columns ignored). Refuses, naming the line: fewer than 3 points, a value that
/// is not a finite number, a depth that is not positive, loads that do not increase with depth.
pub fn read_curve(path: &Path) -> Result<Curve2> {
    let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
    parse_curve(&text)
}

/// [`read_curve`] of the text of a file.
pub fn parse_curve(text: &str) -> Result<Curve2> {
    let mut reader = csv::ReaderBuilder::new()
        .trim(csv::Trim::All)
        .comment(Some(b'#'))
        .from_reader(text.as_bytes());
    let headers = reader
        .headers()
        .map_err(|e| Error::invalid("data", "the header line", &format!("a CSV header ({e})")))?
        .clone();
    let column = |name: &str| {
        headers
            .iter()
            .position(|h| h.eq_ignore_ascii_case(name))
            .ok_or_else(|| {
                Error::invalid(
                    "data header",
                    headers.iter().collect::<Vec<_>>().join(","),
                    "a header line with the columns depth (m) and load (N)",
                )
            })
    };
    let (cd, cl) = (column("depth")?, column("load")?);
    let mut points: Vec<(f64, f64, u64)> = Vec::new();
    for record in reader.records() {
        let record = record.map_err(|e| {
            let line = e.position().map_or(0, |p| p.line());
            Error::invalid(
                &format!("data line {line}"),
                "the row",
                &format!("a CSV row ({e})"),
            )
        })?;
        let line = record.position().map_or(0, |p| p.line());
        let value = |c: usize, name: &str, unit: &str| -> Result<f64> {
            let t = record.get(c).unwrap_or("");
            match t.parse::<f64>() {
                Ok(v) if v.is_finite() && v > 0.0 => Ok(v),
                _ => Err(Error::invalid(
                    &format!("data line {line}: {name}"),
                    format!("'{t}'"),
                    &format!("a finite number > 0 ({unit})"),
                )),
            }
        };
        points.push((value(cd, "depth", "m")?, value(cl, "load", "N")?, line));
    }
    if points.len() < 3 {
        return Err(Error::invalid(
            "data",
            format!("{} points", points.len()),
            "at least 3 (depth, load) points",
        ));
    }
    points.sort_by(|a, b| a.0.total_cmp(&b.0));
    for w in points.windows(2) {
        if !(w[1].0 > w[0].0 && w[1].1 > w[0].1) {
            return Err(Error::invalid(
                &format!("data line {}", w[1].2),
                format!("depth {:e} m, load {:e} N", w[1].0, w[1].1),
                &format!(
                    "loads that increase with depth (line {} has depth {:e} m, load {:e} N)",
                    w[0].2, w[0].0, w[0].1
                ),
            ));
        }
    }
    Ok(points.into_iter().map(|(d, l, _)| (d, l)).collect())
}

/// a scene quantity that can be fitted, by its dotted path in the scene file.
#[derive(Debug, Clone, PartialEq)]
pub struct Unknown {
    path: String,
    /// which body (0, 1), or both for the identical-spheres schema.
    bodies: Vec<usize>,
    what: Quantity,
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum Quantity {
    CoatingYoungs,
    CoatingShear,
    CoatingThickness,
    SubstrateYoungs,
    SubstrateShear,
}

/// the paths [`Unknown::parse`] accepts, as printed in messages.
pub const UNKNOWNS: &str = "body1/body2.coating.youngs_modulus, .coating.shear_modulus, \
    .coating.thickness, body1/body2.youngs_modulus or .shear_modulus (the body's or its \
    substrate's); for the identical-spheres schema coating.youngs_modulus, \
    coating.shear_modulus, coating.thickness, substrate.youngs_modulus, substrate.shear_modulus";

impl Unknown {
    /// parses a dotted path for `scene`'s schema.
    pub fn parse(path: &str, scene: &Scene) -> Result<Self> {
        let bad = || Error::invalid("--unknown", path, UNKNOWNS);
        let parts: Vec<&str> = path.trim().split('.').collect();
        let (bodies, rest): (Vec<usize>, &[&str]) = match (scene.schema, parts.as_slice()) {
            (Schema::Pair, ["body1", rest @ ..]) => (vec![0], rest),
            (Schema::Pair, ["body2", rest @ ..]) => (vec![1], rest),
            (Schema::IdenticalSpheres, ["coating", ..]) => (vec![0, 1], &parts[..]),
            (Schema::IdenticalSpheres, ["substrate", k]) => (vec![0, 1], &[*k][..]),
            _ => return Err(bad()),
        };
        let what = match rest {
            ["coating", "youngs_modulus"] => Quantity::CoatingYoungs,
            ["coating", "shear_modulus"] => Quantity::CoatingShear,
            ["coating", "thickness"] => Quantity::CoatingThickness,
            ["youngs_modulus"] => Quantity::SubstrateYoungs,
            ["shear_modulus"] => Quantity::SubstrateShear,
            _ => return Err(bad()),
        };
        let u = Unknown {
            path: path.trim().to_string(),
            bodies,
            what,
        };
        u.value(scene)?;
        Ok(u)
    }

    /// the dotted path.
    pub fn path(&self) -> &str {
        &self.path
    }

    fn material(&self, scene: &Scene) -> BodyMaterial {
        scene.pair.bodies()[self.bodies[0]].material
    }

    /// the scene's value of the unknown (the fit's start).
    pub fn value(&self, scene: &Scene) -> Result<f64> {
        let missing = |what: &str| Error::invalid("--unknown", &self.path, what);
        let m = self.material(scene);
        match (self.what, m) {
            (Quantity::CoatingYoungs, BodyMaterial::Coated { coating, .. }) => {
                Ok(coating.youngs_modulus())
            }
            (Quantity::CoatingShear, BodyMaterial::Coated { coating, .. }) => {
                Ok(coating.shear_modulus)
            }
            (Quantity::CoatingThickness, BodyMaterial::Coated { thickness, .. })
                if thickness > 0.0 =>
            {
                Ok(thickness)
            }
            (Quantity::CoatingThickness, BodyMaterial::Coated { .. }) => {
                Err(missing("a coating of thickness > 0 to start from"))
            }
            (Quantity::SubstrateYoungs | Quantity::SubstrateShear, _) => {
                let e = match m {
                    BodyMaterial::Homogeneous(e)
                    | BodyMaterial::Coated {
                        substrate: Substrate::Elastic(e),
                        ..
                    } => e,
                    _ => return Err(missing("an elastic (not rigid) body or substrate")),
                };
                Ok(if self.what == Quantity::SubstrateYoungs {
                    e.youngs_modulus()
                } else {
                    e.shear_modulus
                })
            }
            _ => Err(missing("a coated body (the scene has no coating there)")),
        }
    }

    /// `scene` with the unknown set to `v`.
    pub fn with_value(&self, scene: &Scene, v: f64) -> Result<Scene> {
        let set = |e: Elastic, youngs: bool| -> Result<Elastic> {
            if youngs {
                Elastic::from_youngs(&self.path, v, e.poisson_ratio)
            } else {
                Elastic::new(&self.path, v, e.poisson_ratio)
            }
        };
        let change = |m: BodyMaterial| -> Result<BodyMaterial> {
            Ok(match (self.what, m) {
                (
                    q @ (Quantity::CoatingYoungs | Quantity::CoatingShear),
                    BodyMaterial::Coated {
                        coating,
                        thickness,
                        substrate,
                    },
                ) => BodyMaterial::Coated {
                    coating: set(coating, q == Quantity::CoatingYoungs)?,
                    thickness,
                    substrate,
                },
                (
                    Quantity::CoatingThickness,
                    BodyMaterial::Coated {
                        coating, substrate, ..
                    },
                ) => BodyMaterial::Coated {
                    coating,
                    thickness: v,
                    substrate,
                },
                (q, BodyMaterial::Homogeneous(e)) => {
                    BodyMaterial::Homogeneous(set(e, q == Quantity::SubstrateYoungs)?)
                }
                (
                    q,
                    BodyMaterial::Coated {
                        coating,
                        thickness,
                        substrate: Substrate::Elastic(e),
                    },
                ) => BodyMaterial::Coated {
                    coating,
                    thickness,
                    substrate: Substrate::Elastic(set(e, q == Quantity::SubstrateYoungs)?),
                },
                _ => return Err(Error::invalid("--unknown", &self.path, UNKNOWNS)),
            })
        };
        let mut bodies = [scene.pair.body1, scene.pair.body2];
        for &i in &self.bodies {
            bodies[i] = Body {
                shape: bodies[i].shape,
                material: change(bodies[i].material)?,
            };
        }
        Ok(Scene {
            pair: Pair::new(bodies[0], bodies[1])?,
            ..scene.clone()
        })
    }
}

/// the fitted value and what it rests on (JSON keys are public).
#[derive(Debug, Clone, Serialize)]
pub struct Fit {
    /// the scene path of the unknown.
    pub unknown: String,
    /// its least-squares value (SI units: Pa or m).
    pub value: f64,
    /// its 1-sigma standard error from the Jacobian and the variance of the relative residuals
    /// (same unit).
    pub std_error: f64,
    /// the root mean square of the load residuals (N).
    pub residual_rms: f64,
    /// the number of (depth, load) points.
    pub points: usize,
    /// the scene's value the fit started from.
    pub initial: f64,
    /// model evaluations (each a depth-controlled solve of every point).
    pub evaluations: usize,
    /// files written.
    pub files: Vec<String>,
}

/// the loads (N) of `scene` at `depths` (m, ascending), each from the next larger depth's
/// contact radius; with a tolerance of $10^{-10}$ for the normal solves.
pub fn loads_at_depths(scene: &Scene, depths: &[f64]) -> Result<Vec<f64>> {
    let (pair, scales) = PairCompliance::of(&scene.pair)?;
    let solver = Solver::new(Accuracy::with_tolerance(scene.tolerance.min(1e-10)));
    let control = Controlled::new(&solver, scene.method, &pair, &scales);
    let mut loads = vec![0.0; depths.len()];
    let mut previous: Vec<(f64, f64)> = Vec::new();
    for i in (0..depths.len()).rev() {
        let guess = extrapolate(&previous, depths[i], 0.5);
        let c = control.at_depth(depths[i], guess)?;
        previous.push((depths[i], c.contact_radius));
        loads[i] = c.load;
    }
    Ok(loads)
}

/// the least-squares problem in $\ln(\theta/\theta_0)$.
struct Problem<'a> {
    scene: &'a Scene,
    unknown: &'a Unknown,
    data: &'a [(f64, f64)],
    theta0: f64,
    x: f64,
    evaluations: RefCell<usize>,
    failure: RefCell<Option<Error>>,
    /// the last model evaluated (residuals and Jacobian ask for the same point in turn).
    last: RefCell<Option<(f64, Vec<f64>)>>,
}

impl Problem<'_> {
    fn model(&self, x: f64) -> Option<Vec<f64>> {
        if let Some((lx, m)) = self.last.borrow().as_ref() {
            if *lx == x {
                return Some(m.clone());
            }
        }
        *self.evaluations.borrow_mut() += 1;
        let depths: Vec<f64> = self.data.iter().map(|d| d.0).collect();
        let run = || -> Result<Vec<f64>> {
            let s = self.unknown.with_value(self.scene, self.theta0 * x.exp())?;
            loads_at_depths(&s, &depths)
        };
        match run() {
            Ok(v) => {
                *self.last.borrow_mut() = Some((x, v.clone()));
                Some(v)
            }
            Err(e) => {
                *self.failure.borrow_mut() = Some(e);
                None
            }
        }
    }
}

const STEP: f64 = 1e-5;

impl LeastSquaresProblem<f64, Dyn, U1> for Problem<'_> {
    type ResidualStorage = Owned<f64, Dyn>;
    type JacobianStorage = Owned<f64, Dyn, U1>;
    type ParameterStorage = Owned<f64, U1>;

    fn set_params(&mut self, x: &nalgebra::Vector1<f64>) {
        self.x = x[0];
    }

    fn params(&self) -> nalgebra::Vector1<f64> {
        nalgebra::Vector1::new(self.x)
    }

    fn residuals(&self) -> Option<DVector<f64>> {
        let m = self.model(self.x)?;
        Some(DVector::from_iterator(
            m.len(),
            m.iter().zip(self.data).map(|(p, d)| p / d.1 - 1.0),
        ))
    }

    fn jacobian(&self) -> Option<OMatrix<f64, Dyn, U1>> {
        let a = self.model(self.x)?;
        let b = self.model(self.x + STEP)?;
        Some(OMatrix::<f64, Dyn, U1>::from_iterator(
            a.len(),
            a.iter()
                .zip(&b)
                .zip(self.data)
                .map(|((p, q), d)| (q - p) / (STEP * d.1)),
        ))
    }
}

/// fits `unknown` of `scene` to the measured `data` (ascending depths); with `out` the figure
/// (data, fit, residuals) and table go there as `<stem>_fit.svg`, `.csv`.
pub fn fit(
    scene: &Scene,
    unknown: &Unknown,
    data: &[(f64, f64)],
    out: Option<(&Path, &str)>,
) -> Result<Fit> {
    let theta0 = unknown.value(scene)?;
    let problem = Problem {
        scene,
        unknown,
        data,
        theta0,
        x: 0.0,
        evaluations: RefCell::new(0),
        failure: RefCell::new(None),
        last: RefCell::new(None),
    };
    let _progress = crate::app::progress::Progress::start(&format!("fitting {}", unknown.path()));
    let (problem, report) = LevenbergMarquardt::new()
        .with_xtol(1e-12)
        .with_ftol(1e-14)
        .with_patience(40)
        .minimize(problem);
    if let Some(e) = problem.failure.borrow_mut().take() {
        return Err(e);
    }
    if !report.termination.was_successful() {
        return Err(Error::not_converged(
            "fit",
            format!(
                "Levenberg-Marquardt stopped ({:?}) after {} evaluations; check the unknown's \
                 start value in the scene and the data",
                report.termination, report.number_of_evaluations
            ),
        ));
    }
    let value = theta0 * problem.x.exp();
    // the Jacobian in the value itself, and the residuals in N
    let model = problem.model(problem.x).ok_or_else(|| {
        problem
            .failure
            .borrow_mut()
            .take()
            .unwrap_or_else(|| Error::not_converged("fit", "model"))
    })?;
    let shifted = problem.model(problem.x + STEP).ok_or_else(|| {
        problem
            .failure
            .borrow_mut()
            .take()
            .unwrap_or_else(|| Error::not_converged("fit", "model"))
    })?;
    let dv = value * STEP.exp_m1();
    let jtj: f64 = model
        .iter()
        .zip(&shifted)
        .zip(data)
        .map(|((p, q), d)| ((q - p) / (dv * d.1)).powi(2))
        .sum();
    let relative: f64 = model
        .iter()
        .zip(data)
        .map(|(p, d)| (p / d.1 - 1.0).powi(2))
        .sum();
    let rss: f64 = model.iter().zip(data).map(|(p, d)| (p - d.1).powi(2)).sum();
    let n = data.len();
    let std_error = (relative / (n as f64 - 1.0) / jtj).sqrt();
    let mut result = Fit {
        unknown: unknown.path().to_string(),
        value,
        std_error,
        residual_rms: (rss / n as f64).sqrt(),
        points: n,
        initial: theta0,
        evaluations: *problem.evaluations.borrow(),
        files: vec![],
    };
    if !(result.value.is_finite() && result.std_error.is_finite()) {
        return Err(Error::not_converged(
            "fit",
            "a non-finite value or standard error",
        ));
    }
    if let Some((dir, stem)) = out {
        result.files = write_fit(scene, unknown, &result, data, &model, dir, stem)?;
    }
    Ok(result)
}

fn write_fit(
    scene: &Scene,
    unknown: &Unknown,
    fit: &Fit,
    data: &[(f64, f64)],
    model: &[f64],
    dir: &Path,
    stem: &str,
) -> Result<Vec<String>> {
    let (d0, d1) = (data[0].0, data[data.len() - 1].0);
    let fine: Vec<f64> = (0..=60).map(|k| d0 + (d1 - d0) * k as f64 / 60.0).collect();
    let fitted = unknown.with_value(scene, fit.value)?;
    let curve = loads_at_depths(&fitted, &fine)?;
    let svg = dir.join(format!("{stem}_fit.svg"));
    let csv = dir.join(format!("{stem}_fit.csv"));
    let title = format!(
        "fit of {} = {:.6e} +- {:.2e}",
        fit.unknown, fit.value, fit.std_error
    );
    let panels = [
        Chart {
            title: &title,
            x_label: "depth (m)",
            y_label: "load (N)",
            x_scale: Scale::Linear,
            y_scale: Scale::Linear,
            curves: vec![Curve {
                label: "fit".into(),
                points: fine.iter().copied().zip(curve.iter().copied()).collect(),
                dashed: false,
            }],
            markers: vec![Markers {
                label: "data".into(),
                points: data.to_vec(),
            }],
        },
        Chart {
            title: "residuals",
            x_label: "depth (m)",
            y_label: "fit - data (N)",
            x_scale: Scale::Linear,
            y_scale: Scale::Linear,
            curves: vec![],
            markers: vec![Markers {
                label: "residual".into(),
                points: data
                    .iter()
                    .zip(model)
                    .map(|(d, p)| (d.0, p - d.1))
                    .collect(),
            }],
        },
    ];
    write_panels(&svg, &panels, CHART_SIZE.0, CHART_SIZE.1)?;
    let rows: Vec<Vec<f64>> = data
        .iter()
        .zip(model)
        .map(|(d, p)| vec![d.0, d.1, *p, p - d.1])
        .collect();
    write_csv(
        &csv,
        &["depth_m", "load_n", "fit_load_n", "residual_n"],
        &rows,
    )?;
    Ok(vec![svg.display().to_string(), csv.display().to_string()])
}
