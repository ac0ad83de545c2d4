//! accuracy by grid refinement: Richardson extrapolation over a sequence of grids, with an
//! error estimate that also covers irregular convergence.
//!
//! on grids of cell sizes $h_1 > \dots > h_m$ (ratio about $\sqrt2$) an output has
//! $v(h) = v_0 + c\,h^p + \text{(contact-edge quantisation)}$. With the two-grid extrapolation
//! $R_k(p) = v_k + (v_k - v_{k-1})/((h_{k-1}/h_k)^p - 1)$ the returned value is $R_m(p)$ at the
//! nominal order $p$ of the output, and the estimate is the largest of
//! * $|R_m(p) - R_{m-1}(p)|$: how much the extrapolation still moves (it is large where the
//!   quantisation makes the sequence irregular);
//! * $|R_m(p) - R_m(p - \tfrac12)|$: its sensitivity to the assumed order;
//! * a floor (the solvers' tolerance times the value).
//!
//! `tests/surface_refinement.rs` checks the estimate against far-refined solutions.

use crate::error::{Error, Result};

/// an extrapolated output.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Extrapolated {
    /// the extrapolated value $R_m(p)$.
    pub value: f64,
    /// its error estimate (absolute).
    pub estimate: f64,
    /// the value on the finest grid.
    pub finest: f64,
}

fn richardson(h0: f64, v0: f64, h1: f64, v1: f64, order: f64) -> f64 {
    v1 + (v1 - v0) / ((h0 / h1).powf(order) - 1.0)
}

/// the number of grids, once `h` is strictly decreasing with at least `fewest` entries and
/// `values` holds one finite value per grid.
fn check_sequence(h: &[f64], values: &[f64], fewest: usize) -> Result<usize> {
    let m = h.len();
    if m < fewest || values.len() != m {
        let words = if fewest == 2 { "two" } else { "three" };
        return Err(Error::invalid(
            "grids",
            m,
            &format!("at least {words} grids, one value each"),
        ));
    }
    if h.windows(2)
        .any(|w| w[1].partial_cmp(&w[0]) != Some(std::cmp::Ordering::Less))
        || values.iter().any(|v| !v.is_finite())
    {
        return Err(Error::invalid(
            "grids",
            format!("{h:?}"),
            "strictly decreasing cell sizes with finite values",
        ));
    }
    Ok(m)
}

/// extrapolates `values` on cell sizes `h` (decreasing, at least three) at nominal order
/// `order`; `floor` is the smallest estimate (absolute).
pub fn extrapolate(h: &[f64], values: &[f64], order: f64, floor: f64) -> Result<Extrapolated> {
    let m = check_sequence(h, values, 3)?;
    let r = |k: usize, p: f64| richardson(h[k - 1], values[k - 1], h[k], values[k], p);
    let value = r(m - 1, order);
    let moving = (value - r(m - 2, order)).abs();
    let sensitivity = (value - r(m - 1, order - 0.5)).abs();
    Ok(Extrapolated {
        value,
        estimate: moving.max(sensitivity).max(floor),
        finest: values[m - 1],
    })
}

/// odd cell counts from `n_min` growing by about $\sqrt2$ up to `n_max` (at least three).
pub fn grid_sequence(n_min: usize, n_max: usize) -> Vec<usize> {
    let mut out = Vec::new();
    let mut x = n_min.max(9) as f64;
    while out.len() < 3 || (x.round() as usize) <= n_max {
        let mut n = x.round() as usize;
        if n % 2 == 0 {
            n += 1;
        }
        if out.last() != Some(&n) {
            out.push(n);
        }
        x *= std::f64::consts::SQRT_2;
    }
    out
}

/// $v_0$ and the RMS residual of the least-squares fit $v = v_0 + c\,h^p$ to the points.
fn line_fit(h: &[f64], v: &[f64], order: f64) -> (f64, f64) {
    let n = h.len() as f64;
    let x: Vec<f64> = h.iter().map(|h| h.powf(order)).collect();
    let (sx, sv) = (x.iter().sum::<f64>() / n, v.iter().sum::<f64>() / n);
    let (mut sxx, mut sxv) = (0.0, 0.0);
    for (xi, vi) in x.iter().zip(v) {
        sxx += (xi - sx) * (xi - sx);
        sxv += (xi - sx) * (vi - sv);
    }
    let c = if sxx > 0.0 { sxv / sxx } else { 0.0 };
    let v0 = sv - c * sx;
    let rr: f64 = x
        .iter()
        .zip(v)
        .map(|(xi, vi)| (v0 + c * xi - vi).powi(2))
        .sum();
    (v0, (rr / n).sqrt())
}

/// extrapolation by least squares over a window of grids, for outputs whose convergence
/// carries the noise of a staircase free boundary (stick-zone and contact-edge quantities).
///
/// the value is $v_0$ of the fit $v = v_0 + c\,h^p$ over the last `window` grids (at most as
/// many as there are, at least two); the estimate is the largest of its change when the window
/// moves one grid coarser, its change when the order is $p \pm \tfrac12$, twice the fit's RMS
/// residual (the noise, which a two-point extrapolation would amplify), and `floor`. With two
/// grids only, the value is the two-grid Richardson value and the estimate its change from the
/// finest grid's value.
pub fn fit_extrapolate(
    h: &[f64],
    values: &[f64],
    order: f64,
    window: usize,
    floor: f64,
) -> Result<Extrapolated> {
    let m = check_sequence(h, values, 2)?;
    let w = window.clamp(2, m);
    let last = |k: usize| (&h[k - w..k], &values[k - w..k]);
    let (hl, vl) = last(m);
    let (value, noise) = line_fit(hl, vl, order);
    let mut estimate = floor.max(2.0 * noise * (w as f64 / (w as f64 - 1.5).max(0.5)).sqrt());
    if m > w {
        let (hp, vp) = last(m - 1);
        estimate = estimate.max((value - line_fit(hp, vp, order).0).abs());
    } else {
        estimate = estimate.max((value - values[m - 1]).abs());
    }
    for p in [order - 0.5, order + 0.5] {
        estimate = estimate.max((value - line_fit(hl, vl, p).0).abs());
    }
    Ok(Extrapolated {
        value,
        estimate,
        finest: values[m - 1],
    })
}

/// the finest grid's value of an output whose convergence is dominated by the staircase
/// noise of a free boundary (stick-zone extents, the centre shear), with the estimate the
/// larger of its last two changes between grids (and `floor`): an extrapolation would amplify
/// the noise. At least three grids.
pub fn finest_with_scatter(values: &[f64], floor: f64) -> Result<Extrapolated> {
    let m = values.len();
    if m < 3 || values.iter().any(|v| !v.is_finite()) {
        return Err(Error::invalid(
            "grids",
            m,
            "at least three grids with finite values",
        ));
    }
    let d1 = (values[m - 1] - values[m - 2]).abs();
    let d2 = (values[m - 2] - values[m - 3]).abs();
    Ok(Extrapolated {
        value: values[m - 1],
        estimate: d1.max(d2).max(floor),
        finest: values[m - 1],
    })
}
