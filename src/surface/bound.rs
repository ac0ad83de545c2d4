//! the friction bound of the exact micro-slip: cell averages of the axisymmetric normal
//! pressure of [`crate::normal`].
//!
//! for two identical bodies the normal and tangential problems uncouple exactly, so the pressure
//! under any tangential load is the frictionless one, axisymmetric and known from the Nystrom
//! solution to its own accuracy. Its Copson form $\hat p(\rho) = \sqrt{1-\rho^2}\,S(\rho^2)$
//! ($\hat p$ over the mean pressure, $\rho = r/a$) has $S$ smooth on $[0, 1]$:
//! $S(1) = -G'(1)/(2\int_0^1G)$, the limit of $\hat p/\sqrt{1-\rho^2}$. $S$ is tabulated by
//! Chebyshev interpolants (24th degree) on equal panels of $t = \rho^2$, their number doubled
//! until the table matches $\hat p$ between the nodes to $10^{-10}$ of $\max\hat p$ (the
//! pressure's own quadrature is good to about $10^{-12}$).
//!
//! the cell averages: a $4\times4$ Gauss rule on cells more than sixteen cells inside the edge;
//! on the others, for each $x$ the $y$-integral with $y = c\sin\phi$ ($c = \sqrt{1-x^2}$, which
//! makes $\sqrt{c^2-y^2}\,dy = c^2\cos^2\phi\,d\phi$ smooth) and the $x$-integral split where the
//! chord's end crosses the cell's sides, with $x = \cos\theta$ and
//! $\theta = \bar\theta + \Delta\sin(\pi v/2)$ on each piece (the crossing leaves a
//! $(\theta - \theta_c)^{3/2}$ end, which the sine map makes smooth); 16-point Gauss rules. So
//! $h^2\sum_i\bar p_i = \pi a^2$ (the load) to $10^{-14}$ (unit test, Hertz on 21..127 cells;
//! with 8 points and no sine map it was $10^{-8}$).

use crate::error::{Error, Result};
use crate::normal::NormalSolution;
use crate::transform::ChebSeries;

use super::grid::Grid;

/// the normal pressure of an axisymmetric solution over its mean pressure, as a function of
/// $\rho = r/a$, tabulated.
#[derive(Debug, Clone)]
pub struct PressureTable {
    /// Chebyshev interpolants of $S$ on `panels.len()` equal panels of $t \in [0, 1]$.
    panels: Vec<ChebSeries>,
}

/// Lobatto points per panel of the pressure table.
const NODES: usize = 24;

impl PressureTable {
    /// tabulates the pressure of `normal`.
    pub fn new(normal: &NormalSolution) -> Result<Self> {
        let s_at_one = -normal.dg.eval(1.0) / (2.0 * normal.copson_integral());
        let s = |t: f64| -> f64 {
            if t >= 1.0 {
                s_at_one
            } else {
                normal.pressure(t.sqrt()) / (1.0 - t).sqrt()
            }
        };
        let top = (0..=16)
            .map(|k| s(k as f64 / 16.0).abs())
            .fold(0.0f64, f64::max)
            .max(f64::MIN_POSITIVE);
        let mut count = 2;
        loop {
            let w = 1.0 / count as f64;
            let mut worst = 0.0f64;
            let panels: Vec<ChebSeries> = (0..count)
                .map(|k| {
                    let (a, b) = (k as f64 * w, (k + 1) as f64 * w);
                    let nodes = ChebSeries::lobatto_points(a, b, NODES);
                    let values: Vec<f64> = nodes.iter().map(|&t| s(t)).collect();
                    let c = ChebSeries::from_lobatto_values(a, b, &values);
                    // the interpolant at the midpoints between nodes, in the pressure itself
                    for p in nodes.windows(2) {
                        let t = 0.5 * (p[0] + p[1]);
                        worst = worst.max(((c.eval(t) - s(t)) * (1.0 - t).sqrt()).abs());
                    }
                    c
                })
                .collect();
            if worst <= 1e-10 * top {
                return Ok(PressureTable { panels });
            }
            if count >= 512 {
                return Err(Error::not_converged(
                    "pressure table",
                    format!(
                        "interpolation error {:.1e} of the peak on {count} panels",
                        worst / top
                    ),
                ));
            }
            count *= 2;
        }
    }

    /// $\hat p$ at $(x, y)$ in units of $a$ (0 outside the contact).
    pub fn at(&self, x: f64, y: f64) -> f64 {
        let t = x * x + y * y;
        if t >= 1.0 {
            0.0
        } else {
            (1.0 - t).sqrt() * self.shape(t)
        }
    }

    /// $\hat p/\sqrt{1-\rho^2}$ at $t = \rho^2$.
    fn shape(&self, t: f64) -> f64 {
        let t = t.clamp(0.0, 1.0);
        let m = self.panels.len();
        self.panels[((t * m as f64) as usize).min(m - 1)].eval(t)
    }

    /// $\int_{y_1}^{y_2}\hat p(x, y)\,dy$ (the chord's part inside the cell's $y$-range).
    fn column(&self, x: f64, y1: f64, y2: f64, phi_rule: &(Vec<f64>, Vec<f64>)) -> f64 {
        let c2 = 1.0 - x * x;
        if c2 <= 0.0 {
            return 0.0;
        }
        let c = c2.sqrt();
        let (p1, p2) = (
            (y1 / c).clamp(-1.0, 1.0).asin(),
            (y2 / c).clamp(-1.0, 1.0).asin(),
        );
        if p2 <= p1 {
            return 0.0;
        }
        let (g, w) = phi_rule;
        let (mid, half) = (0.5 * (p1 + p2), 0.5 * (p2 - p1));
        g.iter()
            .zip(w)
            .map(|(&u, &wu)| {
                let phi = mid + half * u;
                let (s, co) = phi.sin_cos();
                wu * c2 * co * co * self.shape(x * x + c2 * s * s)
            })
            .sum::<f64>()
            * half
    }

