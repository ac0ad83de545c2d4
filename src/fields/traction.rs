//! a surface traction described by its spectra: what a solver hands to the field module.
//!
//! lengths are over the contact radius $a$ ($\rho = r/a$, wavenumber $\kappa = ka$), tractions
//! over a unit the producer states (the mean pressure $P_z/(\pi a^2)$ for a normal solution,
//! $P_x/(\pi a^2)$ for a tangential one). The traction on the body ($z$ into the body) is
//! * a pressure $p(\rho)$ (axisymmetric, pushing into the body), with the spectrum
//!   $P(\kappa) = \int_0^\infty p\,J_0(\kappa\rho)\,\rho\,d\rho$;
//! * a shear $q_x + iq_y = q_0(\rho) + q_2(\rho)e^{2i\theta}$, with the spectra of its harmonics
//!   $Q_0(\kappa) = \int_0^\infty q_0J_0(\kappa\rho)\rho\,d\rho$ and
//!   $Q_2(\kappa) = \int_0^\infty q_2J_2(\kappa\rho)\rho\,d\rho$.
//!
//! every spectrum is held in Copson's form, as finite cosine and sine transforms of
//! polynomials (Legendre series) on intervals of $t \in [0, 1]$:
//! $$ W(\kappa) = \sum_{\rm pieces}\int_{t_0}^{t_1}\Big[c(t)\cos\kappa t + s(t)\frac{\sin\kappa t}{\kappa}\Big]dt, $$
//! which is what the solvers have (the normal solution: $P = \int_0^1 g\cos\kappa t$; no slip:
//! $Q_0 = \int X\cos - \varepsilon\int Y\,\mathrm{qf}$, $Q_2 = \int Y\,\mathrm{qf}$ with
//! $\int Y\mathrm{qf}(\kappa t) = \kappa^{-1}\int tY/t^2\sin\kappa t - \int Y\cos\kappa t$; micro-slip:
//! the same on the stick circle and on the annulus). $W$ is exact at any $\kappa$
//! ([`Spectrum::value`], [`crate::transform::legendre`]), and the half-space part of the field
//! is integrated against $c$, $s$ directly ([`super::copson`]). The description is data, not a
//! closure over a solution; a gridded (FFT) traction would be one more [`TractionPart`].
//!
//! superposition: parts add ([`SurfaceTraction::plus`]), scale ([`SurfaceTraction::scaled`]).

use crate::error::{Error, Result};
use crate::transform::legendre::spherical_bessel_table;

/// one polynomial piece of a spectrum on $t \in [t_0, t_1] \subset [0, 1]$ (lengths over $a$).
///
/// a *centred* piece ($t_0 = 0$) holds its functions on $[-t_1, t_1]$ in $u = t/t_1$: the cosine
/// part even, the sine part odd (the other coefficients are zeroed by [`Piece::centred`]). An
/// interval piece ($t_0 > 0$) holds them in $u = (2t - t_0 - t_1)/(t_1 - t_0)$.
#[derive(Debug, Clone, PartialEq)]
pub struct Piece {
    /// $t_0$ (0 for a centred piece).
    pub lo: f64,
    /// $t_1$.
    pub hi: f64,
    /// Legendre coefficients of $c$ in $u$.
    pub cos: Vec<f64>,
    /// Legendre coefficients of $s$ in $u$.
    pub sin: Vec<f64>,
}

impl Piece {
    /// a centred piece on $[0, t_1]$ (`half_width` $= t_1$): `cos` even and `sin` odd in
    /// $u = t/t_1$ (their other coefficients are dropped).
    pub fn centred(half_width: f64, cos: Vec<f64>, sin: Vec<f64>) -> Self {
        let keep = |mut v: Vec<f64>, parity: usize| {
            for (n, c) in v.iter_mut().enumerate() {
                if n % 2 != parity {
                    *c = 0.0;
                }
            }
            trim(v)
        };
        Piece {
            lo: 0.0,
            hi: half_width,
            cos: keep(cos, 0),
            sin: keep(sin, 1),
        }
    }

    /// a piece on $[t_0, t_1]$, $t_0 > 0$, functions in $u = (2t - t_0 - t_1)/(t_1 - t_0)$.
    pub fn interval(lo: f64, hi: f64, cos: Vec<f64>, sin: Vec<f64>) -> Self {
        Piece {
            lo,
            hi,
            cos: trim(cos),
            sin: trim(sin),
        }
    }

    /// true for a centred piece.
    pub fn is_centred(&self) -> bool {
        self.lo == 0.0
    }

    /// the map $t = c + hu$: `(c, h)` (a centred piece: $(0, t_1)$).
    pub fn map(&self) -> (f64, f64) {
        if self.is_centred() {
            (0.0, self.hi)
        } else {
            (0.5 * (self.lo + self.hi), 0.5 * (self.hi - self.lo))
        }
    }

    fn scaled(&self, w: f64) -> Self {
        Piece {
            lo: self.lo,
            hi: self.hi,
            cos: self.cos.iter().map(|c| w * c).collect(),
            sin: self.sin.iter().map(|c| w * c).collect(),
        }
    }

