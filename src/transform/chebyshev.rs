//! Chebyshev series on an interval, and piecewise Chebyshev interpolants on uniform panels.
//!
//! a series $f(x) = \sum_{k=0}^{n} c_k T_k(t)$, $t = (2x - a - b)/(b - a)$, is built from
//! values at the Chebyshev-Lobatto points and differentiated and integrated exactly.

/// a Chebyshev series on $[a, b]$.
#[derive(Debug, Clone)]
pub struct ChebSeries {
    a: f64,
    b: f64,
    coeffs: Vec<f64>,
}

impl ChebSeries {
    /// Chebyshev-Lobatto points $x_j = \tfrac{a+b}{2} + \tfrac{b-a}{2}\cos(\pi j/n)$, $j = 0..n$.
    pub fn lobatto_points(a: f64, b: f64, n: usize) -> Vec<f64> {
        (0..=n)
            .map(|j| {
                let t = (std::f64::consts::PI * j as f64 / n as f64).cos();
                0.5 * (a + b) + 0.5 * (b - a) * t
            })
            .collect()
    }

    /// the interpolant of degree `n` through values at [`Self::lobatto_points`] (DCT-I).
    pub fn from_lobatto_values(a: f64, b: f64, values: &[f64]) -> Self {
        let n = values.len() - 1;
        let nf = n as f64;
        // cos(pi j k / n) depends on j k mod 2n only: one table of 2n cosines
        let table: Vec<f64> = (0..2 * n.max(1))
            .map(|m| (std::f64::consts::PI * m as f64 / nf).cos())
            .collect();
        let coeffs = (0..=n)
            .map(|k| {
                let mut s = 0.0;
                for (j, &v) in values.iter().enumerate() {
                    let half = if j == 0 || j == n { 0.5 } else { 1.0 };
                    s += half * v * table[(j * k) % (2 * n.max(1))];
                }
                let half = if k == 0 || k == n { 0.5 } else { 1.0 };
                2.0 * half * s / nf
            })
            .collect();
        ChebSeries { a, b, coeffs }
    }

    /// the series $\sum_k c_k T_k(t)$ on $[a, b]$ from its coefficients.
    pub fn from_coeffs(a: f64, b: f64, coeffs: Vec<f64>) -> Self {
        assert!(
            !coeffs.is_empty(),
            "a Chebyshev series needs at least one coefficient"
        );
        ChebSeries { a, b, coeffs }
    }

    /// the right end $b$ of the interval.
    pub fn b(&self) -> f64 {
        self.b
    }

    /// the coefficients $c_k$.
    pub fn coeffs(&self) -> &[f64] {
        &self.coeffs
    }

    /// value at `x` (Clenshaw).
    pub fn eval(&self, x: f64) -> f64 {
        let t = (2.0 * x - self.a - self.b) / (self.b - self.a);
        crate::numerics::clenshaw(&self.coeffs, t)
    }

    /// the derivative in $x$, as a series of one degree less.
    pub fn derivative(&self) -> Self {
        let n = self.coeffs.len() - 1;
        let mut d = vec![0.0; n.max(1) + 1];
        // c'_{k-1} = c'_{k+1} + 2 k c_k
        for k in (1..=n).rev() {
            let next = if k < n { d[k + 1] } else { 0.0 };
            d[k - 1] = next + 2.0 * k as f64 * self.coeffs[k];
        }
        d[0] *= 0.5;
        d.truncate(n.max(1));
        let scale = 2.0 / (self.b - self.a);
        for v in &mut d {
            *v *= scale;
        }
        ChebSeries {
            a: self.a,
            b: self.b,
            coeffs: d,
        }
    }

    /// the antiderivative in $x$ that vanishes at $a$, one degree more.
    pub fn antiderivative(&self) -> Self {
        let n = self.coeffs.len() - 1;
        let c = |k: usize| if k <= n { self.coeffs[k] } else { 0.0 };
        let mut s = vec![0.0; n + 2];
        for (k, sk) in s.iter_mut().enumerate().skip(1) {
            // integral of T_k: T_{k+1}/(2(k+1)) - T_{k-1}/(2(k-1)); collected per output degree
            let cm = if k == 1 { 2.0 * c(0) } else { c(k - 1) };
            *sk = (cm - c(k + 1)) / (2.0 * k as f64);
        }
        let scale = 0.5 * (self.b - self.a);
        for v in &mut s {
            *v *= scale;
        }
        let mut out = ChebSeries {
            a: self.a,
            b: self.b,
            coeffs: s,
        };
        let at_a = out.eval(self.a);
        out.coeffs[0] -= at_a;
        out
    }

