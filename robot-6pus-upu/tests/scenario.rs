//! Short-horizon closed-loop runs of each controller: tracking bounds, determinism, and the two
//! current models against each other.

#![allow(clippy::unwrap_used, clippy::expect_used)]

use robot_6pus_upu::config::{Config, CurrentModel};
use robot_6pus_upu::control::ForceLaw;
use robot_6pus_upu::scenario;
use robot_6pus_upu::sim::Simulation;

/// The default configuration on a 1.2 s trajectory: one 0.8 s move of 30 mm.
fn short() -> Config {
    let mut c = Config::default_config().unwrap();
    c.trajectory.waypoints_mm = vec![[0.0, 0.0], [30.0, -20.0]];
    c.trajectory.initial_hold = 0.2;
    c.trajectory.segment_time = 0.8;
    c.trajectory.final_hold = 0.2;
    c
}

fn engine() -> fuzzy_core::Engine {
    fuzzy_core::Engine::from_yaml_str(fuzzy_core::io::yaml::PAPER_TABLE1).unwrap()
}

#[test]
fn every_controller_tracks_on_a_short_move() {
    let cfg = short();
    let e = engine();
    for (law, force_bound) in [
        (ForceLaw::Feedforward, 100.0),
        (ForceLaw::Pi, 50.0),
        (ForceLaw::FuzzyPi, 50.0),
    ] {
        let samples = Simulation::new(&cfg, law, false, 1, Some(&e))
            .unwrap()
            .run()
            .unwrap();
        assert!((samples.last().unwrap().t - 1.2).abs() < 1e-9);
        let m = scenario::metrics(&samples, 0.3);
        println!("{law:?}: {m:?}");
        assert!(m.force_error_max_n < force_bound, "{law:?}: {m:?}");
        assert!(
            m.position_error_max_mm.iter().all(|&v| v < 0.05),
            "{law:?}: {m:?}"
        );
        assert!(m.peak_current_a < 25.0);
        // The platform ends where the trajectory does.
        let last = samples.last().unwrap();
        for k in 0..5 {
            assert!((last.rho_d[k] - last.rho[k]).abs() < 1e-5);
        }
    }
}

#[test]
fn feedback_beats_feedforward_without_interference() {
    let cfg = short();
    let e = engine();
    let run = |law| {
        scenario::metrics(
            &Simulation::new(&cfg, law, false, 1, Some(&e))
                .unwrap()
                .run()
                .unwrap(),
            0.3,
        )
    };
    let (ff, pi, fz) = (
        run(ForceLaw::Feedforward),
        run(ForceLaw::Pi),
        run(ForceLaw::FuzzyPi),
    );
    assert!(
        pi.force_error_rms_n < ff.force_error_rms_n && fz.force_error_rms_n < ff.force_error_rms_n,
        "{ff:?} {pi:?} {fz:?}"
    );
}

#[test]
fn same_seed_same_bits() {
    let cfg = short();
    let e = engine();
    let a = Simulation::new(&cfg, ForceLaw::FuzzyPi, true, 7, Some(&e))
        .unwrap()
        .run()
        .unwrap();
    let b = Simulation::new(&cfg, ForceLaw::FuzzyPi, true, 7, Some(&e))
        .unwrap()
        .run()
        .unwrap();
    let c = Simulation::new(&cfg, ForceLaw::FuzzyPi, true, 8, Some(&e))
        .unwrap()
        .run()
        .unwrap();
    let bits = |s: &[robot_6pus_upu::sim::Sample]| {
        s.iter()
            .map(|x| (x.f6.to_bits(), x.rho[2].to_bits()))
            .collect::<Vec<_>>()
    };
    assert_eq!(bits(&a), bits(&b));
    assert_ne!(bits(&a), bits(&c));
}

#[test]
fn full_and_reduced_current_models_agree() {
    let mut cfg = short();
    let e = engine();
    let reduced = Simulation::new(&cfg, ForceLaw::Pi, false, 1, Some(&e))
        .unwrap()
        .run()
        .unwrap();
    cfg.servo.current_model = CurrentModel::Full;
    let full = Simulation::new(&cfg, ForceLaw::Pi, false, 1, Some(&e))
        .unwrap()
        .run()
        .unwrap();
    let (mut df, mut dp) = (0.0f64, 0.0f64);
    for (a, b) in reduced.iter().zip(&full).filter(|(a, _)| a.t > 0.3) {
        df = df.max((a.f6 - b.f6).abs());
        dp = dp.max(
            (0..5)
                .map(|k| (a.rho[k] - b.rho[k]).abs())
                .fold(0.0, f64::max),
        );
    }
    println!(
        "full vs reduced current model: max |df6| = {df:.3} N, max |drho| = {:.3} um",
        dp * 1e6
    );
    assert!(df < 5.0 && dp < 5e-6, "{df} N, {dp} m");
}

