//! Conformance with GNU Octave: the six `.fis` files of its fuzzy-logic-toolkit 0.4.6
//! (`testdata/octave-toolkit`, GPL-3.0-or-later material, see its NOTICE.md), read with
//! Octave's semantics, give Octave's `evalfis` on 300 random rows each, to 1e-9 relative.

#![allow(clippy::unwrap_used, clippy::expect_used)]

use fuzzy_core::io::fis;
use fuzzy_core::{Engine, Semantics};
use std::path::Path;

mod common;

const NAMES: [&str; 6] = [
    "cubic_approximator",
    "heart_disease_risk",
    "investment_portfolio",
    "linear_tip_calculator",
    "mamdani_tip_calculator",
    "sugeno_tip_calculator",
];

fn table(path: &Path) -> Vec<Vec<f64>> {
    std::fs::read_to_string(path)
        .unwrap()
        .lines()
        .filter(|l| !l.trim().is_empty())
        .map(|l| {
            l.split(',')
                .map(|w| match w.trim() {
                    "NaN" | "nan" => f64::NAN,
                    w => w.parse().unwrap(),
                })
                .collect()
        })
        .collect()
}

fn reproduces(dir: &Path, name: &str) -> Result<(), String> {
    let mut spec =
        fis::read_file(dir.join(format!("{name}.fis"))).map_err(|e| format!("refused: {e}"))?;
    spec.use_semantics(Semantics::Octave);
    let engine = Engine::new(spec).map_err(|e| format!("refused: {e}"))?;
    let inputs = table(&dir.join(format!("{name}.inputs.csv")));
    let outputs = table(&dir.join(format!("{name}.octave.csv")));
    assert_eq!(inputs.len(), 300);
    let mut scratch = engine.scratch();
    let mut out = vec![0.0; engine.output_count()];
    for (r, (x, want)) in inputs.iter().zip(&outputs).enumerate() {
        engine
            .evaluate(x, &mut out, &mut scratch)
            .map_err(|e| format!("row {r}: {e}"))?;
        for (o, (&w, &g)) in want.iter().zip(&out).enumerate() {
            let ok = w == g
                || (w.is_nan() && g.is_nan())
                || (w - g).abs() <= 1e-9 * f64::max(1.0, w.abs());
            if !ok {
                return Err(format!("row {r} {x:?} output {o}: Octave {w} ours {g}"));
            }
        }
    }
    Ok(())
}

#[test]
fn the_toolkits_own_files_reproduce_octave() {
    let Some(dir) = common::workspace_path("testdata/octave-toolkit") else {
        return;
    };
    let mut reproduced = 0;
    for name in NAMES {
        match reproduces(&dir, name) {
            Ok(()) => reproduced += 1,
            Err(e) => println!("  {name}: {}", e.chars().take(300).collect::<String>()),
        }
    }
    println!("{reproduced} of 6 Octave toolkit files reproduce evalfis");
    assert_eq!(reproduced, NAMES.len());
}
