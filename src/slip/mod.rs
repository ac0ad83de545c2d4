//! micro-slip under tangential load (paper section 4): a stick circle $r < c$ and a slip
//! annulus $c < r < a$ where the Amontons-Coulomb law holds, in the paper's two
//! approximations.
//!
//! # formulation
//! the no-slip representation of [`crate::tangential`] is kept with piecewise functions: in
//! the stick circle the unknowns $X_1, \Psi_1$, in the annulus the known shapes
//! $X_1 = -2f\Phi_0$, $\Psi_1 = \delta\tau^2\Phi_0$ ($\Phi_0 \propto G$, Copson's function of the
//! normal problem; $f$ the friction coefficient, $\delta$ a free constant). The paper's
//! (41a,b) are the no-slip equations imposed on $0 < \sigma < \gamma = c/a$ only, the annulus
//! parts moved to the right; (42a,b) make $X_1$ and $\Psi_1/\tau^2$ continuous at $\gamma$ (no
//! singularity at $r = c$). In the annulus the shear is then
//! $\tau_{zx} = f\tau_{zz} - \tfrac12\delta\tau_{zz}\{e_1 + \rho^2\cos2\theta\}$,
//! $\tau_{zy} = -\tfrac12\delta\tau_{zz}\rho^2\sin2\theta$ (ERRATA 16).
//! * **A, "stiff"**: unknowns $X_1, \Psi_1$ on $(0, \gamma)$, $f$ and $\delta$; (41a,b) and
//!   (42a,b). No slip holds exactly in the stick circle; the bracket above is the error of the
//!   friction law in the annulus.
//! * **B, "soft"**: $\Psi_1 \equiv 0$, $\delta = 0$: the friction law holds exactly, and
//!   $\tau_{zy} = 0$ replaces $u_y = 0$ (ERRATA 18); only (41a) and (42a).
//!
//! outputs (Tables 4-6): $P_x/(fP_z)$ with $P_x/\mu_1a^2 = -\sqrt{2\pi}[\int_0^\gamma X_1 - 2f\int_\gamma^1\Phi_0]$,
//! $P_z/\mu_1a^2 = 4\sqrt{\pi/2}\int_0^1\Phi_0$; $\Delta\mu_1a/P_x$ of one body (ERRATA 7); the
//! symmetric shear $\tfrac12[\tau_{zr}^{(1)} - \tau_{z\theta}^{(1)}]$ at $r = 0$ over
//! $P_x/(\pi a^2)$ from (39c); $\delta/f$. Homogeneous pair: both coincide with
//! Cattaneo-Mindlin, $P_x/(fP_z) = 1 - \gamma^3$. Derivation:
//! `docs/derivation/tangential/DERIVATION.md`, section 10.

mod galerkin;
mod solve;
mod traction;

pub use galerkin::{solve_slip_galerkin, solve_slip_galerkin_with};
pub(crate) use solve::{level_outputs, output_change};
pub use solve::{rounding_floor, Approximation, LoadState, SlipProblem, SlipSolution, STICK_RANGE};
