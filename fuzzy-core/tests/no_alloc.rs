//! Evaluation allocates nothing once the engine and its scratch exist: counted with a global
//! allocator, over every integration mode and defuzzifier of the paper engine and a few others,
//! one point at a time and as one batch.

#![allow(clippy::unwrap_used, clippy::expect_used)]

mod common;

use stats_alloc::{INSTRUMENTED_SYSTEM, Region, StatsAlloc};
use std::alloc::System;

#[global_allocator]
static GLOBAL: &StatsAlloc<System> = &INSTRUMENTED_SYSTEM;

fn allocations_during(engine: &fuzzy_core::Engine, points: &[Vec<f64>]) -> usize {
    let mut scratch = engine.scratch();
    let mut out = vec![0.0; engine.output_count()];
    // Warm up once (nothing should be lazily allocated, but be fair).
    let _ = engine.evaluate(&points[0], &mut out, &mut scratch);
    let region = Region::new(GLOBAL);
    for p in points {
        let _ = engine.evaluate(p, &mut out, &mut scratch);
    }
    let change = region.change();
    let single = change.allocations + change.reallocations;
    // The batch path over the points the engine accepts (a refused one allocates its
    // message), as columns made beforehand.
    let accepted: Vec<&Vec<f64>> = points
        .iter()
        .filter(|p| engine.evaluate(p, &mut out, &mut scratch).is_ok())
        .collect();
    let columns: Vec<Vec<f64>> = (0..engine.input_count())
        .map(|i| accepted.iter().map(|p| p[i]).collect())
        .collect();
    let inputs: Vec<&[f64]> = columns.iter().map(Vec::as_slice).collect();
    let mut results = vec![vec![0.0; accepted.len()]; engine.output_count()];
    let mut outputs: Vec<&mut [f64]> = results.iter_mut().map(Vec::as_mut_slice).collect();
    let region = Region::new(GLOBAL);
    let done = engine.evaluate_batch(&inputs, &mut outputs, &mut scratch);
    let change = region.change();
    assert!(done.is_ok(), "{done:?}");
    single + change.allocations + change.reallocations
}

/// No test harness (`harness = false`): the counter is global, and libtest's own threads (which
/// print each test's name while it starts) would be counted too.
fn main() {
    paper_engine_in_every_mode();
    other_shapes_and_operators();
    weighted_outputs();
    println!("evaluation_allocates_nothing ... ok");
}

fn paper_engine_in_every_mode() {
    let points: Vec<Vec<f64>> = (0..400)
        .map(|i| {
            let t = i as f64;
            vec![
                -7.0 + 14.0 * ((0.5 + 0.754_877_666 * t) % 1.0),
                -7.0 + 14.0 * ((0.5 + 0.569_840_29 * t) % 1.0),
            ]
        })
        .chain([
            vec![f64::NAN, 0.0],
            vec![0.0, f64::INFINITY],
            vec![1e300, -1e300],
        ])
        .collect();
    for spec in [
        "centroid",
        "centroid-midpoint:100",
        "centroid-midpoint:1000",
        "centroid-trapezoid:1001",
        "centroid-samples:101",
        "bisector",
        "bisector-midpoint:500",
        "som",
        "mom-midpoint:300",
        "lom-trapezoid:301",
    ] {
        let engine = common::paper_engine(spec);
        assert_eq!(allocations_during(&engine, &points), 0, "{spec} allocated");
        let fl = engine.with_firing_threshold(1e-6).unwrap();
        assert_eq!(
            allocations_during(&fl, &points),
            0,
            "{spec} with threshold allocated"
        );
    }
}

fn other_shapes_and_operators() {
    // Triangles (the general envelope walk), bells (quadrature), sum aggregation (per-rule
    // activations), and text rules with or/not/hedges (the small stack machine).
    let yaml = r#"
name: mixed
inputs:
  - name: a
    range: [0, 1]
    terms:
      - { name: lo, type: triangle, a: -0.5, b: 0, c: 0.5 }
      - { name: hi, type: bell, width: 0.3, slope: 2, center: 1 }
  - name: b
    range: [0, 1]
    terms:
      - { name: lo, type: s_shape, start: 0, end: 1 }
      - { name: hi, type: sigmoid, slope: 8, center: 0.5 }
outputs:
  - name: tri
    range: [0, 1]
    terms:
      - { name: lo, type: triangle, a: 0, b: 0.2, c: 0.6 }
      - { name: hi, type: trapezoid, a: 0.4, b: 0.7, c: 0.9, d: 1 }
  - name: bell
    range: [0, 1]
    aggregation: probabilistic_sum
    terms:
      - { name: lo, type: bell, width: 0.2, slope: 2, center: 0.2 }
      - { name: hi, type: pi_shape, a: 0.4, b: 0.6, c: 0.8, d: 1 }
rules:
  text:
    - if a is lo and b is very hi then tri is hi and bell is lo
    - if a is hi or not b is lo then tri is lo and bell is hi with 0.7
    - if (a is somewhat lo or b is extremely hi) and not a is hi then bell is lo
"#;
    let engine = fuzzy_core::Engine::from_yaml_str(yaml).unwrap();
    let points: Vec<Vec<f64>> = (0..200)
        .map(|i| vec![i as f64 / 199.0, 1.0 - i as f64 / 199.0])
        .collect();
    for spec in [
        "centroid",
        "centroid-midpoint:200",
        "bisector-trapezoid:101",
        "mom-samples:51",
    ] {
        let e = engine.with_defuzzifier(spec.parse().unwrap()).unwrap();
        // The batch runs it by blocks of points (`Engine::batch_runs_by_blocks`).
        assert!(e.batch_runs_by_blocks());
        assert_eq!(allocations_during(&e, &points), 0, "{spec} allocated");
    }
}

/// Takagi-Sugeno outputs read from the batch's columns (`Engine::batch_weighs_by_columns`):
/// constants, linear terms, a formula, degrees, lock-previous and lock-range, disabled outputs.
fn weighted_outputs() {
    let engine = fuzzy_core::Engine::from_yaml_str(common::ALL_WEIGHTED).unwrap();
    assert!(engine.batch_weighs_by_columns());
    let points: Vec<Vec<f64>> = (0..200)
        .map(|i| vec![i as f64 / 199.0, (0.5 + 0.618 * i as f64) % 1.0])
        .collect();
    assert_eq!(
        allocations_during(&engine, &points),
        0,
        "weighted outputs allocated"
    );
}
