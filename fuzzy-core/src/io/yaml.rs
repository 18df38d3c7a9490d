#![doc = include_str!("yaml.md")]

use crate::engine::Engine;
use crate::error::{Error, Result};
use crate::spec::EngineSpec;
use alloc::string::{String, ToString};
use alloc::vec::Vec;

/// The seed paper's rule base (Wen et al., Table 1: inputs E and EC, output U, seven Gaussian
/// terms each) as this crate ships it in `rule-bases/paper_table1.yaml`.
///
/// ```
/// let engine = fuzzy_core::Engine::from_yaml_str(fuzzy_core::io::yaml::PAPER_TABLE1)?;
/// assert_eq!(engine.rule_count(), 49);
/// # Ok::<(), fuzzy_core::Error>(())
/// ```
pub const PAPER_TABLE1: &str = include_str!("../../rule-bases/paper_table1.yaml");

/// [`PAPER_TABLE1`] made odd-symmetric, `U(-E, -EC) = -U(E, EC)`, at its two asymmetric cells
/// (column E = NS: NS where EC = PM, NM where EC = PB; the table prints Z and NS there), as
/// `rule-bases/paper_table1_symmetric.yaml`.
///
/// ```
/// let engine = fuzzy_core::Engine::from_yaml_str(fuzzy_core::io::yaml::PAPER_TABLE1_SYMMETRIC)?;
/// let (mut out, mut s) = ([0.0], engine.scratch());
/// engine.evaluate(&[1.5, -2.5], &mut out, &mut s)?;
/// let u = out[0];
/// engine.evaluate(&[-1.5, 2.5], &mut out, &mut s)?;
/// assert!((u + out[0]).abs() < 1e-12);
/// # Ok::<(), fuzzy_core::Error>(())
/// ```
pub const PAPER_TABLE1_SYMMETRIC: &str =
    include_str!("../../rule-bases/paper_table1_symmetric.yaml");

/// The largest YAML document accepted (bounds time and memory on hostile input).
pub const MAX_BYTES: usize = 16 << 20;

/// Parses a YAML rule base. Errors carry the line and column yaml_serde reports, and the path of
/// the offending field in the message.
pub fn parse(text: &str) -> Result<EngineSpec> {
    from_str(super::without_bom(text))
}

/// Parses any YAML document into `T`, with the same size bound and error form as [`parse`]: the
/// one place YAML is read, for this crate and the crates built on it (controllers, robot models).
pub fn from_str<T: serde::de::DeserializeOwned>(text: &str) -> Result<T> {
    let text = super::document(text, MAX_BYTES)?;
    check_nesting(text)?;
    yaml_serde::from_str(text).map_err(|e| {
        let loc = e.location();
        Error::Parse {
            line: loc.as_ref().map(|l| l.line()),
            column: loc.as_ref().map(|l| l.column()),
            message: explain(&e.to_string(), loc.map(|l| (l.line(), l.column()))),
        }
    })
}

/// yaml_serde's message, said once and plainly: without the place it appends (the error
/// carries it), and a number too large for a 64-bit float (`1e400`, which YAML then reads as a
/// string) named as such rather than as "invalid type: string".
fn explain(message: &str, place: Option<(usize, usize)>) -> String {
    let mut message = String::from(message);
    if let Some((line, column)) = place {
        let at = alloc::format!(" at line {line} column {column}");
        if let Some(i) = message.find(&at) {
            message.replace_range(i..i + at.len(), "");
        }
    }
    // `invalid type: string "WORD", expected WHAT`: the word is the document's own text.
    const STRING: &str = "invalid type: string \"";
    const EXPECTED: &str = "\", expected ";
    let found = message.find(STRING).and_then(|a| {
        let start = a + STRING.len();
        message[start..]
            .find(EXPECTED)
            .map(|n| (a, start, start + n))
    });
    if let Some((a, start, b)) = found {
        let word = &message[start..b];
        let expected = &message[b + EXPECTED.len()..];
        let out_of_range = expected.starts_with("f64")
            && word
                .parse::<f64>()
                .is_ok_and(|v| v.is_infinite() && !word.to_ascii_lowercase().contains("inf"));
        if out_of_range {
            let what = alloc::format!(
                "`{word}` is beyond the range of a 64-bit float (magnitude at most {:e}; write .inf for infinity)",
                f64::MAX
            );
            message.replace_range(a..b + EXPECTED.len() + 3, &what);
        } else if let Some((cut, _)) = word.char_indices().nth(ECHO) {
            // A whole file read as one string (not YAML at all) is not echoed back.
            message.replace_range(start + cut..b, "...");
        }
    }
    message
}

