//! `reproduce_fretting`: hysteresis loops and the energy per cycle of the paper's three coated
//! pairs (the materials of Tables 4, 5, 6) at a/H = 5 in both approximations, and a sweep of
//! a/H (soft approximation), against the homogeneous Mindlin-Deresiewicz values ([`crate::fretting`],
//! `docs/fretting.md`).
//!
//! the energy is compared two ways: at the same contact radius (the dimensionless
//! $W\mu_1a/(fP_z)^2$ over Mindlin-Deresiewicz of the coating's own $\nu_1$), and at the same
//! loads $P_z$, $Q^*$, $f$ and radius $R$ against uncoated spheres of the coating's material and
//! of the substrate's: with Hertz's $a_h^3 = \tfrac{3\pi}{8}\cdot\frac{2(1-\nu)P_zR}{\pi\mu}$ and
//! the coated $a^3 = C_2\frac{2(1-\nu_1)P_zR}{\pi\mu_1}$,
//! $$ \frac{W}{W_h} = \frac{w(q^*)}{w_h(q^*;\nu)}\cdot\frac{\mu\,a_h}{\mu_1\,a},\qquad
//!    \Big(\frac{a_h}{a}\Big)^3 = \frac{3\pi}{8C_2}\,\frac{(1-\nu)\mu_1}{(1-\nu_1)\mu}. $$

use std::f64::consts::PI;

use super::*;
use crate::fretting::LoadingCurve;
use crate::limits::mindlin_deresiewicz as md;

/// the a/H of the loops and of the energy against the amplitude.
pub const FRETTING_A_OVER_H: f64 = 5.0;

/// the a/H of the sweep.
pub const FRETTING_SWEEP: [f64; 7] = [0.0, 0.5, 1.0, 2.0, 3.0, 5.0, 10.0];

/// the amplitudes of the energy figure: 40 from 0.01 to 0.99 (geometric in $1 - q^*$ above 0.5).
fn amplitudes() -> Vec<f64> {
    let mut q: Vec<f64> = (0..20)
        .map(|k| 0.01 * 50f64.powf(k as f64 / 20.0))
        .collect();
    q.extend((0..20).map(|k| 1.0 - 0.5 * 0.02f64.powf(k as f64 / 19.0)));
    q
}

/// the three pairs: (label, short name, materials) from the reference tables.
fn pairs() -> Result<Vec<(String, String, CoatedHalfSpace)>> {
    let paper = paper();
    let mut out = Vec::new();
    for (name, what) in [
        ("table4", "rigid base"),
        ("table5", "soft coating"),
        ("table6", "hard coating"),
    ] {
        let t = paper.table(name).ok_or_else(|| {
            crate::Error::invalid("table", name, "a table of reference/paper.json")
        })?;
        let m = table_materials(t)?;
        out.push((
            format!("{what} (mu1/mu0 = {}, nu1 = {})", m.mu_ratio, m.nu1),
            format!("G{}", m.mu_ratio),
            m,
        ));
    }
    Ok(out)
}

/// $W/W_h$ at the same loads against uncoated spheres of (`mu_over_mu1`, `nu`), for the coated
/// pair of `m` with coefficient $C_2$.
fn same_load_ratio(w: f64, q: f64, m: &CoatedHalfSpace, c2: f64, mu_over_mu1: f64, nu: f64) -> f64 {
    let radius = (3.0 * PI / (8.0 * c2) * (1.0 - nu) / ((1.0 - m.nu1) * mu_over_mu1)).cbrt();
    w / md::energy_per_cycle(nu, q) * mu_over_mu1 * radius
}

