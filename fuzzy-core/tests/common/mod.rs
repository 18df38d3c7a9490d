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

/// A rule base whose outputs are all weighted, with what the example and random engines do not
/// have: a Takagi-Sugeno output of triangles (each weighted by its degree at the activation), a
/// weighted sum with lock-previous and lock-range, a formula reading an output before it and one
/// after it, disabled outputs (weighted and centroid), and inputs where no rule fires.
pub const ALL_WEIGHTED: &str = r#"
name: all_weighted
inputs:
  - name: a
    range: [0, 1]
    terms:
      - { name: lo, type: trapezoid, a: -1, b: 0, c: 0.1, d: 0.4 }
      - { name: hi, type: trapezoid, a: 0.6, b: 0.9, c: 1, d: 2 }
  - name: b
    range: [0, 1]
    terms:
      - { name: small, type: trapezoid, a: -1, b: 0, c: 0.2, d: 0.7 }
      - { name: big, type: trapezoid, a: 0.3, b: 0.8, c: 1, d: 2 }
outputs:
  - name: deg
    range: [0, 1]
    defuzzifier: weighted_average
    inference: takagi_sugeno
    default: 0.25
    terms:
      - { name: d1, type: triangle, a: 0, b: 0.5, c: 1 }
      - { name: d2, type: triangle, a: 0.2, b: 0.3, c: 0.9 }
  - name: sum
    range: [0, 1.5]
    defuzzifier: weighted_sum
    default: 0
    lock_previous: true
    lock_range: true
    terms:
      - { name: c, type: constant, value: 0.9 }
      - { name: l, type: linear, coefficients: [2, 1, 0.1] }
  - name: formula
    range: [0, 10]
    defuzzifier: weighted_average
    default: .nan
    terms:
      - { name: f, type: function, expression: "sum + late * 0.5 + a" }
      - { name: k, type: constant, value: 3 }
  - name: late
    range: [0, 10]
    defuzzifier: weighted_average
    default: 1
    terms:
      - { name: m, type: linear, coefficients: [1, -1, 2] }
  - name: off
    range: [0, 1]
    defuzzifier: weighted_average
    enabled: false
    terms:
      - { name: o, type: constant, value: 0.5 }
  - name: centroid_off
    range: [0, 1]
    enabled: false
    terms:
      - { name: t, type: triangle, a: 0, b: 0.5, c: 1 }
rules:
  text:
    - if a is lo then deg is d1 and sum is c and formula is f
    - if a is hi and b is big then deg is d2 and sum is l and late is m
    - if b is small then formula is k and off is o and centroid_off is t
"#;
