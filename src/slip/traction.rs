//! the micro-slip surface traction as data for [`crate::fields`].

use super::solve::{Approximation, SlipProblem};
use crate::error::{Error, Result};
use crate::fields::{Piece, Spectrum, SurfaceTraction, TractionPart};
use crate::fredholm::nystrom::half_range_rule;
use crate::quadrature::gauss_legendre;
use crate::tangential::shape::EvenLegendre;
use crate::transform::legendre::LegendreSeries;

/// the Legendre series of `f` on $[t_0, t_1]$ in $u = (2t - t_0 - t_1)/(t_1 - t_0)$, of degree
/// `degree` (Gauss projection with `degree + 32` points).
fn interval_series(f: impl Fn(f64) -> f64, lo: f64, hi: f64, degree: usize) -> Vec<f64> {
    let (x, w) = gauss_legendre(degree + 32);
    let (c, h) = (0.5 * (lo + hi), 0.5 * (hi - lo));
    let mut out = vec![0.0; degree + 1];
    for (&u, &wu) in x.iter().zip(&w) {
        let fv = wu * f(c + h * u);
        let (mut p0, mut p1) = (1.0, u);
        out[0] += 0.5 * fv;
        for (k, o) in out.iter_mut().enumerate().skip(1) {
            *o += 0.5 * (2 * k + 1) as f64 * fv * p1;
            let p2 = ((2 * k + 1) as f64 * u * p1 - k as f64 * p0) / (k + 1) as f64;
            p0 = p1;
            p1 = p2;
        }
    }
    out
}

/// $a f + b g$ of two coefficient lists.
fn combine(a: f64, f: &[f64], b: f64, g: &[f64]) -> Vec<f64> {
    let n = f.len().max(g.len());
    (0..n)
        .map(|k| a * f.get(k).copied().unwrap_or(0.0) + b * g.get(k).copied().unwrap_or(0.0))
        .collect()
}