/// the loops (`fretting_loops`), the energy against the amplitude (`fretting`) and against a/H
/// (`fretting_sweep`); returns the findings, which the REPORT draft in `docs/fretting.md`
/// quotes.
pub fn fretting_figures(out: &Path) -> Result<Vec<String>> {
    let solver = Solver::new(Accuracy::default());
    let lam = FRETTING_A_OVER_H;
    let qs = amplitudes();
    let loop_amplitude = 0.8;
    let loop_loads: Vec<f64> = (0..=100)
        .map(|j| loop_amplitude * (1.0 - 2.0 * j as f64 / 100.0))
        .collect();
    let mut energy = Series::new("cycle_amplitude", &qs);
    let mut loops = Series::new("load_ratio", &loop_loads);
    let mut loop_curves = Vec::new();
    let mut findings = Vec::new();
    let mut worst_estimate = 0.0f64;
    let approximations = [Approximation::Stiff, Approximation::Soft];
    for (label, short, m) in pairs()? {
        let c2 = solver.normal(m, lam, Method::Nystrom)?.c2;
        for ap in approximations {
            let curve = LoadingCurve::new(&solver, m, lam, ap)?;
            let mut w = Vec::with_capacity(qs.len());
            for &q in &qs {
                let o = curve.cycle(q)?.outputs()?;
                worst_estimate = worst_estimate.max(o.error_estimate);
                w.push(o.energy_per_cycle);
            }
            energy.add(
                format!("{label}, {}", ap.name()),
                format!("energy_{short}_{}", ap.name()),
                w,
                ap == Approximation::Soft,
            );
            let cy = curve.cycle(loop_amplitude)?;
            let down: Vec<f64> = loop_loads.iter().map(|&q| cy.unloading(q)).collect();
            loop_curves.push(closed_loop(
                format!("{label}, {}", ap.name()),
                &down,
                &loop_loads,
                ap == Approximation::Soft,
            ));
            loops.add(
                String::new(),
                format!("unloading_{short}_{}", ap.name()),
                down,
                false,
            );
            let mut line = format!("{label}, {}, a/H = {lam}:", ap.name());
            for q in [0.1, 0.5, 0.9] {
                let o = curve.cycle(q)?.outputs()?;
                let w = o.energy_per_cycle;
                let same_a = w / md::energy_per_cycle(m.nu1, q);
                let vs_coating = same_load_ratio(w, q, &m, c2, 1.0, m.nu1);
                line.push_str(&format!(
                    " q* = {q}: W mu1 a/(f Pz)^2 = {w:.6e}, 2 Delta* mu1 a/(f Pz) = {:.5}, c*/a = {:.4}; \
                     W / W_MD(nu1) at the same a {same_a:.4}, at the same load {vs_coating:.4}",
                    o.displacement_amplitude, o.stick_ratio
                ));
                if m.mu_ratio > 0.0 {
                    let nu0 = m.nu0;
                    let vs_substrate = same_load_ratio(w, q, &m, c2, 1.0 / m.mu_ratio, nu0);
                    line.push_str(&format!(
                        ", against uncoated substrate spheres {vs_substrate:.4}"
                    ));
                }
                line.push(';');
            }
            let k = cy.outputs()?;
            line.push_str(&format!(
                " reversal stiffness {:.6} (loop's own {:.6}), secant at q* = 0.8 {:.6}",
                k.reversal_stiffness, k.loop_tangent_stiffness, k.secant_stiffness
            ));
            findings.push(line);
        }
    }
    // the homogeneous reference (nu = 0.3), Mindlin-Deresiewicz
    let nu = 0.3;
    energy.add(
        "homogeneous, nu = 0.3 (Mindlin-Deresiewicz)".to_string(),
        "energy_homogeneous_nu0.3".to_string(),
        qs.iter().map(|&q| md::energy_per_cycle(nu, q)).collect(),
        true,
    );
    let down: Vec<f64> = loop_loads
        .iter()
        .map(|&q| md::unloading(nu, loop_amplitude, q))
        .collect();
    loop_curves.push(closed_loop(
        "homogeneous, nu = 0.3 (Mindlin-Deresiewicz)".to_string(),
        &down,
        &loop_loads,
        true,
    ));
    loops.add(
        String::new(),
        "unloading_homogeneous_nu0.3".to_string(),
        down,
        false,
    );
    // the homogeneous check: the slip solver's superposition is the closed form
    let hom = LoadingCurve::new(
        &solver,
        CoatedHalfSpace::homogeneous(nu)?,
        0.0,
        Approximation::Soft,
    )?;
    let dev = qs
        .iter()
        .map(|&q| {
            let w = hom
                .cycle(q)
                .map(|c| c.energy_per_cycle())
                .unwrap_or(f64::NAN);
            (w / md::energy_per_cycle(nu, q) - 1.0).abs()
        })
        .fold(0.0f64, f64::max);
    if dev.is_nan() || dev >= 1e-10 {
        return Err(crate::Error::not_converged(
            "fretting reproduction",
            format!("the homogeneous pair departs from Mindlin-Deresiewicz by {dev:.2e}"),
        ));
    }
    findings.push(format!(
        "homogeneous pair (nu = 0.3) through the slip solver: energy per cycle = Mindlin-Deresiewicz to {dev:.1e} (40 amplitudes); largest error estimate of the coated values {worst_estimate:.1e}"
    ));
    Chart {
        title: "fretting: energy per cycle W mu1 a/(f Pz)^2 against Q*/(f Pz), a/H = 5",
        x_label: "Q* / (f Pz)",
        y_label: "W mu1 a / (f Pz)^2",
        x_scale: Scale::Log10,
        y_scale: Scale::Log10,
        curves: energy.curves.clone(),
        markers: vec![],
    }
    .write_svg(&out.join("fretting.svg"))?;
    write_columns(&out.join("fretting.csv"), &energy.header, &energy.columns)?;
    Chart {
        title: "fretting loops at Q* = 0.8 f Pz, a/H = 5",
        x_label: "2 Delta mu1 a / (f Pz)",
        y_label: "Px / (f Pz)",
        x_scale: Scale::Linear,
        y_scale: Scale::Linear,
        curves: loop_curves,
        markers: vec![],
    }
    .write_svg(&out.join("fretting_loops.svg"))?;
    write_columns(
        &out.join("fretting_loops.csv"),
        &loops.header,
        &loops.columns,
    )?;
    findings.extend(sweep(&solver, out)?);
    Ok(findings)
}

