//! Sweeps: the force error of each law against the process disturbance's level, against the
//! sensor noise's level, against the process disturbance's bandwidth (its frequency), against
//! the fuzzy PIs' EC filter, against the gains, and with Table 1 as printed and made
//! symmetric, each apart, with 95 % bands over seeds; where the fuzzy PIs win and where they
//! lose, in one figure.

use crate::config::Config;
use crate::control::ForceLaw;
use crate::error::Result;
use crate::report::mean_ci;
use crate::scenario::{Scenario, run_all};
use std::path::{Path, PathBuf};

/// The process disturbance levels swept (N, sensor noise off).
pub const PROCESS_LEVELS: [f64; 5] = [0.0, 5.0, 10.0, 20.0, 40.0];
/// The sensor noise levels swept (N, process disturbance off).
pub const SENSOR_LEVELS: [f64; 5] = [0.0, 2.5, 5.0, 10.0, 20.0];
/// The process disturbance bandwidths swept (Hz; at the configuration's process sigma, sensor
/// noise off).
pub const BANDWIDTHS: [f64; 6] = [2.0, 5.0, 10.0, 20.0, 50.0, 100.0];
/// The fuzzy PI's EC filter time constants swept (s; 0: no filter), the configuration's
/// interference on (the PIs have no EC: their lines are flat).
pub const EC_FILTERS: [f64; 5] = [0.0, 0.002, 0.005, 0.01, 0.02];
/// The gain multiples swept: the PI at that multiple of the configuration's `(K_P, K_I)`,
/// the fuzzy PI at `gain_factor` 1 (its small-signal integral gain the same multiple; the
/// matched PI runs at the fuzzy PI's small-signal gains) and the positional fuzzy PI's
/// `k_fp`, `k_fi` scaled together to the same `K_I`; the configuration's interference on.
pub const GAINS: [f64; 6] = [0.5, 1.0, 2.0, 4.0, 6.0, 8.0];
/// The rule bases swept: 0 the configured one, 1 Table 1 made symmetric
/// (`builtin:paper_table1_symmetric`); the configuration's interference on.
pub const RULE_BASES: [f64; 2] = [0.0, 1.0];
/// What a sweep varies (the others held: sensor noise off for the process and bandwidth
/// sweeps, the process disturbance off for the sensor sweep, the configuration's interference
/// for the EC filter and gain sweeps).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Sweep {
    /// The process disturbance's sigma.
    Process,
    /// The sensor noise's sigma.
    Sensor,
    /// The process disturbance's bandwidth, at the configuration's sigma.
    Bandwidth,
    /// The fuzzy PI's EC filter.
    EcFilter,
    /// Every law's gains, as one multiple of the configuration's (Table 3's by default).
    Gain,
    /// The fuzzy PIs' rule base: the configured one (Table 1 as printed by default) or Table 1
    /// made symmetric at its two asymmetric cells (the PIs' lines are flat).
    RuleBase,
}

impl Sweep {
    /// Every sweep, in the order of the figure's panels.
    pub const ALL: [Sweep; 6] = [
        Sweep::Process,
        Sweep::Sensor,
        Sweep::Bandwidth,
        Sweep::EcFilter,
        Sweep::Gain,
        Sweep::RuleBase,
    ];

