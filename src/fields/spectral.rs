//! the layered part of the field as Hankel sums over a wavenumber rule: the layer's
//! correction beyond the half-space and the whole substrate field.
//!
//! # the ten sums
//! a traction with pressure spectrum $P$ and shear spectra $Q_0, Q_2$ ([`super::traction`])
//! drives, per wavevector $\xi = k(\cos\phi, \sin\phi)$, the pressure mode with $\hat p = 2\pi P$,
//! the in-plane shear mode with $\hat q_\parallel = 2\pi A\cos\phi$ and the antiplane mode with
//! $\hat q_\perp = -2\pi B\sin\phi$, $A = Q_0 - Q_2$, $B = Q_0 + Q_2$ (from
//! $\widehat{q_x+iq_y} = 2\pi[Q_0 - Q_2e^{2i\phi}]$). Rotating the mode stresses to $x, y$ and
//! integrating over $\phi$ with $\frac1{2\pi}\int e^{i\kappa\rho\cos(\phi-\theta)}e^{in\phi}d\phi
//! = i^nJ_n(\kappa\rho)e^{in\theta}$ gives every component from ten Hankel sums
//! $H_n[F] = \int_0^\infty\kappa F(\kappa)J_n(\kappa\rho)\,d\kappa$ (`docs/fields.md`):
//! with $N$, $L$, $T$ the pressure, shear and antiplane mode fields of [`crate::kernels::depth`],
//! $$ a_0 = H_0[PN_{zz}],\ b_0 = H_0[P\tfrac{N_{xx}+N_{yy}}2],\ b_2 = H_2[P\tfrac{N_{xx}-N_{yy}}2],\ c_1 = H_1[PN_{xz}], $$
//! $$ t_1 = H_1[AL_{zz}],\ t_0 = H_0[\tfrac{AL_{xz}+BT_{yz}}2],\ t_2 = H_2[\tfrac{AL_{xz}-BT_{yz}}2], $$
//! $$ u_1 = H_1[\tfrac{A(3L_{xx}+L_{yy})+2BT_{xy}}4],\ v_1 = H_1[\tfrac{A(L_{xx}+3L_{yy})-2BT_{xy}}4],\
//!    u_3 = H_3[\tfrac{A(L_{xx}-L_{yy})-2BT_{xy}}4], $$
//! $$ \sigma_{zz} = a_0 - t_1\cos\theta,\quad \sigma_{xz} = -c_1\cos\theta + t_0 - t_2\cos2\theta,\quad
//!    \sigma_{yz} = -c_1\sin\theta - t_2\sin2\theta, $$
//! $$ \sigma_{xx} = b_0 - b_2\cos2\theta - u_1\cos\theta + u_3\cos3\theta,\quad
//!    \sigma_{yy} = b_0 + b_2\cos2\theta - v_1\cos\theta - u_3\cos3\theta, $$
//! $$ \sigma_{xy} = -b_2\sin2\theta - \tfrac{u_1-v_1}2\sin\theta + u_3\sin3\theta . $$
//! The same sums serve the half-space part ([`super::copson`], with the modes' polynomials)
//! and, here, the correction and the substrate.
//!
//! # the sums over the rule
//! in $\beta = \kappa H/a$: $H_n[F](\rho) = \lambda^2\int\beta F J_n(\lambda\beta\rho)d\beta$, on a
//! composite Gauss rule ([`wavenumber_rule`]): truncated where the correction's size $s(\beta)$
//! (its largest component at the surface and on both sides of the interface, times $\beta$) has
//! fallen below $10^{-17}$ of its peak, panels no wider than `panel_phase` over
//! $\lambda(\rho_{\max} + 1)$ (the phase of $\cos\lambda\beta t\,J_n(\lambda\beta\rho)$), graded
//! towards 0 and halved wherever the rule disagrees with its two halves on $s$ by more than
//! $10^{-14}$ of $\int s$ (the sharp features of stiff layers near $\beta = 0$). The spectra and the
//! modes' depth-independent coefficients are computed once per node; each depth costs two
//! exponentials per node, and only the nodes below $\beta_{\max}/d$ (the decay rate $d$ below). Two routes sum them: Poisson's integral over Chebyshev tables
//! ([`crate::poisson`], one table set per depth, the fast route for many radii at one depth)
//! and libm's Bessel functions (single points and the slow twin). The correction decays like
//! $e^{-d\beta}$, $d = 2 - z/H$ in the layer and $z/H$ in the substrate ($\ge 1$), which sets the
//! $\theta$ rule at $\lambda\rho/d$.

