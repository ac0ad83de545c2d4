//! `coated_contact._native`: the compiled part of the Python package `coated_contact`. The
//! public functions (with broadcasting, defaults, docstrings) are in `__init__.py`; these take
//! flat float64 arrays of one length and release the GIL while the designs are solved in
//! parallel (rayon). No panic crosses into Python: every design runs under `catch_unwind`.

mod batch;
mod errors;
mod queries;
mod scenes;

use std::path::PathBuf;

use coated_contact::scene::SceneResult;
use coated_contact::sweep::{Table, MAX_THREADS};
use coated_contact::Error;
use numpy::{PyArray1, PyReadonlyArray1};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use serde_json::Value;

use batch::{Failure, Outcome};
use queries::{Inputs, Options, Query};

fn py_err(py: Python<'_>, e: Error) -> PyErr {
    errors::to_py(py, &Failure::Solve(e), None)
}

fn check_threads(threads: Option<usize>) -> coated_contact::Result<Option<usize>> {
    match threads {
        Some(n) if !(1..=MAX_THREADS).contains(&n) => Err(Error::invalid(
            "threads",
            n,
            &format!("None (all cores) or a whole number from 1 to {MAX_THREADS}"),
        )),
        t => Ok(t),
    }
}

/// the flat input columns of `q` from `arrays` (name -> 1-D float64 array or None).
fn inputs(py: Python<'_>, q: &Query, arrays: &Bound<'_, PyDict>) -> PyResult<Inputs> {
    let mut columns = Vec::with_capacity(q.inputs.len());
    let mut n = None;
    for name in q.inputs {
        let item = arrays.get_item(name)?;
        let col = match item {
            Some(a) if !a.is_none() => {
                let arr: PyReadonlyArray1<f64> = a.extract().map_err(|_| {
                    py_err(
                        py,
                        Error::invalid(
                            name,
                            "not a float64 array",
                            "a number or an array of numbers",
                        ),
                    )
                })?;
                let v = arr
                    .as_slice()
                    .map(<[f64]>::to_vec)
                    .or_else(|_| Ok::<_, PyErr>(arr.as_array().to_vec()))?;
                match n {
                    Some(m) if m != v.len() => {
                        return Err(py_err(
                            py,
                            Error::invalid(
                                name,
                                format!("{} values", v.len()),
                                &format!("{m} values, as the other inputs"),
                            ),
                        ))
                    }
                    _ => n = Some(v.len()),
                }
                Some(v)
            }
            _ if q.optional.contains(name) => None,
            _ => {
                return Err(py_err(
                    py,
                    Error::invalid(name, "None", "a number or an array of numbers"),
                ))
            }
        };
        columns.push(col);
    }
    Ok(Inputs {
        names: q.inputs,
        columns,
        n: n.unwrap_or(1),
    })
}

/// the failure of the lowest design, raised with the words that name it.
fn raise_first<T>(py: Python<'_>, inputs: &Inputs, outcomes: &[Outcome<T>]) -> PyResult<()> {
    let first = outcomes
        .iter()
        .enumerate()
        .find(|(_, o)| matches!(o, Err(f) if !matches!(f, Failure::Skipped)));
    if let Some((i, Err(f))) = first {
        let at = (inputs.n > 1).then(|| (i, inputs.design(i).words(i, inputs.n)));
        return Err(errors::to_py(py, f, at));
    }
    Ok(())
}

