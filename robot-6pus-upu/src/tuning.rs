//! Each force law at its own optimum: the PI's `(kp, ki)`, the fuzzy PI's
//! `(k_e, k_ec, gain_factor)` and the positional fuzzy PI's `(k_e, k_ec, k_fp, k_fi)` tuned by the same method (fuzzy-tune's Nelder-Mead, argmin) and
//! budget on training seeds, to be judged by `compare --tuned` on seeds it never saw.
//!
//! The cost is the mean of the RMS force error without interference and its mean over the
//! training seeds with interference (N). Every gain stays within a factor [`BOX`] of where it
//! starts (the configuration's): the simulated drive accepts integral gains of thousands per
//! second that no real one would, and an unbounded search finds them.

use crate::config::Config;
use crate::control::ForceLaw;
use crate::error::{Error, Result};
use crate::scenario::metrics;
use crate::sim::Simulation;

/// The first training seed: `compare` judges on seeds 1 to 1000, so training seeds never
/// overlap them.
pub const FIRST_TRAINING_SEED: u64 = 1001;

/// How far (a factor either way) a tuned gain may move from its start.
pub const BOX: f64 = 20.0;

/// Whether every `x[i]` is within a factor [`BOX`] of `start[i]`.
fn in_box(x: &[f64], start: &[f64]) -> bool {
    x.iter().zip(start).all(|(x, s)| {
        let r = x / s;
        (1.0 / BOX..=BOX).contains(&r)
    })
}

/// What `robot-6pus-upu tune` found, and how.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Tuned {
    /// The PI's gains.
    pub force_pi: crate::config::ForcePi,
    /// The fuzzy PI's scalings.
    pub fuzzy: FuzzyGains,
    /// The positional fuzzy PI's gains (absent in files written before it was tuned: then it
    /// runs at the configuration's).
    #[serde(default)]
    pub fuzzy_positional: Option<crate::config::FuzzyPositional>,
    /// How they were found.
    pub tuning: Record,
}

/// The fuzzy PI's tuned scalings.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FuzzyGains {
    /// Error scaling (1/N).
    pub k_e: f64,
    /// Error-rate scaling (s/N).
    pub k_ec: f64,
    /// Multiple of `reference_ki` the fuzzy PI's small-signal integral gain is.
    pub gain_factor: f64,
    /// The PI integral gain `gain_factor` multiplies (the configuration's when tuned: the
    /// fuzzy PI's gain must not move with the PI's own tuning).
    pub reference_ki: f64,
}

/// How the gains were found.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Record {
    /// The optimiser.
    pub method: String,
    /// The training seeds (interference).
    pub train_seeds: Vec<u64>,
    /// The most iterations each law had.
    pub iterations: usize,
    /// `[start, tuned]` cost of the PI (N).
    pub pi_cost: [f64; 2],
    /// `[start, tuned]` cost of the fuzzy PI (N).
    pub fuzzy_cost: [f64; 2],
    /// Simulations per law: `[PI, fuzzy PI]` cost evaluations.
    pub evaluations: [usize; 2],
    /// `[start, tuned]` cost of the positional fuzzy PI (N) and its cost evaluations.
    #[serde(default)]
    pub positional: Option<([f64; 2], usize)>,
    /// The command that reproduces the file.
    pub command: String,
}

impl Tuned {
    /// `cfg` with these gains.
    pub fn apply(&self, cfg: &mut Config) {
        cfg.control.force_pi = self.force_pi.clone();
        cfg.control.fuzzy.k_e = self.fuzzy.k_e;
        cfg.control.fuzzy.k_ec = self.fuzzy.k_ec;
        // gain_factor is relative to force_pi.ki in the configuration: keep the fuzzy PI's
        // own small-signal gain, whatever the PI's tuned ki.
        cfg.control.fuzzy.gain_factor =
            self.fuzzy.gain_factor * self.fuzzy.reference_ki / self.force_pi.ki;
        if let Some(p) = &self.fuzzy_positional {
            cfg.control.fuzzy_positional = p.clone();
        }
    }

