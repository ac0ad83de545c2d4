//! the combined surface compliance of the two bodies of a pair, in the units of the integral
//! equations.
//!
//! # why a sum is exact for frictionless contact
//! under a pressure $p$ alone each body's surface moves normally by
//! $\hat w_i = \frac{1-\nu_i}{\mu_i\xi}[1 + K_N^{(i)}(\xi H_i)]\hat p$ (its surface material
//! $\mu_i, \nu_i$, its own thickness $H_i$; $K = 0$ for a homogeneous body, and a rigid body
//! does not move). Contact asks for $w_1 + w_2 = \delta - r^2/(2R)$ inside the contact, with
//! $1/R = 1/R_1 + 1/R_2$, and only the sum enters:
//! $$ \frac{\hat w_1 + \hat w_2}{\hat p} = \frac{s_N}{\xi}\,[1 + K(\xi H)],\qquad
//!    s_N = \sum_i \frac{1-\nu_i}{\mu_i},\quad
//!    K(\beta) = \sum_i w_i K_N^{(i)}(\beta H_i/H),\quad w_i = \frac{(1-\nu_i)/\mu_i}{s_N}, $$
//! with $H$ the reference thickness (the thinnest coating, so every term decays at least like
//! $e^{-2\beta}$). This is the identical-pair equation with $2(1-\nu_1)/\mu_1$ replaced by
//! $s_N$ and $K_N$ by $K$: the coefficients $C_1, C_2, C_3$ keep their definitions, with
//! $a/R = C_2\,s_N P_z/(\pi a^2)$. The pressure also displaces each surface sideways
//! (the normal-tangential coupling, $\propto (1-2\nu_i)/\mu_i$); for identical bodies the two
//! sideways displacements are equal and the surfaces do not slip, for dissimilar bodies they
//! differ, but with no friction (no shear traction) the sideways motion does no work on the
//! contact and does not change the pressure: frictionless normal contact of any pair is exact.
//! With friction the coupling matters (see [`crate::kernels::pair`]'s `coupling` measure).
//!
//! # tangential loading (Goodman's uncoupled approximation for dissimilar pairs)
//! in-plane along $\hat\xi$ the relative displacement is $\sum_i \frac{1-\nu_i}{\mu_i}[1 +
//! K_L^{(i)}]\hat q/\xi$ and across it $\sum_i \frac{1}{\mu_i}[1 + K_T^{(i)}]\hat q/\xi$. With
//! $s_T = \sum_i 1/\mu_i$ these are the identical-pair forms of a body with
//! $\mu^* = 2/s_T$, $\nu^* = 1 - s_N/s_T$, and kernels $K_L = \sum_i w_i K_L^{(i)}$,
//! $K_T = \sum_i (1/\mu_i)/s_T\,K_T^{(i)}$; this neglects the shear that the coupling of
//! dissimilar bodies adds to the pressure (Goodman 1962), exact for identical pairs.

use super::LayeredBody;
use crate::error::{Error, Result};
use crate::materials::{CoatedHalfSpace, Pair};

/// one coated body's part of a pair's compliance.
#[derive(Debug, Clone, Copy)]
pub struct CoatingTerm {
    /// the body's layered response (its $\Gamma, \nu_1, \nu_0$).
    pub layer: LayeredBody,
    /// $H_i/H$, its thickness over the reference thickness ($\ge 1$).
    pub thickness_ratio: f64,
    /// $w_i = ((1-\nu_i)/\mu_i)/s_N$: its share of the normal and in-plane compliance.
    pub normal_weight: f64,
    /// $(1/\mu_i)/s_T$: its share of the antiplane compliance.
    pub transverse_weight: f64,
}

/// the pair's combined surface response relative to its reference half-space:
/// $s_N[1 + K(\beta)]/\xi$ with $\beta = \xi H$, $H$ the reference thickness (module doc).
#[derive(Debug, Clone)]
pub struct PairCompliance {
    terms: Vec<CoatingTerm>,
    nu: f64,
    /// the body's material when the two bodies are identical.
    identical: Option<CoatedHalfSpace>,
}

