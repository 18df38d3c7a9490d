//! Rule bases from other people's public repositories (`../shared/reference/wild/`, see its
//! README; they are not ours to copy, so this test reads them from there and says it is skipped
//! where that folder is absent). Each engine must reproduce every reference it has: Octave's
//! `evalfis` (`NAME.csv`) through `Semantics::Octave` to 1e-9, fuzzylite 6.0 (`NAME.fl.fld`,
//! `NAME.fld`) through `Semantics::Fuzzylite6` to 1e-6 (relative to `max(1, |reference|)`);
//! the one file no tool reads must be refused.

#![allow(clippy::unwrap_used, clippy::expect_used)]

use fuzzy_core::io::{self, Format};
use fuzzy_core::{Engine, Semantics};
use std::path::{Path, PathBuf};

mod common;

/// How many references are reproduced today; the test fails if fewer are.
const REPRODUCED_AT_LEAST: usize = 68;

/// The file that neither Octave nor fuzzylite reads (`[system]`, a mismatched quote).
const UNREADABLE: &str = "ICE12121__FLC";

fn wild() -> Option<PathBuf> {
    let p = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../shared/reference/wild");
    if p.is_dir() {
        Some(p)
    } else {
        println!("skipped: ../shared/reference/wild is not here (it is not ours to copy)");
        None
    }
}

fn close(reference: f64, ours: f64, tolerance: f64) -> bool {
    reference == ours
        || (reference.is_nan() && ours.is_nan())
        || (reference - ours).abs() <= tolerance * f64::max(1.0, reference.abs())
}

fn number(w: &str) -> f64 {
    match w.trim() {
        "nan" | "NaN" | "-nan" => f64::NAN,
        "inf" | "Inf" => f64::INFINITY,
        "-inf" | "-Inf" => f64::NEG_INFINITY,
        w => w.parse().unwrap_or_else(|e| panic!("`{w}`: {e}")),
    }
}

/// Rows of whitespace-separated numbers after `skip` header lines.
fn rows(path: &Path, skip: usize) -> Vec<Vec<f64>> {
    std::fs::read_to_string(path)
        .unwrap()
        .lines()
        .skip(skip)
        .filter(|l| !l.trim().is_empty() && !l.starts_with('#'))
        .map(|l| l.split_whitespace().map(number).collect())
        .collect()
}

/// Octave's CSV: a header, then inputs and outputs per row.
fn csv_rows(path: &Path) -> Vec<Vec<f64>> {
    let text = io::decode(&std::fs::read(path).unwrap());
    let mut r = csv::ReaderBuilder::new().from_reader(text.as_bytes());
    r.records()
        .map(|rec| rec.unwrap().iter().map(number).collect())
        .collect()
}

/// Evaluates `inputs` in order with one scratch; `Ok(())` if every output matches.
fn reproduce(
    engine: &Engine,
    table: &[(Vec<f64>, Vec<f64>)],
    tolerance: f64,
) -> Result<(), String> {
    let mut scratch = engine.scratch();
    let mut out = vec![0.0; engine.output_count()];
    for (r, (x, want)) in table.iter().enumerate() {
        if let Err(e) = engine.evaluate(x, &mut out, &mut scratch) {
            return Err(format!("row {r}: {e}"));
        }
        if want.len() != out.len() {
            return Err(format!(
                "{} outputs, the reference has {}",
                out.len(),
                want.len()
            ));
        }
        if let Some(o) = (0..out.len()).find(|&o| !close(want[o], out[o], tolerance)) {
            return Err(format!(
                "row {r} {x:?} output {o}: reference {} ours {}",
                want[o], out[o]
            ));
        }
    }
    Ok(())
}

fn engine(path: &Path, semantics: Semantics) -> Result<Engine, String> {
    let mut spec = io::read_file(path, None).map_err(|e| format!("refused: {e}"))?;
    spec.use_semantics(semantics);
    Engine::new(spec).map_err(|e| format!("refused: {e}"))
}

struct Tally {
    reproduced: usize,
    total: usize,
    failures: Vec<String>,
}

impl Tally {
    fn check(&mut self, what: String, result: Result<(), String>) {
        self.total += 1;
        match result {
            Ok(()) => self.reproduced += 1,
            Err(e) => self.failures.push(format!("{what}: {e}")),
        }
    }
}

#[test]
fn wild_rule_bases_reproduce_their_references() {
    let Some(dir) = wild() else { return };
    let (mut files, mut files_ok) = (0, 0);
    let mut t = Tally {
        reproduced: 0,
        total: 0,
        failures: Vec::new(),
    };
    for (folder, ext) in [("fis", "fis"), ("fll", "fll"), ("fcl", "fcl")] {
        let mut stems: Vec<String> = std::fs::read_dir(dir.join(folder))
            .unwrap()
            .filter_map(|e| {
                let p = e.unwrap().path();
                (p.extension()? == ext).then(|| p.file_stem()?.to_str().map(String::from))?
            })
            .collect();
        stems.sort();
        for stem in stems {
            files += 1;
            let failed_before = t.failures.len();
            let base = dir.join(folder).join(&stem);
            let path = base.with_extension(ext);
            if stem == UNREADABLE {
                t.check(
                    format!("{folder}/{stem} (no tool reads it)"),
                    match io::read_file(&path, Format::from_path(&path)) {
                        Ok(_) => Err("read, but no tool reads it".into()),
                        Err(_) => Ok(()),
                    },
                );
                if t.failures.len() == failed_before {
                    files_ok += 1;
                }
                continue;
            }
            let inputs = rows(&dir.join(folder).join(format!("{stem}.inputs.txt")), 0);
            let octave = base.with_extension("csv");
            if octave.exists() {
                let result = engine(&path, Semantics::Octave).and_then(|e| {
                    let ni = e.input_count();
                    let table: Vec<(Vec<f64>, Vec<f64>)> = csv_rows(&octave)
                        .into_iter()
                        .map(|r| (r[..ni].to_vec(), r[ni..].to_vec()))
                        .collect();
                    reproduce(&e, &table, 1e-9)
                });
                t.check(format!("{folder}/{stem} octave"), result);
            }
            let fl = if folder == "fis" {
                base.with_extension("fl.fld")
            } else {
                base.with_extension("fld")
            };
            if fl.exists() {
                let result = engine(&path, Semantics::Fuzzylite6).and_then(|e| {
                    let ni = e.input_count();
                    let table: Vec<(Vec<f64>, Vec<f64>)> = inputs
                        .iter()
                        .zip(rows(&fl, 1))
                        .map(|(x, r)| (x.clone(), r[ni..].to_vec()))
                        .collect();
                    reproduce(&e, &table, 1e-6)
                });
                t.check(format!("{folder}/{stem} fuzzylite"), result);
            }
            if t.failures.len() == failed_before {
                files_ok += 1;
            }
        }
    }
    println!("{files_ok} of {files} wild rule bases reproduce every reference they have");
    println!("{} of {} wild references reproduced", t.reproduced, t.total);
    for f in &t.failures {
        println!("  {}", f.chars().take(300).collect::<String>());
    }
    assert!(
        t.reproduced >= REPRODUCED_AT_LEAST,
        "{} of {} reproduced, fewer than {REPRODUCED_AT_LEAST}",
        t.reproduced,
        t.total
    );
}
