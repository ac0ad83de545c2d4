//! the large-x transform (`transform::far`): the rotated contour beyond X0 against the full
//! Chebyshev table, against direct adaptive quadrature, and against the asymptotic series
//! $F(x) \sim -K'(0)/x^2 + K'''(0)/x^4$; the junction check for every kind of pair.

use coated_contact::kernels::complex::{AnalyticKernel, BodyKernel, Response};
use coated_contact::kernels::LayeredBody;
use coated_contact::transform::far::{far_tail, WideTransform, X0};
use coated_contact::transform::{direct, CosineTransform};
use coated_contact::CoatedHalfSpace;
use num_complex::Complex64;

fn pairs() -> Vec<CoatedHalfSpace> {
    vec![
        CoatedHalfSpace::rigid_substrate(0.3).unwrap(),
        CoatedHalfSpace::rigid_substrate(0.49).unwrap(),
        CoatedHalfSpace::new(1e-3, 0.3, 0.3).unwrap(),
        CoatedHalfSpace::new(0.33, 0.33, 0.28).unwrap(),
        CoatedHalfSpace::new(2.0, 0.3, 0.28).unwrap(),
        CoatedHalfSpace::new(1e3, 0.3, 0.3).unwrap(),
        CoatedHalfSpace::new(1e3, 0.0, 0.45).unwrap(),
    ]
}

const RESPONSES: [Response; 3] = [
    Response::Normal,
    Response::Longitudinal,
    Response::Transverse,
];

/// up to x = 400 the full table exists: F, F', F1, F2 of both routes agree to 1e-13 of the
/// scale max(1, |F(0)|) (F2 relative to max(1, |F2|) as it grows linearly).
#[test]
fn far_route_matches_the_full_table() {
    let mut worst = [0.0f64; 4];
    for m in pairs() {
        let body = LayeredBody::new(&m);
        for which in RESPONSES {
            let k = BodyKernel::new(&body, which);
            let wide = WideTransform::new(&k, 400.0).unwrap();
            let full = CosineTransform::new(|b| k.value(b), 400.0);
            let (angle, junction) = wide.junction().unwrap();
            let scale = full.value(0.0).abs().max(1.0);
            let mut x = 0.9 * X0;
            let mut local = [0.0f64; 4];
            while x < 400.0 {
                let d = [
                    (wide.value(x) - full.value(x)).abs() / scale,
                    (wide.derivative(x) - full.derivative(x)).abs() / scale,
                    (wide.first_integral(x) - full.first_integral(x)).abs() / scale,
                    (wide.second_integral(x) - full.second_integral(x)).abs()
                        / full.second_integral(x).abs().max(scale),
                ];
                for i in 0..4 {
                    local[i] = local[i].max(d[i]);
                }
                x *= 1.013;
            }
            println!(
                "{m:?} {which:?}: angle {:.1} deg, junction {junction:.1e}, tail {:.1e}, \
                 max diff F {:.1e} F' {:.1e} F1 {:.1e} F2 {:.1e}",
                angle.to_degrees(),
                far_tail(&wide),
                local[0],
                local[1],
                local[2],
                local[3]
            );
            for i in 0..4 {
                worst[i] = worst[i].max(local[i]);
            }
        }
    }
    println!("worst: {worst:?}");
    assert!(worst.iter().all(|&w| w < 1e-13), "{worst:?}");
}

/// $K^{(n)}(0)$ by Cauchy's integral on the circle $|\beta| = 0.05$ (trapezoid rule, 128 points:
/// spectrally accurate while no pole lies inside; at $\Gamma = 2$ one lies inside $|\beta| = 0.3$).
fn derivative_at_zero(k: &dyn AnalyticKernel, n: i32) -> f64 {
    let (r, pts) = (0.05, 128);
    let mut s = Complex64::new(0.0, 0.0);
    for j in 0..pts {
        let th = 2.0 * std::f64::consts::PI * j as f64 / pts as f64;
        let z = Complex64::from_polar(r, th);
        s += k.complex(z) * Complex64::from_polar(1.0, -(n as f64) * th);
    }
    let fact: f64 = (1..=n).map(|i| i as f64).product();
    (s / pts as f64).re * fact / r.powi(n)
}

/// at large x the far route is the asymptotic series $-K'(0)/x^2 + K'''(0)/x^4 - K^{(5)}(0)/x^6$
/// (the next term is below 1e-11 relative from x = 2000): agreement to 1e-10 relative
/// over 2000 .. 20000 (the rounding of the contour sum is about $\varepsilon x |K(0)|/|F|$).
#[test]
fn far_route_is_the_asymptotic_series_at_large_x() {
    for m in [
        CoatedHalfSpace::rigid_substrate(0.3).unwrap(),
        CoatedHalfSpace::new(2.0, 0.3, 0.28).unwrap(),
        CoatedHalfSpace::new(0.33, 0.33, 0.28).unwrap(),
    ] {
        let body = LayeredBody::new(&m);
        for which in RESPONSES {
            let k = BodyKernel::new(&body, which);
            let (k1, k3, k5) = (
                derivative_at_zero(&k, 1),
                derivative_at_zero(&k, 3),
                derivative_at_zero(&k, 5),
            );
            let wide = WideTransform::new(&k, 2e4).unwrap();
            let mut worst = 0.0f64;
            let mut x = 2000.0;
            while x <= 2e4 {
                let asym = -k1 / (x * x) + k3 / x.powi(4) - k5 / x.powi(6);
                worst = worst.max((wide.value(x) - asym).abs() / asym.abs());
                x *= 1.1;
            }
            println!(
                "{m:?} {which:?}: K'(0) = {k1:.6}, K'''(0) = {k3:.4}, max rel diff {worst:.1e}"
            );
            assert!(worst < 1e-10, "{m:?} {which:?}: {worst:.1e}");
        }
    }
}

/// against adaptive quadrature (`transform::direct`, an independent route) at moderate x
/// beyond X0: agreement to 1e-13 of the scale.
#[test]
fn far_route_matches_direct_quadrature() {
    let mut worst = 0.0f64;
    for m in pairs() {
        let body = LayeredBody::new(&m);
        let k = BodyKernel::new(&body, Response::Normal);
        let wide = WideTransform::new(&k, 300.0).unwrap();
        let scale = wide.value(0.0).abs().max(1.0);
        for &x in &[33.0, 47.5, 80.3, 129.0, 250.0] {
            let (d, _) = direct(|b| k.value(b), x, 1e-16);
            worst = worst.max((wide.value(x) - d).abs() / scale);
        }
    }
    println!("max difference from direct quadrature {worst:.1e} of the scale");
    assert!(worst < 1e-13, "{worst:.1e}");
}
