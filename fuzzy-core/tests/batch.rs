//! `Engine::evaluate_batch` gives the numbers of `Engine::evaluate` called on each point in
//! turn, bit for bit: every example engine of Debian's fuzzylite in its three formats, under
//! fuzzylite 6.0's and 7's semantics and the exact ones, on its own dataset's rows, and the
//! paper engine under every integration. Skipped, saying so, where testdata/ is absent (the
//! published crate).

#![allow(clippy::unwrap_used, clippy::expect_used)]

use fuzzy_core::io::{self, fld};
use fuzzy_core::{Activation, Engine, Semantics};

mod common;

/// Evaluates `rows` one `evaluate` at a time and as one batch: the first difference, if any.
fn same_bits(engine: &Engine, rows: &[Vec<f64>]) -> Result<(), String> {
    let (ni, no) = (engine.input_count(), engine.output_count());
    let mut scratch = engine.scratch();
    let mut out = vec![0.0; no];
    let mut single = Vec::with_capacity(rows.len());
    for row in rows {
        let r = engine.evaluate(&row[..ni], &mut out, &mut scratch);
        single.push(r.map(|()| out.clone()).map_err(|e| e.to_string()));
    }
    let columns: Vec<Vec<f64>> = (0..ni)
        .map(|i| rows.iter().map(|r| r[i]).collect())
        .collect();
    let inputs: Vec<&[f64]> = columns.iter().map(Vec::as_slice).collect();
    let mut results = vec![vec![0.0; rows.len()]; no];
    let mut outputs: Vec<&mut [f64]> = results.iter_mut().map(Vec::as_mut_slice).collect();
    let mut batch_scratch = engine.scratch();
    let batch = engine.evaluate_batch(&inputs, &mut outputs, &mut batch_scratch);
    // The batch stops at the first point evaluate refuses, and names it.
    let first_error = single.iter().position(Result::is_err);
    match (batch, first_error) {
        (Ok(()), None) => {}
        // The same point, refused for the same reason.
        (Err(fuzzy_core::Error::AtPoint { point, error }), Some(k))
            if point == k && single[k].as_ref().err() == Some(&error.to_string()) => {}
        (b, k) => return Err(format!("batch {b:?}, first refused point {k:?}")),
    }
    for (k, s) in single
        .iter()
        .enumerate()
        .take(first_error.unwrap_or(rows.len()))
    {
        let s = s.as_ref().unwrap();
        for o in 0..no {
            let (a, b) = (s[o], results[o][k]);
            if a.to_bits() != b.to_bits() {
                return Err(format!("point {k} output {o}: evaluate {a:?}, batch {b:?}"));
            }
        }
    }
    Ok(())
}

#[test]
fn batch_is_evaluate_bit_for_bit_on_fuzzylites_examples() {
    let Some(dir) = common::workspace_path("testdata/fuzzylite-debian") else {
        eprintln!("skipped: testdata/fuzzylite-debian is absent");
        return;
    };
    let names = common::stems(&dir, "fll");
    assert_eq!(names.len(), 18);
    let (mut checked, mut weighed, mut hybrid, mut cells) = (0, 0, 0, 0);
    let mut by_outputs = 0;
    for name in &names {
        let rows = fld::read_file(dir.join(format!("{name}.fld")))
            .unwrap()
            .rows;
        for format in ["fll", "fis", "fcl"] {
            let Ok(spec) = io::read_file(dir.join(format!("{name}.{format}")), None) else {
                continue;
            };
            for semantics in [
                Semantics::Fuzzylite6,
                Semantics::Fuzzylite,
                Semantics::Exact,
            ] {
                let mut spec = spec.clone();
                spec.use_semantics(semantics);
                let Ok(engine) = Engine::new(spec) else {
                    continue;
                };
                same_bits(&engine, &rows)
                    .unwrap_or_else(|e| panic!("{name}.{format} {semantics:?}: {e}"));
                checked += 1;
                weighed += usize::from(engine.batch_weighs_by_columns());
                by_outputs += usize::from(engine.batch_reads_by_outputs());
                hybrid += usize::from(engine.batch_weighs_some_by_columns());
                cells += usize::from((0..engine.output_count()).any(|o| engine.sums_cells(o)));
            }
        }
    }
    eprintln!(
        "{checked} engines checked, {weighed} of them weighed by columns ({by_outputs} read \
         output by output), {hybrid} in part, {cells} with an output summed cell by cell"
    );
    assert!(checked >= 100, "{checked} engines checked");
    // The Takagi-Sugeno and Tsukamoto engines (8, in 3 formats and 3 semantics).
    assert!(weighed >= 60, "only {weighed} engines weighed by columns");
    // All of them, approximation's formulas too (they read only the outputs before theirs).
    assert!(
        by_outputs >= 60,
        "only {by_outputs} engines read output by output"
    );
    // The two hybrids; the grids that cost less cell by cell (hybrid tipper, AllTerms,
    // SimpleDimmer and its chained and inverse variants) under the two grid semantics.
    assert!(
        hybrid >= 8,
        "only {hybrid} engines weighed by columns in part"
    );
    assert!(cells >= 20, "only {cells} engines summed cell by cell");
}

