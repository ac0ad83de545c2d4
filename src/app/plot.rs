//! svg figures and csv tables (plotters, svg backend only: no system fonts needed).

use std::fmt::Display;
use std::io::Write;
use std::ops::Range;
use std::path::Path;

use plotters::coord::ranged1d::{AsRangedCoord, KeyPointHint, NoDefaultFormatting, ValueFormatter};
use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;

use crate::error::{Error, Result};

mod grid;
pub use grid::GridMap;

/// one curve: (x, y) points joined by a line.
#[derive(Debug, Clone, PartialEq)]
pub struct Curve {
    /// legend text (empty: no legend entry).
    pub label: String,
    /// the (x, y) points, in drawing order.
    pub points: Vec<(f64, f64)>,
    /// draw as a dashed line.
    pub dashed: bool,
}

/// reference points drawn as markers only (e.g. a paper's table entries).
#[derive(Debug, Clone, PartialEq)]
pub struct Markers {
    /// legend text (empty: no legend entry).
    pub label: String,
    /// the (x, y) points.
    pub points: Vec<(f64, f64)>,
}

/// axis scaling
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Scale {
    /// linear axis.
    Linear,
    /// logarithmic axis (base 10); non-positive values are left out.
    Log10,
}

/// one figure: title, axis descriptions and scales, curves and reference markers.
#[derive(Debug, Clone)]
pub struct Chart<'a> {
    /// caption above the plot.
    pub title: &'a str,
    /// description of the horizontal axis.
    pub x_label: &'a str,
    /// description of the vertical axis.
    pub y_label: &'a str,
    /// horizontal scaling.
    pub x_scale: Scale,
    /// vertical scaling.
    pub y_scale: Scale,
    /// the curves, coloured from the palette in order.
    pub curves: Vec<Curve>,
    /// the marker sets, coloured from the palette after the curves.
    pub markers: Vec<Markers>,
}

/// canvas size used by [`Chart::write_svg`].
pub const CHART_SIZE: (u32, u32) = (800, 560);

/// the fixed palette: black, blue, red, green, orange, purple, brown, grey, teal, magenta,
/// olive, navy (cycling after 12: the cost figure has 10 curves).
pub const PALETTE: [RGBColor; 12] = [
    RGBColor(0, 0, 0),
    RGBColor(0, 90, 200),
    RGBColor(210, 30, 30),
    RGBColor(0, 140, 60),
    RGBColor(240, 140, 0),
    RGBColor(130, 50, 170),
    RGBColor(140, 80, 30),
    RGBColor(128, 128, 128),
    RGBColor(0, 150, 150),
    RGBColor(200, 0, 140),
    RGBColor(120, 120, 0),
    RGBColor(0, 0, 110),
];

/// the palette colour for series number `i` (cycling).
pub fn palette(i: usize) -> RGBColor {
    PALETTE[i % PALETTE.len()]
}

fn io_error(path: &Path, e: impl Display) -> Error {
    Error::io(path, e)
}

/// writes `bytes` to `path` atomically: into a temporary file beside it, then renamed over
/// it, so that a failed run leaves no partial file (creates parent directories).
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    create_parent(path)?;
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let tmp = path.with_file_name(format!(".{name}.{}.tmp", std::process::id()));
    let written = std::fs::File::create(&tmp).and_then(|mut f| {
        f.write_all(bytes)?;
        f.sync_all()
    });
    if let Err(e) = written.and_then(|_| std::fs::rename(&tmp, path)) {
        let _ = std::fs::remove_file(&tmp);
        return Err(io_error(path, e));
    }
    Ok(())
}

fn create_parent(path: &Path) -> Result<()> {
    match path.parent() {
        Some(dir) if !dir.as_os_str().is_empty() => {
            std::fs::create_dir_all(dir).map_err(|e| io_error(path, e))
        }
        _ => Ok(()),
    }
}

impl Scale {
    /// whether a coordinate can be drawn on this axis.
    fn accepts(self, v: f64) -> bool {
        match self {
            Scale::Linear => v.is_finite(),
            Scale::Log10 => v.is_finite() && v > 0.0,
        }
    }

