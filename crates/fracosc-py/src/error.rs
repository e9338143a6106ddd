//! Rust errors as Python exceptions: bad input → `ValueError`, a valid request that cannot
//! reach its target → `fracosc.ComputationError` (a `RuntimeError`). The message is the Rust
//! error's `Display`, unchanged.

use fracosc::{Error, coiflet, response, special};
use pyo3::PyErr;
use pyo3::exceptions::{PyRuntimeError, PyValueError};

pyo3::create_exception!(
    fracosc,
    ComputationError,
    PyRuntimeError,
    "A valid request whose value could not be computed to its accuracy target (a series or \
     quadrature that did not converge, digits that could not be verified, a value outside \
     the f64 range)."
);

/// The Python exception for a facade error.
pub fn to_py(e: Error) -> PyErr {
    if is_bad_input(&e) {
        PyValueError::new_err(e.to_string())
    } else {
        ComputationError::new_err(e.to_string())
    }
}

/// A `ValueError` for an argument checked here (its name, the value, what is allowed).
pub fn bad(name: &str, value: impl std::fmt::Display, allowed: &str) -> PyErr {
    PyValueError::new_err(format!("{name} = {value} is not allowed: {allowed}"))
}

/// Whether an error is the caller's (bad input) rather than a failed computation; the same
/// classes as the command line's exit codes 2 and 1.
pub fn is_bad_input(e: &Error) -> bool {
    match e {
        Error::Special(s) => special_bad(s),
        Error::Coiflet(c) => coiflet_bad(c),
        Error::Green(g) => g.is_bad_input(),
        Error::Response(r) => response_bad(r),
        Error::DigitsUnsupported { .. } => true,
        _ => false,
    }
}

fn special_bad(e: &special::Error) -> bool {
    use special::Error as E;
    matches!(
        e,
        E::AlphaOutOfRange(_)
            | E::GammaOutOfRange(_)
            | E::NotFinite { .. }
            | E::DigitsOutOfRange { .. }
            | E::PrecisionOutOfRange { .. }
            | E::OutOfDomain { .. }
    )
}

fn coiflet_bad(e: &coiflet::Error) -> bool {
    use coiflet::Error as E;
    !matches!(
        e,
        E::NotConverged { .. } | E::WrongRoot { .. } | E::Singular(_)
    )
}

fn response_bad(e: &response::Error) -> bool {
    use response::Error as E;
    !matches!(
        e,
        E::NotConverged { .. } | E::Root { .. } | E::Overflow { .. } | E::Coiflet(_)
    )
}
