//! The `fuzzy` command: evaluate, convert, check and plot fuzzy rule bases in our YAML,
//! fuzzylite's `.fll` and MATLAB's/Octave's `.fis`, and analyse fuzzy PI loops.
//!
//! - `fuzzy eval ENGINE --input POINTS [--defuzzifier SPEC]`: evaluate at every point (CSV or
//!   FLD, `-` for stdin) and write the inputs and every output (CSV or FLD) to stdout, numbers
//!   that read back to the same bits.
//! - `fuzzy convert IN OUT`: between `.yaml`, `.fll` and `.fis`; what the target cannot express
//!   is an error, what it says differently a note on stderr.
//! - `fuzzy check ENGINE`: validate and describe (variables, terms, rules, unused terms, rules
//!   that can never fire).
//! - `fuzzy surface ENGINE --out FILE.svg|FILE.csv [--resolution N] [--terms]`.
//! - `fuzzy bench ENGINE --input POINTS [--runs N]`: one JSON line with `ns_per_eval`.
//! - `fuzzy stability PLANT.yaml --k1 X --k2 Y [--ts T] [--form paper|pi]`: the linearised
//!   loop's stability report as JSON, or with `--map` the stable region as CSV.
//!
//! Exit codes: 0 success, 1 bad input (one line on stderr), 2 bad usage.

#![forbid(unsafe_code)]

mod bench;
mod check;
mod number;
mod points;
mod stability;
mod surface;

use clap::{Parser, Subcommand};
use fuzzy_core::io::Format;
use fuzzy_core::{Defuzzifier, Engine};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

#[derive(Parser)]
#[command(
    name = "fuzzy",
    version,
    about = "Evaluate, convert, check and plot fuzzy rule bases (.yaml, .fll, .fis)"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

/// How an engine file is read: its format, and an optional defuzzifier override.
#[derive(clap::Args)]
pub struct Load {
    /// The engine's format (default: by extension: .yaml/.yml, .fll, .fis).
    #[arg(long, value_parser = ["yaml", "fll", "fis"])]
    format: Option<String>,
    /// Override every output's defuzzifier: `centroid` (exact), `centroid-midpoint:N`
    /// (fuzzylite: midpoint rule on N cells, and activations below 1e-6 do not fire, as in
    /// fuzzylite), `centroid-trapezoid:N` (Octave), `centroid-samples:N` (MATLAB); also
    /// bisector-, som-, mom-, lom- with the same integrations, weighted_average, weighted_sum.
    #[arg(long)]
    defuzzifier: Option<String>,
}

#[derive(Subcommand)]
enum Command {
    /// Evaluate an engine at every point of a CSV or FLD file and write the results to stdout.
    Eval {
        /// The rule base (.yaml, .fll or .fis).
        engine: PathBuf,
        /// The points: a header naming the inputs (any order; columns naming outputs are
        /// skipped), one point per line; `-` reads stdin.
        #[arg(long)]
        input: PathBuf,
        /// The points' format (default: by extension, CSV for stdin).
        #[arg(long, value_enum)]
        input_format: Option<points::Table>,
        /// The results' format (default: the points' format).
        #[arg(long, value_enum)]
        output_format: Option<points::Table>,
        #[command(flatten)]
        load: Load,
    },
    /// Convert a rule base between .yaml, .fll and .fis.
    Convert {
        /// The rule base to read.
        input: PathBuf,
        /// The file to write (its extension names the format, unless --to).
        output: PathBuf,
        /// The output's format (default: by extension).
        #[arg(long, value_parser = ["yaml", "fll", "fis"])]
        to: Option<String>,
        #[command(flatten)]
        load: Load,
    },
    /// Validate an engine and describe it: variables, terms, rules, unused terms, rules that
    /// can never fire.
    Check {
        /// The rule base (.yaml, .fll or .fis).
        engine: PathBuf,
        #[command(flatten)]
        load: Load,
    },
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
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Eval {
            engine,
            input,
            input_format,
            output_format,
            load,
        } => eval(&engine, &input, input_format, output_format, &load),
        Command::Convert {
            input,
            output,
            to,
            load,
        } => convert(&input, &output, to.as_deref(), &load),
        Command::Check { engine, load } => check(&engine, &load),
        Command::Surface(args) => surface::run(&args),
        Command::Bench(args) => bench::run(&args),
        Command::Stability(args) => stability::run(&args),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        // The reader stopped reading (`fuzzy eval ... | head`): not an error.
        Err(msg) if msg == CLOSED_PIPE => ExitCode::SUCCESS,
        Err(msg) => {
            eprintln!("fuzzy: {}", msg.replace('\n', " "));
            ExitCode::from(1)
        }
    }
}

