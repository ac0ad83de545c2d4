//! maps of a derived quantity over a vertical plane through the contact centre: the $r$-$z$
//! plane ($y = 0$, $x = r \ge 0$, for an axisymmetric load) or the $x$-$z$ plane ($y = 0$,
//! $x$ of either sign, for a tangential load along $x$).
//!
//! every row of a map is one depth, evaluated with one set of Poisson tables for the layered
//! part ([`StressField::stresses_at_depth`]); a row at the interface depth belongs to the
//! coating. The heat map (SVG) and the CSV are written by `crate::plot::write_heat_map`, so
//! that this module needs no plotting crate.

use crate::error::{Error, Result};

use super::invariants::Quantity;
use super::stress::StressField;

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

/// `n` equally spaced points on `[a, b]` (`n >= 2`).
fn linspace(a: f64, b: f64, n: usize) -> Vec<f64> {
    (0..n)
        .map(|k| a + (b - a) * k as f64 / (n - 1) as f64)
        .collect()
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
    if nx < 2 || nz < 2 {
        return Err(Error::invalid(
            "map points",
            format!("{nx} x {nz}"),
            "at least 2 in each direction",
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
    let points: Vec<(f64, f64)> = xs.iter().map(|&x| (x, 0.0)).collect();
    let values = depths
        .iter()
        .map(|&z| {
            let region = field.region_of(z);
            Ok(field
                .stresses_at_depth(region, z, &points)?
                .iter()
                .map(|s| quantity.of(s))
                .collect())
        })
        .collect::<Result<Vec<Vec<f64>>>>()?;
    Ok(Map {
        quantity,
        xs,
        depths,
        values,
        interface: field.layer_depth(),
    })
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
