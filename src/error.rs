//! errors: bad input names the field, the value and the valid range; a solve that fails its
//! own checks says so instead of returning numbers.

use std::fmt;

/// every failure the library reports.
#[derive(Debug, Clone, PartialEq)]
pub enum Error {
    /// an input outside its valid range.
    InvalidInput {
        /// the option, key or parameter, as the user spelled it.
        field: String,
        /// the offending value, as text.
        value: String,
        /// what is allowed.
        expected: String,
    },
    /// a solve did not reach the requested accuracy or failed its residual check.
    NotConverged {
        /// which computation.
        what: String,
        /// what was reached (estimate, residual, resolution).
        detail: String,
    },
}

impl Error {
    /// shorthand for [`Error::InvalidInput`].
    pub fn invalid(field: &str, value: impl fmt::Display, expected: &str) -> Self {
        Error::InvalidInput {
            field: field.to_string(),
            value: value.to_string(),
            expected: expected.to_string(),
        }
    }

    /// shorthand for [`Error::NotConverged`].
    pub fn not_converged(what: &str, detail: impl Into<String>) -> Self {
        Error::NotConverged {
            what: what.to_string(),
            detail: detail.into(),
        }
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::InvalidInput {
                field,
                value,
                expected,
            } => write!(f, "invalid {field} = {value}: expected {expected}"),
            Error::NotConverged { what, detail } => {
                write!(f, "{what} did not converge: {detail}")
            }
        }
    }
}

impl std::error::Error for Error {}

/// the crate's result type.
pub type Result<T> = std::result::Result<T, Error>;
