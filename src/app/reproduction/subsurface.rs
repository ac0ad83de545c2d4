//! `reproduce_subsurface`: the stresses inside the paper's three coated pairs (the materials
//! of Tables 4, 5, 6: a rigid base, a soft and a hard coating) under the normal load
//! (issue 12, `docs/fields.md`).
//!
//! * `subsurface.svg/.csv`, the design figure: the peak von Mises stress of the coating and of
//!   the substrate against $a/H$ for the soft and the hard coating, over the coated contact's
//!   own mean pressure $p_m = P_z/(\pi a^2)$, with the homogeneous half-space's
//!   $\max\sigma_{vM}/p_m$ (Huber) of the substrate's $\nu_0$ for reference;
//! * `subsurface_indicators.csv`: every indicator of the three pairs at
//!   [`SUBSURFACE_INDICATOR_CASES`], in long form (one row per quantity: `pair` = the table's
//!   number, `quantity` = 1 coating von Mises, 2 coating tension, 3 substrate von Mises,
//!   4 substrate tension, 5 interface shear, 6 interface $\sigma_{zz}$ at the centre; value
//!   over $p_m$, $x$ and $z$ over $a$; a rigid base has no rows 3 and 4);
//! * `subsurface_map_<G>_<quantity>.svg/.csv`: von Mises and the largest principal stress
//!   over the r-z plane at $a/H$ = [`SUBSURFACE_MAP_A_OVER_H`] ($0 \le x, z \le 2a$; the
//!   coating only on the rigid base), the interface drawn.
//!
//! the homogeneous check: at $a/H = 0$ the indicators are Huber's closed-form maxima (von
//! Mises on the axis by golden section on the closed form, the surface tension
//! $(1-2\nu)p_0/3$ at $r = a$); the run fails beyond $10^{-8}$.

use super::*;
use crate::fields::{indicators, maps, IndicatorOptions, Indicators, Quantity, StressField};
use crate::plot::write_heat_map;

/// the a/H of the design figure (log-spaced, 0.1 to 20).
pub const SUBSURFACE_SWEEP: [f64; 13] = [
    0.1, 0.2, 0.3, 0.5, 0.7, 1.0, 1.5, 2.0, 3.0, 5.0, 7.0, 10.0, 20.0,
];

/// the a/H of the indicator table.
pub const SUBSURFACE_INDICATOR_CASES: [f64; 3] = [1.0, 2.0, 5.0];

/// the a/H of the maps.
pub const SUBSURFACE_MAP_A_OVER_H: f64 = 2.0;

/// points of the maps in each direction.
const MAP_POINTS: usize = 51;

/// the three pairs: (table name, table number, label, materials).
fn paper_pairs() -> Result<Vec<(&'static str, f64, String, CoatedHalfSpace)>> {
    let paper = paper();
    let mut out = Vec::new();
    for (name, number, what) in [
        ("table4", 4.0, "rigid base"),
        ("table5", 5.0, "soft coating"),
        ("table6", 6.0, "hard coating"),
    ] {
        let t = paper.table(name).ok_or_else(|| {
            crate::Error::invalid("table", name, "a table of reference/paper.json")
        })?;
        let m = table_materials(t)?;
        out.push((
            name,
            number,
            format!("{what} (mu1/mu0 = {}, nu1 = {})", m.mu_ratio, m.nu1),
            m,
        ));
    }
    Ok(out)
}

/// the indicators of `m` under the normal load at `lam` (dense Nystrom, default accuracy).
fn normal_indicators(solver: &Solver, m: CoatedHalfSpace, lam: f64) -> Result<Indicators> {
    let t = solver.normal(m, lam, Method::Nystrom)?.traction();
    indicators(&m, lam, &t, &IndicatorOptions::default())
}

/// Huber's largest von Mises stress over $p_0$ on the axis and its depth over $a$ (the closed
/// form $\sigma_z = -1/(1+\zeta^2)$, $\sigma_r = -(1+\nu)(1-\zeta\arctan(1/\zeta)) +
/// \frac{1}{2(1+\zeta^2)}$, golden section to $10^{-12}$).
pub fn huber_axis_maximum(nu: f64) -> (f64, f64) {
    let f = |z: f64| {
        let sz = -1.0 / (1.0 + z * z);
        let sr = -(1.0 + nu) * (1.0 - z * (1.0 / z).atan()) + 0.5 / (1.0 + z * z);
        (sr - sz).abs()
    };
    let (mut lo, mut hi) = (0.1, 1.5);
    let g = (5f64.sqrt() - 1.0) / 2.0;
    while hi - lo > 1e-12 {
        let (x1, x2) = (hi - g * (hi - lo), lo + g * (hi - lo));
        if f(x1) > f(x2) {
            hi = x2;
        } else {
            lo = x1;
        }
    }
    let z = 0.5 * (lo + hi);
    (f(z), z)
}

