//! One `FuzzyPi::update` (paper engine, exact centroid and Octave's 1001 points), one PI update,
//! and Lyapunov solves of the loop orders that occur.

#![allow(missing_docs, clippy::expect_used, clippy::unwrap_used)] // a benchmark may stop on a broken fixture

use criterion::{Criterion, criterion_group, criterion_main};
use fuzzy_core::Engine;
use fuzzy_pi::{Controller, FuzzyPi, FuzzyPiConfig, Limits, Pi, StateSpace, lyapunov, stability};
use nalgebra::DMatrix;
use std::hint::black_box;

const PAPER: &str = fuzzy_core::io::yaml::PAPER_TABLE1;

fn controllers(c: &mut Criterion) {
    let mut group = c.benchmark_group("controller_update");
    let ys = benches::points(1024, -2.0, 2.0);
    for spec in ["centroid", "centroid-trapezoid:1001"] {
        let engine = Engine::from_yaml_str(PAPER)
            .unwrap()
            .with_defuzzifier(spec.parse().unwrap())
            .unwrap();
        let mut fz = FuzzyPi::new(engine, FuzzyPiConfig::paper_table3(1e-3)).unwrap();
        let mut i = 0usize;
        group.bench_function(format!("fuzzy_pi/{spec}"), |b| {
            b.iter(|| {
                let p = ys[i & 1023];
                i = i.wrapping_add(1);
                black_box(fz.update(black_box(p[0]), black_box(p[1])).unwrap())
            })
        });
    }
    let mut pi = Pi::new(0.65, 5.7, 1e-3, Limits::new(-10.0, 10.0).unwrap()).unwrap();
    let mut i = 0usize;
    group.bench_function("pi", |b| {
        b.iter(|| {
            let p = ys[i & 1023];
            i = i.wrapping_add(1);
            black_box(pi.update(black_box(p[0]), black_box(p[1])).unwrap())
        })
    });
    group.finish();
}

fn lyapunov_solves(c: &mut Criterion) {
    let mut group = c.benchmark_group("lyapunov");
    let plant = StateSpace::first_order(0.05, 1.0).unwrap();
    let phi3 = stability::closed_loop(
        &plant,
        80.3,
        0.1365,
        stability::LoopForm::Pi,
        stability::Time::Discrete { ts: 1e-3 },
    )
    .unwrap();
    group.bench_function("discrete_order3", |b| {
        b.iter(|| {
            black_box(lyapunov::discrete(black_box(&phi3), &DMatrix::identity(3, 3)).unwrap())
        })
    });
    let a6 = DMatrix::from_fn(6, 6, |i, j| {
        if i == j {
            -1.0 - i as f64
        } else {
            0.1 * ((i * 7 + j * 3) % 5) as f64 - 0.2
        }
    });
    group.bench_function("continuous_order6", |b| {
        b.iter(|| {
            black_box(lyapunov::continuous(black_box(&a6), &DMatrix::identity(6, 6)).unwrap())
        })
    });
    group.bench_function("analyse_sampled_order1", |b| {
        b.iter(|| {
            black_box(
                stability::analyse(
                    &plant,
                    black_box(80.3),
                    0.1365,
                    stability::LoopForm::Pi,
                    stability::Time::Discrete { ts: 1e-3 },
                )
                .unwrap(),
            )
        })
    });
    group.finish();
}

criterion_group!(benches, controllers, lyapunov_solves);
criterion_main!(benches);
