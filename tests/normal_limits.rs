//! the normal-contact solution against its closed-form limits: Hertz (a/H = 0, homogeneous
//! pair), the Winkler thin layer on a rigid base, and the substrate's Hertz contact for a
//! vanishing layer; and the pressure against the load it must carry.

use coated_contact::limits::{hertz, thin_layer};
use coated_contact::normal::solve_normal;
use coated_contact::Accuracy;
use coated_contact::CoatedHalfSpace;

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

#[test]
fn zero_a_over_h_is_hertz_to_1e_12() {
    let (c1, c2, c3) = hertz::coefficients();
    for m in [
        CoatedHalfSpace::rigid_substrate(0.3).unwrap(),
        CoatedHalfSpace::new(2.0, 0.3, 0.28).unwrap(),
        CoatedHalfSpace::new(1e3, 0.49, 0.0).unwrap(),
    ] {
        let s = solve_normal(m, 0.0, &Accuracy::default()).unwrap();
        let worst = rel(s.c1, c1).max(rel(s.c2, c2)).max(rel(s.c3, c3));
        assert!(worst < 1e-12, "{m:?}: max rel diff {worst:.2e}");
        for k in 0..=20 {
            let r = k as f64 / 21.0;
            assert!(
                (s.pressure(r) - hertz::pressure(r)).abs() < 1e-12,
                "pressure at {r}"
            );
        }
    }
}

#[test]
fn homogeneous_pair_is_hertz_at_every_a_over_h() {
    let (c1, c2, c3) = hertz::coefficients();
    for nu in [0.0, 0.28, 0.45] {
        let m = CoatedHalfSpace::homogeneous(nu).unwrap();
        for lam in [0.2, 1.0, 5.0, 20.0] {
            let s = solve_normal(m, lam, &Accuracy::default()).unwrap();
            let worst = rel(s.c1, c1).max(rel(s.c2, c2)).max(rel(s.c3, c3));
            assert!(worst < 1e-10, "nu {nu} a/H {lam}: max rel diff {worst:.2e}");
        }
    }
}

#[test]
fn nearly_homogeneous_pair_stays_close_to_hertz() {
    // a pair one part in 1e6 away from homogeneous moves the coefficients by O(1e-6): the
    // layered machinery (transform, Nystrom) is exercised, unlike the exactly homogeneous case
    let (c1, _, c3) = hertz::coefficients();
    let m = CoatedHalfSpace::new(1.0 + 1e-6, 0.3, 0.3).unwrap();
    let s = solve_normal(m, 3.0, &Accuracy::default()).unwrap();
    assert!(rel(s.c1, c1) < 1e-5 && rel(s.c1, c1) > 1e-9, "C1 {}", s.c1);
    assert!(rel(s.c3, c3) < 1e-5, "C3 {}", s.c3);
}

#[test]
fn rigid_base_tends_to_the_winkler_thin_layer() {
    // C1 -> 1/2, C3 -> 2, C2 a/H -> 2(1 - 2 nu1)/(1 - nu1)^2; the deviation of C1 shrinks like
    // (H/a)^p with p between 1 and 2 (bonded-layer edge zone of width ~H: derived order H/a
    // for integrated quantities, observed ~1.1 over 5..40)
    let nu1 = 0.3;
    let m = CoatedHalfSpace::rigid_substrate(nu1).unwrap();
    let mut prev: Option<(f64, f64, f64)> = None;
    for lam in [5.0, 10.0, 20.0, 40.0] {
        let s = solve_normal(m, lam, &Accuracy::default()).unwrap();
        let (w1, w2, w3) = thin_layer::winkler_coefficients(nu1, lam);
        let e = (s.c1 - w1, s.c2 / w2 - 1.0, w3 - s.c3);
        println!(
            "a/H {lam}: C1-1/2 {:.3e}, C2/C2w-1 {:.3e}, 2-C3 {:.3e}",
            e.0, e.1, e.2
        );
        assert!(e.0 > 0.0 && e.2 > 0.0, "approach from the Hertz side");
        if let Some(p) = prev {
            for (now, before) in [(e.0, p.0), (e.1.abs(), p.1.abs()), (e.2, p.2)] {
                let rate = (before / now).log2();
                assert!(rate > 0.8 && rate < 2.2, "a/H {lam}: rate {rate:.2}");
            }
        }
        prev = Some(e);
    }
    let e = prev.unwrap();
    assert!(e.0 < 0.01 && e.1.abs() < 0.1 && e.2 < 0.05);
}

#[test]
fn stiff_substrate_pair_tends_to_the_substrate_hertz_contact() {
    // Gamma > 0 and growing a/H: the layer vanishes relative to a and the pair responds like
    // the substrate: C1 -> 1, C2 -> (3 pi/8) Gamma (1 - nu0)/(1 - nu1), C3 -> 3/2
    for (g, n1, n0) in [(0.33, 0.33, 0.28), (2.0, 0.3, 0.28)] {
        let m = CoatedHalfSpace::new(g, n1, n0).unwrap();
        let (h1, h2, h3) = hertz::substrate_coefficients(g, n1, n0);
        let mut prev = f64::INFINITY;
        for lam in [5.0, 20.0, 80.0] {
            let s = solve_normal(m, lam, &Accuracy::default()).unwrap();
            let d = rel(s.c1, h1).max(rel(s.c2, h2)).max(rel(s.c3, h3));
            println!("Gamma {g} a/H {lam}: max rel deviation from substrate Hertz {d:.3e}");
            assert!(d < prev, "deviation must shrink");
            prev = d;
        }
        assert!(prev < 0.1);
    }
}

#[test]
fn pressure_integrates_back_to_the_load_and_peaks_at_c3() {
    // int_0^1 p(rho) 2 rho d rho = 1 in units of the mean pressure, by adaptive quadrature
    // (crate quadrature) of the returned pressure: a route independent of the Gauss sums
    for (m, lam) in [
        (CoatedHalfSpace::rigid_substrate(0.3).unwrap(), 3.0),
        (CoatedHalfSpace::new(2.0, 0.3, 0.28).unwrap(), 5.0),
        (CoatedHalfSpace::new(0.33, 0.33, 0.28).unwrap(), 1.0),
    ] {
        let s = solve_normal(m, lam, &Accuracy::default()).unwrap();
        let load: f64 = (0..8)
            .map(|k| {
                let (a, b) = (k as f64 / 8.0, (k + 1) as f64 / 8.0);
                quadrature::integrate(|r| 2.0 * r * s.pressure(r), a, b, 1e-14).integral
            })
            .sum();
        assert!((load - 1.0).abs() < 1e-10, "{m:?} a/H {lam}: load {load}");
        let grid_max = (0..200)
            .map(|k| s.pressure(k as f64 / 200.0))
            .fold(0.0, f64::max);
        assert!(s.c3 >= grid_max - 1e-12 && s.c3 - grid_max < 1e-6);
        assert!((s.pressure(s.peak_location) - s.c3).abs() < 1e-12);
    }
}
