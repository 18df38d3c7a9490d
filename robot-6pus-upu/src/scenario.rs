//! The showcase's scenarios and figures of merit (MODEL.md section 8.3).

use crate::config::Config;
use crate::control::ForceLaw;
use crate::error::Result;
use crate::sim::{Sample, Simulation};

/// One scenario: a force law, with or without interference.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Scenario {
    /// The branch-6 law.
    pub law: ForceLaw,
    /// Whether the interference acts.
    pub interference: bool,
}

impl Scenario {
    /// The showcase's scenarios: feedforward only, PI, PI at the fuzzy PI's small-signal gains,
    /// fuzzy PI and positional fuzzy PI, without and with interference (feedforward only also
    /// with it, as the baseline the feedback must beat).
    pub const ALL: [Scenario; 10] = [
        Scenario {
            law: ForceLaw::Feedforward,
            interference: false,
        },
        Scenario {
            law: ForceLaw::Pi,
            interference: false,
        },
        Scenario {
            law: ForceLaw::PiMatched,
            interference: false,
        },
        Scenario {
            law: ForceLaw::FuzzyPi,
            interference: false,
        },
        Scenario {
            law: ForceLaw::FuzzyPiPositional,
            interference: false,
        },
        Scenario {
            law: ForceLaw::Feedforward,
            interference: true,
        },
        Scenario {
            law: ForceLaw::Pi,
            interference: true,
        },
        Scenario {
            law: ForceLaw::PiMatched,
            interference: true,
        },
        Scenario {
            law: ForceLaw::FuzzyPi,
            interference: true,
        },
        Scenario {
            law: ForceLaw::FuzzyPiPositional,
            interference: true,
        },
    ];

    /// The scenarios run at the paper's literal settings: the PI and both fuzzy PIs, without
    /// and with interference.
    pub const PAPER: [Scenario; 6] = [
        Scenario {
            law: ForceLaw::Pi,
            interference: false,
        },
        Scenario {
            law: ForceLaw::FuzzyPi,
            interference: false,
        },
        Scenario {
            law: ForceLaw::FuzzyPiPositional,
            interference: false,
        },
        Scenario {
            law: ForceLaw::Pi,
            interference: true,
        },
        Scenario {
            law: ForceLaw::FuzzyPi,
            interference: true,
        },
        Scenario {
            law: ForceLaw::FuzzyPiPositional,
            interference: true,
        },
    ];

    /// The number of runs `scenarios` take over `seeds` seeds (one without interference).
    pub fn runs(scenarios: &[Scenario], seeds: usize) -> usize {
        scenarios
            .iter()
            .map(|s| if s.interference { seeds.max(1) } else { 1 })
            .sum()
    }

    /// A short name, also the CSV file name.
    pub fn name(&self) -> String {
        let law = self.law.name();
        format!(
            "{law}_{}",
            if self.interference {
                "interference"
            } else {
                "clean"
            }
        )
    }
}

/// The figures of merit of one run (or their mean over seeds).
#[derive(Clone, Debug, Default, PartialEq, serde::Serialize)]
pub struct Metrics {
    /// max |f6_ref - f6| after the start-up (N).
    pub force_error_max_n: f64,
    /// RMS of f6_ref - f6 (N).
    pub force_error_rms_n: f64,
    /// max |rho_d - rho| of branches 1-5 (mm).
    pub position_error_max_mm: [f64; 5],
    /// max |P_N f|: the thrusts' part in the null space of J_rho^T (N).
    pub internal_force_index: f64,
    /// max |i| over all motors (A).
    pub peak_current_a: f64,
}

/// The figures of merit of a run's samples after `after` seconds.
pub fn metrics(samples: &[Sample], after: f64) -> Metrics {
    let tail: Vec<&Sample> = samples.iter().filter(|s| s.t > after).collect();
    let n = tail.len().max(1) as f64;
    let mut m = Metrics::default();
    let mut sq = 0.0;
    for s in &tail {
        let e = s.f6_ref - s.f6;
        m.force_error_max_n = m.force_error_max_n.max(e.abs());
        sq += e * e;
        for k in 0..5 {
            m.position_error_max_mm[k] =
                m.position_error_max_mm[k].max((s.rho_d[k] - s.rho[k]).abs() * 1e3);
        }
        m.internal_force_index = m.internal_force_index.max(s.internal);
        m.peak_current_a = m.peak_current_a.max(s.peak_current);
    }
    m.force_error_rms_n = (sq / n).sqrt();
    m
}

fn mean(ms: &[Metrics]) -> Metrics {
    let n = ms.len().max(1) as f64;
    let mut out = Metrics::default();
    for m in ms {
        out.force_error_max_n += m.force_error_max_n / n;
        out.force_error_rms_n += m.force_error_rms_n / n;
        for k in 0..5 {
            out.position_error_max_mm[k] += m.position_error_max_mm[k] / n;
        }
        out.internal_force_index += m.internal_force_index / n;
        out.peak_current_a += m.peak_current_a / n;
    }
    out
}