    /// the axis range for the given values, with a 5% margin (in log space for log10).
    fn range(self, values: impl Iterator<Item = f64>) -> Range<f64> {
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for v in values.filter(|&v| self.accepts(v)) {
            lo = lo.min(v);
            hi = hi.max(v);
        }
        match self {
            Scale::Linear => {
                if lo > hi {
                    return 0.0..1.0;
                }
                let span = hi - lo;
                let pad = if span > 0.0 {
                    0.05 * span
                } else if lo != 0.0 {
                    0.05 * lo.abs()
                } else {
                    0.5
                };
                let (a, b) = (lo - pad, hi + pad);
                if a.is_finite() && b.is_finite() && a < b {
                    a..b
                } else {
                    lo..(lo + 1.0)
                }
            }
            Scale::Log10 => {
                if lo > hi {
                    // no positive data: the closest positive stand-in for 0..1.
                    return 0.1..1.0;
                }
                let (l0, l1) = (lo.log10(), hi.log10());
                let span = l1 - l0;
                let pad = if span > 0.0 { 0.05 * span } else { 0.5 };
                let (a, b) = (10f64.powf(l0 - pad), 10f64.powf(l1 + pad));
                if a > 0.0 && b.is_finite() && a < b {
                    a..b
                } else {
                    lo..(2.0 * lo)
                }
            }
        }
    }
}

/// tick text: compact, without floating-point noise; `span` is the axis span (0: unknown).
fn tick_label(v: f64, span: f64) -> String {
    if !v.is_finite() {
        return format!("{v}");
    }
    if v == 0.0 || (span > 0.0 && v.abs() <= 1e-9 * span) {
        return "0".into();
    }
    let a = v.abs();
    if (1e-3..1e6).contains(&a) {
        let decimals = if span > 0.0 {
            (3.0 - span.log10().floor()).clamp(0.0, 15.0) as usize
        } else {
            6
        };
        let s = format!("{v:.decimals$}");
        let s = if s.contains('.') {
            s.trim_end_matches('0').trim_end_matches('.')
        } else {
            s.as_str()
        };
        if s == "-0" {
            "0".into()
        } else {
            s.into()
        }
    } else {
        let s = format!("{v:.3e}");
        match s.split_once('e') {
            Some((m, e)) => {
                let m = m.trim_end_matches('0').trim_end_matches('.');
                format!("{m}e{e}")
            }
            None => s,
        }
    }
}

/// `m * 10^k`, exact for small `m` and `k` of either sign.
fn decade_multiple(m: u32, k: i32) -> f64 {
    if k >= 0 {
        f64::from(m) * 10f64.powi(k)
    } else {
        f64::from(m) / 10f64.powi(-k)
    }
}

/// tick values for a log10 axis on `lo..hi`: decades when there are enough of them, else
/// 1-2-5 or 1..9 multiples, else linear ticks (a range narrower than one multiple step).
fn log_ticks(lo: f64, hi: f64, max_points: usize, light: bool) -> Vec<f64> {
    let max_points = max_points.max(2);
    let (k0, k1) = (lo.log10().floor() as i32 - 1, hi.log10().ceil() as i32 + 1);
    let inside = |v: f64| v >= lo * (1.0 - 1e-12) && v <= hi * (1.0 + 1e-12);
    let with = |mantissas: &[u32]| -> Vec<f64> {
        (k0..=k1)
            .flat_map(|k| mantissas.iter().map(move |&m| decade_multiple(m, k)))
            .filter(|&v| inside(v))
            .collect()
    };
    let decades = with(&[1]);
    let fine = with(&[1, 2, 3, 4, 5, 6, 7, 8, 9]);
    if light && fine.len() <= max_points && fine.len() >= 2 {
        return fine;
    }
    if decades.len() > max_points {
        let step = decades.len().div_ceil(max_points);
        return (k0..=k1)
            .filter(|k| k.rem_euclid(step as i32) == 0)
            .map(|k| decade_multiple(1, k))
            .filter(|&v| inside(v))
            .collect();
    }
    for ticks in [decades, with(&[1, 2, 5]), fine] {
        if ticks.len() >= 3 && ticks.len() <= max_points {
            return ticks;
        }
    }
    let linear: RangedCoordf64 = (lo..hi).into();
    linear.key_points(max_points)
}

/// plotters' log10 coordinate (`(a..b).log_scale()`) with ticks that also label axes
/// spanning less than a decade, and compact tick text.
struct Log10Axis {
    inner: LogCoord<f64>,
    lo: f64,
    hi: f64,
}

impl Log10Axis {
    fn new(r: Range<f64>) -> Self {
        Log10Axis {
            lo: r.start,
            hi: r.end,
            inner: r.log_scale().into(),
        }
    }
}