impl SlipProblem {
    /// the surface shear under micro-slip at stick ratio $\gamma = c/a \in (0, 1)$ in the
    /// approximation `approximation`, over $P_x/(\pi a^2)$, lengths over $a$. The no-slip
    /// representation ([`crate::tangential::TangentialSolution::traction`]) with the piecewise
    /// functions of [`crate::slip`]: on the stick circle $X_1$ and $\Psi_1$ of the converged
    /// resolution (even Legendre series through its nodes, $\Psi_1/t^2$ as its own series), on
    /// the annulus $X_1 = -2f\Phi_0$, $\Psi_1 = \delta t^2\Phi_0$ ($\Phi_0$ Copson's function of
    /// the normal solution, projected on $[\gamma, 1]$); normalised by
    /// $2\int_0^1X_1$. Carries the slip solution's `error_estimate`. The traction is continuous
    /// (no edge singularity): the stick circle's series is shifted onto the annulus' value at
    /// $r = c$ (the extrapolation of its interpolant to $u = 1$ differs by the solution's
    /// accuracy or less).
    pub fn traction(
        &self,
        stick_ratio: f64,
        approximation: Approximation,
    ) -> Result<SurfaceTraction> {
        let sol = self.solve(stick_ratio, approximation)?;
        let n = sol.nodes;
        let raw = self.level(stick_ratio, approximation, n, 2 * n)?;
        let gamma = stick_ratio;
        let (hs, hw) = half_range_rule(n);
        let nu = self.normal().pair.nu();
        let eps = nu / (2.0 - nu);
        let (f, delta) = (raw.f, sol.delta_over_f * raw.f);
        // stick circle in u = t/gamma: X1(gamma u), h = Psi1/t^2, t h = gamma u h, t^2 h = gamma^2 u^2 h
        let x1 = EvenLegendre::through(&hs, &hw, &raw.x1).coeffs().to_vec();
        let h_vals: Vec<f64> = raw
            .psi1
            .iter()
            .zip(&hs)
            .map(|(p, u)| p / (gamma * u).powi(2))
            .collect();
        let h = LegendreSeries {
            coeffs: EvenLegendre::through(&hs, &hw, &h_vals).coeffs().to_vec(),
        };
        let th: Vec<f64> = h.times_t().coeffs.iter().map(|c| gamma * c).collect();
        let t2h: Vec<f64> = h
            .times_t()
            .times_t()
            .coeffs
            .iter()
            .map(|c| gamma * gamma * c)
            .collect();
        // annulus: Phi0, t Phi0, t^2 Phi0 on [gamma, 1] (t = c + h u: t g = c g + h (u g))
        let normal = self.normal();
        let degree = normal.g.coeffs().len() + 8;
        let phi = interval_series(|t| normal.copson(t), gamma, 1.0, degree);
        let (c, hh) = (0.5 * (gamma + 1.0), 0.5 * (1.0 - gamma));
        let times_t = |g: &[f64]| {
            let ug = LegendreSeries { coeffs: g.to_vec() }.times_t().coeffs;
            combine(c, g, hh, &ug)
        };
        let tphi = times_t(&phi);
        let t2phi = times_t(&tphi);
        // the load: int_0^1 X1 = gamma a_0(X1) + 2 h b_0(-2 f Phi0)
        let integral = gamma * x1[0] + 2.0 * hh * (-2.0 * f * phi[0]);
        if !(integral.is_finite() && integral != 0.0) {
            return Err(Error::not_converged(
                "micro-slip traction",
                format!("a degenerate load integral {integral}"),
            ));
        }
        let s = 1.0 / (2.0 * integral);
        // Q0: cos X1 + eps Psi1, sin -eps Psi1/t; Q2: cos -Psi1, sin Psi1/t
        let ann_q0_cos = combine(-2.0 * f * s, &phi, s * eps * delta, &t2phi);
        let ann_q2_cos = combine(0.0, &[], -s * delta, &t2phi);
        // (42a,b) make the traction continuous at r = c; the interpolant of the stick-circle
        // values reaches u = 1 only by extrapolation beyond the last Gauss node, so its value
        // there is shifted (by the constant term: the series stays even) onto the annulus'
        // value, a change at the level of the solution's own accuracy that keeps the traction
        // continuous to rounding (no spurious edge singularity at the stick boundary)
        let continuous = |mut stick: Vec<f64>, annulus: &[f64]| {
            if stick.is_empty() {
                stick.push(0.0);
            }
            let at_end: f64 = stick.iter().sum();
            let from_annulus: f64 = annulus
                .iter()
                .enumerate()
                .map(|(k, v)| if k % 2 == 0 { *v } else { -*v })
                .sum();
            stick[0] += from_annulus - at_end;
            stick
        };
        let stick_q0 = Piece::centred(
            gamma,
            continuous(combine(s, &x1, s * eps, &t2h), &ann_q0_cos),
            combine(0.0, &[], -s * eps, &th),
        );
        let stick_q2 = Piece::centred(
            gamma,
            continuous(combine(0.0, &[], -s, &t2h), &ann_q2_cos),
            combine(0.0, &[], s, &th),
        );
        let ann_q0 = Piece::interval(
            gamma,
            1.0,
            ann_q0_cos,
            combine(0.0, &[], -s * eps * delta, &tphi),
        );
        let ann_q2 = Piece::interval(gamma, 1.0, ann_q2_cos, combine(0.0, &[], s * delta, &tphi));
        let q2_pieces = if approximation == Approximation::Soft {
            vec![]
        } else {
            vec![stick_q2, ann_q2]
        };
        // the unit P_x/(pi a^2) exactly: Q0(0) = int q0 rho d rho = 1/2 (the continuity shift
        // moved it by the same relative amount as the interpolant's extrapolation error)
        let symmetric = Spectrum {
            pieces: vec![stick_q0, ann_q0],
        };
        let unit = 0.5 / symmetric.value(0.0);
        let shear = SurfaceTraction {
            parts: vec![TractionPart::Shear {
                symmetric,
                asymmetric: Spectrum { pieces: q2_pieces },
            }],
            error_estimate: sol.error_estimate,
        };
        Ok(shear.scaled(unit))
    }

    /// the whole load case over the mean pressure $P_z/(\pi a^2)$: the normal pressure plus the
    /// micro-slip shear ([`Self::traction`]) times $P_x/P_z = f\,P_x/(fP_z)$ for the friction
    /// coefficient `friction`. Refused: a negative or non-finite `friction`.
    pub fn load_case_traction(
        &self,
        stick_ratio: f64,
        approximation: Approximation,
        friction: f64,
    ) -> Result<SurfaceTraction> {
        if !(friction.is_finite() && friction >= 0.0) {
            return Err(Error::invalid("friction", friction, "a finite number >= 0"));
        }
        let sol = self.solve(stick_ratio, approximation)?;
        let shear = self.traction(stick_ratio, approximation)?;
        Ok(self
            .normal()
            .traction()
            .plus(&shear.scaled(friction * sol.px_over_f_pz)))
    }
}
