//! The `fuzzy` command: evaluate, convert, check and plot fuzzy rule bases in our YAML,
//! fuzzylite's `.fll` and MATLAB's/Octave's `.fis`, and analyse fuzzy PI loops. One module per
//! command:
//!
//! - `fuzzy eval ENGINE --input POINTS [--defuzzifier SPEC]` ([`eval`]): evaluate at every
//!   point (CSV or FLD, `-` for stdin) and write the inputs and every output (CSV or FLD) to
//!   stdout, numbers that read back to the same bits.
//! - `fuzzy convert IN OUT` ([`convert`]): between `.yaml`, `.fll` and `.fis`; what the target
//!   cannot express is an error, what it says differently a note on stderr.
//! - `fuzzy check ENGINE` ([`check`]): validate and describe (variables, terms, rules, unused
//!   terms, rules that can never fire).
//! - `fuzzy surface ENGINE --out FILE.svg|FILE.csv [--resolution N] [--terms]` ([`surface`]).
//! - `fuzzy bench ENGINE --input POINTS [--runs N]` ([`mod@bench`]): one JSON line with
//!   `ns_per_eval`.
//! - `fuzzy stability PLANT.yaml --k1 X --k2 Y [--ts T] [--form paper|pi]` ([`stability`]): the
//!   linearised loop's stability report as JSON, or with `--map` the stable region as CSV.
//!
//! Exit codes ([`error::CliError`]): 0 success, 1 bad input (one line on stderr), 2 bad usage.

#![forbid(unsafe_code)]

mod bench;
mod check;
mod convert;
mod error;
mod eval;
mod load;
mod number;
mod points;
mod stability;
mod surface;
mod text;

use clap::{Parser, Subcommand};
use std::process::ExitCode;

#[derive(Parser)]
#[command(
    name = "fuzzy",
    version,
    about = "Evaluate, convert, check and plot fuzzy rule bases (.yaml, .fll, .fis, .fcl)"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Evaluate an engine at every point of a CSV or FLD file and write the results to stdout.
    Eval(eval::Args),
    /// Convert a rule base between .yaml, .fll and .fis.
    Convert(convert::Args),
    /// Validate an engine and describe it: variables, terms, rules, unused terms, rules that
    /// can never fire.
    Check(check::Args),
    /// Write a two-input control surface (or, with --terms, the membership functions) as SVG or
    /// CSV.
    Surface(surface::Args),
    /// Time the evaluation of every point, several runs; print one JSON line.
    Bench(bench::Args),
    /// Linearised closed-loop stability of a plant under u = K1 e + K2 ec (JSON report), or
    /// the stable region over a grid of gains (CSV).
    Stability(stability::Args),
}

fn main() -> ExitCode {
    let result = match Cli::parse().command {
        Command::Eval(args) => eval::run(&args),
        Command::Convert(args) => convert::run(&args),
        Command::Check(args) => check::run(&args),
        Command::Surface(args) => surface::run(&args),
        Command::Bench(args) => bench::run(&args),
        Command::Stability(args) => stability::run(&args),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => e.report(),
    }
}
