//! tangential tractions: a homogeneous body under a sliding Hertz contact and under Mindlin's
//! no-slip traction against Cerruti's point-force field integrated numerically over the
//! traction (the independent route; Hamilton's 1983 formulas were not used), and the coated
//! body's field against the interface stresses the tangential solver computes.

mod common;

use coated_contact::Accuracy;
use std::f64::consts::PI;

use coated_contact::fields::{FieldRule, Stress, StressField, SurfaceTraction};
use coated_contact::quadrature::gauss_legendre_on;
use coated_contact::tangential::solve_tangential;
use coated_contact::CoatedHalfSpace;

/// Cerruti's field of a unit point force along +x at the surface origin (z into the body),
/// checked symbolically in `docs/derivation/fields.py` (equilibrium, free surface, resultant).
fn cerruti(x: f64, y: f64, z: f64, nu: f64) -> [f64; 6] {
    let r = (x * x + y * y + z * z).sqrt();
    let (r3, r5) = (r * r * r, r.powi(5));
    let rz = r + z;
    let (rz2, rz3) = (rz * rz, rz * rz * rz);
    let a = 1.0 - 2.0 * nu;
    let k = 1.0 / (2.0 * PI);
    [
        k * (-3.0 * x.powi(3) / r5
            + a * (x / r3 - 3.0 * x / (r * rz2)
                + x.powi(3) / (r3 * rz2)
                + 2.0 * x.powi(3) / (r * r * rz3))),
        k * (-3.0 * x * y * y / r5
            + a * (x / r3 - x / (r * rz2)
                + x * y * y / (r3 * rz2)
                + 2.0 * x * y * y / (r * r * rz3))),
        -3.0 * k * x * z * z / r5,
        k * (-3.0 * x * x * y / r5
            + a * (-y / (r * rz2) + x * x * y / (r3 * rz2) + 2.0 * x * x * y / (r * r * rz3))),
        -3.0 * k * x * x * z / r5,
        -3.0 * k * x * y * z / r5,
    ]
}

/// Cerruti's field integrated over an axisymmetric traction q_x(r) on the unit disc, with
/// r = sin(phi) (the density `q_dr(phi)` is q r dr/dphi): (n, 2n) Gauss points.
fn cerruti_integrated(
    x0: f64,
    y0: f64,
    z: f64,
    nu: f64,
    n: usize,
    q_dr: &dyn Fn(f64) -> f64,
) -> [f64; 6] {
    let (phi, wp) = gauss_legendre_on(n, 0.0, 0.5 * PI);
    let (th, wt) = gauss_legendre_on(2 * n, 0.0, 2.0 * PI);
    let mut out = [0.0; 6];
    for (p, w1) in phi.iter().zip(&wp) {
        let r = p.sin();
        let q = q_dr(*p) * w1;
        for (t, w2) in th.iter().zip(&wt) {
            let c = cerruti(x0 - r * t.cos(), y0 - r * t.sin(), z, nu);
            for k in 0..6 {
                out[k] += q * w2 * c[k];
            }
        }
    }
    out
}

fn max_diff(a: &Stress, b: &[f64; 6]) -> f64 {
    a.to_array()
        .iter()
        .zip(b)
        .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()))
}

fn check_against_cerruti(
    name: &str,
    fields: &[(&str, StressField)],
    nu: f64,
    q_dr: &dyn Fn(f64) -> f64,
    scale: f64,
) {
    let mut worst = 0.0f64;
    let mut worst_q = 0.0f64;
    for &z in &[0.25, 0.5, 1.0, 1.8] {
        for &(r, th) in &[
            (0.0, 0.0),
            (0.4, 0.0),
            (0.8, 2.0),
            (1.0, 0.5),
            (1.3, 4.0),
            (2.0, 1.0),
        ] {
            let th: f64 = th;
            let (x, y) = (r * th.cos(), r * th.sin());
            let coarse = cerruti_integrated(x, y, z, nu, 160, q_dr);
            let fine = cerruti_integrated(x, y, z, nu, 240, q_dr);
            let quad = coarse
                .iter()
                .zip(&fine)
                .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
            // the reference's own error, estimated by its refinement, plus rounding
            let allowed = 10.0 * quad + 1e-11 * scale;
            for (route, f) in fields {
                let got = f.stress(x, y, z).unwrap();
                let d = max_diff(&got, &fine);
                assert!(
                    d <= allowed,
                    "{name} [{route}] ({x}, {y}, {z}): got {got:?}\n Cerruti {fine:?}\n max abs diff {d:.2e} > {allowed:.1e} (quadrature {quad:.1e})"
                );
                worst = worst.max(d);
            }
            worst_q = worst_q.max(quad);
        }
    }
    println!("{name}: max abs diff from Cerruti integrated {worst:.2e} (its quadrature change {worst_q:.1e})");
}

#[test]
fn sliding_hertz_on_a_half_space_is_cerruti_integrated() {
    let nu = 0.3;
    let m = CoatedHalfSpace::homogeneous(nu).unwrap();
    // the sliding shear alone: q_x = p (f = 1) over the mean pressure
    let sliding = SurfaceTraction::hertz().with_sliding(1.0).unwrap();
    let shear = coated_contact::fields::SurfaceTraction {
        parts: sliding.parts[1..].to_vec(),
        error_estimate: 0.0,
    };
    let fields = [
        (
            "Copson",
            StressField::new(&m, 0.0, &shear, 3.0, FieldRule::default()).unwrap(),
        ),
        (
            "substrate sums, a/H = 5",
            StressField::new(&m, 5.0, &shear, 3.0, FieldRule::default()).unwrap(),
        ),
    ];
    // q r dr = 1.5 sqrt(1 - r^2) r dr = 1.5 cos^2(phi) sin(phi) dphi
    let q = |p: f64| 1.5 * p.cos() * p.cos() * p.sin();
    check_against_cerruti("sliding Hertz", &fields, nu, &q, 1.5);
}

#[test]
fn mindlin_no_slip_on_a_half_space_is_cerruti_integrated() {
    let nu = 0.3;
    let m = CoatedHalfSpace::homogeneous(nu).unwrap();
    let s = solve_tangential(m, 1.0, &Accuracy::default()).unwrap();
    let t = s.traction();
    let fields = [
        (
            "Copson",
            StressField::new(&m, 0.0, &t, 3.0, FieldRule::default()).unwrap(),
        ),
        (
            "coating + substrate, a/H = 1",
            StressField::new(&m, 1.0, &t, 3.0, FieldRule::default()).unwrap(),
        ),
    ];
    // Mindlin: q_x = 1/(2 sqrt(1 - r^2)) over P_x/(pi a^2); q r dr = sin(phi)/2 dphi
    let q = |p: f64| 0.5 * p.sin();
    check_against_cerruti("Mindlin", &fields, nu, &q, 1.0);
}
