//! Conformance of the paper engine against fuzzylite 7, Octave 7.3 (fuzzy-logic-toolkit 0.4.6),
//! an independent closed-form computation, and (for comparison only) scikit-fuzzy 0.5.
//! The data are in the crate's `testdata/paper-engine/` (see its README for provenance).

#![allow(clippy::unwrap_used, clippy::expect_used)]

mod common;
use common::*;

fn check(file: &str, defuzzifier: &str, tol: f64) {
    let mut engine = paper_engine(defuzzifier);
    if file.starts_with("fuzzylite") {
        // fuzzylite's rule: an activation below 1e-6 does not fire.
        engine = engine.with_firing_threshold(1e-6).unwrap();
    }
    let rows = reference(file);
    assert!(rows.len() >= 121 * 121, "{file} has {} rows", rows.len());
    let (err, at) = max_error(&engine, &rows);
    println!("{file} with {defuzzifier}: max |error| = {err:.3e} at {at:?}");
    assert!(
        err <= tol,
        "{file} with {defuzzifier}: max |error| = {err:e} at {at:?}"
    );
}

#[test]
fn exact_centroid_matches_closed_form_reference() {
    check("exact.csv", "centroid", 1e-12);
}

#[test]
fn midpoint_matches_fuzzylite_res100_every_row() {
    check(
        "fuzzylite_midpoint_res100.csv",
        "centroid-midpoint:100",
        1e-12,
    );
}

#[test]
fn midpoint_matches_fuzzylite_res1000_every_row() {
    check(
        "fuzzylite_midpoint_res1000.csv",
        "centroid-midpoint:1000",
        1e-12,
    );
}

#[test]
fn trapezoid_matches_octave_n101() {
    check("octave_n101.csv", "centroid-trapezoid:101", 1e-12);
}

#[test]
fn trapezoid_matches_octave_n1001() {
    check("octave_n1001.csv", "centroid-trapezoid:1001", 1e-12);
}

#[test]
fn fuzzylite_firing_threshold_matters() {
    // Without fuzzylite's 1e-6 firing rule the midpoint rule is 2.4e-5 away from fuzzylite.
    let (err, _) = max_error(
        &paper_engine("centroid-midpoint:100"),
        &reference("fuzzylite_midpoint_res100.csv"),
    );
    assert!(err > 1e-5, "{err}");
    let compatible = paper_engine("centroid").fuzzylite_compatible(1000).unwrap();
    let (err, _) = max_error(&compatible, &reference("fuzzylite_midpoint_res1000.csv"));
    assert!(err < 1e-12, "{err}");
}

#[test]
fn fuzzylite_rows_outside_the_universe_are_present_and_matched() {
    let rows = reference("fuzzylite_midpoint_res100.csv");
    let outside = rows
        .iter()
        .filter(|r| r[0].abs() > 6.0 || r[1].abs() > 6.0)
        .count();
    assert!(
        outside > 500,
        "expected the random rows in [-7, 7]^2, found {outside} outside"
    );
}

/// scikit-fuzzy interpolates input memberships from its sampled universe; we do not emulate it.
/// This reports how far its numbers are from the exact centroid, and checks they are as far as
/// its documentation of the method implies (and no farther, or the data would be suspect).
#[test]
fn scikit_fuzzy_distance_from_exact_is_reported() {
    let exact = paper_engine("centroid");
    for (file, expected) in [("skfuzzy_n101.csv", 9.5e-3), ("skfuzzy_n1001.csv", 1.0e-4)] {
        let (err, at) = max_error(&exact, &reference(file));
        println!("scikit-fuzzy {file}: max |skfuzzy - exact| = {err:.3e} at {at:?}");
        assert!(
            err > 0.5 * expected && err < 2.0 * expected,
            "{file}: {err:e}"
        );
    }
}

/// MATLAB's own centroid (sum(x mu)/sum(mu) on 101 points) is far coarser than the others; no
/// MATLAB output is available, so this checks our implementation of the formula against a
/// direct computation on the tabulated grid, and its known distance from the exact centroid.
#[test]
fn matlab_samples_convention() {
    let samples = paper_engine("centroid-samples:101");
    let exact = reference("exact.csv");
    let (err, _) = max_error(&samples, &exact);
    println!("MATLAB sum(x mu)/sum(mu), n = 101: max |error| vs exact = {err:.3e}");
    assert!(err > 5e-2 && err < 1e-1, "{err}");
    // Direct formula at one point.
    let engine = paper_engine("centroid");
    let spec = engine.spec();
    let mf: Vec<_> = spec.outputs[0]
        .terms
        .iter()
        .map(|t| t.function.clone())
        .collect();
    let (e, ec) = (1.3, -2.7);
    let mu_e: Vec<f64> = spec.inputs[0]
        .terms
        .iter()
        .map(|t| t.function.degree(e))
        .collect();
    let mu_ec: Vec<f64> = spec.inputs[1]
        .terms
        .iter()
        .map(|t| t.function.degree(ec))
        .collect();
    let table = &spec.rules.tables[0];
    let mut cut = [0.0f64; 7];
    for (r, row) in table.cells.iter().enumerate() {
        for (c, cell) in row.iter().enumerate() {
            let k = spec.outputs[0]
                .terms
                .iter()
                .position(|t| &t.name == cell)
                .unwrap();
            cut[k] = cut[k].max(mu_e[c].min(mu_ec[r]));
        }
    }
    let (mut s0, mut s1) = (0.0, 0.0);
    for i in 0..101 {
        let x = -6.0 + 12.0 * i as f64 / 100.0;
        let y = (0..7)
            .map(|k| cut[k].min(mf[k].degree(x)))
            .fold(0.0, f64::max);
        s0 += y;
        s1 += x * y;
    }
    let u = samples.eval(&[e, ec]).unwrap()[0];
    assert!((u - s1 / s0).abs() < 1e-13, "{u} vs {}", s1 / s0);
}
