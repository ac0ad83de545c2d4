//! the slow, independent route to the layered-body response: the plane-strain boundary-value
//! problem for one wavenumber, assembled in the raw basis $\{e^{\xi z}, z e^{\xi z},
//! e^{-\xi z}, z e^{-\xi z}\}$ and solved numerically (faer, partial-pivoting LU, residual
//! checked).
//!
//! it shares nothing with [`crate::kernels::LayeredBody`] but the physics: a different basis,
//! no closed form, no stabilisation. The raw basis grows like $e^{2\beta}$, so the system is
//! well conditioned only for moderate $\beta$ (tests use $\beta \le 12$).
//!
//! general solution of Navier's equations for $u_x = i X(z) e^{i\xi x}$, $u_z = Z(z)
//! e^{i\xi x}$ (derived in `docs/derivation/kernels.py`):
//! $X = (p_1 + p_2 z)e^{-\xi z}$, $Z = (-p_1 - \kappa p_2/\xi - p_2 z)e^{-\xi z}$ and
//! $X = (q_1 + q_2 z)e^{\xi z}$, $Z = (q_1 - \kappa q_2/\xi + q_2 z)e^{\xi z}$; the stresses are
//! $\sigma_{zz} = \lambda(-\xi X + Z') + 2\mu Z'$ and $\sigma_{xz} = i\mu(X' + \xi Z)$.

use faer::prelude::*;
use faer::Mat;

use crate::materials::CoatedHalfSpace;

/// surface displacements and interface stresses of one wavenumber, layer thickness $H = 1$,
/// $\mu_1 = 1$.
#[derive(Debug, Clone, Copy)]
pub struct ModeResponse {
    /// $X(0)$: $u_x(0) = i X(0)$.
    pub surface_x: f64,
    /// $Z(0) = u_z(0)$.
    pub surface_z: f64,
    /// $\sigma_{zz}(H)$.
    pub interface_zz: f64,
    /// $s_{xz}(H)$ with $\sigma_{xz}(H) = i s_{xz}$.
    pub interface_xz: f64,
    /// residual of the linear solve, relative to $\|A\|\|x\| + \|b\|$ (max norms).
    pub residual: f64,
}

/// the values $(X, Z, \sigma_{zz}, s_{xz}, \sigma_{xx})$ of the four basis solutions at depth `z`.
fn basis(k: f64, mu: f64, nu: f64, z: f64) -> [[f64; 4]; 5] {
    let kap = 3.0 - 4.0 * nu;
    let lam = 2.0 * mu * nu / (1.0 - 2.0 * nu);
    let mut out = [[0.0; 4]; 5];
    // columns: decaying p1, p2; growing q1, q2
    for (col, (sgn, which)) in [(-1.0, 0), (-1.0, 1), (1.0, 0), (1.0, 1)]
        .iter()
        .enumerate()
    {
        let e = (sgn * k * z).exp();
        // X = (c0 + c1 z) e, Z = (d0 + d1 z) e
        let (c0, c1, d0, d1) = match (*sgn < 0.0, which) {
            (true, 0) => (1.0, 0.0, -1.0, 0.0),
            (true, _) => (0.0, 1.0, -kap / k, -1.0),
            (false, 0) => (1.0, 0.0, 1.0, 0.0),
            (false, _) => (0.0, 1.0, -kap / k, 1.0),
        };
        let x = (c0 + c1 * z) * e;
        let zz = (d0 + d1 * z) * e;
        let dx = (c1 + sgn * k * (c0 + c1 * z)) * e;
        let dz = (d1 + sgn * k * (d0 + d1 * z)) * e;
        let szz = lam * (-k * x + dz) + 2.0 * mu * dz;
        let sxz = mu * (dx + k * zz);
        out[0][col] = x;
        out[1][col] = zz;
        out[2][col] = szz;
        out[3][col] = sxz;
        out[4][col] = lam * (-k * x + dz) + 2.0 * mu * (-k * x);
    }
    out
}