/// `query(name, arrays, method, approximation, threads, record)`: solves every design of a
/// dimensionless query; returns `(columns, seconds)`, the columns as named by the CLI's JSON
/// member (numbers as float64/int64 arrays, text as lists) plus `error` (a list of messages,
/// "" where solved) when `record`, and the wall time of the parallel solve.
#[pyfunction]
#[pyo3(signature = (name, arrays, method=None, approximation=None, threads=None, record=false))]
fn query<'py>(
    py: Python<'py>,
    name: &str,
    arrays: &Bound<'py, PyDict>,
    method: Option<&str>,
    approximation: Option<&str>,
    threads: Option<usize>,
    record: bool,
) -> PyResult<(Bound<'py, PyDict>, f64)> {
    let q = queries::find(name).map_err(|e| py_err(py, e))?;
    let options = Options::parse(method, approximation).map_err(|e| py_err(py, e))?;
    let threads = check_threads(threads).map_err(|e| py_err(py, e))?;
    let inputs = inputs(py, q, arrays)?;
    let n = inputs.n;
    // the inputs are checked before anything is solved
    let checked: Vec<Outcome<()>> = (0..n)
        .map(|i| (q.check)(&inputs.design(i)).map_err(Failure::Solve))
        .collect();
    if !record {
        raise_first(py, &inputs, &checked)?;
    }
    let valid = |i: usize| checked[i].is_ok();
    let (outcomes, seconds) = if q.name == "slip" {
        // one problem per group of designs that differ in the stick ratio only
        let (group, firsts) = queries::slip_groups(&inputs);
        let (problems, t0) = batch::run(py, firsts.len(), threads, false, |g| {
            let d = firsts[g];
            if !valid(d) {
                return Err(Error::invalid("design", d, "valid inputs"));
            }
            queries::slip_problem(&inputs.design(d))
        })?;
        let (out, t1) = batch::run(py, n, threads, !record, |i| {
            if let Err(Failure::Solve(e)) = &checked[i] {
                return Err(e.clone());
            }
            match &problems[group[i]] {
                Ok(p) => queries::slip_on(p, &inputs.design(i), &options),
                Err(Failure::Solve(e)) => Err(e.clone()),
                Err(f) => Err(Error::not_converged("micro-slip problem", errors::text(f))),
            }
        })?;
        (out, t0 + t1)
    } else {
        batch::run(py, n, threads, !record, |i| {
            if let Err(Failure::Solve(e)) = &checked[i] {
                return Err(e.clone());
            }
            (q.solve)(&inputs.design(i), &options)
        })?
    };
    if !record {
        raise_first(py, &inputs, &outcomes)?;
    }
    let out = PyDict::new(py);
    let template = (q.template)();
    if let Value::Object(keys) = &template {
        for (key, kind) in keys {
            let get = |o: &Outcome<Value>| o.as_ref().ok().and_then(|v| v.get(key).cloned());
            match kind {
                Value::Number(k) if k.is_f64() => {
                    let v: Vec<f64> = outcomes
                        .iter()
                        .map(|o| get(o).and_then(|v| v.as_f64()).unwrap_or(f64::NAN))
                        .collect();
                    out.set_item(key, PyArray1::from_vec(py, v))?;
                }
                Value::Number(_) => {
                    let v: Vec<i64> = outcomes
                        .iter()
                        .map(|o| get(o).and_then(|v| v.as_i64()).unwrap_or(0))
                        .collect();
                    out.set_item(key, PyArray1::from_vec(py, v))?;
                }
                _ => {
                    let v: Vec<String> = outcomes
                        .iter()
                        .map(|o| {
                            get(o)
                                .and_then(|v| v.as_str().map(str::to_string))
                                .unwrap_or_default()
                        })
                        .collect();
                    out.set_item(key, PyList::new(py, v)?)?;
                }
            }
        }
    }
    if record {
        let v: Vec<String> = outcomes
            .iter()
            .map(|o| o.as_ref().err().map(errors::text).unwrap_or_default())
            .collect();
        out.set_item("error", PyList::new(py, v)?)?;
    }
    Ok((out, seconds))
}

