//! a heat map over two parameters on a grid (a sweep's design map): one cell per grid point,
//! linear or log10 axes, cells without a value in grey, a colour bar.

use std::ops::Range;
use std::path::Path;

use plotters::coord::ranged1d::{AsRangedCoord, ValueFormatter};
use plotters::coord::Shift;
use plotters::prelude::*;

use super::{
    heat_colour, io_error, tick_label, write_atomic, DrawResult, Log10Axis, Scale, CHART_SIZE,
};
use crate::error::{Error, Result};

/// the colour of a cell without a value (a design that failed).
pub const NO_VALUE: RGBColor = RGBColor(190, 190, 190);

/// a quantity over a grid of two parameters.
#[derive(Debug, Clone)]
pub struct GridMap<'a> {
    /// caption above the map.
    pub title: &'a str,
    /// the horizontal parameter.
    pub x_label: &'a str,
    /// the vertical parameter.
    pub y_label: &'a str,
    /// the horizontal scaling (log10 needs positive values).
    pub x_scale: Scale,
    /// the vertical scaling.
    pub y_scale: Scale,
    /// the horizontal grid values (any order, distinct).
    pub xs: Vec<f64>,
    /// the vertical grid values.
    pub ys: Vec<f64>,
    /// `values[j][i]` at `(xs[i], ys[j])`; `None` is drawn grey.
    pub values: Vec<Vec<Option<f64>>>,
}

/// the cell edges of grid values `v` (sorted) in the drawn coordinate: midway between
/// neighbours (in log10 for a log axis), the outer cells as wide as their neighbours.
fn edges(v: &[f64], scale: Scale) -> Vec<f64> {
    type Map = fn(f64) -> f64;
    let (to, from): (Map, Map) = match scale {
        Scale::Linear => (|x| x, |x| x),
        Scale::Log10 => (f64::log10, |x| 10f64.powf(x)),
    };
    let t: Vec<f64> = v.iter().map(|&x| to(x)).collect();
    let n = t.len();
    let mut e = Vec::with_capacity(n + 1);
    let half = |i: usize| if n > 1 { 0.5 * (t[i + 1] - t[i]) } else { 0.5 };
    e.push(t[0] - half(0));
    for i in 0..n.saturating_sub(1) {
        e.push(0.5 * (t[i] + t[i + 1]));
    }
    e.push(t[n - 1] + half(n.saturating_sub(2)));
    e.into_iter().map(from).collect()
}

/// the order that sorts `v`.
fn order(v: &[f64]) -> Vec<usize> {
    let mut o: Vec<usize> = (0..v.len()).collect();
    o.sort_by(|&a, &b| v[a].total_cmp(&v[b]));
    o
}

impl GridMap<'_> {
    fn check(&self) -> Result<()> {
        let ok_axis = |v: &[f64], s: Scale| {
            !v.is_empty()
                && v.iter()
                    .all(|x| x.is_finite() && (s == Scale::Linear || *x > 0.0))
        };
        if !ok_axis(&self.xs, self.x_scale) || !ok_axis(&self.ys, self.y_scale) {
            return Err(Error::invalid(
                "map axes",
                format!("{} x {} values", self.xs.len(), self.ys.len()),
                "finite values on both axes (positive on a log axis)",
            ));
        }
        if self.values.len() != self.ys.len()
            || self.values.iter().any(|r| r.len() != self.xs.len())
        {
            return Err(Error::invalid(
                "map values",
                "a ragged grid",
                "one value per grid point",
            ));
        }
        Ok(())
    }

    /// writes the map as SVG (800x560) atomically; creates parent directories.
    pub fn write_svg(&self, path: &Path) -> Result<()> {
        self.check()?;
        let mut svg = String::new();
        {
            let root = SVGBackend::with_string(&mut svg, CHART_SIZE).into_drawing_area();
            root.fill(&WHITE).map_err(|e| io_error(path, e))?;
            self.draw(&root).map_err(|e| io_error(path, e))?;
            root.present().map_err(|e| io_error(path, e))?;
        }
        write_atomic(path, svg.as_bytes())
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult<DB> {
        let finite = self
            .values
            .iter()
            .flatten()
            .flatten()
            .filter(|v| v.is_finite());
        let (lo, hi) = finite.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
            (a.min(v), b.max(v))
        });
        let (lo, hi) = if lo < hi {
            (lo, hi)
        } else if lo.is_finite() {
            (lo - 0.5, lo + 0.5)
        } else {
            (0.0, 1.0)
        };
        let (plot_area, bar_area) = root.split_horizontally(CHART_SIZE.0 - 110);
        let ex = edges(&sorted(&self.xs), self.x_scale);
        let ey = edges(&sorted(&self.ys), self.y_scale);
        let xr = ex[0]..ex[ex.len() - 1];
        let yr = ey[0]..ey[ey.len() - 1];
        match (self.x_scale, self.y_scale) {
            (Scale::Linear, Scale::Linear) => self.draw_in(&plot_area, xr, yr, lo, hi),
            (Scale::Linear, Scale::Log10) => {
                self.draw_in(&plot_area, xr, Log10Axis::new(yr), lo, hi)
            }
            (Scale::Log10, Scale::Linear) => {
                self.draw_in(&plot_area, Log10Axis::new(xr), yr, lo, hi)
            }
            (Scale::Log10, Scale::Log10) => {
                self.draw_in(&plot_area, Log10Axis::new(xr), Log10Axis::new(yr), lo, hi)
            }
        }?;
        colour_bar(&bar_area, lo, hi)
    }

    fn draw_in<DB, X, Y>(
        &self,
        area: &DrawingArea<DB, Shift>,
        x: X,
        y: Y,
        lo: f64,
        hi: f64,
    ) -> DrawResult<DB>
    where
        DB: DrawingBackend,
        X: AsRangedCoord<Value = f64>,
        Y: AsRangedCoord<Value = f64>,
        X::CoordDescType: ValueFormatter<f64>,
        Y::CoordDescType: ValueFormatter<f64>,
    {
        let mut chart = ChartBuilder::on(area)
            .caption(self.title, ("sans-serif", 20))
            .margin(12)
            .x_label_area_size(48)
            .y_label_area_size(72)
            .build_cartesian_2d(x, y)?;
        let span = |s: Scale, r: Range<f64>| match s {
            Scale::Linear => (r.end - r.start).abs(),
            Scale::Log10 => 0.0,
        };
        let (x_span, y_span) = (
            span(self.x_scale, chart.x_range()),
            span(self.y_scale, chart.y_range()),
        );
        let x_fmt = move |v: &f64| tick_label(*v, x_span);
        let y_fmt = move |v: &f64| tick_label(*v, y_span);
        chart
            .configure_mesh()
            .disable_mesh()
            .x_desc(self.x_label)
            .y_desc(self.y_label)
            .x_label_formatter(&x_fmt)
            .y_label_formatter(&y_fmt)
            .axis_desc_style(("sans-serif", 16))
            .label_style(("sans-serif", 13))
            .draw()?;
        let (ox, oy) = (order(&self.xs), order(&self.ys));
        let ex = edges(&sorted(&self.xs), self.x_scale);
        let ey = edges(&sorted(&self.ys), self.y_scale);
        let mut cells = Vec::with_capacity(self.xs.len() * self.ys.len());
        for (jj, &j) in oy.iter().enumerate() {
            for (ii, &i) in ox.iter().enumerate() {
                let c = match self.values[j][i] {
                    Some(v) if v.is_finite() => heat_colour((v - lo) / (hi - lo)),
                    _ => NO_VALUE,
                };
                cells.push(Rectangle::new(
                    [(ex[ii], ey[jj]), (ex[ii + 1], ey[jj + 1])],
                    c.filled(),
                ));
            }
        }
        chart.draw_series(cells)?;
        Ok(())
    }
}