    /// Its name in the outputs.
    pub fn name(self) -> &'static str {
        match self {
            Sweep::Process => "process",
            Sweep::Sensor => "sensor",
            Sweep::Bandwidth => "bandwidth",
            Sweep::EcFilter => "ec_filter",
            Sweep::Gain => "gain",
            Sweep::RuleBase => "rule_base",
        }
    }

    /// The levels it runs at.
    pub fn levels(self) -> &'static [f64] {
        match self {
            Sweep::Process => &PROCESS_LEVELS,
            Sweep::Sensor => &SENSOR_LEVELS,
            Sweep::Bandwidth => &BANDWIDTHS,
            Sweep::EcFilter => &EC_FILTERS,
            Sweep::Gain => &GAINS,
            Sweep::RuleBase => &RULE_BASES,
        }
    }

    /// A level's unit.
    pub fn unit(self) -> &'static str {
        match self {
            Sweep::Process | Sweep::Sensor => "N",
            Sweep::Bandwidth => "Hz",
            Sweep::EcFilter => "s",
            Sweep::Gain => "x",
            Sweep::RuleBase => "",
        }
    }

    /// The rule base at `level` of this sweep: `configured`, or the symmetric Table 1.
    fn rule_base(self, level: f64, configured: &fuzzy_core::Engine) -> Result<fuzzy_core::Engine> {
        match self {
            Sweep::RuleBase if level > 0.0 => {
                fuzzy_core::Engine::from_yaml_str(fuzzy_core::io::yaml::PAPER_TABLE1_SYMMETRIC)
                    .map_err(|e| crate::error::Error::Config(format!("the symmetric Table 1: {e}")))
            }
            Sweep::Process
            | Sweep::Sensor
            | Sweep::Bandwidth
            | Sweep::EcFilter
            | Sweep::Gain
            | Sweep::RuleBase => Ok(configured.clone()),
        }
    }

    /// `cfg` at `level` of this sweep.
    fn apply(self, cfg: &mut Config, level: f64) {
        let i = &mut cfg.interference;
        match self {
            Sweep::Process => (i.process_sigma, i.sensor_sigma) = (level, 0.0),
            Sweep::Sensor => (i.process_sigma, i.sensor_sigma) = (0.0, level),
            Sweep::Bandwidth => (i.process_bandwidth, i.sensor_sigma) = (level, 0.0),
            Sweep::EcFilter => cfg.control.fuzzy.ec_filter = level,
            // The fuzzy PI's gain is `gain_factor` times the PI's: at 1, both laws (and the
            // matched PI, then the PI itself) run at the same small-signal gains.
            // The positional fuzzy PI's k_fp and k_fi scale together, its K_I to the PI's.
            Sweep::Gain => {
                let p = &mut cfg.control.fuzzy_positional;
                let scale = level * cfg.control.force_pi.ki / (p.k_fi * p.k_e);
                (p.k_fp, p.k_fi) = (p.k_fp * scale, p.k_fi * scale);
                cfg.control.force_pi.kp *= level;
                cfg.control.force_pi.ki *= level;
                cfg.control.fuzzy.gain_factor = 1.0;
            }
            // The rule base is not in the configuration: see `rule_base`.
            Sweep::RuleBase => {}
        }
    }
}
/// The laws compared.
pub const LAWS: [ForceLaw; 4] = [
    ForceLaw::Pi,
    ForceLaw::PiMatched,
    ForceLaw::FuzzyPi,
    ForceLaw::FuzzyPiPositional,
];

/// One point of a sweep: a law at a level, its RMS force error's mean and band over seeds.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct Point {
    /// The sweep's name ([`Sweep::name`]).
    pub kind: &'static str,
    /// The law.
    pub law: ForceLaw,
    /// The level: a sigma (N), a bandwidth (Hz), a time constant (s) or a gain multiple.
    pub level: f64,
    /// Its unit.
    pub unit: &'static str,
    /// Mean RMS force error (N).
    pub rms_n: f64,
    /// Its 95 % interval over seeds (N).
    pub ci95: [f64; 2],
    /// Mean max force error (N).
    pub max_n: f64,
}

/// How many runs [`run`] makes for `seeds` seeds.
pub fn runs(seeds: usize) -> usize {
    Sweep::ALL.iter().map(|s| s.levels().len()).sum::<usize>() * LAWS.len() * seeds
}

/// Runs the sweeps over `seeds` seeds on `threads` threads.
pub fn run(
    cfg: &Config,
    engine: &fuzzy_core::Engine,
    seeds: usize,
    threads: usize,
    progress: &(dyn Fn() + Sync),
) -> Result<Vec<Point>> {
    let scenarios: Vec<Scenario> = LAWS
        .iter()
        .map(|&law| Scenario {
            law,
            interference: true,
        })
        .collect();
    let mut points = Vec::new();
    for sweep in Sweep::ALL {
        for &level in sweep.levels() {
            let mut c = cfg.clone();
            sweep.apply(&mut c, level);
            let engine = sweep.rule_base(level, engine)?;
            for o in run_all(&c, &scenarios, seeds, &engine, threads, progress)? {
                let rms: Vec<f64> = o.per_seed.iter().map(|m| m.force_error_rms_n).collect();
                let (rms_n, ci95) = mean_ci(&rms);
                points.push(Point {
                    kind: sweep.name(),
                    law: o.scenario.law,
                    level,
                    unit: sweep.unit(),
                    rms_n,
                    ci95,
                    max_n: o.metrics.force_error_max_n,
                });
            }
        }
    }
    Ok(points)
}

/// The files [`write()`] and the `sweep` command write, as found in `dir`, if its
/// `sweeps.json` says they were made with `cfg`; else why they are not used.
pub fn found(dir: &Path, cfg: &Config) -> std::result::Result<Vec<PathBuf>, String> {
    let json = dir.join("sweeps.json");
    let text = std::fs::read_to_string(&json).map_err(|_| {
        format!(
            "no sweep in {} (`robot-6pus-upu sweep --out {}` makes one)",
            dir.display(),
            dir.display()
        )
    })?;
    let recorded: serde_json::Value =
        serde_json::from_str(&text).map_err(|e| format!("{}: {e}", json.display()))?;
    let ours = serde_json::to_string(cfg).map_err(|e| e.to_string())?;
    if recorded.get("config").and_then(|c| c.as_str()) != Some(ours.as_str()) {
        return Err(format!(
            "the sweep in {} was run with another configuration: run `robot-6pus-upu sweep` again with this one",
            dir.display()
        ));
    }
    Ok(["sweeps.csv", "fig_sweeps.svg", "sweeps.json"]
        .iter()
        .map(|f| dir.join(f))
        .filter(|p| p.is_file())
        .collect())
}