    fn check(&self) -> Result<()> {
        let ok_range = self.lo.is_finite()
            && self.hi.is_finite()
            && self.lo >= 0.0
            && self.hi > self.lo
            && self.hi <= 1.0 + 1e-12;
        if !ok_range {
            return Err(Error::invalid(
                "traction piece",
                format!("[{}, {}]", self.lo, self.hi),
                "an interval 0 <= t0 < t1 <= 1 (lengths over the contact radius)",
            ));
        }
        if self.cos.iter().chain(&self.sin).any(|c| !c.is_finite()) {
            return Err(Error::invalid(
                "traction piece",
                "a non-finite coefficient",
                "finite Legendre coefficients",
            ));
        }
        Ok(())
    }

    /// the largest degree of its series.
    pub(crate) fn degree(&self) -> usize {
        self.cos.len().max(self.sin.len()).saturating_sub(1)
    }

    /// this piece's share of $W(\kappa)$, with `j` a scratch table: with $t = c + hu$,
    /// $\omega = \kappa h$, $M_e(f) = \sum_{n\ {\rm even}}(-1)^{n/2}f_nj_n(\omega)$ and
    /// $M_o(f) = \sum_{n\ {\rm odd}}(-1)^{(n-1)/2}f_nj_n(\omega)$ ($\int_{-1}^1 P_n e^{i\omega u}du
    /// = 2i^nj_n(\omega)$): a centred piece gives $hM_e(c) + h^2M_o(s)/\omega$, an interval piece
    /// $2h[\cos(\kappa c)M_e(c) - \sin(\kappa c)M_o(c)] + 2h[\tfrac{\sin\kappa c}{\kappa}M_e(s) +
    /// h\cos(\kappa c)M_o(s)/\omega]$.
    fn value(&self, kappa: f64, j: &mut Vec<f64>) -> f64 {
        let (c, h) = self.map();
        let omega = kappa * h;
        j.resize(self.degree() + 1, 0.0);
        spherical_bessel_table(omega, j);
        let moments = |coeffs: &[f64], table: &[f64]| {
            let (mut even, mut odd) = (0.0, 0.0);
            for (n, (&a, &jn)) in coeffs.iter().zip(table).enumerate() {
                let sign = if (n / 2) % 2 == 0 { 1.0 } else { -1.0 };
                if n % 2 == 0 {
                    even += sign * a * jn;
                } else {
                    odd += sign * a * jn;
                }
            }
            (even, odd)
        };
        let (ce, co) = moments(&self.cos, j);
        // j_n(omega)/omega for the odd orders (the limit 1/3 for n = 1 at omega -> 0)
        let over: Vec<f64> = j
            .iter()
            .enumerate()
            .map(|(n, &jn)| {
                if omega > 1e-6 {
                    jn / omega
                } else if n == 1 {
                    1.0 / 3.0
                } else {
                    0.0
                }
            })
            .collect();
        let (se, _) = moments(&self.sin, j);
        let (_, so_over) = moments(&self.sin, &over);
        if self.is_centred() {
            h * ce + h * h * so_over
        } else {
            let (sn, cn) = (kappa * c).sin_cos();
            let sinc = if (kappa * c).abs() < 1e-8 {
                c
            } else {
                sn / kappa
            };
            2.0 * h * (cn * ce - sn * co) + 2.0 * h * (sinc * se + h * cn * so_over)
        }
    }
}

/// drops the trailing coefficients below $10^{-17}$ of their absolute sum (below rounding of
/// any value of the series; they only cost quadrature panels).
fn trim(mut v: Vec<f64>) -> Vec<f64> {
    let total: f64 = v.iter().map(|c| c.abs()).sum();
    while v.last().is_some_and(|c| c.abs() <= 1e-17 * total) {
        v.pop();
    }
    v
}

/// a spectrum $W(\kappa)$ as a sum of [`Piece`]s.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Spectrum {
    /// the pieces.
    pub pieces: Vec<Piece>,
}

impl Spectrum {
    /// $W(\kappa)$ for $\kappa \ge 0$ (in the traction's unit times $a^2$).
    pub fn value(&self, kappa: f64) -> f64 {
        let mut j = Vec::new();
        self.pieces.iter().map(|p| p.value(kappa, &mut j)).sum()
    }

    /// $w\,W$.
    pub fn scaled(&self, w: f64) -> Self {
        Spectrum {
            pieces: self.pieces.iter().map(|p| p.scaled(w)).collect(),
        }
    }

    /// $W + w\,V$ (the pieces of both).
    pub fn plus_scaled(&self, w: f64, other: &Spectrum) -> Self {
        let mut pieces = self.pieces.clone();
        pieces.extend(other.pieces.iter().map(|p| p.scaled(w)));
        Spectrum { pieces }
    }

    /// true when it has no pieces.
    pub fn is_empty(&self) -> bool {
        self.pieces.is_empty()
    }

    fn check(&self) -> Result<()> {
        self.pieces.iter().try_for_each(Piece::check)
    }
}

