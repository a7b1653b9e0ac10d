//! `aeropad.fit`: the model fitted to rig measurements by crates/fit (weighted multi-start
//! Levenberg–Marquardt, covariance, identifiability), its JSON report as a dict.

use crate::columns::json_value;
use crate::errors::{cli_error, input_error};
use crate::params::PyParams;
use aeropad_cli::CliError;
use aeropad_fit::{fit, parse_measurements, FitError, FitSpec};
use pyo3::exceptions::PyUserWarning;
use pyo3::prelude::*;

/// A fit error as the input (flag) it is about, the model's own errors as such.
fn fit_error(e: FitError) -> PyErr {
    let flag = match &e {
        FitError::Param(p) => return cli_error(CliError::Param(p.clone())),
        FitError::Solve(s) => return cli_error(CliError::Solve(s.clone())),
        FitError::NoMinimum { .. } | FitError::NoStartRun => {
            return cli_error(CliError::Solve(aeropad_model::SolveError::NoConvergence {
                what: "no start of the fit reached a minimum",
            }))
        }
        FitError::TooFewPoints { .. } => "--data",
        FitError::Starts { .. } => "--starts",
        _ => "--fit",
    };
    input_error(flag, e.to_string())
}

/// Fit the keys named in `keys` (comma-separated, e.g. "km,xn,xbp") of `params` to the
/// measurements `data` (CSV text: load_n, h_um required; see `aeropad.fit`).
#[pyfunction]
#[pyo3(signature = (params, data, keys, *, starts = 8, seed = 1))]
pub fn _fit<'py>(
    py: Python<'py>,
    params: &PyParams,
    data: &str,
    keys: &str,
    starts: usize,
    seed: u64,
) -> PyResult<Bound<'py, PyAny>> {
    let measurements =
        parse_measurements(data).map_err(|e| input_error("--data", e.to_string()))?;
    for w in measurements.warnings() {
        let category = py.get_type::<PyUserWarning>();
        PyErr::warn(py, &category, &std::ffi::CString::new(w)?, 1)?;
    }
    let spec = FitSpec::parse(keys)
        .map_err(fit_error)?
        .with_starts(starts)
        .with_seed(seed);
    let p = params.inner;
    let report = py
        .detach(|| fit(&p, &measurements, &spec))
        .map_err(fit_error)?;
    let json = serde_json::to_string(&report).map_err(|e| input_error("--data", e.to_string()))?;
    json_value(py, &json)
}
