//! influence coefficients of a pair on a grid, and the convolution operators built from them.
//!
//! each elastic body contributes the closed-form coefficients of the homogeneous half-space of
//! its surface material ([`super::closed_form`]) plus, when coated, the cell integrals of its
//! layered remainder (the radial functions of [`super::radial`], by the sub-cell Gauss rule
//! [`super::radial::cell_quadrature`]):
//! $$ c_{zz} = \iint R_N, \quad c_{xx} = \iint (R_0 - R_2\cos2\theta), \quad
//!    c_{yy} = \iint (R_0 + R_2\cos2\theta), \quad c_{xy} = -\iint R_2\sin2\theta, $$
//! $\theta$ the angle of the field point seen from the source point. The pair's coefficient is
//! the sum over its two bodies (identical bodies: twice one body's). By symmetry only lags
//! $l_x, l_y \ge 0$ are computed ($c_{zz}, c_{xx}, c_{yy}$ even in each lag, $c_{xy}$ odd).

use realfft::num_complex::Complex;

use super::closed_form::homogeneous_cell;
use super::convolution::{padded_by_lag, Convolver, FftPlanner};
use super::grid::Grid;
use super::radial::{cell_quadrature, RadialTable};
use super::response::{Component, SurfaceBody, SurfacePair};

/// the layered remainder of one coated body: radial tables and the body's weight in the pair.
#[derive(Debug, Clone)]
struct Remainder {
    thickness: f64,
    weight: f64,
    normal: RadialTable,
    mean: RadialTable,
    deviatoric: RadialTable,
}

impl Remainder {
    fn of(body: &SurfaceBody, weight: f64, r_max: f64) -> Option<Self> {
        let (thickness, _) = body.coating()?;
        let table = |c: Component, order: u32| {
            RadialTable::build(&|b: f64| body.correction(c, b), order, thickness, r_max)
        };
        Some(Remainder {
            thickness,
            weight,
            normal: table(Component::Normal, 0),
            mean: table(Component::TangentialMean, 0),
            deviatoric: table(Component::TangentialDeviatoric, 2),
        })
    }

    /// the cell integrals $(c_{zz}, c_{xx}, c_{yy}, c_{xy})$ of the remainder.
    fn cell(&self, x: f64, y: f64, h: f64) -> [f64; 4] {
        let v = cell_quadrature(x, y, h, self.thickness, |u, v| {
            let r2 = u * u + v * v;
            let r = r2.sqrt();
            let n = self.normal.value(r);
            let m = self.mean.value(r);
            let (c2, s2) = if r2 > 0.0 {
                ((u * u - v * v) / r2, 2.0 * u * v / r2)
            } else {
                (0.0, 0.0)
            };
            let d = self.deviatoric.value(r);
            [n, m - d * c2, m + d * c2, -d * s2]
        });
        v.map(|c| c * self.weight)
    }
}

/// the parts of a pair's coefficients that do not depend on the grid: the homogeneous
/// half-spaces of the surface materials and the tabulated layered remainders, for grids up to
/// a largest distance. Built once, they serve a whole refinement sequence.
#[derive(Debug, Clone)]
pub struct PairTables {
    homogeneous: Vec<(f64, f64, f64)>,
    remainders: Vec<Remainder>,
    r_max: f64,
}

impl PairTables {
    /// the tables of `pair` for distances up to `r_max`.
    pub fn new(pair: &SurfacePair, r_max: f64) -> Self {
        let [a, b] = pair.bodies();
        let bodies: Vec<(&SurfaceBody, f64)> = if pair.is_identical() {
            vec![(a, 2.0)]
        } else {
            vec![(a, 1.0), (b, 1.0)]
        };
        let mut homogeneous = Vec::new();
        let mut remainders = Vec::new();
        for (body, weight) in bodies {
            if let Some((mu, nu)) = body.surface_material() {
                homogeneous.push((mu, nu, weight));
            }
            if let Some(r) = Remainder::of(body, weight, r_max) {
                remainders.push(r);
            }
        }
        PairTables {
            homogeneous,
            remainders,
            r_max,
        }
    }

    /// the largest distance tabulated.
    pub fn r_max(&self) -> f64 {
        self.r_max
    }
}

/// the largest distance between two cell centres of `grid`, plus a cell.
fn grid_extent(grid: &Grid) -> f64 {
    (grid.nx as f64 * grid.h).hypot(grid.ny as f64 * grid.h) + grid.h
}

