//! Text from a file or from stdin (`-`), refused beyond a size rather than cut.

use crate::error::{CliError, Result};
use std::io::Read;
use std::path::Path;

/// The most bytes a table of points or a plant file may hold (fuzzylite's dataset limit).
pub const MAX_BYTES: usize = fuzzy_core::io::fld::MAX_BYTES;

/// The text at `path` (`-` for stdin), at most [`MAX_BYTES`]; `source` names it in messages.
pub fn read(path: &Path, source: &str) -> Result<String> {
    let bad = |e: &dyn std::fmt::Display| CliError::input(format!("{source}: {e}"));
    let mut text = String::new();
    if path == Path::new("-") {
        std::io::stdin()
            .lock()
            .take(MAX_BYTES as u64 + 1)
            .read_to_string(&mut text)
            .map_err(|e| bad(&e))?;
    } else {
        let file = std::fs::File::open(path).map_err(|e| bad(&e))?;
        file.take(MAX_BYTES as u64 + 1)
            .read_to_string(&mut text)
            .map_err(|e| bad(&e))?;
    }
    if text.len() > MAX_BYTES {
        return Err(bad(&format!("larger than {MAX_BYTES} bytes")));
    }
    Ok(text)
}
