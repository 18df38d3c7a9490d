//! fuzzylite's dataset format (`.fld`): a first line of variable names, then one row of numbers
//! per line, separated by spaces; `#` starts a comment; `nan` and `inf` are numbers.
//!
//! ```
//! let d = fuzzy_core::io::fld::parse("# tipper\nservice food tip\n1 2 nan\n\n3 4 5 # a row\n")?;
//! assert_eq!(d.names, ["service", "food", "tip"]);
//! assert_eq!(d.rows[1], [3.0, 4.0, 5.0]);
//! assert_eq!(d.lines, [3, 5]);
//! # Ok::<(), fuzzy_core::Error>(())
//! ```

use super::located;
use crate::error::{Error, Result};
use alloc::format;
use alloc::string::{String, ToString};
use alloc::vec::Vec;

/// The largest dataset accepted.
pub const MAX_BYTES: usize = 256 << 20;

/// A dataset: its columns' names and its rows, each as long as the names.
#[derive(Clone, Debug, PartialEq)]
pub struct Dataset {
    /// The variables, in column order (fuzzylite writes the inputs, then the outputs).
    pub names: Vec<String>,
    /// The rows, in file order.
    pub rows: Vec<Vec<f64>>,
    /// The 1-based line of each row, for messages.
    pub lines: Vec<usize>,
}

/// Parses a dataset. Errors carry the line and column: a word that is not a number, a row of
/// another length than the names.
pub fn parse(text: &str) -> Result<Dataset> {
    let text = super::without_bom(text);
    if text.len() > MAX_BYTES {
        return Err(Error::Parse {
            line: None,
            column: None,
            message: format!("dataset is larger than {MAX_BYTES} bytes"),
        });
    }
    let mut names: Option<Vec<String>> = None;
    let (mut rows, mut lines) = (Vec::new(), Vec::new());
    for (i, raw) in text.lines().enumerate() {
        let line = i + 1;
        let content = raw.split('#').next().unwrap_or("");
        if content.trim().is_empty() {
            continue;
        }
        let words = content
            .split_whitespace()
            .map(|w| (w, w.as_ptr() as usize - raw.as_ptr() as usize + 1));
        let Some(header) = &names else {
            names = Some(words.map(|(w, _)| w.to_string()).collect());
            continue;
        };
        let mut row = Vec::with_capacity(header.len());
        for (w, column) in words {
            row.push(
                w.parse::<f64>()
                    .map_err(|_| located(line, column, format!("`{w}` is not a number")))?,
            );
        }
        if row.len() != header.len() {
            return Err(located(
                line,
                1,
                format!(
                    "{} values, but the first line names {} variables",
                    row.len(),
                    header.len()
                ),
            ));
        }
        rows.push(row);
        lines.push(line);
    }
    let Some(names) = names else {
        return Err(Error::Parse {
            line: None,
            column: None,
            message: "empty: expected a first line of variable names".into(),
        });
    };
    Ok(Dataset { names, rows, lines })
}

/// Reads a dataset from a file.
pub fn read_file(path: impl AsRef<std::path::Path>) -> Result<Dataset> {
    parse(&super::read_text(path.as_ref(), MAX_BYTES)?)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn errors_say_where() {
        let e = parse("a b\n1 x\n").unwrap_err().to_string();
        assert_eq!(e, "line 2, column 3: `x` is not a number");
        let e = parse("a b\n1 2\n3\n").unwrap_err().to_string();
        assert!(e.starts_with("line 3, column 1: 1 values"), "{e}");
        assert!(parse("# nothing\n").is_err());
    }
}