/// the coefficients $(c_{zz}, c_{xx}, c_{yy}, c_{xy})$ of the tables on `grid` for the lag
/// $(l_x, l_y) \ge 0$, as a quadrant array (row-major, $n_y$ lags per row).
fn quadrant(tables: &PairTables, grid: &Grid) -> Vec<[f64; 4]> {
    let h = grid.h;
    let mut out = Vec::with_capacity(grid.nx * grid.ny);
    for i in 0..grid.nx {
        for j in 0..grid.ny {
            let (x, y) = (i as f64 * h, j as f64 * h);
            let mut c = [0.0; 4];
            for &(mu, nu, w) in &tables.homogeneous {
                let v = homogeneous_cell(mu, nu, x, y, h);
                for k in 0..4 {
                    c[k] += w * v[k];
                }
            }
            for r in &tables.remainders {
                let v = r.cell(x, y, h);
                for k in 0..4 {
                    c[k] += v[k];
                }
            }
            out.push(c);
        }
    }
    out
}

/// the coefficient of component `k` at any lag from the quadrant array (`odd`: $c_{xy}$).
fn by_lag(q: &[[f64; 4]], ny: usize, k: usize, odd: bool) -> impl Fn(i64, i64) -> f64 + '_ {
    move |li, lj| {
        let v = q[li.unsigned_abs() as usize * ny + lj.unsigned_abs() as usize][k];
        if odd {
            (li.signum() * lj.signum()) as f64 * v
        } else {
            v
        }
    }
}

/// the influence coefficients of a pair on a grid, $(c_{zz}, c_{xx}, c_{yy}, c_{xy})$ at lag
/// $(l_x, l_y)$: the relative displacement at a cell centre per unit uniform traction on the
/// cell $(l_x, l_y)$ cells away (towards negative lags).
#[derive(Debug, Clone)]
pub struct InfluenceCoefficients {
    grid: Grid,
    quadrant: Vec<[f64; 4]>,
}

impl InfluenceCoefficients {
    /// computes the coefficients of `pair` for every lag of `grid`.
    pub fn new(pair: &SurfacePair, grid: &Grid) -> Self {
        let tables = PairTables::new(pair, grid_extent(grid));
        InfluenceCoefficients {
            grid: *grid,
            quadrant: quadrant(&tables, grid),
        }
    }

    /// the coefficients from prebuilt tables (which must reach the grid's extent: a shorter
    /// table is rebuilt).
    pub fn from_tables(tables: &PairTables, pair: &SurfacePair, grid: &Grid) -> Self {
        if tables.r_max < grid_extent(grid) {
            return Self::new(pair, grid);
        }
        InfluenceCoefficients {
            grid: *grid,
            quadrant: quadrant(tables, grid),
        }
    }

    /// $(c_{zz}, c_{xx}, c_{yy}, c_{xy})$ at lag $(l_x, l_y)$, $|l_x| < n_x$, $|l_y| < n_y$.
    pub fn at(&self, lx: i64, ly: i64) -> [f64; 4] {
        let ny = self.grid.ny;
        let v = self.quadrant[lx.unsigned_abs() as usize * ny + ly.unsigned_abs() as usize];
        [v[0], v[1], v[2], (lx.signum() * ly.signum()) as f64 * v[3]]
    }

    /// the grid.
    pub fn grid(&self) -> &Grid {
        &self.grid
    }
}

/// $u = C p$ for normal tractions: the pair's normal compliance on a grid, by DC-FFT.
pub struct NormalOperator {
    conv: Convolver,
    spectrum: Vec<Complex<f64>>,
    work: Vec<Complex<f64>>,
    self_coefficient: f64,
}

impl std::fmt::Debug for NormalOperator {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "NormalOperator({:?})", self.conv)
    }
}

impl NormalOperator {
    /// builds the operator from the coefficients.
    pub fn new(coefficients: &InfluenceCoefficients, planner: &mut FftPlanner) -> Self {
        let g = coefficients.grid;
        let mut conv = Convolver::new(planner, g.nx, g.ny);
        let padded = padded_by_lag(g.nx, g.ny, by_lag(&coefficients.quadrant, g.ny, 0, false));
        let spectrum = conv.forward_padded(&padded);
        let work = vec![Complex::new(0.0, 0.0); conv.spectrum_len()];
        NormalOperator {
            conv,
            spectrum,
            work,
            self_coefficient: coefficients.quadrant[0][0],
        }
    }

    /// $u = Cp$ (both $n_x n_y$ long, row-major).
    pub fn apply(&mut self, p: &[f64], u: &mut [f64]) {
        self.conv.forward(p, &mut self.work);
        for (w, s) in self.work.iter_mut().zip(&self.spectrum) {
            *w *= s;
        }
        self.conv.inverse(&mut self.work, u);
    }

    /// the self-influence $c_{zz}(0, 0)$.
    pub fn self_coefficient(&self) -> f64 {
        self.self_coefficient
    }
}

/// $(u_x, u_y) = C(q_x, q_y)$ for shear tractions, by DC-FFT.
pub struct TangentialOperator {
    conv: Convolver,
    xx: Vec<Complex<f64>>,
    yy: Vec<Complex<f64>>,
    xy: Vec<Complex<f64>>,
    work_x: Vec<Complex<f64>>,
    work_y: Vec<Complex<f64>>,
    self_coefficient: f64,
    /// the inverse symbol $[s_{xx}, s_{xy}, s_{yy}]$ per frequency, built on first use.
    inverse: Vec<[f64; 3]>,
}

