//! The one error type of the crate: every variant says what went wrong and where.

use alloc::string::String;
use alloc::sync::Arc;

/// Everything that can go wrong while reading, validating or evaluating an engine.
///
/// Build-time variants carry the place as a path into the specification (`inputs[0].terms[2]`,
/// the rule text, the variable and term names); parse errors of a file carry line and column.
/// Evaluation variants carry the variable's name without allocating.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// The text is not well-formed, or does not match the schema (the file's own problems are
    /// [`Error::File`]).
    #[error("{}{message}", location_prefix(*line, *column))]
    Parse {
        /// 1-based line, when known.
        line: Option<usize>,
        /// 1-based column, when known.
        column: Option<usize>,
        /// What the parser says.
        message: String,
    },
    /// A file could not be read (missing, unreadable, too large, of an unknown extension).
    #[error("{path}: {message}")]
    File {
        /// The file's path, as given.
        path: String,
        /// What went wrong.
        message: String,
    },
    /// A membership function, range or setting has a value it cannot have.
    #[error("{path}: {message}")]
    Parameter {
        /// Where in the specification, e.g. `inputs[0] (E).terms[2] (NS)`.
        path: String,
        /// What is wrong with it.
        message: String,
    },
    /// A rule names a variable the engine does not have.
    #[error("rule {} `{rule}`: unknown variable `{name}`", index + 1)]
    UnknownVariable {
        /// 0-based rule index in the rule base (messages count from 1).
        index: usize,
        /// The rule's text.
        rule: String,
        /// The unknown name.
        name: String,
    },
    /// A rule's consequent names an input.
    #[error(
        "rule {} `{rule}`: `{name}` is an input, but what follows `then` must name an output",
        index + 1
    )]
    NotAnOutput {
        /// 0-based rule index in the rule base (messages count from 1).
        index: usize,
        /// The rule's text.
        rule: String,
        /// The input named after `then`.
        name: String,
    },
    /// A rule names a term its variable does not have.
    #[error("rule {} `{rule}`: variable `{variable}` has no term `{term}`", index + 1)]
    UnknownTerm {
        /// 0-based rule index in the rule base (messages count from 1).
        index: usize,
        /// The rule's text.
        rule: String,
        /// The variable named in the rule.
        variable: String,
        /// The unknown term.
        term: String,
    },
    /// A text rule does not follow the grammar.
    #[error("rule {} `{rule}`, at character {position}: {message}", index + 1)]
    RuleSyntax {
        /// 0-based rule index in the rule base (messages count from 1).
        index: usize,
        /// The rule's text.
        rule: String,
        /// 0-based character offset of the problem.
        position: usize,
        /// What was expected.
        message: String,
    },
    /// An input was NaN or infinite.
    #[error("input `{variable}` is {value}: inputs must be finite")]
    NonFiniteInput {
        /// The input variable's name.
        variable: Arc<str>,
        /// The value given.
        value: f64,
    },
    /// The number of inputs or outputs given does not match the engine.
    #[error("expected {expected} {what}, got {got}")]
    Arity {
        /// `inputs` or `outputs`.
        what: &'static str,
        /// How many the engine has.
        expected: usize,
        /// How many were given.
        got: usize,
    },
    /// No rule fired for an output that has no default value.
    #[error("no rule fired for output `{variable}` and it has no default value")]
    NoRuleFired {
        /// The output variable's name.
        variable: Arc<str>,
    },
    /// An operation was asked of an engine that does not have the shape it needs.
    #[error("{0}")]
    Unsupported(String),
    /// A batch evaluation failed at one of its points ([`crate::Engine::evaluate_batch`]).
    #[error("point {} of the batch: {error}", point + 1)]
    AtPoint {
        /// 0-based index of the point (messages count from 1).
        point: usize,
        /// What went wrong there.
        error: alloc::boxed::Box<Error>,
    },
}

fn location_prefix(line: Option<usize>, column: Option<usize>) -> String {
    match (line, column) {
        (Some(l), Some(c)) => alloc::format!("line {l}, column {c}: "),
        (Some(l), None) => alloc::format!("line {l}: "),
        _ => String::new(),
    }
}

/// The crate's result type.
pub type Result<T, E = Error> = core::result::Result<T, E>;

/// A text that does not follow its grammar (a rule, a formula, a defuzzifier or activation
/// name): where, as a 0-based character offset, and what was expected. The inner parsers return
/// it; the caller places it into an [`Error`] with its context (the rule's index and text, the
/// term's path). It displays as its message alone.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{message}")]
pub struct SyntaxError {
    /// 0-based character offset of the problem.
    pub position: usize,
    /// What is wrong, or what was expected.
    pub message: String,
}

impl SyntaxError {
    /// A syntax error at `position`.
    pub fn new(position: usize, message: impl Into<String>) -> SyntaxError {
        SyntaxError {
            position,
            message: message.into(),
        }
    }
}

/// A membership function's parameter that does not hold a value it can have (a negative width,
/// breakpoints out of order, a formula that does not parse): the message names the parameter.
/// The engine places it into an [`Error::Parameter`] with the term's path.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{message}")]
pub struct ParameterError {
    /// What is wrong, naming the parameter.
    pub message: String,
}

impl ParameterError {
    /// A parameter error saying `message`.
    pub fn new(message: impl Into<String>) -> ParameterError {
        ParameterError {
            message: message.into(),
        }
    }
}

/// Words for a message that lists the choices: `a, b or c`.
pub(crate) fn alternatives(words: &[String]) -> String {
    match words.split_last() {
        Some((last, rest)) if !rest.is_empty() => alloc::format!("{} or {last}", rest.join(", ")),
        _ => words.concat(),
    }
}
