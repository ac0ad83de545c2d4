//! the sweep file: a scene whose values may be ranges or lists, and the Cartesian product of
//! those axes.
//!
//! a value of the scene becomes an axis when it is written as
//! * a range, `{ from = 1e-6, to = 1e-4, steps = 30, spacing = "log" }` (`spacing` is
//!   `"linear"`, the default, or `"log"`; `steps` points from `from` to `to`, both included);
//! * a list, `[0.2, 0.25, 0.3]` or `{ values = ["soft", "stiff"] }` (numbers, strings or
//!   booleans).
//!
//! the axes are taken in the order the file writes them, and the designs are numbered in the
//! order of nested loops written in that order: the last axis varies fastest.

use std::path::Path;

use toml::{Table, Value};

use crate::error::{Error, Result};
use crate::scene::{parse_scene, solve_scene, Scene, SceneResult};

/// the most designs one sweep may hold.
pub const MAX_DESIGNS: usize = 1_000_000_000_000;

/// the most points one axis may hold.
pub const MAX_STEPS: i64 = 1_000_000;

/// how an axis was written.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Spacing {
    /// `from`, `to`, `steps` equally spaced.
    Linear,
    /// `from`, `to`, `steps` equally spaced in the logarithm.
    Log,
    /// an explicit list.
    List,
}

/// one swept value of the scene.
#[derive(Debug, Clone, PartialEq)]
pub struct Axis {
    /// the dotted scene path, such as `coating.thickness`.
    pub path: String,
    /// its values, in order.
    pub values: Vec<Value>,
    /// how they were written.
    pub spacing: Spacing,
}

impl Axis {
    /// the values as numbers, `None` when one is not a number.
    pub fn numbers(&self) -> Option<Vec<f64>> {
        self.values.iter().map(number).collect()
    }
}

/// a number of the file (integer or float) as `f64`.
pub fn number(v: &Value) -> Option<f64> {
    match v {
        Value::Float(f) => Some(*f),
        Value::Integer(i) => Some(*i as f64),
        _ => None,
    }
}

/// a parsed sweep: the scene with each axis at its first value, and the axes.
#[derive(Debug, Clone)]
pub struct Sweep {
    base: Table,
    axes: Vec<Axis>,
    len: usize,
}

fn join(prefix: &str, key: &str) -> String {
    if prefix.is_empty() {
        key.to_string()
    } else {
        format!("{prefix}.{key}")
    }
}

/// a range or list table: `from`/`to`/`steps`/`spacing`, or `values` alone.
fn is_axis_table(t: &Table) -> bool {
    t.contains_key("from") || (t.len() == 1 && t.contains_key("values"))
}

fn scalar(path: &str, v: &Value) -> Result<Value> {
    match v {
        Value::Float(f) if !f.is_finite() => Err(Error::invalid(
            path,
            f,
            "finite numbers (or strings, booleans)",
        )),
        Value::Float(_) | Value::Integer(_) | Value::String(_) | Value::Boolean(_) => Ok(v.clone()),
        other => Err(Error::invalid(
            path,
            other,
            "a list of numbers, strings or booleans",
        )),
    }
}

fn list(path: &str, items: &[Value]) -> Result<Axis> {
    if items.is_empty() {
        return Err(Error::invalid(path, "[]", "a list of at least one value"));
    }
    if items.len() as i64 > MAX_STEPS {
        return Err(Error::invalid(
            path,
            format!("a list of {} values", items.len()),
            &format!("at most {MAX_STEPS} values on one axis"),
        ));
    }
    let values = items
        .iter()
        .enumerate()
        .map(|(i, v)| scalar(&format!("{path}[{i}]"), v))
        .collect::<Result<Vec<_>>>()?;
    Ok(Axis {
        path: path.to_string(),
        values,
        spacing: Spacing::List,
    })
}