impl Ranged for Log10Axis {
    type FormatOption = NoDefaultFormatting;
    type ValueType = f64;

    fn map(&self, value: &f64, limit: (i32, i32)) -> i32 {
        self.inner.map(value, limit)
    }

    fn key_points<H: KeyPointHint>(&self, hint: H) -> Vec<f64> {
        log_ticks(
            self.lo,
            self.hi,
            hint.max_num_points(),
            hint.weight().allow_light_points(),
        )
    }

    fn range(&self) -> Range<f64> {
        self.inner.range()
    }
}

impl ValueFormatter<f64> for Log10Axis {
    fn format(value: &f64) -> String {
        tick_label(*value, 0.0)
    }
}

/// splits points into runs of drawable points; a non-drawable point ends a run.
fn runs(points: &[(f64, f64)], xs: Scale, ys: Scale) -> Vec<Vec<(f64, f64)>> {
    let mut out = Vec::new();
    let mut cur = Vec::new();
    for &(x, y) in points {
        if xs.accepts(x) && ys.accepts(y) {
            cur.push((x, y));
        } else if !cur.is_empty() {
            out.push(std::mem::take(&mut cur));
        }
    }
    if !cur.is_empty() {
        out.push(cur);
    }
    out
}

type DrawResult<DB> =
    std::result::Result<(), DrawingAreaErrorKind<<DB as DrawingBackend>::ErrorType>>;

impl Chart<'_> {
    /// writes the chart as an svg file (800x560); creates parent directories.
    pub fn write_svg(&self, path: &Path) -> Result<()> {
        write_panels(path, std::slice::from_ref(self), CHART_SIZE.0, CHART_SIZE.1)
    }

    /// draws the chart into a plotters drawing area (any backend).
    pub fn draw<DB: DrawingBackend>(
        &self,
        area: &DrawingArea<DB, Shift>,
    ) -> std::result::Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
        let (xs, ys) = (self.x_scale, self.y_scale);
        let all = || {
            self.curves
                .iter()
                .flat_map(|c| c.points.iter())
                .chain(self.markers.iter().flat_map(|m| m.points.iter()))
                .filter(move |&&(x, y)| xs.accepts(x) && ys.accepts(y))
        };
        let xr = xs.range(all().map(|p| p.0));
        let yr = ys.range(all().map(|p| p.1));
        match (xs, ys) {
            (Scale::Linear, Scale::Linear) => self.draw_in(area, xr, yr),
            (Scale::Linear, Scale::Log10) => self.draw_in(area, xr, Log10Axis::new(yr)),
            (Scale::Log10, Scale::Linear) => self.draw_in(area, Log10Axis::new(xr), yr),
            (Scale::Log10, Scale::Log10) => {
                self.draw_in(area, Log10Axis::new(xr), Log10Axis::new(yr))
            }
        }
    }

    fn draw_in<DB, X, Y>(&self, area: &DrawingArea<DB, Shift>, x: X, y: Y) -> DrawResult<DB>
    where
        DB: DrawingBackend,
        X: AsRangedCoord<Value = f64>,
        Y: AsRangedCoord<Value = f64>,
        X::CoordDescType: ValueFormatter<f64>,
        Y::CoordDescType: ValueFormatter<f64>,
    {
        let (xs, ys) = (self.x_scale, self.y_scale);
        let mut chart = ChartBuilder::on(area)
            .caption(self.title, ("sans-serif", 22))
            .margin(12)
            .x_label_area_size(48)
            .y_label_area_size(72)
            .build_cartesian_2d(x, y)?;

        let span = |s: Scale, r: Range<f64>| match s {
            Scale::Linear => (r.end - r.start).abs(),
            Scale::Log10 => 0.0,
        };
        let (x_span, y_span) = (span(xs, chart.x_range()), span(ys, chart.y_range()));
        let x_fmt = move |v: &f64| tick_label(*v, x_span);
        let y_fmt = move |v: &f64| tick_label(*v, y_span);

        chart
            .configure_mesh()
            .x_desc(self.x_label)
            .y_desc(self.y_label)
            .x_label_formatter(&x_fmt)
            .y_label_formatter(&y_fmt)
            .axis_desc_style(("sans-serif", 16))
            .label_style(("sans-serif", 13))
            .light_line_style(RGBColor(235, 235, 235))
            .bold_line_style(RGBColor(200, 200, 200))
            .draw()?;

        let mut labelled = false;
        for (i, curve) in self.curves.iter().enumerate() {
            let color = palette(i);
            let style = color.stroke_width(2);
            let mut parts = runs(&curve.points, xs, ys);
            if parts.is_empty() {
                // keeps the legend entry of a curve with nothing to draw.
                parts.push(Vec::new());
            }
            for (k, part) in parts.into_iter().enumerate() {
                let anno = if curve.dashed {
                    chart.draw_series(DashedLineSeries::new(part, 8, 5, style))?
                } else {
                    chart.draw_series(LineSeries::new(part, style))?
                };
                if k == 0 && !curve.label.is_empty() {
                    labelled = true;
                    let dashed = curve.dashed;
                    anno.label(curve.label.as_str()).legend(move |(x, y)| {
                        if dashed {
                            EmptyElement::at((x, y))
                                + PathElement::new(vec![(0, 0), (7, 0)], style)
                                + PathElement::new(vec![(12, 0), (20, 0)], style)
                        } else {
                            EmptyElement::at((x, y))
                                + PathElement::new(vec![(0, 0), (10, 0)], style)
                                + PathElement::new(vec![(10, 0), (20, 0)], style)
                        }
                    });
                }
            }
        }

        let n = self.curves.len();
        for (i, m) in self.markers.iter().enumerate() {
            let color = palette(n + i);
            let pts: Vec<(f64, f64)> = m
                .points
                .iter()
                .copied()
                .filter(|&(x, y)| xs.accepts(x) && ys.accepts(y))
                .collect();
            let anno = chart.draw_series(
                pts.into_iter()
                    .map(move |p| Circle::new(p, 4, color.stroke_width(2))),
            )?;
            if !m.label.is_empty() {
                labelled = true;
                anno.label(m.label.as_str())
                    .legend(move |(x, y)| Circle::new((x + 10, y), 4, color.stroke_width(2)));
            }
        }

        if labelled {
            chart
                .configure_series_labels()
                .position(SeriesLabelPosition::UpperRight)
                .label_font(("sans-serif", 14))
                .margin(10)
                .legend_area_size(28)
                .background_style(WHITE)
                .border_style(BLACK)
                .draw()?;
        }
        Ok(())
    }
}

