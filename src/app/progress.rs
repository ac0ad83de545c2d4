//! a progress line on stderr for solves that may take more than a moment: a spinner with
//! the stage and the elapsed time, drawn only when stderr is a terminal (crate `indicatif`
//! hides it otherwise, so pipes, files and tests see nothing).

use std::time::Duration;

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};

/// a spinner with a message; cleared when dropped.
pub struct Progress {
    bar: ProgressBar,
}

impl Progress {
    /// starts a spinner saying `what` (hidden when stderr is not a terminal).
    pub fn start(what: &str) -> Self {
        let bar = ProgressBar::with_draw_target(None, ProgressDrawTarget::stderr());
        if let Ok(style) = ProgressStyle::with_template("{spinner} {elapsed:>4} {msg}") {
            bar.set_style(style);
        }
        bar.set_message(what.to_string());
        bar.enable_steady_tick(Duration::from_millis(200));
        Progress { bar }
    }

    /// the current stage.
    pub fn stage(&self, what: &str) {
        self.bar.set_message(what.to_string());
    }
}

impl Drop for Progress {
    fn drop(&mut self) {
        self.bar.finish_and_clear();
    }
}
