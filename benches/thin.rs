//! what the thin-layer solvers cost against a/H, fast beside dense (dense only where it
//! finishes in seconds): the far transform, the fast normal, tangential and micro-slip solves
//! (transforms included; slip at c/a = 0.5, both approximations), single-threaded. Memory is
//! reported by `examples/thin_memory.rs`.

use coated_contact::Accuracy;
use std::hint::black_box;

use coated_contact::kernels::complex::{BodyKernel, Response};
use coated_contact::kernels::LayeredBody;
use coated_contact::normal::solve_normal;
use coated_contact::slip::{Approximation, SlipProblem};
use coated_contact::tangential::solve_tangential;
use coated_contact::thin::{
    solve_normal_fast, solve_slip_fast, solve_tangential_fast, FastOptions, TangentialTransforms,
    WideTransform,
};
use coated_contact::CoatedHalfSpace;
use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use std::sync::Arc;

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
            b.iter(|| solve_normal(m, black_box(lam), &Accuracy::default()).unwrap())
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
                let fl =
                    WideTransform::new(&BodyKernel::new(&body, Response::Longitudinal), 2.0 * lam)
                        .unwrap();
                let ft =
                    WideTransform::new(&BodyKernel::new(&body, Response::Transverse), 2.0 * lam)
                        .unwrap();
                let tr = TangentialTransforms {
                    longitudinal: &fl,
                    transverse: &ft,
                };
                solve_tangential_fast(&tr, m.nu1, black_box(lam), &FastOptions::default()).unwrap()
            })
        });
    }
    g.finish();
    let mut g = c.benchmark_group("thin_tangential_dense");
    g.sample_size(10);
    for lam in [30.0, 100.0] {
        g.bench_with_input(BenchmarkId::from_parameter(lam), &lam, |b, &lam| {
            b.iter(|| solve_tangential(m, black_box(lam), &Accuracy::default()).unwrap())
        });
    }
    g.finish();
}

fn slip(c: &mut Criterion) {
    let m = pair();
    let body = LayeredBody::new(&m);
    for ap in [Approximation::Stiff, Approximation::Soft] {
        let mut g = c.benchmark_group(format!("thin_slip_fast_{}", ap.name()));
        g.sample_size(10);
        for lam in [100.0, 1e3, 1e4] {
            g.bench_with_input(BenchmarkId::from_parameter(lam), &lam, |b, &lam| {
                b.iter(|| {
                    let t = |r: Response| {
                        Arc::new(WideTransform::new(&BodyKernel::new(&body, r), 2.0 * lam).unwrap())
                    };
                    solve_slip_fast(
                        t(Response::Normal),
                        t(Response::Longitudinal),
                        t(Response::Transverse),
                        m.nu1,
                        black_box(lam),
                        0.5,
                        ap,
                        &FastOptions::default(),
                    )
                    .unwrap()
                })
            });
        }
        g.finish();
        let mut g = c.benchmark_group(format!("thin_slip_dense_{}", ap.name()));
        g.sample_size(10);
        for lam in [30.0, 100.0] {
            g.bench_with_input(BenchmarkId::from_parameter(lam), &lam, |b, &lam| {
                b.iter(|| {
                    SlipProblem::new_dense(m, black_box(lam), &Accuracy::default())
                        .unwrap()
                        .solve(0.5, ap)
                        .unwrap()
                })
            });
        }
        g.finish();
    }
}

criterion_group!(benches, normal, tangential, slip);
criterion_main!(benches);
