//! counters of what ran, per thread: the proof that a scene simulates only what it calls for.

use std::cell::Cell;

thread_local! {
    static COUNTS: Cell<Counts> = const { Cell::new(Counts { normal: 0, tangential: 0, slip: 0, stresses: 0 }) };
}

/// how many of each computation this thread has run.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Counts {
    /// normal-contact solves (any method).
    pub normal: usize,
    /// no-slip tangential solves.
    pub tangential: usize,
    /// micro-slip solves (one per stick ratio tried).
    pub slip: usize,
    /// stress-field evaluations (surface or interface, any load).
    pub stresses: usize,
}

/// the counts so far on this thread.
pub fn counts() -> Counts {
    COUNTS.with(|c| c.get())
}

pub(crate) fn bump(f: impl Fn(&mut Counts)) {
    COUNTS.with(|c| {
        let mut v = c.get();
        f(&mut v);
        c.set(v);
    });
}
