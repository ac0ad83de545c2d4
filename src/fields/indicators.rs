//! the numbers a designer reads, with their locations: the largest von Mises stress and the
//! largest principal (tensile) stress in the coating and in the substrate, the peak interface
//! shear and the interface normal stress at the centre.
//!
//! # the search
//! a coarse grid of each region (the coating $0 \le z \le H$ in at least 8 steps, the
//! substrate $H \le z \le H + $ `substrate_depth` in steps growing from `depth_step` by 1.25
//! up to 0.25, horizontal distances up to `radius`, one grid for all targets; the plane
//! $y = 0$, $x \ge 0$ for an axisymmetric traction, the half space $y \ge 0$ otherwise, by the
//! symmetry $y \to -y$ of every traction here, with steps `2 step` in $x$ and `5 step` in $y$),
//! one set of Poisson tables per grid depth; then,
//! from the best grid point, coordinate ascent: Brent's parabolic/golden search along each
//! horizontal coordinate on the tables of the current depth, and along the depth by single
//! points, within one grid step, each to $10^{-7}$ in position (a smooth maximum's value is then
//! exact to $\sim f''\cdot10^{-14}$), until a sweep moves the value by less than $10^{-14}$ of
//! the scale and every coordinate by less than $10^{-7}$. Maxima on the boundary (the surface, the
//! interface, the axis) are found the same way (the brackets stop there); kinks (the contact
//! edge on the surface) are grid points and golden-section steps need no smoothness.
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

use crate::Accuracy;
use crate::error::{Error, Result};
use crate::materials::CoatedHalfSpace;
use crate::normal::solve_normal;

use super::invariants::{principal, von_mises};
use super::stress::{DepthSlice, FieldRule, Region, Stress, StressField};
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

/// a region's box: depths, horizontal extent, and whether $y$ is searched.
#[derive(Debug, Clone, Copy)]
struct Domain {
    region: Region,
    z: (f64, f64),
    radius: f64,
    axisymmetric: bool,
}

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

/// the maxima of each of `targets` over `dom` (module docs), without their error estimates:
/// `(value, point, last sweep's change)` per target.
fn search(
    field: &StressField,
    dom: &Domain,
    targets: &[Target],
    opt: &IndicatorOptions,
) -> Result<Vec<(f64, [f64; 3], f64)>> {
    let region = dom.region;
    let zs = depth_grid(dom, opt);
    let xs = if dom.axisymmetric {
        grid(0.0, dom.radius, opt.step, &[1.0])
    } else {
        grid(-dom.radius, dom.radius, 2.0 * opt.step, &[-1.0, 1.0])
    };
    let ys = if dom.axisymmetric {
        vec![0.0]
    } else {
        // across the load the fields vary slowly (every traction here is symmetric in y and
        // peaks on y = 0): a coarser grid, refined like the others
        grid(0.0, dom.radius, 5.0 * opt.step, &[])
    };
    // the coarse grid, one pass for every target
    let mut best = vec![(f64::NEG_INFINITY, [0.0; 3], (0usize, 0usize, 0usize)); targets.len()];
    let mut slices = Vec::with_capacity(zs.len());
    for (iz, &z) in zs.iter().enumerate() {
        slices.push(field.at_depth(region, z)?);
        let slice = &slices[iz];
        for (iy, &y) in ys.iter().enumerate() {
            for (ix, &x) in xs.iter().enumerate() {
                if x.hypot(y) > dom.radius + 1e-12 {
                    continue;
                }
                let s = slice.stress(x, y)?;
                for (b, t) in best.iter_mut().zip(targets) {
                    let v = t.of(&s);
                    if v > b.0 {
                        *b = (v, [x, y, z], (ix, iy, iz));
                    }
                }
            }
        }
    }
    targets
        .iter()
        .zip(best)
        .map(|(&t, b)| refine(field, dom, t, opt, (&xs, &ys, &zs), &slices, b))
        .collect()
}

