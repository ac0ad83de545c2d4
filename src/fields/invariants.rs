//! what a designer reads from a stress tensor: von Mises, the principal stresses, Tresca.
//!
//! the principal stresses are the eigenvalues of the symmetric $3\times3$ tensor by cyclic
//! Jacobi rotations (quadratically convergent, accurate to rounding of the tensor's norm even
//! for repeated eigenvalues, where the closed trigonometric formula loses digits); von Mises
//! $\sigma_{vM} = \sqrt{\tfrac12[(\sigma_{xx}-\sigma_{yy})^2 + (\sigma_{yy}-\sigma_{zz})^2 +
//! (\sigma_{zz}-\sigma_{xx})^2] + 3(\sigma_{xy}^2 + \sigma_{xz}^2 + \sigma_{yz}^2)}$ from the
//! components (no eigenvalues needed); Tresca's maximum shear $(\sigma_1 - \sigma_3)/2$.

use super::stress::Stress;

/// the principal stresses $\sigma_1 \ge \sigma_2 \ge \sigma_3$ (tension positive).
pub fn principal(s: &Stress) -> [f64; 3] {
    let mut a = [[s.xx, s.xy, s.xz], [s.xy, s.yy, s.yz], [s.xz, s.yz, s.zz]];
    let norm = a.iter().flatten().fold(0.0f64, |m, v| m.max(v.abs()));
    if norm == 0.0 || !norm.is_finite() {
        return [a[0][0], a[1][1], a[2][2]];
    }
    for _ in 0..50 {
        let off = a[0][1].abs().max(a[0][2].abs()).max(a[1][2].abs());
        if off <= 1e-17 * norm {
            break;
        }
        for (p, q) in [(0, 1), (0, 2), (1, 2)] {
            if a[p][q].abs() <= 1e-300 {
                continue;
            }
            // the rotation that zeroes a[p][q]
            let theta = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
            let t = theta.signum() / (theta.abs() + (theta * theta + 1.0).sqrt());
            let t = if theta == 0.0 { 1.0 } else { t };
            let c = 1.0 / (t * t + 1.0).sqrt();
            let sn = t * c;
            let r = 3 - p - q;
            let (app, aqq, apq) = (a[p][p], a[q][q], a[p][q]);
            let (arp, arq) = (a[r][p], a[r][q]);
            a[p][p] = app - t * apq;
            a[q][q] = aqq + t * apq;
            a[p][q] = 0.0;
            a[q][p] = 0.0;
            a[r][p] = c * arp - sn * arq;
            a[p][r] = a[r][p];
            a[r][q] = sn * arp + c * arq;
            a[q][r] = a[r][q];
        }
    }
    let mut e = [a[0][0], a[1][1], a[2][2]];
    e.sort_by(|x, y| y.total_cmp(x));
    e
}

/// von Mises' equivalent stress.
pub fn von_mises(s: &Stress) -> f64 {
    let d = (s.xx - s.yy).powi(2) + (s.yy - s.zz).powi(2) + (s.zz - s.xx).powi(2);
    (0.5 * d + 3.0 * (s.xy * s.xy + s.xz * s.xz + s.yz * s.yz)).sqrt()
}

/// Tresca's maximum shear stress $(\sigma_1 - \sigma_3)/2$.
pub fn tresca(s: &Stress) -> f64 {
    let p = principal(s);
    0.5 * (p[0] - p[2])
}

/// a scalar derived from the stress tensor (what maps and indicators show).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Quantity {
    /// von Mises' equivalent stress.
    VonMises,
    /// the largest principal stress $\sigma_1$ (tension positive).
    MaxPrincipal,
    /// the smallest principal stress $\sigma_3$.
    MinPrincipal,
    /// Tresca's maximum shear $(\sigma_1 - \sigma_3)/2$.
    Tresca,
    /// $\sigma_{xx}$ ($\sigma_{rr}$ in the $r$-$z$ plane).
    Xx,
    /// $\sigma_{yy}$ ($\sigma_{\theta\theta}$ in the $r$-$z$ plane).
    Yy,
    /// $\sigma_{zz}$.
    Zz,
    /// $\sigma_{xz}$ ($\sigma_{rz}$ in the $r$-$z$ plane).
    Xz,
}

impl Quantity {
    /// the value at a stress tensor.
    pub fn of(&self, s: &Stress) -> f64 {
        match self {
            Quantity::VonMises => von_mises(s),
            Quantity::MaxPrincipal => principal(s)[0],
            Quantity::MinPrincipal => principal(s)[2],
            Quantity::Tresca => tresca(s),
            Quantity::Xx => s.xx,
            Quantity::Yy => s.yy,
            Quantity::Zz => s.zz,
            Quantity::Xz => s.xz,
        }
    }

    /// a short name (file names, CSV headers): `von_mises`, `max_principal`, ...
    pub fn name(&self) -> &'static str {
        match self {
            Quantity::VonMises => "von_mises",
            Quantity::MaxPrincipal => "max_principal",
            Quantity::MinPrincipal => "min_principal",
            Quantity::Tresca => "tresca",
            Quantity::Xx => "sigma_xx",
            Quantity::Yy => "sigma_yy",
            Quantity::Zz => "sigma_zz",
            Quantity::Xz => "sigma_xz",
        }
    }
}
