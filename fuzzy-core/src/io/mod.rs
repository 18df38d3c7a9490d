//! Reading and writing rule bases, and datasets. YAML (yaml_serde) is our own format; all YAML
//! code lives in [`yaml`], so the backend could change in one place. [`fll`] reads and writes
//! the fuzzylite language, [`fis`] MATLAB's and Octave's `.fis`; [`Format`] is the one table of
//! them (names, extensions, reader, writer). [`fld`] reads fuzzylite's datasets.

pub mod fcl;
pub mod fis;
pub mod fld;
pub mod fll;
pub mod yaml;

use crate::error::{Error, Result};
use crate::spec::EngineSpec;
use alloc::string::String;
use alloc::vec::Vec;

/// Makes [`Format`], `Format::ALL`, `Format::names` and the reader, writer and notes of each
/// from one table, a line per format naming its module (which must have `parse`, `write` and
/// `notes`), so that a format cannot be half-added.
macro_rules! formats {
    ($($(#[$attr:meta])* $variant:ident: $module:ident [$($name:literal),+],)+) => {
        /// A rule-base file format.
        #[derive(Clone, Copy, Debug, PartialEq, Eq)]
        pub enum Format {
            $($(#[$attr])* $variant,)+
        }

        impl Format {
            /// Every format, in the order of the declaration.
            pub const ALL: [Format; [$(Format::$variant),+].len()] = [$(Format::$variant),+];

            /// The format's name (`yaml`, `fll`, `fis`), then its file extensions.
            fn names(self) -> &'static [&'static str] {
                match self {
                    $(Format::$variant => &[$($name),+],)+
                }
            }

            /// Parses a document in this format.
            pub fn parse(self, text: &str) -> Result<EngineSpec> {
                match self {
                    $(Format::$variant => $module::parse(text),)+
                }
            }

            /// Writes a specification in this format (an error for what the format cannot
            /// express).
            pub fn write(self, spec: &EngineSpec) -> Result<String> {
                match self {
                    $(Format::$variant => $module::write(spec),)+
                }
            }

            /// What writing `spec` in this format says differently from the engine, one
            /// sentence each (settings the format leaves to the tool that reads it).
            pub fn notes(self, spec: &EngineSpec) -> Vec<String> {
                match self {
                    $(Format::$variant => $module::notes(spec),)+
                }
            }
        }
    };
}

formats! {
    /// Our YAML schema.
    Yaml: yaml ["yaml", "yml"],
    /// fuzzylite's `.fll`.
    Fll: fll ["fll"],
    /// MATLAB's and Octave's `.fis`.
    Fis: fis ["fis"],
    /// IEC 61131-7's FCL (fuzzylite's and jFuzzyLogic's dialects).
    Fcl: fcl ["fcl"],
}

impl Format {
    /// The format's name: `yaml`, `fll`, `fis`, `fcl`.
    pub fn name(self) -> &'static str {
        self.names()[0]
    }

    /// The format a file name's extension says (`.yaml`/`.yml`, `.fll`, `.fis`).
    pub fn from_path(path: &std::path::Path) -> Option<Format> {
        Format::from_name(path.extension()?.to_str()?)
    }

    /// Parses a format name or extension, in any case: `yaml`, `yml`, `fll`, `fis`.
    pub fn from_name(name: &str) -> Option<Format> {
        let lower = name.to_ascii_lowercase();
        Format::ALL
            .into_iter()
            .find(|f| f.names().contains(&lower.as_str()))
    }

    /// The extensions of every format, for messages: `.yaml, .yml, .fll, .fis or .fcl`.
    pub fn extensions_text() -> String {
        let all: Vec<String> = Format::ALL
            .iter()
            .flat_map(|f| f.names())
            .map(|e| alloc::format!(".{e}"))
            .collect();
        crate::error::alternatives(&all)
    }
}

/// The rule bases this crate ships, by the name a configuration file gives them after
/// `builtin:` (see [`read_named`]).
pub const BUILTIN: &[(&str, &str)] = &[
    ("paper_table1", yaml::PAPER_TABLE1),
    ("paper_table1_symmetric", yaml::PAPER_TABLE1_SYMMETRIC),
];

/// Reads the rule base a configuration file names: `builtin:NAME` for one this crate ships
/// ([`BUILTIN`]: `builtin:paper_table1` is [`yaml::PAPER_TABLE1`],
/// `builtin:paper_table1_symmetric` is [`yaml::PAPER_TABLE1_SYMMETRIC`]), else the file at that path,
/// relative to `dir` (the configuration's folder) unless absolute, in the format its extension
/// says.
///
/// ```
/// let spec = fuzzy_core::io::read_named("builtin:paper_table1", None)?;
/// assert_eq!(spec.name, "paper_table1");
/// assert!(fuzzy_core::io::read_named("builtin:tipper", None).is_err());
/// # Ok::<(), fuzzy_core::Error>(())
/// ```
pub fn read_named(name: &str, dir: Option<&std::path::Path>) -> Result<EngineSpec> {
    if let Some(builtin) = name.strip_prefix("builtin:") {
        let Some((_, text)) = BUILTIN.iter().find(|(n, _)| *n == builtin) else {
            let known: alloc::vec::Vec<&str> = BUILTIN.iter().map(|(n, _)| *n).collect();
            return Err(Error::Parse {
                line: None,
                column: None,
                message: alloc::format!(
                    "`{name}`: no such built-in rule base (built in: {})",
                    known.join(", ")
                ),
            });
        };
        return yaml::parse(text);
    }
    let path = std::path::Path::new(name);
    match dir {
        Some(d) => read_file(d.join(path), None),
        None => read_file(path, None),
    }
}

/// Reads a rule base in the format its extension names, or `format` when given.
pub fn read_file(path: impl AsRef<std::path::Path>, format: Option<Format>) -> Result<EngineSpec> {
    let path = path.as_ref();
    let format = match format.or_else(|| Format::from_path(path)) {
        Some(f) => f,
        None => {
            return Err(Error::File {
                path: path.display().to_string(),
                message: alloc::format!(
                    "unknown extension (expected {}, or give the format)",
                    Format::extensions_text()
                ),
            });
        }
    };
    format.parse(&read_text(path, yaml::MAX_BYTES)?)
}

/// A file format's name for a shape: `(the format's name, ours (the YAML type), order)`, where
/// `order` says where each of our parameters (in field order) stands in the format's list:
/// `ours[i] = file[order[i]]`.
pub(crate) type ShapeName = (&'static str, &'static str, &'static [usize]);

/// The shape a format names `name` with parameters `p`: `None` if the format has no such name,
/// `Some(Err(n))` if it takes `n` parameters and got another count.
pub(crate) fn shape_from(
    table: &[ShapeName],
    name: &str,
    p: &[f64],
) -> Option<core::result::Result<crate::MembershipFunction, usize>> {
    let &(_, kind, order) = table.iter().find(|s| s.0 == name)?;
    if p.len() != order.len() {
        return Some(Err(order.len()));
    }
    let ours: alloc::vec::Vec<f64> = order.iter().map(|&i| p[i]).collect();
    crate::MembershipFunction::from_params(kind, &ours).map(Ok)
}

/// A shape as a format writes it: its name there and its parameters in its order.
pub(crate) fn shape_to(
    table: &[ShapeName],
    f: &crate::MembershipFunction,
) -> Option<(&'static str, alloc::vec::Vec<f64>)> {
    let &(name, _, order) = table.iter().find(|s| s.1 == f.kind())?;
    let ours = f.params()?;
    let mut file = alloc::vec![0.0; ours.len()];
    for (v, &i) in ours.iter().zip(order) {
        file[i] = *v;
    }
    Some((name, file))
}

/// The number of parameters a format's shape takes, if it has that name.
pub(crate) fn shape_arity(table: &[ShapeName], name: &str) -> Option<usize> {
    table.iter().find(|s| s.0 == name).map(|s| s.2.len())
}

/// A parse error at a place.
pub(crate) fn located(line: usize, column: usize, message: impl Into<String>) -> Error {
    Error::Parse {
        line: Some(line),
        column: Some(column),
        message: message.into(),
    }
}

/// A file's text, at most `max` bytes (else an error naming the bound, read no further: a
/// device or a pipe stops there), decoded as [`decode`] says. Errors name the path.
pub fn read_text(path: &std::path::Path, max: usize) -> Result<String> {
    let err = |message: String| Error::File {
        path: path.display().to_string(),
        message,
    };
    let meta = std::fs::metadata(path).map_err(|e| err(alloc::format!("{e}")))?;
    if meta.len() > max as u64 {
        return Err(err(alloc::format!("larger than {max} bytes")));
    }
    // Read at most one byte more than the bound, so that a device or a pipe (whose size the
    // metadata does not tell) is refused at the bound, not read until memory runs out.
    use std::io::Read as _;
    let file = std::fs::File::open(path).map_err(|e| err(alloc::format!("{e}")))?;
    let mut bytes = Vec::new();
    file.take(max as u64 + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| err(alloc::format!("{e}")))?;
    if bytes.len() > max {
        return Err(err(alloc::format!("larger than {max} bytes")));
    }
    Ok(decode(&bytes))
}

/// Text as people save it: UTF-8, or else Latin-1 (ISO 8859-1, where every byte is the
/// character of that number: MATLAB and older editors save `.fis` files so); a UTF-8 byte-order
/// mark is dropped.
///
/// ```
/// assert_eq!(fuzzy_core::io::decode(b"\xEF\xBB\xBFa"), "a");
/// assert_eq!(fuzzy_core::io::decode(b"m\xe9dio"), "médio");
/// ```
pub fn decode(bytes: &[u8]) -> String {
    match core::str::from_utf8(bytes) {
        Ok(text) => String::from(without_bom(text)),
        Err(_) => bytes.iter().map(|&b| char::from(b)).collect(),
    }
}

/// A document's text as its parser reads it: without a byte-order mark, at most `max` bytes
/// (else an error that says so).
pub(crate) fn document(text: &str, max: usize) -> Result<&str> {
    let text = without_bom(text);
    if text.len() > max {
        return Err(Error::Parse {
            line: None,
            column: None,
            message: alloc::format!("document is larger than {max} bytes"),
        });
    }
    Ok(text)
}

/// `text` without a leading UTF-8 byte-order mark.
pub(crate) fn without_bom(text: &str) -> &str {
    text.strip_prefix('\u{feff}').unwrap_or(text)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every format is found by its name and extensions.
    #[test]
    fn every_format_is_listed_and_named() {
        for f in Format::ALL {
            for n in f.names() {
                assert_eq!(Format::from_name(n), Some(f));
                let file = alloc::format!("rule-base.{}", n.to_ascii_uppercase());
                assert_eq!(Format::from_path(std::path::Path::new(&file)), Some(f));
            }
        }
        assert_eq!(Format::extensions_text(), ".yaml, .yml, .fll, .fis or .fcl");
    }
}