/// What one scenario gave: the mean figures over its seeds and the first seed's samples.
#[derive(Clone, Debug)]
pub struct Outcome {
    /// The scenario.
    pub scenario: Scenario,
    /// Seeds run (1 without interference: the run is deterministic).
    pub seeds: usize,
    /// Mean figures of merit.
    pub metrics: Metrics,
    /// Each seed's figures, in seed order (seed 1 first).
    pub per_seed: Vec<Metrics>,
    /// The first seed's time series.
    pub samples: Vec<Sample>,
    /// Simulated seconds.
    pub simulated: f64,
}

/// Runs a scenario over `seeds` seeds (1 when there is no interference); `progress` is called
/// after each run.
pub fn run(
    cfg: &Config,
    scenario: Scenario,
    seeds: usize,
    engine: &fuzzy_core::Engine,
    progress: &mut dyn FnMut(),
) -> Result<Outcome> {
    let seeds = if scenario.interference {
        seeds.max(1)
    } else {
        1
    };
    let mut all = Vec::with_capacity(seeds);
    let mut first = Vec::new();
    let mut simulated = 0.0;
    for seed in 1..=seeds as u64 {
        let sim = Simulation::new(cfg, scenario.law, scenario.interference, seed, Some(engine))?;
        simulated += sim.duration();
        let samples = sim.run()?;
        all.push(metrics(&samples, cfg.simulation.metrics_after));
        if seed == 1 {
            first = samples;
        }
        progress();
    }
    Ok(Outcome {
        scenario,
        seeds,
        metrics: mean(&all),
        per_seed: all,
        samples: first,
        simulated,
    })
}

/// Runs every scenario of `scenarios` (interference ones over `seeds` seeds) on `threads`
/// threads; `progress` is called after each run. The outcome does not depend on the number of
/// threads: every run is seeded, and the means are taken in seed order.
pub fn run_all(
    cfg: &Config,
    scenarios: &[Scenario],
    seeds: usize,
    engine: &fuzzy_core::Engine,
    threads: usize,
    progress: &(dyn Fn() + Sync),
) -> Result<Vec<Outcome>> {
    let jobs: Vec<(usize, u64)> = scenarios
        .iter()
        .enumerate()
        .flat_map(|(i, s)| {
            (1..=if s.interference { seeds.max(1) } else { 1 } as u64).map(move |seed| (i, seed))
        })
        .collect();
    type Done = (usize, u64, Metrics, Option<Vec<Sample>>, f64);
    let next = std::sync::atomic::AtomicUsize::new(0);
    let results: std::sync::Mutex<Vec<Result<Done>>> =
        std::sync::Mutex::new(Vec::with_capacity(jobs.len()));
    std::thread::scope(|scope| {
        for _ in 0..threads.clamp(1, jobs.len().max(1)) {
            scope.spawn(|| {
                loop {
                    let k = next.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                    let Some(&(i, seed)) = jobs.get(k) else { break };
                    let s = scenarios[i];
                    let done = Simulation::new(cfg, s.law, s.interference, seed, Some(engine))
                        .and_then(|sim| {
                            let duration = sim.duration();
                            let samples = sim.run()?;
                            let m = metrics(&samples, cfg.simulation.metrics_after);
                            Ok((
                                i,
                                seed,
                                m,
                                if seed == 1 { Some(samples) } else { None },
                                duration,
                            ))
                        });
                    if let Ok(mut r) = results.lock() {
                        r.push(done);
                    }
                    progress();
                }
            });
        }
    });
    let mut done: Vec<Done> = results
        .into_inner()
        .map_err(|_| crate::error::Error::Config("a simulation thread panicked".into()))?
        .into_iter()
        .collect::<Result<_>>()?;
    done.sort_by_key(|d| (d.0, d.1));
    let mut out = Vec::with_capacity(scenarios.len());
    for (i, &scenario) in scenarios.iter().enumerate() {
        let runs: Vec<&Done> = done.iter().filter(|d| d.0 == i).collect();
        let ms: Vec<Metrics> = runs.iter().map(|d| d.2.clone()).collect();
        let simulated = runs.iter().map(|d| d.4).sum();
        let samples = done
            .iter_mut()
            .find(|d| d.0 == i && d.1 == 1)
            .and_then(|d| d.3.take())
            .unwrap_or_default();
        out.push(Outcome {
            scenario,
            seeds: ms.len(),
            metrics: mean(&ms),
            per_seed: ms,
            samples,
            simulated,
        });
    }
    Ok(out)
}