/// The most characters of the document a message repeats.
const ECHO: usize = 40;

/// The deepest nesting of flow collections (`[`, `{`) a document may have: yaml_serde takes
/// time quadratic in it, and no rule base needs more than a few levels.
pub const MAX_NESTING: usize = 64;

/// Refuses a document whose flow collections nest deeper than [`MAX_NESTING`] (quoted
/// strings and comments skipped), before the YAML parser sees it.
fn check_nesting(text: &str) -> Result<()> {
    let (mut depth, mut line, mut column) = (0usize, 1usize, 0usize);
    let (mut quote, mut comment, mut previous) = (None::<char>, false, '\n');
    for c in text.chars() {
        column += 1;
        if c == '\n' {
            (line, column, comment) = (line + 1, 0, false);
        }
        match (quote, comment, c) {
            (_, true, _) => {}
            (Some('"'), _, '"') if previous != '\\' => quote = None,
            (Some('\''), _, '\'') => quote = None,
            (Some(_), ..) => {}
            (None, _, '#') if previous.is_whitespace() => comment = true,
            (None, _, '"' | '\'') if !previous.is_alphanumeric() => quote = Some(c),
            (None, _, '[' | '{') => {
                depth += 1;
                if depth > MAX_NESTING {
                    return Err(Error::Parse {
                        line: Some(line),
                        column: Some(column),
                        message: alloc::format!(
                            "collections nested more than {MAX_NESTING} levels deep"
                        ),
                    });
                }
            }
            (None, _, ']' | '}') => depth = depth.saturating_sub(1),
            (None, ..) => {}
        }
        previous = c;
    }
    Ok(())
}

/// What writing `spec` as YAML says differently from the engine: nothing, since the schema
/// states every setting (for the table of formats, [`super::Format::notes`]).
pub fn notes(_spec: &EngineSpec) -> Vec<String> {
    Vec::new()
}

/// Writes a specification as YAML; [`parse`] reads it back to an equal specification.
pub fn write(spec: &EngineSpec) -> Result<String> {
    yaml_serde::to_string(spec).map_err(|e| Error::Parse {
        line: None,
        column: None,
        message: e.to_string(),
    })
}

/// Reads a YAML rule base from a file.
pub fn read_file(path: impl AsRef<std::path::Path>) -> Result<EngineSpec> {
    parse(&super::read_text(path.as_ref(), MAX_BYTES)?)
}

impl Engine {
    /// Parses a YAML rule base and builds the engine.
    pub fn from_yaml_str(text: &str) -> Result<Engine> {
        Engine::new(parse(text)?)
    }

    /// Reads a YAML rule base from a file and builds the engine.
    pub fn from_yaml_file(path: impl AsRef<std::path::Path>) -> Result<Engine> {
        Engine::new(read_file(path)?)
    }