use crate::kernels::depth::ModeCoefficients;
use crate::kernels::{LayeredBody, ModeField, ModeLoad};
use crate::poisson::{theta_intervals, PoissonRule, Trig, TrigTables};
use crate::quadrature::{gauss_legendre, Rule};
use crate::transform::BetaRule;

use super::traction::Spectrum;

/// the Bessel order of each of the ten sums.
pub(crate) const ORDERS: [u8; 10] = [0, 0, 2, 1, 1, 0, 2, 1, 1, 3];

/// the coefficients of $(P, A, B)$ in each sum, from the three mode fields (module docs).
pub(crate) fn combos(p: &ModeField, s: &ModeField, a: &ModeField) -> [[f64; 3]; 10] {
    [
        [p.szz, 0.0, 0.0],
        [0.5 * (p.sxx + p.syy), 0.0, 0.0],
        [0.5 * (p.sxx - p.syy), 0.0, 0.0],
        [p.sxz, 0.0, 0.0],
        [0.0, s.szz, 0.0],
        [0.0, 0.5 * s.sxz, 0.5 * a.syz],
        [0.0, 0.5 * s.sxz, -0.5 * a.syz],
        [0.0, 0.25 * (3.0 * s.sxx + s.syy), 0.5 * a.sxy],
        [0.0, 0.25 * (s.sxx + 3.0 * s.syy), -0.5 * a.sxy],
        [0.0, 0.25 * (s.sxx - s.syy), -0.5 * a.sxy],
    ]
}

/// the six Cartesian stresses from the ten sums at polar angle $\theta$ (module docs):
/// `[xx, yy, zz, xy, xz, yz]`.
pub(crate) fn assemble(h: &[f64; 10], theta: f64) -> [f64; 6] {
    let [a0, b0, b2, c1, t1, t0, t2, u1, v1, u3] = *h;
    let (s1, c1t) = theta.sin_cos();
    let (s2, c2) = (2.0 * s1 * c1t, c1t * c1t - s1 * s1);
    let (s3, c3) = (s2 * c1t + c2 * s1, c2 * c1t - s2 * s1);
    [
        b0 - b2 * c2 - u1 * c1t + u3 * c3,
        b0 + b2 * c2 - v1 * c1t - u3 * c3,
        a0 - t1 * c1t,
        -b2 * s2 - 0.5 * (u1 - v1) * s1 + u3 * s3,
        -c1 * c1t + t0 - t2 * c2,
        -c1 * s1 - t2 * s2,
    ]
}

/// which of the ten sums a traction needs: the normal ones (0..4) and the tangential ones.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct Needs {
    pub(crate) normal: bool,
    pub(crate) shear: bool,
}

/// the wavenumber nodes with everything that does not depend on the depth.
#[derive(Debug, Clone)]
pub(crate) struct Nodes {
    body: LayeredBody,
    lambda: f64,
    needs: Needs,
    /// $\beta_m$.
    beta: Vec<f64>,
    /// $w_m\lambda^2\beta_m$ times $P$, $A$, $B$ at $\kappa = \lambda\beta_m$.
    spectra: [Vec<f64>; 3],
    /// pressure, shear, antiplane coefficients per node (those needed).
    modes: [Vec<ModeCoefficients>; 3],
    rho_max: f64,
    poisson: PoissonRule,
}

/// the ten sums' amplitudes at one depth (unused sums empty), on the first `active` nodes.
pub(crate) struct Amplitudes {
    pub(crate) amps: [Vec<f64>; 10],
    /// the nodes below the depth's truncation $\beta_{\max}/d + 4$.
    active: usize,
    /// the decay rate $d$ of the correction in $\beta$ at this depth (module docs).
    pub(crate) decay: f64,
}