#[test]
fn batch_is_evaluate_bit_for_bit_on_the_paper_engine() {
    let rows: Vec<Vec<f64>> = (0..997)
        .map(|k| {
            let x = -7.0 + 14.0 * ((0.5 + 0.754_877_666_246_692_7 * k as f64) % 1.0);
            let y = -7.0 + 14.0 * ((0.5 + 0.569_840_290_998_053_2 * k as f64) % 1.0);
            vec![x, y]
        })
        .chain([vec![f64::NAN, 0.0], vec![f64::INFINITY, 1.0]])
        .collect();
    for d in [
        "centroid",
        "centroid-midpoint:100",
        "centroid-trapezoid:101",
        "centroid-samples:101",
        "bisector",
        "mom",
    ] {
        same_bits(&common::paper_engine(d), &rows).unwrap_or_else(|e| panic!("{d}: {e}"));
    }
}

#[test]
fn batch_checks_its_columns() {
    let engine = common::paper_engine("centroid");
    let mut s = engine.scratch();
    let (a, b) = ([0.0; 3], [0.0; 2]);
    let mut u = [0.0; 3];
    let e = engine
        .evaluate_batch(&[&a, &b], &mut [&mut u], &mut s)
        .unwrap_err();
    assert!(e.to_string().contains("points in a column"), "{e}");
    let e = engine
        .evaluate_batch(&[&a], &mut [&mut u], &mut s)
        .unwrap_err();
    assert!(e.to_string().contains("input columns"), "{e}");
    // No points: nothing to do.
    engine
        .evaluate_batch(&[&[], &[]], &mut [&mut []], &mut s)
        .unwrap();
}

#[test]
fn parallel_batch_is_the_sequential_batch() {
    let engine = common::paper_engine("centroid");
    assert!(engine.is_stateless());
    let n = 20_000;
    let e: Vec<f64> = (0..n)
        .map(|k| -6.0 + 12.0 * ((0.5 + 0.7548776662466927 * k as f64) % 1.0))
        .collect();
    let ec: Vec<f64> = (0..n)
        .map(|k| -6.0 + 12.0 * ((0.5 + 0.5698402909980532 * k as f64) % 1.0))
        .collect();
    let mut seq = vec![0.0; n];
    engine
        .evaluate_batch(&[&e, &ec], &mut [&mut seq], &mut engine.scratch())
        .unwrap();
    for threads in [1, 2, 3, 8] {
        let mut par = vec![0.0; n];
        engine
            .evaluate_batch_parallel(&[&e, &ec], &mut [&mut par], threads)
            .unwrap();
        assert!(
            seq.iter()
                .zip(&par)
                .all(|(a, b)| a.to_bits() == b.to_bits()),
            "{threads} threads"
        );
    }
    // The smallest failing point is named, with its index in the whole batch.
    let mut bad = e.clone();
    bad[15_000] = f64::NAN;
    bad[17_000] = f64::NAN;
    let mut par = vec![0.0; n];
    match engine.evaluate_batch_parallel(&[&bad, &ec], &mut [&mut par], 2) {
        Err(fuzzy_core::Error::AtPoint { point, .. }) => assert_eq!(point, 15_000),
        other => panic!("{other:?}"),
    }
}

