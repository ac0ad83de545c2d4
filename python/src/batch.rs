//! many designs on all cores with the GIL released: rayon over the designs, each one
//! panic-safe, Ctrl-C honoured between designs, results in the order of the designs.

use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::mpsc;
use std::time::{Duration, Instant};

use coated_contact::sweep::with_threads;
use coated_contact::Error;
use pyo3::prelude::*;
use rayon::prelude::*;

/// why a design has no answer.
#[derive(Debug, Clone)]
pub enum Failure {
    /// the library refused or could not solve it.
    Solve(Error),
    /// a bug: the solve panicked (caught, the interpreter lives on).
    Panic(String),
    /// not attempted: an earlier design failed and the call raises that one.
    Skipped,
}

impl From<Error> for Failure {
    fn from(e: Error) -> Self {
        Failure::Solve(e)
    }
}

/// a design's answer.
pub type Outcome<T> = Result<T, Failure>;

fn panic_text(p: Box<dyn std::any::Any + Send>) -> String {
    p.downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| p.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "a panic without a message".into())
}

/// runs `f` for designs `0..n` on `threads` threads (rayon's global pool when `None`) with
/// the GIL released. With `stop_at_first`, designs after the first failure (in design order)
/// are skipped, so the failure reported is always that of the lowest failing design. Returns
/// the outcomes and the wall time of the parallel section (s).
pub fn run<T: Send>(
    py: Python<'_>,
    n: usize,
    threads: Option<usize>,
    stop_at_first: bool,
    f: impl Fn(usize) -> Result<T, Error> + Sync,
) -> PyResult<(Vec<Outcome<T>>, f64)> {
    let cancel = AtomicBool::new(false);
    let first_failed = AtomicUsize::new(usize::MAX);
    let one = |i: usize| -> Outcome<T> {
        if cancel.load(Ordering::Relaxed) || i > first_failed.load(Ordering::Relaxed) {
            return Err(Failure::Skipped);
        }
        let r = match catch_unwind(AssertUnwindSafe(|| f(i))) {
            Ok(Ok(v)) => Ok(v),
            Ok(Err(e)) => Err(Failure::Solve(e)),
            Err(p) => Err(Failure::Panic(panic_text(p))),
        };
        if r.is_err() && stop_at_first {
            first_failed.fetch_min(i, Ordering::Relaxed);
        }
        r
    };
    let mut interrupt: Option<PyErr> = None;
    let start = Instant::now();
    let outcome = py.detach(|| {
        std::thread::scope(|s| {
            let (tx, rx) = mpsc::channel();
            let one = &one;
            s.spawn(move || {
                let r = with_threads(threads, || {
                    (0..n)
                        .into_par_iter()
                        .with_max_len(1)
                        .map(one)
                        .collect::<Vec<_>>()
                });
                let _ = tx.send(r);
            });
            loop {
                match rx.recv_timeout(Duration::from_millis(100)) {
                    Ok(r) => return r,
                    Err(mpsc::RecvTimeoutError::Timeout) => {
                        if interrupt.is_none() {
                            if let Err(e) = Python::attach(|py| py.check_signals()) {
                                cancel.store(true, Ordering::Relaxed);
                                interrupt = Some(e);
                            }
                        }
                    }
                    Err(mpsc::RecvTimeoutError::Disconnected) => {
                        return Err(Error::not_converged(
                            "parallel run",
                            "internal error: the worker ended without a result",
                        ))
                    }
                }
            }
        })
    });
    let seconds = start.elapsed().as_secs_f64();
    if let Some(e) = interrupt {
        return Err(e);
    }
    match outcome {
        Ok(v) => Ok((v, seconds)),
        Err(e) => Err(crate::errors::to_py(py, &Failure::Solve(e), None)),
    }
}
