//! `robot-6pus-upu compare [--out DIR] [--seeds N] [--config FILE]`: the showcase. Runs PI and
//! fuzzy PI, without and with interference, and the feedforward-only baseline; prints the figures
//! of merit; writes `summary.json`, one CSV per scenario and the figures into DIR (default `out/`).

#![forbid(unsafe_code)]

use clap::{Parser, Subcommand};
use robot_6pus_upu::config::Config;
use robot_6pus_upu::{report, scenario};
use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

#[derive(Parser)]
#[command(
    name = "robot-6pus-upu",
    version,
    about = "The 6PUS-UPU parallel robot under hybrid position/force control: PI against fuzzy PI"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Run every scenario and write the summary, time series and figures.
    Compare {
        /// Output folder.
        #[arg(long, default_value = "out")]
        out: PathBuf,
        /// Seeds the interference scenarios are averaged over (1 to 1000).
        #[arg(long, default_value_t = 5, value_parser = clap::value_parser!(u16).range(1..=1000))]
        seeds: u16,
        /// A configuration file (a copy of the shipped robot-6pus-upu/config/robot.yaml).
        #[arg(long)]
        config: Option<PathBuf>,
        /// Gains `tune` wrote: every law runs at its own optimum, and the summary's
        /// `comparisons.tuned` says so.
        #[arg(long)]
        tuned: Option<PathBuf>,
    },
    /// Sweep the force error of the PI, the matched PI, the fuzzy PI and the positional fuzzy
    /// PI against the process disturbance's level, the sensor noise's level, the
    /// disturbance's bandwidth, the fuzzy PIs' EC filter, the gains and the rule base (Table 1
    /// as printed and symmetric) (95% bands over seeds): sweeps.csv, fig_sweeps.svg and
    /// sweeps.json in DIR.
    Sweep {
        /// Output folder.
        #[arg(long, default_value = "out/sweeps")]
        out: PathBuf,
        /// Seeds per level (2 to 100).
        #[arg(long, default_value_t = 5, value_parser = clap::value_parser!(u16).range(2..=100))]
        seeds: u16,
        /// A configuration file.
        #[arg(long)]
        config: Option<PathBuf>,
        /// Gains `tune` wrote.
        #[arg(long)]
        tuned: Option<PathBuf>,
    },
    /// Tune the PI, the fuzzy PI and the positional fuzzy PI at their own optimum (same method, same budget) on
    /// training seeds (1001 on), and write their gains for `compare --tuned`.
    Tune {
        /// The file to write.
        #[arg(long, default_value = "out/tuned.yaml")]
        out: PathBuf,
        /// A configuration file to start from.
        #[arg(long)]
        config: Option<PathBuf>,
        /// Training seeds with interference (1 to 20).
        #[arg(long, default_value_t = 3)]
        train_seeds: usize,
        /// Nelder-Mead iterations per law (1 to 1000).
        #[arg(long, default_value_t = 40, value_parser = clap::value_parser!(u16).range(1..=1000))]
        iterations: u16,
    },
}

/// The fuzzy PI's rule base `name` (`builtin:paper_table1`, or a path relative to the
/// configuration file).
fn load_rule_base(name: &str, config_dir: Option<&Path>) -> Result<fuzzy_core::Engine, String> {
    fuzzy_core::io::read_named(name, config_dir)
        .and_then(fuzzy_core::Engine::new)
        .map_err(|e| format!("control.fuzzy.rule_base `{name}`: {e}"))
}

/// The configuration at `config` (the shipped one without it).
fn load_config(config: Option<&Path>) -> Result<Config, String> {
    match config {
        Some(p) => {
            let text = fuzzy_core::io::read_text(p, fuzzy_core::io::yaml::MAX_BYTES)
                .map_err(|e| e.to_string())?;
            Config::from_yaml(&text).map_err(|e| format!("{}: {e}", p.display()))
        }
        None => Config::default_config().map_err(|e| e.to_string()),
    }
}

