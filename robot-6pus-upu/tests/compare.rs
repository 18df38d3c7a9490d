//! `robot-6pus-upu compare` end to end, on a short trajectory: the summary's fields, the CSVs and
//! the figures.

#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::path::{Path, PathBuf};
use std::process::Command;

/// Fails the test with the command's stderr unless it succeeded.
fn succeeded(out: &std::process::Output) {
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

/// Runs `command` (`compare` or `sweep`) over `seeds` seeds with `config` into `out`, and
/// fails the test unless it succeeded.
fn run_with_seeds(command: &str, seeds: u32, config: &Path, out: &Path) {
    let output = Command::new(env!("CARGO_BIN_EXE_robot-6pus-upu"))
        .args([command, "--seeds", &seeds.to_string(), "--config"])
        .arg(config)
        .arg("--out")
        .arg(out)
        .output()
        .unwrap();
    succeeded(&output);
}

/// A fresh folder `name` with a configuration of one short move (segments of `segment` s):
/// `(folder, configuration)`.
fn short_config(name: &str, segment: f64) -> (PathBuf, PathBuf) {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let config = robot_6pus_upu::params::DEFAULT_YAML
        .replace(
            "waypoints_mm: [[0, 0], [-100, -11], [0, 0], [100, 100]]",
            "waypoints_mm: [[0, 0], [20, 10]]",
        )
        .replace("segment_time: 2.0", &format!("segment_time: {segment}"))
        .replace("final_hold: 1.0", "final_hold: 0.2");
    let config_path = dir.join("short.yaml");
    std::fs::write(&config_path, config).unwrap();
    (dir, config_path)
}

#[test]
fn compare_writes_summary_csv_and_figures() {
    let (dir, config_path) = short_config("compare", 0.6);
    let out = Command::new(env!("CARGO_BIN_EXE_robot-6pus-upu"))
        .args([
            "compare",
            "--seeds",
            "2",
            "--config",
            config_path.to_str().unwrap(),
            "--out",
            dir.join("out").to_str().unwrap(),
        ])
        .output()
        .unwrap();
    succeeded(&out);
    let stdout = String::from_utf8(out.stdout).unwrap();
    assert!(
        stdout.contains("The paper's claims") && stdout.contains("real time"),
        "{stdout}"
    );
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("out/summary.json")).unwrap())
            .unwrap();
    let scenarios = summary["scenarios"].as_array().unwrap();
    assert_eq!(scenarios.len(), 10);
    assert_eq!(summary["paper_scenarios"].as_array().unwrap().len(), 6);
    for s in scenarios {
        for key in [
            "name",
            "controller",
            "interference",
            "seeds",
            "force_error_max_n",
            "force_error_rms_n",
            "position_error_max_mm",
            "internal_force_index",
            "peak_current_a",
        ] {
            assert!(!s[key].is_null(), "{key} missing in {s}");
        }
        assert_eq!(s["position_error_max_mm"].as_array().unwrap().len(), 5);
        let want_seeds = if s["interference"].as_bool().unwrap() {
            2
        } else {
            1
        };
        assert_eq!(s["seeds"].as_u64().unwrap(), want_seeds);
    }
    let claims = summary["paper_claims"].as_array().unwrap();
    assert_eq!(claims.len(), 4);
    for c in claims {
        assert!(
            c["claim"].is_string() && c["holds"].is_boolean() && c["numbers"].is_object(),
            "{c}"
        );
    }
    // The comparisons: gains per law, claims with a verdict and a 95 % interval.
    let comparisons = &summary["comparisons"];
    for (name, n) in [
        ("matched_gains", 8),
        ("as_configured", 8),
        ("paper_settings", 10),
    ] {
        let c = &comparisons[name];
        let gains = c["gains"].as_object().unwrap();
        assert!(
            gains.contains_key("fuzzy_pi")
                && gains.contains_key("fuzzy_pi_positional")
                && gains.len() == 3,
            "{c}"
        );
        let claims = c["claims"].as_array().unwrap();
        assert_eq!(claims.len(), n, "{c}");
        for claim in claims {
            let verdict = claim["verdict"].as_str().unwrap();
            assert!(
                ["holds", "fails", "undecided"].contains(&verdict),
                "{claim}"
            );
            let ci = claim["ci95"].as_array().unwrap();
            let (lo, hi, v) = (
                ci[0].as_f64().unwrap(),
                ci[1].as_f64().unwrap(),
                claim["value"].as_f64().unwrap(),
            );
            assert!(lo <= v && v <= hi, "{claim}");
        }
    }
    // The matched PI runs at the fuzzy PI's small-signal gains.
    let g = &comparisons["matched_gains"]["gains"];
    assert_eq!(g["pi_matched"], g["fuzzy_pi"]);
    assert!(comparisons["tuned"].is_null());
    // The paper's literal settings: Table 3's PI, k_ec 0.17 at equal integral gain.
    let g = &comparisons["paper_settings"]["gains"];
    assert_eq!(g["pi"]["kp"].as_f64().unwrap(), 0.65);
    assert!((g["fuzzy_pi"]["kp"].as_f64().unwrap() - 5.7 * 0.17 / 0.1).abs() < 1e-9);
    assert!(summary["realtime_factor"].as_f64().unwrap() > 0.0);
    for f in [
        "pi_clean.csv",
        "fuzzy_pi_interference.csv",
        "feedforward_clean.csv",
        "fig04_membership_functions.svg",
        "fig05_control_surface.svg",
        "fig07_force_no_interference.svg",
        "fig08_force_error_no_interference.svg",
        "fig09_force_interference.svg",
        "fig10_branch_motion.svg",
        "fig11_branch_errors.svg",
        "fig12_branch_forces.svg",
        "fig13_pose.svg",
        "fig_bode.svg",
        "report.html",
        "fuzzy_pi_positional_interference.csv",
    ] {
        let p = dir.join("out").join(f);
        assert!(
            p.metadata().map(|m| m.len() > 100).unwrap_or(false),
            "{f} missing or empty"
        );
    }
    // Bad configuration: one line, exit code 1.
    let bad = dir.join("bad.yaml");
    std::fs::write(&bad, "geometry: 1\n").unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_robot-6pus-upu"))
        .args([
            "compare",
            "--config",
            bad.to_str().unwrap(),
            "--out",
            dir.join("o2").to_str().unwrap(),
        ])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    assert_eq!(
        String::from_utf8(out.stderr)
            .unwrap()
            .trim_end()
            .lines()
            .count(),
        1
    );
}