/// the physical scales of a pair's dimensionless solution (SI units).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactScales {
    /// $s_N = \sum_i (1-\nu_i)/\mu_i$ (1/Pa): $a/R = C_2\,s_N P_z/(\pi a^2)$.
    pub normal_compliance: f64,
    /// $\mu^* = 2/\sum_i(1/\mu_i)$ (Pa), the pair's tangential modulus: the tangential
    /// outputs are in units of $\mu^* a$ ($C_x\mu^* a = 2\Delta\mu^* a/P_x$).
    pub shear_modulus: f64,
    /// $\nu^* = 1 - s_N\mu^*/2$, the pair's Poisson ratio of the tangential problem.
    pub poisson_ratio: f64,
    /// the reference thickness $H$ (m) that $a/H$ refers to (the thinnest coating); `None`
    /// when neither body is coated.
    pub thickness: Option<f64>,
    /// the effective radius $R$ (m).
    pub radius: f64,
}

impl PairCompliance {
    /// the paper's pair: two identical bodies of the coated half-space `m` (a homogeneous
    /// `m` gives no kernel). Bit for bit the single body's kernels.
    pub fn identical(m: &CoatedHalfSpace) -> Self {
        let terms = if m.is_homogeneous() {
            vec![]
        } else {
            vec![CoatingTerm {
                layer: LayeredBody::new(m),
                thickness_ratio: 1.0,
                normal_weight: 1.0,
                transverse_weight: 1.0,
            }]
        };
        PairCompliance {
            terms,
            nu: m.nu1,
            identical: Some(*m),
        }
    }

    /// the dimensionless compliance of a physical pair and its scales.
    pub fn of(pair: &Pair) -> Result<(Self, ContactScales)> {
        let radius = pair.effective_radius();
        let surfaces: Vec<_> = pair
            .bodies()
            .iter()
            .filter_map(|b| b.material.surface().map(|s| (s, b.material.layered())))
            .collect();
        if surfaces.is_empty() {
            return Err(Error::invalid(
                "body1 / body2",
                "both rigid",
                "at least one deformable body",
            ));
        }
        let thickness = surfaces
            .iter()
            .filter_map(|(_, l)| l.map(|(_, h)| h))
            .fold(None, |m: Option<f64>, h| Some(m.map_or(h, |m| m.min(h))));
        if pair.is_identical() {
            let (s, layered) = surfaces[0];
            let m = layered.map_or_else(
                || CoatedHalfSpace::homogeneous(s.poisson_ratio),
                |(m, _)| Ok(m),
            )?;
            return Ok((
                PairCompliance::identical(&m),
                ContactScales {
                    normal_compliance: 2.0 * s.normal_compliance(),
                    shear_modulus: s.shear_modulus,
                    poisson_ratio: s.poisson_ratio,
                    thickness,
                    radius,
                },
            ));
        }
        let s_n: f64 = surfaces.iter().map(|(s, _)| s.normal_compliance()).sum();
        let s_t: f64 = surfaces.iter().map(|(s, _)| 1.0 / s.shear_modulus).sum();
        let terms = surfaces
            .iter()
            .filter_map(|(s, l)| {
                l.map(|(m, h)| CoatingTerm {
                    layer: LayeredBody::new(&m),
                    thickness_ratio: h / thickness.unwrap_or(h),
                    normal_weight: s.normal_compliance() / s_n,
                    transverse_weight: (1.0 / s.shear_modulus) / s_t,
                })
            })
            .collect();
        let nu = 1.0 - s_n / s_t;
        Ok((
            PairCompliance {
                terms,
                nu,
                identical: None,
            },
            ContactScales {
                normal_compliance: s_n,
                shear_modulus: 2.0 / s_t,
                poisson_ratio: nu,
                thickness,
                radius,
            },
        ))
    }

    /// the coating terms (empty when neither body is coated).
    pub fn terms(&self) -> &[CoatingTerm] {
        &self.terms
    }

    /// true when the kernels vanish identically (no coated body): Hertz and Mindlin apply.
    pub fn is_homogeneous(&self) -> bool {
        self.terms.is_empty()
    }

    /// true for two identical bodies, where the tangential problem is exact.
    pub fn is_identical(&self) -> bool {
        self.identical.is_some()
    }