impl Nodes {
    /// the rule and the per-node data for the spectra $(P, A, B)$ up to radius `rho_max`.
    pub(crate) fn new(
        body: &LayeredBody,
        lambda: f64,
        spectra: [&Spectrum; 3],
        rho_max: f64,
        beta_spec: BetaRule,
        poisson: PoissonRule,
    ) -> Self {
        let needs = Needs {
            normal: !spectra[0].is_empty(),
            shear: !(spectra[1].is_empty() && spectra[2].is_empty()),
        };
        let loads: Vec<ModeLoad> = [
            (needs.normal, ModeLoad::Pressure),
            (needs.shear, ModeLoad::Shear),
            (needs.shear, ModeLoad::Antiplane),
        ]
        .iter()
        .filter(|(n, _)| *n)
        .map(|&(_, l)| l)
        .collect();
        let rigid = body.materials().is_rigid_substrate();
        // the size of the correction: its stresses at the surface (e^{-2 beta}) and on both
        // sides of the interface (e^{-beta}, the slowest decay), as a root sum of squares
        // (smooth in beta: a max or sum of magnitudes would have kinks that the rule's
        // adaptive halving chases)
        let size = |b: f64| -> f64 {
            let mut sq = 0.0;
            for &l in &loads {
                let mc = body.mode_coefficients(l, b);
                let mut add = |f: ModeField| {
                    sq += f.sxx * f.sxx
                        + f.syy * f.syy
                        + f.szz * f.szz
                        + f.sxy * f.sxy
                        + f.sxz * f.sxz
                        + f.syz * f.syz;
                };
                add(body.mode_correction(&mc, 0.0, false));
                add(body.mode_correction(&mc, 1.0, false));
                if !rigid {
                    add(body.mode_correction(&mc, 1.0, true));
                }
            }
            b * sq.sqrt()
        };
        let rule = wavenumber_rule(&size, lambda * (rho_max + 1.0), beta_spec);
        let pref = lambda * lambda;
        let spectra_at = |s: &Spectrum| -> Vec<f64> {
            if s.is_empty() {
                return vec![];
            }
            rule.nodes
                .iter()
                .zip(&rule.weights)
                .map(|(&b, &w)| pref * w * b * s.value(lambda * b))
                .collect()
        };
        let modes = [ModeLoad::Pressure, ModeLoad::Shear, ModeLoad::Antiplane].map(|l| {
            if loads.contains(&l) {
                rule.nodes
                    .iter()
                    .map(|&b| body.mode_coefficients(l, b))
                    .collect()
            } else {
                vec![]
            }
        });
        Nodes {
            body: *body,
            lambda,
            needs,
            spectra: spectra.map(spectra_at),
            beta: rule.nodes,
            modes,
            rho_max,
            poisson,
        }
    }

    /// number of nodes.
    pub(crate) fn len(&self) -> usize {
        self.beta.len()
    }

    /// the amplitudes of the ten sums at depth `depth_h` $= z/H$: the correction in the layer,
    /// the whole field in the substrate (`substrate`, `depth_h` $\ge 1$).
    pub(crate) fn amplitudes(&self, depth_h: f64, substrate: bool) -> Amplitudes {
        let decay = if substrate { depth_h } else { 2.0 - depth_h }.max(1.0);
        let beta_max = self.beta.last().copied().unwrap_or(0.0);
        let cut = beta_max / decay + 4.0;
        let n = self.beta.partition_point(|&b| b <= cut);
        let mut amps: [Vec<f64>; 10] = Default::default();
        let zero = ModeField::default();
        let range = |normal: bool| if normal { 0..4 } else { 4..10 };
        for (group, on) in [(true, self.needs.normal), (false, self.needs.shear)] {
            if !on {
                continue;
            }
            for k in range(group) {
                amps[k] = vec![0.0; n];
            }
        }
        for m in 0..n {
            let p = if self.needs.normal {
                self.body
                    .mode_correction(&self.modes[0][m], depth_h, substrate)
            } else {
                zero
            };
            let (s, a) = if self.needs.shear {
                (
                    self.body
                        .mode_correction(&self.modes[1][m], depth_h, substrate),
                    self.body
                        .mode_correction(&self.modes[2][m], depth_h, substrate),
                )
            } else {
                (zero, zero)
            };
            let co = combos(&p, &s, &a);
            for (k, c) in co.iter().enumerate() {
                if amps[k].is_empty() {
                    continue;
                }
                let mut v = 0.0;
                for (sp, &ck) in c.iter().enumerate() {
                    if ck != 0.0 && !self.spectra[sp].is_empty() {
                        v += ck * self.spectra[sp][m];
                    }
                }
                amps[k][m] = v;
            }
        }
        Amplitudes {
            amps,
            active: n,
            decay,
        }
    }

