//! helpers shared by the interface-stress tests (normal and tangential load).

#![allow(dead_code)]

use coated_contact::CoatedHalfSpace;

/// the pairs of the figures and the a/H values of the comparisons.
pub fn stress_cases() -> Vec<(CoatedHalfSpace, f64)> {
    let pairs = [
        CoatedHalfSpace::rigid_substrate(0.3).unwrap(),
        CoatedHalfSpace::new(2.0, 0.3, 0.28).unwrap(),
    ];
    let mut v = Vec::new();
    for m in pairs {
        for lam in [0.2, 0.5, 1.0, 2.0, 5.0, 20.0] {
            v.push((m, lam));
        }
    }
    v
}

/// radii: the ends, 1 and pseudo-random points of [0, 1 + 4/lambda].
pub fn radii(lam: f64, seed: u64) -> Vec<f64> {
    let rho_max = 1.0 + 4.0 / lam;
    let mut s = seed;
    let mut r = vec![0.0, 1.0, rho_max];
    for _ in 0..60 {
        s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        r.push(rho_max * (s >> 11) as f64 / (1u64 << 53) as f64);
    }
    r
}

/// largest difference of the components (abs, and relative to the largest |component| of `b`).
pub fn worst_components<const K: usize>(a: &[[f64; K]], b: &[[f64; K]]) -> (f64, f64) {
    let peak = b.iter().flatten().fold(0.0f64, |m, v| m.max(v.abs()));
    let d = a.iter().zip(b).fold(0.0f64, |m, (x, y)| {
        x.iter().zip(y).fold(m, |m, (p, q)| m.max((p - q).abs()))
    });
    (d, d / peak)
}

/// the quadratic $y = e_1 + e_2 x + e_3 x^2$, $x = 1/\lambda$, through three points (two
/// Richardson steps): returns $(e_1, e_2, e_1^{\rm lin})$, the last from the straight line
/// through the two largest $\lambda$ (its distance from $e_1$ is the fit's uncertainty).
pub fn richardson(lams: [f64; 3], y: [f64; 3]) -> (f64, f64, f64) {
    let x = lams.map(|l| 1.0 / l);
    let l = |k: usize, t: f64| {
        (0..3)
            .filter(|&j| j != k)
            .map(|j| (t - x[j]) / (x[k] - x[j]))
            .product::<f64>()
    };
    let e1: f64 = (0..3).map(|k| y[k] * l(k, 0.0)).sum();
    let h = 1e-6;
    let e2: f64 = (0..3)
        .map(|k| y[k] * (l(k, h) - l(k, -h)) / (2.0 * h))
        .sum();
    let lin = y[2] - (y[2] - y[1]) / (x[2] - x[1]) * x[2];
    (e1, e2, lin)
}
