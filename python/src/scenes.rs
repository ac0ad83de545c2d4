//! scenes and sweeps from Python: TOML text or a dict (converted to a TOML table, key by key,
//! naming the key of any value TOML cannot hold).

use std::path::Path;

use coated_contact::scene::{parse_scene, solve_scene};
use coated_contact::sweep::{Cell, Sweep, Table, MAX_ONE_RUN};
use coated_contact::{Error, Result};
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyList, PyString, PyTuple};
use toml::Value;

fn join(prefix: &str, key: &str) -> String {
    if prefix.is_empty() {
        key.to_string()
    } else {
        format!("{prefix}.{key}")
    }
}

/// a Python value as a TOML value; `path` names it in messages.
fn to_toml(obj: &Bound<'_, PyAny>, path: &str) -> Result<Value> {
    let bad = |what: &str| {
        Error::invalid(
            if path.is_empty() { "scene" } else { path },
            what,
            "a number, string, boolean, list or dict",
        )
    };
    if obj.is_instance_of::<PyBool>() {
        return obj
            .extract::<bool>()
            .map(Value::Boolean)
            .map_err(|_| bad("a boolean"));
    }
    if obj.is_instance_of::<PyInt>() {
        return match obj.extract::<i64>() {
            Ok(i) => Ok(Value::Integer(i)),
            Err(_) => obj
                .extract::<f64>()
                .map(Value::Float)
                .map_err(|_| bad("an integer too large")),
        };
    }
    if obj.is_instance_of::<PyFloat>() {
        return obj
            .extract::<f64>()
            .map(Value::Float)
            .map_err(|_| bad("a float"));
    }
    if obj.is_instance_of::<PyString>() {
        return obj
            .extract::<String>()
            .map(Value::String)
            .map_err(|_| bad("a string"));
    }
    if let Ok(d) = obj.cast::<PyDict>() {
        let mut t = toml::Table::new();
        for (k, v) in d.iter() {
            let key: String = k.extract().map_err(|_| {
                Error::invalid(
                    if path.is_empty() { "scene" } else { path },
                    k.repr().map(|r| r.to_string()).unwrap_or_default(),
                    "string keys",
                )
            })?;
            let sub = join(path, &key);
            t.insert(key, to_toml(&v, &sub)?);
        }
        return Ok(Value::Table(t));
    }
    if obj.is_instance_of::<PyList>() || obj.is_instance_of::<PyTuple>() {
        let items: Vec<Bound<'_, PyAny>> = obj
            .try_iter()
            .map_err(|_| bad("a list"))?
            .flatten()
            .collect();
        let values = items
            .iter()
            .enumerate()
            .map(|(i, v)| to_toml(v, &format!("{path}[{i}]")))
            .collect::<Result<Vec<_>>>()?;
        return Ok(Value::Array(values));
    }
    // numpy scalars and other numbers: through float() / int()
    if obj.hasattr("__index__").unwrap_or(false) {
        if let Ok(i) = obj
            .call_method0("__index__")
            .and_then(|i| i.extract::<i64>())
        {
            return Ok(Value::Integer(i));
        }
    }
    if obj.hasattr("__float__").unwrap_or(false) {
        if let Ok(x) = obj
            .call_method0("__float__")
            .and_then(|x| x.extract::<f64>())
        {
            return Ok(Value::Float(x));
        }
    }
    let t = obj
        .get_type()
        .name()
        .map(|n| n.to_string())
        .unwrap_or_else(|_| "object".into());
    Err(bad(&format!("a value of type {t}")))
}

/// a scene or sweep given as TOML text or a dict, as a TOML table.
pub fn table(obj: &Bound<'_, PyAny>) -> Result<toml::Table> {
    if let Ok(text) = obj.extract::<String>() {
        return text.parse::<toml::Table>().map_err(|e| {
            Error::invalid(
                "scene",
                e.message().replace('`', ""),
                "TOML text, a path or a dict",
            )
        });
    }
    match to_toml(obj, "")? {
        Value::Table(t) => Ok(t),
        _ => Err(Error::invalid(
            "scene",
            "not a dict",
            "TOML text, a path or a dict",
        )),
    }
}

/// the scene text of `obj` (text is passed on as written, so messages cite its lines).
pub fn scene_text(obj: &Bound<'_, PyAny>) -> Result<String> {
    if let Ok(text) = obj.extract::<String>() {
        return Ok(text);
    }
    toml::to_string(&table(obj)?).map_err(|e| Error::invalid("scene", e, "a scene TOML can write"))
}

/// solves a scene as `solve --json` does; the JSON text of the answer.
pub fn solve(text: &str, out_dir: &Path, stem: &str) -> Result<String> {
    let scene = parse_scene(text)?;
    let r = coated_contact::app::progress::quietly(|| solve_scene(&scene, out_dir, stem))?;
    serde_json::to_string(&r).map_err(|e| Error::not_converged("scene result", e.to_string()))
}

/// a sweep given as TOML text or a dict.
pub fn sweep(obj: &Bound<'_, PyAny>) -> Result<Sweep> {
    if let Ok(text) = obj.extract::<String>() {
        return Sweep::parse(&text);
    }
    Sweep::from_table(table(obj)?)
}

/// checks the design numbers of a partial sweep.
pub fn check_designs(sweep: &Sweep, designs: &[i64]) -> Result<Vec<usize>> {
    if designs.len() > MAX_ONE_RUN {
        return Err(Error::TooLarge {
            field: "designs".into(),
            value: format!("{} designs", designs.len()),
            detail: format!("at most {MAX_ONE_RUN} designs in one call: split them"),
        });
    }
    designs
        .iter()
        .map(|&d| {
            if d >= 0 && (d as u128) < sweep.len() as u128 {
                Ok(d as usize)
            } else {
                Err(Error::invalid(
                    "designs",
                    d,
                    &format!("design numbers from 0 to {}", sweep.len() - 1),
                ))
            }
        })
        .collect()
}

/// a cell as a Python value (`None` when empty).
pub fn cell<'py>(py: Python<'py>, c: &Cell) -> PyResult<Bound<'py, PyAny>> {
    Ok(match c {
        Cell::Empty => py.None().into_bound(py),
        Cell::Integer(i) => i.into_pyobject(py)?.into_any(),
        Cell::Number(x) => PyFloat::new(py, *x).into_any(),
        Cell::Bool(b) => PyBool::new(py, *b).to_owned().into_any(),
        Cell::Text(s) => PyString::new(py, s).into_any(),
    })
}

/// the table as a dict of columns (lists), in the table's column order.
pub fn columns<'py>(py: Python<'py>, t: &Table) -> PyResult<Bound<'py, PyDict>> {
    let out = PyDict::new(py);
    for (j, name) in t.columns.iter().enumerate() {
        let col = PyList::empty(py);
        for row in &t.rows {
            col.append(cell(py, &row[j])?)?;
        }
        out.set_item(name, col)?;
    }
    Ok(out)
}