/// Bad configurations as the command reports them (reliability F12 and the config item of
/// issue 15): the path as given, once; no echo of a file that is not a configuration; a rule
/// base whose surface gives no gain refused by what is wrong with it, not as "k_du NaN".
#[test]
fn bad_configurations_say_what_and_where() {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("bad-configs");
    std::fs::create_dir_all(&dir).unwrap();
    let run = |config: &Path| {
        let out = Command::new(env!("CARGO_BIN_EXE_robot-6pus-upu"))
            .args(["compare", "--seeds", "1", "--config"])
            .arg(config)
            .arg("--out")
            .arg(dir.join("out"))
            .output()
            .unwrap();
        assert_eq!(out.status.code(), Some(1));
        String::from_utf8(out.stderr).unwrap()
    };
    let secret = dir.join("notes.yaml");
    std::fs::write(
        &secret,
        "a secret sentence that is not yaml mapping at all ".repeat(20),
    )
    .unwrap();
    let err = run(&secret);
    assert!(err.contains("not a YAML mapping"), "{err}");
    assert!(!err.contains("secret sentence"), "{err}");
    let sugeno = dir.join("sugeno.yaml");
    let tip = Path::new(env!("CARGO_MANIFEST_DIR")).join("../examples/rule-bases/sugeno_tip.yaml");
    let text = robot_6pus_upu::params::DEFAULT_YAML.replace(
        "rule_base: builtin:paper_table1",
        &format!("rule_base: {}", tip.display()),
    );
    std::fs::write(&sugeno, text).unwrap();
    let err = run(&sugeno);
    assert!(err.contains("control.fuzzy.rule_base"), "{err}");
    assert!(
        err.contains("no rule fires") && !err.contains("NaN"),
        "{err}"
    );
    let missing = dir.join("missing.yaml");
    let text = robot_6pus_upu::params::DEFAULT_YAML
        .replace("rule_base: builtin:paper_table1", "rule_base: nowhere.yaml");
    std::fs::write(&missing, text).unwrap();
    let err = run(&missing);
    assert!(err.contains("rule_base `nowhere.yaml`"), "{err}");
    assert_eq!(err.matches("missing.yaml").count(), 0, "{err}");
}

