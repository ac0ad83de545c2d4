//! the stresses inside the bodies of a scene: will a coating or its substrate yield?
//!
//! asked for by `yield_strength` (Pa) in `[coating]`, `[substrate]` (the identical spheres:
//! both bodies), `[bodyN]` (the body's own material: the substrate of a coated body, the whole
//! of a homogeneous one) and `[bodyN.coating]`, or by `[output] subsurface = true`; nothing of
//! it runs otherwise.
//!
//! # the load case
//! the contact pressure of the scene over the mean pressure $p_m = P_z/(\pi a^2)$ (the dense
//! normal solution at the scene's $a/H$, Hertz's for an uncoated pair) and, with a tangential
//! load, the shear the scene's state has: Cattaneo-Mindlin's (uncoated) or the micro-slip
//! solution's at the stick ratio found, times $P_x/P_z$ (with partial slip), $fp$ (gross
//! sliding), or the micro-slip shear at $c/a = 0.999$ times $P_x/P_z$ (a load too small to
//! open an annulus of $10^{-3}a$). The no-slip shear (no friction given) is singular at the
//! contact edge, where the coating's maxima do not exist: the normal load alone is used,
//! with a warning. Each deformable body carries the common traction, the shear along $+x$ in
//! its own frame (the other body's field is the mirror image $x \to -x$), on its own material
//! at its own $a/H_i$ (a homogeneous body: the half-space; a coating of its substrate's own
//! elastic material keeps its interface, so that a hardened layer can have its own yield
//! strength). Dissimilar pairs: the shear is Goodman's uncoupled approximation (the plan says
//! so).
//!
//! # the JSON keys
//! `max_von_mises_coating`, `max_von_mises_substrate`, `max_tension_coating`,
//! `max_tension_substrate` (Pa) with `_at` positions $[x, y, z]$ (m, $z$ from the surface into
//! the body), `interface_max_shear` (Pa, `_at` $[x, y]$) and `interface_center_normal` (Pa)
//! refer to one body, named by `subsurface_body`: the coated body whose coating carries the
//! largest von Mises stress (`both` for two identical bodies; for a ball on a coated flat,
//! the flat). `subsurface_bodies` lists every deformable body with the same keys and its own
//! `yield_margin`. A homogeneous body's maxima are its `_substrate` keys (its `[bodyN]`
//! material, whose `yield_strength` it is). With yield strengths: `yield_margin` (the
//! smallest yield strength over the largest von Mises stress of its layer at the scene's
//! loads, over all bodies and layers that have one; `yield_margin_in`, `yield_margin_body`
//! say where), `first_yield_load` (N: the normal load, alone, at which the first layer
//! reaches its yield strength), `first_yield_in` (`coating` or `substrate`) and
//! `first_yield_body`. `subsurface_error_estimate` is the largest absolute error estimate of
//! the maxima (Pa).
//!
//! # first yield by load control
//! at a contact radius $a$ the pressure is $p_m = a/(C_2 s_N R)$ (`control`) and each layer's
//! utilisation $\sigma_{vM}^{\max}(a/H_i)\,p_m/Y$; the largest grows with the load. In
//! $x = \ln a$, $\ln u(x)$ has a slope near 1 ($p_m \propto a$ at a fixed $a/H$): a secant
//! search from the scene's contact radius brackets $u = 1$, Brent's method (crate `roots`)
//! meets it to $10^{-10}$ in $x$; the load is $P_z = \pi a^3/(C_2 s_N R)$. The search stays
//! within [`INDICATORS_FROM`] $\le a/H \le$ [`INDICATORS_UP_TO`] and $a/R \le$ [`LARGE_CONTACT`] (any $a/R < 1$ with
//! `allow_large_contact`); no yield there is a warning, not an error.

use std::f64::consts::PI;
use std::path::Path;

use serde::Serialize;

use super::pipeline::{SceneResult, Step};
use super::schema::LARGE_CONTACT;
use super::Scene;
use crate::error::{Error, Result};
use crate::fields::{
    indicators, maps, Extremum, IndicatorOptions, Indicators, Quantity, StressField,
    SurfaceTraction, INDICATORS_FROM, INDICATORS_UP_TO,
};
use crate::kernels::{ContactScales, PairCompliance};
use crate::materials::{Body, BodyMaterial, CoatedHalfSpace, Substrate};
use crate::plot::{write_heat_map_in, HeatMapUnits};
use crate::slip::STICK_RANGE;
use crate::solver::Solver;

