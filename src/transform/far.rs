//! the cosine transform at large $x$ without an $O(x_{\max}^2)$ table: the existing Chebyshev
//! table for $|x| \le X_0$, and beyond $X_0$ a rotated contour.
//!
//! # method
//! $F(x) = \Re\int_0^\infty K(\beta)e^{i\beta x}d\beta$. $K$ is analytic in the right
//! half-plane away from the zeros of its denominator, which lie off the real axis (for stiff
//! layers close to the origin near $\arg\beta = \pi/4$). In a pole-free sector
//! $0 \le \arg\beta \le \varphi$ the ray $\beta = te^{i\varphi}$ gives
//! $$ F(x) = \Re\Big[e^{i\varphi}\int_0^\infty K(te^{i\varphi})\,e^{ixte^{i\varphi}}\,dt\Big], $$
//! whose integrand decays like $e^{-t(x\sin\varphi + 2\cos\varphi)}$: a composite Gauss rule in
//! $s = t(x\sin\varphi + 2\cos\varphi)$ on $[0, 46]$ with a few hundred nodes, for any $x$.
//! $F$ is analytic in $|\arg x| < \varphi$, so it
//! is a Chebyshev series of fixed degree ([`FAR_DEGREE`]) on geometric panels
//! $[a, 2^{1/4}a]$ from values at Lobatto points;
//! $F'$ is its derivative, and $F_1$, $F_2$ continue from the table's values at $X_0$ by exact
//! integration of the series.
//!
//! # checks
//! the sector is not assumed pole-free: both routes must agree at $x = X_0$ and $0.75X_0$ to
//! [`JUNCTION_LIMIT`] of the scale $\max(1, |F(0)|)$; a missed pole adds its residue term
//! $\propto e^{-x\Im\beta_0}$ there. The angle is halved (from $\pi/6$, three times) until they
//! agree, and construction fails loudly otherwise. `tests/thin_transform.rs` compares with the
//! full table, with [`super::direct`] and with the asymptotic series
//! $F(x) \sim -K'(0)/x^2 + K'''(0)/x^4$.

use std::f64::consts::PI;

use num_complex::Complex64;

use super::{BetaRule, ChebSeries, CosineTransform};
use crate::error::{Error, Result};
use crate::kernels::complex::AnalyticKernel;
use crate::quadrature::gauss_legendre;

/// where the rotated contour takes over from the Chebyshev table.
pub const X0: f64 = 32.0;
/// geometric panels per doubling of $x$: $[a, 2^{1/4}a]$.
pub const PANELS_PER_OCTAVE: usize = 4;
/// degree of the Chebyshev series on each geometric panel (the measured tail is below
/// 1e-17 of the scale, `tests/thin_transform.rs`).
pub const FAR_DEGREE: usize = 20;
/// largest disagreement of the two routes at the junction, relative to $\max(1, |F(0)|)$:
/// the table itself is good to about 2e-16 of the scale (`tests/transform.rs`).
pub const JUNCTION_LIMIT: f64 = 2e-14;

/// $F$, $F'$, $F_1$, $F_2$ of a kernel on $|x| \le x_{\max}$: a table near the origin and
/// geometric panels beyond [`X0`].
#[derive(Debug, Clone)]
pub struct WideTransform {
    near: CosineTransform,
    far: Option<FarTable>,
    x_max: f64,
}

#[derive(Debug, Clone)]
struct FarTable {
    x0: f64,
    /// the value series flat for fast evaluation: per panel its centre, inverse half-width
    /// and the `FAR_DEGREE + 1` coefficients.
    flat: Vec<f64>,
    value: Vec<ChebSeries>,
    derivative: Vec<ChebSeries>,
    first: Vec<ChebSeries>,
    second: Vec<ChebSeries>,
    /// the ray angle used.
    angle: f64,
    /// the measured disagreement at the junction, relative to the scale.
    junction: f64,
}