fn sorted(v: &[f64]) -> Vec<f64> {
    order(v).into_iter().map(|i| v[i]).collect()
}

/// a vertical colour bar labelled from `lo` to `hi` (the heat maps' scale).
pub(super) fn colour_bar<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    lo: f64,
    hi: f64,
) -> DrawResult<DB> {
    let mut bar = ChartBuilder::on(area)
        .margin_top(50)
        .margin_bottom(60)
        .margin_right(12)
        .y_label_area_size(62)
        .build_cartesian_2d(0.0..1.0, lo..hi)?;
    let span = hi - lo;
    let v_fmt = move |v: &f64| tick_label(*v, span);
    bar.configure_mesh()
        .disable_mesh()
        .disable_x_axis()
        .y_label_formatter(&v_fmt)
        .label_style(("sans-serif", 12))
        .draw()?;
    let n = 64;
    bar.draw_series((0..n).map(|k| {
        let (a, b) = (
            lo + span * k as f64 / n as f64,
            lo + span * (k + 1) as f64 / n as f64,
        );
        Rectangle::new(
            [(0.0, a), (1.0, b)],
            heat_colour((k as f64 + 0.5) / n as f64).filled(),
        )
    }))?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn edges_lie_midway_and_the_map_is_written() {
        assert_eq!(
            edges(&[1.0, 2.0, 4.0], Scale::Linear),
            vec![0.5, 1.5, 3.0, 5.0]
        );
        let e = edges(&[1.0, 10.0, 100.0], Scale::Log10);
        let want = [
            10f64.powf(-0.5),
            10f64.powf(0.5),
            10f64.powf(1.5),
            10f64.powf(2.5),
        ];
        assert!(
            e.iter().zip(want).all(|(a, b)| (a / b - 1.0).abs() < 1e-14),
            "{e:?}"
        );
        assert_eq!(edges(&[3.0], Scale::Linear), vec![2.5, 3.5]);
        let path =
            std::env::temp_dir().join(format!("coated-contact-grid-{}.svg", std::process::id()));
        let map = GridMap {
            title: "z over x and y",
            x_label: "x",
            y_label: "y",
            x_scale: Scale::Log10,
            y_scale: Scale::Linear,
            xs: vec![10.0, 1.0],
            ys: vec![0.0, 1.0, 2.0],
            values: vec![
                vec![Some(1.0), None],
                vec![Some(2.0), Some(3.0)],
                vec![Some(f64::NAN), Some(0.0)],
            ],
        };
        map.write_svg(&path).unwrap();
        let text = std::fs::read_to_string(&path).unwrap();
        assert!(text.contains("z over x and y") && text.contains("<rect"));
        // one grey cell for the None, one for the NaN
        assert_eq!(text.matches("#BEBEBE").count(), 2, "grey cells");
        std::fs::remove_file(&path).ok();
        let bad = GridMap {
            xs: vec![-1.0, 1.0],
            ..map
        };
        assert!(bad.write_svg(&path).is_err());
    }
}