/// the yield strengths of one body (Pa).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct BodyYield {
    /// its coating's.
    pub coating: Option<f64>,
    /// its own material's (the substrate of a coated body, the whole of a homogeneous one).
    pub substrate: Option<f64>,
}

/// what a scene asks of the field inside its bodies.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SubsurfaceRequest {
    /// `[output] subsurface = true`: draw the maps (and compute the maxima).
    pub maps: bool,
    /// the yield strengths of body 1 and body 2 (the identical spheres: the same for both).
    pub yield_strength: [BodyYield; 2],
}

impl SubsurfaceRequest {
    /// true when a yield strength is given.
    pub fn any_yield(&self) -> bool {
        self.yield_strength
            .iter()
            .any(|y| y.coating.is_some() || y.substrate.is_some())
    }

    /// true when anything inside the bodies is asked for.
    pub fn wanted(&self) -> bool {
        self.maps || self.any_yield()
    }
}

/// a checked `yield_strength` of the section `section` (`rigid`: the material is rigid).
pub(super) fn checked_yield(section: &str, v: Option<f64>, rigid: bool) -> Result<Option<f64>> {
    let field = format!("{section}.yield_strength");
    match v {
        None => Ok(None),
        Some(_) if rigid => Err(Error::invalid(
            &field,
            v.unwrap_or_default(),
            "no yield strength for a rigid material (it does not deform)",
        )),
        Some(y) if y.is_finite() && y > 0.0 => Ok(Some(y)),
        Some(y) => Err(Error::invalid(&field, y, "a finite number > 0 (Pa)")),
    }
}

/// one body's maxima in SI units (JSON keys are public; module docs).
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct BodyStresses {
    /// largest von Mises stress in the coating (Pa).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub max_von_mises_coating: Option<f64>,
    /// where (m).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub max_von_mises_coating_at: Option<[f64; 3]>,
    /// largest von Mises stress in the substrate, or in a homogeneous body (Pa).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub max_von_mises_substrate: Option<f64>,
    /// where (m).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub max_von_mises_substrate_at: Option<[f64; 3]>,
    /// largest principal stress in the coating (Pa, tension positive).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub max_tension_coating: Option<f64>,
    /// where (m).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub max_tension_coating_at: Option<[f64; 3]>,
    /// largest principal stress in the substrate, or in a homogeneous body (Pa).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub max_tension_substrate: Option<f64>,
    /// where (m).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub max_tension_substrate_at: Option<[f64; 3]>,
    /// largest shear stress on the interface (Pa).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub interface_max_shear: Option<f64>,
    /// where, $[x, y]$ (m).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub interface_max_shear_at: Option<[f64; 2]>,
    /// $\sigma_{zz}$ at the centre of the interface (Pa, negative in compression).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub interface_center_normal: Option<f64>,
}

impl BodyStresses {
    /// every number it holds.
    fn values(&self) -> Vec<f64> {
        let mut v: Vec<f64> = [
            self.max_von_mises_coating,
            self.max_von_mises_substrate,
            self.max_tension_coating,
            self.max_tension_substrate,
            self.interface_max_shear,
            self.interface_center_normal,
        ]
        .into_iter()
        .flatten()
        .collect();
        for p in [
            self.max_von_mises_coating_at,
            self.max_von_mises_substrate_at,
            self.max_tension_coating_at,
            self.max_tension_substrate_at,
        ]
        .into_iter()
        .flatten()
        {
            v.extend(p);
        }
        v.extend(self.interface_max_shear_at.into_iter().flatten());
        v
    }
}

/// one body of `subsurface_bodies`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct NamedStresses {
    /// `body1`, `body2`, or `both` (two identical bodies).
    pub body: String,
    /// its maxima.
    #[serde(flatten)]
    pub stresses: BodyStresses,
    /// its smallest yield strength over the von Mises stress of the layer (with a strength).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub yield_margin: Option<f64>,
}

