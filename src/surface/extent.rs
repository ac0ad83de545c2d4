//! where a field that vanishes like a square root at a closed curve (the pressure at the
//! contact edge, the traction deficit $fp - |q|$ at the stick edge) reaches zero, from its
//! projections.
//!
//! the projection of such a field along lines, $P(x) = \int v(x, y)\,dy$, vanishes *linearly*
//! at the curve's extent: for $v = k\sqrt{1 - x^2/c_x^2 - y^2/c_y^2}$ exactly
//! $P = \tfrac\pi2 kc_y(1 - x^2/c_x^2)$, and for an axisymmetric pressure $P \propto G(x)$,
//! Copson's function of the Fredholm formulation, which is smooth and has a simple zero at
//! $x = a$ (the Abel transform). A column sum of cells is an integral over the whole chord,
//! so it averages the staircase noise of the discrete zone's boundary that makes cell
//! counts and pointwise fits of $v$ jump; its zero is found by a least-squares cubic in $x$
//! through the last twelve non-zero columns but the outermost (fewer, and a lower degree,
//! when the zone spans fewer columns). Measured on the normal solutions (the Nystrom radius
//! is 1): $|a - 1| \le 2\cdot10^{-5}$ at 255 cells and beyond for Hertz, Table 1 at
//! a/H = 2 and 5, against $4\cdot10^{-3}$ for the previous pointwise fit of $p^2$ at a/H = 5.

/// the fitted zero of the projections along $x$ (columns, giving the extent along $x$) or
/// along $y$, of a field on a grid of `nx` x `ny` cells of side `h` (row-major, $i$ along
/// $x$) with the centre of cell (`cx`, `cy`) at the origin, symmetric about both axes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Extents {
    /// the zero's distance along $x$.
    pub x: f64,
    /// the zero's distance along $y$.
    pub y: f64,
}

/// least squares of `values` at `points` with a polynomial of degree `degree` in
/// $(x - x_0)/h$; returns the coefficients (`None` when singular).
fn polynomial_fit(points: &[(f64, f64)], degree: usize) -> Option<Vec<f64>> {
    let m = degree + 1;
    let mut a = vec![vec![0.0; m]; m];
    let mut b = vec![0.0; m];
    for &(x, y) in points {
        let mut p = vec![1.0; m];
        for k in 1..m {
            p[k] = p[k - 1] * x;
        }
        for r in 0..m {
            b[r] += p[r] * y;
            for c in 0..m {
                a[r][c] += p[r] * p[c];
            }
        }
    }
    for c in 0..m {
        let piv = (c..m).max_by(|&i, &j| a[i][c].abs().total_cmp(&a[j][c].abs()))?;
        a.swap(c, piv);
        b.swap(c, piv);
        if a[c][c].abs() < 1e-300 {
            return None;
        }
        for r in c + 1..m {
            let f = a[r][c] / a[c][c];
            let (upper, lower) = a.split_at_mut(r);
            for (x, &p) in lower[0][c..m].iter_mut().zip(&upper[c][c..m]) {
                *x -= f * p;
            }
            b[r] -= f * b[c];
        }
    }
    let mut x = vec![0.0; m];
    for r in (0..m).rev() {
        let s: f64 = (r + 1..m).map(|k| a[r][k] * x[k]).sum();
        x[r] = (b[r] - s) / a[r][r];
    }
    Some(x)
}