/// the figures and the findings printed by `reproduce_subsurface` (module docs).
pub fn subsurface_figures(out: &Path) -> Result<Vec<String>> {
    let solver = Solver::new(Accuracy::default());
    let pairs = paper_pairs()?;
    let mut findings = Vec::new();
    let mut worst = 0.0f64;
    // the homogeneous check (nu = 0.3): Hertz's pressure, Huber's maxima
    let nu = 0.3;
    let h = normal_indicators(&solver, CoatedHalfSpace::homogeneous(nu)?, 0.0)?;
    let (k, zk) = huber_axis_maximum(nu);
    // over p_m = (2/3) p0
    let dev_vm = (h.coating_von_mises.value / (1.5 * k) - 1.0).abs();
    let dev_t = (h.coating_max_principal.value / (0.5 * (1.0 - 2.0 * nu)) - 1.0).abs();
    if dev_vm.max(dev_t).is_nan() || dev_vm.max(dev_t) > 1e-8 {
        return Err(crate::Error::not_converged(
            "subsurface reproduction",
            format!("the homogeneous maxima depart from Huber's by {dev_vm:.1e}, {dev_t:.1e}"),
        ));
    }
    findings.push(format!(
        "homogeneous (nu = 0.3): max von Mises {:.6} p0 at z = {:.4}a (Huber {k:.6} p0 at {zk:.4}a, \
         {dev_vm:.1e}); surface tension {:.6} p0 at r = {:.4}a ((1-2nu)/3, {dev_t:.1e})",
        h.coating_von_mises.value / 1.5,
        h.coating_von_mises.depth,
        h.coating_max_principal.value / 1.5,
        h.coating_max_principal.x.hypot(h.coating_max_principal.y),
    ));
    // the indicator table
    let mut rows = Vec::new();
    for (_, number, label, m) in &pairs {
        for &lam in &SUBSURFACE_INDICATOR_CASES {
            let ind = normal_indicators(&solver, *m, lam)?;
            worst = worst.max(ind.error_estimate());
            let mut push = |q: f64, v: f64, x: f64, z: f64| {
                rows.push(vec![*number, lam, q, v, x, z]);
            };
            let r = |e: &crate::fields::Extremum| e.x.hypot(e.y);
            let (cv, ct) = (ind.coating_von_mises, ind.coating_max_principal);
            push(1.0, cv.value, r(&cv), cv.depth);
            push(2.0, ct.value, r(&ct), ct.depth);
            let mut line = format!(
                "{label}, a/H = {lam}: coating vM {:.5} at ({:.4}, {:.4}), tension {:.5} at ({:.4}, {:.4})",
                cv.value, r(&cv), cv.depth, ct.value, r(&ct), ct.depth
            );
            if let (Some(sv), Some(st)) = (ind.substrate_von_mises, ind.substrate_max_principal) {
                push(3.0, sv.value, r(&sv), sv.depth);
                push(4.0, st.value, r(&st), st.depth);
                line.push_str(&format!(
                    "; substrate vM {:.5} at ({:.4}, {:.4}), tension {:.5} at ({:.4}, {:.4})",
                    sv.value,
                    r(&sv),
                    sv.depth,
                    st.value,
                    r(&st),
                    st.depth
                ));
            }
            if let (Some(s), Some((n, _))) = (ind.interface_shear, ind.interface_normal_at_centre) {
                let hd = 1.0 / lam;
                push(5.0, s.value, r(&s), hd);
                push(6.0, n, 0.0, hd);
                line.push_str(&format!(
                    "; interface shear {:.5} at r = {:.4}, sigma_zz(0) {n:.5}",
                    s.value,
                    r(&s)
                ));
            }
            findings.push(format!("{line} (over p_m, positions (r, z) over a)"));
        }
    }
    write_csv(
        &out.join("subsurface_indicators.csv"),
        &[
            "pair",
            "a_over_h",
            "quantity",
            "value_over_pm",
            "r_over_a",
            "z_over_a",
        ],
        &rows,
    )?;
    // the maps
    let quantities = [Quantity::VonMises, Quantity::MaxPrincipal];
    for (_, _, label, m) in &pairs {
        let lam = SUBSURFACE_MAP_A_OVER_H;
        let t = solver.normal(*m, lam, Method::Nystrom)?.traction();
        let field = StressField::new(m, lam, &t, 2.0, Default::default())?;
        // a rigid base has no field: the coating only
        let depth = if m.is_rigid_substrate() {
            1.0 / lam
        } else {
            2.0
        };
        let found = maps(
            &field,
            &quantities,
            (0.0, 2.0),
            (0.0, depth),
            MAP_POINTS,
            MAP_POINTS,
        )?;
        for map in found {
            let q = map.quantity.name();
            let name = format!("subsurface_map_G{}_{q}", m.mu_ratio);
            write_heat_map(
                &map,
                &format!("{q} / p_m, {label}, a/H = {lam}"),
                &out.join(format!("{name}.svg")),
                &out.join(format!("{name}.csv")),
            )?;
        }
    }
    // the design figure: soft and hard coating against a/H
    let mut series = Series::new("a_over_h", &SUBSURFACE_SWEEP);
    for (name, _, label, m) in pairs.iter().filter(|p| p.0 != "table4") {
        let (mut coating, mut substrate) = (Vec::new(), Vec::new());
        for &lam in &SUBSURFACE_SWEEP {
            let ind = normal_indicators(&solver, *m, lam)?;
            worst = worst.max(ind.error_estimate());
            coating.push(ind.coating_von_mises.value);
            substrate.push(ind.substrate_von_mises.map_or(0.0, |e| e.value));
        }
        let short = if *name == "table5" { "soft" } else { "hard" };
        // where the substrate's peak passes the coating's (linear in ln a/H between samples)
        let cross = SUBSURFACE_SWEEP
            .windows(2)
            .zip(coating.windows(2).zip(substrate.windows(2)))
            .find_map(|(l, (c, s))| {
                let (d0, d1) = (s[0] - c[0], s[1] - c[1]);
                (d0 * d1 <= 0.0 && d0 != d1).then(|| {
                    let t = d0 / (d0 - d1);
                    (l[0].ln() + t * (l[1].ln() - l[0].ln())).exp()
                })
            });
        let (k0, _) = huber_axis_maximum(m.nu0);
        let hom = 1.5 * k0;
        let below = SUBSURFACE_SWEEP
            .iter()
            .zip(&substrate)
            .filter(|(_, s)| **s < hom)
            .map(|(l, _)| *l)
            .collect::<Vec<_>>();
        findings.push(format!(
            "{label}: substrate peak von Mises / p_m from {:.4} (a/H = {}) to {:.4} (a/H = {}), \
             the homogeneous substrate's {hom:.4}; below it at a/H in {:?}; substrate peak = \
             coating peak at a/H = {}",
            substrate[0],
            SUBSURFACE_SWEEP[0],
            substrate[substrate.len() - 1],
            SUBSURFACE_SWEEP[SUBSURFACE_SWEEP.len() - 1],
            below,
            cross.map_or("none in the sweep".to_string(), |c| format!("{c:.3}")),
        ));
        series.add(
            format!("{short} coating: coating"),
            format!("coating_{short}"),
            coating,
            false,
        );
        series.add(
            format!("{short} coating: substrate"),
            format!("substrate_{short}"),
            substrate,
            true,
        );
    }
    let (k0, _) = huber_axis_maximum(pairs[2].3.nu0);
    series.add(
        format!("homogeneous, nu = {} (Huber)", pairs[2].3.nu0),
        "homogeneous".to_string(),
        vec![1.5 * k0; SUBSURFACE_SWEEP.len()],
        true,
    );
    findings.push(format!(
        "largest error estimate of the indicators {worst:.1e} (over p_m)"
    ));
    Chart {
        title: "peak von Mises / p_m against a/H: coating (solid), substrate (dashed)",
        x_label: "a/H",
        y_label: "max von Mises / p_m",
        x_scale: Scale::Log10,
        y_scale: Scale::Linear,
        curves: series.curves.clone(),
        markers: vec![],
    }
    .write_svg(&out.join("subsurface.svg"))?;
    write_columns(&out.join("subsurface.csv"), &series.header, &series.columns)?;
    Ok(findings)
}
