//! the surface grid: $n_x \times n_y$ square cells of side $h$, piecewise-constant tractions,
//! displacements collocated at the cell centres.

use crate::error::{Error, Result};

/// a uniform grid of square cells; cell $(i, j)$ ($i$ along $x$, row-major with $j$ fastest)
/// has its centre at $(x_0 + ih, y_0 + jh)$.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Grid {
    /// cells along $x$.
    pub nx: usize,
    /// cells along $y$.
    pub ny: usize,
    /// cell side $h$.
    pub h: f64,
    /// centre of cell $(0, 0)$.
    pub x0: f64,
    /// centre of cell $(0, 0)$.
    pub y0: f64,
}

/// the largest number of cells along one side.
pub const MAX_CELLS: usize = 4096;

impl Grid {
    /// `n` x `n` cells covering the square $[-L, L]^2$ centred on the origin ($h = 2L/n$;
    /// even `n` puts a cell corner, odd `n` a cell centre at the origin).
    pub fn centred(n: usize, half_width: f64) -> Result<Self> {
        Self::shifted(n, half_width, 0.0, 0.0)
    }

    /// [`Grid::centred`] moved by $(s_x h, s_y h)$, $|s| \le 1/2$ (for offset studies).
    pub fn shifted(n: usize, half_width: f64, sx: f64, sy: f64) -> Result<Self> {
        if !(2..=MAX_CELLS).contains(&n) {
            return Err(Error::invalid(
                "cells",
                n,
                &format!("a number of cells per side in [2, {MAX_CELLS}]"),
            ));
        }
        if !(half_width.is_finite() && half_width > 0.0) {
            return Err(Error::invalid(
                "half_width",
                half_width,
                "a finite length > 0",
            ));
        }
        for (name, s) in [("shift_x", sx), ("shift_y", sy)] {
            if !(s.is_finite() && s.abs() <= 0.5) {
                return Err(Error::invalid(
                    name,
                    s,
                    "a fraction of a cell in [-1/2, 1/2]",
                ));
            }
        }
        let h = 2.0 * half_width / n as f64;
        let c = -half_width + 0.5 * h;
        Ok(Grid {
            nx: n,
            ny: n,
            h,
            x0: c + sx * h,
            y0: c + sy * h,
        })
    }

    /// number of cells.
    pub fn len(&self) -> usize {
        self.nx * self.ny
    }

    /// true for a grid without cells (never, by construction).
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// cell area $h^2$.
    pub fn cell_area(&self) -> f64 {
        self.h * self.h
    }

    /// centre of cell `k` (row-major index).
    pub fn centre(&self, k: usize) -> (f64, f64) {
        let (i, j) = (k / self.ny, k % self.ny);
        (self.x0 + i as f64 * self.h, self.y0 + j as f64 * self.h)
    }

    /// the centres of all cells, row-major.
    pub fn centres(&self) -> impl Iterator<Item = (f64, f64)> + '_ {
        (0..self.len()).map(|k| self.centre(k))
    }

    /// bilinear interpolation of the cell-centre field `values` of this grid at the cell
    /// centres of `to` (zero beyond this grid's outermost centres).
    pub fn interpolate(&self, values: &[f64], to: &Grid) -> Vec<f64> {
        let at = |i: i64, j: i64| -> f64 {
            if i < 0 || j < 0 || i >= self.nx as i64 || j >= self.ny as i64 {
                0.0
            } else {
                values[i as usize * self.ny + j as usize]
            }
        };
        to.centres()
            .map(|(x, y)| {
                let (u, v) = ((x - self.x0) / self.h, (y - self.y0) / self.h);
                let (i, j) = (u.floor(), v.floor());
                let (fu, fv) = (u - i, v - j);
                let (i, j) = (i as i64, j as i64);
                (1.0 - fu) * ((1.0 - fv) * at(i, j) + fv * at(i, j + 1))
                    + fu * ((1.0 - fv) * at(i + 1, j) + fv * at(i + 1, j + 1))
            })
            .collect()
    }

    /// true when cell `k` touches the grid's border.
    pub fn on_border(&self, k: usize) -> bool {
        let (i, j) = (k / self.ny, k % self.ny);
        i == 0 || j == 0 || i + 1 == self.nx || j + 1 == self.ny
    }
}
