//! `Engine::aggregated_pieces`: the pieces it hands out are the set the exact centroid
//! integrates (their moments give the engine's own value), on fuzzylite's examples and its 600
//! random engines read with exact semantics and the exact centroid (those whose sets are
//! walked in pieces: 5 of the 608 today, 175 sets; the paper engine is the method's doctest).

#![allow(clippy::unwrap_used, clippy::expect_used)]

use fuzzy_core::io::fll;
use fuzzy_core::{Defuzzifier, Engine, Inference, Semantics, SetPiece};

mod common;

/// The centroid of the pieces.
fn centroid(pieces: &[SetPiece]) -> f64 {
    let (m0, m1) = pieces
        .iter()
        .map(|p| p.moments())
        .fold((0.0, 0.0), |a, b| (a.0 + b.0, a.1 + b.1));
    m1 / m0
}

#[test]
fn pieces_integrate_to_the_engines_centroid() {
    let mut paths = Vec::new();
    for folder in ["testdata/fuzzylite-examples", "testdata/random-fll"] {
        let Some(dir) = common::workspace_path(folder) else {
            println!("{folder} is absent: skipped");
            continue;
        };
        paths.extend(
            std::fs::read_dir(&dir)
                .unwrap()
                .map(|e| e.unwrap().path())
                .filter(|p| p.extension().is_some_and(|e| e == "fll")),
        );
    }
    if paths.is_empty() {
        // The published crate carries neither folder.
        return;
    }
    paths.sort();
    let (mut engines, mut walked, mut points) = (0, 0, 0);
    for path in paths {
        let mut spec = fll::read_file(&path).unwrap();
        spec.use_semantics(Semantics::Exact);
        for out in &mut spec.outputs {
            if out.inference == Inference::Automatic {
                out.defuzzifier = Defuzzifier::EXACT_CENTROID;
            }
        }
        let Ok(engine) = Engine::new(spec) else {
            continue;
        };
        engines += 1;
        let (mut scratch, mut pieces) = (engine.scratch(), Vec::new());
        // Engines whose sets are not walked (other aggregations, norms or shapes) are left
        // out at their first point: the exact centroid integrates them by quadrature.
        let middle: Vec<f64> = (0..engine.input_count())
            .map(|i| {
                engine
                    .input_range(i)
                    .map_or(0.0, |[lo, hi]| 0.5 * (lo + hi))
            })
            .collect();
        let walks = (0..engine.output_count()).any(|o| {
            matches!(
                engine.aggregated_pieces(&middle, o, &mut scratch, &mut pieces),
                Ok(true)
            )
        });
        if !walks {
            continue;
        }
        let mut values = vec![0.0; engine.output_count()];
        let mut any = false;
        for k in 0..25 {
            let x: Vec<f64> = (0..engine.input_count())
                .map(|i| {
                    let [lo, hi] = engine.input_range(i).unwrap();
                    lo + (hi - lo) * ((k * (i + 3)) % 25) as f64 / 24.0
                })
                .collect();
            if engine.evaluate(&x, &mut values, &mut scratch).is_err() {
                continue;
            }
            for (o, v) in values.clone().iter().enumerate() {
                let Ok(true) = engine.aggregated_pieces(&x, o, &mut scratch, &mut pieces) else {
                    continue;
                };
                any = true;
                points += 1;
                let c = centroid(&pieces);
                assert!(
                    (c - v).abs() <= 1e-12 * v.abs().max(1.0) || (v.is_nan() && c.is_nan()),
                    "{}: output {o} at {x:?}: pieces {c}, engine {v}",
                    path.display()
                );
                // Left to right, inside the range.
                assert!(pieces.windows(2).all(|w| w[0].hi <= w[1].lo + 1e-12));
            }
        }
        walked += usize::from(any);
    }
    println!("{walked} of {engines} engines walked in pieces, {points} sets checked");
    assert!(walked >= 5, "{walked}");
}

#[test]
fn a_takagi_sugeno_output_has_no_pieces_and_a_bad_index_is_an_error() {
    let engine = Engine::from_yaml_str(
        r#"
name: ts
inputs:
  - { name: x, range: [0, 1], terms: [ { name: A, type: triangle, a: -1, b: 0, c: 1 } ] }
outputs:
  - { name: y, range: [0, 1], defuzzifier: weighted_average,
      terms: [ { name: C, type: constant, value: 0.5 } ] }
rules:
  text: [ if x is A then y is C ]
"#,
    )
    .unwrap();
    let (mut scratch, mut pieces) = (engine.scratch(), Vec::new());
    assert!(
        !engine
            .aggregated_pieces(&[0.2], 0, &mut scratch, &mut pieces)
            .unwrap()
    );
    assert!(pieces.is_empty());
    assert!(
        engine
            .aggregated_pieces(&[0.2], 1, &mut scratch, &mut pieces)
            .is_err()
    );
}

/// Every rule's firing strength on the paper engine is the minimum of its two terms' Gaussian
/// degrees (computed here from the terms' parameters), in the rule base's order; with a
/// weight and a hedge, the engine's own hedge and weight apply.
#[test]
fn firing_strengths_are_the_antecedents_degrees() {
    let engine = fuzzy_core::Engine::from_yaml_str(fuzzy_core::io::yaml::PAPER_TABLE1).unwrap();
    let terms = ["NB", "NM", "NS", "Z", "PS", "PM", "PB"];
    let sigma: f64 = 0.8493218002880191;
    let mu = |x: f64, t: &str| {
        let k = terms.iter().position(|n| *n == t).unwrap() as f64;
        let m = -6.0 + 2.0 * k;
        (-(x - m) * (x - m) / (2.0 * sigma * sigma)).exp()
    };
    let mut w = vec![0.0; engine.rule_count()];
    let mut s = engine.scratch();
    for (e, ec) in [(-6.0, -6.0), (1.3, -2.7), (5.5, 0.4)] {
        engine.firing_strengths(&[e, ec], &mut w, &mut s).unwrap();
        for ((text, _), &wi) in engine.rules().zip(&w) {
            // "if E is X and EC is Y then U is Z" (the table's expansion: columns first).
            let words: Vec<&str> = text.split_whitespace().collect();
            let (te, tec) = (words[3], words[7]);
            assert_eq!(words[1], "E", "{text}");
            let want = mu(e, te).min(mu(ec, tec));
            assert!((wi - want).abs() <= 1e-13, "{text}: {wi} against {want}");
        }
    }
    // A weight and a hedge.
    let text = r#"
name: w
inputs:
  - name: x
    range: [0, 1]
    terms:
      - { name: a, type: triangle, a: 0, b: 0, c: 1 }
outputs:
  - name: y
    range: [0, 1]
    terms:
      - { name: b, type: triangle, a: 0, b: 1, c: 1 }
rules:
  text:
    - if x is very a then y is b with 0.5
    - if x is not a then y is b
"#;
    let engine = fuzzy_core::Engine::from_yaml_str(text).unwrap();
    let mut w = [0.0; 2];
    engine
        .firing_strengths(&[0.25], &mut w, &mut engine.scratch())
        .unwrap();
    assert!((w[0] - 0.5 * 0.75 * 0.75).abs() < 1e-15, "{w:?}");
    assert!((w[1] - 0.25).abs() < 1e-15, "{w:?}");
    // Wrong lengths and NaN inputs are errors, not panics.
    assert!(
        engine
            .firing_strengths(&[0.25], &mut [0.0; 3], &mut engine.scratch())
            .is_err()
    );
    assert!(
        engine
            .firing_strengths(&[f64::NAN], &mut w, &mut engine.scratch())
            .is_err()
    );
}
