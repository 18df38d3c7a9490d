//! The showcase's outputs: `summary.json` (figures of merit and the paper's claims) and one CSV
//! of time series per scenario; the figures are [`crate::figures`]'s.

use crate::control::ForceLaw;
use crate::scenario::{Metrics, Outcome};
use std::io::Write;
use std::path::Path;

/// One claim of the paper, checked.
#[derive(Clone, Debug, serde::Serialize)]
pub struct Claim {
    /// The claim, in the paper's words (abridged).
    pub claim: String,
    /// Whether this simulation bears it out.
    pub holds: bool,
    /// The numbers behind the verdict.
    pub numbers: serde_json::Value,
}

#[derive(serde::Serialize)]
struct ScenarioSummary<'a> {
    name: String,
    controller: &'static str,
    interference: bool,
    seeds: usize,
    #[serde(flatten)]
    metrics: &'a Metrics,
}

/// A claim checked with its 95 % confidence interval over seeds.
#[derive(Clone, Debug, serde::Serialize)]
pub struct ClaimCi {
    /// The claim.
    pub claim: String,
    /// `holds`, `fails`, or `undecided` when the interval straddles the threshold.
    pub verdict: &'static str,
    /// The mean over seeds of the quantity compared (fuzzy PI minus PI: negative is better).
    pub value: f64,
    /// The 95 % interval of that mean (Student's t over the seeds, paired by seed: each seed
    /// is the same interference for both laws); one point for a deterministic run.
    pub ci95: [f64; 2],
}

/// The law's small-signal gains, as `summary.json` reports them.
#[derive(Clone, Copy, Debug, serde::Serialize)]
pub struct Gains {
    /// `K_P` (N of `u_F` per N of error).
    pub kp: f64,
    /// `K_I` (per second).
    pub ki: f64,
    /// `K_D` (s): the positional fuzzy PI's derivative path, 0 for the others.
    pub kd: f64,
}

/// One comparison of the fuzzy PIs with a PI: the gains each ran with, the claims.
#[derive(Clone, Debug, serde::Serialize)]
pub struct Comparison {
    /// What the comparison is.
    pub what: &'static str,
    /// Per law, its small-signal gains.
    pub gains: std::collections::BTreeMap<&'static str, Gains>,
    /// The claims, with intervals.
    pub claims: Vec<ClaimCi>,
}

/// The comparisons `summary.json` holds.
#[derive(Clone, Debug, serde::Serialize)]
pub struct Comparisons {
    /// The fuzzy PIs against a PI at their own small-signal gains: only the rule base differs.
    pub matched_gains: Comparison,
    /// The fuzzy PIs as configured against the paper's Table 3 PI (the configured
    /// `gain_factor` gives the fuzzy PI that many times the PI's small-signal gain).
    pub as_configured: Comparison,
    /// Each law at its own optimum (`compare --tuned`, else null).
    pub tuned: Option<Comparison>,
    /// The paper's literal settings ([`crate::config::Config::paper_settings`]), run beside
    /// the configured ones.
    pub paper_settings: Option<Comparison>,
}

/// The fuzzy laws every comparison judges against its PI.
pub const FUZZY_LAWS: [ForceLaw; 2] = [ForceLaw::FuzzyPi, ForceLaw::FuzzyPiPositional];

/// The mean of `d` and its 95 % interval (Student's t with `n - 1` degrees of freedom; a
/// point for one value).
pub fn mean_ci(d: &[f64]) -> (f64, [f64; 2]) {
    let n = d.len();
    let mean = d.iter().sum::<f64>() / n.max(1) as f64;
    if n < 2 {
        return (mean, [mean, mean]);
    }
    let var = d.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1) as f64;
    let t = statrs::distribution::StudentsT::new(0.0, 1.0, (n - 1) as f64)
        .map(|t| statrs::distribution::ContinuousCDF::inverse_cdf(&t, 0.975))
        .unwrap_or(f64::NAN);
    let half = t * (var / n as f64).sqrt();
    (mean, [mean - half, mean + half])
}

/// The claim that the per-seed values `d` are below 0: `holds` when the whole 95 % interval
/// is, `fails` when none of it is, `undecided` otherwise.
fn below_zero(claim: String, d: &[f64]) -> ClaimCi {
    let (value, ci95) = mean_ci(d);
    let verdict = if ci95[1] < 0.0 {
        "holds"
    } else if ci95[0] > 0.0 {
        "fails"
    } else {
        "undecided"
    };
    ClaimCi {
        claim,
        verdict,
        value,
        ci95,
    }
}