/// `queries()`: each query's inputs, optional inputs, options and output keys.
#[pyfunction]
fn queries_spec(py: Python<'_>) -> PyResult<Bound<'_, PyDict>> {
    let out = PyDict::new(py);
    for q in queries::QUERIES {
        let d = PyDict::new(py);
        d.set_item("inputs", q.inputs.to_vec())?;
        d.set_item("optional", q.optional.to_vec())?;
        d.set_item("options", q.options.to_vec())?;
        let keys: Vec<String> = match (q.template)() {
            Value::Object(m) => m.keys().cloned().collect(),
            _ => vec![],
        };
        d.set_item("outputs", keys)?;
        out.set_item(q.name, d)?;
    }
    Ok(out)
}

/// `solve(scene, out_dir, stem)`: the `solve --json` text of a scene (TOML text or dict).
#[pyfunction]
fn solve(
    py: Python<'_>,
    scene: &Bound<'_, PyAny>,
    out_dir: PathBuf,
    stem: String,
) -> PyResult<String> {
    let text = scenes::scene_text(scene).map_err(|e| py_err(py, e))?;
    let (mut outcomes, _) = batch::run(py, 1, Some(1), true, |_| {
        scenes::solve(&text, &out_dir, &stem)
    })?;
    match outcomes.pop() {
        Some(Ok(json)) => Ok(json),
        Some(Err(f)) => Err(errors::to_py(py, &f, None)),
        None => Err(py_err(py, Error::not_converged("scene", "no result"))),
    }
}

/// `check_scene(scene)`: parses and validates a scene without solving it.
#[pyfunction]
fn check_scene(py: Python<'_>, scene: &Bound<'_, PyAny>) -> PyResult<()> {
    let text = scenes::scene_text(scene).map_err(|e| py_err(py, e))?;
    coated_contact::scene::parse_scene(&text)
        .map(|_| ())
        .map_err(|e| py_err(py, e))
}

/// `sweep_axes(sweep)`: `(number of designs, [(path, values)])` in product order.
#[pyfunction]
fn sweep_axes<'py>(
    py: Python<'py>,
    sweep: &Bound<'py, PyAny>,
) -> PyResult<(usize, Bound<'py, PyList>)> {
    let s = scenes::sweep(sweep).map_err(|e| py_err(py, e))?;
    let axes = PyList::empty(py);
    for a in s.axes() {
        let values = PyList::empty(py);
        for v in &a.values {
            values.append(scenes::cell(
                py,
                &coated_contact::sweep::table::input_cell(v),
            )?)?;
        }
        axes.append((a.path.clone(), values))?;
    }
    Ok((s.len(), axes))
}

/// `sweep(sweep, designs, threads, out_dir, stem)`: the table of the designs (all when
/// `None`) as a dict of columns, named as the CSV of `coated-contact sweep`.
#[pyfunction]
#[pyo3(signature = (sweep, designs=None, threads=None, out_dir=PathBuf::from("."), stem=String::from("sweep")))]
fn sweep<'py>(
    py: Python<'py>,
    sweep: &Bound<'py, PyAny>,
    designs: Option<Vec<i64>>,
    threads: Option<usize>,
    out_dir: PathBuf,
    stem: String,
) -> PyResult<Bound<'py, PyDict>> {
    let s = scenes::sweep(sweep).map_err(|e| py_err(py, e))?;
    let threads = check_threads(threads).map_err(|e| py_err(py, e))?;
    let designs: Vec<usize> = match designs {
        Some(d) => scenes::check_designs(&s, &d),
        None => {
            let all: Vec<i64> =
                (0..s.len().min(coated_contact::sweep::MAX_ONE_RUN + 1) as i64).collect();
            scenes::check_designs(&s, &all)
        }
    }
    .map_err(|e| py_err(py, e))?;
    let (outcomes, _) = batch::run(py, designs.len(), threads, false, |i| {
        s.solve(designs[i], &out_dir, &stem)
    })?;
    let results: Vec<coated_contact::Result<SceneResult>> = outcomes
        .into_iter()
        .map(|o| match o {
            Ok(r) => Ok(r),
            Err(Failure::Solve(e)) => Err(e),
            Err(f) => Err(Error::not_converged("design", errors::text(&f))),
        })
        .collect();
    let t = Table::new(&s, &designs, &results);
    scenes::columns(py, &t)
}

/// the compiled part of `coated_contact`.
#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(query, m)?)?;
    m.add_function(wrap_pyfunction!(queries_spec, m)?)?;
    m.add_function(wrap_pyfunction!(solve, m)?)?;
    m.add_function(wrap_pyfunction!(check_scene, m)?)?;
    m.add_function(wrap_pyfunction!(sweep_axes, m)?)?;
    m.add_function(wrap_pyfunction!(sweep, m)?)?;
    m.add("MAX_THREADS", MAX_THREADS)?;
    m.add("MAX_ONE_RUN", coated_contact::sweep::MAX_ONE_RUN)?;
    Ok(())
}
