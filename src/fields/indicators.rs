//! the numbers a designer reads, with their locations: the largest von Mises stress and the
//! largest principal (tensile) stress in the coating and in the substrate, the peak interface
//! shear and the interface normal stress at the centre.
//!
//! # the search
//! a coarse grid of each region in polar coordinates $(\rho, \theta, z)$: the coating
//! $0 \le z \le H$ in at least 8 steps, the substrate $H \le z \le H + $ `substrate_depth` in
//! steps growing from `depth_step` by 1.25 up to 0.25, radii $0 \le \rho \le$ `radius` in
//! steps of `step` (with $\rho = 1$), one grid for all targets; the angle $\theta = 0$ alone
//! for an axisymmetric traction, else $0 \le \theta \le \pi$ in steps of $5°$ (every traction
//! here is symmetric under $y \to -y$). On a circle of one depth the ten Hankel sums of the
//! field are shared ([`super::spectral`]), so the angles cost an assembly of the tensor each;
//! one set of Poisson tables serves each grid depth. Then, from the best grid point,
//! coordinate ascent: Brent's parabolic/golden search along $\rho$ on the tables of the
//! current depth, along $\theta$ on the sums of the current circle, and along the depth by
//! single points, within one grid step, each to $10^{-7}$ (a smooth maximum's value is then
//! exact to $\sim f''\cdot10^{-14}$), until a sweep moves the value by less than $10^{-14}$ of
//! the scale and the point by less than $10^{-7}$. Maxima on the boundary (the surface, the
//! interface, the axis) are found the same way (the brackets stop there); kinks (the contact
//! edge on the surface) are grid points and golden-section steps need no smoothness. A maximum
//! on the box's outer boundary is not the body's: the box grows ([`indicators`]).
//!
//! # the error estimate
//! every extremum is evaluated again with the refined rules ([`FieldRule::refined`]) at its
//! location; the change is the field's error. The search's share is the largest change of the
//! value over the last sweep. The traction's own relative error ([`SurfaceTraction`]'s
//! `error_estimate`) times the value is added: `error_estimate` is absolute, in the traction's
//! unit. `tests/fields_indicators.rs` checks it against far-refined values.
//!
//! # first yield
//! [`von_mises_maxima`] gives, for a normal contact at $a/H$, the largest von Mises stress of
//! each layer over the mean pressure; [`first_yield`] finds the $a/H$ at which the first of the
//! two reaches its yield strength, given how the mean pressure grows with $a/H$.

use std::f64::consts::PI;

use crate::error::{Error, Result};
use crate::materials::CoatedHalfSpace;
use crate::normal::solve_normal;
use crate::Accuracy;

use super::invariants::{principal, von_mises};
use super::stress::{finish, ring, DepthSlice, FieldRule, Region, Stress, StressField};
use super::traction::{SurfaceTraction, TractionPart};

/// a maximum and where it is (lengths over $a$, value in the traction's unit).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Extremum {
    /// the value.
    pub value: f64,
    /// $x/a$.
    pub x: f64,
    /// $y/a$.
    pub y: f64,
    /// $z/a$.
    pub depth: f64,
    /// absolute error estimate of `value` (module docs).
    pub error_estimate: f64,
}

/// the indicators of one load case (module docs); values in the traction's unit.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Indicators {
    /// the largest von Mises stress in the coating.
    pub coating_von_mises: Extremum,
    /// the largest principal stress in the coating (the ring-crack stress of a hard coating
    /// sits at the surface just outside the contact).
    pub coating_max_principal: Extremum,
    /// the largest von Mises stress in the substrate (`None` on a rigid base or at $a/H = 0$).
    pub substrate_von_mises: Option<Extremum>,
    /// the largest principal stress in the substrate.
    pub substrate_max_principal: Option<Extremum>,
    /// the largest interface shear $\sqrt{\sigma_{xz}^2 + \sigma_{yz}^2}$ at $z = H$.
    pub interface_shear: Option<Extremum>,
    /// $\sigma_{zz}$ at the centre of the interface, $(0, 0, H)$, and its error estimate.
    pub interface_normal_at_centre: Option<(f64, f64)>,
}

