//! the `coated-contact` command: `coated-contact` alone solves the embedded default case;
//! `coated-contact coefficients ...` answers a dimensionless query (see `--help`).

use std::process::ExitCode;

use clap::Parser;
use coated_contact::cli::{coefficients, Cli, Command};
use coated_contact::normal::NormalOptions;
use coated_contact::scene::{default_scene, report};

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
        None => {
            let scene = default_scene();
            scene
                .solve(&NormalOptions::default())
                .map(|r| report(&scene, &r))
        }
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