/// coordinate ascent from the best grid point (module docs).
fn refine(
    field: &StressField,
    dom: &Domain,
    target: Target,
    opt: &IndicatorOptions,
    (xs, ys, zs): (&[f64], &[f64], &[f64]),
    slices: &[DepthSlice<'_>],
    best: (f64, [f64; 3], (usize, usize, usize)),
) -> Result<(f64, [f64; 3], f64)> {
    let region = dom.region;
    if !best.0.is_finite() {
        return Err(Error::not_converged(
            "indicator search",
            "no finite value on the grid",
        ));
    }
    let (ix, iy, iz) = best.2;
    let bracket = |v: &[f64], i: usize| -> (f64, f64) {
        (v[i.saturating_sub(1)], v[(i + 1).min(v.len() - 1)])
    };
    let mut lim = [bracket(xs, ix), bracket(ys, iy), bracket(zs, iz)];
    let mut p = best.1;
    let mut value = best.0;
    let scale = value.abs().max(1e-300);
    let mut last_change = f64::INFINITY;
    for _sweep in 0..20 {
        let start = (value, p);
        // horizontal coordinates on the tables of the current depth (a grid depth's are kept)
        let own;
        let slice = match slices.iter().find(|s| s.depth() == p[2]) {
            Some(s) => s,
            None => {
                own = field.at_depth(region, p[2])?;
                &own
            }
        };
        for c in 0..2 {
            if c == 1 && dom.axisymmetric {
                continue;
            }
            let (a, b) = lim[c];
            if b - a <= 0.0 {
                continue;
            }
            let q = p;
            let radius = dom.radius;
            let mut f = |u: f64| -> Result<f64> {
                let mut r = q;
                r[c] = u;
                if r[0].hypot(r[1]) > radius + 1e-12 {
                    return Ok(f64::NEG_INFINITY);
                }
                Ok(target.of(&slice.stress(r[0], r[1])?))
            };
            let (u, fu) = brent_max(&mut f, a, b, p[c], value, 1e-7)?;
            if fu >= value {
                p[c] = u;
                value = fu;
            }
        }
        // the depth, by single points
        let (a, b) = lim[2];
        if b > a {
            let q = p;
            let mut f =
                |u: f64| -> Result<f64> { Ok(target.of(&field.stress_in(region, q[0], q[1], u)?)) };
            let (u, fu) = brent_max(&mut f, a, b, p[2], value, 1e-7)?;
            if fu >= value {
                p[2] = u;
                value = fu;
            }
        }
        let moved = (0..3).fold(0.0f64, |m, c| m.max((p[c] - start.1[c]).abs()));
        last_change = value - start.0;
        // re-centre the brackets (one grid step on each side, within the domain)
        let dz = zs.windows(2).map(|w| w[1] - w[0]).fold(0.0f64, f64::max);
        let half = [opt.step, opt.step, dz];
        for c in 0..3 {
            let (lo, hi) = match c {
                0 if dom.axisymmetric => (0.0, dom.radius),
                0 => (-dom.radius, dom.radius),
                1 => (0.0, dom.radius),
                _ => dom.z,
            };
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

/// the maxima of `targets` over `dom` with their error estimates (module docs).
fn extrema(
    field: &StressField,
    check: &StressField,
    dom: &Domain,
    targets: &[Target],
    opt: &IndicatorOptions,
) -> Result<Vec<Extremum>> {
    search(field, dom, targets, opt)?
        .into_iter()
        .zip(targets)
        .map(|((value, p, search_change), &target)| {
            let refined = value_at(check, dom.region, target, p)?;
            let err =
                (refined - value).abs() + search_change + field.traction_error() * value.abs();
            Ok(Extremum {
                value,
                x: p[0],
                y: p[1],
                depth: p[2],
                error_estimate: err,
            })
        })
        .collect()
}

/// true when the traction has a shear part (the field is then not axisymmetric).
fn has_shear(t: &SurfaceTraction) -> bool {
    t.parts
        .iter()
        .any(|p| matches!(p, TractionPart::Shear { .. }))
}

/// the indicators of `traction` on the body `materials` at $\lambda$ = `a_over_h` (module
/// docs). Refused: what [`StressField::new`] refuses, a non-positive `radius` or step, and a
/// traction that does not vanish at the contact edge (the no-slip shear: its surface
/// stresses are unbounded there, so the coating's maxima do not exist; use a micro-slip or
/// sliding traction).
pub fn indicators(
    materials: &CoatedHalfSpace,
    a_over_h: f64,
    traction: &SurfaceTraction,
    options: &IndicatorOptions,
) -> Result<Indicators> {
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
        z: (0.0, h.unwrap_or(3.0)),
        radius: options.radius,
        axisymmetric,
    };
    let both = [Target::VonMises, Target::MaxPrincipal];
    let c = extrema(&field, &check, &coating, &both, options)?;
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
            let s = extrema(&field, &check, &sub, &both, options)?;
            substrate_von_mises = Some(s[0]);
            substrate_max_principal = Some(s[1]);
        }
        let iface = Domain {
            z: (h, h),
            ..coating
        };
        interface_shear =
            Some(extrema(&field, &check, &iface, &[Target::InterfaceShear], options)?[0]);
        let zz = field.stress_in(Region::Coating, 0.0, 0.0, h)?.zz;
        let zr = check.stress_in(Region::Coating, 0.0, 0.0, h)?.zz;
        interface_normal_at_centre =
            Some((zz, (zr - zz).abs() + field.traction_error() * zz.abs()));
    }
    Ok(Indicators {
        coating_von_mises,
        coating_max_principal,
        substrate_von_mises,
        substrate_max_principal,
        interface_shear,
        interface_normal_at_centre,
    })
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
