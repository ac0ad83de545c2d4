//! what the normal problem costs: the kernel transform, one solve, and the whole of Tables 1
//! and 2 (20 solves with C1-C3), single-threaded. A cold solve is the free function (a fresh
//! transform cache); a warm one goes through a `Solver` that holds the transform.

use coated_contact::Accuracy;
use std::hint::black_box;

use coated_contact::kernels::LayeredBody;
use coated_contact::normal::solve_normal;
use coated_contact::normal::Method;
use coated_contact::reproduction::normal_table;
use coated_contact::transform::CosineTransform;
use coated_contact::{CoatedHalfSpace, Solver};
use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};

fn transform(c: &mut Criterion) {
    let body = LayeredBody::new(&CoatedHalfSpace::new(2.0, 0.3, 0.28).unwrap());
    let mut g = c.benchmark_group("kernel_transform");
    for lam in [1.0, 5.0, 20.0] {
        g.bench_with_input(BenchmarkId::from_parameter(lam), &lam, |b, &lam| {
            b.iter(|| CosineTransform::new(|x| body.normal(x), black_box(2.0 * lam)))
        });
    }
    g.finish();
}

fn one_solve(c: &mut Criterion) {
    let m = CoatedHalfSpace::new(2.0, 0.3, 0.28).unwrap();
    // cold: the kernel transform is rebuilt every time (the cost of a first solve)
    let mut g = c.benchmark_group("normal_solve_cold");
    for lam in [0.2, 1.0, 5.0, 20.0] {
        g.bench_with_input(BenchmarkId::from_parameter(lam), &lam, |b, &lam| {
            b.iter(|| solve_normal(m, black_box(lam), &Accuracy::default()).unwrap())
        });
    }
    g.finish();
    // warm: a solver holds the pair's transform (the cost of every further a/H)
    let mut g = c.benchmark_group("normal_solve_warm");
    let solver = Solver::new(Accuracy::default());
    for lam in [0.2, 1.0, 5.0, 20.0] {
        g.bench_with_input(BenchmarkId::from_parameter(lam), &lam, |b, &lam| {
            b.iter(|| solver.normal(m, black_box(lam), Method::Nystrom).unwrap())
        });
    }
    g.finish();
}

fn tables(c: &mut Criterion) {
    c.bench_function("tables_1_and_2", |b| {
        b.iter(|| {
            let o = Accuracy::default();
            black_box(normal_table("table1", &o).unwrap());
            black_box(normal_table("table2", &o).unwrap());
        })
    });
}

criterion_group!(benches, transform, one_solve, tables);
criterion_main!(benches);