    /// the material of each body of an identical pair (the paper's case); `None` otherwise.
    pub fn identical_material(&self) -> Option<&CoatedHalfSpace> {
        self.identical.as_ref()
    }

    /// the layered body whose interface $z = H$ the axisymmetric stress routes compute: each
    /// body's for an identical pair (a homogeneous one gives Boussinesq's stresses at depth
    /// $H$), else the coating of thickness ratio 1 (the thinnest), else a homogeneous body of
    /// Poisson ratio $\nu^*$.
    pub fn interface_layer(&self) -> LayeredBody {
        let layer = match &self.identical {
            Some(m) => Some(LayeredBody::new(m)),
            None => self
                .terms
                .iter()
                .find(|t| t.thickness_ratio == 1.0)
                .map(|t| t.layer),
        };
        layer.unwrap_or_else(|| {
            let nu = self.nu.clamp(-0.99, 0.49);
            LayeredBody::new(&CoatedHalfSpace {
                mu_ratio: 1.0,
                nu1: nu,
                nu0: nu,
            })
        })
    }

    /// $\nu^*$, the Poisson ratio of the tangential equations ($\nu_1$ for identical pairs).
    pub fn nu(&self) -> f64 {
        self.nu
    }

    fn sum(
        &self,
        weight: impl Fn(&CoatingTerm) -> f64,
        k: impl Fn(&LayeredBody, f64) -> f64,
        beta: f64,
    ) -> f64 {
        match self.terms.as_slice() {
            [t] if t.thickness_ratio == 1.0 && weight(t) == 1.0 => k(&t.layer, beta),
            terms => terms
                .iter()
                .map(|t| weight(t) * k(&t.layer, beta * t.thickness_ratio))
                .sum(),
        }
    }

    /// $K(\beta) = \sum_i w_i K_N^{(i)}(\beta H_i/H)$, the normal kernel of the pair.
    pub fn normal(&self, beta: f64) -> f64 {
        self.sum(|t| t.normal_weight, LayeredBody::normal, beta)
    }

    /// $K_L(\beta) = \sum_i w_i K_L^{(i)}(\beta H_i/H)$.
    pub fn longitudinal(&self, beta: f64) -> f64 {
        self.sum(
            |t| t.normal_weight,
            LayeredBody::tangential_longitudinal,
            beta,
        )
    }

    /// $K_T(\beta) = \sum_i (1/\mu_i)/s_T\,K_T^{(i)}(\beta H_i/H)$.
    pub fn transverse(&self, beta: f64) -> f64 {
        self.sum(
            |t| t.transverse_weight,
            LayeredBody::tangential_transverse,
            beta,
        )
    }

    /// the response function `which` at $\beta$ ([`Self::normal`], [`Self::longitudinal`],
    /// [`Self::transverse`]).
    pub fn response(&self, which: super::Response, beta: f64) -> f64 {
        match which {
            super::Response::Normal => self.normal(beta),
            super::Response::Longitudinal => self.longitudinal(beta),
            super::Response::Transverse => self.transverse(beta),
        }
    }

    /// $1 + K(0)$: the pair's normal compliance at long wavelengths (the substrates' response)
    /// over $s_N$.
    pub fn long_wave_normal(&self) -> f64 {
        1.0 + self.normal(0.0)
    }

    /// the bit pattern of everything the kernels depend on (for caches).
    pub fn key(&self) -> Vec<u64> {
        let mut k = vec![self.nu.to_bits(), self.identical.is_some() as u64];
        for t in &self.terms {
            let m = t.layer.materials();
            k.extend([
                m.mu_ratio.to_bits(),
                m.nu1.to_bits(),
                m.nu0.to_bits(),
                t.thickness_ratio.to_bits(),
                t.normal_weight.to_bits(),
                t.transverse_weight.to_bits(),
            ]);
        }
        k
    }
}

impl From<&CoatedHalfSpace> for PairCompliance {
    fn from(m: &CoatedHalfSpace) -> Self {
        PairCompliance::identical(m)
    }
}

impl From<CoatedHalfSpace> for PairCompliance {
    fn from(m: CoatedHalfSpace) -> Self {
        PairCompliance::identical(&m)
    }
}

