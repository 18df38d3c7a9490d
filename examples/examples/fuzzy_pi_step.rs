//! Fuzzy PI against PI on a first-order plant, with and without measurement noise:
//! `cargo run -p examples --example fuzzy_pi_step [OUT_DIR]` (default `out/`). Prints overshoot,
//! settling time and IAE, and writes `fuzzy_pi_step.svg`.
//!
//! The plant is the one of `fuzzy-pi/testdata` (tau = 0.05 s, Ts = 1 ms). The fuzzy PI uses the
//! paper's rule base with k_e = 0.1, k_ec = 0.17, k_du = 0.75 (ec as a difference, the stable
//! reading); the PI has the fuzzy PI's linearised gains, so the two differ only by the surface's
//! nonlinearity.

use fuzzy_core::Engine;
use fuzzy_core::plot::{Series, line_chart};
use fuzzy_pi::{Controller, FuzzyPi, FuzzyPiConfig, Limits, Pi, linearize};
use plotters::style::{BLACK, BLUE, RED, RGBColor};
use rand::SeedableRng;
use rand_distr::{Distribution, Normal};

const TS: f64 = 1e-3;
const TAU: f64 = 0.05;
const N: usize = 2001;

struct Run {
    name: String,
    y: Vec<f64>,
}

fn simulate(c: &mut dyn Controller, noise: f64, seed: u64) -> Result<Vec<f64>, fuzzy_pi::Error> {
    let a = (-TS / TAU).exp();
    let mut rng = rand::rngs::StdRng::seed_from_u64(seed);
    let normal =
        Normal::new(0.0, noise.max(1e-300)).map_err(|e| fuzzy_pi::Error::Parse(e.to_string()))?;
    let mut y = 0.0;
    let mut out = Vec::with_capacity(N);
    for _ in 0..N {
        let meas = if noise > 0.0 {
            y + normal.sample(&mut rng)
        } else {
            y
        };
        let u = c.update(1.0, meas)?;
        out.push(y);
        y = a * y + (1.0 - a) * u;
    }
    Ok(out)
}

/// (overshoot %, 2% settling time s, IAE)
fn figures(y: &[f64]) -> (f64, f64, f64) {
    let peak = y.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let overshoot = 100.0 * (peak - 1.0).max(0.0);
    let last_out = y
        .iter()
        .rposition(|v| (v - 1.0).abs() > 0.02)
        .map_or(0, |i| i + 1);
    let iae = y.iter().map(|v| (1.0 - v).abs() * TS).sum();
    (overshoot, last_out as f64 * TS, iae)
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let out_dir = std::env::args().nth(1).unwrap_or_else(|| "out".into());
    std::fs::create_dir_all(&out_dir)?;
    let engine = Engine::from_yaml_str(examples::PAPER_TABLE1_YAML)?;
    let cfg = FuzzyPiConfig::paper_table3(TS);
    let fuzzy = FuzzyPi::new(engine.clone(), cfg)?;
    let g = linearize::local_gains(&engine, 0.0, 0.0)?;
    let [k1, k2] = fuzzy_pi::analysis::loop_gains(&fuzzy, g)?;
    println!(
        "linearised gains of the fuzzy PI: kp = {k2:.4}, ki = {k1:.3} 1/s (surface slopes {:.4}, {:.4})",
        g.k1, g.k2
    );
    let pi = Pi::new(k2, k1, TS, Limits::NONE)?;
    let mut runs = Vec::new();
    println!(
        "{:<28} {:>12} {:>14} {:>10}",
        "run", "overshoot %", "settling 2% s", "IAE"
    );
    for noise in [0.0, 0.02] {
        for (name, mut c) in [
            ("fuzzy PI", Box::new(fuzzy.clone()) as Box<dyn Controller>),
            ("PI (linearised)", Box::new(pi.clone())),
        ] {
            let y = simulate(c.as_mut(), noise, 1)?;
            let (os, st, iae) = figures(&y);
            let label = if noise > 0.0 {
                format!("{name}, noise sigma {noise}")
            } else {
                name.to_string()
            };
            println!("{label:<28} {os:>12.2} {st:>14.3} {iae:>10.5}");
            runs.push(Run { name: label, y });
        }
    }
    let path = std::path::Path::new(&out_dir).join("fuzzy_pi_step.svg");
    let colours = [RED, BLUE, RGBColor(255, 150, 150), RGBColor(140, 160, 255)];
    let mut series: Vec<Series> = runs
        .iter()
        .zip(colours)
        .map(|(run, colour)| {
            let pts = run.y.iter().enumerate().map(|(k, &v)| (k as f64 * TS, v));
            (run.name.as_str(), colour, pts.collect())
        })
        .collect();
    series.push(("setpoint r", BLACK, vec![(0.0, 1.0), (N as f64 * TS, 1.0)]));
    line_chart(
        &path,
        "Step response: fuzzy PI vs PI with the same linearisation (tau = 50 ms, Ts = 1 ms)",
        "time t [s]",
        "output y [-]",
        &series,
    )?;
    println!("wrote {}", path.display());
    Ok(())
}
