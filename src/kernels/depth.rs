//! the field of one Fourier mode of surface traction at any depth: displacements and all
//! stress components in the layer and in the substrate, in decaying exponentials only.
//!
//! # the mode and its phase convention
//! a unit traction $\propto e^{i\xi x}$ on the surface of the body, in the mode's frame ($x$
//! along the wavevector, $y$ across it, $z$ into the body, $\beta = \xi H$, depth $\zeta = z/H$):
//! * [`ModeLoad::Pressure`]: $\sigma_{zz}(0) = -e^{i\xi x}$;
//! * [`ModeLoad::Shear`]: a traction $e^{i\xi x}$ along $+x$ on the body, $\sigma_{xz}(0) = -e^{i\xi x}$;
//! * [`ModeLoad::Antiplane`]: a traction $e^{i\xi x}$ along $+y$, $\sigma_{yz}(0) = -e^{i\xi x}$.
//!
//! [`ModeField`] holds real amplitudes: each component is (amplitude) $\times e^{i\xi x}$ or
//! (amplitude) $\times\, i e^{i\xi x}$ ("quadrature"). In phase with the load: pressure
//! $u_z, \sigma_{xx}, \sigma_{yy}, \sigma_{zz}$; shear $u_x, \sigma_{xz}$; antiplane
//! $u_y, \sigma_{yz}$. In quadrature: pressure $u_x, \sigma_{xz}$; shear
//! $u_z, \sigma_{xx}, \sigma_{yy}, \sigma_{zz}$; antiplane $\sigma_{xy}$. Everything else is zero.
//! Displacements are given as $\mu_1\xi u$, stresses over the traction amplitude.
//!
//! # the solution (`docs/derivation/fields.py`, text `docs/fields.md`)
//! with $t = \xi z$, $s = \xi(z - H)$ in the layer: $\mu_1\xi u_x = (P_1 + P_2 t)e^{-t} +
//! (Q_1 + Q_2 s)e^{s}$, $\mu_1\xi u_z = (-P_1 - \kappa_1P_2 - P_2t)e^{-t} + (Q_1 - \kappa_1Q_2 +
//! Q_2s)e^{s}$ and
//! $$ \sigma_{zz} = [2P_1 + 4(1-\nu_1)P_2 + 2P_2t]e^{-t} + [2Q_1 - 4(1-\nu_1)Q_2 + 2Q_2s]e^{s}, $$
//! $$ \sigma_{xx} = [-2P_1 + 4\nu_1P_2 - 2P_2t]e^{-t} + [-2Q_1 - 4\nu_1Q_2 - 2Q_2s]e^{s},\quad
//!    \sigma_{yy} = 4\nu_1(P_2e^{-t} - Q_2e^{s}), $$
//! $$ \sigma_{xz} = [-2P_1 - 2(1-2\nu_1)P_2 - 2P_2t]e^{-t} + [2Q_1 - 2(1-2\nu_1)Q_2 + 2Q_2s]e^{s} $$
//! (pressure convention, $\sigma_{xz}$ in quadrature); the substrate has the decaying pair
//! $(S_1, S_2)$ in $t' = \xi(z - H)$ with $\nu_0$, $\kappa_0$ and stresses times
//! $\mu_0/\mu_1 = 1/\Gamma$. The homogeneous half-space has $P_1 = (1-2\nu_1)/2$ (pressure) or
//! $1 - \nu_1$ (shear), $P_2 = -\tfrac12$, $Q = 0$. The coefficients, with $a_l = 1 - lE^2$,
//! $a_m = 1 - mE^2$ (each $(1-E^2) + (1-l)E^2$, free of cancellation), $E = e^{-\beta}$ and
//! $c = 4(1-\nu_1)/((\Gamma+\kappa_1)(1+\Gamma\kappa_0))$, are, over $D$
//! ([`LayeredBody::denominator`]), for the pressure
//! $$ D\,\delta P_1 = \tfrac{E^2}{4}(\kappa_1 l a_m - m a_l) + \tfrac{E^2\beta}{2}m(\kappa_1-1) + E^2\beta^2\kappa_1m,\quad
//!    D\,\delta P_2 = -\tfrac{E^2}{2}la_m - E^2\beta m - 2E^2\beta^2m, $$
//! $$ D\,Q_1 = \tfrac{E}{4}(la_m - \kappa_1ma_l) - \tfrac{E\beta}{2}m(\kappa_1 - lE^2),\quad
//!    D\,Q_2 = -Em(\tfrac{a_l}{2} + \beta), $$
//! $$ D\,\tfrac{S_1}{\Gamma} = Ec[\tfrac{\kappa_0\kappa_1-1}{4} + (\nu_1-\nu_0)E^2] -
//!    \tfrac{E\beta c}{2}[(1+\kappa_0) + (\Gamma-1)\kappa_0(1-E^2)],\quad
//!    D\,\tfrac{S_2}{\Gamma} = -\tfrac{(1-l)E}{2}(a_m + 2m\beta E^2), $$
//! and for the shear
//! $$ D\,\delta P_1 = \tfrac{E^2}{4}(\kappa_1la_m + ma_l) - \tfrac{E^2\beta}{2}m(\kappa_1+1) + E^2\beta^2\kappa_1m,\quad
//!    D\,\delta P_2 = -\tfrac{E^2}{2}la_m + E^2\beta m - 2E^2\beta^2m, $$
//! $$ D\,Q_1 = \tfrac{E}{4}(la_m + \kappa_1ma_l) - \tfrac{E\beta}{2}m(\kappa_1 + lE^2),\quad
//!    D\,Q_2 = Em(\tfrac{a_l}{2} - \beta), $$
//! $$ D\,\tfrac{S_1}{\Gamma} = \tfrac{Ec}{2}[\Gamma\kappa_0(1-E^2) + \tfrac{\kappa_0\kappa_1+1}{2} + \tfrac{\kappa_0+\kappa_1}{2}E^2] -
//!    \tfrac{E\beta c}{2}[(1+\Gamma\kappa_0) + (\Gamma-1)\kappa_0E^2],\quad
//!    D\,\tfrac{S_2}{\Gamma} = -\tfrac{(1-l)E}{2}(a_m - 2m\beta E^2), $$
//! ($\delta P = P - P_{\rm half\text{-}space}$; the shear coefficients are those of the twin's
//! convention $\sigma_{xz}(0) = -i$, turned into the one above by a factor $-i$). Antiplane:
//! $\mu_1\xi u_y = T_1e^{-t} + T_2e^{s}$ with $T_1 = 1/(1-gE^2)$, $T_2 = gE/(1-gE^2)$; substrate
//! $T_3e^{-t'}$, $T_3/\Gamma = 2E/((1+\Gamma)(1-gE^2))$; $\sigma_{yz} = \mu\,\partial_t(\mu_1\xi u_y)/\mu_1$,
//! $\sigma_{xy} = (\mu/\mu_1)\,\mu_1\xi u_y$ (quadrature). On a rigid base ($\Gamma = 0$) the
//! same formulas hold in the layer (`fields.py` checks the limit); there is no substrate field.
//!
//! # numerics
//! only $e^{-t}$, $e^{s}$ ($s \le 0$ in the layer) and $e^{-t'}$ appear: finite for all
//! $\beta, z \ge 0$. The layer's part beyond the half-space ([`ModeSplit::correction`]) is
//! computed directly (never as a difference) and carries at least $e^{-\beta}$ of decay at
//! every depth of the layer ($E^2e^{-t}$ and $Ee^{s}$), which is what lets the field
//! module sum it as a Hankel series. Stiff layers ($l, m \to 1$): $D$ keeps its
//! cancellation-free form and $a_l, a_m$ are formed from $1 - l$, $1 - m$; what cancellation
//! remains is in components that are small against the mode's largest one (the bending stress
//! $\sigma_{xx} \sim \beta^{-2}$ of a stiff plate): `tests/fields_depth.rs` bounds the error
//! by $10^{-13}$ of the mode's largest component against 40-digit values.

