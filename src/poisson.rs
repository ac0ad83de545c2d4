//! Hankel-type sums through Poisson's integral: the fast route of the interface stresses.
//!
//! every interface stress is a discretised Hankel integral
//! $I(r) = \sum_m a_m J_n(\beta_m r)$ ($n = 0, 1, 2$) over the nodes $\beta_m$ of the
//! spectrum's $\beta$ rule. Evaluating it at every radius costs one Bessel function per node
//! (libm's `j0`/`j1`/`jn`, about 130 ns each); instead, Poisson's and Bessel's integrals
//! $$ J_0(x) = \frac2\pi\int_0^{\pi/2}\cos(x\sin\theta)\,d\theta,\quad
//!    J_1(x) = \frac2\pi\int_0^{\pi/2}\sin\theta\,\sin(x\sin\theta)\,d\theta,\quad
//!    J_2(x) = \frac2\pi\int_0^{\pi/2}\cos2\theta\,\cos(x\sin\theta)\,d\theta $$
//! (from $J_n(x) = \frac1\pi\int_0^\pi\cos(n\theta - x\sin\theta)\,d\theta$, the odd part under
//! $\theta \to \pi - \theta$ dropping out) turn the sum into one $\theta$ integral of a
//! trigonometric sum that does not depend on $r$:
//! $$ I(r) = \frac2\pi\int_0^{\pi/2} w_n(\theta)\, F(r\sin\theta)\,d\theta, \qquad
//!    F(x) = \sum_m a_m \cos\beta_m x\ \ (n = 0, 2), \quad F(x) = \sum_m a_m\sin\beta_m x\ \ (n = 1), $$
//! $w_0 = 1$, $w_1 = \sin\theta$, $w_2 = \cos 2\theta$. $F$ is the (discretised) cosine or
//! sine transform of the spectrum; it is tabulated once on $[0, r_{\max}]$ and every radius
//! costs one $\theta$ quadrature of Chebyshev evaluations.
//!
//! This is an identity on the *same* discrete $\beta$ sum as the slow twin (the Bessel sum),
//! so the two routes differ only by the two approximation errors below, both spectrally
//! small and each tested by a refined rule; the $\beta$ quadrature itself (and the transform
//! $\hat G$ of the solution inside the spectrum) is shared, and is tested against the closed
//! forms (Huber, Cerruti-Mindlin). Building the tables with
//! [`crate::transform::CosineTransform`] instead would need the spectrum, with its
//! $\hat G(\beta)$ (a $t$ quadrature per call), at every node of the transform's own adaptive
//! rule, and the $e^{-\beta}$ decay of the interface spectra would need the rescaling
//! $F_A(x) = 2F_{A_2}(2x)$, $A_2(\beta) = A(2\beta)$; summing the already tabulated spectrum is
//! simpler to make exact and cheaper.
//!
//! # the tables
//! the spectra decay like $e^{-\beta}$ (the interface is at depth $H$). On a panel of
//! half-width $h$ the degree-$D$ Chebyshev interpolant of $\cos\beta x$ errs by about
//! $2|J_{D+1}(\beta h)| \le 2(\beta h/2)^{D+1}/(D+1)!$, and
//! $\max_\beta e^{-\beta}\beta^{D+1}/(D+1)! \approx 1/\sqrt{2\pi(D+1)}$, so the table errs by
//! about $(h/2)^{D+1}/\sqrt{D}$ of $\sum_m|a_m|$: panels of width $\le 1$ ($h \le 1/2$) and
//! $D = 28$ give $10^{-18}$. The samples at the Chebyshev-Lobatto points of one panel need
//! one `sin_cos` per node and panel: $\cos\beta(c + ht) = \cos\beta c\cos\beta ht -
//! \sin\beta c\sin\beta h t$, the $\beta h t_j$ factors being the same on every panel.
//!
//! # the $\theta$ rule
//! $w_n(\theta)F(r\sin\theta)$ is $2\pi$-periodic, even about $0$ and about $\pi/2$, so the
//! trapezoid rule with $M$ intervals on $[0, \pi/2]$ (half weights at the ends) is the
//! periodic trapezoid rule with $N = 4M$ points, which integrates
//! $e^{i(x\sin\theta - n\theta)}$ up to aliasing: it returns $J_n(x) + \sum_{k\ne0}\pm J_{n+kN}(x)$.
//! For the sum over an $e^{-\beta}$ spectrum the aliasing is
//! $\sim\int_0^\infty e^{-\beta}J_N(\beta r)\,d\beta = q^N/\sqrt{1+r^2}$,
//! $q = (\sqrt{1+r^2}-1)/r$ (equivalently: $F$ is analytic in $|\Im x| < 1$, and
//! $r\sin\theta$ stays there for $|\Im\theta| < \operatorname{asinh}(1/r)$). Asking
//! $q^N \le e^{-50}$ (margin for the polynomial factors of the spectra) gives
//! $M = 12.5/\ln(1/q) + 4$, about $12.5\,r$ for large $r$, 15 at $r = 1$.
//! Tested: the Poisson integrals against libm at this rule, and the stresses against a
//! doubled rule and against the Bessel sums.