    /// The engine's specification as YAML.
    pub fn to_yaml(&self) -> Result<alloc::string::String> {
        write(self.spec())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::MembershipFunction;
    use alloc::format;
    use alloc::vec::Vec;

    const REFERENCE: &str = include_str!("yaml.md");

    /// The symmetric variant differs from Table 1 at exactly its two asymmetric cells, and its
    /// surface is odd on a grid over the universes (the printed one is not).
    #[test]
    fn symmetric_table1_is_odd_and_two_cells_apart() {
        let printed = parse(PAPER_TABLE1).unwrap();
        let symmetric = parse(PAPER_TABLE1_SYMMETRIC).unwrap();
        let (a, b) = (
            &printed.rules.tables[0].cells,
            &symmetric.rules.tables[0].cells,
        );
        let mut differ = Vec::new();
        for (r, (ra, rb)) in a.iter().zip(b).enumerate() {
            for (c, (x, y)) in ra.iter().zip(rb).enumerate() {
                if x != y {
                    differ.push((r, c));
                }
            }
        }
        assert_eq!(differ, [(5, 2), (6, 2)]);
        let odd_error = |text: &str| {
            let e = crate::Engine::from_yaml_str(text).unwrap();
            let (mut u, mut v, mut s) = ([0.0], [0.0], e.scratch());
            let mut worst = 0.0f64;
            for i in 0..=24 {
                for j in 0..=24 {
                    let (x, y) = (-6.0 + 0.5 * i as f64, -6.0 + 0.5 * j as f64);
                    e.evaluate(&[x, y], &mut u, &mut s).unwrap();
                    e.evaluate(&[-x, -y], &mut v, &mut s).unwrap();
                    worst = worst.max((u[0] + v[0]).abs());
                }
            }
            worst
        };
        assert!(odd_error(PAPER_TABLE1_SYMMETRIC) < 1e-9);
        assert!(odd_error(PAPER_TABLE1) > 0.1);
    }

    /// A place is said once, and a number beyond f64 is called so (reliability F12).
    #[test]
    fn messages_say_what_and_where_once() {
        let text = "name: a\ninputs:\n  - name: x\n    range: [0, 1e400]\n    terms: []\n";
        let e = parse(text).unwrap_err().to_string();
        assert!(
            e.starts_with("line 4, column 16: inputs[0].range[1]: `1e400` is beyond"),
            "{e}"
        );
        assert!(!e.contains("at line"), "{e}");
        let e = parse("name: a\ninputs:\n\t- x\n").unwrap_err().to_string();
        assert_eq!(e.matches("line 3").count(), 1, "{e}");
        let e = parse("name: [0, abc\"\n").unwrap_err().to_string();
        assert!(!e.contains("beyond"), "{e}");
        let long = "word ".repeat(1000);
        let e = parse(&long).unwrap_err().to_string();
        assert!(
            e.len() < 200 && e.contains("word word") && e.contains("..."),
            "{e}"
        );
    }

    /// Every shape has its row in the reference page, with its parameters: a new shape fails
    /// here until it is documented.
    #[test]
    fn the_reference_documents_every_shape() {
        for f in MembershipFunction::examples() {
            let row = REFERENCE
                .lines()
                .find(|l| l.starts_with(&format!("| `{}` |", f.kind())))
                .unwrap_or_else(|| panic!("no row for `{}` in yaml.md", f.kind()));
            for p in f.param_names() {
                assert!(
                    row.contains(&format!("`{p}")),
                    "`{}`: `{p}` is not in its row",
                    f.kind()
                );
            }
        }
    }

    /// Every defuzzifier's name is in the reference page.
    #[test]
    fn the_reference_documents_every_defuzzifier() {
        for m in crate::Method::ALL {
            assert!(
                REFERENCE.contains(&format!("`{}`", m.name())),
                "`{}`",
                m.name()
            );
        }
    }

    /// Every key a specification can hold is in the reference page.
    #[test]
    fn the_reference_documents_every_key() {
        let mut spec = parse(PAPER_TABLE1).unwrap();
        let i = &mut spec.inputs[0];
        i.out_of_range = crate::OutOfRange::Clamp;
        i.enabled = false;
        let o = &mut spec.outputs[0];
        (o.default, o.lock_previous, o.lock_range, o.enabled) = (Some(0.0), true, true, false);
        o.inference = crate::Inference::Tsukamoto;
        spec.semantics = crate::Semantics::Octave;
        let r = &mut spec.rules;
        r.firing_threshold = 1e-6;
        r.activation = crate::Activation::Highest { rules: 2 };
        r.text.push("if E is NB then U is PB".into());
        let t = &mut r.tables[0];
        t.row_terms = Some(Vec::new());
        t.column_terms = Some(Vec::new());
        spec.description = "d".into();
        let text = write(&spec).unwrap();
        let keys: Vec<&str> = text
            .lines()
            .filter_map(|l| l.trim_start().trim_start_matches("- ").split_once(':'))
            .map(|(k, _)| k.trim())
            .filter(|k| !k.is_empty() && !k.contains(' '))
            .collect();
        assert!(keys.len() > 20, "{keys:?}");
        for k in keys {
            assert!(
                REFERENCE.contains(&format!("`{k}`")),
                "`{k}` is not in yaml.md"
            );
        }
    }
}
