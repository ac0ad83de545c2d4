//! polynomial interpolation in $\gamma = c/a$ through the interior Chebyshev points of the
//! second kind, $\gamma_k = \tfrac12(1 + \cos(k\pi/n))$, $k = 1..n-1$: neither end is a node
//! (the slip solvers take $0 < c/a < 1$ only), doubling $n$ keeps every node (a refinement
//! reuses its solves), and the interpolant of degree $n - 2$ is evaluated by the barycentric
//! formula with the weights $w_k = (-1)^k\sin^2(k\pi/n)$ ($\propto 1/U_{n-1}'$ at the nodes) and
//! then held as a Chebyshev series on $[0, 1]$ (exact: its values at $n - 1$ Lobatto points).

use std::f64::consts::PI;

use crate::transform::ChebSeries;

/// the nodes $\gamma_k$, $k = 1..n-1$, decreasing.
pub(crate) fn interior_nodes(n: usize) -> Vec<f64> {
    (1..n)
        .map(|k| 0.5 * (1.0 + (PI * k as f64 / n as f64).cos()))
        .collect()
}

/// the interpolant of `values` at [`interior_nodes`]`(n)` as a Chebyshev series on $[0, 1]$.
pub(crate) fn interpolant(n: usize, values: &[f64]) -> ChebSeries {
    debug_assert_eq!(values.len(), n - 1);
    let nodes = interior_nodes(n);
    let weights: Vec<f64> = (1..n)
        .map(|k| {
            let s = (PI * k as f64 / n as f64).sin();
            if k % 2 == 0 {
                s * s
            } else {
                -s * s
            }
        })
        .collect();
    let at = |x: f64| -> f64 {
        let (mut num, mut den) = (0.0, 0.0);
        for ((&xk, &wk), &fk) in nodes.iter().zip(&weights).zip(values) {
            let d = x - xk;
            if d == 0.0 {
                return fk;
            }
            num += wk * fk / d;
            den += wk / d;
        }
        num / den
    };
    let degree = (n - 2).max(1);
    let lobatto = ChebSeries::lobatto_points(0.0, 1.0, degree);
    let v: Vec<f64> = lobatto.iter().map(|&x| at(x)).collect();
    ChebSeries::from_lobatto_values(0.0, 1.0, &v)
}

/// a bound of the Lebesgue constant of the interpolation (how much node errors can grow
/// between the nodes): $\tfrac2\pi\ln n + 2$.
pub(crate) fn lebesgue_bound(n: usize) -> f64 {
    2.0 / PI * (n as f64).ln() + 2.0
}

#[cfg(test)]
mod tests {
    use super::*;

    /// a polynomial of degree $n - 2$ is reproduced to rounding, and the nodes nest.
    #[test]
    fn reproduces_polynomials_and_nests() {
        for n in [4, 8, 16, 32] {
            let p = |x: f64| {
                (0..n - 1)
                    .map(|j| (0.3 * j as f64 - 1.0) * x.powi(j as i32))
                    .sum::<f64>()
            };
            let v: Vec<f64> = interior_nodes(n).iter().map(|&x| p(x)).collect();
            let s = interpolant(n, &v);
            let worst = (0..=50)
                .map(|i| {
                    let x = i as f64 / 50.0;
                    (s.eval(x) - p(x)).abs()
                })
                .fold(0.0, f64::max);
            assert!(worst < 1e-11, "n {n}: max abs difference {worst:.1e}");
        }
        let (a, b) = (interior_nodes(8), interior_nodes(16));
        for (k, x) in a.iter().enumerate() {
            assert!((b[2 * k + 1] - x).abs() < 1e-15);
        }
    }
}