use std::f64::consts::PI;

/// accuracy controls of the fast route: the $\theta$ rule and the Chebyshev tables.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PoissonRule {
    /// multiplies the number of $\theta$ intervals of [`theta_intervals`].
    pub theta_factor: f64,
    /// degree of the Chebyshev series on each panel (width $\le 1$) of $x$.
    pub degree: usize,
    /// the even Legendre series of the normal solution $G$ behind $\hat G(\beta)$
    /// ([`crate::transform::legendre`]) has this many times the degree of its Chebyshev
    /// series on $[0, 1]$, plus 16 (its even extension to $[-1, 1]$ needs about twice: with
    /// one time the peaks of Fig. 4 moved by 2.5e-13, with two they agree with three to 1.6e-14).
    pub moment_factor: usize,
}

impl Default for PoissonRule {
    fn default() -> Self {
        PoissonRule {
            theta_factor: 1.0,
            degree: 28,
            moment_factor: 2,
        }
    }
}

impl PoissonRule {
    /// the second rule the convergence tests compare against: twice the $\theta$ intervals,
    /// degree 36, three times the Legendre degree.
    pub fn refined() -> Self {
        PoissonRule {
            theta_factor: 2.0,
            degree: 36,
            moment_factor: 3,
        }
    }
}

/// trapezoid intervals $M$ on $[0, \pi/2]$ for radius argument $r = \lambda\rho$ (see the
/// module docs), times `factor`.
pub fn theta_intervals(r: f64, factor: f64) -> usize {
    let r = r.abs();
    // q = (sqrt(1 + r^2) - 1)/r, written without cancellation
    let q = r / ((1.0 + r * r).sqrt() + 1.0);
    let m = if q > 0.0 { 12.5 / (-q.ln()) } else { 0.0 };
    ((factor * (m + 4.0)).ceil() as usize).max(2)
}

/// the trigonometric function of a table.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Trig {
    /// $\sum_m a_m\cos\beta_m x$ (for $J_0$, $J_2$).
    Cos,
    /// $\sum_m a_m\sin\beta_m x$ (for $J_1$).
    Sin,
}

/// `K` trigonometric sums $F_k(x)$ on $[0, x_{\max}]$ as piecewise Chebyshev series on
/// uniform panels of width $\le 1$, evaluated together.
#[derive(Debug, Clone)]
pub struct TrigTables<const K: usize> {
    width: f64,
    degree: usize,
    panels: usize,
    /// coefficient $i$ of panel $p$ at `p * (degree + 1) + i`, one entry per table.
    coeffs: Vec<[f64; K]>,
}

