//! `coated-contact sweep SWEEP.toml`: a scene whose values may be ranges or lists, solved for
//! every design of the product on all cores, into one CSV row per design
//! ([`crate::app::sweep`]).

use std::path::{Path, PathBuf};

use crate::app::sweep::map::{write_design_map, MapSpec};
use crate::app::sweep::{run, Sweep, MAX_THREADS};
use crate::error::{Error, Result};
use crate::plot::write_atomic;

/// arguments of `sweep`.
#[derive(Debug, clap::Args)]
pub struct SweepArgs {
    /// the sweep file: a scene (TOML, SI units) whose values may be ranges
    /// `{ from, to, steps, spacing = "linear" | "log" }` or lists `[ ... ]`.
    pub sweep: PathBuf,
    /// the CSV file to write (default: the table on standard output).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// threads to solve on (default: all cores).
    #[arg(long, value_parser = threads)]
    pub threads: Option<usize>,
    /// X,Y,Z: draw column Z over the swept inputs X and Y as a heat map (SVG, named after the
    /// CSV file, or after the sweep file without --out).
    #[arg(long)]
    pub plot: Option<String>,
}

fn threads(text: &str) -> std::result::Result<usize, String> {
    match text.trim().parse::<usize>() {
        Ok(n) if (1..=MAX_THREADS).contains(&n) => Ok(n),
        _ => Err(format!("expected a whole number from 1 to {MAX_THREADS}")),
    }
}

/// runs `sweep`: the CSV text (without --out), or what was written.
pub fn sweep(args: &SweepArgs) -> Result<String> {
    let text = std::fs::read_to_string(&args.sweep).map_err(|e| {
        Error::invalid(
            "sweep file",
            args.sweep.display(),
            &format!("a readable TOML file ({e})"),
        )
    })?;
    let sweep = Sweep::parse(&text)?;
    let map = args.plot.as_deref().map(MapSpec::parse).transpose()?;
    if let Some(m) = &map {
        for name in [&m.x, &m.y] {
            if !sweep.axes().iter().any(|a| &a.path == name) {
                return Err(Error::invalid(
                    "--plot",
                    name,
                    "a swept input of this sweep (a value written as a range or a list)",
                ));
            }
        }
    }
    let stem = args
        .sweep
        .file_stem()
        .and_then(|s| s.to_str())
        .unwrap_or("sweep")
        .to_string();
    let dir = match &args.out {
        Some(p) => p
            .parent()
            .filter(|d| !d.as_os_str().is_empty())
            .unwrap_or(Path::new(".")),
        None => Path::new("."),
    };
    let table = run(&sweep, args.threads, dir, &stem)?;
    let csv = table.to_csv()?;
    let (n, failed) = (table.rows.len(), table.failures());
    let mut said = Vec::new();
    if let Some(out) = &args.out {
        write_atomic(out, csv.as_bytes())?;
        said.push(format!(
            "wrote {} ({n} designs, {failed} failed)",
            out.display()
        ));
    } else {
        eprintln!("sweep: {n} designs, {failed} failed");
    }
    if let Some(m) = &map {
        let svg = match &args.out {
            Some(out) => out.with_extension("svg"),
            None => PathBuf::from(format!("{stem}.svg")),
        };
        write_design_map(&sweep, &table, m, &svg)?;
        said.push(format!("wrote {}", svg.display()));
    }
    if failed == n {
        let first = table.first_error().unwrap_or_default();
        return Err(Error::not_converged(
            "sweep",
            format!("every design failed (the table was written); the first: {first}"),
        ));
    }
    Ok(match &args.out {
        Some(_) => said.join("\n"),
        None => {
            for s in &said {
                eprintln!("{s}");
            }
            csv.trim_end().to_string()
        }
    })
}