use super::LayeredBody;
use crate::error::{Error, Result};

/// which unit surface traction mode (see the module docs for the phase convention).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ModeLoad {
    /// pressure, $\sigma_{zz}(0) = -e^{i\xi x}$.
    Pressure,
    /// in-plane shear along the wavevector, traction $e^{i\xi x}$ along $+x$ on the body.
    Shear,
    /// antiplane shear across the wavevector, traction $e^{i\xi x}$ along $+y$ on the body.
    Antiplane,
}

/// the amplitudes of one mode at one depth, in the mode's frame: displacements as $\mu_1\xi u$,
/// stresses over the traction amplitude (phases in the module docs).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct ModeField {
    /// $\mu_1\xi u_x$.
    pub ux: f64,
    /// $\mu_1\xi u_y$.
    pub uy: f64,
    /// $\mu_1\xi u_z$.
    pub uz: f64,
    /// $\sigma_{xx}$.
    pub sxx: f64,
    /// $\sigma_{yy}$.
    pub syy: f64,
    /// $\sigma_{zz}$.
    pub szz: f64,
    /// $\sigma_{xy}$.
    pub sxy: f64,
    /// $\sigma_{xz}$.
    pub sxz: f64,
    /// $\sigma_{yz}$.
    pub syz: f64,
}

