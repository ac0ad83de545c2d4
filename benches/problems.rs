//! tangential and micro-slip costs: one no-slip solve, the whole of Table 3 (40 solves), one
//! slip solve in each approximation, Tables 4-6 (24 A + 24 B solves), and the whole paper
//! (every table and figure of `reproduce_all`, written to a temporary directory).

use coated_contact::Accuracy;
use std::hint::black_box;

use coated_contact::reproduction::{
    accuracy_replot, figure2, figure3, figure4, figure5, figure6, figure7, figure8, normal_table,
    slip_table, tangential_table,
};
use coated_contact::slip::{Approximation, SlipProblem};
use coated_contact::tangential::solve_tangential;
use coated_contact::CoatedHalfSpace;
use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};

fn tangential(c: &mut Criterion) {
    let m = CoatedHalfSpace::new(2.0, 0.3, 0.28).unwrap();
    let mut g = c.benchmark_group("tangential_solve_cold");
    g.sample_size(10);
    for lam in [1.0, 5.0] {
        g.bench_with_input(BenchmarkId::from_parameter(lam), &lam, |b, &lam| {
            b.iter(|| solve_tangential(m, black_box(lam), &Accuracy::default()).unwrap())
        });
    }
    g.finish();
    c.bench_function("table_3", |b| {
        b.iter(|| black_box(tangential_table(&Accuracy::default()).unwrap()))
    });
}

fn slip(c: &mut Criterion) {
    let m = CoatedHalfSpace::new(2.0, 0.3, 0.28).unwrap();
    let p = SlipProblem::new(m, 5.0, &Accuracy::default()).unwrap();
    let mut g = c.benchmark_group("slip_solve_c0.5_aH5");
    g.sample_size(10);
    for ap in [Approximation::Soft, Approximation::Stiff] {
        g.bench_function(ap.name(), |b| {
            b.iter(|| p.solve(black_box(0.5), ap).unwrap())
        });
    }
    g.finish();
    c.bench_function("tables_4_to_6", |b| {
        b.iter(|| {
            for t in ["table4", "table5", "table6"] {
                black_box(slip_table(t, &Accuracy::default()).unwrap());
            }
        })
    });
}

fn whole_paper(c: &mut Criterion) {
    let out = std::env::temp_dir().join("coated-contact-bench");
    std::fs::create_dir_all(&out).unwrap();
    c.bench_function("whole_paper", |b| {
        b.iter(|| {
            for t in ["table1", "table2"] {
                black_box(normal_table(t, &Accuracy::default()).unwrap());
            }
            black_box(tangential_table(&Accuracy::default()).unwrap());
            for t in ["table4", "table5", "table6"] {
                black_box(slip_table(t, &Accuracy::default()).unwrap());
            }
            for job in [
                figure2,
                figure3,
                figure4,
                figure5,
                figure6,
                figure7,
                figure8,
                accuracy_replot,
            ] {
                black_box(job(&out).unwrap());
            }
        })
    });
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(10);
    targets = tangential, slip, whole_paper
}
criterion_main!(benches);