    /// the ten sums at radius $\rho$ by libm's Bessel functions.
    pub(crate) fn sums_direct(&self, a: &Amplitudes, rho: f64) -> [f64; 10] {
        let mut out = [0.0; 10];
        for (m, &b) in self.beta[..a.active].iter().enumerate() {
            let x = self.lambda * b * rho;
            let j = bessel_0_to_3(x);
            for k in 0..10 {
                if !a.amps[k].is_empty() {
                    out[k] += a.amps[k][m] * j[ORDERS[k] as usize];
                }
            }
        }
        out
    }

    /// Poisson tables of the sums at one depth (the fast route for many radii).
    pub(crate) fn tables(&self, a: &Amplitudes) -> Tables {
        let x_max = self.lambda * self.rho_max;
        let d = self.poisson.degree;
        let kind = |k: usize| {
            if ORDERS[k] % 2 == 0 {
                Trig::Cos
            } else {
                Trig::Sin
            }
        };
        let beta = &self.beta[..a.active];
        let normal = self.needs.normal.then(|| {
            TrigTables::<4>::new(
                beta,
                [&a.amps[0], &a.amps[1], &a.amps[2], &a.amps[3]],
                [kind(0), kind(1), kind(2), kind(3)],
                x_max,
                d,
            )
        });
        let shear = self.needs.shear.then(|| {
            TrigTables::<6>::new(
                beta,
                [
                    &a.amps[4], &a.amps[5], &a.amps[6], &a.amps[7], &a.amps[8], &a.amps[9],
                ],
                [kind(4), kind(5), kind(6), kind(7), kind(8), kind(9)],
                x_max,
                d,
            )
        });
        Tables {
            normal,
            shear,
            decay: a.decay,
        }
    }

    /// the ten sums at radius $\rho \le \rho_{\max}$ from the tables.
    pub(crate) fn sums_fast(&self, t: &Tables, rho: f64) -> [f64; 10] {
        let r = self.lambda * rho;
        let m = theta_intervals(r / t.decay, self.poisson.theta_factor);
        let mut out = [0.0; 10];
        if let Some(tab) = &t.normal {
            let v = tab.hankel(r, [0, 0, 2, 1], m);
            out[..4].copy_from_slice(&v);
        }
        if let Some(tab) = &t.shear {
            let v = tab.hankel(r, [1, 0, 2, 1, 1, 3], m);
            out[4..].copy_from_slice(&v);
        }
        out
    }
}

/// the composite rule of the wavenumber sums (module docs) for the size function `size`,
/// oscillations up to $\cos\beta x_{\max}$; nodes in increasing order.
pub(crate) fn wavenumber_rule(size: &dyn Fn(f64) -> f64, x_max: f64, spec: BetaRule) -> Rule {
    // truncation: the first integer B >= 4 beyond which size (1 + b) stays below 1e-17 of the
    // peak at B, B + 1/2, B + 1
    let mut peak = 0.0f64;
    let mut b = 0.0;
    while b < 4.0 {
        peak = peak.max(size(b).abs());
        b += 0.125;
    }
    let mut beta_max = 4.0;
    while beta_max < 400.0 {
        peak = peak.max(size(beta_max).abs());
        if [beta_max, beta_max + 0.5, beta_max + 1.0]
            .iter()
            .all(|&x| size(x).abs() * (1.0 + x) <= 1e-17 * peak)
        {
            break;
        }
        beta_max += 1.0;
    }
    let (gx, gw) = gauss_legendre(spec.gauss_points);
    let quad = |a: f64, b: f64| -> f64 {
        let (c, h) = (0.5 * (a + b), 0.5 * (b - a));
        gx.iter()
            .zip(&gw)
            .map(|(x, w)| h * w * size(c + h * x))
            .sum()
    };
    let h = (spec.panel_phase / x_max.max(1e-300)).min(1.0);
    let n = (beta_max / h).ceil().max(1.0) as usize;
    let h = beta_max / n as f64;
    let mut breaks = vec![0.0, h / 64.0, h / 16.0, h / 4.0];
    breaks.extend((1..=n).map(|i| h * i as f64));
    let total: f64 = breaks
        .windows(2)
        .map(|p| {
            let (c, hh) = (0.5 * (p[0] + p[1]), 0.5 * (p[1] - p[0]));
            gx.iter()
                .zip(&gw)
                .map(|(x, w)| hh * w * size(c + hh * x).abs())
                .sum::<f64>()
        })
        .sum::<f64>()
        .max(f64::MIN_POSITIVE);
    let mut panels: Vec<(f64, f64)> = Vec::new();
    let mut stack: Vec<(f64, f64, usize)> =
        breaks.windows(2).rev().map(|p| (p[0], p[1], 0)).collect();
    while let Some((a, b, depth)) = stack.pop() {
        let m = 0.5 * (a + b);
        let whole = quad(a, b);
        let halves = quad(a, m) + quad(m, b);
        if (whole - halves).abs() <= 1e-14 * total || depth >= 30 {
            panels.push((a, b));
        } else {
            stack.push((m, b, depth + 1));
            stack.push((a, m, depth + 1));
        }
    }
    let mut rule = Rule::default();
    for (a, b) in panels {
        let (c, hh) = (0.5 * (a + b), 0.5 * (b - a));
        for (x, w) in gx.iter().zip(&gw) {
            rule.nodes.push(c + hh * x);
            rule.weights.push(hh * w);
        }
    }
    rule
}