impl ModeField {
    /// `self + w * other`, component by component.
    pub fn add_scaled(&self, w: f64, o: &ModeField) -> ModeField {
        ModeField {
            ux: self.ux + w * o.ux,
            uy: self.uy + w * o.uy,
            uz: self.uz + w * o.uz,
            sxx: self.sxx + w * o.sxx,
            syy: self.syy + w * o.syy,
            szz: self.szz + w * o.szz,
            sxy: self.sxy + w * o.sxy,
            sxz: self.sxz + w * o.sxz,
            syz: self.syz + w * o.syz,
        }
    }

    /// the largest magnitude of the components.
    pub fn max_abs(&self) -> f64 {
        [
            self.ux, self.uy, self.uz, self.sxx, self.syy, self.szz, self.sxy, self.sxz, self.syz,
        ]
        .iter()
        .fold(0.0f64, |m, v| m.max(v.abs()))
    }
}

/// the field of a mode split into the homogeneous half-space of the layer material and what
/// the layering adds: `half_space + correction` is the field. In the substrate the whole field
/// is `correction` (and `half_space` is zero).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct ModeSplit {
    /// the half-space of the layer material, $(c_0 + c_1\xi z)e^{-\xi z}$ ([`half_space_polynomials`]).
    pub half_space: ModeField,
    /// the rest, decaying at least like $e^{-\beta}$ in $\beta$ at every depth.
    pub correction: ModeField,
}

/// the half-space mode as polynomials: `(c0, c1)` with each component
/// $(c_0 + c_1 t)e^{-t}$, $t = \xi z$, for Poisson ratio `nu` (displacements as $\mu\xi u$).
pub fn half_space_polynomials(load: ModeLoad, nu: f64) -> (ModeField, ModeField) {
    let z = ModeField::default();
    match load {
        // pressure: U = (1/2 - nu - t/2), W = (1 - nu + t/2), szz = -(1 + t), sxx = t - 1,
        // syy = -2 nu, sxz = t (quadrature)
        ModeLoad::Pressure => (
            ModeField {
                ux: 0.5 - nu,
                uz: 1.0 - nu,
                szz: -1.0,
                sxx: -1.0,
                syy: -2.0 * nu,
                ..z
            },
            ModeField {
                ux: -0.5,
                uz: 0.5,
                szz: -1.0,
                sxx: 1.0,
                sxz: 1.0,
                ..z
            },
        ),
        // shear (the twin's forms times -i): U = 1 - nu - t/2, sxz = t - 1; quadrature
        // uz = -(1/2 - nu + t/2), szz = t, sxx = 2 - t, syy = 2 nu
        ModeLoad::Shear => (
            ModeField {
                ux: 1.0 - nu,
                uz: -(0.5 - nu),
                sxx: 2.0,
                syy: 2.0 * nu,
                sxz: -1.0,
                ..z
            },
            ModeField {
                ux: -0.5,
                uz: -0.5,
                szz: 1.0,
                sxx: -1.0,
                sxz: 1.0,
                ..z
            },
        ),
        // antiplane: uy = 1, syz = -1, sxy = 1 (quadrature), all times e^{-t}
        ModeLoad::Antiplane => (
            ModeField {
                uy: 1.0,
                syz: -1.0,
                sxy: 1.0,
                ..z
            },
            z,
        ),
    }
}