impl Indicators {
    /// the largest error estimate of all the indicators.
    pub fn error_estimate(&self) -> f64 {
        let mut e = self
            .coating_von_mises
            .error_estimate
            .max(self.coating_max_principal.error_estimate);
        for x in [
            self.substrate_von_mises,
            self.substrate_max_principal,
            self.interface_shear,
        ]
        .into_iter()
        .flatten()
        {
            e = e.max(x.error_estimate);
        }
        if let Some((_, err)) = self.interface_normal_at_centre {
            e = e.max(err);
        }
        e
    }
}

/// the search's controls.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct IndicatorOptions {
    /// the rules of the field.
    pub rule: FieldRule,
    /// the rules of the error estimate (re-evaluation at the extrema).
    pub check_rule: FieldRule,
    /// the largest $r/a$ searched.
    pub radius: f64,
    /// how far below the interface the substrate is searched (over $a$).
    pub substrate_depth: f64,
    /// horizontal grid step over $a$.
    pub step: f64,
    /// largest depth step over $a$ (the coating gets at least 8 steps).
    pub depth_step: f64,
}

impl Default for IndicatorOptions {
    fn default() -> Self {
        IndicatorOptions {
            rule: FieldRule::default(),
            check_rule: FieldRule::refined(),
            radius: 2.0,
            substrate_depth: 3.0,
            step: 0.05,
            depth_step: 0.05,
        }
    }
}

/// Brent's maximisation of `f` on $[a, b]$ from the interior guess `x0` (parabolic steps with
/// a golden-section fallback), to `tol` in $x$: `(x, f(x))`, never worse than `f(x0)`.
fn brent_max(
    f: &mut dyn FnMut(f64) -> Result<f64>,
    a: f64,
    b: f64,
    x0: f64,
    fx0: f64,
    tol: f64,
) -> Result<(f64, f64)> {
    const GOLD: f64 = 0.381_966_011_250_105;
    let (mut a, mut b) = (a.min(b), a.max(b));
    let (mut x, mut w, mut v) = (x0, x0, x0);
    let (mut fx, mut fw, mut fv) = (-fx0, -fx0, -fx0);
    let (mut d, mut e): (f64, f64) = (0.0, 0.0);
    for _ in 0..100 {
        let m = 0.5 * (a + b);
        let tol1 = tol + 1e-12 * x.abs();
        let tol2 = 2.0 * tol1;
        if (x - m).abs() <= tol2 - 0.5 * (b - a) {
            break;
        }
        let mut golden = true;
        if e.abs() > tol1 {
            let r = (x - w) * (fx - fv);
            let q = (x - v) * (fx - fw);
            let p = (x - v) * q - (x - w) * r;
            let q = 2.0 * (q - r);
            let (p, q) = if q > 0.0 { (-p, q) } else { (p, -q) };
            if p.abs() < (0.5 * q * e).abs() && p > q * (a - x) && p < q * (b - x) {
                e = d;
                d = p / q;
                let u = x + d;
                if u - a < tol2 || b - u < tol2 {
                    d = if m >= x { tol1 } else { -tol1 };
                }
                golden = false;
            }
        }
        if golden {
            e = if x >= m { a - x } else { b - x };
            d = GOLD * e;
        }
        let u = if d.abs() >= tol1 {
            x + d
        } else {
            x + tol1.copysign(d)
        };
        let fu = -f(u)?;
        if fu <= fx {
            if u >= x {
                a = x;
            } else {
                b = x;
            }
            (v, fv) = (w, fw);
            (w, fw) = (x, fx);
            (x, fx) = (u, fu);
        } else {
            if u < x {
                a = u;
            } else {
                b = u;
            }
            if fu <= fw || w == x {
                (v, fv) = (w, fw);
                (w, fw) = (u, fu);
            } else if fu <= fv || v == x || v == w {
                (v, fv) = (u, fu);
            }
        }
    }
    Ok((x, -fx))
}

