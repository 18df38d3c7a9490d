//! `Controller::update` allocates nothing, for every controller of the crate.

#![allow(clippy::unwrap_used, clippy::expect_used)]

use fuzzy_pi::{Controller, Form, FuzzyPi, FuzzyPiConfig, Limits, Pi, Pid, PidGains};
use stats_alloc::{INSTRUMENTED_SYSTEM, Region, StatsAlloc};
use std::alloc::System;

#[global_allocator]
static GLOBAL: &StatsAlloc<System> = &INSTRUMENTED_SYSTEM;

fn updates_allocate_nothing() {
    let engine = fuzzy_core::Engine::from_yaml_str(fuzzy_core::io::yaml::PAPER_TABLE1).unwrap();
    let limits = Limits::new(-5.0, 5.0).unwrap();
    let mut controllers: Vec<Box<dyn Controller>> = vec![
        Box::new(
            FuzzyPi::new(
                engine.clone(),
                FuzzyPiConfig {
                    limits,
                    ec_filter: Some(0.005),
                    ..FuzzyPiConfig::paper_table3(1e-3)
                },
            )
            .unwrap(),
        ),
        Box::new(
            FuzzyPi::new(
                engine.clone(),
                FuzzyPiConfig {
                    form: Form::Positional {
                        k_fp: 0.65,
                        k_fi: 5.7,
                    },
                    ..FuzzyPiConfig::paper_table3(1e-3)
                },
            )
            .unwrap(),
        ),
        Box::new(
            FuzzyPi::new(
                engine
                    .with_defuzzifier("centroid-trapezoid:1001".parse().unwrap())
                    .unwrap(),
                FuzzyPiConfig::paper_table3(1e-3),
            )
            .unwrap(),
        ),
        Box::new(Pi::new(0.65, 5.7, 1e-3, limits).unwrap()),
        Box::new(Pid::new(PidGains::PAPER_TABLE3_POSITION, 5e-4, limits).unwrap()),
    ];
    let region = Region::new(GLOBAL);
    for c in &mut controllers {
        for k in 0..500 {
            let y = (k as f64 * 0.01).sin() * 3.0;
            let _ = c.update(1.0, y);
        }
        let _ = c.update(f64::NAN, 0.0); // errors allocate nothing either
        c.reset();
    }
    let change = region.change();
    assert_eq!(change.allocations + change.reallocations, 0);
}

/// No test harness (`harness = false`): the counter is global, and libtest's own threads (which
/// print each test's name while it starts) would be counted too.
fn main() {
    updates_allocate_nothing();
    println!("updates_allocate_nothing ... ok");
}