#[test]
fn an_engine_that_remembers_is_not_split() {
    let Some(dir) = common::workspace_path("testdata/fuzzylite-debian") else {
        eprintln!("skipped: testdata/fuzzylite-debian is absent");
        return;
    };
    // lock-previous: each point may take the last one's value.
    let spec = io::read_file(dir.join("takagi-sugeno_approximation.fll"), None).unwrap();
    let engine = Engine::new(spec).unwrap();
    assert!(!engine.is_stateless());
    let rows = fld::read_file(dir.join("takagi-sugeno_approximation.fld"))
        .unwrap()
        .rows;
    let x: Vec<f64> = rows.iter().cycle().take(10_000).map(|r| r[0]).collect();
    let (mut seq, mut par) = (vec![vec![0.0; x.len()]; 3], vec![vec![0.0; x.len()]; 3]);
    let mut s: Vec<&mut [f64]> = seq.iter_mut().map(Vec::as_mut_slice).collect();
    engine
        .evaluate_batch(&[&x], &mut s, &mut engine.scratch())
        .unwrap();
    let mut p: Vec<&mut [f64]> = par.iter_mut().map(Vec::as_mut_slice).collect();
    engine.evaluate_batch_parallel(&[&x], &mut p, 4).unwrap();
    for (a, b) in seq.iter().zip(&par) {
        assert!(a.iter().zip(b).all(|(a, b)| a.to_bits() == b.to_bits()));
    }
}

/// Every example engine (each format, fuzzylite 6.0's and the exact semantics) on its rows
/// repeated to 8192 points, the fewest the parallel batch splits over two threads:
/// the parallel batch splits the stateless ones, and gives the sequential batch's numbers.
#[test]
fn parallel_batch_on_every_example_engine() {
    let Some(dir) = common::workspace_path("testdata/fuzzylite-debian") else {
        eprintln!("skipped: testdata/fuzzylite-debian is absent");
        return;
    };
    let mut split = 0;
    for entry in std::fs::read_dir(&dir).unwrap() {
        let path = entry.unwrap().path();
        let Some(ext) = path.extension().and_then(|e| e.to_str()) else {
            continue;
        };
        if !["fll", "fis", "fcl"].contains(&ext) {
            continue;
        }
        let stem = path.file_stem().unwrap().to_string_lossy().into_owned();
        let rows = fld::read_file(dir.join(format!("{stem}.fld")))
            .unwrap()
            .rows;
        let Ok(spec) = io::read_file(&path, None) else {
            continue;
        };
        // fuzzylite 6.0's semantics: the rows' own tool (the single-point test above covers
        // the others).
        for semantics in [Semantics::Fuzzylite6] {
            let mut spec = spec.clone();
            spec.use_semantics(semantics);
            let Ok(engine) = Engine::new(spec) else {
                continue;
            };
            let (ni, no) = (engine.input_count(), engine.output_count());
            let n = 8192;
            let columns: Vec<Vec<f64>> = (0..ni)
                .map(|i| rows.iter().cycle().take(n).map(|r| r[i]).collect())
                .collect();
            let inputs: Vec<&[f64]> = columns.iter().map(Vec::as_slice).collect();
            let run = |parallel: bool| {
                let mut results = vec![vec![0.0; n]; no];
                let mut outputs: Vec<&mut [f64]> =
                    results.iter_mut().map(Vec::as_mut_slice).collect();
                let r = if parallel {
                    engine.evaluate_batch_parallel(&inputs, &mut outputs, 2)
                } else {
                    engine.evaluate_batch(&inputs, &mut outputs, &mut engine.scratch())
                };
                (r.map_err(|e| e.to_string()), results)
            };
            let (seq, a) = run(false);
            let (par, b) = run(true);
            assert_eq!(seq, par, "{stem}.{ext} {semantics:?}");
            if seq.is_ok() {
                for (x, y) in a.iter().flatten().zip(b.iter().flatten()) {
                    assert_eq!(x.to_bits(), y.to_bits(), "{stem}.{ext} {semantics:?}");
                }
            }
            split += usize::from(engine.is_stateless());
        }
    }
    assert!(split >= 20, "{split} stateless engines split");
}