fn range(path: &str, t: &Table) -> Result<Axis> {
    if let Some(v) = t.get("values") {
        return match v {
            Value::Array(items) => list(&format!("{path}.values"), items).map(|a| Axis {
                path: path.to_string(),
                ..a
            }),
            other => Err(Error::invalid(
                &format!("{path}.values"),
                other,
                "a list of values",
            )),
        };
    }
    for key in t.keys() {
        if !["from", "to", "steps", "spacing"].contains(&key.as_str()) {
            return Err(Error::invalid(
                &format!("{path}.{key}"),
                &t[key],
                "no such key: a range is { from, to, steps, spacing = \"linear\" | \"log\" }, a \
                 list is [ ... ] or { values = [ ... ] }",
            ));
        }
    }
    let end = |key: &str| -> Result<f64> {
        let field = format!("{path}.{key}");
        match t.get(key) {
            Some(v) => match number(v) {
                Some(x) if x.is_finite() => Ok(x),
                _ => Err(Error::invalid(&field, v, "a finite number")),
            },
            None => Err(Error::invalid(&field, "(missing)", "a finite number")),
        }
    };
    let (from, to) = (end("from")?, end("to")?);
    let steps_field = format!("{path}.steps");
    let steps = match t.get("steps") {
        Some(Value::Integer(n)) if (1..=MAX_STEPS).contains(n) => *n as usize,
        Some(v) => {
            return Err(Error::invalid(
                &steps_field,
                v,
                &format!("a whole number from 1 to {MAX_STEPS}"),
            ))
        }
        None => {
            return Err(Error::invalid(
                &steps_field,
                "(missing)",
                &format!("a whole number from 1 to {MAX_STEPS}"),
            ))
        }
    };
    let spacing = match t.get("spacing") {
        None => Spacing::Linear,
        Some(Value::String(s)) if s == "linear" => Spacing::Linear,
        Some(Value::String(s)) if s == "log" => Spacing::Log,
        Some(v) => {
            return Err(Error::invalid(
                &format!("{path}.spacing"),
                v,
                "\"linear\" or \"log\"",
            ))
        }
    };
    if steps == 1 && from != to {
        return Err(Error::invalid(
            &steps_field,
            1,
            &format!("at least 2 steps from {from:e} to {to:e} (one step is from = to)"),
        ));
    }
    let values: Vec<f64> = match spacing {
        Spacing::Log => {
            if !(from > 0.0 && to > 0.0) {
                let (field, v) = if from > 0.0 {
                    ("to", to)
                } else {
                    ("from", from)
                };
                return Err(Error::invalid(
                    &format!("{path}.{field}"),
                    v,
                    "a number > 0 for spacing = \"log\"",
                ));
            }
            let (l0, l1) = (from.log10(), to.log10());
            (0..steps)
                .map(|k| match k {
                    0 => from,
                    k if k + 1 == steps => to,
                    k => 10f64.powf(l0 + (l1 - l0) * k as f64 / (steps - 1) as f64),
                })
                .collect()
        }
        _ => (0..steps)
            .map(|k| match k {
                0 => from,
                k if k + 1 == steps => to,
                k => from + (to - from) * k as f64 / (steps - 1) as f64,
            })
            .collect(),
    };
    Ok(Axis {
        path: path.to_string(),
        values: values.into_iter().map(Value::Float).collect(),
        spacing,
    })
}

/// finds the axes of `table` (depth first, in file order), setting each to its first value.
fn collect(table: &mut Table, prefix: &str, axes: &mut Vec<Axis>) -> Result<()> {
    for (key, v) in table.iter_mut() {
        let path = join(prefix, key);
        let axis = match v {
            Value::Array(items) => Some(list(&path, items)?),
            Value::Table(t) if is_axis_table(t) => Some(range(&path, t)?),
            Value::Table(t) => {
                collect(t, &path, axes)?;
                None
            }
            _ => None,
        };
        if let Some(a) = axis {
            *v = a.values[0].clone();
            axes.push(a);
        }
    }
    Ok(())
}

impl Sweep {
    /// parses a sweep file; refuses malformed ranges, naming the key, and sweeps of more than
    /// [`MAX_DESIGNS`] designs. The scene itself is checked design by design ([`Self::scene`]).
    pub fn parse(text: &str) -> Result<Sweep> {
        let base: Table = text.parse().map_err(|e: toml::de::Error| {
            Error::invalid(
                "sweep",
                e.message().replace('`', ""),
                "a TOML scene whose values may be ranges { from, to, steps, spacing } or lists",
            )
        })?;
        Self::from_table(base)
    }