/// what the stresses inside add to a scene's result (flattened into its JSON; module docs).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SubsurfaceResult {
    /// the body the keys below refer to.
    pub subsurface_body: String,
    /// its maxima.
    #[serde(flatten)]
    pub stresses: BodyStresses,
    /// the smallest yield margin of all bodies and layers with a yield strength.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub yield_margin: Option<f64>,
    /// the layer of the smallest margin (`coating` or `substrate`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub yield_margin_in: Option<&'static str>,
    /// the body of the smallest margin.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub yield_margin_body: Option<String>,
    /// the normal load (alone) at first yield (N).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub first_yield_load: Option<f64>,
    /// the layer that yields first.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub first_yield_in: Option<&'static str>,
    /// the body that yields first.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub first_yield_body: Option<String>,
    /// the traction the maxima are of (`normal`, `normal + micro-slip`, ...).
    pub subsurface_load_case: String,
    /// the largest absolute error estimate of the maxima (Pa).
    pub subsurface_error_estimate: f64,
    /// every deformable body.
    pub subsurface_bodies: Vec<NamedStresses>,
}

/// the plan's steps for what `scene` asks inside its bodies.
pub(super) fn plan(scene: &Scene) -> Vec<Step> {
    let req = &scene.subsurface;
    let mut steps = Vec::new();
    if !req.wanted() {
        return steps;
    }
    let step = |e: &str, m: &str| Step {
        effect: e.to_string(),
        method: m.to_string(),
    };
    steps.push(step(
        EFFECT_MAXIMA,
        "half-space part in Copson's variable, layered part by Hankel sums over the wavenumber \
         rule (Poisson tables); maxima by a polar grid and Brent's search, checked with \
         refined rules",
    ));
    if req.any_yield() {
        steps.push(step(
            EFFECT_YIELD,
            "load control of the contact radius (normal load alone), Brent's method on the \
             largest von Mises utilisation",
        ));
    }
    if req.maps {
        steps.push(step(
            EFFECT_MAPS,
            "von Mises and largest principal stress over the r-z plane (the x-z plane through \
             the centre with a tangential load), SVG heat maps + CSV",
        ));
    }
    steps
}

const EFFECT_MAXIMA: &str = "stresses inside the bodies (maxima, interface)";
const EFFECT_YIELD: &str = "first yield (normal load at its onset)";
const EFFECT_MAPS: &str = "stress maps inside the bodies";

/// one deformable body's field: its material as a coated half-space and its coating
/// thickness (`None`: homogeneous, the half-space $a/H = 0$).
#[derive(Debug, Clone)]
struct FieldBody {
    name: String,
    materials: CoatedHalfSpace,
    thickness: Option<f64>,
    yields: BodyYield,
}

impl FieldBody {
    fn a_over_h(&self, a: f64) -> f64 {
        self.thickness.map_or(0.0, |h| a / h)
    }
}

/// the field body of `b` (`None` when rigid): a coating keeps its interface even when its
/// elastic material is the substrate's (module docs).
fn field_body(name: &str, b: &Body, yields: BodyYield) -> Result<Option<FieldBody>> {
    let (materials, thickness) = match b.material {
        BodyMaterial::Rigid => return Ok(None),
        BodyMaterial::Homogeneous(e) => (CoatedHalfSpace::homogeneous(e.poisson_ratio)?, None),
        BodyMaterial::Coated {
            coating,
            thickness,
            substrate,
        } => match substrate {
            Substrate::Rigid if thickness > 0.0 => (
                CoatedHalfSpace::rigid_substrate(coating.poisson_ratio)?,
                Some(thickness),
            ),
            Substrate::Rigid => return Ok(None),
            Substrate::Elastic(s) if thickness > 0.0 => (
                CoatedHalfSpace::new(
                    coating.shear_modulus / s.shear_modulus,
                    coating.poisson_ratio,
                    s.poisson_ratio,
                )?,
                Some(thickness),
            ),
            Substrate::Elastic(s) => (CoatedHalfSpace::homogeneous(s.poisson_ratio)?, None),
        },
    };
    Ok(Some(FieldBody {
        name: name.to_string(),
        materials,
        thickness,
        yields,
    }))
}

/// the deformable bodies of a scene (one, `both`, for two identical bodies).
fn field_bodies(scene: &Scene) -> Result<Vec<FieldBody>> {
    let p = &scene.pair;
    let y = scene.subsurface.yield_strength;
    if p.is_identical() {
        return Ok(field_body("both", &p.body1, y[0])?.into_iter().collect());
    }
    let mut out = Vec::new();
    for (i, b) in p.bodies().iter().enumerate() {
        out.extend(field_body(&format!("body{}", i + 1), b, y[i])?);
    }
    Ok(out)
}

/// everything the stresses inside need from the solved scene.
struct Context<'a> {
    scene: &'a Scene,
    solver: &'a Solver,
    pair: &'a PairCompliance,
    scales: &'a ContactScales,
    bodies: Vec<FieldBody>,
}