/// the raw-basis coefficients of the layered problem at $\beta$ for a surface load
/// $\sigma_{zz}(0) = -p$, $\sigma_{xz}(0) = -iq$: the layer's four (decaying $p_1, p_2$, growing
/// $q_1, q_2$) and, on an elastic substrate, its two decaying ones; with the residual.
fn solve_coefficients(materials: &CoatedHalfSpace, beta: f64, p: f64, q: f64) -> (Vec<f64>, f64) {
    let k = beta;
    let rigid = materials.is_rigid_substrate();
    let n = if rigid { 4 } else { 6 };
    let top = basis(k, 1.0, materials.nu1, 0.0);
    let bottom = basis(k, 1.0, materials.nu1, 1.0);
    let mut a = Mat::<f64>::zeros(n, n);
    let mut rhs = Mat::<f64>::zeros(n, 1);
    for c in 0..4 {
        a[(0, c)] = top[2][c];
        a[(1, c)] = top[3][c];
    }
    rhs[(0, 0)] = -p;
    rhs[(1, 0)] = -q;
    if rigid {
        for c in 0..4 {
            a[(2, c)] = bottom[0][c];
            a[(3, c)] = bottom[1][c];
        }
    } else {
        let mu0 = 1.0 / materials.mu_ratio;
        let sub = basis(k, mu0, materials.nu0, 1.0);
        for r in 0..4 {
            for c in 0..4 {
                a[(2 + r, c)] = bottom[r][c];
            }
            // substrate: decaying solutions only (columns 0, 1)
            a[(2 + r, 4)] = -sub[r][0];
            a[(2 + r, 5)] = -sub[r][1];
        }
    }
    let sol = a.partial_piv_lu().solve(&rhs);
    let res = &a * &sol - &rhs;
    let residual =
        res.norm_max() / (a.norm_max() * sol.norm_max() + rhs.norm_max()).max(f64::MIN_POSITIVE);
    ((0..n).map(|i| sol[(i, 0)]).collect(), residual)
}

/// solves the layered problem at $\beta$ for a surface load $\sigma_{zz}(0) = -p$,
/// $\sigma_{xz}(0) = -i q$ (pressure `p`, shear traction `q` on the body).
pub fn solve_mode(materials: &CoatedHalfSpace, beta: f64, p: f64, q: f64) -> ModeResponse {
    let (sol, residual) = solve_coefficients(materials, beta, p, q);
    let top = basis(beta, 1.0, materials.nu1, 0.0);
    let bottom = basis(beta, 1.0, materials.nu1, 1.0);
    let field = |rows: &[[f64; 4]; 5], r: usize| (0..4).map(|c| rows[r][c] * sol[c]).sum::<f64>();
    ModeResponse {
        surface_x: field(&top, 0),
        surface_z: field(&top, 1),
        interface_zz: field(&bottom, 2),
        interface_xz: field(&bottom, 3),
        residual,
    }
}

/// the in-plane field of one wavenumber at one depth (layer thickness and $\mu_1$ one), in the
/// twin's convention: $u_x = iX$, $u_z = Z$, $\sigma_{xz} = i s_{xz}$, $\sigma_{yy} = \nu
/// (\sigma_{xx} + \sigma_{zz})$ (plane strain).
#[derive(Debug, Clone, Copy)]
pub struct PlaneField {
    /// $X$.
    pub x: f64,
    /// $Z$.
    pub z: f64,
    /// $\sigma_{zz}$.
    pub szz: f64,
    /// $\sigma_{xx}$.
    pub sxx: f64,
    /// $\sigma_{yy}$.
    pub syy: f64,
    /// $s_{xz}$.
    pub sxz: f64,
    /// residual of the linear solve (as in [`ModeResponse`]).
    pub residual: f64,
}