#[test]
fn paper_pid_variant_runs_and_lags_without_feedforward() {
    let mut cfg = short();
    let e = engine();
    let pp = scenario::metrics(
        &Simulation::new(&cfg, ForceLaw::Pi, false, 1, Some(&e))
            .unwrap()
            .run()
            .unwrap(),
        0.3,
    );
    cfg.control.position_law = robot_6pus_upu::config::PositionLaw::PaperPid;
    let pid = scenario::metrics(
        &Simulation::new(&cfg, ForceLaw::Pi, false, 1, Some(&e))
            .unwrap()
            .run()
            .unwrap(),
        0.3,
    );
    let worst = |m: &scenario::Metrics| m.position_error_max_mm.iter().copied().fold(0.0, f64::max);
    println!(
        "max position error: P/PI/PI with feedforward {:.4} mm, paper PID {:.4} mm",
        worst(&pp),
        worst(&pid)
    );
    assert!(
        worst(&pid) > 10.0 * worst(&pp),
        "the PID without feedforward lags: {} vs {}",
        worst(&pid),
        worst(&pp)
    );
    assert!(worst(&pid) < 20.0);
}

#[test]
fn a_trajectory_through_a_singularity_is_refused() {
    let mut cfg = short();
    cfg.trajectory.waypoints_mm = vec![[0.0, 0.0], [400.0, 0.0]];
    let err = Simulation::new(&cfg, ForceLaw::Pi, false, 1, Some(&engine()))
        .err()
        .unwrap();
    assert!(
        err.to_string().contains("leg") || err.to_string().contains("cond"),
        "{err}"
    );
}

#[test]
fn bad_configurations_are_refused() {
    let text =
        robot_6pus_upu::params::DEFAULT_YAML.replace("sample_time: 0.0005", "sample_time: 0.0007");
    let err = Config::from_yaml(&text).unwrap_err().to_string();
    assert!(err.contains("whole multiple"), "{err}");
    let text =
        robot_6pus_upu::params::DEFAULT_YAML.replace("current_limit: 25.0", "current_limit: -1");
    assert!(
        Config::from_yaml(&text)
            .unwrap_err()
            .to_string()
            .contains("servo.current_limit")
    );
    let cfg = Config::default_config().unwrap();
    assert!(Simulation::new(&cfg, ForceLaw::FuzzyPi, false, 1, None).is_err());
    // Bounded before anything runs (the reliability reproducers F6 and F7): a simulated time
    // that never ends, a step that would take terabytes.
    let yaml = robot_6pus_upu::params::DEFAULT_YAML;
    let endless = regex_free_replace(yaml, "segment_time:", "segment_time: 1.0e9 #");
    let err = Config::from_yaml(&endless).unwrap_err().to_string();
    assert!(err.contains("at most 3600 s"), "{err}");
    let tiny = regex_free_replace(
        &regex_free_replace(yaml, "  step:", "  step: 1.0e-9 #"),
        "sample_time:",
        "sample_time: 1.0e-9 #",
    );
    let err = Config::from_yaml(&tiny).unwrap_err().to_string();
    assert!(err.contains("steps, at most"), "{err}");
}

/// `text` with the first line that starts (after spaces) with `key` replaced by the same
/// indentation and `with`, the rest of the line kept after it.
fn regex_free_replace(text: &str, key: &str, with: &str) -> String {
    let mut done = false;
    text.lines()
        .map(|l| {
            if !done && l.trim_start().starts_with(key.trim_start()) {
                done = true;
                let indent = &l[..l.len() - l.trim_start().len()];
                format!(
                    "{indent}{}{}",
                    with.trim_start(),
                    &l.trim_start()[key.trim_start().len()..]
                )
            } else {
                l.to_string()
            }
        })
        .collect::<Vec<_>>()
        .join("\n")
}

#[test]
fn threads_do_not_change_the_outcome() {
    let mut cfg = short();
    cfg.trajectory.segment_time = 0.3;
    let e = engine();
    let scenarios = [
        scenario::Scenario {
            law: ForceLaw::FuzzyPi,
            interference: true,
        },
        scenario::Scenario {
            law: ForceLaw::Pi,
            interference: false,
        },
    ];
    let one = scenario::run_all(&cfg, &scenarios, 3, &e, 1, &|| ()).unwrap();
    let two = scenario::run_all(&cfg, &scenarios, 3, &e, 2, &|| ()).unwrap();
    for (a, b) in one.iter().zip(&two) {
        assert_eq!(a.metrics, b.metrics);
        assert_eq!(a.seeds, b.seeds);
        assert_eq!(a.samples.len(), b.samples.len());
    }
    assert_eq!(one[0].seeds, 3);
    assert_eq!(one[1].seeds, 1);
}
