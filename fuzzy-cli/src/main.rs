//! The `fuzzy` command: evaluate fuzzy rule bases.
//!
//! `fuzzy eval ENGINE.yaml --input POINTS.csv [--defuzzifier SPEC]` reads a CSV whose header
//! names the input variables and writes to stdout a CSV of the inputs and every output, with
//! numbers that read back to the same bits.
//!
//! `fuzzy stability PLANT.yaml --k1 X --k2 Y [--ts T] [--form paper|pi]` prints the linearised
//! loop's stability report as JSON; with `--map K1MIN:K1MAX:N,K2MIN:K2MAX:N` the stable region
//! as CSV.

#![forbid(unsafe_code)]

mod number;
mod stability;

use clap::{Parser, Subcommand};
use fuzzy_core::{Defuzzifier, Engine, Integration};
use std::io::Write;
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(Parser)]
#[command(
    name = "fuzzy",
    version,
    about = "Evaluate and inspect fuzzy rule bases"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Evaluate an engine at every point of a CSV file and write the results as CSV to stdout.
    Eval {
        /// The rule base (YAML).
        engine: PathBuf,
        /// CSV with a header naming the input variables (any order; extra columns are an error).
        #[arg(long)]
        input: PathBuf,
        /// Override every output's defuzzifier: `centroid` (exact), `centroid-midpoint:N`
        /// (fuzzylite: midpoint rule on N cells, and activations below 1e-6 do not fire, as in
        /// fuzzylite), `centroid-trapezoid:N` (Octave), `centroid-samples:N` (MATLAB); also
        /// bisector-, som-, mom-, lom- with the same integrations.
        #[arg(long)]
        defuzzifier: Option<String>,
    },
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
            defuzzifier,
        } => eval(&engine, &input, defuzzifier.as_deref()),
        Command::Stability(args) => stability::run(&args),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(msg) => {
            eprintln!("fuzzy: {}", msg.replace('\n', " "));
            ExitCode::from(1)
        }
    }
}

fn load_engine(path: &std::path::Path, defuzzifier: Option<&str>) -> Result<Engine, String> {
    let engine = Engine::from_yaml_file(path).map_err(|e| format!("{}: {e}", path.display()))?;
    match defuzzifier {
        None => Ok(engine),
        Some(spec) => {
            let d: Defuzzifier = spec.parse().map_err(|e| format!("--defuzzifier: {e}"))?;
            let err = |e: fuzzy_core::Error| format!("--defuzzifier {spec}: {e}");
            let engine = engine.with_defuzzifier(d).map_err(err)?;
            match d.integration {
                // fuzzylite's midpoint rule comes with its firing rule.
                Integration::Midpoint { .. } => engine
                    .with_firing_threshold(fuzzy_core::engine::FUZZYLITE_THRESHOLD)
                    .map_err(err),
                _ => Ok(engine),
            }
        }
    }
}

fn eval(
    engine_path: &std::path::Path,
    input: &std::path::Path,
    defuzzifier: Option<&str>,
) -> Result<(), String> {
    let engine = load_engine(engine_path, defuzzifier)?;
    let mut reader = csv::ReaderBuilder::new()
        .trim(csv::Trim::All)
        .from_path(input)
        .map_err(|e| format!("{}: {e}", input.display()))?;
    let header = reader
        .headers()
        .map_err(|e| format!("{}: {e}", input.display()))?
        .clone();
    let mut column_of = vec![usize::MAX; engine.input_count()];
    for (c, name) in header.iter().enumerate() {
        match engine.input_index(name) {
            Some(i) if column_of[i] == usize::MAX => column_of[i] = c,
            Some(_) => {
                return Err(format!(
                    "{}: column `{name}` appears twice",
                    input.display()
                ));
            }
            None => {
                let names: Vec<&str> = engine.input_names().collect();
                return Err(format!(
                    "{}: column `{name}` is not an input of the engine (inputs: {})",
                    input.display(),
                    names.join(", ")
                ));
            }
        }
    }
    if let Some(i) = column_of.iter().position(|&c| c == usize::MAX) {
        let name = engine.input_names().nth(i).unwrap_or("?");
        return Err(format!("{}: no column for input `{name}`", input.display()));
    }
    let stdout = std::io::stdout();
    let mut out = std::io::BufWriter::new(stdout.lock());
    let names: Vec<&str> = engine.input_names().chain(engine.output_names()).collect();
    let io_err = |e: std::io::Error| format!("writing output: {e}");
    writeln!(out, "{}", names.join(",")).map_err(io_err)?;
    let mut scratch = engine.scratch();
    let mut xs = vec![0.0; engine.input_count()];
    let mut ys = vec![0.0; engine.output_count()];
    let mut line = String::new();
    for (row, record) in reader.records().enumerate() {
        let line_no = row + 2;
        let record = record.map_err(|e| format!("{}: {e}", input.display()))?;
        for (i, &c) in column_of.iter().enumerate() {
            let field = record.get(c).unwrap_or("");
            xs[i] = field.parse::<f64>().map_err(|_| {
                format!(
                    "{} line {line_no}: `{field}` is not a number",
                    input.display()
                )
            })?;
        }
        engine
            .evaluate(&xs, &mut ys, &mut scratch)
            .map_err(|e| format!("{} line {line_no}: {e}", input.display()))?;
        line.clear();
        for (k, v) in xs.iter().chain(ys.iter()).enumerate() {
            if k > 0 {
                line.push(',');
            }
            line.push_str(&number::g17(*v));
        }
        writeln!(out, "{line}").map_err(io_err)?;
    }
    out.flush().map_err(io_err)?;
    Ok(())
}
