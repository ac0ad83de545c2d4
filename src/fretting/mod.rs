//! fretting: tangential load histories at constant normal load (loading, unloading from any
//! $P_x^*$, reloading, cycles between $\pm Q^*$ below gross sliding) for both micro-slip
//! approximations, by the Mindlin-Deresiewicz superposition of the loading curve of
//! [`crate::slip`].
//!
//! units: loads $q = P_x/(fP_z)$, the relative displacement of the two bodies
//! $s = 2\Delta\mu_1a/(fP_z)$ ($\Delta$ one body's), energies $W/(f^2P_z^2/(\mu_1a))$,
//! stiffnesses $dP_x/d(2\Delta)$ over $\mu_1a$ (for a dissimilar pair $\mu^*$ replaces $\mu_1$,
//! `docs/pairs.md`).
//!
//! | idea | module |
//! |---|---|
//! | interpolation in $c/a$ at interior Chebyshev points | `nodes` |
//! | the loading curve $s_l(q)$ from the slip solver, its accuracy, its premise | [`curve`] |
//! | the steady cycle: loop, energy two ways, stiffnesses, slip annulus | [`cycle`] |
//! | any history: reversal points and memory (Masing's rules) | [`history`] |
//! | the same loop by incremental steps of the exact surface solver | [`surface`] |
//!
//! why the superposition holds within the approximations and where it does not:
//! `docs/fretting.md`. Homogeneous pairs: [`crate::limits::mindlin_deresiewicz`].

pub mod curve;
pub mod cycle;
pub mod history;
mod nodes;
pub mod surface;

pub use curve::{LoadingCurve, NoSlip};
pub use cycle::{Branch, Cycle, CycleOutputs};
pub use history::LoadHistory;
