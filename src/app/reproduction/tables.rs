//! the tables: compute every printed entry and judge it against the reference data.

use super::*;
use crate::Accuracy;

/// the materials of a one-pair table of the reference file.
pub fn table_materials(table: &Table) -> Result<CoatedHalfSpace> {
    let m = table.materials.as_ref().ok_or_else(|| {
        crate::Error::invalid(
            "reference table",
            &table.provenance,
            "a table with one material pair",
        )
    })?;
    CoatedHalfSpace::new(m.mu_ratio, m.nu1, m.nu0.unwrap_or(0.0))
}

/// a computed normal-contact table (paper's Table 1 or 2) and its comparison.
pub struct NormalTable {
    /// one solution per printed row.
    pub solutions: Vec<NormalSolution>,
    /// every compared entry.
    pub entries: Vec<Entry>,
}

/// computes every entry of `table1` or `table2` and compares it with the paper.
pub fn normal_table(name: &str, options: &Accuracy) -> Result<NormalTable> {
    let paper = paper();
    let table = paper
        .table(name)
        .ok_or_else(|| crate::Error::invalid("table", name, "table1 or table2"))?;
    let materials = table_materials(table)?;
    let solver = Solver::new(*options);
    let mut solutions = Vec::new();
    let mut entries = Vec::new();
    // the largest a/H first: its kernel transform covers every other row (the solver's cache)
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
        solved[i] = Some(solver.normal(
            materials,
            table.rows[i].a_over_h.unwrap_or(0.0),
            Method::Nystrom,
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

/// prints a table's comparison (computed, paper, difference, verdict per entry) and the
/// largest error estimate of its solutions (each the returned resolution's change against the
/// next; relative, $\delta/f$ absolute).
fn print_comparison(title: &str, entries: &[Entry], estimates: impl Iterator<Item = f64>) {
    say(&format_entries(title, entries));
    let worst = estimates.fold(0.0f64, f64::max);
    say(&format!(
        "largest error estimate of an entry: {worst:.1e} (the returned resolution against the next)"
    ));
}

/// `reproduce_table1` / `reproduce_table2`: prints the comparison, writes `<name>.csv` (the
/// solver on a fine a/H grid) and `<name>.svg` (C1, C2, C3 against a/H with the paper's entries
/// as markers); exit status 1 on an unexplained mismatch, 2 on a failed solve.
pub fn run_normal_table(name: &str) -> ExitCode {
    let start = std::time::Instant::now();
    let out = output_dir();
    let options = Accuracy::default();
    let result = (|| -> Result<bool> {
        let t = normal_table(name, &options)?;
        let paper = paper();
        let table = paper.table(name).expect("exists");
        print_comparison(
            &format!(
                "{name}: {} ({})",
                table.caption.clone().unwrap_or_default(),
                table.provenance
            ),
            &t.entries,
            t.solutions.iter().map(|s| s.error_estimate),
        );
        for f in normal_table_figure(name, &out)? {
            say(&format!("wrote {f}"));
        }
        Ok(all_accounted_for(&t.entries))
    })();
    table_exit(name, start, result)
}

/// the figure and table of `table1` or `table2`: `<name>.csv` (C1, C2, C3 and the estimate
/// on a fine a/H grid) and `<name>.svg` (against a/H, with the paper's entries as markers).
pub fn normal_table_figure(name: &str, out: &Path) -> Result<Vec<String>> {
    let options = Accuracy::default();
    let paper = paper();
    let table = paper
        .table(name)
        .ok_or_else(|| crate::Error::invalid("table", name, "table1 or table2"))?;
    let materials = table_materials(table)?;
    // the fine grid for the figure and the CSV
    let grid: Vec<f64> = (0..=100).map(|k| 0.05 * k as f64).collect();
    let solver = Solver::new(options);
    let mut rows = Vec::new();
    for &lam in grid.iter().rev() {
        let s = solver.normal(materials, lam, Method::Nystrom)?;
        rows.push(vec![lam, s.c1, s.c2, s.c3, s.error_estimate]);
    }
    // solved from the largest a/H down, so one transform serves the whole grid
    rows.reverse();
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
    Ok(vec![
        out.join(format!("{name}.csv")).display().to_string(),
        out.join(format!("{name}.svg")).display().to_string(),
    ])
}

/// the material pairs of a table with one pair per column (Table 3), in column order.
pub fn table_cases(table: &Table) -> Result<Vec<(String, CoatedHalfSpace)>> {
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
                CoatedHalfSpace::new(m.mu_ratio, m.nu1, m.nu0.unwrap_or(0.0))?,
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
pub fn tangential_table(options: &Accuracy) -> Result<TangentialTable> {
    let paper = paper();
    let table = paper.table("table3").ok_or_else(|| {
        crate::Error::invalid("table", "table3", "present in reference/paper.json")
    })?;
    let cases = table_cases(table)?;
    let solver = Solver::new(*options);
    // warm the solver's cache with the largest a/H of each case first
    let lam_max = table
        .rows
        .iter()
        .filter_map(|r| r.a_over_h)
        .fold(0.0, f64::max);
    for (_, m) in &cases {
        solver.tangential(m, lam_max, Method::Nystrom)?;
    }
    let mut solutions = vec![Vec::new(); cases.len()];
    let mut entries = Vec::new();
    for row in &table.rows {
        let lam = row.a_over_h.unwrap_or(0.0);
        let key = row_key(row);
        for (k, (col, m)) in cases.iter().enumerate() {
            let s = solver.tangential(m, lam, Method::Nystrom)?;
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
    let options = Accuracy::default();
    let result = (|| -> Result<bool> {
        let t = tangential_table(&options)?;
        let paper = paper();
        let table = paper.table("table3").expect("exists");
        print_comparison(
            &format!("table3: C_x mu1 a ({})", table.provenance),
            &t.entries,
            t.solutions.iter().flatten().map(|s| s.error_estimate),
        );
        for f in tangential_table_figure(&out)? {
            say(&format!("wrote {f}"));
        }
        Ok(all_accounted_for(&t.entries))
    })();
    table_exit("table3", start, result)
}

/// the figure and table of Table 3: `table3.csv` (the four cases on a fine a/H grid) and
/// `table3.svg`.
pub fn tangential_table_figure(out: &Path) -> Result<Vec<String>> {
    let options = Accuracy::default();
    let paper = paper();
    let table = paper.table("table3").ok_or_else(|| {
        crate::Error::invalid("table", "table3", "present in reference/paper.json")
    })?;
    let cases = table_cases(table)?;
    let grid: Vec<f64> = (0..=100).map(|k| 0.05 * k as f64).collect();
    let mut columns = vec![grid.clone()];
    let mut header = vec!["a_over_h".to_string()];
    let mut curves = Vec::new();
    let mut markers = Vec::new();
    let solver = Solver::new(options);
    for (col, m) in &cases {
        let mut c = vec![0.0; grid.len()];
        for (i, &lam) in grid.iter().enumerate().rev() {
            c[i] = solver.tangential(m, lam, Method::Nystrom)?.compliance;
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
    Ok(vec![
        out.join("table3.csv").display().to_string(),
        out.join("table3.svg").display().to_string(),
    ])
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
pub fn slip_table(name: &str, options: &Accuracy) -> Result<SlipTable> {
    let paper = paper();
    let table = paper
        .table(name)
        .ok_or_else(|| crate::Error::invalid("table", name, "table4, table5 or table6"))?;
    let materials = table_materials(table)?;
    let lam = table.a_over_h.unwrap_or(5.0);
    let problem = SlipProblem::new(materials, lam, options)?;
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
    let options = Accuracy::default();
    let result = (|| -> Result<bool> {
        let t = slip_table(name, &options)?;
        let paper = paper();
        let table = paper.table(name).expect("exists");
        print_comparison(
            &format!("{name}: {}", table.provenance),
            &t.entries,
            t.solutions
                .iter()
                .flat_map(|(_, a, b)| [a.error_estimate, b.error_estimate]),
        );
        for f in slip_table_figure(name, &out)? {
            say(&format!("wrote {f}"));
        }
        Ok(all_accounted_for(&t.entries))
    })();
    table_exit(name, start, result)
}

/// the figure and table of `table4`, `table5` or `table6`: `<name>.csv` (both
/// approximations on a fine c/a grid) and `<name>.svg`.
pub fn slip_table_figure(name: &str, out: &Path) -> Result<Vec<String>> {
    let options = Accuracy::default();
    let paper = paper();
    let table = paper
        .table(name)
        .ok_or_else(|| crate::Error::invalid("table", name, "table4, table5 or table6"))?;
    let materials = table_materials(table)?;
    let problem = SlipProblem::new(materials, table.a_over_h.unwrap_or(5.0), &options)?;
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
    Ok(vec![
        out.join(format!("{name}.csv")).display().to_string(),
        out.join(format!("{name}.svg")).display().to_string(),
    ])
}
