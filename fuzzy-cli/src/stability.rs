//! `fuzzy stability`: the linearised loop of a plant and the gains `K1`, `K2`.

use crate::error::{CliError, Result};
use fuzzy_pi::PlantFile;
use fuzzy_pi::stability::{self, LoopForm, Time};
use std::io::Write;
use std::path::PathBuf;

/// Arguments of `fuzzy stability`.
#[derive(clap::Args)]
pub struct Args {
    /// The plant: YAML with `a` (nested lists), `b` and `c`.
    plant: PathBuf,
    /// Gain on the error e = r - y.
    #[arg(long, allow_hyphen_values = true, required_unless_present = "map")]
    k1: Option<f64>,
    /// Gain on the error rate.
    #[arg(long, allow_hyphen_values = true, required_unless_present = "map")]
    k2: Option<f64>,
    /// Sample time (s): analyse the loop sampled with a zero-order hold instead of in
    /// continuous time.
    #[arg(long)]
    ts: Option<f64>,
    /// `paper`: the paper's eq. 30 (u = K1 e + K2 ec, a PD law); `pi`: the PI loop the
    /// incremental fuzzy PI forms (u' = K1 e + K2 e').
    #[arg(long, default_value = "pi", value_parser = ["paper", "pi"])]
    form: String,
    /// Print the stable region over a grid instead: K1MIN:K1MAX:N,K2MIN:K2MAX:N.
    #[arg(long, allow_hyphen_values = true)]
    map: Option<String>,
}

fn axis(s: &str) -> Result<Vec<f64>> {
    let parts: Vec<&str> = s.split(':').collect();
    let bad = || CliError::usage(format!("--map: `{s}` is not MIN:MAX:N"));
    if parts.len() != 3 {
        return Err(bad());
    }
    let (lo, hi): (f64, f64) = (
        parts[0].trim().parse().map_err(|_| bad())?,
        parts[1].trim().parse().map_err(|_| bad())?,
    );
    let n: usize = parts[2].trim().parse().map_err(|_| bad())?;
    if !(lo.is_finite() && hi.is_finite()) || n == 0 || n > 100_000 {
        return Err(CliError::usage(format!(
            "--map: `{s}` needs finite bounds and 1 <= N <= 100000"
        )));
    }
    Ok((0..n)
        .map(|i| {
            if n == 1 {
                lo
            } else {
                lo + (hi - lo) * i as f64 / (n - 1) as f64
            }
        })
        .collect())
}

/// The most points of a `--map` grid (each is an eigenvalue problem).
const MAX_MAP_POINTS: usize = 1_000_000;

/// The `--map` grid's axes, checked before any work.
fn map_axes(map: &str) -> Result<(Vec<f64>, Vec<f64>)> {
    let (a, b) = map.split_once(',').ok_or_else(|| {
        CliError::usage(format!("--map: `{map}` is not K1MIN:K1MAX:N,K2MIN:K2MAX:N"))
    })?;
    let (k1s, k2s) = (axis(a)?, axis(b)?);
    if k1s.len() * k2s.len() > MAX_MAP_POINTS {
        return Err(CliError::usage(format!(
            "--map: {} x {} points, at most {MAX_MAP_POINTS}",
            k1s.len(),
            k2s.len()
        )));
    }
    Ok((k1s, k2s))
}

/// Runs the subcommand.
pub fn run(args: &Args) -> Result {
    let map = args.map.as_deref().map(map_axes).transpose()?;
    let time = match args.ts {
        Some(ts) if !(ts.is_finite() && ts > 0.0) => {
            return Err(CliError::usage(format!(
                "--ts {ts}: the sample time must be finite and > 0"
            )));
        }
        Some(ts) => Time::Discrete { ts },
        None => Time::Continuous,
    };
    let text = crate::text::read(&args.plant, &args.plant.display().to_string())?;
    let plant = PlantFile::parse(&text)
        .and_then(|f| f.to_state_space())
        .map_err(|e| CliError::input(format!("{}: {e}", args.plant.display())))?;
    let form = if args.form == "paper" {
        LoopForm::Paper
    } else {
        LoopForm::Pi
    };
    let stdout = std::io::stdout();
    let mut out = stdout.lock();
    let io = CliError::writing;
    if let Some((k1s, k2s)) = map {
        let points = stability::region(&plant, &k1s, &k2s, form, time)
            .map_err(|e| CliError::input(e.to_string()))?;
        writeln!(out, "k1,k2,stable,margin").map_err(io)?;
        for p in points {
            writeln!(
                out,
                "{},{},{},{}",
                crate::number::g17(p.k1),
                crate::number::g17(p.k2),
                p.stable,
                crate::number::g17(p.margin)
            )
            .map_err(io)?;
        }
        return Ok(());
    }
    let (Some(k1), Some(k2)) = (args.k1, args.k2) else {
        return Err(CliError::usage("give --k1 and --k2, or --map"));
    };
    let report = stability::analyse(&plant, k1, k2, form, time)
        .map_err(|e| CliError::input(e.to_string()))?;
    let json = serde_json::to_string_pretty(&report).map_err(|e| CliError::input(e.to_string()))?;
    writeln!(out, "{json}").map_err(io)
}