/// several charts side by side in one SVG (panels in a row), e.g. C1, C2, C3 against a/H.
pub fn write_panels(
    path: &Path,
    panels: &[Chart],
    width_per_panel: u32,
    height: u32,
) -> Result<()> {
    if width_per_panel == 0 {
        return Err(Error::invalid(
            "panel width",
            width_per_panel,
            "a positive number of pixels",
        ));
    }
    if height == 0 {
        return Err(Error::invalid(
            "panel height",
            height,
            "a positive number of pixels",
        ));
    }
    let n = panels.len().max(1) as u32;
    let width = width_per_panel
        .checked_mul(n)
        .ok_or_else(|| Error::invalid("panel width", width_per_panel, "a smaller width"))?;
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (width, height)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| io_error(path, e))?;
        if !panels.is_empty() {
            let areas = root.split_evenly((1, panels.len()));
            for (chart, area) in panels.iter().zip(areas.iter()) {
                chart.draw(area).map_err(|e| io_error(path, e))?;
            }
        }
        root.present().map_err(|e| io_error(path, e))?;
    }
    write_atomic(path, svg.as_bytes())
}

/// writes a csv file atomically ([`write_atomic`]): header line then rows, numbers in
/// round-trip precision.
pub fn write_csv(path: &Path, header: &[&str], rows: &[Vec<f64>]) -> Result<()> {
    let mut text = header.join(",");
    text.push('\n');
    for row in rows {
        let line: Vec<String> = row.iter().map(|v| format!("{v}")).collect();
        text.push_str(&line.join(","));
        text.push('\n');
    }
    write_atomic(path, text.as_bytes())
}

