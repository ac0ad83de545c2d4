//! the six Cartesian stresses at any point of the coated body under a surface traction.
//!
//! in the coating the field is the half-space of the coating material, integrated straight
//! from the traction's Copson representation ([`super::copson`], exact up to the surface),
//! plus the layering's correction as Hankel sums over a wavenumber rule ([`super::spectral`],
//! decaying at least like $e^{-\beta}$); in the substrate the whole field is such a sum (its
//! spectrum decays like $e^{-\kappa z}$ with $z \ge H$). Many points at one depth share one set
//! of Poisson tables ([`StressField::stresses_at_depth`], the route of maps); single points
//! sum libm's Bessel functions ([`StressField::stress`]). The slow twin sums the whole field
//! (half-space included) against libm's Bessel functions on a plain wavenumber rule
//! ([`StressField::stress_direct`]).
//!
//! coordinates over the contact radius $a$: $x$, $y$ on the surface, depth $z$ into the body;
//! stresses in the traction's unit ([`super::traction`]), tension positive.

use crate::error::{Error, Result};
use crate::kernels::depth::half_space_polynomials;
use crate::kernels::{LayeredBody, ModeLoad};
use crate::materials::{check_non_negative, CoatedHalfSpace};
use crate::poisson::PoissonRule;
use crate::transform::BetaRule;

use super::copson::{integrals, CopsonPieces, CopsonRule, Integrals, Scratch};
use super::spectral::{assemble, combos, Nodes, Tables, ORDERS};
use super::traction::{Spectrum, SurfaceTraction};

/// the stress tensor at a point, in the traction's unit (tension positive).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Stress {
    /// $\sigma_{xx}$.
    pub xx: f64,
    /// $\sigma_{yy}$.
    pub yy: f64,
    /// $\sigma_{zz}$.
    pub zz: f64,
    /// $\sigma_{xy}$.
    pub xy: f64,
    /// $\sigma_{xz}$.
    pub xz: f64,
    /// $\sigma_{yz}$.
    pub yz: f64,
}

impl Stress {
    /// from `[xx, yy, zz, xy, xz, yz]`.
    pub fn from_array(v: [f64; 6]) -> Self {
        Stress {
            xx: v[0],
            yy: v[1],
            zz: v[2],
            xy: v[3],
            xz: v[4],
            yz: v[5],
        }
    }

    /// `[xx, yy, zz, xy, xz, yz]`.
    pub fn to_array(&self) -> [f64; 6] {
        [self.xx, self.yy, self.zz, self.xy, self.xz, self.yz]
    }

    /// the largest component difference from `other`.
    pub fn max_difference(&self, other: &Stress) -> f64 {
        self.to_array()
            .iter()
            .zip(other.to_array())
            .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()))
    }

    /// the largest component magnitude.
    pub fn max_abs(&self) -> f64 {
        self.to_array().iter().fold(0.0f64, |m, v| m.max(v.abs()))
    }
}

/// coating ($0 \le z \le H$) or substrate ($z \ge H$).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Region {
    /// the layer.
    Coating,
    /// the body below the layer (elastic substrates only).
    Substrate,
}

/// the accuracy controls of a field: the wavenumber rule, the Poisson tables and the $t$ rule
/// of the half-space part (each component's default is the default rule).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct FieldRule {
    /// the $\beta$ rule of the layered part.
    pub beta: BetaRule,
    /// the Poisson tables of the layered part (maps).
    pub poisson: PoissonRule,
    /// the $t$ rule of the half-space part.
    pub copson: CopsonRule,
}

impl FieldRule {
    /// every rule refined (the estimate of the default rules' error).
    pub fn refined() -> Self {
        FieldRule {
            beta: BetaRule::refined(),
            poisson: PoissonRule::refined(),
            copson: CopsonRule::refined(),
        }
    }
}

/// the stress field of one traction on one coated body, ready to evaluate anywhere.
#[derive(Debug, Clone)]
pub struct StressField {
    materials: CoatedHalfSpace,
    a_over_h: f64,
    /// $P$, $A = Q_0 - Q_2$, $B = Q_0 + Q_2$.
    spectra: [Spectrum; 3],
    pieces: CopsonPieces,
    /// the half-space polynomials' coefficients of $(P, A, B)$ in the ten sums: $c_0$, $c_1$.
    half_space: [[[f64; 3]; 10]; 2],
    nodes: Option<Nodes>,
    reach: f64,
    rule: FieldRule,
    error_estimate: f64,
}

