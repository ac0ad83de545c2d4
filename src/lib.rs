//! # coated-contact
//!
//! contact mechanics of two identical elastic spheres, each coated with the same elastic
//! layer (shear modulus $\mu_1$, Poisson ratio $\nu_1$, thickness $H$) bonded to an elastic
//! substrate ($\mu_0$, $\nu_0$, $\Gamma = \mu_1/\mu_0$), after Goodman and Keer's reduction to
//! Fredholm equations of the second kind.
//!
//! the crate is laid out as the stages of the computation, each with a slower, independent
//! twin that tests it:
//!
//! | stage | module | tested against |
//! |---|---|---|
//! | materials | [`materials`] | |
//! | layered-body response $K_N, K_L, K_T$ | [`kernels`] | [`kernels::boundary_system`] (numeric 6x6 solve) |
//! | cosine transform $F(x) = \int_0^\infty K(\beta)\cos\beta x\,d\beta$ | [`transform`] | direct adaptive quadrature |
//! | quadrature rules | [`quadrature`] | exact polynomial integrals |
//! | Fredholm solver (Nystrom) | [`fredholm`] | closed-form limits, refinement |
//! | normal contact: $C_1, C_2, C_3$, pressure, interface stresses | [`normal`] | [`limits`] (Hertz, thin layer), Huber's stresses |
//! | thin coatings, $a/H$ to $10^4$: panels, FFT block-Toeplitz, Krylov | [`thin`] | the dense solvers on the overlap, thin-layer limits |
//! | closed-form limits | [`limits`] | |
//! | fretting: load histories, hysteresis loops, energy per cycle | [`fretting`] | [`limits::mindlin_deresiewicz`], [`fretting::surface`] |
//! | paper's printed values, table diffs | [`reference`], [`report`] | |
//!
//! normalisations follow the paper: $R$ is the effective radius of the pair (half the sphere
//! radius), $a$ the contact radius, $\lambda = a/H$.

pub mod accuracy;
#[cfg(feature = "app")]
pub mod app;
pub mod error;
pub mod extremum;
pub mod fields;
pub mod fredholm;
pub mod fretting;
pub mod kernels;
pub mod limits;
pub mod materials;
pub mod normal;
pub mod numerics;
pub mod poisson;
pub mod quadrature;
pub mod slip;
pub mod solver;
pub mod surface;
pub mod tangential;
pub mod thin;
pub mod trace;
pub mod transform;

#[cfg(feature = "app")]
pub use app::{cli, fit, plot, reference, report, reproduction, scene, sweep};

pub use accuracy::Accuracy;
pub use error::{Error, Result};
pub use kernels::PairCompliance;
pub use materials::{Body, BodyMaterial, CoatedHalfSpace, Elastic, Pair, Shape, Substrate};
pub use solver::Solver;