/// what is maximised.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Target {
    VonMises,
    MaxPrincipal,
    InterfaceShear,
}

impl Target {
    fn of(&self, s: &Stress) -> f64 {
        match self {
            Target::VonMises => von_mises(s),
            Target::MaxPrincipal => principal(s)[0],
            Target::InterfaceShear => s.xz.hypot(s.yz),
        }
    }
}

/// a region's box: depths, horizontal extent, and whether the polar angle is searched.
#[derive(Debug, Clone, Copy)]
struct Domain {
    region: Region,
    z: (f64, f64),
    radius: f64,
    axisymmetric: bool,
}

/// intervals of the polar-angle grid on $[0, \pi]$ (5 degrees) of a traction with shear.
const ANGLE_STEPS: usize = 36;

/// `n + 1` points on $[a, b]$ with `extra` inserted (kept sorted, deduplicated).
fn grid(a: f64, b: f64, step: f64, extra: &[f64]) -> Vec<f64> {
    let n = (((b - a) / step).ceil() as usize).max(1);
    let mut v: Vec<f64> = (0..=n).map(|k| a + (b - a) * k as f64 / n as f64).collect();
    v.extend(extra.iter().copied().filter(|&e| e > a && e < b));
    v.sort_by(|p, q| p.total_cmp(q));
    v.dedup_by(|p, q| (*p - *q).abs() < 1e-12);
    v
}

/// the grid depths of a domain: steps of `depth_step` (at least 8 over a coating), or in the
/// substrate steps growing by 1.25 from `depth_step` below the interface up to 0.25.
fn depth_grid(dom: &Domain, opt: &IndicatorOptions) -> Vec<f64> {
    let (z0, z1) = dom.z;
    if z1 <= z0 {
        return vec![z0];
    }
    if dom.region == Region::Coating {
        return grid(z0, z1, opt.depth_step.min((z1 - z0) / 8.0), &[]);
    }
    let mut v = vec![z0];
    let mut step = opt.depth_step;
    while *v.last().unwrap_or(&z1) < z1 {
        let next = (v.last().copied().unwrap_or(z0) + step).min(z1);
        v.push(next);
        step = (1.25 * step).min(0.25_f64.max(opt.depth_step));
    }
    v
}

/// a point of the search in polar coordinates: $(\rho, \theta, z)$ over $a$.
type Polar = [f64; 3];

/// the value of `target` at polar angle `theta` on the circle of the ten sums `sums`.
fn on_ring(target: Target, sums: &[f64; 10], theta: f64) -> Result<f64> {
    Ok(target.of(&finish(*sums, theta)?))
}

/// the maxima of each of `targets` over `dom` (module docs), without their error estimates:
/// `(value, point, last sweep's change)` per target.
fn search(
    field: &StressField,
    dom: &Domain,
    targets: &[Target],
    opt: &IndicatorOptions,
) -> Result<Vec<(f64, Polar, f64)>> {
    let region = dom.region;
    let zs = depth_grid(dom, opt);
    let rhos = grid(0.0, dom.radius, opt.step, &[1.0]);
    // every traction here is symmetric under y -> -y: the angles of y >= 0; on a circle the
    // ten sums are shared, so the angle costs an assembly of the tensor only
    let thetas: Vec<f64> = if dom.axisymmetric {
        vec![0.0]
    } else {
        (0..=ANGLE_STEPS)
            .map(|k| PI * k as f64 / ANGLE_STEPS as f64)
            .collect()
    };
    // the coarse grid, one pass for every target
    let mut best = vec![(f64::NEG_INFINITY, [0.0; 3], (0usize, 0usize, 0usize)); targets.len()];
    let mut slices = Vec::with_capacity(zs.len());
    for (iz, &z) in zs.iter().enumerate() {
        slices.push(field.at_depth(region, z)?);
        let slice = &slices[iz];
        for (ir, &rho) in rhos.iter().enumerate() {
            let sums = slice.sums(rho)?;
            // on the axis the angle is immaterial
            let angles = if rho == 0.0 {
                &thetas[..1]
            } else {
                &thetas[..]
            };
            for (it, s) in ring(&sums, angles)?.iter().enumerate() {
                for (b, t) in best.iter_mut().zip(targets) {
                    let v = t.of(s);
                    if v > b.0 {
                        *b = (v, [rho, thetas[it], z], (ir, it, iz));
                    }
                }
            }
        }
    }
    targets
        .iter()
        .zip(best)
        .map(|(&t, b)| refine(field, dom, t, (&rhos, &thetas, &zs), &slices, b))
        .collect()
}