/// the colour of `t` in [0, 1] on a perceptually ordered dark-blue, teal, yellow scale
/// (five stops of viridis, linearly interpolated).
fn heat_colour(t: f64) -> RGBColor {
    const STOPS: [(f64, f64, f64); 5] = [
        (68.0, 1.0, 84.0),
        (59.0, 82.0, 139.0),
        (33.0, 145.0, 140.0),
        (94.0, 201.0, 98.0),
        (253.0, 231.0, 37.0),
    ];
    let t = if t.is_finite() {
        t.clamp(0.0, 1.0)
    } else {
        0.0
    };
    let x = t * (STOPS.len() - 1) as f64;
    let i = (x.floor() as usize).min(STOPS.len() - 2);
    let f = x - i as f64;
    let (a, b) = (STOPS[i], STOPS[i + 1]);
    let mix = |p: f64, q: f64| (p + f * (q - p)).round().clamp(0.0, 255.0) as u8;
    RGBColor(mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
}

/// the axis names and CSV headers of a heat map.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct HeatMapUnits<'a> {
    /// the horizontal axis' label.
    pub x_label: &'a str,
    /// the vertical (depth) axis' label.
    pub z_label: &'a str,
    /// the CSV headers of $x$, $z$ and the value.
    pub columns: [&'a str; 3],
}

/// a heat map of a [`crate::fields::Map`]: depth downward, one cell per grid point, a colour
/// bar with the value range, the interface $z = H$ as a dashed white line; written as SVG
/// (800x560) and, next to it, the grid as CSV (`x_over_a,z_over_a,<quantity>`), both
/// atomically ([`write_atomic`]). Creates parent directories.
pub fn write_heat_map(map: &crate::fields::Map, title: &str, svg: &Path, csv: &Path) -> Result<()> {
    let units = HeatMapUnits {
        x_label: "x/a",
        z_label: "z/a",
        columns: ["x_over_a", "z_over_a", map.quantity.name()],
    };
    write_heat_map_in(map, title, &units, svg, csv)
}

/// [`write_heat_map`] with the axes and columns named by `units` (a map already scaled to
/// physical units).
pub fn write_heat_map_in(
    map: &crate::fields::Map,
    title: &str,
    units: &HeatMapUnits<'_>,
    svg: &Path,
    csv: &Path,
) -> Result<()> {
    let rows: Vec<Vec<f64>> = map
        .depths
        .iter()
        .zip(&map.values)
        .flat_map(|(z, row)| map.xs.iter().zip(row).map(move |(x, v)| vec![*x, *z, *v]))
        .collect();
    write_csv(csv, &units.columns, &rows)?;
    let mut text = String::new();
    {
        let root = SVGBackend::with_string(&mut text, CHART_SIZE).into_drawing_area();
        root.fill(&WHITE).map_err(|e| io_error(svg, e))?;
        draw_heat_map(map, title, units, &root).map_err(|e| io_error(svg, e))?;
        root.present().map_err(|e| io_error(svg, e))?;
    }
    write_atomic(svg, text.as_bytes())
}

fn draw_heat_map<DB: DrawingBackend>(
    map: &crate::fields::Map,
    title: &str,
    units: &HeatMapUnits<'_>,
    root: &DrawingArea<DB, Shift>,
) -> DrawResult<DB> {
    let (lo, hi) = map
        .values
        .iter()
        .flatten()
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
            (a.min(v), b.max(v))
        });
    let (lo, hi) = if lo < hi {
        (lo, hi)
    } else {
        (lo - 0.5, lo + 0.5)
    };
    let (plot_area, bar_area) = root.split_horizontally(CHART_SIZE.0 - 110);
    let (x0, x1) = (map.xs[0], map.xs[map.xs.len() - 1]);
    let (z0, z1) = (map.depths[0], map.depths[map.depths.len() - 1]);
    let x_span = (x1 - x0).abs();
    let z_span = (z1 - z0).abs();
    let x_fmt = move |v: &f64| tick_label(*v, x_span);
    // depth grows downward: the chart's y is -z
    let y_fmt = move |v: &f64| tick_label(-*v, z_span);
    let mut chart = ChartBuilder::on(&plot_area)
        .caption(title, ("sans-serif", 20))
        .margin(12)
        .x_label_area_size(48)
        .y_label_area_size(64)
        .build_cartesian_2d(x0..x1, -z1..-z0)?;
    chart
        .configure_mesh()
        .disable_mesh()
        .x_desc(units.x_label)
        .y_desc(units.z_label)
        .x_label_formatter(&x_fmt)
        .y_label_formatter(&y_fmt)
        .axis_desc_style(("sans-serif", 16))
        .label_style(("sans-serif", 13))
        .draw()?;
    let half = |v: &[f64], i: usize| -> (f64, f64) {
        let a = if i > 0 { 0.5 * (v[i - 1] + v[i]) } else { v[0] };
        let b = if i + 1 < v.len() {
            0.5 * (v[i] + v[i + 1])
        } else {
            v[i]
        };
        (a, b)
    };
    let mut cells = Vec::with_capacity(map.xs.len() * map.depths.len());
    for (i, row) in map.values.iter().enumerate() {
        let (za, zb) = half(&map.depths, i);
        for (j, &v) in row.iter().enumerate() {
            let (xa, xb) = half(&map.xs, j);
            let c = heat_colour((v - lo) / (hi - lo));
            cells.push(Rectangle::new([(xa, -za), (xb, -zb)], c.filled()));
        }
    }
    chart.draw_series(cells)?;
    if let Some(h) = map.interface {
        if h >= z0 && h <= z1 {
            chart.draw_series(DashedLineSeries::new(
                vec![(x0, -h), (x1, -h)],
                8,
                5,
                WHITE.stroke_width(2),
            ))?;
            chart.draw_series(std::iter::once(Text::new(
                "interface",
                (x0 + 0.02 * x_span, -h - 0.01 * z_span),
                ("sans-serif", 13).into_font().color(&WHITE),
            )))?;
        }
    }
    grid::colour_bar(&bar_area, lo, hi)
}