/// the closed loop through the unloading branch `down` at `loads` and its reflection (the
/// reloading branch $s_r(q) = -s_u(-q)$), drawn as $(s, q)$.
fn closed_loop(label: String, down: &[f64], loads: &[f64], dashed: bool) -> Curve {
    Curve {
        label,
        points: down
            .iter()
            .zip(loads)
            .map(|(&s, &q)| (s, q))
            .chain(down.iter().zip(loads).map(|(&s, &q)| (-s, -q)))
            .collect(),
        dashed,
    }
}

/// the energy at $q^* = 0.5$ over Mindlin-Deresiewicz of the coating's material, against a/H,
/// in the soft approximation (the stiff one differs by less than 0.2 % over the sweep, and
/// costs five to twenty times more at a/H = 10).
fn sweep(solver: &Solver, out: &Path) -> Result<Vec<String>> {
    let q = 0.5;
    let mut s = Series::new("a_over_h", &FRETTING_SWEEP);
    let mut findings = Vec::new();
    for (label, short, m) in pairs()? {
        for ap in [Approximation::Soft] {
            let mut ratio = Vec::new();
            for &lam in &FRETTING_SWEEP {
                let curve = LoadingCurve::new(solver, m, lam, ap)?;
                let w = curve.cycle(q)?.energy_per_cycle();
                ratio.push(w / md::energy_per_cycle(m.nu1, q));
            }
            let text: Vec<String> = ratio.iter().map(|r| format!("{r:.4}")).collect();
            findings.push(format!(
                "{label}, {}: W/W_MD(nu1) at q* = {q} over a/H = {FRETTING_SWEEP:?}: {}",
                ap.name(),
                text.join(", ")
            ));
            s.add(
                format!("{label}, {}", ap.name()),
                format!("energy_ratio_{short}_{}", ap.name()),
                ratio,
                false,
            );
        }
    }
    s.write(
        out,
        "fretting_sweep",
        "fretting: W / W_MD(nu1) at Q* = 0.5 f Pz against a/H (same contact radius)",
        "a/H",
        "W / W_Mindlin-Deresiewicz",
    )?;
    Ok(findings)
}