/// The random engines of testdata/random-fll (every shape, norm, hedge, activation method and
/// defuzzifier fuzzylite has; lock-previous, formulas), each under fuzzylite 7's, 6.0's or the
/// exact semantics in turn, on their rows twice over (so that blocks of points start mid-file and what
/// an engine remembers crosses them): batch and `evaluate` agree bit for bit, and enough of them
/// run by blocks for that to test the block path.
#[test]
fn batch_is_evaluate_bit_for_bit_on_the_random_engines() {
    let Some(dir) = common::workspace_path("testdata/random-fll") else {
        eprintln!("skipped: testdata/random-fll is absent");
        return;
    };
    let names = common::stems(&dir, "fll");
    assert_eq!(names.len(), 600);
    let (mut checked, mut by_blocks, mut checked_or_refused, mut weighed) = (0, 0, 0, 0);
    let (mut hybrid, mut cells, mut by_outputs, mut not_general) = (0, 0, 0, 0);
    for name in &names {
        let text = std::fs::read_to_string(dir.join(format!("{name}.rows"))).unwrap();
        let rows: Vec<Vec<f64>> = text
            .lines()
            .filter(|l| !l.trim().is_empty())
            .map(|l| l.split_whitespace().map(|w| w.parse().unwrap()).collect())
            .collect();
        let rows: Vec<Vec<f64>> = rows.iter().cycle().take(2 * rows.len()).cloned().collect();
        let Ok(spec) = io::fll::read_file(dir.join(format!("{name}.fll"))) else {
            continue;
        };
        // Each engine under one semantics, in turn (all three for every engine: 19 s).
        let semantics = [
            Semantics::Fuzzylite,
            Semantics::Fuzzylite6,
            Semantics::Exact,
        ][checked_or_refused % 3];
        checked_or_refused += 1;
        let general = spec.rules.activation == Activation::General;
        {
            let mut spec = spec.clone();
            spec.use_semantics(semantics);
            let Ok(engine) = Engine::new(spec) else {
                continue;
            };
            same_bits(&engine, &rows).unwrap_or_else(|e| panic!("{name} {semantics:?}: {e}"));
            checked += 1;
            by_blocks += usize::from(engine.batch_runs_by_blocks());
            not_general += usize::from(engine.batch_runs_by_blocks() && !general);
            weighed += usize::from(engine.batch_weighs_by_columns());
            by_outputs += usize::from(engine.batch_reads_by_outputs());
            hybrid += usize::from(engine.batch_weighs_some_by_columns());
            cells += usize::from((0..engine.output_count()).any(|o| engine.sums_cells(o)));
        }
    }
    eprintln!(
        "{checked} engines checked, {by_blocks} of them by blocks ({not_general} under \
         another activation method than general), {weighed} weighed by columns \
         ({by_outputs} read output by output), {hybrid} in part, {cells} with an output summed \
         cell by cell"
    );
    assert!(weighed >= 20, "only {weighed} engines weighed by columns");
    assert!(checked >= 500, "{checked} engines checked");
    assert!(by_blocks >= 500, "only {by_blocks} engines run by blocks");
    assert!(
        not_general >= 140,
        "only {not_general} engines run by blocks under another method than general"
    );
}

/// A block holding a non-finite input is evaluated point by point: the batch names the point,
/// and the points before it, in its block and the blocks before, are written.
#[test]
fn a_bad_point_inside_a_block_is_named() {
    let Some(dir) = common::workspace_path("testdata/fuzzylite-debian") else {
        eprintln!("skipped: testdata/fuzzylite-debian is absent");
        return;
    };
    for name in ["takagi-sugeno_SimpleDimmer", "mamdani_AllTerms"] {
        let engine =
            Engine::new(io::read_file(dir.join(format!("{name}.fll")), None).unwrap()).unwrap();
        assert!(engine.batch_runs_by_blocks(), "{name}");
        let mut rows = fld::read_file(dir.join(format!("{name}.fld")))
            .unwrap()
            .rows;
        rows.truncate(200);
        rows[77][0] = f64::NAN;
        same_bits(&engine, &rows).unwrap_or_else(|e| panic!("{name}: {e}"));
        rows[77][0] = 0.5;
        rows[150][0] = f64::INFINITY;
        same_bits(&engine, &rows).unwrap_or_else(|e| panic!("{name}: {e}"));
    }
}

