//! `fuzzy bench`: the cost of one evaluation, as fuzzylite's own benchmark reports it.

use crate::error::{CliError, Result};
use std::io::IsTerminal;
use std::path::PathBuf;
use std::time::Instant;

/// Arguments of `fuzzy bench`.
#[derive(clap::Args)]
pub struct Args {
    /// The rule base (.yaml, .fll, .fis or .fcl).
    engine: PathBuf,
    /// The points: CSV or FLD, `-` for stdin.
    #[arg(long)]
    input: PathBuf,
    /// The points' format (default: by extension, CSV for stdin).
    #[arg(long, value_enum)]
    input_format: Option<crate::points::Table>,
    /// How many runs (1 to 1000000); each evaluates every point once. The median run is
    /// reported.
    #[arg(long, default_value_t = 10)]
    runs: usize,
    /// Time `Engine::evaluate_batch` over all the points at once (columns in, columns out)
    /// instead of one `evaluate` per point; the same numbers, bit for bit.
    #[arg(long)]
    batch: bool,
    /// With `--batch`: split the batch over up to this many threads
    /// (`Engine::evaluate_batch_parallel`: at most one per 4096 points, and 256; an engine that
    /// remembers between evaluations runs on one). The JSON line's `threads` is this number.
    #[arg(long, default_value_t = 1, requires = "batch")]
    threads: usize,
    #[command(flatten)]
    load: crate::load::Load,
}

/// The most runs: each keeps one number.
const MAX_RUNS: usize = 1_000_000;

/// Runs the command: prints one JSON line.
pub fn run(args: &Args) -> Result {
    if args.runs == 0 || args.runs > MAX_RUNS {
        return Err(CliError::usage(format!(
            "--runs {}: must be 1 to {MAX_RUNS}",
            args.runs
        )));
    }
    let engine = args.load.engine(&args.engine)?;
    let points = crate::points::read(&engine, &args.input, args.input_format)?;
    if points.rows.is_empty() {
        return Err(CliError::input(format!("{}: no points", points.source)));
    }
    let mut scratch = engine.scratch();
    let mut out = vec![0.0; engine.output_count()];
    // Any point the engine refuses is a bad input, found before timing.
    for (row, line) in points.rows.iter().zip(&points.lines) {
        engine
            .evaluate(row, &mut out, &mut scratch)
            .map_err(|e| CliError::input(format!("{} line {line}: {e}", points.source)))?;
    }
    let mut sink = 0.0;
    let mut per_run = Vec::with_capacity(args.runs);
    // Progress on a terminal (a long run can be followed, and stopped with Ctrl-C); between
    // runs, so that the timing does not include it.
    let bar = if std::io::stderr().is_terminal() {
        indicatif::ProgressBar::new(args.runs as u64)
    } else {
        indicatif::ProgressBar::hidden()
    };
    // The batch's columns, made before timing.
    let n = points.rows.len();
    let columns: Vec<Vec<f64>> = (0..engine.input_count())
        .map(|i| points.rows.iter().map(|r| r[i]).collect())
        .collect();
    let inputs: Vec<&[f64]> = columns.iter().map(Vec::as_slice).collect();
    let mut results = vec![vec![0.0; n]; engine.output_count()];
    for _ in 0..args.runs {
        bar.inc(1);
        let start = Instant::now();
        if args.batch {
            let mut outputs: Vec<&mut [f64]> = results.iter_mut().map(Vec::as_mut_slice).collect();
            let done = if args.threads > 1 {
                engine.evaluate_batch_parallel(&inputs, &mut outputs, args.threads)
            } else {
                engine.evaluate_batch(&inputs, &mut outputs, &mut scratch)
            };
            done.map_err(|e| CliError::input(format!("{}: {e}", points.source)))?;
            sink += results
                .first()
                .and_then(|c| c.first())
                .copied()
                .unwrap_or(0.0);
        } else {
            for row in &points.rows {
                let _ = engine.evaluate(row, &mut out, &mut scratch);
                sink += out.first().copied().unwrap_or(0.0);
            }
        }
        per_run.push(start.elapsed().as_nanos() as f64 / n as f64);
    }
    bar.finish_and_clear();
    std::hint::black_box(sink);
    per_run.sort_by(f64::total_cmp);
    let median = per_run[per_run.len() / 2];
    let line = serde_json::json!({
        "engine": engine.name(),
        "ns_per_eval": median,
        "evaluations": points.rows.len() * args.runs,
        "points": points.rows.len(),
        "runs": args.runs,
        "batch": args.batch,
        // Whether the batch runs a block of points at a time (`Engine::batch_runs_by_blocks`).
        "by_blocks": args.batch && engine.batch_runs_by_blocks(),
        "threads": args.threads,
        "ns_per_eval_min": per_run[0],
        "ns_per_eval_max": per_run[per_run.len() - 1],
    });
    println!("{line}");
    Ok(())
}
