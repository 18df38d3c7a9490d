//! Points to evaluate, read from CSV (a header naming the columns) or fuzzylite's FLD (a first
//! line of names, space-separated values, `#` comments), from a file or stdin; results written
//! back in either form.

use crate::error::{CliError, Result};
use crate::number::g17;
use fuzzy_core::Engine;
use fuzzy_core::io::fld::Dataset;
use std::path::Path;

/// A table format for points.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Table {
    /// Comma-separated, with a header.
    Csv,
    /// fuzzylite's dataset format: space-separated, a first line of names.
    Fld,
}

impl Table {
    /// The format a path's extension says (`.fld`, else CSV).
    pub fn of(path: &Path) -> Table {
        match path.extension().and_then(|e| e.to_str()) {
            Some(e) if e.eq_ignore_ascii_case("fld") => Table::Fld,
            _ => Table::Csv,
        }
    }
}

/// Input points: one row per evaluation, the engine's inputs in engine order.
pub struct Points {
    /// The rows.
    pub rows: Vec<Vec<f64>>,
    /// Where the text came from, for messages.
    pub source: String,
    /// The 1-based line of each row, for messages.
    pub lines: Vec<usize>,
}

/// Reads points for `engine`. Columns name inputs (any order); columns that name outputs (a
/// dataset with its expected values) are skipped; any other name is an error.
pub fn read(engine: &Engine, path: &Path, format: Option<Table>) -> Result<Points> {
    let stdin = path == Path::new("-");
    let source = if stdin {
        "stdin".to_string()
    } else {
        path.display().to_string()
    };
    let format = format.unwrap_or(if stdin { Table::Csv } else { Table::of(path) });
    let bad = |e: &dyn std::fmt::Display| CliError::input(format!("{source}: {e}"));
    let text = crate::text::read(path, &source)?;
    let table = match format {
        Table::Csv => csv_table(&text).map_err(|e| CliError::input(format!("{source}{e}")))?,
        Table::Fld => fuzzy_core::io::fld::parse(&text).map_err(|e| bad(&e))?,
    };
    let mut column_of = vec![usize::MAX; engine.input_count()];
    for (c, name) in table.names.iter().enumerate() {
        match engine.input_index(name) {
            Some(i) if column_of[i] == usize::MAX => column_of[i] = c,
            Some(_) => return Err(bad(&format!("column `{name}` appears twice"))),
            None if engine.output_index(name).is_some() => {}
            None => {
                let inputs: Vec<&str> = engine.input_names().collect();
                return Err(bad(&format!(
                    "column `{name}` is not a variable of the engine (inputs: {})",
                    inputs.join(", ")
                )));
            }
        }
    }
    if let Some(i) = column_of.iter().position(|&c| c == usize::MAX) {
        let name = engine.input_names().nth(i).unwrap_or("?");
        return Err(bad(&format!("no column for input `{name}`")));
    }
    let rows = table
        .rows
        .iter()
        .map(|r| column_of.iter().map(|&c| r[c]).collect())
        .collect();
    Ok(Points {
        rows,
        source,
        lines: table.lines,
    })
}

/// A CSV table as a dataset: a header, then numbers. The error begins with its place (` line
/// N: `), to follow the source's name.
fn csv_table(text: &str) -> std::result::Result<Dataset, String> {
    let mut reader = csv::ReaderBuilder::new()
        .trim(csv::Trim::All)
        .has_headers(false)
        .flexible(true)
        .from_reader(text.as_bytes());
    let mut names: Option<Vec<String>> = None;
    let (mut rows, mut lines) = (Vec::new(), Vec::new());
    for rec in reader.records() {
        let rec = rec.map_err(|e| format!(": {e}"))?;
        let line = rec.position().map_or(0, |p| p.line() as usize);
        let Some(header) = &names else {
            names = Some(rec.iter().map(String::from).collect());
            continue;
        };
        if rec.len() != header.len() {
            return Err(format!(
                " line {line}: {} fields, but the header names {} columns",
                rec.len(),
                header.len()
            ));
        }
        let row = rec
            .iter()
            .map(|f| {
                f.parse::<f64>()
                    .map_err(|_| format!(" line {line}: `{f}` is not a number"))
            })
            .collect::<std::result::Result<Vec<f64>, String>>()?;
        rows.push(row);
        lines.push(line);
    }
    let names = names.ok_or_else(|| ": empty (expected a header naming the inputs)".to_string())?;
    Ok(Dataset { names, rows, lines })
}

/// Writes a header or a row in a table format.
pub fn line(format: Table, fields: impl Iterator<Item = String>) -> String {
    let sep = match format {
        Table::Csv => ",",
        Table::Fld => " ",
    };
    fields.collect::<Vec<_>>().join(sep)
}

/// A row of numbers, each reading back to the same bits.
pub fn numbers(format: Table, values: &[f64]) -> String {
    line(format, values.iter().map(|v| g17(*v)))
}