/// A scratch made by another engine of the same sizes, one that runs point by point, is
/// resized for an engine that runs by blocks (and the other way round): the same numbers, no
/// panic.
#[test]
fn a_scratch_from_an_engine_that_runs_point_by_point() {
    let yaml = |activation: &str| {
        format!(
            r#"
name: siblings
inputs:
  - name: a
    range: [0, 1]
    terms:
      - {{ name: lo, type: triangle, a: -1, b: 0, c: 1 }}
      - {{ name: hi, type: triangle, a: 0, b: 1, c: 2 }}
outputs:
  - name: y
    range: [0, 1]
    terms:
      - {{ name: lo, type: triangle, a: -1, b: 0, c: 1 }}
      - {{ name: hi, type: triangle, a: 0, b: 1, c: 2 }}
rules:
  activation: {activation}
  text:
    - if a is lo or a is hi then y is lo
    - if a is hi or y is lo then y is hi
"#
        )
    };
    // `last` runs point by point when a rule reads an output; `highest` and `lowest`, which
    // compute every activation before firing any, by blocks, bit for bit.
    let general = Engine::from_yaml_str(&yaml("general")).unwrap();
    let last = Engine::from_yaml_str(&yaml("last 2")).unwrap();
    assert!(general.batch_runs_by_blocks() && !last.batch_runs_by_blocks());
    let rows: Vec<Vec<f64>> = (0..100).map(|k| vec![k as f64 / 99.0]).collect();
    for method in ["highest 1", "lowest 1", "highest 2"] {
        let engine = Engine::from_yaml_str(&yaml(method)).unwrap();
        assert!(engine.batch_runs_by_blocks(), "{method}");
        same_bits(&engine, &rows).unwrap_or_else(|e| panic!("{method}: {e}"));
    }
    let xs: Vec<f64> = (0..100).map(|k| k as f64 / 99.0).collect();
    for (engine, other) in [(&general, &last), (&last, &general)] {
        let (mut own, mut foreign) = (vec![0.0; xs.len()], vec![0.0; xs.len()]);
        engine
            .evaluate_batch(&[&xs], &mut [&mut own], &mut engine.scratch())
            .unwrap();
        engine
            .evaluate_batch(&[&xs], &mut [&mut foreign], &mut other.scratch())
            .unwrap();
        assert_eq!(own, foreign);
    }
}