impl From<&PairCompliance> for PairCompliance {
    fn from(p: &PairCompliance) -> Self {
        p.clone()
    }
}

/// the size of the normal-tangential coupling of a pair that Goodman's approximation
/// neglects, à la Dundurs.
///
/// a pressure mode moves body $i$'s surface sideways by $\tfrac{1-2\nu_i}{2\mu_i\xi}[1 +
/// K_C^{(i)}(\xi H_i)]\hat p$ ([`LayeredBody::coupling`]); the two bodies' surfaces face each
/// other, so the relative (slip-driving) part is the difference, against the sum of the
/// normal compliances:
/// $$ \beta(\xi) = \frac{\tfrac12\big[\frac{1-2\nu_2}{\mu_2}(1 + K_C^{(2)}) - \frac{1-2\nu_1}{\mu_1}
///    (1 + K_C^{(1)})\big]}{\sum_i \frac{1-\nu_i}{\mu_i}(1 + K_N^{(i)})}, $$
/// Dundurs' $\beta$ for homogeneous bodies; for coated ones it moves from the surface
/// materials' value (short waves, $\xi H \gg 1$) to the substrates' (long waves). The value at
/// a contact of radius $a$ weights both sums with the energy spectrum of a Hertzian pressure,
/// $\hat p(k)^2 \propto (j_1(k)/k)^2$, $k = \xi a$ (the normal work is
/// $2\pi\int N\hat p^2\,d\xi$).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Coupling {
    /// $|\beta|$ weighted at the contact size.
    pub at_contact: f64,
    /// $|\beta|$ of the surface materials (the short-wave limit).
    pub surfaces: f64,
    /// $|\beta|$ of the substrates (the long-wave limit).
    pub substrates: f64,
}

impl Coupling {
    /// the measure for `pair` at contact radius `a` (m).
    pub fn of(pair: &Pair, a: f64) -> Self {
        // (sign, 1 - 2 nu over mu, 1 - nu over mu, the layered body and k -> beta factor)
        let parts: Vec<_> = pair
            .bodies()
            .iter()
            .zip([-1.0, 1.0])
            .filter_map(|(b, sign)| {
                b.material.surface().map(|e| {
                    (
                        sign * (1.0 - 2.0 * e.poisson_ratio) / e.shear_modulus,
                        e.normal_compliance(),
                        b.material
                            .layered()
                            .map(|(m, h)| (LayeredBody::new(&m), h / a)),
                    )
                })
            })
            .collect();
        // the sums of the numerator and denominator at k = xi a; `None` is the short-wave
        // limit, where every layered term has vanished
        let sums = |k: Option<f64>| -> (f64, f64) {
            parts
                .iter()
                .fold((0.0, 0.0), |(c, n), (cc, cn, l)| match (l, k) {
                    (Some((body, scale)), Some(k)) => (
                        c + cc * (1.0 + body.coupling(k * scale)),
                        n + cn * (1.0 + body.normal(k * scale)),
                    ),
                    _ => (c + cc, n + cn),
                })
        };
        let beta = |(c, n): (f64, f64)| (0.5 * c / n).abs();
        let surfaces = beta(sums(None));
        let substrates = beta(sums(Some(0.0)));
        // the weighted sums: Gauss-Legendre on unit panels of k to 400 (the weight falls like
        // k^-4 and the neglected tail is below 1e-8 of the integral), the tail in closed form
        // with the short-wave sums
        let (x, w) = crate::quadrature::gauss_legendre(16);
        let (mut c, mut n) = (0.0, 0.0);
        let top = 400.0;
        for panel in 0..(top as usize) {
            for (xi, wi) in x.iter().zip(&w) {
                let k = panel as f64 + 0.5 * (xi + 1.0);
                let j1 = if k < 1e-3 {
                    k / 3.0
                } else {
                    (k.sin() / k - k.cos()) / k
                };
                let weight = 0.5 * wi * (j1 / k).powi(2);
                let (ck, nk) = sums(Some(k));
                c += weight * ck;
                n += weight * nk;
            }
        }
        Coupling {
            at_contact: (0.5 * c / n).abs(),
            surfaces,
            substrates,
        }
    }
}
