//! what a pair costs: one normal solve of a dissimilar pair beside the identical pair's (both
//! cold), an indentation curve of 20 loads, and a fit of a coating's modulus to a 10-point
//! curve.

use std::hint::black_box;

use coated_contact::fit::{fit, loads_at_depths, Unknown};
use coated_contact::kernels::PairCompliance;
use coated_contact::normal::solve_normal;
use coated_contact::scene::indent::indentation_curve;
use coated_contact::scene::parse_scene;
use coated_contact::{Accuracy, CoatedHalfSpace};
use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};

const PAIR: &str = "[body1]\nradius = 0.006\nyoungs_modulus = 210e9\npoisson_ratio = 0.3\n\
[body1.coating]\nthickness = 20e-6\nyoungs_modulus = 400e9\npoisson_ratio = 0.2\n[body2]\n\
flat = true\nyoungs_modulus = 70e9\npoisson_ratio = 0.33\n[body2.coating]\nthickness = 40e-6\n\
youngs_modulus = 20e9\npoisson_ratio = 0.4\n[load]\nnormal = 20.0\n";

const INDENTER: &str = "[body1]\nradius = 10e-6\nrigid = true\n[body2]\nflat = true\n\
youngs_modulus = 130e9\npoisson_ratio = 0.28\n[body2.coating]\nthickness = 0.5e-6\n\
youngs_modulus = 150e9\npoisson_ratio = 0.2\n[load]\nnormal = 1e-3\n";

fn one_solve(c: &mut Criterion) {
    let identical = PairCompliance::identical(&CoatedHalfSpace::new(2.0, 0.3, 0.28).unwrap());
    let (dissimilar, _) = PairCompliance::of(&parse_scene(PAIR).unwrap().pair).unwrap();
    let mut g = c.benchmark_group("pair_normal_solve_cold");
    for lam in [1.0, 5.0] {
        for (name, pair) in [
            ("identical", &identical),
            ("two_coated_bodies", &dissimilar),
        ] {
            g.bench_with_input(BenchmarkId::new(name, lam), &lam, |b, &lam| {
                b.iter(|| solve_normal(pair, black_box(lam), &Accuracy::default()).unwrap())
            });
        }
    }
    g.finish();
}

fn curves(c: &mut Criterion) {
    let s = parse_scene(INDENTER).unwrap();
    let loads: Vec<f64> = (1..=20).map(|k| 0.25e-3 * k as f64).collect();
    c.bench_function("indentation_curve_20_loads", |b| {
        b.iter(|| indentation_curve(&s, black_box(&loads), None).unwrap())
    });
    let depths: Vec<f64> = (1..=10).map(|k| 2e-9 * k as f64).collect();
    let data: Vec<(f64, f64)> = depths
        .iter()
        .copied()
        .zip(loads_at_depths(&s, &depths).unwrap())
        .collect();
    let start =
        parse_scene(&INDENTER.replace("youngs_modulus = 150e9", "youngs_modulus = 105e9")).unwrap();
    let u = Unknown::parse("body2.coating.youngs_modulus", &start).unwrap();
    let mut g = c.benchmark_group("fit");
    g.sample_size(10);
    g.bench_function("coating_modulus_10_points", |b| {
        b.iter(|| fit(&start, &u, black_box(&data), None).unwrap())
    });
    g.finish();
}

criterion_group!(benches, one_solve, curves);
criterion_main!(benches);