/// the normal contact at contact radius `a`: the pressure over $p_m$ and $p_m$ (Pa).
fn normal_traction(ctx: &Context<'_>, a: f64) -> Result<(SurfaceTraction, f64)> {
    let (s_n, r) = (ctx.scales.normal_compliance, ctx.scales.radius);
    match ctx.scales.thickness {
        Some(h) if !ctx.pair.is_homogeneous() => {
            let s = ctx.solver.normal(ctx.pair, a / h, ctx.scene.method)?;
            Ok((s.traction(), a / (s.c2 * s_n * r)))
        }
        _ => Ok((SurfaceTraction::hertz(), 8.0 * a / (3.0 * PI * s_n * r))),
    }
}

/// the scene's load case over $p_m$ and its name, with a warning when the shear is left out.
fn load_case(
    ctx: &Context<'_>,
    r: &SceneResult,
    normal: &SurfaceTraction,
) -> Result<(SurfaceTraction, String, Option<String>)> {
    let scene = ctx.scene;
    let a = r.contact_radius;
    let px = scene.tangential_load.unwrap_or(0.0);
    if px <= 0.0 {
        return Ok((normal.clone(), "normal".into(), None));
    }
    let Some(f) = scene.friction else {
        return Ok((
            normal.clone(),
            "normal (the no-slip shear left out)".into(),
            Some(
                "stresses inside: the no-slip shear (no load.friction) is singular like \
                 (1 - r^2/a^2)^(-1/2) at the contact edge, where the coating's maxima do not \
                 exist; the maxima are those of the normal load alone (give load.friction for \
                 the micro-slip shear)"
                    .into(),
            ),
        ));
    };
    let ratio = px / scene.normal_load;
    if r.gross_sliding == Some(true) {
        return Ok((
            normal.with_sliding(f)?,
            "normal + sliding (f p)".into(),
            None,
        ));
    }
    let gamma = r.stick_radius.map_or(1.0, |c| c / a);
    let approx = scene.approximation;
    if ctx.pair.is_homogeneous() {
        let t = SurfaceTraction::cattaneo_mindlin(f, gamma)?;
        return Ok((
            t,
            format!("normal + partial slip (Cattaneo-Mindlin, c/a = {gamma:.6})"),
            None,
        ));
    }
    let lam = r.a_over_h.unwrap_or(0.0);
    let problem = ctx.solver.slip(ctx.pair, lam)?;
    if gamma < STICK_RANGE.1 {
        let t = problem.load_case_traction(gamma, approx, f)?;
        let name = format!("normal + micro-slip ({}, c/a = {gamma:.6})", approx.name());
        return Ok((t, name, None));
    }
    // below the load that opens an annulus of 1e-3 a: the bounded shear of c/a = 0.999 at the
    // scene's P_x
    let shear = problem.traction(STICK_RANGE.1, approx)?;
    let name = format!(
        "normal + micro-slip ({}, c/a = {})",
        approx.name(),
        STICK_RANGE.1
    );
    Ok((normal.plus(&shear.scaled(ratio)), name, None))
}

/// a position in m; $|y| < 10^{-8}a$ (the search's noise off the plane of symmetry) is 0.
fn at(e: &Extremum, a: f64) -> [f64; 3] {
    let y = if e.y.abs() < 1e-8 { 0.0 } else { e.y };
    [e.x * a + 0.0, y * a, e.depth * a]
}

/// a body's indicators in SI units.
fn stresses(b: &FieldBody, ind: &Indicators, a: f64, pm: f64) -> BodyStresses {
    let mut s = BodyStresses::default();
    let (vm, t) = (ind.coating_von_mises, ind.coating_max_principal);
    if b.thickness.is_some() {
        s.max_von_mises_coating = Some(vm.value * pm);
        s.max_von_mises_coating_at = Some(at(&vm, a));
        s.max_tension_coating = Some(t.value * pm);
        s.max_tension_coating_at = Some(at(&t, a));
        if let (Some(vm), Some(t)) = (ind.substrate_von_mises, ind.substrate_max_principal) {
            s.max_von_mises_substrate = Some(vm.value * pm);
            s.max_von_mises_substrate_at = Some(at(&vm, a));
            s.max_tension_substrate = Some(t.value * pm);
            s.max_tension_substrate_at = Some(at(&t, a));
        }
        if let Some(sh) = ind.interface_shear {
            s.interface_max_shear = Some(sh.value * pm);
            s.interface_max_shear_at = Some([sh.x * a, sh.y * a]);
        }
        s.interface_center_normal = ind.interface_normal_at_centre.map(|(v, _)| v * pm);
    } else {
        // a homogeneous body: its own material, the `_substrate` keys
        s.max_von_mises_substrate = Some(vm.value * pm);
        s.max_von_mises_substrate_at = Some(at(&vm, a));
        s.max_tension_substrate = Some(t.value * pm);
        s.max_tension_substrate_at = Some(at(&t, a));
    }
    s
}

