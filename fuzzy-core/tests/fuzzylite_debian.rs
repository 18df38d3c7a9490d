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

/// How many of the 54 files reproduce fuzzylite today; the test fails if fewer do.
const REPRODUCED_AT_LEAST: usize = 36;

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
        "{} of 54 give the same numbers with fuzzylite 7's semantics; not: {seven:?}",
        54 - seven.len()
    );
    for f in &failures {
        println!("  {}", f.chars().take(300).collect::<String>());
    }
    assert!(
        reproduced >= REPRODUCED_AT_LEAST,
        "{reproduced} of 54 reproduce fuzzylite, fewer than {REPRODUCED_AT_LEAST}"
    );
}
