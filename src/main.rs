//! the `coated-contact` command: `coated-contact` alone solves the embedded default case;
//! `coated-contact coefficients ...` answers a dimensionless query, `coated-contact solve
//! SCENE.toml` a physical one (see `--help`).

use std::process::ExitCode;

use clap::Parser;
use coated_contact::cli::{coefficients, default_run, solve, Cli, Command};

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(c) => c,
        Err(e) => {
            let _ = e.print();
            return if e.use_stderr() {
                ExitCode::from(2)
            } else {
                ExitCode::SUCCESS
            };
        }
    };
    let out = match &cli.command {
        Some(Command::Coefficients(args)) => coefficients(args),
        Some(Command::Solve(args)) => solve(args),
        None => default_run(),
    };
    match out {
        Ok(text) => {
            println!("{text}");
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::from(2)
        }
    }
}
