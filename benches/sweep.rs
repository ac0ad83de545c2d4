//! what a design sweep costs: normal designs (C1-C3 and the physical outputs of `solve`) of a
//! TiN-like coating on steel over coating thickness and modulus, on 1 and on 2 threads (the
//! scaling), 400 designs a run by default. `COATED_CONTACT_BENCH_DESIGNS=10000` runs the
//! issue's 10^4-design sweep instead (a 100 x 100 grid; minutes per sample on 2 cores).

use std::hint::black_box;

use coated_contact::sweep::{run, Sweep};
use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};

fn sweep_text(side: usize) -> String {
    format!(
        "[bodies]\nsphere_radius = 0.01\n[coating]\n\
         thickness = {{ from = 1e-5, to = 1e-4, steps = {side}, spacing = \"log\" }}\n\
         youngs_modulus = {{ from = 105e9, to = 630e9, steps = {side} }}\npoisson_ratio = 0.25\n\
         [substrate]\nyoungs_modulus = 210e9\npoisson_ratio = 0.3\n[load]\nnormal = 50.0\n"
    )
}

fn normal_sweep(c: &mut Criterion) {
    let designs: usize = std::env::var("COATED_CONTACT_BENCH_DESIGNS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(400);
    let side = (designs as f64).sqrt().round().max(1.0) as usize;
    let sweep = Sweep::parse(&sweep_text(side)).expect("a valid sweep");
    let dir = std::env::temp_dir();
    let mut g = c.benchmark_group(format!("sweep_normal_{}_designs", sweep.len()));
    g.sample_size(10);
    for threads in [1usize, 2] {
        g.bench_with_input(BenchmarkId::new("threads", threads), &threads, |b, &t| {
            b.iter(|| {
                let table = run(black_box(&sweep), Some(t), &dir, "bench").expect("the sweep runs");
                assert_eq!(table.failures(), 0);
                table
            })
        });
    }
    g.finish();
}

criterion_group!(benches, normal_sweep);
criterion_main!(benches);
