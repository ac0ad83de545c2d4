//! physical-unit normal contact: given the load, find the contact radius.
//!
//! with $R$ the effective radius (half the sphere radius for two identical spheres), the
//! coefficient relation $a/R = C_2(a/H)\,[2(1-\nu_1)P_z/(\pi a^2\mu_1)]$ is an equation for $a$:
//! $f(a) = a^3 - C_2(a/H)\,2(1-\nu_1)P_zR/(\pi\mu_1) = 0$, solved by Brent's method (crate
//! `roots`) on a bracket found by halving or doubling the Hertz radius of the coating material.

use crate::error::{Error, Result};
use crate::materials::Materials;
use crate::normal::{solve_normal, NormalOptions, NormalSolution};

/// a coated pair in SI units under a normal load.
#[derive(Debug, Clone, Copy)]
pub struct NormalScene {
    /// radius of each sphere (m).
    pub sphere_radius: f64,
    /// coating thickness H (m).
    pub thickness: f64,
    /// coating shear modulus (Pa).
    pub coating_shear_modulus: f64,
    /// coating Poisson ratio.
    pub coating_poisson: f64,
    /// substrate shear modulus (Pa); `None` is a rigid substrate.
    pub substrate_shear_modulus: Option<f64>,
    /// substrate Poisson ratio.
    pub substrate_poisson: f64,
    /// normal load (N).
    pub normal_load: f64,
}

/// the result in SI units.
#[derive(Debug, Clone)]
pub struct NormalResult {
    /// contact radius a (m).
    pub contact_radius: f64,
    /// relative approach of the two bodies (m).
    pub approach: f64,
    /// peak pressure (Pa).
    pub peak_pressure: f64,
    /// the dimensionless solution at the converged a/H.
    pub solution: NormalSolution,
}

impl NormalScene {
    /// the dimensionless materials.
    pub fn materials(&self) -> Result<Materials> {
        let g = match self.substrate_shear_modulus {
            None => 0.0,
            Some(mu0) => self.coating_shear_modulus / mu0,
        };
        Materials::new(g, self.coating_poisson, self.substrate_poisson)
    }

    /// solves for the contact radius.
    pub fn solve(&self, options: &NormalOptions) -> Result<NormalResult> {
        let m = self.materials()?;
        let r_eff = 0.5 * self.sphere_radius;
        let k = 2.0 * (1.0 - m.nu1) * self.normal_load * r_eff
            / (std::f64::consts::PI * self.coating_shear_modulus);
        let c2 = |a: f64| -> Result<f64> { Ok(solve_normal(&m, a / self.thickness, options)?.c2) };
        // start at the Hertz radius of the coating material (C2 = 3 pi / 8) and step by factors
        // of 2 towards the root: f is negative for small a (C2 -> 3 pi/8 as a/H -> 0) and
        // C2 stays below the substrate's Hertz value, so the walk ends
        let hertz = (3.0 * std::f64::consts::PI / 8.0 * k).cbrt();
        let f = |a: f64| -> f64 {
            match c2(a) {
                Ok(c) => a * a * a - c * k,
                Err(_) => f64::NAN,
            }
        };
        let f0 = f(hertz);
        if !f0.is_finite() {
            return Err(c2(hertz).err().unwrap_or_else(|| {
                Error::not_converged("contact radius", "non-finite load equation")
            }));
        }
        let (mut lo, mut hi) = (hertz, hertz);
        let mut steps = 0;
        if f0 > 0.0 {
            while f(lo) > 0.0 {
                hi = lo;
                lo *= 0.5;
                steps += 1;
                if steps > 60 {
                    return Err(Error::not_converged("contact radius", "no bracket below"));
                }
            }
        } else {
            while f(hi) < 0.0 {
                lo = hi;
                hi *= 2.0;
                steps += 1;
                if steps > 60 || !f(hi).is_finite() {
                    return Err(Error::not_converged("contact radius", "no bracket above"));
                }
            }
        }
        let mut conv = roots::SimpleConvergency {
            eps: 1e-13 * hertz,
            max_iter: 200,
        };
        let a = roots::find_root_brent(lo, hi, f, &mut conv)
            .map_err(|e| Error::not_converged("contact radius", format!("{e:?}")))?;
        let s = solve_normal(&m, a / self.thickness, options)?;
        let approach = s.c1 * a * a / r_eff;
        let peak = s.c3 * self.normal_load / (std::f64::consts::PI * a * a);
        Ok(NormalResult {
            contact_radius: a,
            approach,
            peak_pressure: peak,
            solution: s,
        })
    }
}

/// the embedded default case: a 20 um TiN coating (E = 450 GPa, nu = 0.25) on two bearing-steel
/// balls of 10 mm radius (E = 210 GPa, nu = 0.3), pressed together by 50 N.
pub fn default_scene() -> NormalScene {
    let shear = |e: f64, nu: f64| e / (2.0 * (1.0 + nu));
    NormalScene {
        sphere_radius: 0.01,
        thickness: 20e-6,
        coating_shear_modulus: shear(450e9, 0.25),
        coating_poisson: 0.25,
        substrate_shear_modulus: Some(shear(210e9, 0.3)),
        substrate_poisson: 0.3,
        normal_load: 50.0,
    }
}

/// the readable report of a normal scene.
pub fn report(scene: &NormalScene, r: &NormalResult) -> String {
    let s = &r.solution;
    let m = &s.materials;
    format!(
        "coated-contact: two identical coated spheres under a normal load\n\
         \n\
         sphere radius            {:.4} mm (effective radius of the pair {:.4} mm)\n\
         coating                  H = {:.2} um, mu1 = {:.2} GPa, nu1 = {}\n\
         substrate                mu0 = {}, nu0 = {}\n\
         normal load              {} N\n\
         \n\
         contact radius a         {:.4} um   (a/H = {:.4})\n\
         relative approach        {:.4} um\n\
         peak pressure            {:.4} GPa  (mean {:.4} GPa)\n\
         \n\
         paper's coefficients at a/H = {:.4}, mu1/mu0 = {:.4}:\n\
         C1 = {:.8}  C2 = {:.8}  C3 = {:.8}  (relative error estimate {:.1e})\n",
        scene.sphere_radius * 1e3,
        0.5 * scene.sphere_radius * 1e3,
        scene.thickness * 1e6,
        scene.coating_shear_modulus * 1e-9,
        scene.coating_poisson,
        scene
            .substrate_shear_modulus
            .map_or("rigid".to_string(), |g| format!("{:.2} GPa", g * 1e-9)),
        scene.substrate_poisson,
        scene.normal_load,
        r.contact_radius * 1e6,
        s.a_over_h,
        r.approach * 1e6,
        r.peak_pressure * 1e-9,
        scene.normal_load / (std::f64::consts::PI * r.contact_radius.powi(2)) * 1e-9,
        s.a_over_h,
        m.mu_ratio,
        s.c1,
        s.c2,
        s.c3,
        s.error_estimate
    )
}