impl std::fmt::Debug for TangentialOperator {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "TangentialOperator({:?})", self.conv)
    }
}

impl TangentialOperator {
    /// builds the operator from the coefficients.
    pub fn new(coefficients: &InfluenceCoefficients, planner: &mut FftPlanner) -> Self {
        let g = coefficients.grid;
        let q = &coefficients.quadrant;
        let mut conv = Convolver::new(planner, g.nx, g.ny);
        let mut spectrum = |k: usize, odd: bool| {
            let padded = padded_by_lag(g.nx, g.ny, by_lag(q, g.ny, k, odd));
            conv.forward_padded(&padded)
        };
        let xx = spectrum(1, false);
        let yy = spectrum(2, false);
        let xy = spectrum(3, true);
        let n = conv.spectrum_len();
        TangentialOperator {
            conv,
            xx,
            yy,
            xy,
            work_x: vec![Complex::new(0.0, 0.0); n],
            work_y: vec![Complex::new(0.0, 0.0); n],
            self_coefficient: q[0][1],
            inverse: Vec::new(),
        }
    }

    /// $u = Cq$ for the two components.
    pub fn apply(&mut self, qx: &[f64], qy: &[f64], ux: &mut [f64], uy: &mut [f64]) {
        self.conv.forward(qx, &mut self.work_x);
        self.conv.forward(qy, &mut self.work_y);
        for k in 0..self.work_x.len() {
            let (a, b) = (self.work_x[k], self.work_y[k]);
            self.work_x[k] = self.xx[k] * a + self.xy[k] * b;
            self.work_y[k] = self.xy[k] * a + self.yy[k] * b;
        }
        self.conv.inverse(&mut self.work_x, ux);
        self.conv.inverse(&mut self.work_y, uy);
    }

    /// the self-influence $c_{xx}(0, 0)$.
    pub fn self_coefficient(&self) -> f64 {
        self.self_coefficient
    }

    /// $z = \mathcal C^{-1}r$ with $\mathcal C$ the padded circulant (the preconditioner of
    /// [`super::pcg`]): each frequency's $2\times2$ symbol inverted, eigenvalues raised to at
    /// least $0.05\,c_{\rm self}$ (the truncated kernel's circulant has a few slightly negative
    /// eigenvalues at high frequencies, about $-10^{-2}c_{\rm self}$; the mean eigenvalue is
    /// $c_{\rm self}$).
    pub fn apply_inverse(&mut self, rx: &[f64], ry: &[f64], zx: &mut [f64], zy: &mut [f64]) {
        if self.inverse.is_empty() {
            let floor = 0.05 * self.self_coefficient;
            self.inverse = (0..self.xx.len())
                .map(|k| {
                    let (a, b, c) = (self.xx[k].re, self.xy[k].re, self.yy[k].re);
                    let mean = 0.5 * (a + c);
                    let rad = (0.25 * (a - c) * (a - c) + b * b).sqrt();
                    let (l1, l2) = ((mean + rad).max(floor), (mean - rad).max(floor));
                    // A = mean I + rad (v v^T - w w^T) with v, w the eigenvectors, so
                    // A^{-1} = (1/l1 + 1/l2)/2 I + (1/l1 - 1/l2)/2 (A - mean I)/rad
                    let (i1, i2) = (1.0 / l1, 1.0 / l2);
                    let (p, m) = (0.5 * (i1 + i2), 0.5 * (i1 - i2));
                    if rad > 0.0 {
                        let w = m / rad;
                        [p + w * (a - mean), w * b, p + w * (c - mean)]
                    } else {
                        [p, 0.0, p]
                    }
                })
                .collect();
        }
        self.conv.forward(rx, &mut self.work_x);
        self.conv.forward(ry, &mut self.work_y);
        for k in 0..self.work_x.len() {
            let (a, b) = (self.work_x[k], self.work_y[k]);
            let [sxx, sxy, syy] = self.inverse[k];
            self.work_x[k] = a * sxx + b * sxy;
            self.work_y[k] = a * sxy + b * syy;
        }
        self.conv.inverse(&mut self.work_x, zx);
        self.conv.inverse(&mut self.work_y, zy);
    }

    /// an upper bound of the operator's largest eigenvalue: the largest eigenvalue of the
    /// padded circulant's $2\times2$ symbols (the grid operator is its restriction).
    pub fn eigenvalue_bound(&self) -> f64 {
        (0..self.xx.len())
            .map(|k| {
                let (a, b, c) = (self.xx[k].re, self.xy[k].re, self.yy[k].re);
                0.5 * (a + c) + (0.25 * (a - c) * (a - c) + b * b).sqrt()
            })
            .fold(0.0, f64::max)
    }
}
