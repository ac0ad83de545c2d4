//! the scene commands: `solve`, `indent`, `fit`, and the default run.

use std::path::{Path, PathBuf};

use serde::Serialize;

use super::parse;
use crate::error::Result;
use crate::fit::{fit as fit_curve, read_curve, Unknown};
use crate::scene::indent::indentation_curve;
use crate::scene::{parse_scene, report, run_file, solve_scene, Scene, DEFAULT_SCENE};

/// arguments of `solve`.
#[derive(Debug, clap::Args)]
pub struct SolveArgs {
    /// the scene file (TOML).
    pub scene: PathBuf,
    /// print one JSON object instead of the report.
    #[arg(long)]
    pub json: bool,
    /// folder for the figures the scene asks for (default: the working directory).
    #[arg(long)]
    pub out: Option<PathBuf>,
}

/// arguments of `indent`.
#[derive(Debug, clap::Args)]
pub struct IndentArgs {
    /// the scene file (TOML); its [load] normal is replaced by --loads.
    pub scene: PathBuf,
    /// the normal loads (N), comma-separated.
    #[arg(long, required = true, value_delimiter = ',', value_parser = parse::positive, allow_hyphen_values = true)]
    pub loads: Vec<f64>,
    /// print one JSON object (the points under `curve`) instead of a table.
    #[arg(long)]
    pub json: bool,
    /// folder for the figure and table (default: the working directory).
    #[arg(long)]
    pub out: Option<PathBuf>,
}

/// arguments of `fit`.
#[derive(Debug, clap::Args)]
pub struct FitArgs {
    /// the scene file (TOML): everything known, and the unknown's start value.
    pub scene: PathBuf,
    /// the measured curve: a CSV with columns depth (m) and load (N).
    #[arg(long)]
    pub data: PathBuf,
    /// the scene path of the unknown, e.g. body2.coating.youngs_modulus.
    #[arg(long)]
    pub unknown: String,
    /// print one JSON object instead of the summary.
    #[arg(long)]
    pub json: bool,
    /// folder for the figure and table (default: the working directory).
    #[arg(long)]
    pub out: Option<PathBuf>,
}

fn json(v: &impl Serialize) -> String {
    serde_json::to_string_pretty(v).unwrap_or_else(|e| format!("{{\"error\": \"{e}\"}}"))
}

/// runs `solve`, returning the text to print.
pub fn solve(args: &SolveArgs) -> Result<String> {
    let (scene, r) = run_file(&args.scene, args.out.as_deref())?;
    Ok(if args.json {
        json(&r)
    } else {
        report(&scene, &r)
    })
}

fn read_scene(path: &Path) -> Result<Scene> {
    let text = std::fs::read_to_string(path).map_err(|e| {
        crate::Error::invalid(
            "scene file",
            path.display(),
            &format!("a readable TOML file ({e})"),
        )
    })?;
    parse_scene(&text)
}

fn stem(path: &Path) -> &str {
    path.file_stem().and_then(|s| s.to_str()).unwrap_or("scene")
}

/// runs `indent`.
pub fn indent(args: &IndentArgs) -> Result<String> {
    let scene = read_scene(&args.scene)?;
    let dir = args.out.as_deref().unwrap_or(Path::new("."));
    let r = indentation_curve(&scene, &args.loads, Some((dir, stem(&args.scene))))?;
    if args.json {
        return Ok(json(&r));
    }
    let mut s = String::from("load (N)        approach (m)    contact radius (m)   a/H\n");
    for p in &r.curve {
        s.push_str(&format!(
            "{:<15.6e} {:<15.6e} {:<20.6e} {}\n",
            p.load,
            p.approach,
            p.contact_radius,
            p.a_over_h.map_or("-".into(), |x| format!("{x:.4}"))
        ));
    }
    s.push_str(&format!(
        "largest relative error estimate {:.1e}\n",
        r.error_estimate
    ));
    for f in &r.files {
        s.push_str(&format!("wrote {f}\n"));
    }
    Ok(s)
}

/// runs `fit`.
pub fn fit(args: &FitArgs) -> Result<String> {
    let scene = read_scene(&args.scene)?;
    let unknown = Unknown::parse(&args.unknown, &scene)?;
    let data = read_curve(&args.data)?;
    let dir = args.out.as_deref().unwrap_or(Path::new("."));
    let r = fit_curve(&scene, &unknown, &data, Some((dir, stem(&args.scene))))?;
    if args.json {
        return Ok(json(&r));
    }
    let mut s = format!(
        "fit of {} to {} points\n\nvalue          {:.6e}   (1-sigma standard error {:.2e}, start {:.6e})\n\
         residual rms   {:.3e} N\nevaluations    {}\n",
        r.unknown, r.points, r.value, r.std_error, r.initial, r.residual_rms, r.evaluations
    );
    for f in &r.files {
        s.push_str(&format!("wrote {f}\n"));
    }
    Ok(s)
}

/// the embedded default scene, solved and reported (figures, if any, to the working
/// directory).
pub fn default_run() -> Result<String> {
    let scene = parse_scene(DEFAULT_SCENE)?;
    let r = solve_scene(&scene, Path::new("."), "default")?;
    Ok(format!(
        "default scene (examples/hard_coating_steel.toml; run `coated-contact solve FILE` for your own)\n\n{}",
        report(&scene, &r)
    ))
}