    /// [`Self::parse`] of a sweep already read into a TOML table (a Python dict arrives so).
    pub fn from_table(mut base: Table) -> Result<Sweep> {
        if base.is_empty() {
            return Err(Error::invalid(
                "sweep",
                "(empty)",
                "a scene: bodies, [load] and optional [solver], [output]",
            ));
        }
        let mut axes = Vec::new();
        collect(&mut base, "", &mut axes)?;
        let len = axes.iter().try_fold(1usize, |n, a| {
            n.checked_mul(a.values.len()).filter(|&n| n <= MAX_DESIGNS)
        });
        let len = len.ok_or_else(|| Error::TooLarge {
            field: "sweep".into(),
            value: axes
                .iter()
                .map(|a| format!("{} ({})", a.path, a.values.len()))
                .collect::<Vec<_>>()
                .join(" x "),
            detail: format!("at most {MAX_DESIGNS:e} designs in one sweep"),
        })?;
        Ok(Sweep { base, axes, len })
    }

    /// the axes, in product order (the last varies fastest).
    pub fn axes(&self) -> &[Axis] {
        &self.axes
    }

    /// the number of designs.
    pub fn len(&self) -> usize {
        self.len
    }

    /// true when the sweep has no design (never: a sweep without axes has one).
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// the index of each axis's value in design `design` (`< len()`).
    pub fn indices(&self, design: usize) -> Vec<usize> {
        let mut rest = design;
        let mut out = vec![0; self.axes.len()];
        for (i, a) in self.axes.iter().enumerate().rev() {
            out[i] = rest % a.values.len();
            rest /= a.values.len();
        }
        out
    }

    /// the swept values of design `design`, one per axis.
    pub fn values(&self, design: usize) -> Vec<&Value> {
        self.indices(design)
            .into_iter()
            .zip(&self.axes)
            .map(|(i, a)| &a.values[i])
            .collect()
    }

    /// the scene text of design `design`.
    pub fn scene_text(&self, design: usize) -> Result<String> {
        if design >= self.len {
            return Err(Error::invalid(
                "design",
                design,
                &format!("a design number from 0 to {}", self.len - 1),
            ));
        }
        let mut t = self.base.clone();
        for (a, v) in self.axes.iter().zip(self.values(design)) {
            set(&mut t, &a.path, v.clone());
        }
        toml::to_string(&t).map_err(|e| Error::invalid("sweep", e, "a scene TOML can write"))
    }

    /// the validated scene of design `design`.
    pub fn scene(&self, design: usize) -> Result<Scene> {
        parse_scene(&self.scene_text(design)?)
    }

    /// solves design `design` as `solve` solves a scene (its figures, when the scene asks
    /// for them, go to `out_dir` named `<stem>-<design>`), with the spinners hidden; a panic
    /// of the solve is caught and reported as an error of this design.
    pub fn solve(&self, design: usize, out_dir: &Path, stem: &str) -> Result<SceneResult> {
        let run = || {
            crate::app::progress::quietly(|| {
                let scene = self.scene(design)?;
                solve_scene(&scene, out_dir, &format!("{stem}-{design}"))
            })
        };
        std::panic::catch_unwind(std::panic::AssertUnwindSafe(run)).unwrap_or_else(|p| {
            let what = p
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| p.downcast_ref::<String>().cloned())
                .unwrap_or_default();
            Err(Error::not_converged(
                "design",
                format!("internal error (please report it): {what}"),
            ))
        })
    }
}

/// sets the dotted `path` of `t` to `v` (the path exists: it was found there).
fn set(t: &mut Table, path: &str, v: Value) {
    let mut parts = path.split('.').peekable();
    let mut cur = t;
    while let Some(p) = parts.next() {
        if parts.peek().is_none() {
            cur.insert(p.to_string(), v);
            return;
        }
        match cur.get_mut(p) {
            Some(Value::Table(next)) => cur = next,
            _ => return,
        }
    }
}