impl<const K: usize> TrigTables<K> {
    /// tabulates $F_k(x) = \sum_m a_{km}\,\mathrm{trig}_k(\beta_m x)$, $a_{km}$ =
    /// `amps[k][m]`, on $[0, x_{\max}]$ with series of degree `degree`.
    pub fn new(
        beta: &[f64],
        amps: [&[f64]; K],
        kinds: [Trig; K],
        x_max: f64,
        degree: usize,
    ) -> Self {
        let d = degree.max(2);
        let x_max = x_max.max(1e-6);
        let panels = (x_max.ceil() as usize).max(1);
        let width = x_max * (1.0 + 1e-12) / panels as f64;
        let h = 0.5 * width;
        let t: Vec<f64> = (0..=d).map(|j| (PI * j as f64 / d as f64).cos()).collect();
        let nb = beta.len();
        let mut ct = vec![0.0; nb * (d + 1)];
        let mut st = vec![0.0; nb * (d + 1)];
        for (m, &b) in beta.iter().enumerate() {
            // the Lobatto points are symmetric, t_{d-j} = -t_j: one sin_cos serves both
            for j in 0..=d / 2 {
                let (s, c) = (b * h * t[j]).sin_cos();
                ct[m * (d + 1) + j] = c;
                st[m * (d + 1) + j] = s;
                ct[m * (d + 1) + d - j] = c;
                st[m * (d + 1) + d - j] = -s;
            }
            if d % 2 == 0 {
                ct[m * (d + 1) + d / 2] = 1.0;
                st[m * (d + 1) + d / 2] = 0.0;
            }
        }
        // e^{i b c_p} for the panel centres c_p = (2p + 1) h, by rotation through e^{2 i b h},
        // restarted exactly every 8 panels (the drift of 8 complex products is a few ulps)
        let steps: Vec<(f64, f64)> = beta.iter().map(|&b| (2.0 * b * h).sin_cos()).collect();
        let mut phase: Vec<(f64, f64)> = vec![(0.0, 1.0); nb];
        let table: Vec<f64> = (0..2 * d)
            .map(|m| (PI * m as f64 / d as f64).cos())
            .collect();
        let mut coeffs = Vec::with_capacity(panels * (d + 1));
        let mut values = vec![[0.0; K]; d + 1];
        for p in 0..panels {
            let c = h * (2 * p + 1) as f64;
            for v in values.iter_mut() {
                *v = [0.0; K];
            }
            for (m, &b) in beta.iter().enumerate() {
                let (sc, cc) = if p % 8 == 0 {
                    (b * c).sin_cos()
                } else {
                    let ((s0, c0), (ss, cs)) = (phase[m], steps[m]);
                    (s0 * cs + c0 * ss, c0 * cs - s0 * ss)
                };
                phase[m] = (sc, cc);
                // cos b(c + h t) = cc ct - sc st,  sin b(c + h t) = sc ct + cc st
                let mut ca = [0.0; K];
                let mut cb = [0.0; K];
                for k in 0..K {
                    let a = amps[k][m];
                    match kinds[k] {
                        Trig::Cos => {
                            ca[k] = a * cc;
                            cb[k] = -a * sc;
                        }
                        Trig::Sin => {
                            ca[k] = a * sc;
                            cb[k] = a * cc;
                        }
                    }
                }
                let ctm = &ct[m * (d + 1)..(m + 1) * (d + 1)];
                let stm = &st[m * (d + 1)..(m + 1) * (d + 1)];
                for j in 0..=d {
                    for k in 0..K {
                        values[j][k] += ca[k] * ctm[j] + cb[k] * stm[j];
                    }
                }
            }
            // DCT-I: the Chebyshev coefficients of the interpolant through the Lobatto values
            for i in 0..=d {
                let mut s = [0.0; K];
                for (j, v) in values.iter().enumerate() {
                    let half = if j == 0 || j == d { 0.5 } else { 1.0 };
                    let cs = half * table[(i * j) % (2 * d)];
                    for k in 0..K {
                        s[k] += cs * v[k];
                    }
                }
                let half = if i == 0 || i == d { 0.5 } else { 1.0 };
                coeffs.push(s.map(|v| 2.0 * half * v / d as f64));
            }
        }
        TrigTables {
            width,
            degree: d,
            panels,
            coeffs,
        }
    }

    /// the covered range.
    pub fn x_max(&self) -> f64 {
        self.width * self.panels as f64
    }

    /// $(F_0(x), \dots, F_{K-1}(x))$ for $0 \le x \le x_{\max}$ (one interleaved Clenshaw pass).
    pub fn eval(&self, x: f64) -> [f64; K] {
        let d = self.degree;
        let p = ((x / self.width) as usize).min(self.panels - 1);
        let h = 0.5 * self.width;
        let t = (x - h * (2 * p + 1) as f64) / h;
        crate::numerics::clenshaw_many(&self.coeffs[p * (d + 1)..(p + 1) * (d + 1)], t)
    }