impl StressField {
    /// the field of `traction` on the body `materials` with $\lambda$ = `a_over_h` (0: an
    /// infinitely thick coating, i.e. the coating's half-space), evaluable at horizontal
    /// distances $r/a \le$ `reach` (the layered part's rule resolves $J_n(\kappa\rho)$ up to
    /// there). Refused: a negative or non-finite `a_over_h` or `reach`, a traction that fails
    /// [`SurfaceTraction::check`].
    pub fn new(
        materials: &CoatedHalfSpace,
        a_over_h: f64,
        traction: &SurfaceTraction,
        reach: f64,
        rule: FieldRule,
    ) -> Result<Self> {
        check_non_negative("a_over_h", a_over_h)?;
        if !(reach.is_finite() && reach > 0.0) {
            return Err(Error::invalid("reach", reach, "a finite number > 0 (r/a)"));
        }
        traction.check()?;
        let (p, q0, q2) = traction.spectra();
        let spectra = [p, q0.plus_scaled(-1.0, &q2), q0.plus_scaled(1.0, &q2)];
        let pieces = CopsonPieces::new(
            &[
                &spectra[0].pieces[..],
                &spectra[1].pieces[..],
                &spectra[2].pieces[..],
            ],
            rule.copson,
        );
        let nu1 = materials.nu1;
        let polys = [ModeLoad::Pressure, ModeLoad::Shear, ModeLoad::Antiplane]
            .map(|l| half_space_polynomials(l, nu1));
        let half_space = [
            combos(&polys[0].0, &polys[1].0, &polys[2].0),
            combos(&polys[0].1, &polys[1].1, &polys[2].1),
        ];
        let body = LayeredBody::new(materials);
        let nodes = (a_over_h > 0.0).then(|| {
            Nodes::new(
                &body,
                a_over_h,
                [&spectra[0], &spectra[1], &spectra[2]],
                reach,
                rule.beta,
                rule.poisson,
            )
        });
        Ok(StressField {
            materials: *materials,
            a_over_h,
            spectra,
            pieces,
            half_space,
            nodes,
            reach,
            rule,
            error_estimate: traction.error_estimate,
        })
    }

    /// the materials.
    pub fn materials(&self) -> &CoatedHalfSpace {
        &self.materials
    }

    /// $\lambda = a/H$.
    pub fn a_over_h(&self) -> f64 {
        self.a_over_h
    }

    /// the coating thickness $H/a$ (`None` for $a/H = 0$: no interface).
    pub fn layer_depth(&self) -> Option<f64> {
        (self.a_over_h > 0.0).then(|| 1.0 / self.a_over_h)
    }

    /// the largest $r/a$ the field can be evaluated at.
    pub fn reach(&self) -> f64 {
        self.reach
    }

    /// the rule.
    pub fn rule(&self) -> FieldRule {
        self.rule
    }

    /// the traction's own relative error estimate (carried from its producer).
    pub fn traction_error(&self) -> f64 {
        self.error_estimate
    }

    /// the spectra $(P, A, B)$ with $A = Q_0 - Q_2$, $B = Q_0 + Q_2$.
    pub(crate) fn spectra(&self) -> &[Spectrum; 3] {
        &self.spectra
    }

    /// true when the traction does not vanish at the contact edge (the no-slip shear): its
    /// surface stresses are unbounded there.
    pub fn edge_singular(&self) -> bool {
        self.pieces.edge_singular()
    }

    /// wavenumber nodes of the layered part (0 without one).
    pub fn wavenumber_nodes(&self) -> usize {
        self.nodes.as_ref().map_or(0, |n| n.len())
    }

    /// the region of depth $z/a$: the coating down to and including $z = H$.
    pub fn region_of(&self, depth: f64) -> Region {
        match self.layer_depth() {
            Some(h) if depth > h => Region::Substrate,
            _ => Region::Coating,
        }
    }

    fn check_point(&self, region: Region, rho: f64, depth: f64) -> Result<()> {
        if !(depth.is_finite() && depth >= 0.0) {
            return Err(Error::invalid("depth", depth, "a finite number >= 0 (z/a)"));
        }
        if !rho.is_finite() || (self.nodes.is_some() && rho > self.reach * (1.0 + 1e-12)) {
            return Err(Error::invalid(
                "r/a",
                rho,
                &format!("a finite distance <= the field's reach {}", self.reach),
            ));
        }
        match (region, self.layer_depth()) {
            (Region::Coating, Some(h)) if depth > h * (1.0 + 1e-12) => Err(Error::invalid(
                "depth",
                depth,
                &format!("0 <= z/a <= H/a = {h} in the coating"),
            )),
            (Region::Substrate, None) => Err(Error::invalid(
                "region",
                "substrate",
                "the coating only (a/H = 0: the coating is infinitely thick)",
            )),
            (Region::Substrate, Some(h)) if self.materials.is_rigid_substrate() => {
                Err(Error::invalid(
                    "region",
                    format!("substrate (depth {depth}, H/a = {h})"),
                    "the coating only (a rigid base has no field)",
                ))
            }
            (Region::Substrate, Some(h)) if depth < h * (1.0 - 1e-12) => Err(Error::invalid(
                "depth",
                depth,
                &format!("z/a >= H/a = {h} in the substrate"),
            )),
            _ => Ok(()),
        }
    }

    /// the half-space part of the ten sums at $(\rho, \zeta)$.
    fn half_space_sums(&self, rho: f64, zeta: f64, scratch: &mut Scratch) -> Result<[f64; 10]> {
        let mut t: [Integrals; 3] = [[[0.0; 4]; 2]; 3];
        integrals(&self.pieces, rho, zeta, scratch, &mut t)?;
        let mut out = [0.0; 10];
        for (k, o) in out.iter_mut().enumerate() {
            let n = ORDERS[k] as usize;
            for (s, ts) in t.iter().enumerate() {
                let (c0, c1) = (self.half_space[0][k][s], self.half_space[1][k][s]);
                *o += c0 * ts[0][n];
                if zeta > 0.0 {
                    *o += c1 * zeta * ts[1][n];
                }
            }
        }
        Ok(out)
    }

