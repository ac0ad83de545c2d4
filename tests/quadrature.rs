//! Gauss-Legendre rules integrate polynomials of degree up to 2n - 1 exactly.

use coated_contact::fredholm::nystrom::half_range_rule;
use coated_contact::quadrature::{gauss_legendre, gauss_legendre_on};

#[test]
fn gauss_legendre_is_exact_to_degree_two_n_minus_one() {
    for n in [1usize, 2, 5, 16, 64, 257, 1000] {
        let (x, w) = gauss_legendre(n);
        let mut worst = 0.0f64;
        for k in (0..2 * n).step_by(((2 * n) / 12).max(1)) {
            let q: f64 = x.iter().zip(&w).map(|(x, w)| w * x.powi(k as i32)).sum();
            let exact = if k % 2 == 0 {
                2.0 / (k as f64 + 1.0)
            } else {
                0.0
            };
            worst = worst.max((q - exact).abs());
        }
        // rounding of a sum of n terms of size <= 2: n * eps
        assert!(
            worst < 4.0 * n as f64 * f64::EPSILON,
            "n = {n}: max abs error {worst:.2e}"
        );
        assert!(x.windows(2).all(|p| p[0] < p[1]), "nodes ascending");
    }
}

#[test]
fn mapped_and_half_range_rules() {
    let (x, w) = gauss_legendre_on(12, 1.0, 3.0);
    let q: f64 = x.iter().zip(&w).map(|(x, w)| w * x.powi(5)).sum();
    assert!((q - (3f64.powi(6) - 1.0) / 6.0).abs() < 1e-12);
    // even polynomials of degree < 4n on [0, 1]
    let (x, w) = half_range_rule(6);
    for k in [0, 2, 10, 22] {
        let q: f64 = x.iter().zip(&w).map(|(x, w)| w * x.powi(k)).sum();
        assert!((q - 1.0 / (k as f64 + 1.0)).abs() < 1e-14, "degree {k}");
    }
}
