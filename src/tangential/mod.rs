//! tangential loading without slip (paper section 3): a coated pair pressed together and then
//! displaced sideways by $\Delta$ per body with a welded (perfectly rough) contact.
//!
//! # the equations
//! the surface shear traction on the body is $q_x + i q_y = q_0(r) + q_2(r) e^{2i\theta}$, the
//! surface displacement $u_0 + u_2 e^{2i\theta}$; no slip means $u_0 = \Delta$, $u_2 = 0$ in
//! $r < a$. With the representations
//! $H_0[q_0] = \int_0^a \chi\cos kt\,dt - \varepsilon\int_0^a\psi\,\mathrm{qf}(kt)\,dt$,
//! $H_2[q_2] = \int_0^a\psi\,\mathrm{qf}(kt)\,dt$, $\mathrm{qf}(x) = \sin x/x - \cos x$,
//! $\varepsilon = \nu_1/(2-\nu_1)$, and $\chi = \frac{4\mu_1\Delta}{\pi}X$,
//! $\psi = \frac{4\mu_1\Delta}{\pi}Y$, two Abel-type inversions give, with $p = \lambda\sigma$,
//! $q = \lambda\tau$, $A = (1-\nu_1)K_L + K_T$, $B = (1-\nu_1)K_L - K_T$,
//! $c_\nu = 2(1-\nu_1)/(2-\nu_1)$:
//! $$ (2-\nu_1)X + \frac{2\lambda}{\pi}\int_0^1 \{\mathcal C[A](p,q)X - c_\nu\mathcal Q[K_L-K_T](p,q)Y\}\,d\tau = 1, $$
//! $$ \frac{4(1-\nu_1)}{2-\nu_1}Y - \nu_1 X + \frac{\nu_1}{\sigma}\int_0^\sigma X +
//!    \frac{2\lambda}{\pi}\int_0^1\{-\mathcal Q[B](q,p)X + c_\nu\mathcal D[K_L+K_T](p,q)Y\}\,d\tau = 0, $$
//! where, with $F, F_1, F_2$ the cosine transform of $K$ and its antiderivatives
//! ([`crate::transform`]) and $\mathcal G = F_2 - xF_1$,
//! $\mathcal C = \tfrac12[F(p+q) + F(p-q)]$,
//! $\mathcal Q = [F_1(p+q) - F_1(p-q)]/(2q) - \mathcal C$ ($=\int K\cos\beta p\,\mathrm{qf}(\beta q)$),
//! $\mathcal D = [\mathcal G(p+q) - \mathcal G(p-q)]/(2pq) + \mathcal C$ ($=\int K\,\mathrm{qf}\,\mathrm{qf}$).
//! These are the paper's (30)-(32) with $X_1 = -4\sqrt{2/\pi}(\Delta/a)X$, $\Psi_1$ likewise from
//! $Y$, $M = 2(1-\nu_1)K_L$, $N = 2K_T$ (derivation: `docs/derivation/tangential/DERIVATION.md`).
//!
//! # outputs
//! $P_x = 8\mu_1 a\Delta\int_0^1 X$, and the paper's Table 3 compliance (relative displacement
//! $2\Delta$ of the two bodies) $C_x\mu_1 a = 2\Delta\mu_1 a/P_x = 1/(4\int_0^1 X)$. Homogeneous
//! body or $\lambda = 0$: $X = 1/(2-\nu_1)$, $Y = 0$, Mindlin's $C_x\mu_1 a = (2-\nu_1)/4$.

mod galerkin;
mod kernels;
pub(crate) mod shape;
pub(crate) mod solve;
mod stresses;
mod traction;

pub use galerkin::solve_tangential_galerkin;
pub(crate) use galerkin::solve_tangential_galerkin_with;
pub use kernels::TangentialKernels;
pub(crate) use solve::solve_tangential_with;
pub use solve::{rounding_floor, solve_tangential, TangentialSolution};
pub use stresses::{SurfaceShear, TangentialInterfaceStress};
