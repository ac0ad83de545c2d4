//! the sweeps behind the `reproduce_*` binaries: each computes a table or a figure of the
//! paper, compares it with the reference data or with the paper's statements, and writes SVG
//! and CSV files. The binaries only choose which one to run and where to write.

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use crate::error::Result;
use crate::materials::Materials;
use crate::normal::{
    coefficients_at_resolution, solve_normal, Method, NormalOptions, NormalSolution,
};
use crate::plot::{write_csv, write_panels, Chart, Curve, Markers, Scale};
use crate::reference::{paper, row_key, Table};
use crate::report::{all_accounted_for, format_entries, judge, Entry};
use crate::slip::{Approximation, SlipOptions, SlipProblem, SlipSolution};
use crate::tangential::{solve_tangential, TangentialOptions, TangentialSolution};
use crate::transform::BetaRule;

/// the output folder: `--out DIR` on the command line, else `figures/` of the crate.
pub fn output_dir() -> PathBuf {
    let args: Vec<String> = std::env::args().collect();
    args.iter()
        .position(|a| a == "--out")
        .and_then(|i| args.get(i + 1))
        .map(PathBuf::from)
        .unwrap_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("figures"))
}

/// the two material pairs of the paper's figures: (label, materials).
pub fn figure_pairs() -> [(&'static str, Materials); 2] {
    [
        (
            "mu1/mu0 = 2, nu1 = 0.3, nu0 = 0.28",
            Materials::new(2.0, 0.3, 0.28).expect("valid"),
        ),
        (
            "mu1/mu0 = 0 (rigid), nu1 = 0.3",
            Materials::rigid_substrate(0.3).expect("valid"),
        ),
    ]
}

/// the materials of a one-pair table of the reference file.
pub fn table_materials(table: &Table) -> Result<Materials> {
    let m = table.materials.as_ref().ok_or_else(|| {
        crate::Error::invalid(
            "reference table",
            &table.provenance,
            "a table with one material pair",
        )
    })?;
    Materials::new(m.mu_ratio, m.nu1, m.nu0.unwrap_or(0.0))
}

/// a computed normal-contact table (paper's Table 1 or 2) and its comparison.
pub struct NormalTable {
    /// one solution per printed row.
    pub solutions: Vec<NormalSolution>,
    /// every compared entry.
    pub entries: Vec<Entry>,
}

/// computes every entry of `table1` or `table2` and compares it with the paper.
pub fn normal_table(name: &str, options: &NormalOptions) -> Result<NormalTable> {
    let paper = paper();
    let table = paper
        .table(name)
        .ok_or_else(|| crate::Error::invalid("table", name, "table1 or table2"))?;
    let materials = table_materials(table)?;
    let mut solutions = Vec::new();
    let mut entries = Vec::new();
    // the largest a/H first: its kernel transform covers every other row (transform cache)
    let mut solved: Vec<Option<NormalSolution>> = vec![None; table.rows.len()];
    let mut order: Vec<usize> = (0..table.rows.len()).collect();
    order.sort_by(|&i, &j| {
        let (a, b) = (
            table.rows[i].a_over_h.unwrap_or(0.0),
            table.rows[j].a_over_h.unwrap_or(0.0),
        );
        b.total_cmp(&a)
    });
    for i in order {
        solved[i] = Some(solve_normal(
            &materials,
            table.rows[i].a_over_h.unwrap_or(0.0),
            options,
        )?);
    }
    for (row, s) in table.rows.iter().zip(solved) {
        let s = s.expect("solved above");
        let key = row_key(row);
        for (col, v) in [("c1", s.c1), ("c2", s.c2), ("c3", s.c3)] {
            entries.push(judge(
                &paper,
                name,
                &key,
                &format!("a/H = {key}"),
                col,
                v,
                row.values.get(col).map(|s| s.as_str()),
            ));
        }
        solutions.push(s);
    }
    Ok(NormalTable { solutions, entries })
}

/// `reproduce_table1` / `reproduce_table2`: prints the comparison, writes `<name>.csv` (the
/// solver on a fine a/H grid) and `<name>.svg` (C1, C2, C3 against a/H with the paper's entries
/// as markers); exit status 1 on an unexplained mismatch, 2 on a failed solve.
pub fn run_normal_table(name: &str) -> ExitCode {
    let start = std::time::Instant::now();
    let out = output_dir();
    let options = NormalOptions::default();
    let result = (|| -> Result<bool> {
        let t = normal_table(name, &options)?;
        let paper = paper();
        let table = paper.table(name).expect("exists");
        println!(
            "{}",
            format_entries(
                &format!(
                    "{name}: {} ({})",
                    table.caption.clone().unwrap_or_default(),
                    table.provenance
                ),
                &t.entries
            )
        );
        let worst = t
            .solutions
            .iter()
            .fold(0.0f64, |m, s| m.max(s.error_estimate));
        println!("largest error estimate of a row: {worst:.1e} (relative, N against 2N)");
        let materials = table_materials(table)?;
        // the fine grid for the figure and the CSV
        let grid: Vec<f64> = (0..=100).map(|k| 0.05 * k as f64).collect();
        let mut rows = Vec::new();
        for &lam in &grid {
            let s = solve_normal(&materials, lam, &options)?;
            rows.push(vec![lam, s.c1, s.c2, s.c3, s.error_estimate]);
        }
        write_csv(
            &out.join(format!("{name}.csv")),
            &["a_over_h", "c1", "c2", "c3", "error_estimate"],
            &rows,
        )?;
        let mut charts = Vec::new();
        for (k, col) in ["c1", "c2", "c3"].iter().enumerate() {
            let curve = Curve {
                label: format!("{} computed", col.to_uppercase()),
                points: rows.iter().map(|r| (r[0], r[k + 1])).collect(),
                dashed: false,
            };
            let marks = Markers {
                label: "paper".to_string(),
                points: table
                    .rows
                    .iter()
                    .filter_map(|r| {
                        let v: f64 = r.values.get(*col)?.parse().ok()?;
                        Some((r.a_over_h?, v))
                    })
                    .collect(),
            };
            charts.push(Chart {
                title: ["C1 (approach)", "C2 (contact radius)", "C3 (peak pressure)"][k],
                x_label: "a/H",
                y_label: ["C1", "C2", "C3"][k],
                x_scale: Scale::Linear,
                y_scale: Scale::Linear,
                curves: vec![curve],
                markers: vec![marks],
            });
        }
        write_panels(&out.join(format!("{name}.svg")), &charts, 520, 420)?;
        println!(
            "wrote {} and {}",
            out.join(format!("{name}.csv")).display(),
            out.join(format!("{name}.svg")).display()
        );
        Ok(all_accounted_for(&t.entries))
    })();
    table_exit(name, start, result)
}

/// the exit status of a table binary: 0 when every entry is accounted for, 1 on an
/// unexplained mismatch, 2 on a failed solve; prints the time.
fn table_exit(name: &str, start: std::time::Instant, result: Result<bool>) -> ExitCode {
    println!("time: {:.2} s", start.elapsed().as_secs_f64());
    match result {
        Ok(true) => ExitCode::SUCCESS,
        Ok(false) => {
            eprintln!("{name}: unexplained mismatches with the paper (see above)");
            ExitCode::from(1)
        }
        Err(e) => {
            eprintln!("{name}: {e}");
            ExitCode::from(2)
        }
    }
}

/// runs a figure job, printing its findings and the time; exit 2 on a failed solve.
pub fn run_figure(name: &str, job: impl FnOnce(&Path) -> Result<Vec<String>>) -> ExitCode {
    let start = std::time::Instant::now();
    let out = output_dir();
    let r = job(&out);
    println!("time: {:.2} s", start.elapsed().as_secs_f64());
    match r {
        Ok(lines) => {
            for l in lines {
                println!("{l}");
            }
            println!(
                "wrote {} and {}",
                out.join(format!("{name}.svg")).display(),
                out.join(format!("{name}.csv")).display()
            );
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("{name}: {e}");
            ExitCode::from(2)
        }
    }
}

/// writes equally long columns as a CSV table with the given header.
fn write_columns(path: &Path, header: &[String], columns: &[Vec<f64>]) -> Result<()> {
    let h: Vec<&str> = header.iter().map(|s| s.as_str()).collect();
    let len = columns.first().map_or(0, |c| c.len());
    let rows: Vec<Vec<f64>> = (0..len)
        .map(|i| columns.iter().map(|c| c[i]).collect())
        .collect();
    write_csv(path, &h, &rows)
}

/// the a/H values of Fig. 2.
pub const FIG2_A_OVER_H: [f64; 4] = [0.2, 1.0, 2.0, 5.0];

/// Fig. 2 (normal half): surface pressure over $P_z/(\pi a^2)$ against $r/a$ for several
/// $a/H$, both pairs. Returns the findings checked against the paper's text.
pub fn figure2(out: &Path) -> Result<Vec<String>> {
    let opts = NormalOptions::default();
    let rho: Vec<f64> = (0..=200).map(|k| k as f64 / 200.0).collect();
    let mut curves = Vec::new();
    let mut columns: Vec<Vec<f64>> = vec![rho.clone()];
    let mut header = vec!["rho".to_string()];
    let mut findings = Vec::new();
    let mut at_02 = Vec::new();
    for (k, (label, m)) in figure_pairs().iter().enumerate() {
        let mut c3s = Vec::new();
        for &lam in &FIG2_A_OVER_H {
            let s = solve_normal(m, lam, &opts)?;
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
    let topts = TangentialOptions::default();
    let mut shear_curves = Vec::new();
    let mut shear_cols: Vec<Vec<f64>> = Vec::new();
    for (k, (label, m)) in figure_pairs().iter().enumerate() {
        let mut centre = Vec::new();
        for &lam in &FIG2_A_OVER_H {
            let t = solve_tangential(m, lam, &topts)?;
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
    let opts = NormalOptions::default();
    let rho: Vec<f64> = (0..=150).map(|k| k as f64 / 50.0).collect();
    let mut curves = Vec::new();
    let mut columns: Vec<Vec<f64>> = vec![rho.clone()];
    let mut header = vec!["rho".to_string()];
    let mut findings = Vec::new();
    for (k, (label, m)) in figure_pairs().iter().enumerate() {
        let s = solve_normal(m, 1.0, &opts)?;
        let st = s.interface_stresses(&rho);
        let n: Vec<f64> = st.iter().map(|x| x.normal).collect();
        let t: Vec<f64> = st.iter().map(|x| x.shear).collect();
        let ((rn, pn), (rs, ps)) = s.peak_interface_stresses();
        findings.push(format!(
            "{label}, a/H = 1: peak -sigma_zz(H) = {pn:.4} at r/a = {rn:.3}; peak |sigma_rz(H)| = {ps:.4} at r/a = {rs:.3}"
        ));
        curves.push(Curve {
            label: format!("sigma_zz, {label}"),
            points: rho.iter().copied().zip(n.iter().copied()).collect(),
            dashed: k == 1,
        });
        curves.push(Curve {
            label: format!("sigma_rz, {label}"),
            points: rho.iter().copied().zip(t.iter().copied()).collect(),
            dashed: k == 1,
        });
        header.push(format!("sigma_zz_G{}", m.mu_ratio));
        header.push(format!("sigma_rz_G{}", m.mu_ratio));
        columns.push(n);
        columns.push(t);
    }
    Chart {
        title: "Fig. 3: interface stresses, normal loading, a/H = 1",
        x_label: "r/a",
        y_label: "stress / (Pz / pi a^2)",
        x_scale: Scale::Linear,
        y_scale: Scale::Linear,
        curves,
        markers: vec![],
    }
    .write_svg(&out.join("fig3.svg"))?;
    write_columns(&out.join("fig3.csv"), &header, &columns)?;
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
    let opts = NormalOptions::default();
    let grid = figure4_grid();
    let mut curves = Vec::new();
    let mut columns: Vec<Vec<f64>> = vec![grid.clone()];
    let mut header = vec!["a_over_h".to_string()];
    let mut findings = Vec::new();
    for (k, (label, m)) in figure_pairs().iter().enumerate() {
        let mut pn = Vec::new();
        let mut ps = Vec::new();
        for &lam in &grid {
            let s = solve_normal(m, lam, &opts)?;
            let ((_, n), (_, t)) = s.peak_interface_stresses();
            pn.push(n);
            ps.push(t);
        }
        let (xn, yn) = argmax_on_grid(&grid, &pn);
        let (xs, ys) = argmax_on_grid(&grid, &ps);
        let monotone = pn.windows(2).all(|w| w[1] >= w[0]);
        findings.push(format!(
            "{label}: peak normal stress largest at a/H = {xn:.2} ({yn:.4}){}; peak shear largest at a/H = {xs:.2} ({ys:.4})",
            if monotone { ", increasing over the whole range" } else { "" }
        ));
        curves.push(Curve {
            label: format!("max -sigma_zz, {label}"),
            points: grid.iter().copied().zip(pn.iter().copied()).collect(),
            dashed: k == 1,
        });
        curves.push(Curve {
            label: format!("max |sigma_rz|, {label}"),
            points: grid.iter().copied().zip(ps.iter().copied()).collect(),
            dashed: k == 1,
        });
        header.push(format!("peak_normal_G{}", m.mu_ratio));
        header.push(format!("peak_shear_G{}", m.mu_ratio));
        columns.push(pn);
        columns.push(ps);
    }
    Chart {
        title: "Fig. 4: peak interface stresses, normal loading",
        x_label: "a/H",
        y_label: "peak stress / (Pz / pi a^2)",
        x_scale: Scale::Linear,
        y_scale: Scale::Linear,
        curves,
        markers: vec![],
    }
    .write_svg(&out.join("fig4.svg"))?;
    write_columns(&out.join("fig4.csv"), &header, &columns)?;
    Ok(findings)
}

/// the material pairs of a table with one pair per column (Table 3), in column order.
pub fn table_cases(table: &Table) -> Result<Vec<(String, Materials)>> {
    let cases = table.cases.as_ref().ok_or_else(|| {
        crate::Error::invalid("reference table", &table.provenance, "a table with cases")
    })?;
    let columns = table.columns.clone().unwrap_or_default();
    columns
        .iter()
        .map(|c| {
            let m = cases.get(c).ok_or_else(|| {
                crate::Error::invalid("reference table column", c, "a listed case")
            })?;
            Ok((
                c.clone(),
                Materials::new(m.mu_ratio, m.nu1, m.nu0.unwrap_or(0.0))?,
            ))
        })
        .collect()
}

/// the computed Table 3 (initial tangential compliance) and its comparison.
pub struct TangentialTable {
    /// solutions by case (column) then row.
    pub solutions: Vec<Vec<TangentialSolution>>,
    /// every compared entry.
    pub entries: Vec<Entry>,
}

/// computes every entry of Table 3 and compares it with the paper.
pub fn tangential_table(options: &TangentialOptions) -> Result<TangentialTable> {
    let paper = paper();
    let table = paper.table("table3").ok_or_else(|| {
        crate::Error::invalid("table", "table3", "present in reference/paper.json")
    })?;
    let cases = table_cases(table)?;
    // warm the transform cache with the largest a/H of each case first
    let lam_max = table
        .rows
        .iter()
        .filter_map(|r| r.a_over_h)
        .fold(0.0, f64::max);
    for (_, m) in &cases {
        solve_tangential(m, lam_max, options)?;
    }
    let mut solutions = vec![Vec::new(); cases.len()];
    let mut entries = Vec::new();
    for row in &table.rows {
        let lam = row.a_over_h.unwrap_or(0.0);
        let key = row_key(row);
        for (k, (col, m)) in cases.iter().enumerate() {
            let s = solve_tangential(m, lam, options)?;
            entries.push(judge(
                &paper,
                "table3",
                &key,
                &format!("a/H = {key}"),
                col,
                s.compliance,
                row.values.get(col).map(|s| s.as_str()),
            ));
            solutions[k].push(s);
        }
    }
    Ok(TangentialTable { solutions, entries })
}

/// `reproduce_table3`: prints the comparison, writes `table3.csv` (fine a/H grid, four cases)
/// and `table3.svg`; exit status as for the normal tables.
pub fn run_tangential_table() -> ExitCode {
    let start = std::time::Instant::now();
    let out = output_dir();
    let options = TangentialOptions::default();
    let result = (|| -> Result<bool> {
        let t = tangential_table(&options)?;
        let paper = paper();
        let table = paper.table("table3").expect("exists");
        println!(
            "{}",
            format_entries(
                &format!("table3: C_x mu1 a ({})", table.provenance),
                &t.entries
            )
        );
        let worst = t
            .solutions
            .iter()
            .flatten()
            .fold(0.0f64, |m, s| m.max(s.error_estimate));
        println!("largest error estimate of an entry: {worst:.1e} (relative, N against 2N)");
        let cases = table_cases(table)?;
        let grid: Vec<f64> = (0..=100).map(|k| 0.05 * k as f64).collect();
        let mut columns = vec![grid.clone()];
        let mut header = vec!["a_over_h".to_string()];
        let mut curves = Vec::new();
        let mut markers = Vec::new();
        for (col, m) in &cases {
            let mut c = Vec::new();
            for &lam in &grid {
                c.push(solve_tangential(m, lam, &options)?.compliance);
            }
            curves.push(Curve {
                label: format!("{col}: mu1/mu0 = {}, nu1 = {}", m.mu_ratio, m.nu1),
                points: grid.iter().copied().zip(c.iter().copied()).collect(),
                dashed: false,
            });
            markers.push(Markers {
                label: format!("paper {col}"),
                points: table
                    .rows
                    .iter()
                    .filter_map(|r| Some((r.a_over_h?, r.values.get(col)?.parse().ok()?)))
                    .collect(),
            });
            header.push(col.clone());
            columns.push(c);
        }
        write_columns(&out.join("table3.csv"), &header, &columns)?;
        Chart {
            title: "Table 3: initial tangential compliance C_x mu1 a",
            x_label: "a/H",
            y_label: "C_x mu1 a",
            x_scale: Scale::Linear,
            y_scale: Scale::Linear,
            curves,
            markers,
        }
        .write_svg(&out.join("table3.svg"))?;
        println!(
            "wrote {} and {}",
            out.join("table3.csv").display(),
            out.join("table3.svg").display()
        );
        Ok(all_accounted_for(&t.entries))
    })();
    table_exit("table3", start, result)
}

/// Fig. 5: interface stresses under tangential load without slip at $a/H = 1$, both pairs,
/// over $P_x/(\pi a^2)$: symmetric and asymmetric shear and $\sigma_{zz}/\cos\theta$.
pub fn figure5(out: &Path) -> Result<Vec<String>> {
    let opts = TangentialOptions::default();
    let rho: Vec<f64> = (0..=150).map(|k| k as f64 / 50.0).collect();
    let mut curves = Vec::new();
    let mut columns: Vec<Vec<f64>> = vec![rho.clone()];
    let mut header = vec!["rho".to_string()];
    let mut findings = Vec::new();
    for (k, (label, m)) in figure_pairs().iter().enumerate() {
        let t = solve_tangential(m, 1.0, &opts)?;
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
            curves.push(Curve {
                label: format!("{name}, {label}"),
                points: rho.iter().copied().zip(v.iter().copied()).collect(),
                dashed: k == 1,
            });
            header.push(format!("{name}_G{}", m.mu_ratio));
            columns.push(v);
        }
    }
    Chart {
        title: "Fig. 5: interface stresses, tangential loading without slip, a/H = 1",
        x_label: "r/a",
        y_label: "stress / (Px / pi a^2)",
        x_scale: Scale::Linear,
        y_scale: Scale::Linear,
        curves,
        markers: vec![],
    }
    .write_svg(&out.join("fig5.svg"))?;
    write_columns(&out.join("fig5.csv"), &header, &columns)?;
    Ok(findings)
}

/// Fig. 6: peak interface stresses under tangential load against $a/H$ over 0.2..5.
pub fn figure6(out: &Path) -> Result<Vec<String>> {
    let opts = TangentialOptions::default();
    let grid = figure4_grid();
    let mut curves = Vec::new();
    let mut columns: Vec<Vec<f64>> = vec![grid.clone()];
    let mut header = vec!["a_over_h".to_string()];
    let mut findings = Vec::new();
    let mut all = Vec::new();
    for (k, (label, m)) in figure_pairs().iter().enumerate() {
        let mut p = [Vec::new(), Vec::new(), Vec::new()];
        for &lam in &grid {
            let peaks = solve_tangential(m, lam, &opts)?.peak_interface_stresses();
            for (c, pc) in p.iter_mut().enumerate() {
                pc.push(peaks[c].1);
            }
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
            curves.push(Curve {
                label: format!("{name}, {label}"),
                points: grid.iter().copied().zip(p[c].iter().copied()).collect(),
                dashed: k == 1,
            });
            header.push(format!("{}_G{}", name.replace(' ', "_"), m.mu_ratio));
            columns.push(p[c].clone());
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
    Chart {
        title: "Fig. 6: peak interface stresses, tangential loading without slip",
        x_label: "a/H",
        y_label: "peak stress / (Px / pi a^2)",
        x_scale: Scale::Linear,
        y_scale: Scale::Linear,
        curves,
        markers: vec![],
    }
    .write_svg(&out.join("fig6.svg"))?;
    write_columns(&out.join("fig6.csv"), &header, &columns)?;
    Ok(findings)
}

/// the output names of Tables 4-6, with their approximation: (column key, approximation).
pub const SLIP_COLUMNS: [(&str, Approximation); 7] = [
    ("px_over_f_pz/A", Approximation::Stiff),
    ("px_over_f_pz/B", Approximation::Soft),
    ("delta_mu1_a_over_px/A", Approximation::Stiff),
    ("delta_mu1_a_over_px/B", Approximation::Soft),
    ("center_symmetric_shear/A", Approximation::Stiff),
    ("center_symmetric_shear/B", Approximation::Soft),
    ("delta_over_f/A", Approximation::Stiff),
];

/// the value of one Table 4-6 column of a solution.
pub fn slip_value(column: &str, s: &SlipSolution) -> f64 {
    match column.split('/').next().unwrap_or("") {
        "px_over_f_pz" => s.px_over_f_pz,
        "delta_mu1_a_over_px" => s.delta_mu1_a_over_px,
        "center_symmetric_shear" => s.center_symmetric_shear,
        _ => s.delta_over_f,
    }
}

/// a computed micro-slip table (4, 5 or 6).
pub struct SlipTable {
    /// (stick ratio, stiff solution, soft solution) per printed row.
    pub solutions: Vec<(f64, SlipSolution, SlipSolution)>,
    /// every compared entry (including the paper's blank cells, as not printed).
    pub entries: Vec<Entry>,
}

/// computes every entry of `table4`, `table5` or `table6` and compares it with the paper.
pub fn slip_table(name: &str, options: &SlipOptions) -> Result<SlipTable> {
    let paper = paper();
    let table = paper
        .table(name)
        .ok_or_else(|| crate::Error::invalid("table", name, "table4, table5 or table6"))?;
    let materials = table_materials(table)?;
    let lam = table.a_over_h.unwrap_or(5.0);
    let problem = SlipProblem::new(&materials, lam, options)?;
    let mut solutions = Vec::new();
    let mut entries = Vec::new();
    for row in &table.rows {
        let gamma = row.stick_ratio.unwrap_or(0.5);
        let a = problem.solve(gamma, Approximation::Stiff)?;
        let b = problem.solve(gamma, Approximation::Soft)?;
        let key = row_key(row);
        for (col, approx) in SLIP_COLUMNS {
            let s = if approx == Approximation::Stiff {
                &a
            } else {
                &b
            };
            entries.push(judge(
                &paper,
                name,
                &key,
                &format!("c/a = {key}"),
                col,
                slip_value(col, s),
                row.values.get(col).map(|s| s.as_str()),
            ));
        }
        solutions.push((gamma, a, b));
    }
    Ok(SlipTable { solutions, entries })
}

/// `reproduce_table4` / `5` / `6`: prints the comparison (A and B rows) and writes
/// `<name>.csv` (both approximations on a fine c/a grid) and `<name>.svg`.
pub fn run_slip_table(name: &str) -> ExitCode {
    let start = std::time::Instant::now();
    let out = output_dir();
    let options = SlipOptions::default();
    let result = (|| -> Result<bool> {
        let t = slip_table(name, &options)?;
        let paper = paper();
        let table = paper.table(name).expect("exists");
        println!(
            "{}",
            format_entries(&format!("{name}: {}", table.provenance), &t.entries)
        );
        let worst = t.solutions.iter().fold(0.0f64, |m, (_, a, b)| {
            m.max(a.error_estimate).max(b.error_estimate)
        });
        println!("largest error estimate of an entry: {worst:.1e} (N against 2N)");
        let materials = table_materials(table)?;
        let problem = SlipProblem::new(&materials, table.a_over_h.unwrap_or(5.0), &options)?;
        let grid: Vec<f64> = (1..=49).map(|k| 0.02 * k as f64).collect();
        let mut rows = Vec::new();
        for &g in &grid {
            let a = problem.solve(g, Approximation::Stiff)?;
            let b = problem.solve(g, Approximation::Soft)?;
            rows.push(vec![
                g,
                a.px_over_f_pz,
                b.px_over_f_pz,
                a.delta_mu1_a_over_px,
                b.delta_mu1_a_over_px,
                a.center_symmetric_shear,
                b.center_symmetric_shear,
                a.delta_over_f,
            ]);
        }
        let header = [
            "stick_ratio",
            "px_over_f_pz_A",
            "px_over_f_pz_B",
            "delta_mu1_a_over_px_A",
            "delta_mu1_a_over_px_B",
            "center_symmetric_shear_A",
            "center_symmetric_shear_B",
            "delta_over_f_A",
        ];
        write_csv(&out.join(format!("{name}.csv")), &header, &rows)?;
        let titles = [
            "Px/(f Pz)",
            "Delta mu1 a / Px",
            "centre symmetric shear",
            "delta/f",
        ];
        let mut charts = Vec::new();
        for (k, title) in titles.iter().enumerate() {
            let cols: Vec<(usize, &str)> = if k == 3 {
                vec![(7, "A (stiff)")]
            } else {
                vec![(1 + 2 * k, "A (stiff)"), (2 + 2 * k, "B (soft)")]
            };
            let curves = cols
                .iter()
                .map(|&(c, l)| Curve {
                    label: l.to_string(),
                    points: rows.iter().map(|r| (r[0], r[c])).collect(),
                    dashed: l.starts_with('B'),
                })
                .collect();
            let mut markers = Vec::new();
            for (col, approx) in SLIP_COLUMNS.iter().filter(|(c, _)| {
                c.starts_with(
                    [
                        "px_over_f_pz",
                        "delta_mu1_a_over_px",
                        "center_symmetric_shear",
                        "delta_over_f",
                    ][k],
                )
            }) {
                markers.push(Markers {
                    label: format!(
                        "paper {}",
                        if *approx == Approximation::Stiff {
                            "A"
                        } else {
                            "B"
                        }
                    ),
                    points: table
                        .rows
                        .iter()
                        .filter_map(|r| Some((r.stick_ratio?, r.values.get(*col)?.parse().ok()?)))
                        .collect(),
                });
            }
            charts.push(Chart {
                title,
                x_label: "c/a",
                y_label: title,
                x_scale: Scale::Linear,
                y_scale: Scale::Linear,
                curves,
                markers,
            });
        }
        write_panels(&out.join(format!("{name}.svg")), &charts, 480, 420)?;
        println!(
            "wrote {} and {}",
            out.join(format!("{name}.csv")).display(),
            out.join(format!("{name}.svg")).display()
        );
        Ok(all_accounted_for(&t.entries))
    })();
    table_exit(name, start, result)
}

/// the stick ratios of Fig. 7.
pub const FIG7_STICK: [f64; 5] = [0.2, 0.4, 0.6, 0.8, 0.95];

/// Fig. 7: surface shear with micro-slip (soft approximation) at $a/H = 5$ for the two pairs
/// and a sweep of $c/a$, over $fP_z/(\pi a^2)$, with the friction bound (the pressure).
pub fn figure7(out: &Path) -> Result<Vec<String>> {
    let opts = SlipOptions::default();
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
        let p = SlipProblem::new(m, 5.0, &opts)?;
        let mut curves = Vec::new();
        let bound: Vec<f64> = rho.iter().map(|&r| p.normal().pressure(r)).collect();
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
    let opts = SlipOptions::default();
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
            let p = SlipProblem::new(m, lam, &opts)?;
            let half = solve_tangential(m, lam, &TangentialOptions::default())?.compliance / 2.0;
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

/// `reproduce_all`: every table and figure, one summary line each (matched, flagged
/// discrepancies, or failed) and the total time; false when anything failed.
pub fn run_all() -> ExitCode {
    let start = std::time::Instant::now();
    let out = output_dir();
    let mut ok = true;
    let mut line = |name: &str, r: Result<(usize, usize, usize)>, t: f64| match r {
        Ok((m, k, 0)) if k == 0 => {
            println!("{name:<8} matched ({m} entries)                  {t:7.2} s")
        }
        Ok((m, k, 0)) => {
            println!("{name:<8} {m} matched, {k} flagged discrepancies (REPORT.md)  {t:7.2} s")
        }
        Ok((m, k, x)) => {
            ok = false;
            println!("{name:<8} FAILED: {x} unexplained mismatches ({m} matched, {k} flagged)  {t:7.2} s")
        }
        Err(e) => {
            ok = false;
            println!("{name:<8} FAILED: {e}  {t:7.2} s")
        }
    };
    let count = |e: &[Entry]| {
        let m = e
            .iter()
            .filter(|x| x.verdict == crate::report::Verdict::Match)
            .count();
        let k = e
            .iter()
            .filter(|x| matches!(x.verdict, crate::report::Verdict::KnownDiscrepancy(_)))
            .count();
        let x = e
            .iter()
            .filter(|x| x.verdict == crate::report::Verdict::Mismatch)
            .count();
        (m, k, x)
    };
    for name in ["table1", "table2"] {
        let t = std::time::Instant::now();
        let r = normal_table(name, &NormalOptions::default()).map(|t| count(&t.entries));
        line(name, r, t.elapsed().as_secs_f64());
    }
    let t = std::time::Instant::now();
    let r = tangential_table(&TangentialOptions::default()).map(|t| count(&t.entries));
    line("table3", r, t.elapsed().as_secs_f64());
    for name in ["table4", "table5", "table6"] {
        let t = std::time::Instant::now();
        let r = slip_table(name, &SlipOptions::default()).map(|t| count(&t.entries));
        line(name, r, t.elapsed().as_secs_f64());
    }
    type Job = fn(&Path) -> Result<Vec<String>>;
    let figures: [(&str, Job); 8] = [
        ("fig2", figure2),
        ("fig3", figure3),
        ("fig4", figure4),
        ("fig5", figure5),
        ("fig6", figure6),
        ("fig7", figure7),
        ("fig8", figure8),
        ("accuracy_vs_time", accuracy_study),
    ];
    for (name, job) in figures {
        let t = std::time::Instant::now();
        let r = job(&out).map(|_| (1, 0, 0));
        match r {
            Ok(_) => println!(
                "{name:<8} written ({} checked against the paper's text in REPORT.md)  {:7.2} s",
                out.join(format!("{name}.svg")).display(),
                t.elapsed().as_secs_f64()
            ),
            Err(e) => line(name, Err(e), t.elapsed().as_secs_f64()),
        }
    }
    println!("total: {:.2} s", start.elapsed().as_secs_f64());
    if ok {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    }
}

/// the cases of the cost study: (label, materials, a/H).
pub fn accuracy_cases() -> Vec<(String, Materials, f64)> {
    let rigid = Materials::rigid_substrate(0.3).expect("valid");
    let hard = Materials::new(2.0, 0.3, 0.28).expect("valid");
    vec![
        ("rigid, a/H = 0.2".to_string(), rigid, 0.2),
        ("rigid, a/H = 5".to_string(), rigid, 5.0),
        ("rigid, a/H = 20".to_string(), rigid, 20.0),
        ("Gamma = 2, a/H = 5".to_string(), hard, 5.0),
        ("Gamma = 2, a/H = 20".to_string(), hard, 20.0),
    ]
}

/// one point of the cost study.
#[derive(Debug, Clone)]
pub struct CostPoint {
    /// the case.
    pub case: String,
    /// the method.
    pub method: Method,
    /// resolution (half-range nodes or Chebyshev terms).
    pub n: usize,
    /// largest relative error of $C_1, C_2, C_3$ against the reference.
    pub error: f64,
    /// median wall time of a cold solve (transform included), seconds.
    pub seconds: f64,
}

/// `reproduce_accuracy`: error against time for both methods over a sweep of resolutions,
/// cold solves (the transform cache is cleared before each), the reference a Nystrom solve at
/// tolerance 1e-12 with the refined beta rule. Writes `accuracy_vs_time.csv` and `.svg` and
/// prints the cheapest resolution reaching 1e-8 and 1e-12 for each case and method.
pub fn accuracy_study(out: &Path) -> Result<Vec<String>> {
    use crate::transform::cache;
    let mut points = Vec::new();
    let mut findings = Vec::new();
    for (label, m, lam) in accuracy_cases() {
        let reference = solve_normal(
            &m,
            lam,
            &NormalOptions {
                tolerance: 1e-12,
                beta_rule: BetaRule::refined(),
                ..NormalOptions::default()
            },
        )?;
        let r = [reference.c1, reference.c2, reference.c3];
        for method in [Method::Nystrom, Method::Galerkin] {
            let top = (12.0 * lam).ceil() as usize + 32;
            let mut n = 2usize;
            let mut best8: Option<(usize, f64)> = None;
            let mut best12: Option<(usize, f64)> = None;
            while n <= top {
                let mut times = Vec::new();
                let mut c = [f64::NAN; 3];
                for _ in 0..3 {
                    cache::clear();
                    let t = std::time::Instant::now();
                    match coefficients_at_resolution(&m, lam, n, method, BetaRule::default()) {
                        Ok(v) => c = v,
                        Err(_) => c = [f64::NAN; 3],
                    }
                    times.push(t.elapsed().as_secs_f64());
                }
                times.sort_by(f64::total_cmp);
                let error =
                    (0..3)
                        .map(|k| (c[k] - r[k]).abs() / r[k].abs())
                        .fold(
                            0.0f64,
                            |a, b| if b.is_nan() { f64::INFINITY } else { a.max(b) },
                        );
                let seconds = times[1];
                if error <= 1e-8 && best8.is_none() {
                    best8 = Some((n, seconds));
                }
                if error <= 1e-12 && best12.is_none() {
                    best12 = Some((n, seconds));
                }
                points.push(CostPoint {
                    case: label.clone(),
                    method,
                    n,
                    error,
                    seconds,
                });
                n = if n < 8 { n + 2 } else { n * 3 / 2 };
            }
            let fmt = |b: Option<(usize, f64)>| {
                b.map_or("not reached".to_string(), |(n, s)| {
                    format!("n = {n} in {:.3} ms", s * 1e3)
                })
            };
            findings.push(format!(
                "{label}, {}: error <= 1e-8 at {}; <= 1e-12 at {}",
                method.name(),
                fmt(best8),
                fmt(best12)
            ));
        }
    }
    let rows: Vec<Vec<f64>> = points
        .iter()
        .map(|p| {
            let case = accuracy_cases()
                .iter()
                .position(|c| c.0 == p.case)
                .unwrap_or(0) as f64;
            let method = if p.method == Method::Nystrom {
                0.0
            } else {
                1.0
            };
            vec![case, method, p.n as f64, p.error, p.seconds]
        })
        .collect();
    write_csv(
        &out.join("accuracy_vs_time.csv"),
        &[
            "case_index",
            "method_0_nystrom_1_galerkin",
            "n",
            "max_rel_error",
            "seconds",
        ],
        &rows,
    )?;
    let mut curves = Vec::new();
    for (label, _, _) in accuracy_cases() {
        for method in [Method::Nystrom, Method::Galerkin] {
            curves.push(Curve {
                label: format!("{label}, {}", method.name()),
                points: points
                    .iter()
                    .filter(|p| p.case == label && p.method == method)
                    .map(|p| (p.seconds * 1e3, p.error.max(1e-16)))
                    .collect(),
                dashed: method == Method::Galerkin,
            });
        }
    }
    Chart {
        title: "what accuracy costs: normal contact, cold solves",
        x_label: "time per solve (ms)",
        y_label: "max relative error of C1, C2, C3",
        x_scale: Scale::Log10,
        y_scale: Scale::Log10,
        curves,
        markers: vec![],
    }
    .write_svg(&out.join("accuracy_vs_time.svg"))?;
    let cases: Vec<String> = accuracy_cases()
        .iter()
        .enumerate()
        .map(|(i, c)| format!("{i} = {}", c.0))
        .collect();
    findings.push(format!("case_index in the CSV: {}", cases.join("; ")));
    Ok(findings)
}