/// a tangential traction map on a grid of square cells, for [`write_slip_map`].
#[derive(Debug, Clone)]
pub struct SlipMap<'a> {
    /// the title.
    pub title: &'a str,
    /// cells along $x$ and $y$ (values stored with $y$ fastest).
    pub nx: usize,
    /// cells along $y$.
    pub ny: usize,
    /// the first cell centre $(x_0, y_0)$ and the cell size $h$ (over $a$).
    pub origin: (f64, f64, f64),
    /// the coloured value per cell ($|q|/fp$ on the contact, `NaN` outside).
    pub value: &'a [f64],
    /// stick cells (outlined).
    pub stick: &'a [bool],
    /// the slip direction per cell (unit vector; zero where the cell sticks or is outside).
    pub slip: &'a [(f64, f64)],
    /// draw an arrow every `arrow_every` cells along each axis.
    pub arrow_every: usize,
}

/// writes a [`SlipMap`] as SVG (600x560): cells coloured by the value, the boundary of the
/// stick cells in white, slip-direction arrows in black, a colour bar.
pub fn write_slip_map(map: &SlipMap, svg: &Path) -> Result<()> {
    let n = map.nx * map.ny;
    if map.value.len() != n || map.stick.len() != n || map.slip.len() != n || map.arrow_every == 0 {
        return Err(Error::invalid(
            "slip map",
            format!(
                "{} values for {} x {} cells",
                map.value.len(),
                map.nx,
                map.ny
            ),
            "one value, stick flag and slip direction per cell, arrows every >= 1 cells",
        ));
    }
    create_parent(svg)?;
    let root = SVGBackend::new(svg, (660, 560)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| io_error(svg, e))?;
    draw_slip_map(map, &root).map_err(|e| io_error(svg, e))?;
    root.present().map_err(|e| io_error(svg, e))
}

