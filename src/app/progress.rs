//! a progress line on stderr for solves that may take more than a moment: a spinner with
//! the stage and the elapsed time, drawn only when stderr is a terminal (crate `indicatif`
//! hides it otherwise, so pipes, files and tests see nothing); a counting bar for sweeps;
//! [`quietly`] silences the spinners of work done inside a sweep or a Python call.

use std::cell::Cell;
use std::time::Duration;

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};

thread_local! {
    static QUIET: Cell<bool> = const { Cell::new(false) };
}

/// runs `f` with the spinners of this thread hidden (no drawing, no ticker thread): the
/// designs of a sweep, whose progress is the sweep's bar.
pub fn quietly<T>(f: impl FnOnce() -> T) -> T {
    let before = QUIET.with(|q| q.replace(true));
    // restored on unwinding too, so a caught panic leaves the thread as it was
    struct Restore(bool);
    impl Drop for Restore {
        fn drop(&mut self) {
            QUIET.with(|q| q.set(self.0));
        }
    }
    let _restore = Restore(before);
    f()
}

/// a spinner with a message, or a counting bar; cleared when dropped.
pub struct Progress {
    bar: ProgressBar,
}

impl Progress {
    /// starts a spinner saying `what` (hidden when stderr is not a terminal or inside
    /// [`quietly`]).
    pub fn start(what: &str) -> Self {
        if QUIET.with(Cell::get) {
            return Progress {
                bar: ProgressBar::hidden(),
            };
        }
        let bar = ProgressBar::with_draw_target(None, ProgressDrawTarget::stderr());
        if let Ok(style) = ProgressStyle::with_template("{spinner} {elapsed:>4} {msg}") {
            bar.set_style(style);
        }
        bar.set_message(what.to_string());
        bar.enable_steady_tick(Duration::from_millis(200));
        Progress { bar }
    }

    /// a bar counting `total` steps of `what`, with the rate and the time left (hidden when
    /// stderr is not a terminal); [`Self::advance`] may be called from any thread.
    pub fn counter(total: u64, what: &str) -> Self {
        let bar = ProgressBar::with_draw_target(Some(total), ProgressDrawTarget::stderr());
        if let Ok(style) = ProgressStyle::with_template(
            "{elapsed:>4} [{bar:30}] {pos}/{len} {msg} ({per_sec}, {eta} left)",
        ) {
            bar.set_style(style.progress_chars("=> "));
        }
        bar.set_message(what.to_string());
        Progress { bar }
    }

    /// the current stage.
    pub fn stage(&self, what: &str) {
        self.bar.set_message(what.to_string());
    }

    /// one more step done.
    pub fn advance(&self) {
        self.bar.inc(1);
    }
}

impl Drop for Progress {
    fn drop(&mut self) {
        self.bar.finish_and_clear();
    }
}
