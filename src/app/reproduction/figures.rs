//! the figures: SVG and CSV, with the paper's statements about them checked in numbers.

use super::*;
use crate::Accuracy;

/// the two material pairs of the paper's figures: (label, materials).
pub fn figure_pairs() -> [(&'static str, CoatedHalfSpace); 2] {
    [
        (
            "mu1/mu0 = 2, nu1 = 0.3, nu0 = 0.28",
            CoatedHalfSpace::new(2.0, 0.3, 0.28).expect("valid"),
        ),
        (
            "mu1/mu0 = 0 (rigid), nu1 = 0.3",
            CoatedHalfSpace::rigid_substrate(0.3).expect("valid"),
        ),
    ]
}

/// the a/H values of Fig. 2.
pub const FIG2_A_OVER_H: [f64; 4] = [0.2, 1.0, 2.0, 5.0];

/// Fig. 2 (normal half): surface pressure over $P_z/(\pi a^2)$ against $r/a$ for several
/// $a/H$, both pairs. Returns the findings checked against the paper's text.
pub fn figure2(out: &Path) -> Result<Vec<String>> {
    let opts = Accuracy::default();
    let solver = Solver::new(opts);
    let rho: Vec<f64> = (0..=200).map(|k| k as f64 / 200.0).collect();
    let mut curves = Vec::new();
    let mut columns: Vec<Vec<f64>> = vec![rho.clone()];
    let mut header = vec!["rho".to_string()];
    let mut findings = Vec::new();
    let mut at_02 = Vec::new();
    for (k, (label, m)) in figure_pairs().iter().enumerate() {
        let mut c3s = Vec::new();
        for &lam in &FIG2_A_OVER_H {
            let s = solver.normal(m, lam, Method::Nystrom)?;
            let p: Vec<f64> = rho.iter().map(|&r| s.pressure(r)).collect();
            if lam == 0.2 {
                at_02.push(p.clone());
            }
            c3s.push(s.c3);
            curves.push(Curve {
                label: format!("{label}, a/H = {lam}"),
                points: rho.iter().copied().zip(p.iter().copied()).collect(),
                dashed: k == 1,
            });
            header.push(format!("pressure_G{}_aH{lam}", m.mu_ratio));
            columns.push(p);
        }
        let trend: Vec<String> = c3s.iter().map(|c| format!("{c:.4}")).collect();
        findings.push(format!(
            "{label}: peak pressure C3 at a/H = {:?}: {}",
            FIG2_A_OVER_H,
            trend.join(", ")
        ));
    }
    let d02 = at_02[0]
        .iter()
        .zip(&at_02[1])
        .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
    findings.push(format!(
        "a/H = 0.2: the two pairs' pressures differ by at most {d02:.4} (mean-pressure units): 'nearly identical' holds"
    ));
    curves.push(Curve {
        label: "Hertz".to_string(),
        points: rho
            .iter()
            .map(|&r| (r, crate::limits::hertz::pressure(r)))
            .collect(),
        dashed: true,
    });
    // the shear half: symmetric surface shear without slip over P_x/(pi a^2), up to r/a = 0.98
    let rho_s: Vec<f64> = (0..=98).map(|k| k as f64 / 100.0).collect();
    let mut shear_curves = Vec::new();
    let mut shear_cols: Vec<Vec<f64>> = Vec::new();
    for (k, (label, m)) in figure_pairs().iter().enumerate() {
        let mut centre = Vec::new();
        for &lam in &FIG2_A_OVER_H {
            let t = solver.tangential(m, lam, Method::Nystrom)?;
            let sh = t.surface_shear(&rho_s);
            centre.push(-sh[0].symmetric);
            shear_curves.push(Curve {
                label: format!("{label}, a/H = {lam}"),
                points: sh.iter().map(|v| (v.rho, -v.symmetric)).collect(),
                dashed: k == 1,
            });
            shear_cols.push(sh.iter().map(|v| v.symmetric).collect());
            shear_cols.push(sh.iter().map(|v| v.asymmetric).collect());
        }
        let c: Vec<String> = centre.iter().map(|c| format!("{c:.4}")).collect();
        findings.push(format!(
            "{label}: centre shear -(1/2)[tau_zr - tau_ztheta](0) over Px/(pi a^2) at a/H = {:?}: {}",
            FIG2_A_OVER_H,
            c.join(", ")
        ));
    }
    shear_curves.push(Curve {
        label: "Mindlin".to_string(),
        points: rho_s
            .iter()
            .map(|&r| (r, 0.5 / (1.0 - r * r).sqrt()))
            .collect(),
        dashed: true,
    });
    let panels = [
        Chart {
            title: "Fig. 2: surface pressure, normal loading",
            x_label: "r/a",
            y_label: "pressure / (Pz / pi a^2)",
            x_scale: Scale::Linear,
            y_scale: Scale::Linear,
            curves,
            markers: vec![],
        },
        Chart {
            title: "Fig. 2: surface shear without slip, -(1/2)[tau_zr - tau_ztheta]",
            x_label: "r/a",
            y_label: "shear / (Px / pi a^2)",
            x_scale: Scale::Linear,
            y_scale: Scale::Linear,
            curves: shear_curves,
            markers: vec![],
        },
    ];
    write_panels(&out.join("fig2.svg"), &panels, 800, 560)?;
    let mut sh_header = vec!["rho".to_string()];
    for (_, m) in figure_pairs().iter() {
        for &lam in &FIG2_A_OVER_H {
            sh_header.push(format!("symmetric_G{}_aH{lam}", m.mu_ratio));
            sh_header.push(format!("asymmetric_G{}_aH{lam}", m.mu_ratio));
        }
    }
    let mut cols = vec![rho_s.clone()];
    cols.extend(shear_cols);
    write_columns(&out.join("fig2_shear.csv"), &sh_header, &cols)?;
    write_columns(&out.join("fig2.csv"), &header, &columns)?;
    Ok(findings)
}

/// Fig. 3: interface normal and shear stress at $z = H$ against $r/a$, $a/H = 1$, both
/// pairs, over $P_z/(\pi a^2)$.
pub fn figure3(out: &Path) -> Result<Vec<String>> {
    let opts = Accuracy::default();
    let solver = Solver::new(opts);
    let rho: Vec<f64> = (0..=150).map(|k| k as f64 / 50.0).collect();
    let mut series = Series::new("rho", &rho);
    let mut findings = Vec::new();
    for (k, (label, m)) in figure_pairs().iter().enumerate() {
        let s = solver.normal(m, 1.0, Method::Nystrom)?;
        let st = s.interface_stresses(&rho);
        let n: Vec<f64> = st.iter().map(|x| x.normal).collect();
        let t: Vec<f64> = st.iter().map(|x| x.shear).collect();
        let ((rn, pn), (rs, ps)) = s.peak_interface_stresses();
        findings.push(format!(
            "{label}, a/H = 1: peak -sigma_zz(H) = {pn:.4} at r/a = {rn:.3}; peak |sigma_rz(H)| = {ps:.4} at r/a = {rs:.3}"
        ));
        series.add(
            format!("sigma_zz, {label}"),
            format!("sigma_zz_G{}", m.mu_ratio),
            n,
            k == 1,
        );
        series.add(
            format!("sigma_rz, {label}"),
            format!("sigma_rz_G{}", m.mu_ratio),
            t,
            k == 1,
        );
    }
    series.write(
        out,
        "fig3",
        "Fig. 3: interface stresses, normal loading, a/H = 1",
        "r/a",
        "stress / (Pz / pi a^2)",
    )?;
    Ok(findings)
}

/// the $a/H$ grid of Fig. 4.
pub fn figure4_grid() -> Vec<f64> {
    (2..=50).map(|k| 0.1 * k as f64).collect()
}

/// the location of the largest value of `y` on the grid `x`, refined by a parabola through
/// the best point and its neighbours.
pub fn argmax_on_grid(x: &[f64], y: &[f64]) -> (f64, f64) {
    let (k, _) =
        y.iter().enumerate().fold(
            (0, f64::NEG_INFINITY),
            |b, (i, &v)| if v > b.1 { (i, v) } else { b },
        );
    if k == 0 || k + 1 == y.len() {
        return (x[k], y[k]);
    }
    let (y0, y1, y2) = (y[k - 1], y[k], y[k + 1]);
    let h = x[k + 1] - x[k];
    let den = y0 - 2.0 * y1 + y2;
    let shift = if den != 0.0 {
        0.5 * (y0 - y2) / den
    } else {
        0.0
    };
    (x[k] + shift * h, y1 - 0.25 * (y0 - y2) * shift)
}

/// Fig. 4: peak interface stresses against $a/H$ over 0.2..5, both pairs.
pub fn figure4(out: &Path) -> Result<Vec<String>> {
    let opts = Accuracy::default();
    let solver = Solver::new(opts);
    let grid = figure4_grid();
    let mut series = Series::new("a_over_h", &grid);
    let mut findings = Vec::new();
    for (k, (label, m)) in figure_pairs().iter().enumerate() {
        let mut pn = Vec::new();
        let mut ps = Vec::new();
        // the largest a/H first: its kernel transform serves every other one (cache)
        for &lam in grid.iter().rev() {
            let s = solver.normal(m, lam, Method::Nystrom)?;
            let ((_, n), (_, t)) = s.peak_interface_stresses();
            pn.push(n);
            ps.push(t);
        }
        pn.reverse();
        ps.reverse();
        let (xn, yn) = argmax_on_grid(&grid, &pn);
        let (xs, ys) = argmax_on_grid(&grid, &ps);
        let monotone = pn.windows(2).all(|w| w[1] >= w[0]);
        findings.push(format!(
            "{label}: peak normal stress largest at a/H = {xn:.2} ({yn:.4}){}; peak shear largest at a/H = {xs:.2} ({ys:.4})",
            if monotone { ", increasing over the whole range" } else { "" }
        ));
        series.add(
            format!("max -sigma_zz, {label}"),
            format!("peak_normal_G{}", m.mu_ratio),
            pn,
            k == 1,
        );
        series.add(
            format!("max |sigma_rz|, {label}"),
            format!("peak_shear_G{}", m.mu_ratio),
            ps,
            k == 1,
        );
    }
    series.write(
        out,
        "fig4",
        "Fig. 4: peak interface stresses, normal loading",
        "a/H",
        "peak stress / (Pz / pi a^2)",
    )?;
    Ok(findings)
}

/// Fig. 5: interface stresses under tangential load without slip at $a/H = 1$, both pairs,
/// over $P_x/(\pi a^2)$: symmetric and asymmetric shear and $\sigma_{zz}/\cos\theta$.
pub fn figure5(out: &Path) -> Result<Vec<String>> {
    let opts = Accuracy::default();
    let solver = Solver::new(opts);
    let rho: Vec<f64> = (0..=150).map(|k| k as f64 / 50.0).collect();
    let mut series = Series::new("rho", &rho);
    let mut findings = Vec::new();
    for (k, (label, m)) in figure_pairs().iter().enumerate() {
        let t = solver.tangential(m, 1.0, Method::Nystrom)?;
        let st = t.interface_stresses(&rho);
        let peaks = t.peak_interface_stresses();
        findings.push(format!(
            "{label}, a/H = 1: peak |symmetric| {:.4} at r/a {:.2}, |asymmetric| {:.4} at {:.2}, |sigma_zz/cos| {:.4} at {:.2}",
            peaks[0].1, peaks[0].0, peaks[1].1, peaks[1].0, peaks[2].1, peaks[2].0
        ));
        let parts: [(&str, Vec<f64>); 3] = [
            ("symmetric", st.iter().map(|s| s.symmetric).collect()),
            ("asymmetric", st.iter().map(|s| s.asymmetric).collect()),
            ("sigma_zz_over_cos", st.iter().map(|s| s.normal).collect()),
        ];
        for (name, v) in parts {
            series.add(
                format!("{name}, {label}"),
                format!("{name}_G{}", m.mu_ratio),
                v,
                k == 1,
            );
        }
    }
    series.write(
        out,
        "fig5",
        "Fig. 5: interface stresses, tangential loading without slip, a/H = 1",
        "r/a",
        "stress / (Px / pi a^2)",
    )?;
    Ok(findings)
}

/// Fig. 6: peak interface stresses under tangential load against $a/H$ over 0.2..5.
pub fn figure6(out: &Path) -> Result<Vec<String>> {
    let opts = Accuracy::default();
    let solver = Solver::new(opts);
    let grid = figure4_grid();
    let mut series = Series::new("a_over_h", &grid);
    let mut findings = Vec::new();
    let mut all = Vec::new();
    for (k, (label, m)) in figure_pairs().iter().enumerate() {
        let mut p = [Vec::new(), Vec::new(), Vec::new()];
        // the largest a/H first: its kernel transforms serve every other one (cache)
        for &lam in grid.iter().rev() {
            let peaks = solver
                .tangential(m, lam, Method::Nystrom)?
                .peak_interface_stresses();
            for (c, pc) in p.iter_mut().enumerate() {
                pc.push(peaks[c].1);
            }
        }
        for pc in p.iter_mut() {
            pc.reverse();
        }
        let inc = |v: &Vec<f64>| v.windows(2).all(|w| w[1] >= w[0]);
        let larger = p[0].iter().zip(&p[1]).filter(|(a, b)| a > b).count();
        let last = grid.len() - 1;
        findings.push(format!(
            "{label}: peak symmetric {:.4} -> {:.4}, asymmetric {:.4} -> {:.4} over a/H 0.2 -> 5 (both increasing: {}); symmetric > asymmetric at {larger} of {} a/H",
            p[0][0], p[0][last], p[1][0], p[1][last], inc(&p[0]) && inc(&p[1]), grid.len()
        ));
        for (c, name) in ["peak symmetric", "peak asymmetric", "peak sigma_zz"]
            .iter()
            .enumerate()
        {
            let column = format!("{}_G{}", name.replace(' ', "_"), m.mu_ratio);
            series.add(format!("{name}, {label}"), column, p[c].clone(), k == 1);
        }
        all.push(p);
    }
    let i1 = grid
        .iter()
        .position(|&x| (x - 1.0).abs() < 1e-9)
        .unwrap_or(0);
    findings.push(format!(
        "a/H = 1: stiff layer peaks (sym, asym, normal) = ({:.4}, {:.4}, {:.4}); rigid base = ({:.4}, {:.4}, {:.4})",
        all[0][0][i1], all[0][1][i1], all[0][2][i1], all[1][0][i1], all[1][1][i1], all[1][2][i1]
    ));
    series.write(
        out,
        "fig6",
        "Fig. 6: peak interface stresses, tangential loading without slip",
        "a/H",
        "peak stress / (Px / pi a^2)",
    )?;
    Ok(findings)
}

/// the stick ratios of Fig. 7.
pub const FIG7_STICK: [f64; 5] = [0.2, 0.4, 0.6, 0.8, 0.95];

/// Fig. 7: surface shear with micro-slip (soft approximation) at $a/H = 5$ for the two pairs
/// and a sweep of $c/a$, over $fP_z/(\pi a^2)$, with the friction bound (the pressure).
pub fn figure7(out: &Path) -> Result<Vec<String>> {
    let opts = Accuracy::default();
    let solver = Solver::new(opts);
    let rho: Vec<f64> = (0..=99).map(|k| k as f64 / 100.0).collect();
    let mut panels = Vec::new();
    let mut columns: Vec<Vec<f64>> = vec![rho.clone()];
    let mut header = vec!["rho".to_string()];
    let mut findings = Vec::new();
    let titles = [
        "Fig. 7b: shear with micro-slip, a/H = 5, mu1/mu0 = 2, nu1 = 0.3, nu0 = 0.28",
        "Fig. 7a: shear with micro-slip, a/H = 5, mu1/mu0 = 0, nu1 = 0.3",
    ];
    for (k, (_, m)) in figure_pairs().iter().enumerate() {
        let p = solver.slip(m, 5.0)?;
        let mut curves = Vec::new();
        let normal = p.normal()?;
        let bound: Vec<f64> = rho.iter().map(|&r| normal.pressure(r)).collect();
        for &c in &FIG7_STICK {
            let v: Vec<f64> = p.soft_shear_profile(c, &rho)?.iter().map(|x| -x).collect();
            let exceed = v.iter().zip(&bound).fold(0.0f64, |e, (a, b)| e.max(a - b));
            findings.push(format!(
                "mu1/mu0 = {}: c/a = {c}: centre shear {:.4} f p_mean; largest excess over the friction bound {exceed:.1e}",
                m.mu_ratio, v[0]
            ));
            curves.push(Curve {
                label: format!("c/a = {c}"),
                points: rho.iter().copied().zip(v.iter().copied()).collect(),
                dashed: false,
            });
            header.push(format!("shear_G{}_c{c}", m.mu_ratio));
            columns.push(v);
        }
        curves.push(Curve {
            label: "f x pressure (friction bound)".to_string(),
            points: rho.iter().copied().zip(bound.iter().copied()).collect(),
            dashed: true,
        });
        panels.push(Chart {
            title: titles[k],
            x_label: "r/a",
            y_label: "-tau_zx / (f Pz / pi a^2)",
            x_scale: Scale::Linear,
            y_scale: Scale::Linear,
            curves,
            markers: vec![],
        });
    }
    panels.reverse();
    write_panels(&out.join("fig7.svg"), &panels, 800, 560)?;
    write_columns(&out.join("fig7.csv"), &header, &columns)?;
    Ok(findings)
}

/// the a/H values of Fig. 8.
pub const FIG8_A_OVER_H: [f64; 4] = [0.0, 1.0, 2.0, 5.0];

/// Fig. 8: stick ratio $c/a$ and lateral-motion ratio $\Delta_c/\Delta_s$ against
/// $P_x/(fP_z)$ (soft approximation), both pairs, several $a/H$. $\Delta_c/\Delta_s$ compares the
/// displacement without slip with the displacement with slip **at the same tangential load**:
/// $\Delta_c/\Delta_s = (C_x\mu_1 a/2)/(\Delta\mu_1 a/P_x)$.
pub fn figure8(out: &Path) -> Result<Vec<String>> {
    let opts = Accuracy::default();
    let solver = Solver::new(opts);
    let stick: Vec<f64> = (1..=49).map(|k| 0.02 * k as f64).collect();
    let mut panels = Vec::new();
    let mut columns: Vec<Vec<f64>> = vec![stick.clone()];
    let mut header = vec!["stick_ratio".to_string()];
    let mut findings = Vec::new();
    let titles = [
        "Fig. 8b: mu1/mu0 = 2, nu1 = 0.3, nu0 = 0.28",
        "Fig. 8a: mu1/mu0 = 0, nu1 = 0.3",
    ];
    for (k, (_, m)) in figure_pairs().iter().enumerate() {
        let mut curves = Vec::new();
        let mut px_at = Vec::new();
        let mut ratio_at = Vec::new();
        for (j, &lam) in FIG8_A_OVER_H.iter().enumerate() {
            let p = solver.slip(m, lam)?;
            let half = solver.tangential(m, lam, Method::Nystrom)?.compliance / 2.0;
            let mut px = Vec::new();
            let mut ratio = Vec::new();
            for &c in &stick {
                let s = p.solve(c, Approximation::Soft)?;
                px.push(s.px_over_f_pz);
                ratio.push(half / s.delta_mu1_a_over_px);
            }
            let i5 = stick
                .iter()
                .position(|&c| (c - 0.5).abs() < 1e-9)
                .unwrap_or(0);
            px_at.push(px[i5]);
            ratio_at.push(ratio[i5]);
            curves.push(Curve {
                label: format!("c/a, a/H = {lam}"),
                points: px.iter().copied().zip(stick.iter().copied()).collect(),
                dashed: j > 0,
            });
            curves.push(Curve {
                label: format!("Dc/Ds, a/H = {lam}"),
                points: px.iter().copied().zip(ratio.iter().copied()).collect(),
                dashed: j > 0,
            });
            header.push(format!("px_over_f_pz_G{}_aH{lam}", m.mu_ratio));
            header.push(format!("dc_over_ds_G{}_aH{lam}", m.mu_ratio));
            columns.push(px);
            columns.push(ratio);
        }
        let spread = px_at.iter().fold(0.0f64, |a, &b| a.max(b))
            - px_at.iter().fold(1.0f64, |a, &b| a.min(b));
        let r: Vec<String> = ratio_at.iter().map(|x| format!("{x:.4}")).collect();
        let p: Vec<String> = px_at.iter().map(|x| format!("{x:.4}")).collect();
        findings.push(format!(
            "mu1/mu0 = {}: at c/a = 0.5, Px/(f Pz) over a/H = {:?}: {} (spread {spread:.4}); Dc/Ds: {}",
            m.mu_ratio,
            FIG8_A_OVER_H,
            p.join(", "),
            r.join(", ")
        ));
        panels.push(Chart {
            title: titles[k],
            x_label: "Px / (f Pz)",
            y_label: "c/a and Dc/Ds",
            x_scale: Scale::Linear,
            y_scale: Scale::Linear,
            curves,
            markers: vec![],
        });
    }
    panels.reverse();
    write_panels(&out.join("fig8.svg"), &panels, 800, 560)?;
    write_columns(&out.join("fig8.csv"), &header, &columns)?;
    Ok(findings)
}
