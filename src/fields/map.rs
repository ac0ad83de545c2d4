//! maps of a derived quantity over a vertical plane through the contact centre: the $r$-$z$
//! plane ($y = 0$, $x = r \ge 0$, for an axisymmetric load) or the $x$-$z$ plane ($y = 0$,
//! $x$ of either sign, for a tangential load along $x$).
//!
//! every row of a map is one depth, evaluated with one set of Poisson tables for the layered
//! part ([`StressField::stresses_at_depth`]); a row at the interface depth belongs to the
//! coating. The heat map (SVG) and the CSV are written by `crate::plot::write_heat_map`, so
//! that this module needs no plotting crate.

use crate::error::{Error, Result};

use std::f64::consts::PI;

use super::invariants::Quantity;
use super::stress::{finish, StressField};

/// a quantity on a grid of the vertical plane $y = 0$: `values[i][j]` at depth `depths[i]` and
/// horizontal position `xs[j]` (lengths over $a$, values in the traction's unit).
#[derive(Debug, Clone, PartialEq)]
pub struct Map {
    /// the quantity.
    pub quantity: Quantity,
    /// horizontal positions $x/a$.
    pub xs: Vec<f64>,
    /// depths $z/a$.
    pub depths: Vec<f64>,
    /// the values, one row per depth.
    pub values: Vec<Vec<f64>>,
    /// the interface depth $H/a$ (`None` without an interface).
    pub interface: Option<f64>,
}

/// `n` equally spaced points on `[a, b]` (`n >= 2`); a range symmetric about 0 gives points
/// that are exact negatives of each other.
fn linspace(a: f64, b: f64, n: usize) -> Vec<f64> {
    let m = (n - 1) as f64;
    if a == -b {
        return (0..n).map(|k| b * (2.0 * k as f64 - m) / m).collect();
    }
    (0..n).map(|k| a + (b - a) * k as f64 / m).collect()
}

/// the map of `quantity` on the plane $y = 0$ over $x \in$ `x_range`, $z \in$ `depth_range`
/// with `nx` $\times$ `nz` points (both at least 2). Refused: ranges outside the field
/// (depths below 0, $|x|$ beyond its reach, a rigid base below the coating) or non-finite.
pub fn map(
    field: &StressField,
    quantity: Quantity,
    x_range: (f64, f64),
    depth_range: (f64, f64),
    nx: usize,
    nz: usize,
) -> Result<Map> {
    let mut m = maps(field, &[quantity], x_range, depth_range, nx, nz)?;
    Ok(m.swap_remove(0))
}

/// the maps of several `quantities` on one grid ([`map`]): the stresses of each point are
/// computed once, and the ten sums of $r/a = |x|$ serve $x$ and $-x$ (the polar angles 0
/// and $\pi$ of one circle).
pub fn maps(
    field: &StressField,
    quantities: &[Quantity],
    x_range: (f64, f64),
    depth_range: (f64, f64),
    nx: usize,
    nz: usize,
) -> Result<Vec<Map>> {
    if nx < 2 || nz < 2 {
        return Err(Error::invalid(
            "map points",
            format!("{nx} x {nz}"),
            "at least 2 in each direction",
        ));
    }
    if quantities.is_empty() {
        return Err(Error::invalid(
            "map quantities",
            "none",
            "at least one quantity",
        ));
    }
    let ok = |r: (f64, f64)| r.0.is_finite() && r.1.is_finite() && r.1 > r.0;
    if !ok(x_range) {
        return Err(Error::invalid(
            "x range",
            format!("{:?}", x_range),
            "finite, increasing",
        ));
    }
    if !ok(depth_range) || depth_range.0 < 0.0 {
        return Err(Error::invalid(
            "depth range",
            format!("{:?}", depth_range),
            "finite, increasing, from z/a >= 0",
        ));
    }
    let xs = linspace(x_range.0, x_range.1, nx);
    let depths = linspace(depth_range.0, depth_range.1, nz);
    let mut values = vec![Vec::with_capacity(nz); quantities.len()];
    for &z in &depths {
        let region = field.region_of(z);
        for &x in &xs {
            field.check_point(region, x.abs(), z)?;
        }
        let slice = field.at_depth(region, z)?;
        let mut rows = vec![Vec::with_capacity(nx); quantities.len()];
        let mut known: Vec<(f64, [f64; 10])> = Vec::new();
        for &x in &xs {
            let rho = x.abs();
            let sums = match known.iter().find(|(r, _)| *r == rho) {
                Some((_, s)) => *s,
                None => {
                    let s = slice.sums(rho)?;
                    known.push((rho, s));
                    s
                }
            };
            let s = finish(sums, if x < 0.0 { PI } else { 0.0 })?;
            for (row, q) in rows.iter_mut().zip(quantities) {
                row.push(q.of(&s));
            }
        }
        for (v, row) in values.iter_mut().zip(rows) {
            v.push(row);
        }
    }
    Ok(quantities
        .iter()
        .zip(values)
        .map(|(&quantity, values)| Map {
            quantity,
            xs: xs.clone(),
            depths: depths.clone(),
            values,
            interface: field.layer_depth(),
        })
        .collect())
}

impl Map {
    /// the largest value and its $(x, z)$.
    pub fn max(&self) -> (f64, f64, f64) {
        let mut best = (f64::NEG_INFINITY, 0.0, 0.0);
        for (z, row) in self.depths.iter().zip(&self.values) {
            for (x, v) in self.xs.iter().zip(row) {
                if *v > best.0 {
                    best = (*v, *x, *z);
                }
            }
        }
        best
    }
}
