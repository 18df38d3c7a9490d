//! The command's errors and the exit codes they map to: 1 for bad input (a file, a point, what
//! the engine refuses), 2 for bad usage (an argument's value), and a closed standard output
//! (`fuzzy eval ... | head`), which ends the command quietly.

use std::fmt;
use std::process::ExitCode;

/// Why a command stopped.
#[derive(Debug)]
pub enum CliError {
    /// Bad input: a file that does not read, a point the engine refuses (exit code 1).
    Input(String),
    /// Bad usage: an argument's value the command cannot take (exit code 2).
    Usage(String),
    /// The reader of standard output stopped reading: not an error (exit code 0).
    ClosedPipe,
}

impl CliError {
    /// A bad-input error saying `message`.
    pub fn input(message: impl Into<String>) -> CliError {
        CliError::Input(message.into())
    }

    /// A bad-usage error saying `message`.
    pub fn usage(message: impl Into<String>) -> CliError {
        CliError::Usage(message.into())
    }

    /// The error of writing the results: a closed pipe ends quietly.
    pub fn writing(e: std::io::Error) -> CliError {
        if e.kind() == std::io::ErrorKind::BrokenPipe {
            CliError::ClosedPipe
        } else {
            CliError::Input(format!("writing output: {e}"))
        }
    }

    /// The exit code, after printing the message (one line) on standard error.
    pub fn report(self) -> ExitCode {
        match &self {
            CliError::ClosedPipe => ExitCode::SUCCESS,
            CliError::Input(_) => {
                eprintln!("fuzzy: {self}");
                ExitCode::from(1)
            }
            CliError::Usage(_) => {
                eprintln!("fuzzy: {self}");
                ExitCode::from(2)
            }
        }
    }
}

impl fmt::Display for CliError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CliError::Input(m) | CliError::Usage(m) => f.write_str(&m.replace('\n', " ")),
            CliError::ClosedPipe => f.write_str("standard output closed"),
        }
    }
}

/// A command's result.
pub type Result<T = ()> = std::result::Result<T, CliError>;