/// the half-space mode at $t = \xi z$ (see [`half_space_polynomials`]).
pub fn half_space_mode(load: ModeLoad, nu: f64, xi_z: f64) -> ModeField {
    let (c0, c1) = half_space_polynomials(load, nu);
    let e = (-xi_z).exp();
    ModeField::default()
        .add_scaled(e, &c0)
        .add_scaled(e * xi_z, &c1)
}

/// the depth-independent coefficients of one mode at one $\beta$
/// ([`LayeredBody::mode_coefficients`]).
#[derive(Debug, Clone, Copy)]
pub(crate) struct ModeCoefficients {
    load: ModeLoad,
    beta: f64,
    co: Coefficients,
}

/// the layer's or the substrate's decaying-exponential coefficients of one mode (antiplane:
/// $T_1 - 1$, $T_2$, $T_3/\Gamma$ in the first entries).
#[derive(Debug, Clone, Copy)]
struct Coefficients {
    /// layer: $\delta P_1, \delta P_2$ (beyond the half-space), $Q_1, Q_2$.
    p: (f64, f64),
    q: (f64, f64),
    /// substrate: $(S_1, S_2)/\Gamma$.
    r: (f64, f64),
}

impl LayeredBody {
    /// the constants $(\nu_1, \nu_0, \kappa_1, \kappa_0, \Gamma, l, m, 1-l, 1-m, c)$ of the
    /// depth functions ($\kappa_0 = 0$, $\nu_0 = 0$ on a rigid base).
    fn depth_constants(&self) -> [f64; 10] {
        let mat = self.materials();
        let gam = mat.mu_ratio;
        let (nu1, k1) = (mat.nu1, mat.kappa1());
        let (nu0, k0) = if mat.is_rigid_substrate() {
            (0.0, 0.0)
        } else {
            (mat.nu0, mat.kappa0())
        };
        let (l, m) = self.constants();
        [
            nu1,
            nu0,
            k1,
            k0,
            gam,
            l,
            m,
            (1.0 + k1) / (1.0 + gam * k0),
            (1.0 + k1) / (gam + k1),
            4.0 * (1.0 - nu1) / ((gam + k1) * (1.0 + gam * k0)),
        ]
    }

    /// the coefficients for the pressure or the in-plane shear in the twin's convention
    /// (module docs), divided by $D$.
    fn plane_coefficients(&self, shear: bool, beta: f64) -> Coefficients {
        let [nu1, nu0, k1, k0, gam, l, m, oml, omm, c] = self.depth_constants();
        let e = (-beta).exp();
        let e2 = e * e;
        let ome2 = -(-2.0 * beta).exp_m1();
        let (al, am) = (ome2 + oml * e2, ome2 + omm * e2);
        let d = self.denominator(beta);
        let b = beta;
        let (p1, p2, q1, q2, r1, r2) = if !shear {
            (
                e2 * (0.25 * (k1 * l * am - m * al) + 0.5 * b * m * (k1 - 1.0) + b * b * k1 * m),
                -e2 * (0.5 * l * am + b * m + 2.0 * b * b * m),
                e * (0.25 * (l * am - k1 * m * al) - 0.5 * b * m * (k1 - l * e2)),
                -e * m * (0.5 * al + b),
                e * c * (0.25 * (k0 * k1 - 1.0) + (nu1 - nu0) * e2)
                    - 0.5 * b * e * c * ((1.0 + k0) + (gam - 1.0) * k0 * ome2),
                -0.5 * oml * e * (am + 2.0 * m * b * e2),
            )
        } else {
            (
                e2 * (0.25 * (k1 * l * am + m * al) - 0.5 * b * m * (k1 + 1.0) + b * b * k1 * m),
                e2 * (-0.5 * l * am + b * m - 2.0 * b * b * m),
                e * (0.25 * (l * am + k1 * m * al) - 0.5 * b * m * (k1 + l * e2)),
                e * m * (0.5 * al - b),
                0.5 * e * c * (gam * k0 * ome2 + 0.5 * (k0 * k1 + 1.0) + 0.5 * (k0 + k1) * e2)
                    - 0.5 * b * e * c * ((1.0 + gam * k0) + (gam - 1.0) * k0 * e2),
                -0.5 * oml * e * (am - 2.0 * m * b * e2),
            )
        };
        Coefficients {
            p: (p1 / d, p2 / d),
            q: (q1 / d, q2 / d),
            r: (r1 / d, r2 / d),
        }
    }