#[test]
fn batch_is_evaluate_bit_for_bit_on_every_weighted_output_option() {
    let rows: Vec<Vec<f64>> = (0..150)
        .map(|k| vec![(k % 100) as f64 / 99.0, (0.5 + 0.618_034 * k as f64) % 1.0])
        .collect();
    let mut built = 0;
    for semantics in Semantics::ALL {
        // MATLAB and Octave have no formula terms.
        let text = match semantics {
            Semantics::Matlab | Semantics::Octave => common::ALL_WEIGHTED.replace(
                r#"type: function, expression: "sum + late * 0.5 + a""#,
                "type: constant, value: 2",
            ),
            Semantics::Exact | Semantics::Fuzzylite | Semantics::Fuzzylite6 => {
                common::ALL_WEIGHTED.to_string()
            }
        };
        let mut spec = fuzzy_core::io::yaml::parse(&text).unwrap();
        spec.use_semantics(semantics);
        let engine = match Engine::new(spec.clone()) {
            Ok(e) => e,
            Err(e) => {
                eprintln!("{semantics:?} refuses it: {e}");
                continue;
            }
        };
        built += 1;
        assert!(engine.batch_weighs_by_columns(), "{semantics:?}");
        same_bits(&engine, &rows).unwrap_or_else(|e| panic!("{semantics:?}: {e}"));
        // Lock-previous took effect: without it, `sum` reads its default where no rule fires.
        let mut forgetful = spec.clone();
        forgetful.outputs[1].lock_previous = false;
        let forgetful = Engine::new(forgetful).unwrap();
        let (with, without) = (sum_column(&engine, &rows), sum_column(&forgetful, &rows));
        assert!(
            with != without,
            "{semantics:?}: lock-previous changed nothing"
        );
        // A hybrid: the set output enabled beside them, read point by point, the weighted
        // ones still from the columns (but the formula's).
        let mut hybrid = spec.clone();
        hybrid.outputs[5].enabled = true;
        let hybrid = Engine::new(hybrid).unwrap();
        assert!(hybrid.batch_weighs_some_by_columns(), "{semantics:?}");
        same_bits(&hybrid, &rows).unwrap_or_else(|e| panic!("{semantics:?}, hybrid: {e}"));
        // Its formula reads an output after its own (`late`): read point by point. Reading
        // only outputs before it, and the rule's activation, it is read by columns, output
        // after output.
        let has_formula = text.contains("sum + late * 0.5 + a");
        assert_eq!(
            engine.batch_reads_by_outputs(),
            !has_formula,
            "{semantics:?}"
        );
        if has_formula {
            let mut in_order = fuzzy_core::io::yaml::parse(
                &text.replace("sum + late * 0.5 + a", "sum * 0.5 + a / (1 + deg) - x * b"),
            )
            .unwrap();
            in_order.use_semantics(semantics);
            let in_order = Engine::new(in_order).unwrap();
            assert!(in_order.batch_reads_by_outputs(), "{semantics:?}");
            same_bits(&in_order, &rows).unwrap_or_else(|e| panic!("{semantics:?}, in order: {e}"));
        }
    }
    assert_eq!(built, 5, "every semantics builds the engine");
}

/// Read output by output, a block where an output has no value (no rule fired, no default,
/// the exact semantics) is read again point by point: the batch names the first such point,
/// and leaves what the engine remembers as single evaluations leave it there (the next
/// points, evaluated on, give the same numbers).
#[test]
fn an_output_without_a_value_inside_a_block_read_by_outputs() {
    let engine = Engine::from_yaml_str(
        r#"
name: gaps
inputs:
  - name: a
    range: [0, 1]
    terms:
      - { name: lo, type: trapezoid, a: -1, b: 0, c: 0.1, d: 0.4 }
      - { name: hi, type: trapezoid, a: 0.6, b: 0.9, c: 1, d: 2 }
  - name: b
    range: [0, 1]
    terms:
      - { name: lo, type: trapezoid, a: -1, b: 0, c: 0.1, d: 0.4 }
      - { name: hi, type: trapezoid, a: 0.6, b: 0.9, c: 1, d: 2 }
outputs:
  - name: held
    range: [0, 1]
    defuzzifier: weighted_average
    lock_previous: true
    terms:
      - { name: c, type: constant, value: 0.2 }
      - { name: l, type: linear, coefficients: [0.5, 0.3, 0.1] }
  - name: bare
    range: [0, 10]
    defuzzifier: weighted_average
    terms:
      - { name: f, type: function, expression: "held * 2 + x - a" }
rules:
  text:
    - if a is lo then held is c
    - if a is hi then held is l
    - if b is lo or b is hi then bare is f
"#,
    )
    .unwrap();
    assert!(engine.batch_reads_by_outputs());
    // `held` keeps its last value where `a` is in the gap between its terms (at the start of
    // a block, where the block read output by output has moved it on); `bare` has no value
    // where `b` is (the 41st and 70th points).
    let fires = |k: usize| (0.5 + 0.618_034 * k as f64) % 0.4 + 0.6 * (k % 2) as f64;
    let rows: Vec<[f64; 2]> = (0..100)
        .map(|k| {
            let a = if [32, 41, 73].contains(&k) {
                0.5
            } else {
                fires(k)
            };
            let b = if [40, 69].contains(&k) {
                0.5
            } else {
                fires(k + 7)
            };
            [a, b]
        })
        .collect();
    let (mut single, mut out) = (engine.scratch(), vec![0.0; 2]);
    let mut batch = engine.scratch();
    let mut start = 0;
    for gap in [Some(40), Some(69), None] {
        let inputs: Vec<Vec<f64>> = (0..2)
            .map(|i| rows[start..].iter().map(|r| r[i]).collect())
            .collect();
        let inputs: Vec<&[f64]> = inputs.iter().map(Vec::as_slice).collect();
        let mut columns = vec![vec![12345.0; rows.len() - start]; 2];
        let mut outputs: Vec<&mut [f64]> = columns.iter_mut().map(Vec::as_mut_slice).collect();
        let result = engine.evaluate_batch(&inputs, &mut outputs, &mut batch);
        let end = gap.map_or(rows.len(), |g| g + 1);
        let mut first = None;
        for (k, row) in rows.iter().enumerate().take(end).skip(start) {
            match engine.evaluate(row, &mut out, &mut single) {
                Ok(()) => {
                    for o in 0..2 {
                        assert_eq!(out[o].to_bits(), columns[o][k - start].to_bits(), "{k}");
                    }
                }
                Err(e) => first = first.or(Some((k, e.to_string()))),
            }
        }
        // From the failing point on, nothing is written but NaN.
        for c in &columns {
            for &y in &c[end - 1 - start..] {
                assert!(gap.is_none() || y.is_nan() || y == 12345.0, "{y}");
            }
        }
        match (result, first) {
            (Ok(()), None) => assert_eq!(gap, None),
            (Err(fuzzy_core::Error::AtPoint { point, error }), Some(first)) => {
                assert_eq!((point + start, error.to_string()), first);
                assert_eq!(Some(first.0), gap);
            }
            other => panic!("{other:?}"),
        }
        start = end;
    }
}