    /// Reads a file `tune` wrote.
    pub fn from_yaml(text: &str) -> Result<Tuned> {
        fuzzy_core::io::yaml::from_str(text).map_err(|e| Error::Config(e.to_string()))
    }

    /// The file: the gains, then the record, with a comment on what it is.
    pub fn to_yaml(&self) -> String {
        let r = &self.tuning;
        let seeds: Vec<String> = r.train_seeds.iter().map(u64::to_string).collect();
        let positional = self.fuzzy_positional.as_ref().map_or(String::new(), |p| {
            format!(
                "fuzzy_positional: {{ k_e: {:?}, k_ec: {:?}, k_fp: {:?}, k_fi: {:?} }}\n",
                p.k_e, p.k_ec, p.k_fp, p.k_fi
            )
        });
        let positional_cost = r.positional.map_or(String::new(), |(c, n)| {
            format!("  positional: [[{:?}, {:?}], {n}]\n", c[0], c[1])
        });
        format!(
            "# Force laws tuned at their own optimum by `{}`; judge with\n\
             # `robot-6pus-upu compare --tuned THIS_FILE` (seeds 1..N, never the training seeds).\n\
             force_pi: {{ kp: {:?}, ki: {:?} }}\n\
             fuzzy: {{ k_e: {:?}, k_ec: {:?}, gain_factor: {:?}, reference_ki: {:?} }}\n\
             {}\
             tuning:\n  method: {}\n  train_seeds: [{}]\n  iterations: {}\n  pi_cost: [{:?}, {:?}]\n  fuzzy_cost: [{:?}, {:?}]\n  evaluations: [{}, {}]\n{}  command: '{}'\n",
            r.command,
            self.force_pi.kp,
            self.force_pi.ki,
            self.fuzzy.k_e,
            self.fuzzy.k_ec,
            self.fuzzy.gain_factor,
            self.fuzzy.reference_ki,
            positional,
            r.method,
            seeds.join(", "),
            r.iterations,
            r.pi_cost[0],
            r.pi_cost[1],
            r.fuzzy_cost[0],
            r.fuzzy_cost[1],
            r.evaluations[0],
            r.evaluations[1],
            positional_cost,
            r.command.replace('\'', "''"),
        )
    }
}

/// The training cost of `law` under `cfg`: the mean of the clean RMS force error and the
/// mean over `seeds` of the RMS force error with interference (infinite if a run fails).
pub fn cost(cfg: &Config, law: ForceLaw, engine: &fuzzy_core::Engine, seeds: &[u64]) -> f64 {
    let rms = |interference: bool, seed: u64| -> Option<f64> {
        let sim = Simulation::new(cfg, law, interference, seed, Some(engine)).ok()?;
        let samples = sim.run().ok()?;
        let m = metrics(&samples, cfg.simulation.metrics_after);
        m.force_error_rms_n
            .is_finite()
            .then_some(m.force_error_rms_n)
    };
    let runs: Vec<(bool, u64)> = std::iter::once((false, 1))
        .chain(seeds.iter().map(|&s| (true, s)))
        .collect();
    let results: Vec<Option<f64>> = std::thread::scope(|scope| {
        let handles: Vec<_> = runs
            .iter()
            .map(|&(i, s)| scope.spawn(move || rms(i, s)))
            .collect();
        handles
            .into_iter()
            .map(|h| h.join().ok().flatten())
            .collect()
    });
    let Some(values) = results.into_iter().collect::<Option<Vec<f64>>>() else {
        return f64::INFINITY;
    };
    let noisy = &values[1..];
    let noisy_mean = noisy.iter().sum::<f64>() / noisy.len().max(1) as f64;
    0.5 * (values[0] + noisy_mean)
}