/// "The fuzzy law's `metric` is lower than `other`'s", per seed paired.
fn lower(claim: String, fuzzy: &Outcome, other: &Outcome, metric: fn(&Metrics) -> f64) -> ClaimCi {
    let d: Vec<f64> = fuzzy
        .per_seed
        .iter()
        .zip(&other.per_seed)
        .map(|(f, o)| metric(f) - metric(o))
        .collect();
    below_zero(claim, &d)
}

/// A law's name in the claims' text.
fn title(law: ForceLaw) -> &'static str {
    match law {
        ForceLaw::Feedforward => "feedforward",
        ForceLaw::Pi => "PI",
        ForceLaw::PiMatched => "matched PI",
        ForceLaw::FuzzyPi => "fuzzy PI",
        ForceLaw::FuzzyPiPositional => "positional fuzzy PI",
    }
}

/// Whether `a` and `b` have the same small-signal `(K_P, K_I)` under `cfg` (to 1e-9).
fn same_gains(a: ForceLaw, b: ForceLaw, cfg: &crate::config::Config) -> bool {
    match (a.small_signal_gains(cfg), b.small_signal_gains(cfg)) {
        (Some((p1, i1)), Some((p2, i2))) => {
            (p1 - p2).abs() <= 1e-9 * p2.abs() && (i1 - i2).abs() <= 1e-9 * i2.abs()
        }
        _ => false,
    }
}

/// Every fuzzy law of `outcomes` against `pi` (a PI law), without and with interference.
fn comparison(
    what: &'static str,
    outcomes: &[Outcome],
    pi: ForceLaw,
    cfg: &crate::config::Config,
) -> Comparison {
    let mut gains = std::collections::BTreeMap::new();
    for law in std::iter::once(pi).chain(FUZZY_LAWS) {
        if let Some((kp, ki)) = law.small_signal_gains(cfg) {
            let kd = law.small_signal_kd(cfg);
            gains.insert(law.name(), Gains { kp, ki, kd });
        }
    }
    let mut claims = Vec::new();
    for fuzzy in FUZZY_LAWS {
        // Against the matched PI, a fuzzy law counts only at the matched PI's K_P and K_I
        // (the positional one is there by its defaults, not by construction).
        if pi == ForceLaw::PiMatched && !same_gains(fuzzy, pi, cfg) {
            continue;
        }
        for interference in [false, true] {
            let (Some(f), Some(p)) = (
                find(outcomes, fuzzy, interference),
                find(outcomes, pi, interference),
            ) else {
                continue;
            };
            let label = if interference { "with" } else { "without" };
            let (name, other) = (title(fuzzy), title(pi));
            claims.push(lower(
                format!("{name}'s RMS force error below the {other}'s {label} interference (N)"),
                f,
                p,
                |m| m.force_error_rms_n,
            ));
            claims.push(lower(
                format!("{name}'s max force error below the {other}'s {label} interference (N)"),
                f,
                p,
                |m| m.force_error_max_n,
            ));
        }
    }
    Comparison {
        what,
        gains,
        claims,
    }
}

/// The paper's literal settings (`paper`, run as `outcomes`): each fuzzy law against the
/// Table 3 PI, and the position errors under the paper's own PID against its 1.5 mm.
fn paper_comparison(outcomes: &[Outcome], paper: &crate::config::Config) -> Comparison {
    let mut c = comparison(
        "the paper's literal settings: Table 3's gains taken as printed (k_ec 0.17, no EC filter, k_du 0.75 at equal integral gain; eq. 25 with K_FP 0.65, K_FI 5.7) and its position PID without feedforward",
        outcomes,
        ForceLaw::Pi,
        paper,
    );
    for law in FUZZY_LAWS {
        let per_seed: Vec<f64> = outcomes
            .iter()
            .filter(|o| o.scenario.law == law)
            .flat_map(|o| &o.per_seed)
            .map(|m| {
                m.position_error_max_mm
                    .iter()
                    .fold(0.0f64, |a, &b| a.max(b))
                    - 1.5
            })
            .collect();
        if !per_seed.is_empty() {
            c.claims.push(below_zero(
                format!(
                    "{}: position errors of branches 1-5 below 1.5 mm (mm above 1.5, every run)",
                    title(law)
                ),
                &per_seed,
            ));
        }
    }
    c
}

