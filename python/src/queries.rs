//! the dimensionless queries, one entry per query: its numeric inputs (arrays of one length,
//! broadcast by the Python layer), its options and the JSON member it answers with
//! (`coated_contact::cli::query`, the functions behind `coefficients --json`). A new query
//! (subsurface, exact) is one more entry here and one more function in `__init__.py`.

use std::collections::HashMap;

use coated_contact::cli::query;
use coated_contact::cli::{FrettingJson, NormalJson, SlipJson, TangentialJson};
use coated_contact::materials::{check_mu_ratio, check_poisson, NU_RANGE};
use coated_contact::normal::Method;
use coated_contact::slip::{Approximation, SlipProblem};
use coated_contact::{CoatedHalfSpace, Error, Result};
use serde_json::Value;

/// the options of a call (strings from Python, checked).
#[derive(Debug, Clone, Copy)]
pub struct Options {
    /// `method`: the discretisation of the normal and no-slip tangential problems.
    pub method: Method,
    /// `approximation`: the micro-slip approximation.
    pub approximation: Approximation,
}

impl Options {
    /// parses `method` and `approximation` (either may be absent: the defaults).
    pub fn parse(method: Option<&str>, approximation: Option<&str>) -> Result<Options> {
        let method = match method.unwrap_or("nystrom") {
            "nystrom" => Method::Nystrom,
            "galerkin" => Method::Galerkin,
            other => {
                return Err(Error::invalid(
                    "method",
                    format!("{other:?}"),
                    "\"nystrom\" or \"galerkin\"",
                ))
            }
        };
        let approximation = match approximation.unwrap_or("soft") {
            "soft" => Approximation::Soft,
            "stiff" => Approximation::Stiff,
            other => {
                return Err(Error::invalid(
                    "approximation",
                    format!("{other:?}"),
                    "\"soft\" or \"stiff\"",
                ))
            }
        };
        Ok(Options {
            method,
            approximation,
        })
    }
}

/// one design: the inputs of one index of the broadcast arrays.
pub struct Design<'a> {
    names: &'a [&'static str],
    values: Vec<Option<f64>>,
}

impl Design<'_> {
    /// the value of input `name` (`None`: not given, as `nu0=None`).
    pub fn get(&self, name: &str) -> Option<f64> {
        self.names
            .iter()
            .position(|n| *n == name)
            .and_then(|i| self.values[i])
    }

    fn need(&self, name: &str) -> Result<f64> {
        self.get(name)
            .ok_or_else(|| Error::invalid(name, "None", "a number (or an array of numbers)"))
    }

    /// the words that name this design in messages.
    pub fn words(&self, index: usize, n: usize) -> String {
        let v: Vec<String> = self
            .names
            .iter()
            .zip(&self.values)
            .map(|(k, v)| match v {
                Some(x) => format!("{k} = {x}"),
                None => format!("{k} = None"),
            })
            .collect();
        format!("design {index} of {n}: {}", v.join(", "))
    }
}

/// the broadcast inputs of a call, one column per input name (`None`: not given).
pub struct Inputs {
    /// the query's input names.
    pub names: &'static [&'static str],
    /// a column per name.
    pub columns: Vec<Option<Vec<f64>>>,
    /// the number of designs.
    pub n: usize,
}

impl Inputs {
    /// design `i`.
    pub fn design(&self, i: usize) -> Design<'_> {
        Design {
            names: self.names,
            values: self
                .columns
                .iter()
                .map(|c| c.as_ref().map(|c| c[i]))
                .collect(),
        }
    }
}

/// the coated half-space of a design; `nu0` is checked whenever given (as `--nu0` is) and
/// needed unless `mu_ratio` is 0.
fn materials(d: &Design) -> Result<CoatedHalfSpace> {
    let mu_ratio = check_mu_ratio("mu_ratio", d.need("mu_ratio")?)?;
    let nu1 = check_poisson("nu1", d.need("nu1")?)?;
    let nu0 = match d.get("nu0") {
        Some(v) => check_poisson("nu0", v)?,
        None if mu_ratio == 0.0 => 0.0,
        None => {
            return Err(Error::invalid(
                "nu0",
                "None",
                &format!("{NU_RANGE}; required unless mu_ratio is 0"),
            ))
        }
    };
    CoatedHalfSpace::new(mu_ratio, nu1, nu0)
}

/// the checks of a design's inputs (no solve).
fn check(d: &Design, extra: Option<&str>) -> Result<()> {
    materials(d)?;
    query::check_a_over_h(d.need("a_over_h")?)?;
    query::check_tolerance(d.need("tolerance")?)?;
    if let Some(name) = extra {
        query::check_unit_open(name, d.need(name)?)?;
    }
    Ok(())
}

fn json(v: impl serde::Serialize) -> Result<Value> {
    serde_json::to_value(v).map_err(|e| Error::not_converged("result", e.to_string()))
}

/// a query: its name, inputs, the keys of its answer, and how one design is checked and
/// solved.
pub struct Query {
    /// as called from Python: `normal`, `tangential`, `slip`, `fretting`.
    pub name: &'static str,
    /// the numeric inputs, in the order of the Python signature.
    pub inputs: &'static [&'static str],
    /// which inputs may be `None`.
    pub optional: &'static [&'static str],
    /// the option names it reads (`method`, `approximation`).
    pub options: &'static [&'static str],
    /// an answer with every key (the columns of the result, and their kinds).
    pub template: fn() -> Value,
    /// checks one design.
    pub check: fn(&Design) -> Result<()>,
    /// solves one design.
    pub solve: fn(&Design, &Options) -> Result<Value>,
}