/// $2^{1/4}, 2^{1/2}, 2^{3/4}$: the inner panel ends of an octave.
const QUARTERS: [f64; 3] = [
    1.189_207_115_002_721,
    std::f64::consts::SQRT_2,
    1.681_792_830_507_429,
];

/// the ray rule for $x \ge a$: nodes $\beta_k = t_ke^{i\varphi}$ with weights, in
/// $s = t(a\sin\varphi + 2\cos\varphi)$ on $[0, 46]$ (where the integrand of $x = a$ has decayed
/// by $e^{-46}$; larger $x$ decay faster): graded panels near $s = 0$ (sharp features of stiff
/// layers near $\beta = 0$), then panels of width $3\min(1, 1.7\tan\varphi)$ (at most about
/// 11 radians of the oscillation $e^{ix\Re\beta}$ per panel up to $x = 2^{1/4}a$), 16 Gauss
/// points each (12 points on width-4 panels missed the junction check by 2e-10 for a stiff
/// layer). The kernel values are computed once per panel of $x$.
struct Ray {
    beta: Vec<Complex64>,
    /// $w_k K(\beta_k) e^{i\varphi}\,dt/ds$.
    weighted: Vec<Complex64>,
}

impl Ray {
    fn new(kernel: &dyn AnalyticKernel, a: f64, angle: f64) -> Self {
        let (gx, gw) = gauss_legendre(16);
        let width = 3.0 * (1.7 * angle.tan()).min(1.0);
        let mut breaks: Vec<f64> = vec![0.0, 0.01, 0.04, 0.15, 0.4, 1.0];
        while *breaks.last().unwrap_or(&46.0) < 46.0 {
            let b = breaks.last().copied().unwrap_or(0.0) + width;
            breaks.push(b.min(46.0));
        }
        let dir = Complex64::from_polar(1.0, angle);
        let rate = a * angle.sin() + 2.0 * angle.cos();
        let (mut beta, mut weighted) = (Vec::new(), Vec::new());
        for p in breaks.windows(2) {
            let (c, h) = (0.5 * (p[0] + p[1]), 0.5 * (p[1] - p[0]));
            for (x, v) in gx.iter().zip(&gw) {
                let b = dir * ((c + h * x) / rate);
                beta.push(b);
                weighted.push(h * v / rate * dir * kernel.complex(b));
            }
        }
        Ray { beta, weighted }
    }

    /// $F(x)$ for $x \ge a$.
    fn value(&self, x: f64) -> f64 {
        let mut sum = Complex64::new(0.0, 0.0);
        for (b, w) in self.beta.iter().zip(&self.weighted) {
            sum += w * (Complex64::new(0.0, x) * b).exp();
        }
        sum.re
    }
}

impl WideTransform {
    /// the transform of `kernel` on $|x| \le x_{\max}$ with the default $\beta$ rule.
    pub fn new(kernel: &dyn AnalyticKernel, x_max: f64) -> Result<Self> {
        Self::with_rule(kernel, x_max, BetaRule::default())
    }

    /// as [`Self::new`] with an explicit $\beta$ rule for the table part.
    pub fn with_rule(kernel: &dyn AnalyticKernel, x_max: f64, rule: BetaRule) -> Result<Self> {
        if !(x_max.is_finite() && x_max > 0.0) {
            return Err(Error::invalid("x_max", x_max, "a finite range > 0"));
        }
        let near_range = x_max.min(X0);
        let near = CosineTransform::with_rule(|b| kernel.value(b), near_range, rule);
        let far = if x_max > near.x_max() {
            Some(FarTable::build(kernel, &near, x_max)?)
        } else {
            None
        };
        Ok(WideTransform { near, far, x_max })
    }

    /// the covered range.
    pub fn x_max(&self) -> f64 {
        self.x_max
    }

