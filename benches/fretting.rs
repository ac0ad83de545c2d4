//! fretting costs (issue 14): one loop (both branches, 200 points) and the energy per cycle at 50
//! amplitudes, each from a built loading curve of the hard coating at a/H = 5, with and without
//! the error estimates; and, for scale, building the curve (the slip solves) in each
//! approximation. Targets: a loop under 20 ms, 50 energies under 100 ms.

use std::hint::black_box;

use coated_contact::fretting::LoadingCurve;
use coated_contact::slip::Approximation;
use coated_contact::{Accuracy, CoatedHalfSpace, Solver};
use criterion::{criterion_group, criterion_main, Criterion};

fn cycles(c: &mut Criterion) {
    let m = CoatedHalfSpace::new(2.0, 0.3, 0.28).unwrap();
    let solver = Solver::new(Accuracy::default());
    for ap in [Approximation::Soft, Approximation::Stiff] {
        let curve = LoadingCurve::new(&solver, m, 5.0, ap).unwrap();
        let mut g = c.benchmark_group(format!("fretting_{}_aH5", ap.name()));
        g.bench_function("loop_200_points", |b| {
            b.iter(|| black_box(curve.cycle(black_box(0.6)).unwrap().branches(100)))
        });
        let amplitudes: Vec<f64> = (1..=50).map(|k| 0.0198 * k as f64).collect();
        g.bench_function("energy_50_amplitudes", |b| {
            b.iter(|| {
                amplitudes
                    .iter()
                    .map(|&q| curve.cycle(q).unwrap().energy_per_cycle())
                    .sum::<f64>()
            })
        });
        g.bench_function("outputs_with_estimates_50_amplitudes", |b| {
            b.iter(|| {
                amplitudes
                    .iter()
                    .map(|&q| curve.cycle(q).unwrap().outputs().unwrap().energy_per_cycle)
                    .sum::<f64>()
            })
        });
        g.sample_size(10);
        g.bench_function("build_curve", |b| {
            b.iter(|| black_box(LoadingCurve::new(&solver, m, 5.0, ap).unwrap()))
        });
        g.finish();
    }
}

criterion_group!(benches, cycles);
criterion_main!(benches);