/// the field at `depth` (over $H$; the layer for `depth` $\le 1$, the substrate beyond) under
/// the surface load $\sigma_{zz}(0) = -p$, $\sigma_{xz}(0) = -iq$, from the raw-basis solve
/// (the slow twin of [`crate::kernels::LayeredBody::mode_field`]; conditioned like
/// $e^{2\beta}$, and the growing substrate basis like $e^{\beta\,{\rm depth}}$, so for moderate
/// $\beta$ and depth only).
pub fn solve_mode_field(
    materials: &CoatedHalfSpace,
    beta: f64,
    p: f64,
    q: f64,
    depth: f64,
) -> PlaneField {
    let (sol, residual) = solve_coefficients(materials, beta, p, q);
    let (rows, coeffs, nu) = if depth <= 1.0 || materials.is_rigid_substrate() {
        (
            basis(beta, 1.0, materials.nu1, depth),
            [sol[0], sol[1], sol[2], sol[3]],
            materials.nu1,
        )
    } else {
        let b = basis(beta, 1.0 / materials.mu_ratio, materials.nu0, depth);
        (b, [sol[4], sol[5], 0.0, 0.0], materials.nu0)
    };
    let field = |r: usize| (0..4).map(|c| rows[r][c] * coeffs[c]).sum::<f64>();
    let (szz, sxx) = (field(2), field(4));
    PlaneField {
        x: field(0),
        z: field(1),
        szz,
        sxx,
        syy: nu * (sxx + szz),
        sxz: field(3),
        residual,
    }
}

/// the antiplane field $(W, \sigma_{yz}, s_{xy})$ at `depth` under $\sigma_{yz}(0) = -1$,
/// $u_y = W e^{i\xi x}$, $\sigma_{xy} = i s_{xy}$, in the raw basis $e^{\pm\xi z}$ (layer) and
/// $e^{-\xi z}$ (substrate), solved numerically; with the residual.
pub fn solve_antiplane_field(
    materials: &CoatedHalfSpace,
    beta: f64,
    depth: f64,
) -> ([f64; 3], f64) {
    let k = beta;
    let rigid = materials.is_rigid_substrate();
    let n = if rigid { 2 } else { 3 };
    // unknowns a, b (layer: a e^{-kz} + b e^{kz}), c (substrate: c e^{-kz})
    let mut a = Mat::<f64>::zeros(n, n);
    let mut rhs = Mat::<f64>::zeros(n, 1);
    // mu1 W'(0) = -1
    a[(0, 0)] = -k;
    a[(0, 1)] = k;
    rhs[(0, 0)] = -1.0;
    let (em, ep) = ((-k).exp(), k.exp());
    // W continuous (or zero) at z = 1, and mu W' continuous
    a[(1, 0)] = em;
    a[(1, 1)] = ep;
    if !rigid {
        a[(1, 2)] = -em;
        a[(2, 0)] = -k * em;
        a[(2, 1)] = k * ep;
        a[(2, 2)] = k * em / materials.mu_ratio;
    }
    let sol = a.partial_piv_lu().solve(&rhs);
    let res = &a * &sol - &rhs;
    let residual =
        res.norm_max() / (a.norm_max() * sol.norm_max() + rhs.norm_max()).max(f64::MIN_POSITIVE);
    let (w, dw, mu) = if depth <= 1.0 || rigid {
        let (e1, e2) = ((-k * depth).exp(), (k * depth).exp());
        (
            sol[(0, 0)] * e1 + sol[(1, 0)] * e2,
            k * (-sol[(0, 0)] * e1 + sol[(1, 0)] * e2),
            1.0,
        )
    } else {
        let e1 = (-k * depth).exp();
        (
            sol[(2, 0)] * e1,
            -k * sol[(2, 0)] * e1,
            1.0 / materials.mu_ratio,
        )
    };
    ([w, mu * dw, mu * k * w], residual)
}