const MATERIALS: [&str; 4] = ["mu_ratio", "nu1", "nu0", "a_over_h"];

/// every query.
pub static QUERIES: &[Query] = &[
    Query {
        name: "normal",
        inputs: &["mu_ratio", "nu1", "nu0", "a_over_h", "tolerance"],
        optional: &["nu0"],
        options: &["method"],
        template: || {
            json(NormalJson {
                c1: 0.0,
                c2: 0.0,
                c3: 0.0,
                error_estimate: 0.0,
                peak_location: 0.0,
                nodes: 0,
                method: String::new(),
                route: String::new(),
            })
            .unwrap_or(Value::Null)
        },
        check: |d| check(d, None),
        solve: |d, o| {
            check(d, None)?;
            let s = query::solver(d.need("tolerance")?)?;
            json(query::normal(
                &s,
                &materials(d)?,
                d.need("a_over_h")?,
                o.method,
            )?)
        },
    },
    Query {
        name: "tangential",
        inputs: &["mu_ratio", "nu1", "nu0", "a_over_h", "tolerance"],
        optional: &["nu0"],
        options: &["method"],
        template: || {
            json(TangentialJson {
                compliance: 0.0,
                error_estimate: 0.0,
                nodes: 0,
                route: String::new(),
            })
            .unwrap_or(Value::Null)
        },
        check: |d| check(d, None),
        solve: |d, o| {
            check(d, None)?;
            let s = query::solver(d.need("tolerance")?)?;
            json(query::tangential(
                &s,
                &materials(d)?,
                d.need("a_over_h")?,
                o.method,
            )?)
        },
    },
    Query {
        name: "slip",
        inputs: &[
            "mu_ratio",
            "nu1",
            "nu0",
            "a_over_h",
            "stick_ratio",
            "tolerance",
        ],
        optional: &["nu0"],
        options: &["approximation"],
        template: || {
            // the keys of the approximations' member (no `grid`: that is the exact solution's)
            json(SlipJson {
                stick_ratio: 0.0,
                stick_aspect: 0.0,
                approximation: "",
                px_over_f_pz: 0.0,
                delta_mu1_a_over_px: 0.0,
                center_symmetric_shear: 0.0,
                delta_over_f: Some(0.0),
                error_estimate: 0.0,
                grid: None,
                nodes: Some(0),
                route: String::new(),
            })
            .unwrap_or(Value::Null)
        },
        check: |d| check(d, Some("stick_ratio")),
        solve: |d, o| {
            check(d, Some("stick_ratio"))?;
            json(query::slip(
                &materials(d)?,
                d.need("a_over_h")?,
                d.need("stick_ratio")?,
                o.approximation,
                d.need("tolerance")?,
            )?)
        },
    },
    Query {
        name: "fretting",
        inputs: &[
            "mu_ratio",
            "nu1",
            "nu0",
            "a_over_h",
            "cycle_amplitude",
            "tolerance",
        ],
        optional: &["nu0"],
        options: &["approximation"],
        template: || {
            json(FrettingJson {
                cycle_amplitude: 0.0,
                approximation: "",
                energy_per_cycle: 0.0,
                displacement_amplitude: 0.0,
                reversal_stiffness: 0.0,
                secant_stiffness: 0.0,
                stick_ratio: 0.0,
                error_estimate: 0.0,
            })
            .unwrap_or(Value::Null)
        },
        check: |d| check(d, Some("cycle_amplitude")),
        solve: |d, o| {
            check(d, Some("cycle_amplitude"))?;
            json(query::fretting(
                &materials(d)?,
                d.need("a_over_h")?,
                d.need("cycle_amplitude")?,
                o.approximation,
                d.need("tolerance")?,
            )?)
        },
    },
];

/// the query called `name`.
pub fn find(name: &str) -> Result<&'static Query> {
    QUERIES.iter().find(|q| q.name == name).ok_or_else(|| {
        let names: Vec<&str> = QUERIES.iter().map(|q| q.name).collect();
        Error::invalid("query", name, &format!("one of {}", names.join(", ")))
    })
}

/// the designs of a slip call grouped by their problem (materials, $a/H$, tolerance): one
/// normal solve and one set of kernels serve every stick ratio of a group, with the same
/// numbers as a fresh problem per design. Returns the group of each design and the first
/// design of each group.
pub fn slip_groups(inputs: &Inputs) -> (Vec<usize>, Vec<usize>) {
    let mut seen: HashMap<Vec<u64>, usize> = HashMap::new();
    let mut firsts = Vec::new();
    let group = (0..inputs.n)
        .map(|i| {
            let d = inputs.design(i);
            let key: Vec<u64> = MATERIALS
                .iter()
                .chain(["tolerance"].iter())
                .map(|k| d.get(k).map_or(u64::MAX, f64::to_bits))
                .collect();
            *seen.entry(key).or_insert_with(|| {
                firsts.push(i);
                firsts.len() - 1
            })
        })
        .collect();
    (group, firsts)
}

/// the slip problem of design `d` (as [`query::slip`] prepares it).
pub fn slip_problem(d: &Design) -> Result<SlipProblem> {
    check(d, Some("stick_ratio"))?;
    query::slip_problem(&materials(d)?, d.need("a_over_h")?, d.need("tolerance")?)
}

/// the slip answer of design `d` on its group's problem.
pub fn slip_on(problem: &SlipProblem, d: &Design, o: &Options) -> Result<Value> {
    json(query::slip_of(
        problem,
        d.need("stick_ratio")?,
        o.approximation,
    )?)
}
