//! what the field module costs: a 200 x 200 map of von Mises over the r-z plane (normal load)
//! and over the x-z plane (normal + tangential), and the indicators of one load case,
//! single-threaded. The traction (the solve) is outside the timing.

use coated_contact::Accuracy;
use std::hint::black_box;

use coated_contact::fields::{indicators, map, FieldRule, IndicatorOptions, Quantity, StressField};
use coated_contact::normal::solve_normal;
use coated_contact::slip::{Approximation, SlipProblem};
use coated_contact::CoatedHalfSpace;
use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};

/// one group of 200 x 200 von Mises maps over x in `x_range`, z in [0, 2], one per traction.
fn map_group(
    c: &mut Criterion,
    name: &str,
    m: &CoatedHalfSpace,
    cases: &[(f64, coated_contact::fields::SurfaceTraction)],
    x_range: (f64, f64),
) {
    let mut g = c.benchmark_group(name);
    g.sample_size(10);
    for (lam, t) in cases {
        g.bench_with_input(BenchmarkId::from_parameter(lam), lam, |b, &lam| {
            b.iter(|| {
                let f = StressField::new(m, black_box(lam), t, 2.0, FieldRule::default()).unwrap();
                map(&f, Quantity::VonMises, x_range, (0.0, 2.0), 200, 200).unwrap()
            })
        });
    }
    g.finish();
}

fn maps(c: &mut Criterion) {
    let m = CoatedHalfSpace::new(2.0, 0.3, 0.28).unwrap();
    let normal: Vec<_> = [1.0, 5.0, 20.0]
        .iter()
        .map(|&lam| {
            let t = solve_normal(m, lam, &Accuracy::default())
                .unwrap()
                .traction();
            (lam, t)
        })
        .collect();
    map_group(c, "map_200x200_normal", &m, &normal, (0.0, 2.0));
    let slip: Vec<_> = [1.0, 5.0]
        .iter()
        .map(|&lam| {
            let p = SlipProblem::new(m, lam, &Accuracy::default()).unwrap();
            (
                lam,
                p.load_case_traction(0.5, Approximation::Soft, 0.3).unwrap(),
            )
        })
        .collect();
    map_group(c, "map_200x200_microslip", &m, &slip, (-2.0, 2.0));
}

fn indicator_cases(c: &mut Criterion) {
    let m = CoatedHalfSpace::new(2.0, 0.3, 0.28).unwrap();
    let mut g = c.benchmark_group("indicators_normal");
    g.sample_size(10);
    for lam in [1.0, 5.0, 20.0] {
        let t = solve_normal(m, lam, &Accuracy::default())
            .unwrap()
            .traction();
        g.bench_with_input(BenchmarkId::from_parameter(lam), &lam, |b, &lam| {
            b.iter(|| indicators(&m, black_box(lam), &t, &IndicatorOptions::default()).unwrap())
        });
    }
    g.finish();
    let mut g = c.benchmark_group("indicators_microslip");
    g.sample_size(10);
    let lam = 2.0;
    let p = SlipProblem::new(m, lam, &Accuracy::default()).unwrap();
    let t = p.load_case_traction(0.5, Approximation::Soft, 0.3).unwrap();
    g.bench_with_input(BenchmarkId::from_parameter(lam), &lam, |b, &lam| {
        b.iter(|| indicators(&m, black_box(lam), &t, &IndicatorOptions::default()).unwrap())
    });
    g.finish();
}

criterion_group!(benches, maps, indicator_cases);
criterion_main!(benches);
