//! frictionless normal contact of a pair (paper section 2, for two identical coated spheres;
//! any pair through its combined compliance, [`crate::kernels::pair`]).
//!
//! # the integral equation
//! the surface pressure is represented through Copson's function $g$ on $[0, a]$:
//! its Hankel transform is $P(\xi) = \int_0^\infty p(r) J_0(\xi r) r\,dr = \int_0^a g(t)\cos\xi t\,dt$,
//! so that $p(r) = g(a)/\sqrt{a^2-r^2} - \int_r^a g'(t)\,dt/\sqrt{t^2-r^2}$ for $r < a$ and
//! $p = 0$ outside. The paper's $\phi_0$ is $g\sqrt{\pi/2}$. The surface displacement of each
//! body inside the contact is $w(r) = \tfrac12[\delta - r^2/(2R)]$ ($\delta$ the relative
//! approach, $R$ the effective radius of the pair; ERRATA 6), and Abel's inversion of
//! $w = \frac{1-\nu_1}{\mu_1}\int_0^\infty P(\xi)[1 + K_N(\xi H)] J_0(\xi r)\,d\xi$ gives, with
//! $g(a\sigma) = \frac{\mu_1 a^2}{\pi(1-\nu_1)R} G(\sigma)$ and $\lambda = a/H$,
//! $$ G(\sigma) + \frac{\lambda}{\pi}\int_0^1 \big[F(\lambda(\sigma-\tau)) + F(\lambda(\sigma+\tau))\big]
//!    G(\tau)\,d\tau = C_1 - \sigma^2, \qquad F(x) = \int_0^\infty K_N(\beta)\cos\beta x\,d\beta, $$
//! with $C_1 = \delta R/a^2$ fixed by $g(a) = 0$ (no edge singularity): $G = C_1 G_1 - G_2$
//! where $G_1$, $G_2$ solve the equation with right-hand sides $1$, $\sigma^2$, and
//! $C_1 = G_2(1)/G_1(1)$.
//!
//! # the coefficients (paper's Table 1-2 normalisation)
//! * $\delta = C_1 a^2/R$;
//! * $P_z = 2\pi\int_0^a g = \frac{2\mu_1 a^3}{(1-\nu_1)R}\int_0^1 G$ and
//!   $a/R = C_2\,[2(1-\nu_1)P_z/(\pi a^2\mu_1)]$ give $C_2 = \pi / (4\int_0^1 G)$;
//! * the pressure over the mean pressure $P_z/(\pi a^2)$ is
//!   $\hat p(\rho) = -\frac{1}{2\int_0^1 G}\int_\rho^1 \frac{G'(\tau)\,d\tau}{\sqrt{\tau^2-\rho^2}}$,
//!   and $C_3 = \max_\rho \hat p(\rho)$.
//!
//! Hertz ($K_N = 0$): $G = 1 - \sigma^2$, $C_1 = 1$, $C_2 = 3\pi/8$, $\hat p = \tfrac32\sqrt{1-\rho^2}$.

mod galerkin;
mod resolution;
pub(crate) mod solve;
mod stresses;
mod traction;

pub use galerkin::solve_normal_galerkin;
pub(crate) use galerkin::solve_normal_galerkin_with;
pub use resolution::{coefficients_at_resolution, Method};
pub(crate) use solve::solve_normal_with;
pub use solve::{rounding_floor, solve_normal, NormalSolution};
pub use stresses::InterfaceStress;
