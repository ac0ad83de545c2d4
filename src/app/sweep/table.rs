//! the table of a sweep: one row per design, its swept inputs, the outputs of `solve --json`
//! flattened to columns, and its error.
//!
//! columns: `design` (the design's number in product order, from 0), one per axis named by
//! its dotted scene path, the outputs, `error` (empty when the design was solved). Outputs are
//! named as in `solve --json`, flattened: a member of an object is `parent.member`
//! (`uncoated.contact_radius`), an array of numbers is spread over `name.1`, `name.2`, ...
//! (`coefficients.1` is $C_1$), any other array (`plan`, `files`, `warnings`) is one column
//! holding its JSON text. A design that failed has empty outputs. Output columns come in the
//! order of their first appearance, designs taken in product order (so the same sweep gives
//! the same columns however it was split or threaded).

use crate::error::{Error, Result};
use crate::scene::SceneResult;

use super::spec::Sweep;

/// one cell of the table.
#[derive(Debug, Clone, PartialEq)]
pub enum Cell {
    /// no value (an output of a failed design, a `null`).
    Empty,
    /// a whole number (the design number, an integer of the file).
    Integer(i64),
    /// a number.
    Number(f64),
    /// a boolean (`gross_sliding`).
    Bool(bool),
    /// text.
    Text(String),
}

impl Cell {
    /// the number in the cell, if any.
    pub fn number(&self) -> Option<f64> {
        match self {
            Cell::Number(x) => Some(*x),
            Cell::Integer(i) => Some(*i as f64),
            _ => None,
        }
    }

    /// the cell as CSV text: numbers in round-trip precision (exponent form below 1e-4 and
    /// from 1e16 on), `true`/`false`, empty for no value.
    pub fn text(&self) -> String {
        match self {
            Cell::Empty => String::new(),
            Cell::Integer(i) => i.to_string(),
            Cell::Number(x) => number_text(*x),
            Cell::Bool(b) => b.to_string(),
            Cell::Text(s) => s.clone(),
        }
    }
}

/// `x` in the shortest text that reads back to the same `f64`.
pub fn number_text(x: f64) -> String {
    let a = x.abs();
    if x == 0.0 || (1e-4..1e16).contains(&a) {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}

/// the cell of a swept value.
pub fn input_cell(v: &toml::Value) -> Cell {
    match v {
        toml::Value::Float(x) => Cell::Number(*x),
        toml::Value::Integer(i) => Cell::Integer(*i),
        toml::Value::Boolean(b) => Cell::Bool(*b),
        toml::Value::String(s) => Cell::Text(s.clone()),
        other => Cell::Text(other.to_string()),
    }
}

/// `value` flattened into `(column, cell)` pairs under `prefix` (module doc).
pub fn flatten(prefix: &str, value: &serde_json::Value, out: &mut Vec<(String, Cell)>) {
    use serde_json::Value as J;
    let key = |k: &str| {
        if prefix.is_empty() {
            k.to_string()
        } else {
            format!("{prefix}.{k}")
        }
    };
    match value {
        J::Object(m) => m.iter().for_each(|(k, v)| flatten(&key(k), v, out)),
        J::Array(items) if !items.is_empty() && items.iter().all(J::is_number) => {
            for (i, v) in items.iter().enumerate() {
                flatten(&key(&(i + 1).to_string()), v, out);
            }
        }
        J::Array(_) => out.push((prefix.to_string(), Cell::Text(value.to_string()))),
        J::Number(n) => out.push((
            prefix.to_string(),
            match (n.as_i64(), n.as_f64()) {
                (Some(i), _) if !n.is_f64() => Cell::Integer(i),
                (_, Some(x)) => Cell::Number(x),
                _ => Cell::Text(n.to_string()),
            },
        )),
        J::Bool(b) => out.push((prefix.to_string(), Cell::Bool(*b))),
        J::String(s) => out.push((prefix.to_string(), Cell::Text(s.clone()))),
        J::Null => out.push((prefix.to_string(), Cell::Empty)),
    }
}

/// the outputs of one solved design as `(column, cell)` pairs.
pub fn outputs(r: &SceneResult) -> Vec<(String, Cell)> {
    let mut out = Vec::new();
    // a result of plain numbers, strings and lists always converts
    if let Ok(v) = serde_json::to_value(r) {
        flatten("", &v, &mut out);
    }
    out
}

/// the table of a sweep (module doc).
#[derive(Debug, Clone, PartialEq)]
pub struct Table {
    /// the column names.
    pub columns: Vec<String>,
    /// one row per design, a cell per column.
    pub rows: Vec<Vec<Cell>>,
}

impl Table {
    /// the table of `designs` of `sweep` with their results (in the same order).
    pub fn new(sweep: &Sweep, designs: &[usize], results: &[Result<SceneResult>]) -> Table {
        let inputs: Vec<String> = sweep.axes().iter().map(|a| a.path.clone()).collect();
        let solved: Vec<Option<Vec<(String, Cell)>>> = results
            .iter()
            .map(|r| r.as_ref().ok().map(outputs))
            .collect();
        // output columns by first appearance
        let mut names: Vec<String> = Vec::new();
        let mut index = std::collections::HashMap::new();
        for o in solved.iter().flatten() {
            for (k, _) in o {
                if !index.contains_key(k) {
                    index.insert(k.clone(), names.len());
                    names.push(k.clone());
                }
            }
        }
        let mut columns = vec!["design".to_string()];
        columns.extend(inputs.iter().cloned());
        columns.extend(names.iter().cloned());
        columns.push("error".into());
        let rows = designs
            .iter()
            .zip(results)
            .zip(&solved)
            .map(|((&d, r), o)| {
                let mut row = vec![Cell::Integer(d as i64)];
                row.extend(sweep.values(d).into_iter().map(input_cell));
                let mut outs = vec![Cell::Empty; names.len()];
                for (k, c) in o.iter().flatten() {
                    outs[index[k]] = c.clone();
                }
                row.extend(outs);
                row.push(match r {
                    Ok(_) => Cell::Empty,
                    Err(e) => Cell::Text(e.to_string()),
                });
                row
            })
            .collect();
        Table { columns, rows }
    }

    /// the position of column `name`.
    pub fn column(&self, name: &str) -> Option<usize> {
        self.columns.iter().position(|c| c == name)
    }

    /// the designs that failed.
    pub fn failures(&self) -> usize {
        let e = self.columns.len() - 1;
        self.rows.iter().filter(|r| r[e] != Cell::Empty).count()
    }

    /// the first error, if any.
    pub fn first_error(&self) -> Option<String> {
        let e = self.columns.len() - 1;
        self.rows
            .iter()
            .find(|r| r[e] != Cell::Empty)
            .map(|r| r[e].text())
    }

    /// the table as CSV text (a header line, then a line per design; quoted where needed).
    pub fn to_csv(&self) -> Result<String> {
        let mut w = csv::Writer::from_writer(Vec::new());
        let bad = |e: csv::Error| Error::invalid("sweep table", e, "a table CSV can hold");
        w.write_record(&self.columns).map_err(bad)?;
        for row in &self.rows {
            w.write_record(row.iter().map(Cell::text)).map_err(bad)?;
        }
        let bytes = w
            .into_inner()
            .map_err(|e| Error::invalid("sweep table", e, "a table CSV can hold"))?;
        String::from_utf8(bytes).map_err(|e| Error::invalid("sweep table", e, "UTF-8 text"))
    }
}