/// `tune` writes gains that `compare --tuned` reads: every law at its own optimum, the
/// summary's `comparisons.tuned` filled, the training seeds not among the judged ones.
#[test]
fn tune_then_compare_tuned() {
    let (dir, config_path) = short_config("tune", 0.4);
    let tuned = dir.join("tuned.yaml");
    let exe = env!("CARGO_BIN_EXE_robot-6pus-upu");
    let out = Command::new(exe)
        .args([
            "tune",
            "--train-seeds",
            "1",
            "--iterations",
            "2",
            "--config",
        ])
        .arg(&config_path)
        .arg("--out")
        .arg(&tuned)
        .output()
        .unwrap();
    succeeded(&out);
    let t = robot_6pus_upu::tuning::Tuned::from_yaml(&std::fs::read_to_string(&tuned).unwrap())
        .unwrap();
    assert_eq!(t.tuning.train_seeds, [1001]);
    assert!(t.tuning.pi_cost[1] <= t.tuning.pi_cost[0]);
    assert!(t.tuning.fuzzy_cost[1] <= t.tuning.fuzzy_cost[0]);
    let out = Command::new(exe)
        .args(["compare", "--seeds", "2", "--config"])
        .arg(&config_path)
        .arg("--tuned")
        .arg(&tuned)
        .arg("--out")
        .arg(dir.join("out"))
        .output()
        .unwrap();
    succeeded(&out);
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("out/summary.json")).unwrap())
            .unwrap();
    let tuned_cmp = &summary["comparisons"]["tuned"];
    assert_eq!(
        tuned_cmp["claims"].as_array().unwrap().len(),
        8,
        "{tuned_cmp}"
    );
    // The positional fuzzy PI runs at its own tuned gains.
    let p = t.fuzzy_positional.as_ref().unwrap();
    let pos = &tuned_cmp["gains"]["fuzzy_pi_positional"];
    assert_eq!(pos["ki"].as_f64().unwrap(), p.k_fi * p.k_e);
    let pi = &tuned_cmp["gains"]["pi"];
    assert_eq!(pi["kp"].as_f64().unwrap(), t.force_pi.kp);
    assert_eq!(pi["ki"].as_f64().unwrap(), t.force_pi.ki);
    // The fuzzy PI keeps its own tuned gain: gain_factor times the reference ki.
    let fz = &tuned_cmp["gains"]["fuzzy_pi"];
    let want = t.fuzzy.gain_factor * t.fuzzy.reference_ki;
    assert!(
        (fz["ki"].as_f64().unwrap() - want).abs() <= 1e-9 * want,
        "{fz}"
    );
}

