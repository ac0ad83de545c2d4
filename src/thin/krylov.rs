//! Krylov solvers for the fast operators: preconditioned conjugate gradients (symmetric
//! positive definite systems) and right-preconditioned restarted GMRES (the rest).
//!
//! both iterate to a relative residual $\|b - Ax\|/\|b\| \le$ `tol.0` or until rounding stops
//! the progress, and accept the result when the true residual (recomputed from $x$, not taken
//! from the recurrence) is at most `tol.1`: the refinement loop around them measures the
//! error of the outputs between resolutions, which includes the iterative error, so a
//! residual at the rounding floor of an ill-conditioned case (a near-incompressible layer on
//! a rigid base: 4e-11 at a/H = 1e3; GMRES at a/H = 1e4: 2.4e-11) is judged there, not refused
//! here. The callers accept up to $\max(10^{-2}\,\text{tolerance}, 10^{-14}(1 + a/H))$.

use crate::error::{Error, Result};

/// what a Krylov solve reached.
#[derive(Debug, Clone, Copy)]
pub struct Convergence {
    /// iterations (operator applications).
    pub iterations: usize,
    /// the final true relative residual.
    pub residual: f64,
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

fn norm(a: &[f64]) -> f64 {
    dot(a, a).sqrt()
}

fn residual_of(apply: &dyn Fn(&[f64]) -> Vec<f64>, x: &[f64], b: &[f64]) -> f64 {
    let ax = apply(x);
    let r: Vec<f64> = b.iter().zip(&ax).map(|(b, a)| b - a).collect();
    norm(&r) / norm(b).max(f64::MIN_POSITIVE)
}

fn failure(what: &str, iterations: usize, residual: f64, tol: f64) -> Error {
    Error::not_converged(
        what,
        format!(
            "the iterative solve reached a relative residual of {residual:.1e} after \
             {iterations} iterations (target {tol:.0e}); the system is too ill-conditioned for \
             the fast route at this resolution: use the dense solver or a looser tolerance"
        ),
    )
}

/// preconditioned conjugate gradients for $Ax = b$, $A$ and $M \approx A^{-1}$ symmetric
/// positive definite.
pub fn pcg(
    what: &str,
    apply: &dyn Fn(&[f64]) -> Vec<f64>,
    precondition: &dyn Fn(&[f64]) -> Vec<f64>,
    b: &[f64],
    (tol, accept): (f64, f64),
    max_iter: usize,
) -> Result<(Vec<f64>, Convergence)> {
    let bn = norm(b).max(f64::MIN_POSITIVE);
    let mut x = vec![0.0; b.len()];
    let mut r = b.to_vec();
    let mut z = precondition(&r);
    let mut p = z.clone();
    let mut rz = dot(&r, &z);
    let mut it = 0;
    while it < max_iter {
        if norm(&r) / bn <= 0.5 * tol {
            break;
        }
        let ap = apply(&p);
        let pap = dot(&p, &ap);
        if pap.is_nan() || pap <= 0.0 {
            break;
        }
        let alpha = rz / pap;
        for i in 0..x.len() {
            x[i] += alpha * p[i];
            r[i] -= alpha * ap[i];
        }
        z = precondition(&r);
        let rz_new = dot(&r, &z);
        let beta = rz_new / rz;
        rz = rz_new;
        for i in 0..p.len() {
            p[i] = z[i] + beta * p[i];
        }
        it += 1;
    }
    let residual = residual_of(apply, &x, b);
    if residual.is_nan() || residual > tol.max(accept) || x.iter().any(|v| !v.is_finite()) {
        return Err(failure(what, it, residual, tol.max(accept)));
    }
    Ok((
        x,
        Convergence {
            iterations: it,
            residual,
        },
    ))
}

/// right-preconditioned GMRES($k$) for $Ax = b$: solves $AMy = b$, $x = My$, restarting every
/// `restart` iterations.
pub fn gmres(
    what: &str,
    apply: &dyn Fn(&[f64]) -> Vec<f64>,
    precondition: &dyn Fn(&[f64]) -> Vec<f64>,
    b: &[f64],
    (tol, accept): (f64, f64),
    restart: usize,
    max_iter: usize,
) -> Result<(Vec<f64>, Convergence)> {
    let n = b.len();
    let bn = norm(b).max(f64::MIN_POSITIVE);
    let mut x = vec![0.0; n];
    let mut total = 0;
    let mut last = f64::INFINITY;
    loop {
        let ax = apply(&x);
        let r: Vec<f64> = b.iter().zip(&ax).map(|(b, a)| b - a).collect();
        let beta = norm(&r);
        // stop at the target, the iteration limit, or when a whole restart cycle gained less
        // than a factor 2 (rounding floor: more cycles cannot help)
        if beta / bn <= tol || total >= max_iter || beta > 0.5 * last {
            break;
        }
        last = beta;
        let k = restart.min(max_iter - total).max(1);
        let mut v: Vec<Vec<f64>> = vec![r.iter().map(|x| x / beta).collect()];
        let mut h = vec![vec![0.0; k]; k + 1];
        let (mut cs, mut sn) = (vec![0.0; k], vec![0.0; k]);
        let mut g = vec![0.0; k + 1];
        g[0] = beta;
        let mut used = 0;
        for j in 0..k {
            let mut w = apply(&precondition(&v[j]));
            // modified Gram-Schmidt, twice for orthogonality
            for _ in 0..2 {
                for (i, vi) in v.iter().enumerate() {
                    let c = dot(&w, vi);
                    h[i][j] += c;
                    for (wl, vl) in w.iter_mut().zip(vi) {
                        *wl -= c * vl;
                    }
                }
            }
            let wn = norm(&w);
            h[j + 1][j] = wn;
            for i in 0..j {
                let t = cs[i] * h[i][j] + sn[i] * h[i + 1][j];
                h[i + 1][j] = -sn[i] * h[i][j] + cs[i] * h[i + 1][j];
                h[i][j] = t;
            }
            let d = (h[j][j] * h[j][j] + h[j + 1][j] * h[j + 1][j]).sqrt();
            if d == 0.0 {
                break;
            }
            cs[j] = h[j][j] / d;
            sn[j] = h[j + 1][j] / d;
            h[j][j] = d;
            h[j + 1][j] = 0.0;
            g[j + 1] = -sn[j] * g[j];
            g[j] *= cs[j];
            used = j + 1;
            total += 1;
            if g[j + 1].abs() / bn <= 0.5 * tol || wn == 0.0 {
                break;
            }
            v.push(w.iter().map(|x| x / wn).collect());
        }
        // back substitution for the Krylov coefficients
        let mut y = vec![0.0; used];
        for i in (0..used).rev() {
            let mut s = g[i];
            for c in i + 1..used {
                s -= h[i][c] * y[c];
            }
            y[i] = s / h[i][i];
        }
        // x += M (V y): the preconditioner is linear, so the preconditioned basis need not
        // be kept (half the memory of the cycle)
        let mut u = vec![0.0; n];
        for (yi, vi) in y.iter().zip(&v) {
            for (ul, vl) in u.iter_mut().zip(vi) {
                *ul += yi * vl;
            }
        }
        for (xl, zl) in x.iter_mut().zip(precondition(&u)) {
            *xl += zl;
        }
        if used == 0 {
            break;
        }
    }
    let residual = residual_of(apply, &x, b);
    if residual.is_nan() || residual > tol.max(accept) || x.iter().any(|v| !v.is_finite()) {
        return Err(failure(what, total, residual, tol.max(accept)));
    }
    Ok((
        x,
        Convergence {
            iterations: total,
            residual,
        },
    ))
}