/// the smallest yield margin of a body and its layer.
fn margin(b: &FieldBody, s: &BodyStresses) -> Option<(f64, &'static str)> {
    let mut best: Option<(f64, &'static str)> = None;
    for (y, vm, layer) in [
        (b.yields.coating, s.max_von_mises_coating, "coating"),
        (b.yields.substrate, s.max_von_mises_substrate, "substrate"),
    ] {
        if let (Some(y), Some(vm)) = (y, vm) {
            let m = y / vm;
            if best.is_none_or(|(b, _)| m < b) {
                best = Some((m, layer));
            }
        }
    }
    best
}

/// the logarithm of the largest utilisation under the normal load alone at contact radius
/// `a` ($\ln\sigma_{vM} - \ln Y$: no overflow for any strength): `(ln u, body index, layer,
/// load)`.
fn utilisation(ctx: &Context<'_>, a: f64) -> Result<(f64, usize, &'static str, f64)> {
    let (traction, pm) = normal_traction(ctx, a)?;
    let mut best = (f64::NEG_INFINITY, 0, "coating");
    for (i, b) in ctx.bodies.iter().enumerate() {
        if b.yields.coating.is_none() && b.yields.substrate.is_none() {
            continue;
        }
        let ind = indicators(
            &b.materials,
            b.a_over_h(a),
            &traction,
            &IndicatorOptions::default(),
        )?;
        let s = stresses(b, &ind, a, pm);
        for (y, vm, layer) in [
            (b.yields.coating, s.max_von_mises_coating, "coating"),
            (b.yields.substrate, s.max_von_mises_substrate, "substrate"),
        ] {
            if let (Some(y), Some(vm)) = (y, vm) {
                let lu = vm.ln() - y.ln();
                if lu > best.0 {
                    best = (lu, i, layer);
                }
            }
        }
    }
    Ok((best.0, best.1, best.2, pm * PI * a * a))
}

/// the first yield under the normal load alone (module docs): `(load, body, layer)`, or
/// `None` with the reason when it lies outside the range searched.
fn first_yield(
    ctx: &Context<'_>,
    a0: f64,
) -> Result<std::result::Result<(f64, String, &'static str), String>> {
    let r = ctx.scales.radius;
    let h_min = ctx
        .bodies
        .iter()
        .filter_map(|b| b.thickness)
        .fold(f64::INFINITY, f64::min);
    let h_max = ctx
        .bodies
        .iter()
        .filter_map(|b| b.thickness)
        .fold(0.0f64, f64::max);
    let large = if ctx.scene.allow_large_contact {
        0.999
    } else {
        LARGE_CONTACT
    };
    let a_max = (INDICATORS_UP_TO * h_min).min(large * r);
    // every coating at a/H >= INDICATORS_FROM (homogeneous bodies only: 1e-3 of the radius)
    let a_min = if h_max > 0.0 {
        INDICATORS_FROM * h_max
    } else {
        1e-3 * a0
    };
    let (x_lo, x_hi) = (a_min.ln(), a_max.ln());
    let g = |x: f64| -> Result<f64> {
        let (lu, ..) = utilisation(ctx, x.exp())?;
        if !lu.is_finite() {
            return Err(Error::not_converged(
                "first yield",
                format!("a log-utilisation {lu} at a = {:.4e} m", x.exp()),
            ));
        }
        Ok(lu)
    };
    let limit = |hi: bool| {
        if hi {
            format!(
                "no yield below a contact radius of {:.4e} m (a/H = {:.1}, a/R = {:.3}): the \
                 search stops at a/H = {INDICATORS_UP_TO} and a/R = {large}",
                a_max,
                a_max / h_min,
                a_max / r
            )
        } else {
            format!("the bodies yield already at a contact radius of {a_min:.4e} m")
        }
    };
    // a secant search in x = ln a from the scene's contact radius brackets ln u = 0
    let mut xa = a0.ln().clamp(x_lo, x_hi);
    let mut ga = g(xa)?;
    let mut slope = 1.0;
    let mut bracket = None;
    for _ in 0..40 {
        if ga == 0.0 {
            bracket = Some((xa, xa));
            break;
        }
        let xb = (xa - 1.1 * ga / slope).clamp(x_lo, x_hi);
        if xb == xa {
            return Ok(Err(limit(ga < 0.0)));
        }
        let gb = g(xb)?;
        if ga * gb <= 0.0 {
            bracket = Some((xa.min(xb), xa.max(xb)));
            break;
        }
        let s = (gb - ga) / (xb - xa);
        slope = if s.is_finite() && s > 0.2 { s } else { 1.0 };
        (xa, ga) = (xb, gb);
    }
    let Some((lo, hi)) = bracket else {
        return Ok(Err("the utilisation did not cross 1 in 40 steps".into()));
    };
    let x = if lo == hi {
        lo
    } else {
        let mut failure = None;
        let f = |x: f64| -> f64 {
            match g(x) {
                Ok(v) => v,
                Err(e) => {
                    failure.get_or_insert(e);
                    f64::NAN
                }
            }
        };
        let mut conv = roots::SimpleConvergency {
            eps: 1e-10,
            max_iter: 100,
        };
        let root = roots::find_root_brent(lo, hi, f, &mut conv);
        if let Some(e) = failure {
            return Err(e);
        }
        root.map_err(|e| Error::not_converged("first yield", format!("{e:?}")))?
    };
    let (_, body, layer, load) = utilisation(ctx, x.exp())?;
    Ok(Ok((load, ctx.bodies[body].name.clone(), layer)))
}

/// the stresses inside a solved scene (`r`): the maxima, the margins, the first yield and the
/// maps it asks for; files and warnings go into `r`. Nothing runs unless asked.
pub(super) fn solve(
    scene: &Scene,
    solver: &Solver,
    pair: &PairCompliance,
    scales: &ContactScales,
    r: &mut SceneResult,
    out_dir: &Path,
    stem: &str,
) -> Result<()> {
    if !scene.subsurface.wanted() {
        return Ok(());
    }
    let ctx = Context {
        scene,
        solver,
        pair,
        scales,
        bodies: field_bodies(scene)?,
    };
    let a = r.contact_radius;
    let set_method = |r: &mut SceneResult, effect: &str, m: String| {
        if let Some(s) = r.plan.iter_mut().find(|s| s.effect == effect) {
            s.method = m;
        }
    };
    let worst = ctx
        .bodies
        .iter()
        .map(|b| b.a_over_h(a))
        .fold(0.0f64, f64::max);
    let least = ctx
        .bodies
        .iter()
        .map(|b| b.a_over_h(a))
        .filter(|l| *l > 0.0)
        .fold(f64::INFINITY, f64::min);
    if least < INDICATORS_FROM {
        let why = format!(
            "left out: a/H = {least:.3e} is below the {INDICATORS_FROM} from which the field \
             inside is computed (the substrate lies beyond {}a, its search costs like a/H)",
            1.0 / INDICATORS_FROM
        );
        r.warnings.push(format!("stresses inside the bodies {why}"));
        for e in [EFFECT_MAXIMA, EFFECT_YIELD, EFFECT_MAPS] {
            set_method(r, e, format!("none: {why}"));
        }
        return Ok(());
    }
    if worst > INDICATORS_UP_TO {
        let why = format!(
            "left out: a/H = {worst:.1} is beyond the {INDICATORS_UP_TO} up to which the field \
             inside is computed (dense normal solution, a wavenumber rule growing like (a/H)^2)"
        );
        r.warnings.push(format!("stresses inside the bodies {why}"));
        for e in [EFFECT_MAXIMA, EFFECT_YIELD, EFFECT_MAPS] {
            set_method(r, e, format!("none: {why}"));
        }
        return Ok(());
    }
    let (normal, _) = normal_traction(&ctx, a)?;
    let (traction, case, warning) = load_case(&ctx, r, &normal)?;
    r.warnings.extend(warning);
    // the mean pressure the scene's result states (the load control's a/(C2 s_N R) agrees
    // with it to the solves' accuracy)
    let pm_scene = scene.normal_load / (PI * a * a);
    let mut named = Vec::new();
    let mut error = 0.0f64;
    for b in &ctx.bodies {
        let ind = indicators(
            &b.materials,
            b.a_over_h(a),
            &traction,
            &IndicatorOptions::default(),
        )?;
        error = error.max(ind.error_estimate() * pm_scene);
        let s = stresses(b, &ind, a, pm_scene);
        named.push((b, s));
    }
    // the body the top-level keys refer to: the most loaded coating, else the most loaded body
    let key = |s: &BodyStresses| {
        (
            s.max_von_mises_coating.is_some(),
            s.max_von_mises_coating
                .or(s.max_von_mises_substrate)
                .unwrap_or(0.0),
        )
    };
    let top = named
        .iter()
        .enumerate()
        .max_by(|(_, x), (_, y)| {
            let (kx, ky) = (key(&x.1), key(&y.1));
            kx.0.cmp(&ky.0).then(kx.1.total_cmp(&ky.1))
        })
        .map(|(i, _)| i)
        .ok_or_else(|| Error::not_converged("stresses inside", "no deformable body"))?;
    let mut margin_all: Option<(f64, &'static str, String)> = None;
    let bodies_json: Vec<NamedStresses> = named
        .iter()
        .map(|(b, s)| {
            let m = margin(b, s);
            if let Some((v, layer)) = m {
                if margin_all.as_ref().is_none_or(|(w, ..)| v < *w) {
                    margin_all = Some((v, layer, b.name.clone()));
                }
            }
            NamedStresses {
                body: b.name.clone(),
                stresses: s.clone(),
                yield_margin: m.map(|(v, _)| v),
            }
        })
        .collect();
    let mut result = SubsurfaceResult {
        subsurface_body: named[top].0.name.clone(),
        stresses: named[top].1.clone(),
        yield_margin: margin_all.as_ref().map(|m| m.0),
        yield_margin_in: margin_all.as_ref().map(|m| m.1),
        yield_margin_body: margin_all.map(|m| m.2),
        first_yield_load: None,
        first_yield_in: None,
        first_yield_body: None,
        subsurface_load_case: case.clone(),
        subsurface_error_estimate: error,
        subsurface_bodies: bodies_json,
    };
    if let Some(s) = r.plan.iter_mut().find(|s| s.effect == EFFECT_MAXIMA) {
        s.method = format!("{}; load case: {case}", s.method);
    }
    if scene.subsurface.any_yield() {
        match first_yield(&ctx, a)? {
            Ok((load, body, layer)) => {
                result.first_yield_load = Some(load);
                result.first_yield_in = Some(layer);
                result.first_yield_body = Some(body);
            }
            Err(why) => r.warnings.push(format!("first yield not found: {why}")),
        }
    }
    if scene.subsurface.maps {
        for b in &ctx.bodies {
            r.files
                .extend(write_maps(b, &traction, a, pm_scene, &case, out_dir, stem)?);
        }
    }
    let mut values = result.stresses.values();
    for b in &result.subsurface_bodies {
        values.extend(b.stresses.values());
        values.extend(b.yield_margin);
    }
    values.extend(
        [result.yield_margin, result.first_yield_load]
            .into_iter()
            .flatten(),
    );
    values.push(result.subsurface_error_estimate);
    if values.iter().any(|v| !v.is_finite()) {
        return Err(Error::not_converged(
            "stresses inside",
            "a non-finite result",
        ));
    }
    r.subsurface = Some(result);
    Ok(())
}

/// the maps of one body (SI units): von Mises and the largest principal stress.
fn write_maps(
    b: &FieldBody,
    traction: &SurfaceTraction,
    a: f64,
    pm: f64,
    case: &str,
    out_dir: &Path,
    stem: &str,
) -> Result<Vec<String>> {
    let lam = b.a_over_h(a);
    let field = StressField::new(&b.materials, lam, traction, 2.0, Default::default())?;
    let shear = traction
        .parts
        .iter()
        .any(|p| matches!(p, crate::fields::TractionPart::Shear { .. }));
    let x_range = if shear { (-2.0, 2.0) } else { (0.0, 2.0) };
    let depth = b.thickness.map_or(2.0, |h| (1.25 * h / a).clamp(2.0, 6.0));
    let quantities = [Quantity::VonMises, Quantity::MaxPrincipal];
    let found = maps(&field, &quantities, x_range, (0.0, depth), 121, 121)?;
    let name = if b.name == "both" {
        format!("{stem}_subsurface")
    } else {
        format!("{stem}_subsurface_{}", b.name)
    };
    let plane = if shear {
        "x-z plane, y = 0"
    } else {
        "r-z plane"
    };
    let mut files = Vec::new();
    for mut m in found {
        for x in m.xs.iter_mut() {
            *x *= a;
        }
        for z in m.depths.iter_mut() {
            *z *= a;
        }
        for v in m.values.iter_mut().flatten() {
            *v *= pm;
        }
        m.interface = m.interface.map(|h| h * a);
        let q = m.quantity.name();
        let title = format!("{q} (Pa), {}, {plane}; {case}", b.name);
        let value_column = format!("{q}_pa");
        let units = HeatMapUnits {
            x_label: "x (m)",
            z_label: "z (m)",
            columns: ["x_m", "z_m", &value_column],
        };
        let svg = out_dir.join(format!("{name}_{q}.svg"));
        let csv = out_dir.join(format!("{name}_{q}.csv"));
        write_heat_map_in(&m, &title, &units, &svg, &csv)?;
        files.push(svg.display().to_string());
        files.push(csv.display().to_string());
    }
    Ok(files)
}

/// the report's lines for the stresses inside: SI values, and in the scaling units (over
/// the mean pressure $p_m = P_z/(\pi a^2)$, positions over $a$).
pub(super) fn report(scene: &Scene, r: &SceneResult) -> String {
    use super::text::si;
    let Some(s) = &r.subsurface else {
        return String::new();
    };
    let a = r.contact_radius;
    let pm = scene.normal_load / (PI * a * a);
    let mut out = format!(
        "\nstresses inside ({}; error estimate {}; p_m = {} the mean pressure, a = {}):\n",
        s.subsurface_load_case,
        si(s.subsurface_error_estimate, "Pa"),
        si(pm, "Pa"),
        si(a, "m"),
    );
    let pos = |p: &[f64]| {
        let si_part = p.iter().map(|v| si(*v, "m")).collect::<Vec<_>>().join(", ");
        let a_part = p
            .iter()
            .map(|v| format!("{:.4}", v / a + 0.0))
            .collect::<Vec<_>>()
            .join(", ");
        format!("({si_part}) = ({a_part}) a")
    };
    for b in &s.subsurface_bodies {
        let t = &b.stresses;
        let mut line = |what: &str, v: Option<f64>, p: Option<&[f64]>| {
            if let Some(v) = v {
                out.push_str(&format!(
                    "  {:<6} {what:<26} {:>12} = {:>8.5} p_m{}\n",
                    b.body,
                    si(v, "Pa"),
                    v / pm,
                    p.map_or(String::new(), |p| format!("   at {}", pos(p)))
                ));
            }
        };
        line(
            "coating max von Mises",
            t.max_von_mises_coating,
            t.max_von_mises_coating_at.as_ref().map(|p| &p[..]),
        );
        line(
            "coating max tension",
            t.max_tension_coating,
            t.max_tension_coating_at.as_ref().map(|p| &p[..]),
        );
        line(
            "substrate max von Mises",
            t.max_von_mises_substrate,
            t.max_von_mises_substrate_at.as_ref().map(|p| &p[..]),
        );
        line(
            "substrate max tension",
            t.max_tension_substrate,
            t.max_tension_substrate_at.as_ref().map(|p| &p[..]),
        );
        line(
            "interface max shear",
            t.interface_max_shear,
            t.interface_max_shear_at.as_ref().map(|p| &p[..]),
        );
        line("interface sigma_zz centre", t.interface_center_normal, None);
        if let Some(m) = b.yield_margin {
            out.push_str(&format!(
                "  {:<6} yield margin               {m:.4}\n",
                b.body
            ));
        }
    }
    if let (Some(m), Some(layer), Some(body)) =
        (s.yield_margin, s.yield_margin_in, &s.yield_margin_body)
    {
        out.push_str(&format!(
            "yield margin             {m:.4} (yield strength over von Mises, {} {layer}{})\n",
            if body == "both" { "each body's" } else { body },
            if m < 1.0 { ": yields at this load" } else { "" }
        ));
    }
    if let (Some(p), Some(layer), Some(body)) =
        (s.first_yield_load, s.first_yield_in, &s.first_yield_body)
    {
        out.push_str(&format!(
            "first yield              at a normal load of {} in the {layer} of {}\n",
            si(p, "N"),
            if body == "both" { "each body" } else { body }
        ));
    }
    out
}