fn tune(
    out: &Path,
    config: Option<&Path>,
    train_seeds: usize,
    iterations: usize,
) -> Result<(), String> {
    let cfg = load_config(config)?;
    let engine = load_rule_base(&cfg.control.fuzzy.rule_base, config.and_then(Path::parent))?;
    let command = format!(
        "robot-6pus-upu tune{} --train-seeds {train_seeds} --iterations {iterations} --out {}",
        config.map_or(String::new(), |p| format!(" --config {}", p.display())),
        out.display()
    );
    let start = std::time::Instant::now();
    let tuned = robot_6pus_upu::tuning::tune(&cfg, &engine, train_seeds, iterations, command)
        .map_err(|e| e.to_string())?;
    if let Some(dir) = out.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    }
    std::fs::write(out, tuned.to_yaml()).map_err(|e| format!("{}: {e}", out.display()))?;
    let r = &tuned.tuning;
    println!(
        "PI (kp, ki) = ({:.4}, {:.4}): cost {:.3} -> {:.3} N in {} simulations",
        tuned.force_pi.kp, tuned.force_pi.ki, r.pi_cost[0], r.pi_cost[1], r.evaluations[0]
    );
    println!(
        "fuzzy PI (k_e, k_ec, gain_factor) = ({:.4}, {:.5}, {:.4}): cost {:.3} -> {:.3} N in {} simulations",
        tuned.fuzzy.k_e,
        tuned.fuzzy.k_ec,
        tuned.fuzzy.gain_factor,
        r.fuzzy_cost[0],
        r.fuzzy_cost[1],
        r.evaluations[1]
    );
    if let (Some(p), Some((c, n))) = (&tuned.fuzzy_positional, r.positional) {
        println!(
            "positional fuzzy PI (k_e, k_ec, k_fp, k_fi) = ({:.4}, {:.5}, {:.4}, {:.4}): cost {:.3} -> {:.3} N in {n} simulations",
            p.k_e, p.k_ec, p.k_fp, p.k_fi, c[0], c[1]
        );
    }
    println!(
        "{:.1} s. Wrote {}: judge with robot-6pus-upu compare --tuned {}",
        start.elapsed().as_secs_f64(),
        out.display(),
        out.display()
    );
    Ok(())
}

/// The configuration with `tuned`'s gains applied, if given.
fn with_tuned(
    mut cfg: Config,
    tuned: Option<&Path>,
) -> Result<(Config, Option<robot_6pus_upu::tuning::Tuned>), String> {
    let Some(p) = tuned else {
        return Ok((cfg, None));
    };
    let text =
        fuzzy_core::io::read_text(p, fuzzy_core::io::yaml::MAX_BYTES).map_err(|e| e.to_string())?;
    let t = robot_6pus_upu::tuning::Tuned::from_yaml(&text)
        .map_err(|e| format!("{}: {e}", p.display()))?;
    t.apply(&mut cfg);
    cfg.validate()
        .map_err(|e| format!("{}: the tuned gains: {e}", p.display()))?;
    Ok((cfg, Some(t)))
}

fn sweep(
    out: &Path,
    seeds: usize,
    config: Option<&Path>,
    tuned: Option<&Path>,
) -> Result<(), String> {
    let (cfg, _) = with_tuned(load_config(config)?, tuned)?;
    let engine = load_rule_base(&cfg.control.fuzzy.rule_base, config.and_then(Path::parent))?;
    std::fs::create_dir_all(out).map_err(|e| format!("{}: {e}", out.display()))?;
    let threads = fuzzy_core::available_threads();
    let runs = robot_6pus_upu::sweep::runs(seeds);
    let bar = if std::io::stdout().is_terminal() {
        indicatif::ProgressBar::new(runs as u64)
    } else {
        indicatif::ProgressBar::hidden()
    };
    let points = robot_6pus_upu::sweep::run(&cfg, &engine, seeds, threads, &|| bar.inc(1))
        .map_err(|e| e.to_string())?;
    bar.finish_and_clear();
    let files = robot_6pus_upu::sweep::write(out, &points)
        .map_err(|e| format!("{}: {e}", out.display()))?;
    // The configuration is recorded (as its JSON text: numbers do not round-trip through a
    // parse), so that `compare` uses this sweep only with it.
    let json = serde_json::json!({ "points": points, "files": files.iter().map(|f| f.display().to_string()).collect::<Vec<_>>(), "config": serde_json::to_string(&cfg).map_err(|e| e.to_string())? });
    std::fs::write(out.join("sweeps.json"), format!("{json:#}\n"))
        .map_err(|e| format!("{}: {e}", out.display()))?;
    println!(
        "{:<10} {:<12} {:>11} {:>10} {:>22}",
        "sweep", "law", "level", "RMS [N]", "95% interval"
    );
    for p in &points {
        println!(
            "{:<10} {:<12} {:>8} {:<2} {:>10.2} {:>10.2} .. {:<10.2}",
            p.kind,
            p.law.name(),
            format!("{}", p.level),
            p.unit,
            p.rms_n,
            p.ci95[0],
            p.ci95[1]
        );
    }
    println!(
        "Wrote {}/sweeps.csv, fig_sweeps.svg, sweeps.json",
        out.display()
    );
    Ok(())
}