fn draw_slip_map<DB: DrawingBackend>(
    map: &SlipMap,
    root: &DrawingArea<DB, Shift>,
) -> DrawResult<DB> {
    let (x0, y0, h) = map.origin;
    let (xa, xb) = (x0 - 0.5 * h, x0 + (map.nx as f64 - 0.5) * h);
    let (ya, yb) = (y0 - 0.5 * h, y0 + (map.ny as f64 - 0.5) * h);
    let (plot_area, bar_area) = root.split_horizontally(560);
    let span = (xb - xa).max(yb - ya);
    let fmt = move |v: &f64| tick_label(*v, span);
    let mut chart = ChartBuilder::on(&plot_area)
        .caption(map.title, ("sans-serif", 16))
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(52)
        .build_cartesian_2d(xa..xb, ya..yb)?;
    chart
        .configure_mesh()
        .disable_mesh()
        .x_desc("x/a (load along x)")
        .y_desc("y/a")
        .x_label_formatter(&fmt)
        .y_label_formatter(&fmt)
        .axis_desc_style(("sans-serif", 14))
        .label_style(("sans-serif", 12))
        .draw()?;
    let idx = |i: usize, j: usize| i * map.ny + j;
    let centre = |i: usize, j: usize| (x0 + i as f64 * h, y0 + j as f64 * h);
    let mut cells = Vec::new();
    for i in 0..map.nx {
        for j in 0..map.ny {
            let v = map.value[idx(i, j)];
            if !v.is_finite() {
                continue;
            }
            let (x, y) = centre(i, j);
            cells.push(Rectangle::new(
                [(x - 0.5 * h, y - 0.5 * h), (x + 0.5 * h, y + 0.5 * h)],
                heat_colour(v).filled(),
            ));
        }
    }
    chart.draw_series(cells)?;
    // the stick zone's outline: faces between a stick cell and a non-stick one
    let mut edges = Vec::new();
    for i in 0..map.nx {
        for j in 0..map.ny {
            if !map.stick[idx(i, j)] {
                continue;
            }
            let (x, y) = centre(i, j);
            let s = 0.5 * h;
            let other = |di: i64, dj: i64| -> bool {
                let (a, b) = (i as i64 + di, j as i64 + dj);
                a < 0
                    || b < 0
                    || a >= map.nx as i64
                    || b >= map.ny as i64
                    || !map.stick[idx(a as usize, b as usize)]
            };
            if other(-1, 0) {
                edges.push(vec![(x - s, y - s), (x - s, y + s)]);
            }
            if other(1, 0) {
                edges.push(vec![(x + s, y - s), (x + s, y + s)]);
            }
            if other(0, -1) {
                edges.push(vec![(x - s, y - s), (x + s, y - s)]);
            }
            if other(0, 1) {
                edges.push(vec![(x - s, y + s), (x + s, y + s)]);
            }
        }
    }
    chart.draw_series(
        edges
            .into_iter()
            .map(|e| PathElement::new(e, WHITE.stroke_width(2))),
    )?;
    // slip directions
    let k = map.arrow_every;
    let len = 0.8 * k as f64 * h;
    let mut arrows = Vec::new();
    for i in (k / 2..map.nx).step_by(k) {
        for j in (k / 2..map.ny).step_by(k) {
            let (ux, uy) = map.slip[idx(i, j)];
            let norm = ux.hypot(uy);
            if norm.is_nan() || norm <= 0.0 || !map.value[idx(i, j)].is_finite() {
                continue;
            }
            let (ux, uy) = (ux / norm, uy / norm);
            let (x, y) = centre(i, j);
            let (ax, ay) = (x - 0.5 * len * ux, y - 0.5 * len * uy);
            let (bx, by) = (x + 0.5 * len * ux, y + 0.5 * len * uy);
            let head = 0.3 * len;
            let (c, sn) = (0.5f64.cos(), 0.5f64.sin());
            let back = |sx: f64| -> (f64, f64) {
                let (rx, ry) = (-ux * c - sx * uy * sn, -uy * c + sx * ux * sn);
                (bx + head * rx, by + head * ry)
            };
            arrows.push(vec![(ax, ay), (bx, by)]);
            arrows.push(vec![back(1.0), (bx, by), back(-1.0)]);
        }
    }
    chart.draw_series(
        arrows
            .into_iter()
            .map(|a| PathElement::new(a, BLACK.stroke_width(1))),
    )?;
    let mut bar = ChartBuilder::on(&bar_area)
        .margin_top(50)
        .margin_bottom(50)
        .margin_right(12)
        .y_label_area_size(50)
        .build_cartesian_2d(0.0..1.0, 0.0..1.0)?;
    let v_fmt = |v: &f64| format!("{v:.1}");
    bar.configure_mesh()
        .disable_mesh()
        .disable_x_axis()
        .y_desc("|q|/fp")
        .y_label_formatter(&v_fmt)
        .label_style(("sans-serif", 12))
        .draw()?;
    let m = 64;
    bar.draw_series((0..m).map(|k| {
        let (a, b) = (k as f64 / m as f64, (k + 1) as f64 / m as f64);
        Rectangle::new([(0.0, a), (1.0, b)], heat_colour(0.5 * (a + b)).filled())
    }))?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample(scale: Scale) -> Chart<'static> {
        let xs: Vec<f64> = (1..=20).map(|i| i as f64 * 0.25).collect();
        Chart {
            title: "C1 against a/H",
            x_label: "a/H",
            y_label: "C1",
            x_scale: scale,
            y_scale: scale,
            curves: vec![
                Curve {
                    label: "solid curve".into(),
                    points: xs.iter().map(|&x| (x, 1.0 / (1.0 + x))).collect(),
                    dashed: false,
                },
                Curve {
                    label: "dashed curve".into(),
                    points: xs
                        .iter()
                        .map(|&x| (x, if x == 2.0 { f64::NAN } else { 0.8 / (1.0 + x) }))
                        .chain([(f64::INFINITY, 1.0), (-1.0, -1.0)])
                        .collect(),
                    dashed: true,
                },
            ],
            markers: vec![Markers {
                label: "paper table".into(),
                points: vec![(0.5, 0.66), (1.0, 0.5), (f64::NAN, 0.3), (4.0, 0.2)],
            }],
        }
    }

    #[test]
    fn writes_chart_panels_and_csv() {
        let dir = std::env::temp_dir().join(format!("coated-contact-plot-{}", std::process::id()));
        let single = dir.join("nested/chart.svg");
        sample(Scale::Linear).write_svg(&single).unwrap();
        let text = std::fs::read_to_string(&single).unwrap();
        assert!(text.contains("<svg"));
        for label in [
            "solid curve",
            "dashed curve",
            "paper table",
            "C1 against a/H",
        ] {
            assert!(text.contains(label), "missing {label}");
        }

        let panels_path = dir.join("panels.svg");
        let mut log = sample(Scale::Log10);
        log.title = "log panel";
        let empty = Chart {
            title: "empty",
            x_label: "x",
            y_label: "y",
            x_scale: Scale::Log10,
            y_scale: Scale::Linear,
            curves: vec![Curve {
                label: "nothing".into(),
                points: vec![(f64::NAN, 1.0), (0.0, f64::INFINITY)],
                dashed: true,
            }],
            markers: vec![],
        };
        write_panels(&panels_path, &[sample(Scale::Linear), log, empty], 500, 400).unwrap();
        let text = std::fs::read_to_string(&panels_path).unwrap();
        assert!(text.contains("<svg"));
        for label in [
            "solid curve",
            "dashed curve",
            "paper table",
            "log panel",
            "nothing",
        ] {
            assert!(text.contains(label), "missing {label}");
        }

        let empty_path = dir.join("empty.svg");
        Chart {
            title: "",
            x_label: "",
            y_label: "",
            x_scale: Scale::Linear,
            y_scale: Scale::Linear,
            curves: vec![],
            markers: vec![],
        }
        .write_svg(&empty_path)
        .unwrap();
        assert!(std::fs::read_to_string(&empty_path)
            .unwrap()
            .contains("<svg"));

        let csv = dir.join("deep/table.csv");
        let rows = vec![vec![0.1, 1.0 / 3.0], vec![1e-300, -2.5]];
        write_csv(&csv, &["a/H", "C1"], &rows).unwrap();
        let text = std::fs::read_to_string(&csv).unwrap();
        let mut lines = text.lines();
        assert_eq!(lines.next(), Some("a/H,C1"));
        let back: Vec<f64> = lines
            .next()
            .unwrap()
            .split(',')
            .map(|s| s.parse().unwrap())
            .collect();
        assert_eq!(back, rows[0]);

        std::fs::remove_dir_all(&dir).ok();
    }

    #[test]
    fn ranges_have_margins_and_defaults() {
        let r = Scale::Linear.range([0.0, 10.0].into_iter());
        assert!((r.start + 0.5).abs() < 1e-12 && (r.end - 10.5).abs() < 1e-12);
        assert_eq!(Scale::Linear.range([f64::NAN].into_iter()), 0.0..1.0);
        let r = Scale::Log10.range([-1.0, 1.0, 100.0].into_iter());
        assert!((r.start.log10() + 0.1).abs() < 1e-12 && (r.end.log10() - 2.1).abs() < 1e-12);
        assert_eq!(tick_label(0.30000000000000004, 0.0), "0.3");
        assert_eq!(tick_label(1e-6, 0.0), "1e-6");
        assert_eq!(tick_label(-2.22e-16, 2.0), "0");
        assert_eq!(tick_label(0.25, 5.0), "0.25");
        assert_eq!(tick_label(100.0, 500.0), "100");
        // a sub-decade log axis still gets labelled ticks.
        let t = log_ticks(0.12, 0.9, 10, false);
        assert!(
            t.len() >= 3 && t.iter().all(|&v| (0.12..=0.9).contains(&v)),
            "{t:?}"
        );
        let t = log_ticks(1e-6, 1e6, 5, false);
        assert!(t.len() <= 5 && t.len() >= 2, "{t:?}");
    }
}
