//! The crate's error type.

/// What can go wrong building or running a controller or an analysis.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// A gain, limit or time constant has a value it cannot have.
    #[error("{name}: {message}")]
    Parameter {
        /// Which parameter.
        name: &'static str,
        /// What is wrong.
        message: String,
    },
    /// A setpoint or measurement was NaN or infinite.
    #[error("{what} is {value}: it must be finite")]
    NonFinite {
        /// `setpoint` or `measurement`.
        what: &'static str,
        /// The value.
        value: f64,
    },
    /// The fuzzy engine failed or does not have the shape a controller needs.
    #[error("fuzzy engine: {0}")]
    Engine(#[from] fuzzy_core::Error),
    /// Matrices whose sizes do not fit together.
    #[error("dimensions: {0}")]
    Dimension(String),
    /// The closed loop is not defined (e.g. `1 + K2 C B = 0` in the paper's eq. 30).
    #[error("closed loop not defined: {0}")]
    Undefined(String),
    /// A linear system could not be solved (singular Lyapunov operator, ...).
    #[error("numerical: {0}")]
    Numerical(String),
    /// A file could not be read or parsed.
    #[error("{0}")]
    Parse(String),
}

/// The crate's result type.
pub type Result<T, E = Error> = core::result::Result<T, E>;

pub(crate) fn param(name: &'static str, message: impl Into<String>) -> Error {
    Error::Parameter {
        name,
        message: message.into(),
    }
}