    /// the ray angle of the far part and the measured junction disagreement (relative to
    /// $\max(1, |F(0)|)$), or `None` when the table covers the range.
    pub fn junction(&self) -> Option<(f64, f64)> {
        self.far.as_ref().map(|f| (f.angle, f.junction))
    }

    /// $(X_0, \sin\varphi)$: beyond $X_0$, $F$ is analytic in the discs $|z - x| < x\sin\varphi$
    /// (the sector of the ray that agreed with the table); `None` without far panels.
    pub fn sector(&self) -> Option<(f64, f64)> {
        self.far.as_ref().map(|f| (f.x0, f.angle.sin()))
    }

    /// Chebyshev coefficients held (table and far panels), a measure of the memory.
    pub fn coefficients(&self) -> usize {
        self.near.samples()
            + self
                .far
                .as_ref()
                .map_or(0, |f| 4 * f.value.len() * (FAR_DEGREE + 2))
    }

    fn far_panel(&self, x: f64) -> Option<(&FarTable, usize)> {
        match &self.far {
            Some(f) if x > f.x0 => {
                // octave from the exponent bits of x/x0, quarter from the mantissa
                let r = x / f.x0;
                let bits = r.to_bits();
                let octave = ((bits >> 52) & 0x7ff) as i64 - 1023;
                let mant = f64::from_bits((bits & 0x000f_ffff_ffff_ffff) | 0x3ff0_0000_0000_0000);
                let quarter = QUARTERS.iter().filter(|&&q| mant >= q).count();
                let k =
                    (octave.max(0) as usize * PANELS_PER_OCTAVE + quarter).min(f.value.len() - 1);
                Some((f, k))
            }
            _ => None,
        }
    }

    /// $F(x)$.
    pub fn value(&self, x: f64) -> f64 {
        let a = x.abs();
        match self.far_panel(a) {
            Some((f, k)) => {
                const STRIDE: usize = FAR_DEGREE + 3;
                let row = &f.flat[k * STRIDE..(k + 1) * STRIDE];
                let t = (a - row[0]) * row[1];
                let (mut b1, mut b2) = (0.0, 0.0);
                for &c in row[3..].iter().rev() {
                    let b0 = c + 2.0 * t * b1 - b2;
                    b2 = b1;
                    b1 = b0;
                }
                row[2] + t * b1 - b2
            }
            None => self.near.value(a),
        }
    }

    /// $F'(x)$.
    pub fn derivative(&self, x: f64) -> f64 {
        let a = x.abs();
        x.signum()
            * match self.far_panel(a) {
                Some((f, k)) => f.derivative[k].eval(a),
                None => self.near.derivative(a),
            }
    }

    /// $F_1(x) = \int_0^x F$.
    pub fn first_integral(&self, x: f64) -> f64 {
        let a = x.abs();
        x.signum()
            * match self.far_panel(a) {
                Some((f, k)) => f.first[k].eval(a),
                None => self.near.first_integral(a),
            }
    }

    /// $F_2(x) = \int_0^x F_1$.
    pub fn second_integral(&self, x: f64) -> f64 {
        let a = x.abs();
        match self.far_panel(a) {
            Some((f, k)) => f.second[k].eval(a),
            None => self.near.second_integral(a),
        }
    }
}

