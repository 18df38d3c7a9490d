//! Helpers shared by the integration tests: the paper engine and the reference tables.

#![allow(dead_code, clippy::expect_used, clippy::unwrap_used)]

use fuzzy_core::Engine;
use std::path::PathBuf;

/// The crate's `testdata/` folder (in the packaged crate too).
pub fn testdata() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("testdata")
}

/// A file or folder of the workspace outside the crate (`relative` to the workspace root):
/// fuzzylite's GPL-3.0 examples and the workspace's example rule bases, which no published
/// crate carries. `None`, saying so, where it is absent (as in the packaged crate).
pub fn workspace_path(relative: &str) -> Option<PathBuf> {
    let p = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("..")
        .join(relative);
    if p.exists() {
        Some(p)
    } else {
        println!("skipped: `{relative}` is not here (it stays outside the published crate)");
        None
    }
}

/// The folder of fuzzylite's example engines (`testdata/fuzzylite-examples` of the workspace).
pub fn fuzzylite_examples_dir() -> Option<PathBuf> {
    workspace_path("testdata/fuzzylite-examples")
}

/// The shipped paper rule base.
pub fn paper_yaml() -> String {
    fuzzy_core::io::yaml::PAPER_TABLE1.to_string()
}

/// The paper engine with the given defuzzifier.
pub fn paper_engine(defuzzifier: &str) -> Engine {
    let e = Engine::from_yaml_str(&paper_yaml()).expect("paper engine builds");
    e.with_defuzzifier(defuzzifier.parse().expect("spec"))
        .expect("defuzzifier")
}

/// Rows `(e, ec, u)` of a reference CSV under `testdata/paper-engine/`.
pub fn reference(name: &str) -> Vec<[f64; 3]> {
    let path = testdata().join("paper-engine").join(name);
    let mut r = csv::Reader::from_path(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    r.records()
        .map(|rec| {
            let rec = rec.expect("record");
            let f = |i: usize| rec[i].trim().parse::<f64>().expect("number");
            [f(0), f(1), f(2)]
        })
        .collect()
}

/// The largest absolute difference between the engine and a reference table, and where.
pub fn max_error(engine: &Engine, rows: &[[f64; 3]]) -> (f64, [f64; 3]) {
    let mut s = engine.scratch();
    let mut out = [0.0];
    let mut worst = (0.0, [0.0; 3]);
    for row in rows {
        engine
            .evaluate(&row[..2], &mut out, &mut s)
            .expect("evaluates");
        let d = (out[0] - row[2]).abs();
        assert!(d.is_finite(), "non-finite at {row:?}: {}", out[0]);
        if d > worst.0 {
            worst = (d, *row);
        }
    }
    worst
}

/// The stems of the files of `dir` with extension `ext`, sorted.
#[allow(dead_code)] // not every test binary lists a folder
pub fn stems(dir: &std::path::Path, ext: &str) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .filter_map(|e| {
            let p = e.unwrap().path();
            (p.extension()? == ext).then(|| p.file_stem().unwrap().to_string_lossy().into_owned())
        })
        .collect();
    names.sort();
    names
}
