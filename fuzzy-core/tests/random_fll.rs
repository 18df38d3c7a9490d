//! Conformance with fuzzylite on 600 engines drawn at random from its own vocabulary
//! (`testdata/random-fll`, see its README): each engine read from its `.fll` gives, row by row and
//! output by output, the values of fuzzylite 7.0.0 (`.fl7`) with fuzzylite 7's semantics (the
//! reader's default) or of Debian's fuzzylite 6.0 (`.fl6`) with `Semantics::Fuzzylite6`, to 1e-6
//! relative (`|a - b| <= 1e-6 max(1, |a|)`, nan equals nan), rows evaluated in order.

#![allow(clippy::unwrap_used, clippy::expect_used)]

use fuzzy_core::io::fll;
use fuzzy_core::{Engine, Semantics};
use std::path::Path;

mod common;

/// How many engines reproduce a reference today; the test fails if fewer do.
const AGREE_AT_LEAST: usize = 598;

fn close(a: f64, b: f64) -> bool {
    a == b || (a.is_nan() && b.is_nan()) || (a - b).abs() <= 1e-6 * f64::max(1.0, a.abs())
}

fn numbers(text: &str) -> Vec<Vec<f64>> {
    text.lines()
        .filter(|l| !l.trim().is_empty())
        .map(|l| {
            l.split_whitespace()
                .map(|w| {
                    if w == "nan" {
                        f64::NAN
                    } else {
                        w.parse().unwrap()
                    }
                })
                .collect()
        })
        .collect()
}

/// `Ok(())` when the engine reproduces `reference`, else what differs first.
fn agrees(
    fll_path: &Path,
    semantics: Semantics,
    rows: &[Vec<f64>],
    reference: &[Vec<f64>],
) -> Result<(), String> {
    let mut spec = fll::read_file(fll_path).map_err(|e| format!("refused: {e}"))?;
    spec.use_semantics(semantics);
    let engine = Engine::new(spec).map_err(|e| format!("refused: {e}"))?;
    let mut scratch = engine.scratch();
    let mut out = vec![0.0; engine.output_count()];
    for (r, (row, want)) in rows.iter().zip(reference).enumerate() {
        engine
            .evaluate(row, &mut out, &mut scratch)
            .map_err(|e| format!("row {r}: {e}"))?;
        if let Some(o) = (0..out.len()).find(|&o| !close(want[o], out[o])) {
            return Err(format!(
                "row {r} {row:?} output {o}: fuzzylite {} ours {}",
                want[o], out[o]
            ));
        }
    }
    Ok(())
}

#[test]
fn random_engines_reproduce_fuzzylite() {
    let Some(dir) = common::workspace_path("testdata/random-fll") else {
        return;
    };
    let names = common::stems(&dir, "fll");
    assert_eq!(names.len(), 600);
    let mut agree = 0;
    let mut failures = Vec::new();
    for name in &names {
        let rows = numbers(&std::fs::read_to_string(dir.join(format!("{name}.rows"))).unwrap());
        let mut why = Vec::new();
        for (version, semantics) in [
            ("fl7", Semantics::Fuzzylite),
            ("fl6", Semantics::Fuzzylite6),
        ] {
            let Ok(text) = std::fs::read_to_string(dir.join(format!("{name}.{version}"))) else {
                continue;
            };
            let path = dir.join(format!("{name}.fll"));
            match agrees(&path, semantics, &rows, &numbers(&text)) {
                Ok(()) => {
                    why.clear();
                    break;
                }
                Err(e) => why.push(format!("{version}: {e}")),
            }
        }
        if why.is_empty() {
            agree += 1;
        } else {
            failures.push(format!("{name}: {}", why.join("; ")));
        }
    }
    println!(
        "{agree} of {} random engines reproduce fuzzylite",
        names.len()
    );
    for f in &failures {
        println!("  {f}");
    }
    assert!(
        agree >= AGREE_AT_LEAST,
        "{agree} of {} agree, fewer than {AGREE_AT_LEAST}",
        names.len()
    );
}
