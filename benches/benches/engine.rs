//! The paper engine in each integration mode, on varied inputs.
#![allow(missing_docs, clippy::expect_used, clippy::unwrap_used)] // a benchmark may stop on a broken fixture

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use fuzzy_core::{Defuzzifier, Engine};
use std::hint::black_box;

const PAPER: &str = fuzzy_core::io::yaml::PAPER_TABLE1;

fn paper_engine(c: &mut Criterion) {
    let base = Engine::from_yaml_str(PAPER).expect("paper engine");
    let points = benches::points(1024, -6.0, 6.0);
    let mut group = c.benchmark_group("paper_engine");
    group.throughput(Throughput::Elements(1));
    for spec in [
        "centroid",
        "centroid-midpoint:100",
        "centroid-midpoint:1000",
        "centroid-trapezoid:101",
        "centroid-trapezoid:1001",
        "centroid-samples:101",
        "bisector-midpoint:1000",
        "mom-midpoint:1000",
    ] {
        let d: Defuzzifier = spec.parse().expect("spec");
        let engine = base.with_defuzzifier(d).expect("engine");
        let mut scratch = engine.scratch();
        let mut out = [0.0];
        let mut i = 0usize;
        group.bench_function(spec, |b| {
            b.iter(|| {
                let p = &points[i & 1023];
                i = i.wrapping_add(1);
                engine
                    .evaluate(black_box(p), &mut out, &mut scratch)
                    .expect("evaluate");
                black_box(out[0])
            })
        });
    }
    group.finish();
}

/// fuzzylite's own example engines (read from their .fll), over their datasets' inputs in order.
fn fuzzylite_examples(c: &mut Criterion) {
    let dir =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../testdata/fuzzylite-examples");
    let mut group = c.benchmark_group("fuzzylite_examples");
    group.throughput(Throughput::Elements(1));
    for name in [
        "mamdani_AllTerms",
        "mamdani_SimpleDimmer",
        "mamdani_matlab_tipper",
        "mamdani_octave_mamdani_tip_calculator",
        "takagi-sugeno_approximation",
        "takagi-sugeno_octave_linear_tip_calculator",
    ] {
        let spec = fuzzy_core::io::fll::read_file(dir.join(format!("{name}.fll"))).expect("fll");
        let engine = Engine::new(spec).expect("engine");
        assert!(engine.batch_runs_by_blocks(), "{name} runs by blocks");
        let data = fuzzy_core::io::fld::read_file(dir.join(format!("{name}.fld"))).expect("fld");
        let ni = engine.input_count();
        let points: Vec<Vec<f64>> = data.rows.iter().map(|r| r[..ni].to_vec()).collect();
        let mut scratch = engine.scratch();
        let mut out = vec![0.0; engine.output_count()];
        let mut i = 0usize;
        group.bench_function(name, |b| {
            b.iter(|| {
                let p = &points[i % points.len()];
                i = i.wrapping_add(1);
                let _ = engine.evaluate(black_box(p), &mut out, &mut scratch);
                black_box(out[0])
            })
        });
    }
    group.finish();
}

/// The batch path (`Engine::evaluate_batch`) over 1024 points at once, per point: the paper
/// engine at 100 cells and exact, and four of fuzzylite's examples (all by blocks of points).
fn batch(c: &mut Criterion) {
    let base = Engine::from_yaml_str(PAPER).expect("paper engine");
    let points = benches::points(1024, -6.0, 6.0);
    let columns: Vec<Vec<f64>> = (0..2)
        .map(|i| points.iter().map(|p| p[i]).collect())
        .collect();
    let mut group = c.benchmark_group("batch");
    group.throughput(Throughput::Elements(points.len() as u64));
    for spec in ["centroid", "centroid-midpoint:100"] {
        let d: Defuzzifier = spec.parse().expect("spec");
        let engine = base.with_defuzzifier(d).expect("engine");
        let mut scratch = engine.scratch();
        let mut u = vec![0.0; points.len()];
        group.bench_function(format!("paper {spec}"), |b| {
            b.iter(|| {
                engine
                    .evaluate_batch(&[&columns[0], &columns[1]], &mut [&mut u], &mut scratch)
                    .expect("evaluate");
                black_box(u[0])
            })
        });
    }
    let dir =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../testdata/fuzzylite-examples");
    for name in [
        "mamdani_SimpleDimmer",
        "mamdani_Laundry",
        "takagi-sugeno_approximation",
        "takagi-sugeno_SimpleDimmer",
    ] {
        let spec = fuzzy_core::io::fll::read_file(dir.join(format!("{name}.fll"))).expect("fll");
        let engine = Engine::new(spec).expect("engine");
        assert!(engine.batch_runs_by_blocks(), "{name} runs by blocks");
        let data = fuzzy_core::io::fld::read_file(dir.join(format!("{name}.fld"))).expect("fld");
        let ni = engine.input_count();
        let cols: Vec<Vec<f64>> = (0..ni)
            .map(|i| data.rows.iter().map(|r| r[i]).collect())
            .collect();
        let inputs: Vec<&[f64]> = cols.iter().map(Vec::as_slice).collect();
        let mut results = vec![vec![0.0; data.rows.len()]; engine.output_count()];
        let mut scratch = engine.scratch();
        group.throughput(Throughput::Elements(data.rows.len() as u64));
        group.bench_function(name, |b| {
            b.iter(|| {
                let mut outputs: Vec<&mut [f64]> =
                    results.iter_mut().map(Vec::as_mut_slice).collect();
                let _ = engine.evaluate_batch(&inputs, &mut outputs, &mut scratch);
                black_box(outputs[0][0])
            })
        });
    }
    group.finish();
}

criterion_group!(benches, paper_engine, fuzzylite_examples, batch);
criterion_main!(benches);
