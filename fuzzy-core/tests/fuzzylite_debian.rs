//! Conformance with fuzzylite on every example engine of Debian's fuzzylite 6.0 in its three
//! formats (`testdata/fuzzylite-debian`, GPL-3.0 material, see its NOTICE.md): each file, read
//! by our reader of its format with fuzzylite 6.0's semantics (`Semantics::Fuzzylite6`), gives
//! fuzzylite 6.0's own evaluation of that same file (`NAME.FORMAT.fld`) on every row, to 1e-6
//! relative, rows in order. The files where fuzzylite 7's semantics (`Semantics::Fuzzylite`,
//! our default for fuzzylite's formats) give other numbers are listed: each is a difference
//! between fuzzylite 6 and 7, named there.

#![allow(clippy::unwrap_used, clippy::expect_used)]

use fuzzy_core::io::{self, fld};
use fuzzy_core::{Engine, Semantics};
use std::path::Path;

mod common;

/// The files whose numbers fuzzylite 7 computes otherwise than 6.0, and why.
const SEVEN_DIFFERS: [(&str, &str); 9] = [
    ("mamdani_Laundry.fll", LAUNDRY),
    ("mamdani_Laundry.fis", LAUNDRY),
    ("mamdani_Laundry.fcl", LAUNDRY),
    ("takagi-sugeno_octave_heart_disease_risk.fis", GROUPED),
    ("takagi-sugeno_octave_linear_tip_calculator.fis", GROUPED),
    ("takagi-sugeno_octave_sugeno_tip_calculator.fis", GROUPED),
    ("tsukamoto_tsukamoto.fll", TSUKAMOTO),
    ("tsukamoto_tsukamoto.fis", TSUKAMOTO),
    ("tsukamoto_tsukamoto.fcl", TSUKAMOTO),
];
const LAUNDRY: &str = "MeanOfMaximum: 6.0 takes the first plateau of the maximum (ties to 1e-6) and an \
    empty set's default; 7 averages every maximal point, and an empty set's every point";
const GROUPED: &str = "the .fis AggMethod (max) reaches the Takagi-Sugeno output: 7 groups a term's \
    activations with it, 6.0 weighs every rule apart";
const TSUKAMOTO: &str = "6.0's Tsukamoto inverses (a sigmoid at the range's end for w within 1e-6 of \
    1, a ramp without its height, the s- and z-shapes' two candidates) against 7's exact ones";

fn close(reference: f64, ours: f64) -> bool {
    reference == ours
        || (reference.is_nan() && ours.is_nan())
        || (reference - ours).abs() <= 1e-6 * f64::max(1.0, reference.abs())
}

fn reproduces(dir: &Path, name: &str, format: &str, semantics: Semantics) -> Result<(), String> {
    let path = dir.join(format!("{name}.{format}"));
    let mut spec = io::read_file(&path, None).map_err(|e| format!("refused: {e}"))?;
    spec.use_semantics(semantics);
    let engine = Engine::new(spec).map_err(|e| format!("refused: {e}"))?;
    let data = fld::read_file(dir.join(format!("{name}.{format}.fld"))).unwrap();
    let ni = engine.input_count();
    let mut scratch = engine.scratch();
    let mut out = vec![0.0; engine.output_count()];
    for (r, row) in data.rows.iter().enumerate() {
        engine
            .evaluate(&row[..ni], &mut out, &mut scratch)
            .map_err(|e| format!("row {r}: {e}"))?;
        if let Some(o) = (0..out.len()).find(|&o| !close(row[ni + o], out[o])) {
            return Err(format!(
                "row {r} {:?} output {o}: fuzzylite {} ours {}",
                &row[..ni],
                row[ni + o],
                out[o]
            ));
        }
    }
    Ok(())
}

#[test]
fn every_example_in_every_format_reproduces_fuzzylite() {
    let Some(dir) = common::workspace_path("testdata/fuzzylite-debian") else {
        return;
    };
    let mut names: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .filter_map(|e| {
            let p = e.unwrap().path();
            let n = p
                .file_name()?
                .to_str()?
                .strip_suffix(".fll.fld")?
                .to_string();
            Some(n)
        })
        .collect();
    names.sort();
    assert_eq!(names.len(), 18);
    let mut reproduced = 0;
    let mut failures = Vec::new();
    let mut seven = Vec::new();
    for name in &names {
        for format in ["fll", "fis", "fcl"] {
            match reproduces(&dir, name, format, Semantics::Fuzzylite6) {
                Ok(()) => reproduced += 1,
                Err(e) => failures.push(format!("{name}.{format}: {e}")),
            }
            if reproduces(&dir, name, format, Semantics::Fuzzylite).is_err() {
                seven.push(format!("{name}.{format}"));
            }
        }
    }
    println!("{reproduced} of 54 example files reproduce fuzzylite 6.0");
    println!(
        "{} of 54 give the same numbers with fuzzylite 7's semantics",
        54 - seven.len()
    );
    for f in &failures {
        println!("  {}", f.chars().take(300).collect::<String>());
    }
    assert!(
        failures.is_empty(),
        "{} of 54 differ from fuzzylite 6.0",
        failures.len()
    );
    let expected: Vec<&str> = SEVEN_DIFFERS.iter().map(|(n, _)| *n).collect();
    assert_eq!(
        seven, expected,
        "fuzzylite 7 differs from 6.0 only where a reason is named"
    );
}
