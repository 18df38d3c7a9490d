//! One simulation step of the 6PUS-UPU hybrid loop, and the whole default scenario (8.5 s).

#![allow(missing_docs, clippy::expect_used, clippy::unwrap_used)] // a benchmark may stop on a broken fixture

use criterion::{Criterion, criterion_group, criterion_main};
use robot_6pus_upu::config::Config;
use robot_6pus_upu::control::ForceLaw;
use robot_6pus_upu::sim::Simulation;
use std::hint::black_box;

const PAPER: &str = fuzzy_core::io::yaml::PAPER_TABLE1;

fn robot(c: &mut Criterion) {
    let cfg = Config::default_config().unwrap();
    let engine = fuzzy_core::Engine::from_yaml_str(PAPER).unwrap();
    let mut group = c.benchmark_group("robot");
    for law in [ForceLaw::Pi, ForceLaw::FuzzyPi] {
        let mut sim = Simulation::new(&cfg, law, true, 1, Some(&engine)).unwrap();
        let mut n = 0usize;
        group.bench_function(format!("step/{law:?}"), |b| {
            b.iter(|| {
                n += 1;
                if n % 15_000 == 0 {
                    sim = Simulation::new(&cfg, law, true, 1, Some(&engine)).unwrap();
                }
                black_box(sim.step().unwrap())
            })
        });
    }
    group.sample_size(10);
    group.bench_function("scenario/fuzzy_pi_clean_8.5s", |b| {
        b.iter(|| {
            black_box(
                Simulation::new(&cfg, ForceLaw::FuzzyPi, false, 1, Some(&engine))
                    .unwrap()
                    .run()
                    .unwrap()
                    .len(),
            )
        })
    });
    group.finish();
}

criterion_group!(benches, robot);
criterion_main!(benches);