/// The positional fuzzy PI's gains `[k_e, k_ec, k_fp, k_fi]`.
fn positional(x: &[f64]) -> crate::config::FuzzyPositional {
    let at = |i: usize| x.get(i).copied().unwrap_or(f64::NAN);
    crate::config::FuzzyPositional {
        k_e: at(0),
        k_ec: at(1),
        k_fp: at(2),
        k_fi: at(3),
    }
}

/// Tunes the three laws from `cfg`'s gains with the same method and budget.
pub fn tune(
    cfg: &Config,
    engine: &fuzzy_core::Engine,
    train_seeds: usize,
    iterations: usize,
    command: String,
) -> Result<Tuned> {
    if !(1..=20).contains(&train_seeds) {
        return Err(Error::Config(format!(
            "--train-seeds {train_seeds}: must be 1 to 20"
        )));
    }
    let seeds: Vec<u64> = (0..train_seeds as u64)
        .map(|k| FIRST_TRAINING_SEED + k)
        .collect();
    let search = fuzzy_tune::closed_loop::Search::NelderMead;
    let failed = |e: fuzzy_tune::error::Error| Error::Config(e.to_string());
    let pi_start = [cfg.control.force_pi.kp, cfg.control.force_pi.ki];
    let pi_cost = |x: &[f64]| {
        if !in_box(x, &pi_start) {
            return f64::INFINITY;
        }
        let mut c = cfg.clone();
        c.control.force_pi.kp = x[0];
        c.control.force_pi.ki = x[1];
        cost(&c, ForceLaw::Pi, engine, &seeds)
    };
    let pi = fuzzy_tune::closed_loop::minimise(&pi_cost, &pi_start, search, iterations)
        .map_err(failed)?;
    let f = &cfg.control.fuzzy;
    let fuzzy_start = [f.k_e, f.k_ec, f.gain_factor];
    let fuzzy_cost = |x: &[f64]| {
        if !in_box(x, &fuzzy_start) {
            return f64::INFINITY;
        }
        let mut c = cfg.clone();
        c.control.fuzzy.k_e = x[0];
        c.control.fuzzy.k_ec = x[1];
        c.control.fuzzy.gain_factor = x[2];
        cost(&c, ForceLaw::FuzzyPi, engine, &seeds)
    };
    let fz = fuzzy_tune::closed_loop::minimise(&fuzzy_cost, &fuzzy_start, search, iterations)
        .map_err(failed)?;
    let p = &cfg.control.fuzzy_positional;
    let positional_start = [p.k_e, p.k_ec, p.k_fp, p.k_fi];
    let positional_cost = |x: &[f64]| {
        if !in_box(x, &positional_start) {
            return f64::INFINITY;
        }
        let mut c = cfg.clone();
        c.control.fuzzy_positional = positional(x);
        cost(&c, ForceLaw::FuzzyPiPositional, engine, &seeds)
    };
    let pos =
        fuzzy_tune::closed_loop::minimise(&positional_cost, &positional_start, search, iterations)
            .map_err(failed)?;
    Ok(Tuned {
        force_pi: crate::config::ForcePi {
            kp: pi.x[0],
            ki: pi.x[1],
        },
        fuzzy: FuzzyGains {
            k_e: fz.x[0],
            k_ec: fz.x[1],
            gain_factor: fz.x[2],
            reference_ki: cfg.control.force_pi.ki,
        },
        fuzzy_positional: Some(positional(&pos.x)),
        tuning: Record {
            method: format!(
                "nelder-mead (argmin, through fuzzy-tune) on log-magnitudes, each gain within a factor {BOX} of its start"
            ),
            train_seeds: seeds,
            iterations,
            pi_cost: [pi.start_cost, pi.cost],
            fuzzy_cost: [fz.start_cost, fz.cost],
            evaluations: [pi.evaluations, fz.evaluations],
            positional: Some(([pos.start_cost, pos.cost], pos.evaluations)),
            command,
        },
    })
}