/// the Poisson tables of one depth.
pub(crate) struct Tables {
    normal: Option<TrigTables<4>>,
    shear: Option<TrigTables<6>>,
    decay: f64,
}

/// $J_0(x) .. J_3(x)$: libm's $j_0$, $j_1$; $J_2$, $J_3$ by the upward recurrence for
/// $x \ge 1/2$ (where its absolute error stays below $\sim 10\varepsilon$: only absolute
/// errors matter in the sums) and by eight terms of the power series below ($10^{-18}$ there).
pub(crate) fn bessel_0_to_3(x: f64) -> [f64; 4] {
    let (j0, j1) = (libm::j0(x), libm::j1(x));
    if x >= 0.5 {
        let j2 = 2.0 / x * j1 - j0;
        let j3 = 4.0 / x * j2 - j1;
        [j0, j1, j2, j3]
    } else {
        // J_n(x) = (x/2)^n sum_k (-x^2/4)^k / (k! (k+n)!)
        let h = 0.5 * x;
        let q = -h * h;
        let series = |n: usize, first: f64| {
            let (mut term, mut sum) = (first, first);
            for k in 1..8 {
                term *= q / (k * (k + n)) as f64;
                sum += term;
            }
            sum
        };
        [j0, j1, series(2, h * h / 2.0), series(3, h * h * h / 6.0)]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// the recurrence and the series against libm's $j_n$ over the arguments the sums use.
    #[test]
    fn bessel_functions_match_libm() {
        let mut worst = 0.0f64;
        let mut at = 0.0;
        let mut x = 1e-8;
        while x < 2000.0 {
            let j = bessel_0_to_3(x);
            for (n, jn) in j.iter().enumerate().skip(2) {
                let d = (jn - libm::jn(n as i32, x)).abs();
                if d > worst {
                    worst = d;
                    at = x;
                }
            }
            x *= 1.01;
        }
        println!("J2, J3 vs libm: max abs difference {worst:.2e} at x = {at}");
        // the recurrence just above x = 1/2 multiplies libm's rounding of j0, j1 by up to
        // (4/x)(2/x) = 32: 3e-15
        assert!(worst < 3e-15, "{worst:.2e}");
    }

    /// the Poisson route of order 3 (the sum the shear's $u_3$ needs) against libm's $j_3$.
    #[test]
    fn poisson_order_three_is_libms_j3() {
        let mut worst = 0.0f64;
        for &b in &[0.3, 1.0, 4.0, 9.0] {
            let amps = [1.0];
            let tab = TrigTables::<1>::new(&[b], [&amps], [Trig::Sin], 12.0, 28);
            for k in 0..=120 {
                let r = 0.1 * k as f64;
                let m = (0.5 * b * r).ceil() as usize + 12;
                let [j3] = tab.hankel(r, [3], m);
                worst = worst.max((j3 - libm::jn(3, b * r)).abs());
            }
        }
        println!("Poisson J3 vs libm: max abs difference {worst:.2e}");
        assert!(worst < 1e-13, "{worst:.2e}");
    }
}
