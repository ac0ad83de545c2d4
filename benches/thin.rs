//! what the thin-layer solvers cost against a/H, fast beside dense (dense only where it
//! finishes in seconds): the far transform, the fast normal and tangential solves (transform
//! included), single-threaded. Memory is reported by `examples/thin_memory.rs`.

use coated_contact::Accuracy;
use std::hint::black_box;

use coated_contact::kernels::complex::{BodyKernel, Response};
use coated_contact::kernels::LayeredBody;
use coated_contact::normal::solve_normal;
use coated_contact::tangential::solve_tangential;
use coated_contact::thin::{
    solve_normal_fast, solve_tangential_fast, FastOptions, TangentialTransforms, WideTransform,
};
use coated_contact::CoatedHalfSpace;
use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};

fn pair() -> CoatedHalfSpace {
    CoatedHalfSpace::rigid_substrate(0.3).unwrap()
}

fn normal(c: &mut Criterion) {
    let m = pair();
    let body = LayeredBody::new(&m);
    let mut g = c.benchmark_group("thin_normal_fast");
    g.sample_size(10);
    for lam in [30.0, 100.0, 1e3, 1e4] {
        g.bench_with_input(BenchmarkId::from_parameter(lam), &lam, |b, &lam| {
            b.iter(|| {
                let t = WideTransform::new(&BodyKernel::new(&body, Response::Normal), 2.0 * lam)
                    .unwrap();
                solve_normal_fast(&t, black_box(lam), &FastOptions::default()).unwrap()
            })
        });
    }
    g.finish();
    let mut g = c.benchmark_group("thin_normal_dense");
    g.sample_size(10);
    for lam in [30.0, 100.0, 200.0] {
        g.bench_with_input(BenchmarkId::from_parameter(lam), &lam, |b, &lam| {
            b.iter(|| {
                solve_normal(m, black_box(lam), &Accuracy::default()).unwrap()
            })
        });
    }
    g.finish();
}

fn tangential(c: &mut Criterion) {
    let m = pair();
    let body = LayeredBody::new(&m);
    let mut g = c.benchmark_group("thin_tangential_fast");
    g.sample_size(10);
    for lam in [30.0, 100.0, 1e3, 1e4] {
        g.bench_with_input(BenchmarkId::from_parameter(lam), &lam, |b, &lam| {
            b.iter(|| {
                let fl = WideTransform::new(
                    &BodyKernel::new(&body, Response::Longitudinal),
                    2.0 * lam,
                )
                .unwrap();
                let ft =
                    WideTransform::new(&BodyKernel::new(&body, Response::Transverse), 2.0 * lam)
                        .unwrap();
                let tr = TangentialTransforms {
                    longitudinal: &fl,
                    transverse: &ft,
                };
                solve_tangential_fast(&tr, m.nu1, black_box(lam), &FastOptions::default())
                    .unwrap()
            })
        });
    }
    g.finish();
    let mut g = c.benchmark_group("thin_tangential_dense");
    g.sample_size(10);
    for lam in [30.0, 100.0] {
        g.bench_with_input(BenchmarkId::from_parameter(lam), &lam, |b, &lam| {
            b.iter(|| {
                solve_tangential(m, black_box(lam), &Accuracy::default()).unwrap()
            })
        });
    }
    g.finish();
}

criterion_group!(benches, normal, tangential);
criterion_main!(benches);
