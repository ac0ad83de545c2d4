//! the elastic field everywhere inside a coated body under a surface traction, and the
//! indicators a designer reads from it.
//!
//! the body: a coating $0 < z < H$ ($\mu_1, \nu_1$) bonded to an elastic substrate $z > H$
//! ($\mu_0, \nu_0$, $\Gamma = \mu_1/\mu_0$) or to a rigid base, $z$ into the body; $a/H = 0$ is
//! the coating's half-space. Lengths are over the contact radius $a$; stresses are in the unit
//! of the traction ([`traction`]: the mean pressure $P_z/(\pi a^2)$ for normal solutions,
//! $P_x/(\pi a^2)$ for tangential ones), tension positive.
//!
//! | file | idea |
//! |---|---|
//! | [`traction`] | the traction as data: spectra in Copson's form, from every solver |
//! | [`copson`] | the half-space part, integrated in Copson's variable (exact at the surface) |
//! | [`spectral`] | the layered part: ten Hankel sums over the wavenumber rule, Poisson tables |
//! | [`stress`] | the six Cartesian stresses at any point ([`StressField`]) |
//! | [`direct`] | the slow twin: direct Bessel sums of the whole field |
//! | [`invariants`] | von Mises, principal stresses, Tresca |
//! | [`map`] | a derived quantity on a grid of the plane $y = 0$ |
//! | [`indicators`] | maxima with their locations and error estimates; first yield |
//!
//! the depth functions are [`crate::kernels::depth`]; the derivation is `docs/fields.md`.

pub mod copson;
pub mod direct;
pub mod indicators;
pub mod invariants;
pub mod map;
pub mod spectral;
pub mod stress;
pub mod traction;

pub use copson::CopsonRule;
pub use indicators::{
    first_yield, indicators, von_mises_maxima, Extremum, FirstYield, IndicatorOptions, Indicators,
    Layer,
};
pub use invariants::{principal, tresca, von_mises, Quantity};
pub use map::{map, Map};
pub use stress::{DepthSlice, FieldRule, Region, Stress, StressField};
pub use traction::{Piece, Spectrum, SurfaceTraction, TractionPart};