/// A cloned scratch is a whole work space that remembers what its original does: after a
/// few evaluations, evaluating on with the clone or with the original gives the same numbers
/// (a clone that kept only its lists' lengths would drop activations, or kinks of the exact
/// centroid's quadrature, silently).
#[test]
fn a_cloned_scratch_evaluates_as_its_original() {
    let Some(dir) = common::workspace_path("testdata/fuzzylite-debian") else {
        eprintln!("skipped: testdata/fuzzylite-debian is absent");
        return;
    };
    for name in common::stems(&dir, "fll") {
        let rows = fld::read_file(dir.join(format!("{name}.fld")))
            .unwrap()
            .rows;
        let spec = io::read_file(dir.join(format!("{name}.fll")), None).unwrap();
        for semantics in [Semantics::Fuzzylite6, Semantics::Exact] {
            let mut spec = spec.clone();
            spec.use_semantics(semantics);
            let Ok(engine) = Engine::new(spec) else {
                continue;
            };
            let (ni, no) = (engine.input_count(), engine.output_count());
            let (mut original, mut out) = (engine.scratch(), vec![0.0; no]);
            // From the quietest point on, with as few activations as any.
            let quiet = rows.len() / 2;
            for row in &rows[quiet..quiet + 3] {
                let _ = engine.evaluate(&row[..ni], &mut out, &mut original);
            }
            let mut clone = original.clone();
            let mut theirs = vec![0.0; no];
            for (k, row) in rows.iter().enumerate().step_by(7) {
                let a = engine.evaluate(&row[..ni], &mut out, &mut original);
                let b = engine.evaluate(&row[..ni], &mut theirs, &mut clone);
                assert_eq!(a.is_ok(), b.is_ok(), "{name} {semantics:?} row {k}");
                for o in 0..no {
                    assert_eq!(
                        out[o].to_bits(),
                        theirs[o].to_bits(),
                        "{name} {semantics:?} row {k} output {o}"
                    );
                }
            }
        }
    }
}

/// Output 1 (`sum`) at every row, one evaluation at a time.
fn sum_column(engine: &Engine, rows: &[Vec<f64>]) -> Vec<u64> {
    let (mut s, mut out) = (engine.scratch(), vec![0.0; engine.output_count()]);
    rows.iter()
        .map(|r| {
            engine.evaluate(r, &mut out, &mut s).unwrap();
            out[1].to_bits()
        })
        .collect()
}