    /// the depth-independent coefficients of the mode `load` at `beta` (cached by the field
    /// module at its wavenumber nodes).
    pub(crate) fn mode_coefficients(&self, load: ModeLoad, beta: f64) -> ModeCoefficients {
        let e = (-beta).exp();
        match load {
            ModeLoad::Antiplane => {
                let gam = self.materials().mu_ratio;
                let g = (gam - 1.0) / (gam + 1.0);
                // 1 - g E^2 = (1 - E^2) + (1 - g) E^2
                let den = -(-2.0 * beta).exp_m1() + 2.0 / (gam + 1.0) * e * e;
                // T1 - 1 = g E^2/(1 - g E^2), T2 = g E/(1 - g E^2), T3/Gamma
                ModeCoefficients {
                    load,
                    beta,
                    co: Coefficients {
                        p: (g * e * e / den, 0.0),
                        q: (g * e / den, 0.0),
                        r: (2.0 * e / ((gam + 1.0) * den), 0.0),
                    },
                }
            }
            _ => ModeCoefficients {
                load,
                beta,
                co: self.plane_coefficients(load == ModeLoad::Shear, beta),
            },
        }
    }

    /// the correction ([`ModeSplit::correction`]) at depth $\zeta = z/H$ from cached
    /// coefficients, in the substrate when `substrate` (then $\zeta \ge 1$; the two sides of
    /// $\zeta = 1$ differ in $\sigma_{xx}$, $\sigma_{yy}$), else in the layer (no checks:
    /// $0 \le \zeta \le 1$ there).
    pub(crate) fn mode_correction(
        &self,
        mc: &ModeCoefficients,
        depth: f64,
        substrate: bool,
    ) -> ModeField {
        let mat = self.materials();
        let gam = mat.mu_ratio;
        let nu1 = mat.nu1;
        let beta = mc.beta;
        let co = &mc.co;
        let in_layer = !substrate;
        let t = beta * depth;
        if mc.load == ModeLoad::Antiplane {
            if in_layer {
                let (ed, eg) = ((-t).exp(), (beta * (depth - 1.0)).exp());
                let (t1c, t2) = (co.p.0, co.q.0);
                let u = t1c * ed + t2 * eg;
                return ModeField {
                    uy: u,
                    syz: -t1c * ed + t2 * eg,
                    sxy: u,
                    ..ModeField::default()
                };
            }
            let es = (-beta * (depth - 1.0)).exp();
            let r3 = co.r.0;
            return ModeField {
                uy: gam * r3 * es,
                syz: -r3 * es,
                sxy: r3 * es,
                ..ModeField::default()
            };
        }
        // the twin's convention: U = mu1 xi u_x (quadrature for the pressure), W, szz, sxx,
        // syy in phase, sxz in quadrature; the shear is turned by -i below
        let (u, w, szz, sxx, syy, sxz) = if in_layer {
            let (p1, p2) = co.p;
            let (q1, q2) = co.q;
            let s = beta * (depth - 1.0);
            let (ed, eg) = ((-t).exp(), s.exp());
            let k1 = mat.kappa1();
            (
                (p1 + p2 * t) * ed + (q1 + q2 * s) * eg,
                (-p1 - k1 * p2 - p2 * t) * ed + (q1 - k1 * q2 + q2 * s) * eg,
                (2.0 * p1 + 4.0 * (1.0 - nu1) * p2 + 2.0 * p2 * t) * ed
                    + (2.0 * q1 - 4.0 * (1.0 - nu1) * q2 + 2.0 * q2 * s) * eg,
                (-2.0 * p1 + 4.0 * nu1 * p2 - 2.0 * p2 * t) * ed
                    + (-2.0 * q1 - 4.0 * nu1 * q2 - 2.0 * q2 * s) * eg,
                4.0 * nu1 * (p2 * ed - q2 * eg),
                (-2.0 * p1 - 2.0 * (1.0 - 2.0 * nu1) * p2 - 2.0 * p2 * t) * ed
                    + (2.0 * q1 - 2.0 * (1.0 - 2.0 * nu1) * q2 + 2.0 * q2 * s) * eg,
            )
        } else {
            let (nu0, k0) = (mat.nu0, mat.kappa0());
            let (r1, r2) = co.r;
            let tp = beta * (depth - 1.0);
            let es = (-tp).exp();
            let (s1, s2) = (gam * r1, gam * r2);
            (
                (s1 + s2 * tp) * es,
                (-s1 - k0 * s2 - s2 * tp) * es,
                (2.0 * r1 + 4.0 * (1.0 - nu0) * r2 + 2.0 * r2 * tp) * es,
                (-2.0 * r1 + 4.0 * nu0 * r2 - 2.0 * r2 * tp) * es,
                4.0 * nu0 * r2 * es,
                (-2.0 * r1 - 2.0 * (1.0 - 2.0 * nu0) * r2 - 2.0 * r2 * tp) * es,
            )
        };
        // shear: (-i) x the twin's field: ux = U and sxz in phase, the others negated in
        // quadrature
        let sign = if mc.load == ModeLoad::Shear {
            -1.0
        } else {
            1.0
        };
        ModeField {
            ux: u,
            uz: sign * w,
            szz: sign * szz,
            sxx: sign * sxx,
            syy: sign * syy,
            sxz,
            ..ModeField::default()
        }
    }

