//! the library's errors as the package's Python exceptions (`coated_contact._errors`): bad
//! input as `InvalidInputError` (a `ValueError`) with `field`, `value`, `expected`; a solve
//! that fails its checks as `NotConvergedError` (a `RuntimeError`); files as `OSError`.

use coated_contact::Error;
use pyo3::exceptions::{PyOSError, PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::batch::Failure;

/// the exception class `name` of `coated_contact._errors`, called with `message` and the
/// keyword arguments `kw`; `fallback` when the module cannot be imported.
fn raise(
    py: Python<'_>,
    name: &str,
    message: String,
    kw: &[(&str, Option<String>)],
    index: Option<usize>,
    fallback: fn(String) -> PyErr,
) -> PyErr {
    let made = (|| -> PyResult<PyErr> {
        let cls = py.import("coated_contact._errors")?.getattr(name)?;
        let kwargs = PyDict::new(py);
        for (k, v) in kw {
            kwargs.set_item(k, v)?;
        }
        kwargs.set_item("index", index)?;
        let obj = cls.call((message.clone(),), Some(&kwargs))?;
        Ok(PyErr::from_value(obj))
    })();
    made.unwrap_or_else(|_| fallback(message))
}

/// `failure` as a Python exception; `at` says which design of a batch (flat index, and the
/// words for it).
pub fn to_py(py: Python<'_>, failure: &Failure, at: Option<(usize, String)>) -> PyErr {
    let (index, place) = match at {
        Some((i, words)) => (Some(i), format!(" ({words})")),
        None => (None, String::new()),
    };
    match failure {
        Failure::Solve(e) => {
            let message = format!("{e}{place}");
            match e {
                Error::InvalidInput {
                    field,
                    value,
                    expected,
                } => raise(
                    py,
                    "InvalidInputError",
                    message,
                    &[
                        ("field", Some(field.clone())),
                        ("value", Some(value.clone())),
                        ("expected", Some(expected.clone())),
                    ],
                    index,
                    PyValueError::new_err,
                ),
                Error::TooLarge {
                    field,
                    value,
                    detail,
                } => raise(
                    py,
                    "TooLargeError",
                    message,
                    &[
                        ("field", Some(field.clone())),
                        ("value", Some(value.clone())),
                        ("expected", Some(detail.clone())),
                    ],
                    index,
                    PyValueError::new_err,
                ),
                Error::NotConverged { what, detail } => raise(
                    py,
                    "NotConvergedError",
                    message,
                    &[
                        ("what", Some(what.clone())),
                        ("detail", Some(detail.clone())),
                    ],
                    index,
                    PyRuntimeError::new_err,
                ),
                Error::Io { .. } => PyOSError::new_err(message),
            }
        }
        Failure::Panic(p) => PyRuntimeError::new_err(format!(
            "internal error in coated_contact (a bug, please report it with the inputs): {p}{place}"
        )),
        Failure::Skipped => PyRuntimeError::new_err(format!("design not solved{place}")),
    }
}

/// the text of a failure, for the `error` column of a recorded batch.
pub fn text(failure: &Failure) -> String {
    match failure {
        Failure::Solve(e) => e.to_string(),
        Failure::Panic(p) => format!("internal error (a bug, please report it): {p}"),
        Failure::Skipped => "not solved".into(),
    }
}
