//! one body of a contact: its shape near the contact and what it is made of.

use super::{check_positive, CoatedHalfSpace, Elastic};
use crate::error::{Error, Result};

/// the substrate a coating is bonded to.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Substrate {
    /// a rigid base (the coating's displacement vanishes at its bottom).
    Rigid,
    /// an elastic half-space.
    Elastic(Elastic),
}

/// what a body is made of.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum BodyMaterial {
    /// it does not deform.
    Rigid,
    /// one elastic material throughout.
    Homogeneous(Elastic),
    /// a coating of thickness $H$ (m) bonded to a substrate.
    Coated {
        /// the coating's material.
        coating: Elastic,
        /// $H$ (m), at least 0.
        thickness: f64,
        /// what it is bonded to.
        substrate: Substrate,
    },
}

impl BodyMaterial {
    /// the same response with the degenerate coatings resolved: a coating of zero thickness
    /// is its substrate (rigid or homogeneous), and a coating of the substrate's own
    /// material is a homogeneous body.
    pub fn reduced(&self) -> BodyMaterial {
        match *self {
            BodyMaterial::Coated {
                thickness,
                substrate,
                coating,
            } => match substrate {
                Substrate::Rigid if thickness == 0.0 => BodyMaterial::Rigid,
                Substrate::Elastic(s) if thickness == 0.0 || s == coating => {
                    BodyMaterial::Homogeneous(s)
                }
                _ => *self,
            },
            other => other,
        }
    }

    /// the material at the surface (the coating's, for a coated body), `None` when rigid.
    pub fn surface(&self) -> Option<Elastic> {
        match self.reduced() {
            BodyMaterial::Rigid => None,
            BodyMaterial::Homogeneous(e) => Some(e),
            BodyMaterial::Coated { coating, .. } => Some(coating),
        }
    }

    /// the dimensionless coated half-space and its thickness (m) of a coated body; `None`
    /// for a rigid or a homogeneous one (after [`Self::reduced`]).
    pub fn layered(&self) -> Option<(CoatedHalfSpace, f64)> {
        match self.reduced() {
            BodyMaterial::Coated {
                coating,
                thickness,
                substrate,
            } => {
                let (ratio, nu0) = match substrate {
                    Substrate::Rigid => (0.0, 0.0),
                    Substrate::Elastic(s) => {
                        (coating.shear_modulus / s.shear_modulus, s.poisson_ratio)
                    }
                };
                CoatedHalfSpace::new(ratio, coating.poisson_ratio, nu0)
                    .ok()
                    .map(|m| (m, thickness))
            }
            _ => None,
        }
    }

    /// the coating thickness (m), `None` when the body is not coated.
    pub fn thickness(&self) -> Option<f64> {
        match self.reduced() {
            BodyMaterial::Coated { thickness, .. } => Some(thickness),
            _ => None,
        }
    }

    /// the substrate's material, `None` for a rigid body or a rigid substrate; the body's own
    /// material when homogeneous.
    pub fn substrate(&self) -> Option<Elastic> {
        match self.reduced() {
            BodyMaterial::Homogeneous(e) => Some(e),
            BodyMaterial::Coated {
                substrate: Substrate::Elastic(s),
                ..
            } => Some(s),
            _ => None,
        }
    }
}

/// the shape of a body near the contact.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Shape {
    /// a sphere (or a spherical cap) of this radius (m).
    Sphere {
        /// $R_i$ (m).
        radius: f64,
    },
    /// a flat surface (infinite radius).
    Flat,
}

impl Shape {
    /// the curvature $1/R_i$ (1/m), 0 for a flat.
    pub fn curvature(&self) -> f64 {
        match self {
            Shape::Sphere { radius } => 1.0 / radius,
            Shape::Flat => 0.0,
        }
    }
}

/// one body: a shape and a material.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Body {
    /// the shape near the contact.
    pub shape: Shape,
    /// what it is made of.
    pub material: BodyMaterial,
}

impl Body {
    /// a sphere of radius `radius` (m); `field` names the body in messages.
    pub fn sphere(field: &str, radius: f64, material: BodyMaterial) -> Result<Self> {
        check_positive(&format!("{field}.radius"), radius, "m")?;
        check_material(field, &material)?;
        Ok(Body {
            shape: Shape::Sphere { radius },
            material,
        })
    }

    /// a flat body.
    pub fn flat(field: &str, material: BodyMaterial) -> Result<Self> {
        check_material(field, &material)?;
        Ok(Body {
            shape: Shape::Flat,
            material,
        })
    }
}

fn check_material(field: &str, material: &BodyMaterial) -> Result<()> {
    if let BodyMaterial::Coated {
        thickness,
        coating,
        substrate,
    } = material
    {
        if !(thickness.is_finite() && *thickness >= 0.0) {
            return Err(Error::invalid(
                &format!("{field}.coating.thickness"),
                thickness,
                "a finite number >= 0 (m)",
            ));
        }
        if let Substrate::Elastic(s) = substrate {
            let ratio = coating.shear_modulus / s.shear_modulus;
            if ratio.is_nan() || ratio > super::MU_RATIO_MAX {
                return Err(Error::invalid(
                    &format!("{field}.coating modulus"),
                    format!(
                        "{:e} Pa ({ratio:e} times the substrate's)",
                        coating.shear_modulus
                    ),
                    &format!(
                        "a coating at most {:e} times stiffer than its substrate (beyond, a plate \
                         on a foundation: the solvers cannot resolve it in bounded time)",
                        super::MU_RATIO_MAX
                    ),
                ));
            }
        }
    }
    Ok(())
}