    /// the average of $\hat p$ over the square of side `h` centred at $(x, y)$ (units of $a$).
    pub fn cell_average(&self, x: f64, y: f64, h: f64) -> f64 {
        let (x1, x2, y1, y2) = (x - 0.5 * h, x + 0.5 * h, y - 0.5 * h, y + 0.5 * h);
        let near = |v: f64, lo: f64, hi: f64| {
            if v < lo {
                lo
            } else if v > hi {
                hi
            } else {
                v
            }
        };
        // nearest point of the cell to the centre, and farthest corner
        let (nx, ny) = (near(0.0, x1, x2), near(0.0, y1, y2));
        if nx * nx + ny * ny >= 1.0 {
            return 0.0;
        }
        let far = x1.abs().max(x2.abs()).hypot(y1.abs().max(y2.abs()));
        // a 4x4 Gauss rule errs like (h/d)^8 at a distance d from the edge, where the
        // square root's derivatives grow: only deep inside (d > 16h; measured load defect of
        // the sum 2e-9..1e-8 with d > 4h, below 1e-12 with d > 16h)
        if far < 1.0 - 16.0 * h {
            let (g, w) = crate::quadrature::gauss_legendre(4);
            let mut s = 0.0;
            for (a, wa) in g.iter().zip(&w) {
                for (b, wb) in g.iter().zip(&w) {
                    s += wa * wb * self.at(x + 0.5 * h * a, y + 0.5 * h * b);
                }
            }
            return 0.25 * s;
        }
        let rule = crate::quadrature::gauss_legendre(16);
        // split the x-range at the chord ends' crossings of the sides y1, y2 and at |x| = 1
        let lo = x1.max(-1.0);
        let hi = x2.min(1.0);
        let mut breaks = vec![lo, hi];
        for yy in [y1, y2] {
            if yy.abs() < 1.0 {
                let xc = (1.0 - yy * yy).sqrt();
                for v in [-xc, xc] {
                    if v > lo && v < hi {
                        breaks.push(v);
                    }
                }
            }
        }
        breaks.sort_by(f64::total_cmp);
        let mut total = 0.0;
        for p in breaks.windows(2) {
            if p[1] <= p[0] {
                continue;
            }
            // x = cos(theta) on each piece: smooth at |x| = 1 where the chord closes
            let (t1, t2) = (p[1].clamp(-1.0, 1.0).acos(), p[0].clamp(-1.0, 1.0).acos());
            let (g, w) = &rule;
            let (mid, half) = (0.5 * (t1 + t2), 0.5 * (t2 - t1));
            // and theta = mid + half sin(pi v/2): where a chord end crosses a cell side the
            // column integral has a (theta - theta_c)^{3/2} end, which this makes smooth
            let q = std::f64::consts::FRAC_PI_2;
            total += half
                * g.iter()
                    .zip(w)
                    .map(|(&u, &wu)| {
                        let th = mid + half * (q * u).sin();
                        let xx = th.cos();
                        wu * q * (q * u).cos() * th.sin() * self.column(xx, y1, y2, &rule)
                    })
                    .sum::<f64>();
        }
        total / (h * h)
    }

    /// the cell averages on `grid` (lengths in units of $a$).
    pub fn on_grid(&self, grid: &Grid) -> Vec<f64> {
        grid.centres()
            .map(|(x, y)| self.cell_average(x, y, grid.h))
            .collect()
    }
}

/// $\int$ of the cell averages times the cell area against $\pi$ (the load): a check of the
/// quadrature, relative.
pub fn load_defect(averages: &[f64], grid: &Grid) -> f64 {
    averages.iter().sum::<f64>() * grid.cell_area() / std::f64::consts::PI - 1.0
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Hertz: $\hat p = \tfrac32\sqrt{1-\rho^2}$, cell averages sum to the load to $10^{-12}$
    /// (relative; measured $\le 7\cdot10^{-15}$) on grids that cut the edge everywhere.
    #[test]
    fn hertz_cell_averages_carry_the_load() {
        let m = crate::materials::CoatedHalfSpace::homogeneous(0.3).unwrap();
        let n = crate::normal::solve_normal(m, 0.0, &crate::Accuracy::default()).unwrap();
        let table = PressureTable::new(&n).unwrap();
        for (x, y) in [(0.0f64, 0.0f64), (0.3, 0.4), (0.7, -0.1)] {
            let want = 1.5 * (1.0 - x * x - y * y).sqrt();
            assert!((table.at(x, y) - want).abs() < 1e-12, "{x} {y}");
        }
        let mut worst = 0.0f64;
        for (n, l) in [(21, 1.13), (37, 1.07), (63, 1.04), (127, 1.02)] {
            let grid = Grid::centred(n, l).unwrap();
            let p = table.on_grid(&grid);
            let d = load_defect(&p, &grid);
            println!("{n} cells: load defect {d:.2e}");
            worst = worst.max(d.abs());
        }
        assert!(worst < 1e-12, "load defect {worst:.2e}");
    }
}