/// `sweep` writes its table, figure and JSON, one point per law and level, each mean inside
/// its band.
#[test]
fn sweep_writes_bands() {
    let (dir, config_path) = short_config("sweep", 0.3);
    run_with_seeds("sweep", 2, &config_path, &dir.join("out"));
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("out/sweeps.json")).unwrap())
            .unwrap();
    let points = json["points"].as_array().unwrap();
    assert_eq!(points.len(), (5 + 5 + 6 + 5 + 6 + 2) * 4);
    // The rule-base sweep runs the symmetric Table 1 at level 1: the fuzzy PI moves, the PI not.
    let at = |law: &str, level: f64| {
        points
            .iter()
            .find(|p| p["kind"] == "rule_base" && p["law"] == law && p["level"] == level)
            .map(|p| p["rms_n"].as_f64().unwrap())
            .unwrap()
    };
    assert_ne!(at("fuzzy_pi", 0.0), at("fuzzy_pi", 1.0));
    assert_eq!(at("pi", 0.0), at("pi", 1.0));
    for p in points {
        let (lo, v, hi) = (
            p["ci95"][0].as_f64().unwrap(),
            p["rms_n"].as_f64().unwrap(),
            p["ci95"][1].as_f64().unwrap(),
        );
        assert!(lo <= v && v <= hi, "{p}");
    }
    for f in ["sweeps.csv", "fig_sweeps.svg"] {
        assert!(
            dir.join("out").join(f).metadata().unwrap().len() > 100,
            "{f}"
        );
    }
}

/// The first headless browser found on the PATH (Debian's `chromium`, or Chrome).
fn browser() -> Option<&'static str> {
    [
        "chromium",
        "chromium-browser",
        "google-chrome",
        "google-chrome-stable",
    ]
    .into_iter()
    .find(|b| {
        Command::new(b)
            .arg("--version")
            .output()
            .is_ok_and(|o| o.status.success())
    })
}

/// `report.html` renders in a real headless browser: every figure it embeds loads (the page's
/// own script counts them into its title), and the verdict tables are there. Skipped, saying
/// so, where no browser is installed (`.ci/run` installs Debian's chromium).
#[test]
fn report_renders_in_a_headless_browser() {
    let (dir, config_path) = short_config("report", 0.3);
    run_with_seeds("compare", 2, &config_path, &dir.join("out"));
    let report = dir.join("out/report.html");
    let html = std::fs::read_to_string(&report).unwrap();
    // Self-contained: nothing fetched from elsewhere.
    assert!(!html.contains("http://") && !html.contains("https://"));
    assert!(
        !html.contains("src=\"fig"),
        "a figure is linked, not embedded"
    );
    let figures = robot_6pus_upu::figures::FIGURES.len() - 1; // no sweep run here
    assert_eq!(html.matches("<img ").count(), figures);
    let Some(browser) = browser() else {
        eprintln!("skipped: no headless browser on the PATH (apt-get install chromium)");
        return;
    };
    let url = format!("file://{}", report.canonicalize().unwrap().display());
    let dom = Command::new(browser)
        .args([
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--virtual-time-budget=10000",
            "--dump-dom",
        ])
        .arg(&url)
        .output()
        .unwrap();
    assert!(
        dom.status.success(),
        "{}",
        String::from_utf8_lossy(&dom.stderr)
    );
    let dom = String::from_utf8_lossy(&dom.stdout);
    let want = format!("<title>rendered {figures} of {figures} figures</title>");
    assert!(dom.contains(&want), "{}", &dom[..dom.len().min(400)]);
    for section in [
        "Matched small-signal gains",
        "The paper's literal settings",
        "Settings",
    ] {
        assert!(dom.contains(section), "{section} missing");
    }
    let shot = dir.join("out/report.png");
    let out = Command::new(browser)
        .args([
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--hide-scrollbars",
            "--window-size=1200,2000",
        ])
        .arg(format!("--screenshot={}", shot.display()))
        .arg(&url)
        .output()
        .unwrap();
    assert!(out.status.success());
    assert!(shot.metadata().map(|m| m.len() > 20_000).unwrap_or(false));
}
