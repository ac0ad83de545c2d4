//! the sweeps behind the `reproduce_*` binaries: each computes a table or a figure of the
//! paper, compares it with the reference data or with the paper's statements, and writes SVG
//! and CSV files. The binaries only choose which one to run and where to write.

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use crate::error::Result;
use crate::materials::Materials;
use crate::normal::{solve_normal, NormalOptions, NormalSolution};
use crate::plot::{write_csv, write_panels, Chart, Curve, Markers, Scale};
use crate::reference::{paper, row_key, Table};
use crate::report::{all_accounted_for, format_entries, judge, Entry};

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
    for row in &table.rows {
        let lam = row.a_over_h.unwrap_or(0.0);
        let s = solve_normal(&materials, lam, options)?;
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
