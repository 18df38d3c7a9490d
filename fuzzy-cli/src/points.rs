//! Points to evaluate, read from CSV (a header naming the columns) or fuzzylite's FLD (a first
//! line of names, space-separated values, `#` comments), from a file or stdin; results written
//! back in either form.

use crate::number::g17;
use fuzzy_core::Engine;
use std::io::{BufRead, Read};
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
pub fn read(engine: &Engine, path: &Path, format: Option<Table>) -> Result<Points, String> {
    let stdin = path == Path::new("-");
    let source = if stdin {
        "stdin".to_string()
    } else {
        path.display().to_string()
    };
    let format = format.unwrap_or(if stdin { Table::Csv } else { Table::of(path) });
    let mut text = String::new();
    if stdin {
        std::io::stdin()
            .lock()
            .take(fuzzy_core::io::yaml::MAX_BYTES as u64 * 16)
            .read_to_string(&mut text)
            .map_err(|e| format!("{source}: {e}"))?;
    } else {
        text = std::fs::read_to_string(path).map_err(|e| format!("{source}: {e}"))?;
    }
    let mut header: Option<(usize, Vec<String>)> = None;
    let mut records: Vec<(usize, Vec<String>)> = Vec::new();
    match format {
        Table::Csv => {
            let mut reader = csv::ReaderBuilder::new()
                .trim(csv::Trim::All)
                .has_headers(false)
                .flexible(true)
                .from_reader(text.as_bytes());
            for rec in reader.records() {
                let rec = rec.map_err(|e| format!("{source}: {e}"))?;
                let line = rec.position().map_or(0, |p| p.line() as usize);
                let fields: Vec<String> = rec.iter().map(String::from).collect();
                if header.is_none() {
                    header = Some((line, fields));
                } else {
                    records.push((line, fields));
                }
            }
        }
        Table::Fld => {
            for (i, l) in text.as_bytes().lines().enumerate() {
                let l = l.map_err(|e| format!("{source}: {e}"))?;
                let l = l.split('#').next().unwrap_or("").trim().to_string();
                if l.is_empty() {
                    continue;
                }
                let fields: Vec<String> = l.split_whitespace().map(String::from).collect();
                if header.is_none() {
                    header = Some((i + 1, fields));
                } else {
                    records.push((i + 1, fields));
                }
            }
        }
    }
    let Some((_, names)) = header else {
        return Err(format!(
            "{source}: empty (expected a header naming the inputs)"
        ));
    };
    let mut column_of = vec![usize::MAX; engine.input_count()];
    for (c, name) in names.iter().enumerate() {
        match engine.input_index(name) {
            Some(i) if column_of[i] == usize::MAX => column_of[i] = c,
            Some(_) => return Err(format!("{source}: column `{name}` appears twice")),
            None if engine.output_index(name).is_some() => {}
            None => {
                let inputs: Vec<&str> = engine.input_names().collect();
                return Err(format!(
                    "{source}: column `{name}` is not a variable of the engine (inputs: {})",
                    inputs.join(", ")
                ));
            }
        }
    }
    if let Some(i) = column_of.iter().position(|&c| c == usize::MAX) {
        let name = engine.input_names().nth(i).unwrap_or("?");
        return Err(format!("{source}: no column for input `{name}`"));
    }
    let mut rows = Vec::with_capacity(records.len());
    let mut lines = Vec::with_capacity(records.len());
    for (line, fields) in records {
        let mut row = Vec::with_capacity(column_of.len());
        for &c in &column_of {
            let field = fields.get(c).map(String::as_str).unwrap_or("");
            row.push(
                field
                    .parse::<f64>()
                    .map_err(|_| format!("{source} line {line}: `{field}` is not a number"))?,
            );
        }
        rows.push(row);
        lines.push(line);
    }
    Ok(Points {
        rows,
        source,
        lines,
    })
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
