//! `fuzzy eval`: an engine evaluated at every point of a CSV or FLD table, the inputs and every
//! output written to standard output in numbers that read back to the same bits.

use crate::error::{CliError, Result};
use crate::load::Load;
use crate::points::{self, Table};
use std::io::{IsTerminal, Write};
use std::path::{Path, PathBuf};

/// Arguments of `fuzzy eval`.
#[derive(clap::Args)]
pub struct Args {
    /// The rule base (.yaml, .fll, .fis or .fcl).
    engine: PathBuf,
    /// The points: a header naming the inputs (any order; columns naming outputs are skipped),
    /// one point per line; `-` reads stdin.
    #[arg(long)]
    input: PathBuf,
    /// The points' format (default: by extension, CSV for stdin).
    #[arg(long, value_enum)]
    input_format: Option<Table>,
    /// The results' format (default: the points' format).
    #[arg(long, value_enum)]
    output_format: Option<Table>,
    #[command(flatten)]
    load: Load,
}

/// Runs the command: rows read, evaluated and written a block at a time, in constant memory.
pub fn run(args: &Args) -> Result {
    let engine = args.load.engine(&args.engine)?;
    let mut points = points::Reader::open(&engine, &args.input, args.input_format)?;
    let format =
        args.output_format
            .or(args.input_format)
            .unwrap_or(if args.input == Path::new("-") {
                Table::Csv
            } else {
                Table::of(&args.input)
            });
    let stdout = std::io::stdout();
    let mut out = std::io::BufWriter::new(stdout.lock());
    let names = engine
        .input_names()
        .chain(engine.output_names())
        .map(String::from);
    writeln!(out, "{}", points::line(format, names)).map_err(CliError::writing)?;
    let mut scratch = engine.scratch();
    let mut row = vec![0.0; engine.input_count() + engine.output_count()];
    let ni = engine.input_count();
    // Progress on a terminal when the results go elsewhere (a file, a pipe): the points done.
    let bar = if std::io::stderr().is_terminal() && !std::io::stdout().is_terminal() {
        indicatif::ProgressBar::new_spinner().with_style(
            indicatif::ProgressStyle::with_template("{spinner} {pos} points ({per_sec})")
                .unwrap_or_else(|_| indicatif::ProgressStyle::default_spinner()),
        )
    } else {
        indicatif::ProgressBar::hidden()
    };
    // Rows are read into blocks of columns and each block evaluated as one batch
    // (`Engine::evaluate_batch`: the numbers of one evaluation per row, in order), so memory
    // stays constant.
    const BLOCK: usize = 1024;
    let no = engine.output_count();
    let mut ins = vec![vec![0.0; BLOCK]; ni];
    let mut outs = vec![vec![0.0; BLOCK]; no];
    let mut lines = vec![0usize; BLOCK];
    let mut done = 0u64;
    let mut finished = false;
    // A row that cannot be read ends the run after the rows before it are written.
    let mut unreadable = None;
    while !finished {
        let mut n = 0;
        while n < BLOCK {
            let line = match points.next(&mut row[..ni]) {
                Ok(Some(line)) => line,
                Ok(None) => {
                    finished = true;
                    break;
                }
                Err(e) => {
                    unreadable = Some(e);
                    finished = true;
                    break;
                }
            };
            for (c, &x) in ins.iter_mut().zip(&row[..ni]) {
                c[n] = x;
            }
            lines[n] = line;
            n += 1;
        }
        let inputs: Vec<&[f64]> = ins.iter().map(|c| &c[..n]).collect();
        let mut outputs: Vec<&mut [f64]> = outs.iter_mut().map(|c| &mut c[..n]).collect();
        // A refused point ends the run after the rows before it are written, as before.
        let (good, failure) = match engine.evaluate_batch(&inputs, &mut outputs, &mut scratch) {
            Ok(()) => (n, None),
            Err(fuzzy_core::Error::AtPoint { point, error }) => (
                point,
                Some(CliError::input(format!(
                    "{} line {}: {error}",
                    points.source, lines[point]
                ))),
            ),
            Err(other) => (
                0,
                Some(CliError::input(format!("{}: {other}", points.source))),
            ),
        };
        for k in 0..good {
            for (x, c) in row.iter_mut().zip(ins.iter().chain(&outs)) {
                *x = c[k];
            }
            writeln!(out, "{}", points::numbers(format, &row)).map_err(CliError::writing)?;
        }
        if let Some(e) = failure.or(unreadable.take()) {
            out.flush().map_err(CliError::writing)?;
            return Err(e);
        }
        done += n as u64;
        bar.set_position(done);
    }
    bar.finish_and_clear();
    out.flush().map_err(CliError::writing)
}
