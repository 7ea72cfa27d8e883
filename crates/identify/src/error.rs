//! Errors of the identification crate.
//!
//! [`Error::Input`] is the "bad input" class (a front end exits 2 on it): it names the file,
//! the 1-based data row (the header is row 1), the column, the value and what was expected.

use thiserror::Error;

/// Result alias of this crate.
pub type Result<T> = std::result::Result<T, Error>;

/// Everything that can go wrong while reading trials or identifying a ship.
#[derive(Debug, Error)]
pub enum Error {
    /// A trial file (or setting) that cannot be used, located as precisely as possible.
    #[error("{file}: row {row}, column '{column}': value '{value}': {reason}")]
    Input {
        /// File (or `<memory>`).
        file: String,
        /// 1-based line number in the file (the header is line 1); 0 = the whole file.
        row: usize,
        /// Column (or setting) name.
        column: String,
        /// The offending value as written.
        value: String,
        /// What was expected.
        reason: String,
    },
    /// A setting of the identification (free coefficient, bound, σ) that is invalid.
    #[error("setting '{name}' = {value}: {reason}")]
    Setting {
        /// Setting name.
        name: String,
        /// Its value.
        value: String,
        /// What was expected.
        reason: String,
    },
    /// The ship model failed (bad ship file, diverged simulation).
    #[error(transparent)]
    Ship(#[from] shipdyn::Error),
    /// The optimiser refused its settings.
    #[error("optimiser: {0}")]
    Optim(#[from] optim::Error),
    /// A located boundary error (scenario file: `FILE:LINE:COL: ...`), already one line.
    #[error("{0}")]
    Front(front::Error),
    /// File system error.
    #[error("{file}: {message}")]
    Io {
        /// File.
        file: String,
        /// OS message.
        message: String,
    },
}

impl Error {
    /// True for the bad-input class (exit 2 / `InputError`).
    pub fn is_input(&self) -> bool {
        match self {
            Error::Input { .. } | Error::Setting { .. } | Error::Io { .. } => true,
            Error::Ship(e) => !e.is_run_failure(),
            Error::Optim(_) => false,
            Error::Front(e) => !e.is_run_failure(),
        }
    }

    /// The boundary's one-line error (kind and message), as the CLI prints it and Python raises it.
    pub fn to_front(&self) -> front::Error {
        match self {
            Error::Front(e) => e.clone(),
            e if e.is_input() => front::Error::input(e.to_string()),
            e => front::Error::run(e.to_string()),
        }
    }

    pub(crate) fn input(
        file: &str,
        row: usize,
        column: &str,
        value: impl std::fmt::Display,
        reason: impl Into<String>,
    ) -> Error {
        Error::Input {
            file: file.to_string(),
            row,
            column: column.to_string(),
            value: value.to_string(),
            reason: reason.into(),
        }
    }

    pub(crate) fn setting(
        name: &str,
        value: impl std::fmt::Display,
        reason: impl Into<String>,
    ) -> Error {
        Error::Setting {
            name: name.to_string(),
            value: value.to_string(),
            reason: reason.into(),
        }
    }
}

impl From<front::Error> for Error {
    fn from(e: front::Error) -> Self {
        Error::Front(e)
    }
}
