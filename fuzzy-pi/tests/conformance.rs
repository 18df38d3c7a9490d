//! The two closed-loop reference runs of `testdata/` reproduced sample by sample, and
//! the sampled-loop analysis predicting which is stable.

#![allow(clippy::unwrap_used, clippy::expect_used)]

use fuzzy_core::Engine;
use fuzzy_pi::{Controller, FuzzyPi, FuzzyPiConfig, Rate, StateSpace, analysis};
use std::path::PathBuf;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn engine(defuzzifier: &str) -> Engine {
    Engine::from_yaml_str(fuzzy_core::io::yaml::PAPER_TABLE1)
        .unwrap()
        .with_defuzzifier(defuzzifier.parse().unwrap())
        .unwrap()
}

/// `(t, r, y, u)` rows.
fn reference(name: &str) -> Vec<[f64; 4]> {
    let text = std::fs::read_to_string(root().join("testdata").join(name)).unwrap();
    text.lines()
        .skip(1)
        .map(|l| {
            let v: Vec<f64> = l.split(',').map(|x| x.parse().unwrap()).collect();
            [v[0], v[1], v[2], v[3]]
        })
        .collect()
}

const TS: f64 = 1e-3;
const TAU: f64 = 0.05;

fn controller(rate: Rate, defuzzifier: &str) -> FuzzyPi {
    let mut cfg = FuzzyPiConfig::paper_table3(TS);
    cfg.rate = rate;
    FuzzyPi::new(engine(defuzzifier), cfg).unwrap()
}

/// Runs the reference loop: y(k+1) = a y(k) + (1 - a) u(k), r = 1, y(0) = 0.
fn run(c: &mut FuzzyPi, n: usize) -> Vec<[f64; 4]> {
    let a = (-TS / TAU).exp();
    let mut y = 0.0;
    (0..n)
        .map(|k| {
            let u = c.update(1.0, y).unwrap();
            let row = [k as f64 * TS, 1.0, y, u];
            y = a * y + (1.0 - a) * u;
            row
        })
        .collect()
}

fn max_dev(ours: &[[f64; 4]], theirs: &[[f64; 4]]) -> (f64, usize) {
    let mut worst = (0.0, 0);
    for (k, (a, b)) in ours.iter().zip(theirs).enumerate() {
        assert!((a[0] - b[0]).abs() < 1e-12, "time column at {k}");
        let d = (a[2] - b[2]).abs().max((a[3] - b[3]).abs());
        if d > worst.0 {
            worst = (d, k);
        }
    }
    worst
}

#[test]
fn stable_run_with_the_exact_centroid_to_1e9() {
    let theirs = reference("incremental_ec_difference_exact.csv");
    assert_eq!(theirs.len(), 2001);
    let ours = run(&mut controller(Rate::Difference, "centroid"), theirs.len());
    let (d, k) = max_dev(&ours, &theirs);
    println!("stable run: max |dy|, |du| = {d:.3e} at sample {k}");
    assert!(d < 1e-9, "{d} at sample {k}");
    assert!((ours[2000][2] - 1.0).abs() < 1e-6, "settles at y = 1");
}

#[test]
fn unstable_run_with_the_octave_centroid_to_1e6() {
    let theirs = reference("incremental_ec_over_ts_octave_n1001.csv");
    let ours = run(
        &mut controller(Rate::PerSecond, "centroid-trapezoid:1001"),
        theirs.len(),
    );
    let (d, k) = max_dev(&ours, &theirs);
    println!("unstable run: max |dy|, |du| = {d:.3e} at sample {k}");
    assert!(d < 1e-6, "{d} at sample {k}");
    assert!(
        (ours[2000][2] - 2.543).abs() < 1e-3,
        "bounded oscillation, y = 2.54 at 2 s"
    );
}

#[test]
fn reset_replays_the_run_exactly() {
    let mut c = controller(Rate::Difference, "centroid");
    let first = run(&mut c, 300);
    c.reset();
    let again = run(&mut c, 300);
    assert_eq!(first, again);
}

#[test]
fn sampled_analysis_predicts_both_runs() {
    let plant = StateSpace::first_order(TAU, 1.0).unwrap();
    let stable = analysis::analyse(&controller(Rate::Difference, "centroid"), &plant).unwrap();
    assert!(stable.sampled.stable && stable.sampled.agree, "{stable:?}");
    assert!(stable.sampled.residual.unwrap() < 1e-9);
    let unstable = analysis::analyse(&controller(Rate::PerSecond, "centroid"), &plant).unwrap();
    assert!(
        !unstable.sampled.stable && unstable.sampled.agree,
        "{unstable:?}"
    );
    // A continuous-time analysis of the same gains does not see it.
    assert!(
        unstable.continuous.stable,
        "continuous view: {:?}",
        unstable.continuous.eigenvalues
    );
    println!(
        "stable: margin {:.4}, unstable: margin {:.4}",
        stable.margin, unstable.margin
    );
}

#[test]
fn critical_k_ec_is_about_0_12() {
    // Bisect the k_ec at which the sampled loop (ec per second) loses stability.
    let plant = StateSpace::first_order(TAU, 1.0).unwrap();
    let stable_at = |k_ec: f64| {
        let mut cfg = FuzzyPiConfig::paper_table3(TS);
        cfg.rate = Rate::PerSecond;
        cfg.k_ec = k_ec;
        let c = FuzzyPi::new(engine("centroid"), cfg).unwrap();
        let g = fuzzy_pi::linearize::local_gains(c.engine(), 0.0, 0.0).unwrap();
        let [k1, k2] = analysis::loop_gains(&c, g).unwrap();
        fuzzy_pi::stability::analyse(
            &plant,
            k1,
            k2,
            fuzzy_pi::stability::LoopForm::Pi,
            fuzzy_pi::stability::Time::Discrete { ts: TS },
        )
        .unwrap()
        .stable
    };
    let (mut lo, mut hi) = (0.01, 0.17);
    assert!(stable_at(lo) && !stable_at(hi));
    for _ in 0..40 {
        let mid = 0.5 * (lo + hi);
        if stable_at(mid) { lo = mid } else { hi = mid }
    }
    println!("critical k_ec = {lo:.5}");
    assert!((lo - 0.12).abs() < 0.01, "{lo}");
}