/// coordinate ascent from the best grid point (module docs): along $\rho$ on the tables of
/// the current depth, along $\theta$ on the sums of the current circle, along $z$ by single
/// points.
fn refine(
    field: &StressField,
    dom: &Domain,
    target: Target,
    (rhos, thetas, zs): (&[f64], &[f64], &[f64]),
    slices: &[DepthSlice<'_>],
    best: (f64, Polar, (usize, usize, usize)),
) -> Result<(f64, Polar, f64)> {
    let region = dom.region;
    if !best.0.is_finite() {
        return Err(Error::not_converged(
            "indicator search",
            "no finite value on the grid",
        ));
    }
    let (ir, it, iz) = best.2;
    let bracket = |v: &[f64], i: usize| -> (f64, f64) {
        (v[i.saturating_sub(1)], v[(i + 1).min(v.len() - 1)])
    };
    let mut lim = [bracket(rhos, ir), bracket(thetas, it), bracket(zs, iz)];
    let widest = |v: &[f64]| v.windows(2).map(|w| w[1] - w[0]).fold(0.0f64, f64::max);
    let half = [widest(rhos), widest(thetas), widest(zs)];
    let bounds = [(0.0, dom.radius), (0.0, PI), dom.z];
    let mut p = best.1;
    let mut value = best.0;
    let scale = value.abs().max(1e-300);
    let mut last_change = f64::INFINITY;
    for _sweep in 0..20 {
        let start = (value, p);
        // the radius on the tables of the current depth (a grid depth's are kept)
        let own;
        let slice = match slices.iter().find(|s| s.depth() == p[2]) {
            Some(s) => s,
            None => {
                own = field.at_depth(region, p[2])?;
                &own
            }
        };
        let (a, b) = lim[0];
        if b > a {
            let theta = p[1];
            let mut f = |u: f64| on_ring(target, &slice.sums(u)?, theta);
            let (u, fu) = brent_max(&mut f, a, b, p[0], value, 1e-7)?;
            if fu >= value {
                p[0] = u;
                value = fu;
            }
        }
        // the angle on the sums of the current circle
        let (a, b) = lim[1];
        if !dom.axisymmetric && p[0] > 0.0 && b > a {
            let sums = slice.sums(p[0])?;
            let mut f = |u: f64| on_ring(target, &sums, u);
            let (u, fu) = brent_max(&mut f, a, b, p[1], value, 1e-7)?;
            if fu >= value {
                p[1] = u;
                value = fu;
            }
        }
        // the depth, by single points
        let (a, b) = lim[2];
        if b > a {
            let q = p;
            let mut f = |u: f64| on_ring(target, &field.sums_in(region, q[0], u)?, q[1]);
            let (u, fu) = brent_max(&mut f, a, b, p[2], value, 1e-7)?;
            if fu >= value {
                p[2] = u;
                value = fu;
            }
        }
        let moved = (p[0] - start.1[0])
            .abs()
            .max(p[0] * (p[1] - start.1[1]).abs())
            .max((p[2] - start.1[2]).abs());
        last_change = value - start.0;
        // re-centre the brackets (one grid step on each side, within the domain)
        for c in 0..3 {
            let (lo, hi) = bounds[c];
            lim[c] = ((p[c] - half[c]).max(lo), (p[c] + half[c]).min(hi));
        }
        if last_change <= 1e-14 * scale && moved <= 1e-7 {
            break;
        }
    }
    Ok((value, p, last_change.max(0.0)))
}

/// the value of `target` at `p` with the field `f` (refused like [`StressField::stress_in`]).
fn value_at(f: &StressField, region: Region, target: Target, p: [f64; 3]) -> Result<f64> {
    Ok(target.of(&f.stress_in(region, p[0], p[1], p[2])?))
}

/// the maxima of `targets` over `dom` with their error estimates (module docs), and whether
/// any lies on the box's outer boundary ($\rho$ = `radius`, or the bottom of a region that
/// has none).
fn extrema(
    field: &StressField,
    check: &StressField,
    dom: &Domain,
    targets: &[Target],
    opt: &IndicatorOptions,
) -> Result<(Vec<Extremum>, bool)> {
    let zs = depth_grid(dom, opt);
    let bottom_step = zs.windows(2).last().map_or(0.0, |w| w[1] - w[0]);
    let mut on_edge = false;
    let found = search(field, dom, targets, opt)?
        .into_iter()
        .zip(targets)
        .map(|((value, [rho, theta, z], search_change), &target)| {
            let (x, y) = (rho * theta.cos(), rho * theta.sin());
            let refined = value_at(check, dom.region, target, [x, y, z])?;
            let err =
                (refined - value).abs() + search_change + field.traction_error() * value.abs();
            let open_bottom = dom.region == Region::Substrate || field.layer_depth().is_none();
            on_edge |= rho >= dom.radius - 0.5 * opt.step
                || (open_bottom && bottom_step > 0.0 && z >= dom.z.1 - 0.5 * bottom_step);
            Ok(Extremum {
                value,
                x,
                y,
                depth: z,
                error_estimate: err,
            })
        })
        .collect::<Result<Vec<_>>>()?;
    Ok((found, on_edge))
}

/// true when the traction has a shear part (the field is then not axisymmetric).
fn has_shear(t: &SurfaceTraction) -> bool {
    t.parts
        .iter()
        .any(|p| matches!(p, TractionPart::Shear { .. }))
}

/// the largest $a/H$ whose fields the application computes (`coefficients --subsurface`,
/// scenes): the field needs the dense normal solution, and its wavenumber rule and Poisson
/// tables grow like $(a/H)^2$ (one indicator search: about 0.1 s at $a/H = 5$, 3 s at 50).
pub const INDICATORS_UP_TO: f64 = 50.0;

/// the smallest $a/H > 0$ whose indicators are searched: below it the substrate lies beyond
/// $20a$ and its search grid, starting at $z = H$, grows like $a/H$ in cost (1.6 s at 0.05,
/// 8 s at 0.01, 73 s at 0.001; a/H = 1e-300 overflowed the grid). $a/H = 0$ is the
/// homogeneous body.
pub const INDICATORS_FROM: f64 = 0.05;

/// how many times the search box is doubled when a maximum lies on its outer boundary.
const EXTENSIONS: usize = 2;

/// the indicators of `traction` on the body `materials` at $\lambda$ = `a_over_h` (module
/// docs). A maximum found on the outer boundary of the box (at $r/a$ = `radius`, or at the
/// bottom of the substrate's box) is not a maximum of the body: the box is then doubled in
/// radius and depth and searched again, at most twice. Refused: $0 < a/H <$
/// [`INDICATORS_FROM`], what [`StressField::new`]
/// refuses, a non-positive `radius` or step, and a traction that does not vanish at the
/// contact edge (the no-slip shear: its surface stresses are unbounded there, so the
/// coating's maxima do not exist; use a micro-slip or sliding traction).
pub fn indicators(
    materials: &CoatedHalfSpace,
    a_over_h: f64,
    traction: &SurfaceTraction,
    options: &IndicatorOptions,
) -> Result<Indicators> {
    if !(a_over_h == 0.0 || (INDICATORS_FROM..=f64::MAX).contains(&a_over_h)) {
        return Err(Error::invalid(
            "a_over_h",
            a_over_h,
            &format!(
                "0 (a homogeneous body) or at least {INDICATORS_FROM}: a thinner contact puts \
                 the substrate beyond {}a, where its search costs like a/H",
                1.0 / INDICATORS_FROM
            ),
        ));
    }
    for (name, v) in [
        ("radius", options.radius),
        ("step", options.step),
        ("depth_step", options.depth_step),
        ("substrate_depth", options.substrate_depth),
    ] {
        if !(v.is_finite() && v > 0.0) {
            return Err(Error::invalid(name, v, "a finite number > 0"));
        }
    }
    let mut opt = *options;
    let mut attempt = 0;
    loop {
        let (ind, on_edge) = indicators_in_box(materials, a_over_h, traction, &opt)?;
        if !on_edge || attempt == EXTENSIONS {
            return Ok(ind);
        }
        attempt += 1;
        opt.radius *= 2.0;
        opt.substrate_depth *= 2.0;
    }
}

/// [`indicators`] in the box of `options`, and whether a maximum lies on its outer boundary.
fn indicators_in_box(
    materials: &CoatedHalfSpace,
    a_over_h: f64,
    traction: &SurfaceTraction,
    options: &IndicatorOptions,
) -> Result<(Indicators, bool)> {
    let field = StressField::new(materials, a_over_h, traction, options.radius, options.rule)?;
    if field.edge_singular() {
        return Err(Error::invalid(
            "traction",
            "a shear that does not vanish at the contact edge (no slip)",
            "a traction bounded at the edge (normal, sliding or micro-slip)",
        ));
    }
    let check = StressField::new(
        materials,
        a_over_h,
        traction,
        options.radius,
        options.check_rule,
    )?;
    let axisymmetric = !has_shear(traction);
    let h = field.layer_depth();
    let coating = Domain {
        region: Region::Coating,
        z: (0.0, h.unwrap_or(options.substrate_depth)),
        radius: options.radius,
        axisymmetric,
    };
    let both = [Target::VonMises, Target::MaxPrincipal];
    let (c, mut on_edge) = extrema(&field, &check, &coating, &both, options)?;
    let (coating_von_mises, coating_max_principal) = (c[0], c[1]);
    let (mut substrate_von_mises, mut substrate_max_principal) = (None, None);
    let (mut interface_shear, mut interface_normal_at_centre) = (None, None);
    if let Some(h) = h {
        if !materials.is_rigid_substrate() {
            let sub = Domain {
                region: Region::Substrate,
                z: (h, h + options.substrate_depth),
                ..coating
            };
            let (s, edge) = extrema(&field, &check, &sub, &both, options)?;
            on_edge |= edge;
            substrate_von_mises = Some(s[0]);
            substrate_max_principal = Some(s[1]);
        }
        let iface = Domain {
            z: (h, h),
            ..coating
        };
        let (i, edge) = extrema(&field, &check, &iface, &[Target::InterfaceShear], options)?;
        on_edge |= edge;
        interface_shear = Some(i[0]);
        let zz = field.stress_in(Region::Coating, 0.0, 0.0, h)?.zz;
        let zr = check.stress_in(Region::Coating, 0.0, 0.0, h)?.zz;
        interface_normal_at_centre =
            Some((zz, (zr - zz).abs() + field.traction_error() * zz.abs()));
    }
    Ok((
        Indicators {
            coating_von_mises,
            coating_max_principal,
            substrate_von_mises,
            substrate_max_principal,
            interface_shear,
            interface_normal_at_centre,
        },
        on_edge,
    ))
}

/// the largest von Mises stress of the coating and of the substrate (`None` on a rigid base)
/// over the mean pressure $P_z/(\pi a^2)$, for normal contact of the pair at $\lambda$ =
/// `a_over_h` (the normal problem solved to `normal`'s tolerance, the indicators searched with
/// `options`): the pieces of a load-controlled first-yield check.
pub fn von_mises_maxima(
    materials: &CoatedHalfSpace,
    a_over_h: f64,
    normal: &Accuracy,
    options: &IndicatorOptions,
) -> Result<(Extremum, Option<Extremum>)> {
    let s = solve_normal(materials, a_over_h, normal)?;
    let ind = indicators(materials, a_over_h, &s.traction(), options)?;
    Ok((ind.coating_von_mises, ind.substrate_von_mises))
}

/// which layer yields first.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Layer {
    /// the coating.
    Coating,
    /// the substrate.
    Substrate,
}