/// the zero of a projection sampled at `x_k = k h` ($k = 0, 1, \dots$), positive up to its
/// last positive sample.
fn projection_zero(projection: &[f64], h: f64, offset: f64) -> Option<f64> {
    // the end of the run of positive samples from the centre
    let last = projection
        .iter()
        .position(|&v| v <= 0.0)
        .unwrap_or(projection.len())
        .checked_sub(1)?;
    // the band: up to twelve columns, the outermost skipped when there are enough
    let skip = usize::from(last >= 6);
    let top = last - skip;
    let count = (top + 1).min(12);
    let degree = match count {
        0..=2 => 1.min(count.saturating_sub(1)),
        3..=5 => 1,
        6..=8 => 2,
        _ => 3,
    };
    // the linear zero through the last two samples: the fallback
    let linear = || {
        let (x1, v1) = (last as f64, projection[last]);
        let v0 = if last > 0 {
            projection[last - 1]
        } else {
            2.0 * v1
        };
        let slope = (v0 - v1).max(f64::MIN_POSITIVE);
        (x1 + offset + (v1 / slope).min(3.0)) * h
    };
    if count < 2 || degree == 0 {
        return Some(linear());
    }
    let points: Vec<(f64, f64)> = (top + 1 - count..=top)
        .map(|k| (k as f64 - last as f64, projection[k]))
        .collect();
    // the fit of the chosen degree, else the lower ones
    for d in (1..=degree).rev() {
        if let Some(z) = polynomial_fit(&points, d).and_then(|c| first_zero(&c, -(skip as f64))) {
            return Some((last as f64 + offset + z) * h);
        }
    }
    Some(linear())
}

/// the first zero of the polynomial `c` outwards from `start` (where it must be positive),
/// within three cells beyond the last positive column.
fn first_zero(c: &[f64], start: f64) -> Option<f64> {
    let f = |t: f64| c.iter().rev().fold(0.0, |s, &ck| s * t + ck);
    if f(start) <= 0.0 {
        return None;
    }
    let step = 0.05;
    let mut lo = start;
    while f(lo + step) > 0.0 {
        lo += step;
        if lo > 3.0 {
            return None;
        }
    }
    let mut hi = lo + step;
    for _ in 0..60 {
        let m = 0.5 * (lo + hi);
        if f(m) > 0.0 {
            lo = m;
        } else {
            hi = m;
        }
    }
    Some(0.5 * (lo + hi))
}

/// the extents of the zero set of `values` (>= 0, zero outside the zone) on a grid of `nx`
/// x `ny` cells of side `h` (row-major, $i$ along $x$) centred on the origin (an odd count
/// has a cell centred on the axis, an even one a cell face), symmetric about both axes; the
/// projections of the two halves of each axis are averaged. `None` when a projection has no
/// usable zero.
pub fn extents(values: &[f64], nx: usize, ny: usize, h: f64) -> Option<Extents> {
    let col = |i: usize| -> f64 { (0..ny).map(|j| values[i * ny + j]).sum::<f64>() * h };
    let row = |j: usize| -> f64 { (0..nx).map(|i| values[i * ny + j]).sum::<f64>() * h };
    // the samples at x_k = (k + offset) h, k = 0, 1, ..., and the offset
    let half = |n: usize, f: &dyn Fn(usize) -> f64| -> (Vec<f64>, f64) {
        if n % 2 == 1 {
            let c = n / 2;
            ((0..=c).map(|k| 0.5 * (f(c + k) + f(c - k))).collect(), 0.0)
        } else {
            let c = n / 2;
            (
                (0..c).map(|k| 0.5 * (f(c + k) + f(c - 1 - k))).collect(),
                0.5,
            )
        }
    };
    let (px, ox) = half(nx, &col);
    let (py, oy) = half(ny, &row);
    Some(Extents {
        x: projection_zero(&px, h, ox)?,
        y: projection_zero(&py, h, oy)?,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// an elliptic square-root field sampled at cell centres (80 and 74 cells per semi-axis):
    /// the projections' zeros recover both semi-axes to $2\cdot10^{-3}$ (centre samples are
    /// not cell averages, which limits the agreement).
    #[test]
    fn ellipse_axes() {
        let (n, h) = (201usize, 0.01);
        let (ax, ay) = (0.8, 0.74);
        let c = n / 2;
        let v: Vec<f64> = (0..n * n)
            .map(|k| {
                let (x, y) = ((k / n) as f64 - c as f64, (k % n) as f64 - c as f64);
                let t = 1.0 - (x * h / ax).powi(2) - (y * h / ay).powi(2);
                t.max(0.0).sqrt()
            })
            .collect();
        let e = extents(&v, n, n, h).unwrap();
        assert!((e.x / ax - 1.0).abs() < 2e-3, "{e:?}");
        assert!((e.y / ay - 1.0).abs() < 2e-3, "{e:?}");
    }
}