/// The comparisons of the fuzzy PIs with the PI (matched gains, as configured, each at its
/// own optimum when the gains are `tuned`'s, and the paper's literal settings when `paper`
/// holds their configuration and outcomes).
pub fn comparisons(
    outcomes: &[Outcome],
    cfg: &crate::config::Config,
    tuned: Option<&crate::tuning::Tuned>,
    paper: Option<(&crate::config::Config, &[Outcome])>,
) -> Comparisons {
    Comparisons {
        matched_gains: comparison(
            "fuzzy PIs against a PI at the fuzzy PI's small-signal gains: only the rule base differs for the fuzzy PI; the positional one, judged here only when its K_P and K_I are those too, also has its derivative path",
            outcomes,
            ForceLaw::PiMatched,
            cfg,
        ),
        as_configured: comparison(
            "fuzzy PIs as configured against the paper's Table 3 PI",
            outcomes,
            ForceLaw::Pi,
            cfg,
        ),
        tuned: tuned.map(|_| {
            comparison(
                "each law at its own optimum (tuned on seeds 1001 on, judged here on seeds 1..N)",
                outcomes,
                ForceLaw::Pi,
                cfg,
            )
        }),
        paper_settings: paper.map(|(c, o)| paper_comparison(o, c)),
    }
}

/// The summary document.
#[derive(serde::Serialize)]
struct Summary<'a> {
    scenarios: Vec<ScenarioSummary<'a>>,
    /// The scenarios at the paper's literal settings.
    paper_scenarios: Vec<ScenarioSummary<'a>>,
    paper_claims: Vec<Claim>,
    comparisons: Comparisons,
    frequency_response: &'a crate::frequency::FrequencyResponse,
    /// The sweep files found beside the outputs (`robot-6pus-upu sweep` writes them).
    sweeps: Vec<String>,
    realtime_factor: f64,
    simulated_seconds: f64,
    wall_seconds: f64,
}

pub(crate) fn find(outcomes: &[Outcome], law: ForceLaw, interference: bool) -> Option<&Outcome> {
    outcomes
        .iter()
        .find(|o| o.scenario.law == law && o.scenario.interference == interference)
}

/// The paper's claims against the outcomes of `cfg`.
pub fn claims(outcomes: &[Outcome], cfg: &crate::config::Config) -> Vec<Claim> {
    let mut out = Vec::new();
    let fz = find(outcomes, ForceLaw::FuzzyPi, false);
    let pi = find(outcomes, ForceLaw::Pi, false);
    let fzi = find(outcomes, ForceLaw::FuzzyPi, true);
    let pii = find(outcomes, ForceLaw::Pi, true);
    if let Some(f) = fz {
        out.push(Claim {
            claim: "fuzzy PI: force error within 50 N (no interference)".into(),
            holds: f.metrics.force_error_max_n <= 50.0,
            numbers: serde_json::json!({ "fuzzy_pi_force_error_max_n": f.metrics.force_error_max_n }),
        });
    }
    for (label, f, p) in [("without", fz, pi), ("with", fzi, pii)] {
        if let (Some(f), Some(p)) = (f, p) {
            out.push(Claim {
                claim: format!("fuzzy PI tracks the branch-6 force better than PI {label} interference (RMS and max error)"),
                holds: f.metrics.force_error_rms_n < p.metrics.force_error_rms_n && f.metrics.force_error_max_n < p.metrics.force_error_max_n,
                numbers: serde_json::json!({
                    "fuzzy_pi_rms_n": f.metrics.force_error_rms_n, "pi_rms_n": p.metrics.force_error_rms_n,
                    "fuzzy_pi_max_n": f.metrics.force_error_max_n, "pi_max_n": p.metrics.force_error_max_n,
                }),
            });
        }
    }
    let worst = outcomes
        .iter()
        .filter(|o| o.scenario.law == ForceLaw::FuzzyPi)
        .flat_map(|o| o.metrics.position_error_max_mm)
        .fold(0.0f64, f64::max);
    // Say what the position errors owe to this model's position law: the paper's PID without
    // feedforward gives 1.1 to 5.1 mm (MODEL.md 8.3).
    let law = match cfg.control.position_law {
        crate::config::PositionLaw::PPi => format!(
            "this model's P/PI/PI cascade with velocity feedforward {}; the paper's PID without it gives 1.1-5.1 mm, MODEL.md 8.3",
            cfg.control.velocity_feedforward
        ),
        crate::config::PositionLaw::PaperPid => "the paper's PID, no feedforward".to_string(),
    };
    out.push(Claim {
        claim: format!(
            "position errors of branches 1-5 below 1.5 mm (fuzzy PI scenarios; position law: {law})"
        ),
        holds: worst < 1.5,
        numbers: serde_json::json!({ "max_position_error_mm": worst }),
    });
    out
}

