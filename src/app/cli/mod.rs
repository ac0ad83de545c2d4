//! the command-line interface of the `coated-contact` binary (clap, with value parsers that
//! name each option's valid range).
//!
//! `coated-contact coefficients ...` answers a dimensionless query, `solve SCENE` a physical
//! one, `indent SCENE --loads ...` draws an indentation curve, `fit SCENE --data FILE.csv
//! --unknown PATH` fits a coating to a measured one, `sweep SWEEP.toml` solves a design sweep;
//! with no subcommand the embedded default scene is solved.

mod coefficients;
mod fretting;
pub mod parse;
pub mod query;
mod scene;
mod subsurface;
mod sweep;

use clap::{Parser, Subcommand};

pub use coefficients::{coefficient_table, coefficients, CoefficientsArgs};
pub use coefficients::{NormalJson, SlipJson, TangentialJson};
pub use fretting::{FrettingArgs, FrettingJson};
pub use scene::{default_run, fit, indent, solve, FitArgs, IndentArgs, SolveArgs};
pub use subsurface::{SubsurfaceArgs, SubsurfaceJson};
pub use sweep::{sweep, SweepArgs};

/// command line.
#[derive(Debug, Parser)]
#[command(
    name = "coated-contact",
    version,
    about = "contact of coated elastic bodies: normal and tangential loading, micro-slip, \
             indentation"
)]
pub struct Cli {
    /// what to do; without a subcommand the embedded default scene is solved.
    #[command(subcommand)]
    pub command: Option<Command>,
}

/// subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// the dimensionless coefficients of one case (two identical coated spheres).
    Coefficients(CoefficientsArgs),
    /// solve a scene file (TOML, SI units) and print its report.
    Solve(SolveArgs),
    /// the indentation curve (load against approach) of a scene at several loads.
    Indent(IndentArgs),
    /// fit one unknown of a scene (a coating's modulus or thickness, a substrate's modulus) to
    /// a measured depth-load curve.
    Fit(FitArgs),
    /// solve a sweep: a scene whose values may be ranges or lists, every design of the
    /// product on all cores, one CSV row per design.
    Sweep(SweepArgs),
}

/// runs a parsed command line, returning the text to print.
pub fn run(cli: &Cli) -> crate::Result<String> {
    match &cli.command {
        Some(Command::Coefficients(args)) => coefficients(args),
        Some(Command::Solve(args)) => solve(args),
        Some(Command::Indent(args)) => indent(args),
        Some(Command::Fit(args)) => fit(args),
        Some(Command::Sweep(args)) => sweep(args),
        None => default_run(),
    }
}
