//! stresses at the layer-substrate interface $z = H$ under normal load.
//!
//! with $P(\xi) = \int_0^a g(t)\cos\xi t\,dt$ and the interface response of one Fourier
//! component ([`crate::kernels::LayeredBody::normal_interface`]: $\sigma_{zz}(H) = s_{zz} p$,
//! $\sigma_{xz}(H) = i s_{xz} p$), superposition over directions gives
//! $\sigma_{zz}(r, H) = \int_0^\infty P\, s_{zz}\, \xi J_0(\xi r)\,d\xi$ and
//! $\sigma_{rz}(r, H) = -\int_0^\infty P\, s_{xz}\, \xi J_1(\xi r)\,d\xi$. In the units of the
//! mean pressure $P_z/(\pi a^2)$, with $\hat G(\beta) = \int_0^1 G(\tau)\cos(\beta\lambda\tau)\,d\tau$:
//! $$ \frac{\sigma_{zz}}{P_z/\pi a^2} = \frac{\lambda^2}{2\int_0^1 G}\int_0^\infty \hat G\, s_{zz}\,
//!    \beta J_0(\beta\lambda\rho)\,d\beta, \qquad
//!    \frac{\sigma_{rz}}{P_z/\pi a^2} = -\frac{\lambda^2}{2\int_0^1 G}\int_0^\infty \hat G\, s_{xz}\,
//!    \beta J_1(\beta\lambda\rho)\,d\beta . $$
//! Checked against Huber's closed-form Hertz stresses for a homogeneous body
//! ([`crate::limits::hertz::huber_stresses`]).

use super::NormalSolution;
use crate::extremum::maximize;
use crate::quadrature::{gauss_legendre_on, Rule};
use crate::transform::{beta_rule, truncation_point};

/// interface stresses at one radius, over the mean contact pressure $P_z/(\pi a^2)$.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct InterfaceStress {
    /// $\rho = r/a$.
    pub rho: f64,
    /// $\sigma_{zz}(r, H)$ (negative in compression).
    pub normal: f64,
    /// $\sigma_{rz}(r, H)$.
    pub shear: f64,
}

/// the tabulated $\beta$ integrand pieces shared by every radius.
struct Spectrum {
    rule: Rule,
    /// $w_m \hat G(\beta_m) s_{zz}(\beta_m) \beta_m$ times the prefactor.
    zz: Vec<f64>,
    /// $-w_m \hat G(\beta_m) s_{xz}(\beta_m) \beta_m$ times the prefactor.
    rz: Vec<f64>,
}

impl NormalSolution {
    fn spectrum(&self, rho_max: f64) -> Spectrum {
        let lambda = self.a_over_h;
        let body = self.body;
        let size = move |b: f64| {
            let (zz, xz) = body.normal_interface(b);
            b * (zz.abs() + xz.abs())
        };
        let beta_max = truncation_point(&size).max(8.0);
        let rule = beta_rule(&size, beta_max, lambda * rho_max.max(1.0));
        let omega = beta_max * lambda;
        let nt = (0.7 * omega).ceil() as usize + 24;
        let (t, wt) = gauss_legendre_on(nt, 0.0, 1.0);
        let gt: Vec<f64> = t
            .iter()
            .zip(&wt)
            .map(|(&t, &w)| w * self.g.eval(t))
            .collect();
        let pref = lambda * lambda / (2.0 * self.integral_g);
        let mut zz = Vec::with_capacity(rule.len());
        let mut rz = Vec::with_capacity(rule.len());
        for (&b, &w) in rule.nodes.iter().zip(&rule.weights) {
            let ghat: f64 = t
                .iter()
                .zip(&gt)
                .map(|(&t, &g)| g * (b * lambda * t).cos())
                .sum();
            let (szz, sxz) = body.normal_interface(b);
            zz.push(pref * w * ghat * szz * b);
            rz.push(-pref * w * ghat * sxz * b);
        }
        Spectrum { rule, zz, rz }
    }

    fn stress_at(&self, sp: &Spectrum, rho: f64) -> InterfaceStress {
        let lambda = self.a_over_h;
        let (mut n, mut s) = (0.0, 0.0);
        for (k, &b) in sp.rule.nodes.iter().enumerate() {
            let x = b * lambda * rho;
            n += sp.zz[k] * libm::j0(x);
            s += sp.rz[k] * libm::j1(x);
        }
        InterfaceStress {
            rho,
            normal: n,
            shear: s,
        }
    }

    /// interface stresses at the radii `rho` ($r/a$), over the mean pressure; zero when
    /// $\lambda = 0$ (the interface is infinitely deep).
    pub fn interface_stresses(&self, rho: &[f64]) -> Vec<InterfaceStress> {
        crate::trace::bump(|c| c.stresses += 1);
        if self.a_over_h == 0.0 {
            return rho
                .iter()
                .map(|&r| InterfaceStress {
                    rho: r,
                    normal: 0.0,
                    shear: 0.0,
                })
                .collect();
        }
        let rho_max = rho.iter().fold(1.0f64, |m, r| m.max(r.abs()));
        let sp = self.spectrum(rho_max);
        rho.iter().map(|&r| self.stress_at(&sp, r)).collect()
    }

    /// the largest compressive interface normal stress $\max(-\sigma_{zz})$ and the largest
    /// interface shear $\max|\sigma_{rz}|$, over the mean pressure, with their radii:
    /// `((rho_n, peak_normal), (rho_s, peak_shear))`.
    pub fn peak_interface_stresses(&self) -> ((f64, f64), (f64, f64)) {
        if self.a_over_h == 0.0 {
            return ((0.0, 0.0), (0.0, 0.0));
        }
        let rho_max = 1.0 + 4.0 / self.a_over_h;
        let sp = self.spectrum(rho_max);
        let n = maximize(|r| -self.stress_at(&sp, r).normal, 0.0, rho_max, 81);
        let s = maximize(|r| self.stress_at(&sp, r).shear.abs(), 0.0, rho_max, 161);
        (n, s)
    }
}
