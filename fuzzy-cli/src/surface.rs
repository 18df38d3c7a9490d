//! `fuzzy surface`: a two-input control surface (the paper's Fig. 5) or the membership functions
//! (its Fig. 4), as SVG or CSV.

use crate::error::{CliError, Result};
use crate::number::g17;
use std::io::Write;
use std::path::PathBuf;

/// Arguments of `fuzzy surface`.
#[derive(clap::Args)]
pub struct Args {
    /// The rule base (.yaml, .fll, .fis or .fcl).
    engine: PathBuf,
    /// Where to write: `FILE.svg` (a figure) or `FILE.csv` (the numbers).
    #[arg(long)]
    out: PathBuf,
    /// Points per axis (surface) or per variable (terms).
    #[arg(long, default_value_t = 61)]
    resolution: usize,
    /// Plot the membership functions of every variable instead of the surface.
    #[arg(long)]
    terms: bool,
    /// The two inputs to sweep, `X,Y` (default: the first two); other inputs are held at the
    /// middle of their ranges.
    #[arg(long)]
    inputs: Option<String>,
    /// The output to read (default: the first).
    #[arg(long)]
    output: Option<String>,
    #[command(flatten)]
    load: crate::load::Load,
}

enum Kind {
    Svg,
    Csv,
}

/// Runs the command.
pub fn run(args: &Args) -> Result {
    let kind = match args.out.extension().and_then(|e| e.to_str()) {
        Some(e) if e.eq_ignore_ascii_case("svg") => Kind::Svg,
        Some(e) if e.eq_ignore_ascii_case("csv") => Kind::Csv,
        _ => {
            return Err(CliError::usage(format!(
                "--out {}: the file name must end in .svg or .csv",
                args.out.display()
            )));
        }
    };
    if args.resolution < 2 || args.resolution > 2001 {
        return Err(CliError::usage(format!(
            "--resolution {}: must be 2 to 2001",
            args.resolution
        )));
    }
    let engine = args.load.engine(&args.engine)?;
    if let Some(dir) = args.out.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir)
            .map_err(|e| CliError::input(format!("{}: {e}", dir.display())))?;
    }
    let io = |e: std::io::Error| CliError::input(format!("{}: {e}", args.out.display()));
    let plot =
        |e: Box<dyn std::error::Error>| CliError::input(format!("{}: {e}", args.out.display()));
    if args.terms {
        return match kind {
            Kind::Svg => fuzzy_core::plot::membership_svg(&args.out, &engine, &[]).map_err(plot),
            Kind::Csv => {
                let mut w = std::io::BufWriter::new(std::fs::File::create(&args.out).map_err(io)?);
                writeln!(w, "variable,term,x,degree").map_err(io)?;
                for (v, t, x, d) in fuzzy_core::plot::membership_samples(&engine, args.resolution) {
                    writeln!(w, "{v},{t},{},{}", g17(x), g17(d)).map_err(io)?;
                }
                w.flush().map_err(io)
            }
        };
    }
    let (ix, iy) = match &args.inputs {
        None if engine.input_count() >= 2 => (0, 1),
        None => {
            return Err(CliError::input(format!(
                "{}: a surface needs two inputs, the engine has {}",
                args.engine.display(),
                engine.input_count()
            )));
        }
        Some(s) => {
            let names: Vec<&str> = s.split(',').map(str::trim).collect();
            let find = |n: &str| {
                engine.input_index(n).ok_or_else(|| {
                    CliError::usage(format!("--inputs: `{n}` is not an input of the engine"))
                })
            };
            match names.as_slice() {
                [x, y] if x != y => (find(x)?, find(y)?),
                _ => {
                    return Err(CliError::usage(format!(
                        "--inputs {s}: give two different inputs, X,Y"
                    )));
                }
            }
        }
    };
    let out = match &args.output {
        None => 0,
        Some(n) => engine.output_index(n).ok_or_else(|| {
            CliError::usage(format!("--output: `{n}` is not an output of the engine"))
        })?,
    };
    let held: Vec<f64> = (0..engine.input_count())
        .map(|i| engine.input_range(i).map_or(0.0, |r| 0.5 * (r[0] + r[1])))
        .collect();
    let n = args.resolution;
    let s = engine
        .surface(ix, iy, out, n, n, &held)
        .map_err(|e| CliError::input(e.to_string()))?;
    let names: Vec<&str> = engine.input_names().collect();
    let oname = engine.output_names().nth(out).unwrap_or("?");
    let (xn, yn) = (names[ix], names[iy]);
    match kind {
        Kind::Svg => fuzzy_core::plot::surface_svg(
            &args.out,
            &engine,
            &s,
            [xn, yn],
            out,
            &format!(
                "Control surface {oname}({xn}, {yn}) of {}: red = high, blue = low",
                engine.name()
            ),
        )
        .map_err(plot),
        Kind::Csv => {
            let mut w = std::io::BufWriter::new(std::fs::File::create(&args.out).map_err(io)?);
            writeln!(w, "{xn},{yn},{oname}").map_err(io)?;
            for (j, y) in s.ys.iter().enumerate() {
                for (i, x) in s.xs.iter().enumerate() {
                    let v = s.at(i, j).unwrap_or(f64::NAN);
                    writeln!(w, "{},{},{}", g17(*x), g17(*y), g17(v)).map_err(io)?;
                }
            }
            w.flush().map_err(io)
        }
    }
}