    /// [`Self::mode_field_split`] without the checks of its arguments (`beta >= 0`,
    /// `depth >= 0`, finite; `depth <= 1` on a rigid base), in the substrate when `substrate`
    /// (`depth >= 1`), else in the layer (`depth <= 1`).
    pub(crate) fn mode_split_unchecked(
        &self,
        load: ModeLoad,
        beta: f64,
        depth: f64,
        substrate: bool,
    ) -> ModeSplit {
        let mc = self.mode_coefficients(load, beta);
        ModeSplit {
            half_space: if substrate {
                ModeField::default()
            } else {
                half_space_mode(load, self.materials().nu1, beta * depth)
            },
            correction: self.mode_correction(&mc, depth, substrate),
        }
    }

    /// the field of the unit mode `load` at $\beta = \xi H$ and depth $\zeta = z/H$, split into
    /// the layer material's half-space and the rest ([`ModeSplit`]). Refused: a negative or
    /// non-finite `beta` or `depth`, and `depth > 1` on a rigid base.
    pub fn mode_field_split(&self, load: ModeLoad, beta: f64, depth: f64) -> Result<ModeSplit> {
        check_mode_arguments(self, beta, depth)?;
        Ok(self.mode_split_unchecked(load, beta, depth, depth > 1.0))
    }

    /// the whole field of the unit mode `load` at $\beta = \xi H$ and depth $\zeta = z/H$
    /// (layer for $\zeta \le 1$, substrate beyond); normalisation and phases in the module docs.
    pub fn mode_field(&self, load: ModeLoad, beta: f64, depth: f64) -> Result<ModeField> {
        let s = self.mode_field_split(load, beta, depth)?;
        Ok(s.half_space.add_scaled(1.0, &s.correction))
    }
}

fn check_mode_arguments(body: &LayeredBody, beta: f64, depth: f64) -> Result<()> {
    if !(beta.is_finite() && beta >= 0.0) {
        return Err(Error::invalid("beta", beta, "a finite number >= 0"));
    }
    if !(depth.is_finite() && depth >= 0.0) {
        return Err(Error::invalid("depth", depth, "a finite number >= 0 (z/H)"));
    }
    if body.materials().is_rigid_substrate() && depth > 1.0 {
        return Err(Error::invalid(
            "depth",
            depth,
            "0 <= z/H <= 1 (a rigid base has no field below the layer)",
        ));
    }
    Ok(())
}