    /// size of the trailing coefficients, a measure of the truncation error.
    pub fn tail(&self) -> f64 {
        let n = self.coeffs.len();
        self.coeffs[n.saturating_sub(3)..]
            .iter()
            .fold(0.0f64, |m, c| m.max(c.abs()))
    }
}

/// a function on $[0, x_{\max}]$ as Chebyshev series on uniform panels, with a continuous
/// antiderivative assembled panel by panel.
#[derive(Debug, Clone)]
pub struct PiecewiseCheb {
    width: f64,
    panels: Vec<ChebSeries>,
    /// value of the function at each panel's left end (used to chain antiderivatives).
    offsets: Vec<f64>,
    /// the evaluation table: per panel its centre, inverse half-width, offset and the
    /// coefficients padded to `stride` (contiguous, for fast Clenshaw sums).
    flat: Vec<f64>,
    stride: usize,
    inv_width: f64,
}

impl PiecewiseCheb {
    /// from per-panel series; `offsets[i]` is added on panel `i`.
    pub fn new(width: f64, panels: Vec<ChebSeries>, offsets: Vec<f64>) -> Self {
        let ncoef = panels.iter().map(|p| p.coeffs.len()).max().unwrap_or(1);
        let stride = ncoef + 3;
        let mut flat = vec![0.0; stride * panels.len()];
        for (i, p) in panels.iter().enumerate() {
            let row = &mut flat[i * stride..(i + 1) * stride];
            row[0] = 0.5 * (p.a + p.b);
            row[1] = 2.0 / (p.b - p.a);
            row[2] = offsets[i];
            row[3..3 + p.coeffs.len()].copy_from_slice(&p.coeffs);
        }
        PiecewiseCheb {
            width,
            panels,
            offsets,
            flat,
            stride,
            inv_width: 1.0 / width,
        }
    }

    fn row(&self, x: f64) -> &[f64] {
        let i = ((x * self.inv_width) as usize).min(self.panels.len() - 1);
        &self.flat[i * self.stride..(i + 1) * self.stride]
    }

    /// values at two points at once (two interleaved Clenshaw sums: the kernels of the
    /// integral equations always need $F$ at $\lambda(\sigma - \tau)$ and $\lambda(\sigma + \tau)$).
    pub fn eval_pair(&self, x: f64, y: f64) -> (f64, f64) {
        let (rx, ry) = (self.row(x), self.row(y));
        let tx = (x - rx[0]) * rx[1];
        let ty = (y - ry[0]) * ry[1];
        let (a, b) = crate::numerics::clenshaw_pair(&rx[3..], tx, &ry[3..], ty);
        (rx[2] + a, ry[2] + b)
    }

    /// upper end of the covered interval.
    pub fn x_max(&self) -> f64 {
        self.width * self.panels.len() as f64
    }

    /// value at `0 <= x <= x_max`.
    pub fn eval(&self, x: f64) -> f64 {
        let r = self.row(x);
        let t = (x - r[0]) * r[1];
        r[2] + crate::numerics::clenshaw(&r[3..], t)
    }

    /// the derivative, panel by panel.
    pub fn derivative(&self) -> Self {
        let panels: Vec<_> = self.panels.iter().map(|p| p.derivative()).collect();
        let offsets = vec![0.0; panels.len()];
        PiecewiseCheb::new(self.width, panels, offsets)
    }

    /// the antiderivative vanishing at 0, continuous across panels.
    pub fn antiderivative(&self) -> Self {
        let panels: Vec<_> = self.panels.iter().map(|p| p.antiderivative()).collect();
        let mut offsets = Vec::with_capacity(panels.len());
        let mut acc = 0.0;
        for (i, p) in panels.iter().enumerate() {
            offsets.push(acc);
            let right = self.width * (i + 1) as f64;
            // the panel antiderivative vanishes at its left end; the added offset term
            // self.offsets[i] (a constant on the panel) integrates to offsets * width
            acc += p.eval(right) + self.offsets[i] * self.width;
        }
        // fold the constant offsets of this function into the new panels as linear terms
        let panels = panels
            .into_iter()
            .enumerate()
            .map(|(i, mut p)| {
                let c = self.offsets[i];
                if c != 0.0 {
                    // + c (x - left) = c h (1 + t) on the panel, h its half-width
                    let h = 0.5 * self.width;
                    p.coeffs[0] += c * h; // c (x - left) = c h (1 + t)
                    if p.coeffs.len() < 2 {
                        p.coeffs.push(0.0);
                    }
                    p.coeffs[1] += c * h;
                }
                p
            })
            .collect();
        PiecewiseCheb::new(self.width, panels, offsets)
    }

    /// the largest trailing-coefficient size over the panels.
    pub fn tail(&self) -> f64 {
        self.panels.iter().fold(0.0f64, |m, p| m.max(p.tail()))
    }
}
