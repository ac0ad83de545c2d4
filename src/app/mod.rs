//! the application around the physics (behind the default feature `app`): the command line
//! (clap), scenes in SI units (toml), figures (plotters), the paper's reference data and the
//! reproduction sweeps.

pub mod cli;
pub mod fit;
pub mod plot;
pub mod progress;
pub mod reference;
pub mod report;
pub mod reproduction;
pub mod scene;
pub mod sweep;
