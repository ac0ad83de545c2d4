//! layered-body response functions: what a coated half-space does to one Fourier (Hankel)
//! component of a surface load, relative to a homogeneous half-space of the layer material.
//!
//! # setting
//! layer $0 < z < H$ ($\mu_1, \nu_1$) bonded to a substrate $z > H$ ($\mu_0, \nu_0$) or to a
//! rigid base; $z$ points into the body; $\beta = \xi H$ with $\xi$ the wavenumber. A surface load
//! $\propto e^{i\xi x}$ is a plane-strain problem (plus an antiplane one), and because the body is
//! invariant under rotation about $z$ the same multipliers serve the Hankel transforms of the
//! axisymmetric (normal) and the $\cos\theta$/$\sin\theta$ (tangential) problems.
//!
//! # the functions
//! with $\kappa_\alpha = 3 - 4\nu_\alpha$, $E = e^{-\beta}$ and the two bimaterial constants
//! $$ l = \frac{\Gamma\kappa_0 - \kappa_1}{1 + \Gamma\kappa_0}, \qquad
//!    m = \frac{\Gamma - 1}{\Gamma + \kappa_1}, $$
//! $$ D(\beta) = 1 - (l + m + 4 m \beta^2) E^2 + l m E^4 , $$
//! the surface displacements under a unit surface traction are
//! * normal load (pressure $p$, no shear): $\mu_1 \xi\, u_z = (1-\nu_1)\,[1 + K_N(\beta)]\, p$,
//!   $$ K_N = E^2\,\frac{l + m + 4 m \beta(1 + \beta) - 2 l m E^2}{D}; $$
//! * tangential load along $\hat\xi$ (no normal traction):
//!   $\mu_1 \xi\, u_\parallel = (1-\nu_1)[1 + K_L(\beta)]\, q$,
//!   $$ K_L = E^2\,\frac{l + m - 4 m \beta(1 - \beta) - 2 l m E^2}{D}; $$
//! * tangential load across $\hat\xi$ (antiplane): $\mu_1 \xi\, u_\perp = [1 + K_T(\beta)]\, q$,
//!   $$ K_T = \frac{2 g E^2}{1 - g E^2}, \qquad g = \frac{\Gamma - 1}{\Gamma + 1}; $$
//! * normal-tangential coupling (the in-plane surface displacement under pressure and, by
//!   reciprocity, the normal one under in-plane shear): $\mu_1\xi\,u_\parallel = \mp\tfrac{1-2\nu_1}{2}
//!   [1 + K_C(\beta)]\,p$ with $K_C = E^2(c_2\beta^2 + c_0)/D$ ([`LayeredBody::coupling`], signs
//!   there; derivation `docs/derivation/fields.py`), $1 + K_C(0) = \Gamma(1-2\nu_0)/(1-2\nu_1)$.
//!
//! The whole field of one mode at any depth, layer and substrate, is [`LayeredBody::mode_field`]
//! ([`depth`]).
//!
//! $K_N$, $K_L$, $K_T$ (and $K_C$) vanish identically for a homogeneous body ($l = m = g = 0$), decay like
//! $\beta^2 e^{-2\beta}$, and tend at $\beta \to 0$ to the ratio of the half-space compliances,
//! $1 + K_N(0) = 1 + K_L(0) = \Gamma(1-\nu_0)/(1-\nu_1)$ and $1 + K_T(0) = \Gamma$.
//! The derivation (sympy) is `docs/derivation/kernels.py`, the text `docs/derivation.md`;
//! [`boundary_system`] solves the same boundary-value problem numerically in another basis and
//! is the test of these closed forms.
//!
//! # numerics
//! only decaying exponentials appear, so every function is finite for all $\beta \ge 0$; near
//! $\beta = 0$ with $l, m \to 1$ (very stiff layers) $D$ is evaluated in a form free of
//! cancellation (see [`LayeredBody::denominator`]).

pub mod boundary_system;
pub mod complex;
pub mod depth;
mod layered_body;
pub mod pair;

pub use depth::{ModeField, ModeLoad, ModeSplit};
pub use layered_body::LayeredBody;

/// which response function of a body or a pair.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Response {
    /// $K_N$, normal load.
    Normal,
    /// $K_L$, in-plane tangential load.
    Longitudinal,
    /// $K_T$, antiplane tangential load.
    Transverse,
}
pub use pair::{CoatingTerm, ContactScales, Coupling, PairCompliance};