/// The error of a write to a closed pipe, which ends the command quietly.
const CLOSED_PIPE: &str = "stdout closed";

fn format_of(path: &Path, name: Option<&str>) -> Result<Format, String> {
    match name {
        Some(n) => Format::from_name(n).ok_or_else(|| format!("unknown format `{n}`")),
        None => Format::from_path(path).ok_or_else(|| {
            format!(
                "{}: unknown extension (use .yaml, .fll or .fis, or --format)",
                path.display()
            )
        }),
    }
}

/// Reads a rule base's specification, the defuzzifier override applied.
fn load_spec(path: &Path, load: &Load) -> Result<fuzzy_core::EngineSpec, String> {
    let format = format_of(path, load.format.as_deref())?;
    let mut spec = fuzzy_core::io::read_file(path, Some(format))
        .map_err(|e| format!("{}: {e}", path.display()))?;
    if let Some(text) = &load.defuzzifier {
        let d: Defuzzifier = text.parse().map_err(|e| format!("--defuzzifier: {e}"))?;
        spec.use_defuzzifier(d);
    }
    Ok(spec)
}

/// Reads and builds an engine.
fn load_engine(path: &Path, load: &Load) -> Result<Engine, String> {
    let spec = load_spec(path, load)?;
    Engine::new(spec).map_err(|e| format!("{}: {e}", path.display()))
}

fn eval(
    engine_path: &Path,
    input: &Path,
    input_format: Option<points::Table>,
    output_format: Option<points::Table>,
    load: &Load,
) -> Result<(), String> {
    let engine = load_engine(engine_path, load)?;
    let pts = points::read(&engine, input, input_format)?;
    let format = output_format
        .or(input_format)
        .unwrap_or(if input == Path::new("-") {
            points::Table::Csv
        } else {
            points::Table::of(input)
        });
    let stdout = std::io::stdout();
    let mut out = std::io::BufWriter::new(stdout.lock());
    let io_err = |e: std::io::Error| {
        if e.kind() == std::io::ErrorKind::BrokenPipe {
            CLOSED_PIPE.to_string()
        } else {
            format!("writing output: {e}")
        }
    };
    let names = engine
        .input_names()
        .chain(engine.output_names())
        .map(String::from);
    writeln!(out, "{}", points::line(format, names)).map_err(io_err)?;
    let mut scratch = engine.scratch();
    let mut row = vec![0.0; engine.input_count() + engine.output_count()];
    let ni = engine.input_count();
    for (xs, line) in pts.rows.iter().zip(&pts.lines) {
        row[..ni].copy_from_slice(xs);
        let (ins, outs) = row.split_at_mut(ni);
        engine
            .evaluate(ins, outs, &mut scratch)
            .map_err(|e| format!("{} line {line}: {e}", pts.source))?;
        writeln!(out, "{}", points::numbers(format, &row)).map_err(io_err)?;
    }
    out.flush().map_err(io_err)?;
    Ok(())
}

fn convert(input: &Path, output: &Path, to: Option<&str>, load: &Load) -> Result<(), String> {
    let spec = load_spec(input, load)?;
    // Validate before writing: a converted file is always one the engine accepts.
    Engine::new(spec.clone()).map_err(|e| format!("{}: {e}", input.display()))?;
    let format = format_of(output, to)?;
    let text = format
        .write(&spec)
        .map_err(|e| format!("{}: {e}", output.display()))?;
    for note in format.notes(&spec) {
        eprintln!("fuzzy: note: {note}");
    }
    if let Some(dir) = output.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    }
    std::fs::write(output, text).map_err(|e| format!("{}: {e}", output.display()))
}

fn check(path: &Path, load: &Load) -> Result<(), String> {
    let engine = load_engine(path, load)?;
    print!("{}", check::report(&engine)?);
    Ok(())
}