/// The figures of merit of `outcomes`, one scenario per line, with the gains they ran at.
fn print_table(outcomes: &[scenario::Outcome], cfg: &Config) {
    println!(
        "{:<34} {:>5} {:>15} {:>12} {:>12} {:>34} {:>10} {:>9}",
        "scenario",
        "seeds",
        "K_P, K_I",
        "eF6 max [N]",
        "eF6 RMS [N]",
        "max position error 1..5 [um]",
        "internal",
        "peak [A]"
    );
    for o in outcomes {
        let m = &o.metrics;
        let pos: Vec<String> = m
            .position_error_max_mm
            .iter()
            .map(|v| format!("{:.1}", v * 1e3))
            .collect();
        let gains = o
            .scenario
            .law
            .small_signal_gains(cfg)
            .map_or("-".to_string(), |(kp, ki)| format!("{kp:.2}, {ki:.2}"));
        println!(
            "{:<34} {:>5} {:>15} {:>12.2} {:>12.2} {:>34} {:>10.2e} {:>9.2}",
            o.scenario.name(),
            o.seeds,
            gains,
            m.force_error_max_n,
            m.force_error_rms_n,
            pos.join(" "),
            m.internal_force_index,
            m.peak_current_a
        );
    }
}

fn compare(
    out: &Path,
    seeds: usize,
    config: Option<&Path>,
    tuned: Option<&Path>,
) -> Result<(), String> {
    let (cfg, tuned) = with_tuned(load_config(config)?, tuned)?;
    let engine = load_rule_base(&cfg.control.fuzzy.rule_base, config.and_then(Path::parent))?;
    std::fs::create_dir_all(out).map_err(|e| format!("{}: {e}", out.display()))?;
    let runs = scenario::Scenario::runs(&scenario::Scenario::ALL, seeds)
        + scenario::Scenario::runs(&scenario::Scenario::PAPER, seeds);
    let bar = if std::io::stdout().is_terminal() {
        let b = indicatif::ProgressBar::new(runs as u64);
        b.set_style(
            indicatif::ProgressStyle::with_template("{bar:40} {pos}/{len} runs {msg}")
                .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
        );
        b
    } else {
        indicatif::ProgressBar::hidden()
    };
    let start = std::time::Instant::now();
    let threads = fuzzy_core::available_threads();
    let outcomes = scenario::run_all(
        &cfg,
        &scenario::Scenario::ALL,
        seeds,
        &engine,
        threads,
        &|| bar.inc(1),
    )
    .map_err(|e| match config {
        Some(p) => format!("{}: {e}", p.display()),
        None => e.to_string(),
    })?;
    // The paper's literal settings, beside the configured ones.
    let paper = cfg.paper_settings();
    paper
        .validate()
        .map_err(|e| format!("the paper's literal settings: {e}"))?;
    let paper_outcomes = scenario::run_all(
        &paper,
        &scenario::Scenario::PAPER,
        seeds,
        &engine,
        threads,
        &|| bar.inc(1),
    )
    .map_err(|e| format!("the paper's literal settings: {e}"))?;
    bar.finish_and_clear();
    let wall = start.elapsed().as_secs_f64();
    // The force loop in the frequency domain: measured on the simulation, about 2 s.
    let mut frequency = robot_6pus_upu::frequency::analyse(&cfg, 32, threads)
        .map_err(|e| format!("frequency response: {e}"))?;
    frequency.paper_laws = robot_6pus_upu::frequency::law_margins(&paper, &frequency.plant);
    robot_6pus_upu::frequency::write(out, &frequency, cfg.control.sample_time)
        .map_err(|e| format!("writing the frequency response: {e}"))?;
    print_table(&outcomes, &cfg);
    println!(
        "\nAt the paper's literal settings (Table 3 as printed, its position PID without feedforward):"
    );
    print_table(&paper_outcomes, &paper);
    let (sweeps, sweeps_note) = match robot_6pus_upu::sweep::found(&out.join("sweeps"), &cfg) {
        Ok(files) => (files, None),
        Err(why) => (Vec::new(), Some(why)),
    };
    let run = report::Run {
        cfg: &cfg,
        outcomes: &outcomes,
        tuned: tuned.as_ref(),
        paper_cfg: &paper,
        paper_outcomes: &paper_outcomes,
        frequency: &frequency,
        sweeps: &sweeps,
        sweeps_note: sweeps_note.as_deref(),
        wall,
    };
    let (claims, comparisons) =
        report::write_summary(out, &run).map_err(|e| format!("writing summary: {e}"))?;
    report::write_csv(out, &outcomes).map_err(|e| format!("writing CSV: {e}"))?;
    robot_6pus_upu::figures::write_figures(out, &outcomes, &engine, &cfg)
        .map_err(|e| format!("writing figures: {e}"))?;
    let report_file = robot_6pus_upu::html::write(
        out,
        &robot_6pus_upu::html::Report {
            run: &run,
            claims: &claims,
            comparisons: &comparisons,
        },
    )
    .map_err(|e| format!("writing the report: {e}"))?;
    println!("\nThe paper's claims:");
    for c in &claims {
        println!(
            "  [{}] {}  {}",
            if c.holds { "holds" } else { "FAILS" },
            c.claim,
            c.numbers
        );
    }
    // With --tuned, the configuration is the tuned one: `as_configured` is `tuned`.
    let configured = match &comparisons.tuned {
        Some(t) => t,
        None => &comparisons.as_configured,
    };
    for comparison in [&comparisons.matched_gains, configured]
        .into_iter()
        .chain(&comparisons.paper_settings)
    {
        let gains: Vec<String> = comparison
            .gains
            .iter()
            .map(|(law, g)| {
                if g.kd != 0.0 {
                    format!("{law} ({:.2}, {:.2}, K_D {:.3})", g.kp, g.ki, g.kd)
                } else {
                    format!("{law} ({:.2}, {:.2})", g.kp, g.ki)
                }
            })
            .collect();
        println!(
            "\n{}\n  small-signal (K_P, K_I): {}\n  (fuzzy law minus PI, mean and 95% interval over seeds):",
            comparison.what,
            gains.join(", ")
        );
        for c in &comparison.claims {
            println!(
                "  [{}] {}: {:+.2} [{:+.2}, {:+.2}]",
                c.verdict, c.claim, c.value, c.ci95[0], c.ci95[1]
            );
        }
    }
    let opt =
        |v: Option<f64>, unit: &str| v.map_or("none measured".into(), |v| format!("{v:.1}{unit}"));
    println!(
        "\nThe force loop in the frequency domain (plant measured on the simulation, fig_bode.svg):"
    );
    for (name, m) in &frequency.laws {
        println!(
            "  {name:<19} (K_P {:.2}, K_I {:.2}, K_D {:.4}): gain margin {} at {}, phase margin {} at {}, sensitivity peak {:.2} dB, K_P limit {}",
            m.law.kp + m.law.kp_direct,
            m.law.ki,
            m.law.kd,
            opt(m.gain_margin_db, " dB"),
            opt(m.phase_crossover_hz, " Hz"),
            opt(m.phase_margin_deg, " deg"),
            opt(m.gain_crossover_hz, " Hz"),
            m.sensitivity_peak_db,
            opt(m.predicted_kp_limit, ""),
        );
    }
    for (name, m) in &frequency.paper_laws {
        println!(
            "  at the paper's literal settings, {name:<19} (K_P {:.2}, K_I {:.2}, K_D {:.4}): gain margin {}{}",
            m.law.kp + m.law.kp_direct,
            m.law.ki,
            m.law.kd,
            opt(m.gain_margin_db, " dB"),
            if m.gain_margin_db.is_some_and(|g| g < 0.0) {
                " (unstable near zero error: held only by EC's saturation)"
            } else {
                ""
            }
        );
    }
    let model = frequency.loop_model.as_ref();
    println!(
        "  the PI's K_P limit at K_I {:.2}: Nyquist on the measured plant {}, eigenvalues of fuzzy-pi's sampled loop on the identified plant {}, simulated {}",
        cfg.control.force_pi.ki,
        opt(frequency.predicted_kp_limit, ""),
        opt(model.and_then(|m| m.kp_limit), ""),
        opt(frequency.simulated_kp_limit, "")
    );
    match model {
        Some(m) => println!(
            "  (the plant identified as a sampled order-{} model: fit within {:.1} % at every frequency measured, poles within radius {:.3})",
            m.a.len(),
            100.0 * m.fit_max_relative_error,
            m.pole_radius
        ),
        None => println!(
            "  (the plant was not identified: {})",
            frequency
                .loop_model_error
                .as_deref()
                .unwrap_or("no reason given")
        ),
    }
    let simulated: f64 = outcomes
        .iter()
        .chain(&paper_outcomes)
        .map(|o| o.simulated)
        .sum();
    println!(
        "\n{simulated:.1} s simulated in {wall:.2} s on {threads} threads: {:.0}x real time ({:.0}x per thread). Wrote {}/summary.json, *.csv, fig*.svg and {}",
        simulated / wall,
        simulated / wall / threads as f64,
        out.display(),
        report_file.display()
    );
    Ok(())
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Compare {
            out,
            seeds,
            config,
            tuned,
        } => compare(
            &out,
            usize::from(seeds),
            config.as_deref(),
            tuned.as_deref(),
        ),
        Command::Sweep {
            out,
            seeds,
            config,
            tuned,
        } => sweep(
            &out,
            usize::from(seeds),
            config.as_deref(),
            tuned.as_deref(),
        ),
        Command::Tune {
            out,
            config,
            train_seeds,
            iterations,
        } => tune(
            &out,
            config.as_deref(),
            train_seeds,
            usize::from(iterations),
        ),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("robot-6pus-upu: {}", e.replace('\n', " "));
            ExitCode::from(1)
        }
    }
}