/// one part of a surface traction.
#[derive(Debug, Clone, PartialEq)]
pub enum TractionPart {
    /// an axisymmetric pressure $p(\rho)$, spectrum $P(\kappa) = \int_0^\infty p J_0(\kappa\rho)\rho\,d\rho$.
    Pressure(Spectrum),
    /// a shear $q_x + iq_y = q_0(\rho) + q_2(\rho)e^{2i\theta}$ on the body: `symmetric` is
    /// $Q_0 = \int q_0J_0\rho\,d\rho$, `asymmetric` is $Q_2 = \int q_2J_2\rho\,d\rho$.
    Shear {
        /// $Q_0(\kappa)$.
        symmetric: Spectrum,
        /// $Q_2(\kappa)$.
        asymmetric: Spectrum,
    },
}

impl TractionPart {
    fn scaled(&self, w: f64) -> Self {
        match self {
            TractionPart::Pressure(p) => TractionPart::Pressure(p.scaled(w)),
            TractionPart::Shear {
                symmetric,
                asymmetric,
            } => TractionPart::Shear {
                symmetric: symmetric.scaled(w),
                asymmetric: asymmetric.scaled(w),
            },
        }
    }
}

/// a surface traction: the sum of its parts, in the unit its producer states, with the
/// producer's relative error estimate.
#[derive(Debug, Clone, PartialEq)]
pub struct SurfaceTraction {
    /// the parts (they add).
    pub parts: Vec<TractionPart>,
    /// relative error of the traction as produced (the solver's `error_estimate`; 0 for
    /// closed forms).
    pub error_estimate: f64,
}

impl SurfaceTraction {
    /// Hertz's pressure $\tfrac32\sqrt{1-\rho^2}$ over the mean pressure: $P(\kappa) =
    /// \tfrac34\int_0^1(1-t^2)\cos\kappa t\,dt$ (Legendre: $\tfrac12P_0 - \tfrac12P_2$).
    pub fn hertz() -> Self {
        SurfaceTraction {
            parts: vec![TractionPart::Pressure(Spectrum {
                pieces: vec![Piece::centred(1.0, vec![0.5, 0.0, -0.5], vec![])],
            })],
            error_estimate: 0.0,
        }
    }

    /// `self` plus the sliding shear $f\,p$ along $+x$ of its pressure parts (full sliding
    /// with friction coefficient `friction` in the direction $+x$ of the traction on the body),
    /// in the unit of `self`. Refused: a negative or non-finite `friction`.
    pub fn with_sliding(&self, friction: f64) -> Result<Self> {
        if !(friction.is_finite() && friction >= 0.0) {
            return Err(Error::invalid("friction", friction, "a finite number >= 0"));
        }
        let mut parts = self.parts.clone();
        for p in &self.parts {
            if let TractionPart::Pressure(s) = p {
                parts.push(TractionPart::Shear {
                    symmetric: s.scaled(friction),
                    asymmetric: Spectrum::default(),
                });
            }
        }
        Ok(SurfaceTraction {
            parts,
            error_estimate: self.error_estimate,
        })
    }

    /// $w$ times the traction (a change of unit).
    pub fn scaled(&self, w: f64) -> Self {
        SurfaceTraction {
            parts: self.parts.iter().map(|p| p.scaled(w)).collect(),
            error_estimate: self.error_estimate,
        }
    }

    /// the sum of two tractions in the same unit (the error estimate is the larger one).
    pub fn plus(&self, other: &SurfaceTraction) -> Self {
        let mut parts = self.parts.clone();
        parts.extend(other.parts.iter().cloned());
        SurfaceTraction {
            parts,
            error_estimate: self.error_estimate.max(other.error_estimate),
        }
    }

    /// the summed spectra $(P, Q_0, Q_2)$ of all parts.
    pub fn spectra(&self) -> (Spectrum, Spectrum, Spectrum) {
        let (mut p, mut q0, mut q2) = (
            Spectrum::default(),
            Spectrum::default(),
            Spectrum::default(),
        );
        for part in &self.parts {
            match part {
                TractionPart::Pressure(s) => p = p.plus_scaled(1.0, s),
                TractionPart::Shear {
                    symmetric,
                    asymmetric,
                } => {
                    q0 = q0.plus_scaled(1.0, symmetric);
                    q2 = q2.plus_scaled(1.0, asymmetric);
                }
            }
        }
        (p, q0, q2)
    }

    /// checks every piece (intervals inside $[0, 1]$, finite coefficients) and the estimate.
    pub fn check(&self) -> Result<()> {
        if !(self.error_estimate.is_finite() && self.error_estimate >= 0.0) {
            return Err(Error::invalid(
                "traction error_estimate",
                self.error_estimate,
                "a finite number >= 0",
            ));
        }
        for part in &self.parts {
            match part {
                TractionPart::Pressure(s) => s.check()?,
                TractionPart::Shear {
                    symmetric,
                    asymmetric,
                } => {
                    symmetric.check()?;
                    asymmetric.check()?;
                }
            }
        }
        Ok(())
    }
}
