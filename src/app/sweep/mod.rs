//! design sweeps: a scene whose values may be ranges or lists ([`spec`]), solved for every
//! design of the Cartesian product in parallel (rayon), into one table row per design
//! ([`table`]); a design that fails is recorded with its error and never stops the sweep.
//!
//! each design is solved exactly as `solve` solves its scene (its own solver and transform
//! cache), so a row does not depend on the threads, the order, or how the designs were split
//! between machines.

pub mod map;
pub mod spec;
pub mod table;

use std::path::Path;

use rayon::prelude::*;

pub use spec::{Axis, Spacing, Sweep, MAX_DESIGNS};
pub use table::{Cell, Table};

use crate::error::{Error, Result};
use crate::scene::SceneResult;

/// the most designs one run on one machine solves (its rows are held until the table is
/// written); larger sweeps are split between runs or machines (the Python package's
/// `sweep(..., designs=...)`).
pub const MAX_ONE_RUN: usize = 1_000_000;

/// the most threads `--threads` accepts.
pub const MAX_THREADS: usize = 1024;

/// runs `f` on a pool of `threads` threads, or on rayon's global pool (all cores, or
/// `RAYON_NUM_THREADS`) when `None`.
pub fn with_threads<T: Send>(threads: Option<usize>, f: impl FnOnce() -> T + Send) -> Result<T> {
    match threads {
        None => Ok(f()),
        Some(n) if (1..=MAX_THREADS).contains(&n) => {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(n)
                .build()
                .map_err(|e| {
                    Error::invalid(
                        "threads",
                        n,
                        &format!("a pool this machine can start ({e})"),
                    )
                })?;
            Ok(pool.install(f))
        }
        Some(n) => Err(Error::invalid(
            "threads",
            n,
            &format!("a whole number from 1 to {MAX_THREADS}"),
        )),
    }
}

/// solves `designs` of `sweep` in parallel on the current pool (figures, when the scene asks
/// for them, to `out_dir` named `<stem>-<design>`), calling `done` after each; the results
/// come in the order of `designs`.
pub fn solve_designs(
    sweep: &Sweep,
    designs: &[usize],
    out_dir: &Path,
    stem: &str,
    done: &(dyn Fn() + Sync),
) -> Vec<Result<SceneResult>> {
    designs
        .par_iter()
        .with_max_len(1)
        .map(|&d| {
            let r = sweep.solve(d, out_dir, stem);
            done();
            r
        })
        .collect()
}

/// the whole sweep on `threads` threads (default: all cores), with a progress bar on stderr
/// when it is a terminal.
pub fn run(sweep: &Sweep, threads: Option<usize>, out_dir: &Path, stem: &str) -> Result<Table> {
    if sweep.len() > MAX_ONE_RUN {
        return Err(Error::TooLarge {
            field: "sweep".into(),
            value: format!("{} designs", sweep.len()),
            detail: format!(
                "at most {MAX_ONE_RUN} designs in one run: split it (the Python package solves \
                 any subset of the designs, on a cluster too)"
            ),
        });
    }
    let designs: Vec<usize> = (0..sweep.len()).collect();
    let bar = crate::app::progress::Progress::counter(designs.len() as u64, "designs");
    let results = with_threads(threads, || {
        solve_designs(sweep, &designs, out_dir, stem, &|| bar.advance())
    })?;
    drop(bar);
    Ok(Table::new(sweep, &designs, &results))
}
