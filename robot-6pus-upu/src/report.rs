//! The showcase's outputs: `summary.json` (figures of merit and the paper's claims), one CSV of
//! time series per scenario, and SVG figures like the paper's Figs. 4, 5 and 7-11.

use crate::control::ForceLaw;
use crate::scenario::{Metrics, Outcome};
use crate::sim::Sample;
use plotters::prelude::*;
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

/// The summary document.
#[derive(serde::Serialize)]
struct Summary<'a> {
    scenarios: Vec<ScenarioSummary<'a>>,
    paper_claims: Vec<Claim>,
    realtime_factor: f64,
    simulated_seconds: f64,
    wall_seconds: f64,
}

fn controller(law: ForceLaw) -> &'static str {
    match law {
        ForceLaw::Feedforward => "feedforward",
        ForceLaw::Pi => "pi",
        ForceLaw::FuzzyPi => "fuzzy_pi",
    }
}

fn find(outcomes: &[Outcome], law: ForceLaw, interference: bool) -> Option<&Outcome> {
    outcomes
        .iter()
        .find(|o| o.scenario.law == law && o.scenario.interference == interference)
}

/// The paper's claims against the outcomes.
pub fn claims(outcomes: &[Outcome]) -> Vec<Claim> {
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
    out.push(Claim {
        claim: "position errors of branches 1-5 below 1.5 mm (fuzzy PI scenarios)".into(),
        holds: worst < 1.5,
        numbers: serde_json::json!({ "max_position_error_mm": worst }),
    });
    out
}

/// Writes `summary.json`.
pub fn write_summary(dir: &Path, outcomes: &[Outcome], wall: f64) -> std::io::Result<Vec<Claim>> {
    let simulated: f64 = outcomes.iter().map(|o| o.simulated).sum();
    let paper_claims = claims(outcomes);
    let s = Summary {
        scenarios: outcomes
            .iter()
            .map(|o| ScenarioSummary {
                name: o.scenario.name(),
                controller: controller(o.scenario.law),
                interference: o.scenario.interference,
                seeds: o.seeds,
                metrics: &o.metrics,
            })
            .collect(),
        paper_claims: paper_claims.clone(),
        realtime_factor: simulated / wall.max(1e-9),
        simulated_seconds: simulated,
        wall_seconds: wall,
    };
    let text = serde_json::to_string_pretty(&s).map_err(std::io::Error::other)?;
    std::fs::write(dir.join("summary.json"), text + "\n")?;
    Ok(paper_claims)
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

use fuzzy_core::plot::{Plot, Series, line_chart};

fn pick(o: Option<&Outcome>, f: impl Fn(&Sample) -> f64) -> Vec<(f64, f64)> {
    o.map(|o| o.samples.iter().step_by(4).map(|s| (s.t, f(s))).collect())
        .unwrap_or_default()
}

const BRANCH_COLOURS: [RGBColor; 5] = [
    RGBColor(200, 30, 30),
    RGBColor(30, 120, 200),
    RGBColor(30, 160, 60),
    RGBColor(200, 120, 0),
    RGBColor(120, 50, 170),
];

/// Branch 6's thrust under PI and fuzzy PI against the reference (taken from the fuzzy PI run).
fn thrust_chart(path: &Path, title: &str, pi: Option<&Outcome>, fz: Option<&Outcome>) -> Plot {
    line_chart(
        path,
        title,
        "time t [s]",
        "thrust f6 [N]",
        &[
            ("reference f6,ref", BLACK, pick(fz, |s| s.f6_ref)),
            ("PI", RGBColor(30, 120, 200), pick(pi, |s| s.f6)),
            ("fuzzy PI", RGBColor(200, 30, 30), pick(fz, |s| s.f6)),
        ],
    )
}

/// Writes the figures.
pub fn write_figures(dir: &Path, outcomes: &[Outcome], engine: &fuzzy_core::Engine) -> Plot {
    membership_figure(&dir.join("fig04_membership_functions.svg"), engine)?;
    surface_figure(&dir.join("fig05_control_surface.svg"), engine)?;
    let (pi, fz) = (
        find(outcomes, ForceLaw::Pi, false),
        find(outcomes, ForceLaw::FuzzyPi, false),
    );
    let (pii, fzi) = (
        find(outcomes, ForceLaw::Pi, true),
        find(outcomes, ForceLaw::FuzzyPi, true),
    );
    thrust_chart(
        &dir.join("fig07_force_no_interference.svg"),
        "Branch-6 thrust against its minimum-norm reference, no interference",
        pi,
        fz,
    )?;
    line_chart(
        &dir.join("fig08_force_error_no_interference.svg"),
        "Branch-6 force error f6,ref - f6, no interference",
        "time t [s]",
        "force error [N]",
        &[
            ("PI", RGBColor(30, 120, 200), pick(pi, |s| s.f6_ref - s.f6)),
            (
                "fuzzy PI",
                RGBColor(200, 30, 30),
                pick(fz, |s| s.f6_ref - s.f6),
            ),
        ],
    )?;
    thrust_chart(
        &dir.join("fig09_force_interference.svg"),
        "Branch-6 thrust with interference (process 20 N at 20 Hz, sensor 5 N), seed 1",
        pii,
        fzi,
    )?;
    let names = ["branch 1", "branch 2", "branch 3", "branch 4", "branch 5"];
    let motion: Vec<Series> = (0..5)
        .map(|k| (names[k], BRANCH_COLOURS[k], pick(fz, |s| s.rho[k] * 1e3)))
        .collect();
    line_chart(
        &dir.join("fig10_branch_motion.svg"),
        "Slider positions of branches 1-5 (fuzzy PI, no interference)",
        "time t [s]",
        "slider position rho [mm]",
        &motion,
    )?;
    let errors: Vec<Series> = (0..5)
        .map(|k| {
            (
                names[k],
                BRANCH_COLOURS[k],
                pick(fz, |s| (s.rho_d[k] - s.rho[k]) * 1e6),
            )
        })
        .collect();
    line_chart(
        &dir.join("fig11_branch_errors.svg"),
        "Position errors rho_d - rho of branches 1-5 (fuzzy PI, no interference)",
        "time t [s]",
        "position error [um]",
        &errors,
    )?;
    Ok(())
}

fn membership_figure(path: &Path, engine: &fuzzy_core::Engine) -> Plot {
    // Every variable of the paper's rule base has the same seven terms: one panel says it all.
    let first: Vec<&str> = engine.input_names().take(1).collect();
    fuzzy_core::plot::membership_svg(path, engine, &first)
}

fn surface_figure(path: &Path, engine: &fuzzy_core::Engine) -> Plot {
    let s = engine.surface(0, 1, 0, 61, 61, &[0.0, 0.0])?;
    let names: Vec<&str> = engine.input_names().collect();
    fuzzy_core::plot::surface_svg(
        path,
        engine,
        &s,
        [
            names.first().copied().unwrap_or("E"),
            names.get(1).copied().unwrap_or("EC"),
        ],
        0,
        "Control surface U(E, EC) of the paper's Table 1 (exact centroid): red U = +6 ... blue U = -6",
    )
}