/// Everything one `compare` run produced, as the summary and the report read it.
pub struct Run<'a> {
    /// The configuration (with `--tuned`'s gains applied).
    pub cfg: &'a crate::config::Config,
    /// Its scenarios' outcomes.
    pub outcomes: &'a [Outcome],
    /// The gains `--tuned` gave, if any.
    pub tuned: Option<&'a crate::tuning::Tuned>,
    /// The paper's literal settings ([`crate::config::Config::paper_settings`]).
    pub paper_cfg: &'a crate::config::Config,
    /// Their scenarios' outcomes.
    pub paper_outcomes: &'a [Outcome],
    /// The force loop's frequency response.
    pub frequency: &'a crate::frequency::FrequencyResponse,
    /// The sweep files found beside the outputs.
    pub sweeps: &'a [std::path::PathBuf],
    /// Why there are none, if there are none.
    pub sweeps_note: Option<&'a str>,
    /// Wall-clock seconds the runs took.
    pub wall: f64,
}

/// Writes `summary.json`: the claims and the comparisons it holds are returned for printing.
pub fn write_summary<'a>(dir: &Path, run: &Run<'a>) -> std::io::Result<(Vec<Claim>, Comparisons)> {
    let (outcomes, cfg) = (run.outcomes, run.cfg);
    let simulated: f64 = outcomes
        .iter()
        .chain(run.paper_outcomes)
        .map(|o| o.simulated)
        .sum();
    let paper_claims = claims(outcomes, cfg);
    let comparisons = comparisons(
        outcomes,
        cfg,
        run.tuned,
        Some((run.paper_cfg, run.paper_outcomes)),
    );
    let summarise = |outcomes: &'a [Outcome]| -> Vec<ScenarioSummary<'a>> {
        outcomes
            .iter()
            .map(|o| ScenarioSummary {
                name: o.scenario.name(),
                controller: o.scenario.law.name(),
                interference: o.scenario.interference,
                seeds: o.seeds,
                metrics: &o.metrics,
            })
            .collect()
    };
    let s = Summary {
        scenarios: summarise(outcomes),
        paper_scenarios: summarise(run.paper_outcomes),
        paper_claims: paper_claims.clone(),
        comparisons: comparisons.clone(),
        frequency_response: run.frequency,
        sweeps: run.sweeps.iter().map(|p| p.display().to_string()).collect(),
        realtime_factor: simulated / run.wall.max(1e-9),
        simulated_seconds: simulated,
        wall_seconds: run.wall,
    };
    let text = serde_json::to_string_pretty(&s).map_err(std::io::Error::other)?;
    std::fs::write(dir.join("summary.json"), text + "\n")?;
    Ok((paper_claims, comparisons))
}

/// Writes one CSV of time series per scenario (every 10th sample: 200 Hz).
pub fn write_csv(dir: &Path, outcomes: &[Outcome]) -> std::io::Result<()> {
    for o in outcomes {
        let mut w = std::io::BufWriter::new(std::fs::File::create(
            dir.join(format!("{}.csv", o.scenario.name())),
        )?);
        writeln!(
            w,
            "t_s,f6_ref_n,f6_n,f6_measured_n,disturbance_n,rho_d1_m,rho_d2_m,rho_d3_m,rho_d4_m,rho_d5_m,rho1_m,rho2_m,rho3_m,rho4_m,rho5_m,internal_force_n,peak_current_a"
        )?;
        for s in o.samples.iter().step_by(10) {
            write!(
                w,
                "{},{},{},{},{}",
                s.t, s.f6_ref, s.f6, s.f6_meas, s.disturbance
            )?;
            for v in s.rho_d.iter().chain(&s.rho) {
                write!(w, ",{v}")?;
            }
            writeln!(w, ",{},{}", s.internal, s.peak_current)?;
        }
        w.flush()?;
    }
    Ok(())
}