    /// $I_k(r) = \sum_m a_{km} J_{n_k}(\beta_m r)$, $n_k$ = `orders[k]` (0 and 2 with
    /// [`Trig::Cos`] tables, 1 and 3 with [`Trig::Sin`]; $w_3 = \sin3\theta$), by the trapezoid rule with `intervals`
    /// intervals on $[0, \pi/2]$; $0 \le r \le x_{\max}$.
    pub fn hankel(&self, r: f64, orders: [u8; K], intervals: usize) -> [f64; K] {
        let m = intervals.max(1);
        let dt = 0.5 * PI / m as f64;
        let mut acc = [0.0; K];
        // sin, cos of the nodes by rotation through dt, restarted exactly every 16 nodes
        // (the drift of 16 complex products is a few ulps)
        let (step_s, step_c) = dt.sin_cos();
        let (mut s, mut c) = (0.0f64, 1.0f64);
        for i in 0..=m {
            if i % 16 == 0 {
                (s, c) = (dt * i as f64).sin_cos();
            } else {
                (s, c) = (s * step_c + c * step_s, c * step_c - s * step_s);
            }
            let end = if i == 0 || i == m { 0.5 } else { 1.0 };
            let f = self.eval((r * s).min(self.x_max()));
            for k in 0..K {
                let w = match orders[k] {
                    0 => 1.0,
                    1 => s,
                    2 => c * c - s * s,
                    // J_3(x) = (2/pi) int_0^{pi/2} sin(3 theta) sin(x sin theta) d theta
                    _ => s * (3.0 - 4.0 * s * s),
                };
                acc[k] += end * w * f[k];
            }
        }
        // (2/pi) * (pi / (2 m)) = 1/m
        acc.map(|v| v / m as f64)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn poisson_integrals_are_libms_bessel_functions() {
        // one node of unit amplitude: the tables' Hankel sum is J_n(beta r) itself, through
        // both approximations (Chebyshev table, trapezoid rule)
        let mut worst: f64 = 0.0;
        // single nodes up to beta = 9: an e^{-beta} spectrum has weight below 1e-4 beyond
        for &b in &[0.3, 1.0, 4.0, 9.0] {
            let amps = [1.0];
            let tab = TrigTables::<3>::new(
                &[b],
                [&amps, &amps, &amps],
                [Trig::Cos, Trig::Sin, Trig::Cos],
                12.0,
                28,
            );
            for k in 0..=120 {
                let r = 0.1 * k as f64;
                // one node: the aliasing J_{4M}(beta r) vanishes once 4M > 2 beta r + 48
                let m = (0.5 * b * r).ceil() as usize + 12;
                let [j0, j1, j2] = tab.hankel(r, [0, 1, 2], m);
                let x = b * r;
                let d = (j0 - libm::j0(x))
                    .abs()
                    .max((j1 - libm::j1(x)).abs())
                    .max((j2 - libm::jn(2, x)).abs());
                worst = worst.max(d);
            }
        }
        println!("Poisson integrals vs libm: max abs difference {worst:.2e}");
        // rounding of an O(1) sum of ~500 terms and of the table: 1e-13
        assert!(worst < 1e-13, "{worst:.2e}");
    }

    #[test]
    fn theta_rule_is_exact_for_an_exponential_spectrum() {
        // sum over a fine rule of e^{-beta} cos / sin: the exact Hankel integrals are
        // int e^{-b} J0(b r) = 1/sqrt(1+r^2) and int e^{-b} J1(b r) = (1 - 1/sqrt(1+r^2))/r
        let rule = crate::quadrature::composite_rule(
            &(0..=400).map(|k| 0.125 * k as f64).collect::<Vec<_>>(),
            16,
        );
        let amps: Vec<f64> = rule
            .nodes
            .iter()
            .zip(&rule.weights)
            .map(|(&b, &w)| w * (-b).exp())
            .collect();
        let tab = TrigTables::<2>::new(
            &rule.nodes,
            [&amps, &amps],
            [Trig::Cos, Trig::Sin],
            30.0,
            28,
        );
        let mut worst: f64 = 0.0;
        for k in 0..=60 {
            let r = 0.5 * k as f64;
            let [i0, i1] = tab.hankel(r, [0, 1], theta_intervals(r, 1.0));
            let s = (1.0 + r * r).sqrt();
            let e1 = if r > 0.0 { (1.0 - 1.0 / s) / r } else { 0.0 };
            worst = worst.max((i0 - 1.0 / s).abs()).max((i1 - e1).abs());
        }
        println!("e^-b spectrum: max abs difference from the closed forms {worst:.2e}");
        assert!(worst < 1e-14, "{worst:.2e}");
    }
}
