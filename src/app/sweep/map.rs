//! the design map of a sweep: a column of its table as a heat map over two swept inputs
//! (`--plot X,Y,Z`).

use std::path::Path;

use super::spec::{Spacing, Sweep};
use super::table::Table;
use crate::error::{Error, Result};
use crate::plot::{GridMap, Scale};

/// `X,Y,Z` of `--plot`: two swept inputs and a column, by name.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct MapSpec {
    /// the horizontal input (a dotted scene path).
    pub x: String,
    /// the vertical input.
    pub y: String,
    /// the column drawn.
    pub z: String,
}

impl MapSpec {
    /// parses `X,Y,Z`.
    pub fn parse(text: &str) -> Result<MapSpec> {
        let parts: Vec<&str> = text.split(',').map(str::trim).collect();
        match parts.as_slice() {
            [x, y, z] if !x.is_empty() && !y.is_empty() && !z.is_empty() => Ok(MapSpec {
                x: x.to_string(),
                y: y.to_string(),
                z: z.to_string(),
            }),
            _ => Err(Error::invalid(
                "--plot",
                text,
                "X,Y,Z: two swept inputs and a column, e.g. \
                 coating.thickness,coating.youngs_modulus,peak_pressure",
            )),
        }
    }
}

/// draws `spec.z` of `table` over the swept inputs `spec.x` and `spec.y` of `sweep` into
/// `svg`; every other swept input must have one value (a map is a plane of the product).
pub fn write_design_map(sweep: &Sweep, table: &Table, spec: &MapSpec, svg: &Path) -> Result<()> {
    let axes = sweep.axes();
    let names = || {
        axes.iter()
            .map(|a| a.path.as_str())
            .collect::<Vec<_>>()
            .join(", ")
    };
    let axis = |name: &str| {
        axes.iter().position(|a| a.path == name).ok_or_else(|| {
            Error::invalid(
                "--plot",
                name,
                &format!("a swept input of this sweep ({})", names()),
            )
        })
    };
    let (ix, iy) = (axis(&spec.x)?, axis(&spec.y)?);
    if ix == iy {
        return Err(Error::invalid(
            "--plot",
            &spec.x,
            "two different swept inputs",
        ));
    }
    if let Some(a) = axes
        .iter()
        .enumerate()
        .find(|(i, a)| *i != ix && *i != iy && a.values.len() > 1)
    {
        return Err(Error::invalid(
            "--plot",
            format!("{},{},{}", spec.x, spec.y, spec.z),
            &format!(
                "a map over a plane of the sweep: {} has {} values (give it one, or sweep \
                 only the two mapped inputs)",
                a.1.path,
                a.1.values.len()
            ),
        ));
    }
    let numbers = |i: usize| {
        axes[i].numbers().ok_or_else(|| {
            Error::invalid("--plot", &axes[i].path, "a swept input with numeric values")
        })
    };
    let (xs, ys) = (numbers(ix)?, numbers(iy)?);
    let zc = table.column(&spec.z).ok_or_else(|| {
        Error::invalid(
            "--plot",
            &spec.z,
            &format!("a column of the table ({})", table.columns.join(", ")),
        )
    })?;
    let mut values = vec![vec![None; xs.len()]; ys.len()];
    let dc = table.column("design").unwrap_or(0);
    for row in &table.rows {
        let Some(d) = row[dc].number() else { continue };
        let idx = sweep.indices(d as usize);
        values[idx[iy]][idx[ix]] = row[zc].number();
    }
    if values.iter().flatten().all(Option::is_none)
        && table
            .rows
            .iter()
            .any(|r| !matches!(r[zc], super::Cell::Empty))
    {
        return Err(Error::invalid("--plot", &spec.z, "a column of numbers"));
    }
    let scale = |i: usize, v: &[f64]| {
        if axes[i].spacing == Spacing::Log || (axes[i].spacing == Spacing::List && log_like(v)) {
            Scale::Log10
        } else {
            Scale::Linear
        }
    };
    let title = format!("{} over {} and {}", spec.z, spec.x, spec.y);
    GridMap {
        title: &title,
        x_label: &spec.x,
        y_label: &spec.y,
        x_scale: scale(ix, &xs),
        y_scale: scale(iy, &ys),
        values,
        xs,
        ys,
    }
    .write_svg(svg)
}

/// a listed axis drawn in log10: positive values spanning more than a decade.
fn log_like(v: &[f64]) -> bool {
    let (lo, hi) = v
        .iter()
        .fold((f64::INFINITY, 0.0f64), |(a, b), &x| (a.min(x), b.max(x)));
    lo > 0.0 && hi / lo > 10.0
}