impl FarTable {
    fn build(kernel: &dyn AnalyticKernel, near: &CosineTransform, x_max: f64) -> Result<Self> {
        let x0 = near.x_max();
        let scale = near.value(0.0).abs().max(1.0);
        // the ray angle: the largest of pi/6, pi/12, pi/24, pi/48 whose values agree with the
        // table at the junction
        let mut tried = Vec::new();
        let mut chosen = None;
        for k in 0..4 {
            let angle = PI / 6.0 / f64::from(1u32 << k);
            let d = [x0, 0.75 * x0]
                .iter()
                .map(|&x| (Ray::new(kernel, x, angle).value(x) - near.value(x)).abs() / scale)
                .fold(0.0f64, f64::max);
            if !d.is_finite() {
                tried.push(format!("{:.1} deg: non-finite", angle.to_degrees()));
                continue;
            }
            tried.push(format!("{:.1} deg: {d:.1e}", angle.to_degrees()));
            if d <= JUNCTION_LIMIT {
                chosen = Some((angle, d));
                break;
            }
        }
        let (angle, junction) = chosen.ok_or_else(|| {
            Error::not_converged(
                "large-x kernel transform",
                format!(
                    "the rotated contour and the table disagree at x = {x0} by more than \
                     {JUNCTION_LIMIT:.0e} of the scale for every ray angle tried ({}): the \
                     kernel has poles close to the real axis; use the dense solvers (their \
                     table covers the whole range)",
                    tried.join(", ")
                ),
            )
        })?;
        let panels = ((PANELS_PER_OCTAVE as f64 * (x_max / x0).log2())
            .ceil()
            .max(1.0)) as usize;
        let (mut value, mut derivative, mut first, mut second) =
            (Vec::new(), Vec::new(), Vec::new(), Vec::<ChebSeries>::new());
        let (mut f1_at, mut f2_at) = (near.first_integral(x0), near.second_integral(x0));
        for k in 0..panels {
            let a = if k == 0 { x0 } else { second[k - 1].b() };
            let b = x0 * panel_end(k);
            let xs = ChebSeries::lobatto_points(a, b, FAR_DEGREE);
            let ray = Ray::new(kernel, a, angle);
            let vals: Vec<f64> = xs.iter().map(|&x| ray.value(x)).collect();
            if vals.iter().any(|v| !v.is_finite()) {
                return Err(Error::not_converged(
                    "large-x kernel transform",
                    format!("a non-finite contour value on [{a}, {b}]"),
                ));
            }
            let f = ChebSeries::from_lobatto_values(a, b, &vals);
            let mut f1 = f.antiderivative();
            let mut c = f1.coeffs().to_vec();
            c[0] += f1_at;
            f1 = ChebSeries::from_coeffs(a, b, c);
            let mut f2 = f1.antiderivative();
            let mut c = f2.coeffs().to_vec();
            c[0] += f2_at;
            f2 = ChebSeries::from_coeffs(a, b, c);
            f1_at = f1.eval(b);
            f2_at = f2.eval(b);
            derivative.push(f.derivative());
            value.push(f);
            first.push(f1);
            second.push(f2);
        }
        let mut flat = Vec::with_capacity(value.len() * (FAR_DEGREE + 3));
        for (k, f) in value.iter().enumerate() {
            let a = if k == 0 { x0 } else { value[k - 1].b() };
            let b = f.b();
            let c = f.coeffs();
            flat.extend_from_slice(&[0.5 * (a + b), 2.0 / (b - a), c[0]]);
            flat.extend_from_slice(&c[1..]);
        }
        Ok(FarTable {
            x0,
            flat,
            value,
            derivative,
            first,
            second,
            angle,
            junction,
        })
    }
}

/// the right end of far panel `k` over $X_0$: $2^{(k+1)/4}$, exact at the octaves and equal to
/// the thresholds of the panel lookup.
fn panel_end(k: usize) -> f64 {
    let (octave, quarter) = ((k + 1) / PANELS_PER_OCTAVE, (k + 1) % PANELS_PER_OCTAVE);
    let base = f64::from(1u32 << octave.min(31));
    if quarter == 0 {
        base
    } else {
        base * QUARTERS[quarter - 1]
    }
}

/// the largest trailing Chebyshev coefficient of the far panels relative to the scale
/// $\max(1, |F(0)|)$ (the interpolation error estimate), or 0 without far panels.
pub fn far_tail(t: &WideTransform) -> f64 {
    let scale = t.near.value(0.0).abs().max(1.0);
    t.far.as_ref().map_or(0.0, |f| {
        f.value.iter().fold(0.0f64, |m, s| m.max(s.tail())) / scale
    })
}
