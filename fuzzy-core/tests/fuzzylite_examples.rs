//! Conformance with fuzzylite: every engine of fuzzylite's examples (`testdata/fuzzylite-examples`,
//! GPL-3.0 material, see its NOTICE.md), read from its `.fll`, reproduces its `.fld` dataset to
//! 1e-6, rows evaluated in file order with one scratch (some engines keep state: lock-previous).

#![allow(clippy::unwrap_used, clippy::expect_used)]

use fuzzy_core::io::fld::{self, Dataset};
use fuzzy_core::io::fll;
use fuzzy_core::{Engine, EngineSpec};
use std::path::{Path, PathBuf};

const TOLERANCE: f64 = 1e-6;

mod common;

/// The examples' folder; the tests are skipped (and say so) where it is absent.
fn dir() -> Option<PathBuf> {
    common::fuzzylite_examples_dir()
}

fn dataset(dir: &Path, name: &str) -> Dataset {
    fld::read_file(dir.join(format!("{name}.fld"))).unwrap()
}

fn spec(dir: &Path, name: &str) -> EngineSpec {
    fll::read_file(dir.join(format!("{name}.fll"))).unwrap()
}

fn same(a: f64, b: f64) -> bool {
    (a.is_nan() && b.is_nan()) || (a - b).abs() <= TOLERANCE
}

/// Evaluates every row in order; returns the rows (index, expected, got) that differ.
fn run(engine: &Engine, data: &Dataset) -> Vec<(usize, Vec<f64>, Vec<f64>)> {
    let ni = engine.input_count();
    let no = engine.output_count();
    let names: Vec<&str> = engine.input_names().chain(engine.output_names()).collect();
    assert_eq!(
        names, data.names,
        "the dataset's columns are the engine's variables"
    );
    let mut scratch = engine.scratch();
    let mut out = vec![0.0; no];
    let mut bad = Vec::new();
    for (r, row) in data.rows.iter().enumerate() {
        assert_eq!(row.len(), ni + no);
        engine.evaluate(&row[..ni], &mut out, &mut scratch).unwrap();
        if !row[ni..].iter().zip(&out).all(|(e, g)| same(*e, *g)) {
            bad.push((r, row[ni..].to_vec(), out.clone()));
        }
    }
    bad
}

fn check(name: &str) {
    let Some(dir) = dir() else { return };
    let engine = Engine::new(spec(&dir, name)).unwrap();
    let data = dataset(&dir, name);
    assert_eq!(data.rows.len(), 1024, "{name}");
    let bad = run(&engine, &data);
    assert!(
        bad.is_empty(),
        "{name}: {} rows differ by more than {TOLERANCE}, e.g. row {:?}",
        bad.len(),
        bad.first()
    );
}

#[test]
fn mamdani_all_terms() {
    check("mamdani_AllTerms");
}

#[test]
fn mamdani_simple_dimmer() {
    check("mamdani_SimpleDimmer");
}

#[test]
fn mamdani_matlab_shower() {
    check("mamdani_matlab_shower");
}

#[test]
fn mamdani_matlab_tipper() {
    check("mamdani_matlab_tipper");
}

#[test]
fn mamdani_octave_tip_calculator() {
    check("mamdani_octave_mamdani_tip_calculator");
}

#[test]
fn takagi_sugeno_simple_dimmer() {
    check("takagi-sugeno_SimpleDimmer");
}

#[test]
fn takagi_sugeno_approximation() {
    check("takagi-sugeno_approximation");
}

#[test]
fn takagi_sugeno_octave_linear_tip_calculator() {
    check("takagi-sugeno_octave_linear_tip_calculator");
}

