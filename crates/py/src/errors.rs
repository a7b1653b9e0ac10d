//! The Python exceptions of `aeropad` and the one conversion from the CLI's error type:
//! every message is the CLI's `error: …` line without its prefix
//! ([`CliError::one_line`]), so Python and the command line say the same thing.
//!
//! Hierarchy: `aeropad.Error(ValueError)`, with `ParamError` (a parameter: its `.key`
//! attribute names it), `InputError` (an argument of the call, e.g. `load`: its `.key`
//! is the CLI flag) and `SolveError` (valid input the model could not solve).

use aeropad_cli::CliError;
use aeropad_model::{ParamError as ModelParamError, SolveError as ModelSolveError};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

pyo3::create_exception!(
    aeropad,
    Error,
    PyValueError,
    "Any error of an Aeropad call (a ValueError): bad input or a model failure."
);
pyo3::create_exception!(
    aeropad,
    ParamError,
    Error,
    "A model parameter is invalid: an unknown key, not a number, out of range, or a broken cross-rule. `.key` names it."
);
pyo3::create_exception!(
    aeropad,
    InputError,
    Error,
    "An argument of the call (a load, a range, a tolerance) is invalid. `.key` names it as the CLI's flag."
);
pyo3::create_exception!(
    aeropad,
    SolveError,
    Error,
    "The parameters are valid, but the model found no result (e.g. no equilibrium carries the load)."
);

/// An exception of type `T` with `message` and a `key` attribute (`None` if there is none).
fn with_key<T: pyo3::PyTypeInfo>(message: String, key: Option<String>) -> PyErr {
    Python::attach(|py| {
        let err = PyErr::new::<T, _>(message);
        if let Err(e) = err.value(py).setattr("key", key) {
            return e;
        }
        err
    })
}

/// The Python exception of a model parameter error (message as the CLI prints it).
pub fn param_error(e: ModelParamError) -> PyErr {
    let key = e.key().to_string();
    with_key::<ParamError>(CliError::Param(e).one_line(), Some(key))
}

/// One `ParamError` for the problems of a link (`total` of them, `errors` listed): the
/// first one's key, every listed message joined by `; `.
pub fn param_errors(errors: &[ModelParamError], total: usize) -> PyErr {
    let Some(first) = errors.first() else {
        return with_key::<ParamError>("no problem".into(), None);
    };
    if errors.len() == 1 {
        return param_error(first.clone());
    }
    let mut text: Vec<String> = errors.iter().map(|e| e.to_string()).collect();
    if total > errors.len() {
        text.push(format!("and {} more", total - errors.len()));
    }
    with_key::<ParamError>(text.join("; "), Some(first.key().to_string()))
}

/// The Python exception of a CLI error, with the CLI's one-line message.
pub fn cli_error(e: CliError) -> PyErr {
    let message = e.one_line();
    match e {
        CliError::Param(p) | CliError::Solve(ModelSolveError::Param(p)) => param_error(p),
        CliError::Input { flag, .. } => with_key::<InputError>(message, Some(flag.to_string())),
        _ => with_key::<SolveError>(message, None),
    }
}

/// [`InputError`] for the call's argument `flag` (the CLI's flag name) breaking `rule`.
pub fn input_error(flag: &'static str, rule: impl Into<String>) -> PyErr {
    cli_error(CliError::input(flag, rule))
}