    /// the stress at $(x, y, z)$ (over $a$) in `region` (validated: the coating for
    /// $0 \le z \le H$, the substrate for $z \ge H$; the two differ at $z = H$ in the in-plane
    /// components).
    pub fn stress_in(&self, region: Region, x: f64, y: f64, depth: f64) -> Result<Stress> {
        let rho = x.hypot(y);
        self.check_point(region, rho, depth)?;
        let mut sums = [0.0; 10];
        if region == Region::Coating {
            let mut scratch = Scratch::default();
            sums = self.half_space_sums(rho, depth, &mut scratch)?;
        }
        if let Some(nodes) = &self.nodes {
            let a = nodes.amplitudes(self.depth_h(region, depth), region == Region::Substrate);
            let c = nodes.sums_direct(&a, rho);
            for (s, v) in sums.iter_mut().zip(c) {
                *s += v;
            }
        }
        finish(sums, y.atan2(x))
    }

    /// the stress at $(x, y, z)$, in the coating for $z \le H$ and in the substrate below.
    pub fn stress(&self, x: f64, y: f64, depth: f64) -> Result<Stress> {
        self.stress_in(self.region_of(depth), x, y, depth)
    }

    /// $z/H$ for the layered part, the coating's interface side clamped to 1.
    fn depth_h(&self, region: Region, depth: f64) -> f64 {
        let d = depth * self.a_over_h;
        match region {
            Region::Coating => d.min(1.0),
            Region::Substrate => d.max(1.0),
        }
    }

    /// the stresses at many points `(x, y)` of one depth $z/a$ in `region`: one set of Poisson
    /// tables for the layered part (the route of maps).
    pub fn stresses_at_depth(
        &self,
        region: Region,
        depth: f64,
        points: &[(f64, f64)],
    ) -> Result<Vec<Stress>> {
        for &(x, y) in points {
            self.check_point(region, x.hypot(y), depth)?;
        }
        let slice = self.at_depth(region, depth)?;
        points.iter().map(|&(x, y)| slice.stress(x, y)).collect()
    }

    /// one depth of the field in `region`, its Poisson tables built once: any number of points
    /// of that depth follow at the cost of the half-space part and a table lookup each.
    pub fn at_depth(&self, region: Region, depth: f64) -> Result<DepthSlice<'_>> {
        self.check_point(region, 0.0, depth)?;
        let tables = self.nodes.as_ref().map(|n| {
            let a = n.amplitudes(self.depth_h(region, depth), region == Region::Substrate);
            n.tables(&a)
        });
        Ok(DepthSlice {
            field: self,
            region,
            depth,
            tables,
        })
    }

    /// the half-space part alone at $(x, y, z)$ in the coating material (for tests of the
    /// Copson route): the field of the traction on a homogeneous half-space of the coating.
    pub fn half_space_stress(&self, x: f64, y: f64, depth: f64) -> Result<Stress> {
        if !(depth.is_finite() && depth >= 0.0) {
            return Err(Error::invalid("depth", depth, "a finite number >= 0 (z/a)"));
        }
        let mut scratch = Scratch::default();
        let sums = self.half_space_sums(x.hypot(y), depth, &mut scratch)?;
        finish(sums, y.atan2(x))
    }
}

/// one depth of a [`StressField`] with its Poisson tables ([`StressField::at_depth`]).
pub struct DepthSlice<'a> {
    field: &'a StressField,
    region: Region,
    depth: f64,
    tables: Option<Tables>,
}

impl DepthSlice<'_> {
    /// the depth $z/a$.
    pub fn depth(&self) -> f64 {
        self.depth
    }

    /// the stress at $(x, y)$ of this depth.
    pub fn stress(&self, x: f64, y: f64) -> Result<Stress> {
        let f = self.field;
        let rho = x.hypot(y);
        f.check_point(self.region, rho, self.depth)?;
        let mut sums = if self.region == Region::Coating {
            let mut scratch = Scratch::default();
            f.half_space_sums(rho, self.depth, &mut scratch)?
        } else {
            [0.0; 10]
        };
        if let (Some(n), Some(t)) = (&f.nodes, &self.tables) {
            for (s, v) in sums.iter_mut().zip(n.sums_fast(t, rho)) {
                *s += v;
            }
        }
        finish(sums, y.atan2(x))
    }
}

/// the Cartesian stresses from the ten sums, refused when not finite.
fn finish(sums: [f64; 10], theta: f64) -> Result<Stress> {
    let s = Stress::from_array(assemble(&sums, theta));
    if s.to_array().iter().all(|v| v.is_finite()) {
        Ok(s)
    } else {
        Err(Error::not_converged(
            "stress field",
            format!("a non-finite stress {s:?}"),
        ))
    }
}