/// mamdani_Laundry's dataset was made by fuzzylite 6, whose MeanOfMaximum differs from
/// fuzzylite 7's, which this project follows: fuzzylite 6 took the middle of the *first* plateau
/// of the maximum (ties to within 1e-6) and fuzzylite 7 takes the mean of *all* grid points where
/// the set is maximal. Where the aggregated Detergent set has two separate maximal plateaus the
/// two differ. The test recomputes Detergent's aggregated set independently from the engine's
/// terms and rules, and checks that in every row that differs from the dataset (a) the fuzzylite
/// 6 rule gives the dataset's value and (b) the fuzzylite 7 rule gives ours. Where no rule
/// fires, fuzzylite 6 gave the default (nan) and fuzzylite 7 reads the maxima of the empty set,
/// every grid point a maximum: the mean of the midpoints (40 and 10). Every other row (Cycle
/// always, Detergent elsewhere) matches the dataset to 1e-6.
#[test]
fn mamdani_laundry() {
    let Some(dir) = dir() else { return };
    let spec = spec(&dir, "mamdani_Laundry");
    let engine = Engine::new(spec.clone()).unwrap();
    let data = dataset(&dir, "mamdani_Laundry");
    let bad = run(&engine, &data);
    let mf = |var: usize, term: &str, out: bool| {
        let v = if out {
            &spec.outputs[var].terms
        } else {
            &spec.inputs[var].terms
        };
        v.iter().find(|t| t.name == term).unwrap().function.clone()
    };
    let (small, normal) = (mf(0, "small", false), mf(0, "normal", false));
    let (low, high) = (mf(1, "low", false), mf(1, "high", false));
    let (less, usual, more) = (
        mf(0, "less_than_usual", true),
        mf(0, "usual", true),
        mf(0, "more_than_usual", true),
    );
    let eq = |a: f64, b: f64| (a - b).abs() < 1e-6;
    let mut empty = 0;
    for (r, expected, got) in &bad {
        if expected.iter().all(|e| e.is_nan()) {
            assert!(
                (got[0] - 40.0).abs() < 1e-9 && (got[1] - 10.0).abs() < 1e-9,
                "row {r}: {got:?}"
            );
            empty += 1;
            continue;
        }
        // Only Detergent differs.
        assert!(same(expected[1], got[1]), "row {r}: Cycle differs");
        let (load, dirt) = (data.rows[*r][0], data.rows[*r][1]);
        let (s, n) = (small.degree(load), normal.degree(load));
        let (l, h) = (low.degree(dirt), high.degree(dirt));
        let cut = |a: f64| if a >= 1e-6 { a } else { 0.0 };
        let c_less = cut(s.min(1.0 - h)).max(cut(n.min(l)));
        let c_usual = cut(s.min(h));
        let c_more = cut(n.min(h));
        let set = |x: f64| {
            c_less
                .min(less.degree(x))
                .max(c_usual.min(usual.degree(x)))
                .max(c_more.min(more.degree(x)))
        };
        let (lo, hi, res) = (0.0, 80.0, 500);
        let dx = (hi - lo) / res as f64;
        let xs: Vec<f64> = (0..res).map(|i| lo + (i as f64 + 0.5) * dx).collect();
        // fuzzylite 6: the first plateau, ties to within 1e-6.
        let (mut ymax, mut xs0, mut xs1, mut plateau) = (-1.0f64, lo, hi, false);
        for &x in &xs {
            let y = set(x);
            if y > ymax && !eq(y, ymax) {
                (ymax, xs0, xs1, plateau) = (y, x, x, true);
            } else if plateau && eq(y, ymax) {
                xs1 = x;
            } else if y < ymax && !eq(y, ymax) {
                plateau = false;
            }
        }
        let v6 = 0.5 * (xs0 + xs1);
        // fuzzylite 7: the mean of all maximal points, exact ties.
        let top = xs.iter().map(|&x| set(x)).fold(f64::NEG_INFINITY, f64::max);
        let maxima: Vec<f64> = xs.iter().copied().filter(|&x| set(x) == top).collect();
        let v7 = maxima.iter().sum::<f64>() / maxima.len() as f64;
        assert!(
            (v6 - expected[0]).abs() < TOLERANCE,
            "row {r}: fuzzylite 6's rule gives {v6}, the dataset {}",
            expected[0]
        );
        assert!(
            (v7 - got[0]).abs() < TOLERANCE,
            "row {r}: fuzzylite 7's rule gives {v7}, we {}",
            got[0]
        );
        assert!((v6 - v7).abs() > 1.0, "row {r}: two plateaus far apart");
    }
    // 44 of 1024 rows have two maximal plateaus, 32 no rule fired; the rest match the dataset.
    assert_eq!((bad.len() - empty, empty), (44, 32));
}