/// Writes `sweeps.csv` and `fig_sweeps.svg` into `dir`: the files written.
pub fn write(dir: &Path, points: &[Point]) -> std::io::Result<Vec<PathBuf>> {
    let csv = dir.join("sweeps.csv");
    let mut text = String::from("kind,law,level,unit,rms_n,rms_ci95_lo,rms_ci95_hi,max_n\n");
    for p in points {
        text += &format!(
            "{},{},{},{},{},{},{},{}\n",
            p.kind,
            p.law.name(),
            p.level,
            p.unit,
            p.rms_n,
            p.ci95[0],
            p.ci95[1],
            p.max_n
        );
    }
    std::fs::write(&csv, text)?;
    let svg = dir.join("fig_sweeps.svg");
    figure(&svg, points).map_err(|e| std::io::Error::other(e.to_string()))?;
    Ok(vec![csv, svg])
}

/// Six panels (process, sensor, bandwidth, EC filter, gain, rule base): each law's mean RMS error against
/// the level, its band drawn as the interval's two bounds.
fn figure(path: &Path, points: &[Point]) -> fuzzy_core::plot::Plot {
    use plotters::prelude::*;
    let root = SVGBackend::new(path, (2000, 1000)).into_drawing_area();
    root.fill(&WHITE)?;
    let panels = root.split_evenly((2, 3));
    let colours = [
        RGBColor(30, 120, 200),
        RGBColor(90, 170, 90),
        RGBColor(200, 30, 30),
        RGBColor(200, 120, 0),
    ];
    for (panel, sweep) in panels.iter().zip(Sweep::ALL) {
        let unit = sweep.unit();
        let here: Vec<&Point> = points.iter().filter(|p| p.kind == sweep.name()).collect();
        let top = here.iter().map(|p| p.level).fold(0.0, f64::max);
        let x_max = if top > 0.0 { top } else { 1.0 };
        let y_max = here.iter().map(|p| p.ci95[1]).fold(1.0, f64::max) * 1.1;
        let (title, x_desc) = match sweep {
            Sweep::Process => (
                "RMS force error against the process disturbance (sensor noise off)",
                format!("process sigma [{unit}]"),
            ),
            Sweep::Sensor => (
                "RMS force error against the sensor noise (process disturbance off)",
                format!("sensor sigma [{unit}]"),
            ),
            Sweep::Bandwidth => (
                "RMS force error against the disturbance's bandwidth (sensor noise off)",
                format!("process bandwidth [{unit}]"),
            ),
            Sweep::EcFilter => (
                "RMS force error against the fuzzy PI's EC filter (0: none; interference on)",
                format!("EC filter time constant [{unit}]"),
            ),
            Sweep::Gain => (
                "RMS force error against the gains (multiple of Table 3's; interference on)",
                "gain multiple".to_string(),
            ),
            Sweep::RuleBase => (
                "RMS force error: Table 1 as printed (0) and symmetric (1); interference on",
                "rule base".to_string(),
            ),
        };
        let mut chart = ChartBuilder::on(panel)
            .caption(title, ("sans-serif", 16))
            .margin(10)
            .x_label_area_size(40)
            .y_label_area_size(50)
            .build_cartesian_2d(0.0..x_max, 0.0..y_max)?;
        chart
            .configure_mesh()
            .x_desc(x_desc)
            .y_desc("RMS force error [N]")
            .draw()?;
        for (law, colour) in LAWS.iter().zip(colours) {
            let mine: Vec<&&Point> = here.iter().filter(|p| p.law == *law).collect();
            let line = |f: fn(&Point) -> f64| -> Vec<(f64, f64)> {
                mine.iter().map(|p| (p.level, f(p))).collect()
            };
            chart
                .draw_series(LineSeries::new(line(|p| p.rms_n), colour.stroke_width(2)))?
                .label(law.name())
                .legend(move |(x, y)| PathElement::new([(x, y), (x + 20, y)], colour));
            for bound in [line(|p| p.ci95[0]), line(|p| p.ci95[1])] {
                chart.draw_series(LineSeries::new(bound, colour.mix(0.35)))?;
            }
        }
        chart
            .configure_series_labels()
            .border_style(BLACK)
            .background_style(WHITE.mix(0.8))
            .position(SeriesLabelPosition::UpperLeft)
            .draw()?;
    }
    root.present()?;
    Ok(())
}