/// the onset of yield under a growing normal load: the $a/H$ at which the first layer's
/// largest von Mises stress reaches its yield strength.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FirstYield {
    /// $a/H$ at first yield.
    pub a_over_h: f64,
    /// the layer that yields.
    pub layer: Layer,
    /// where, with the von Mises stress over the mean pressure there.
    pub at: Extremum,
    /// the mean pressure at first yield (in the unit of `mean_pressure`'s values).
    pub mean_pressure: f64,
}

/// first yield of a normal contact: `mean_pressure(a/H)` is the mean contact pressure at that
/// contact size (the load control of the caller, e.g. a scene in SI units), `yield_coating` and
/// `yield_substrate` the yield strengths in its unit (the substrate's ignored on a rigid base).
/// Yield starts where $\max(\sigma_{vM}^{coat}/Y_1, \sigma_{vM}^{sub}/Y_0)\,p_m(a/H) = 1$; the
/// utilisation grows with the load, and Brent's method (crate `roots`) finds its root on
/// `a_over_h_range`. Refused: non-positive strengths, a range that does not bracket yield.
pub fn first_yield(
    materials: &CoatedHalfSpace,
    yield_coating: f64,
    yield_substrate: f64,
    mean_pressure: &dyn Fn(f64) -> f64,
    a_over_h_range: (f64, f64),
    normal: &Accuracy,
    options: &IndicatorOptions,
) -> Result<FirstYield> {
    for (name, v) in [
        ("yield_coating", yield_coating),
        ("yield_substrate", yield_substrate),
    ] {
        if !(v.is_finite() && v > 0.0) {
            return Err(Error::invalid(name, v, "a finite number > 0"));
        }
    }
    let (lo, hi) = a_over_h_range;
    if !(lo.is_finite() && hi.is_finite() && lo > 0.0 && hi > lo) {
        return Err(Error::invalid(
            "a_over_h_range",
            format!("({lo}, {hi})"),
            "0 < a/H low < high, finite",
        ));
    }
    let utilisation = |lam: f64| -> Result<(f64, Layer, Extremum, f64)> {
        let (c, s) = von_mises_maxima(materials, lam, normal, options)?;
        let pm = mean_pressure(lam);
        if !(pm.is_finite() && pm > 0.0) {
            return Err(Error::invalid(
                "mean_pressure",
                format!("{pm} at a/H = {lam}"),
                "a finite number > 0",
            ));
        }
        let uc = c.value * pm / yield_coating;
        match s {
            Some(s) if s.value * pm / yield_substrate > uc => {
                Ok((s.value * pm / yield_substrate, Layer::Substrate, s, pm))
            }
            _ => Ok((uc, Layer::Coating, c, pm)),
        }
    };
    let (u_lo, ..) = utilisation(lo)?;
    let (u_hi, ..) = utilisation(hi)?;
    if !(u_lo < 1.0 && u_hi >= 1.0) {
        return Err(Error::not_converged(
            "first yield",
            format!(
                "the utilisation is {u_lo:.4} at a/H = {lo} and {u_hi:.4} at a/H = {hi}: no \
                 onset of yield in between"
            ),
        ));
    }
    let mut failure = None;
    let g = |lam: f64| -> f64 {
        match utilisation(lam) {
            Ok((u, ..)) => u - 1.0,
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
    let root = roots::find_root_brent(lo, hi, g, &mut conv);
    if let Some(e) = failure {
        return Err(e);
    }
    let lam = root.map_err(|e| Error::not_converged("first yield", format!("{e:?}")))?;
    let (_, layer, at, pm) = utilisation(lam)?;
    Ok(FirstYield {
        a_over_h: lam,
        layer,
        at,
        mean_pressure: pm,
    })
}
