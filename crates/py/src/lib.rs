//! The native module `aeropad._native` of the Python package `aeropad` (PyO3): the
//! Aeropad model's parameters, curve, point, design, design map, tolerance studies and
//! fits, with the CLI's numbers and messages. The package's pure-Python parts (crates/py/python/aeropad)
//! re-export it and add the Dask front end.

#![cfg(not(target_arch = "wasm32"))]

pub mod columns;
pub mod errors;
pub mod fit;
pub mod map;
pub mod params;
pub mod steady;
pub mod tolerance;
pub mod trace;
pub mod transport;

use pyo3::prelude::*;

/// Panic inside the solver thread (the GIL released), to check that a Rust panic reaches
/// Python as an exception (`pyo3_runtime.PanicException`) and leaves the interpreter running.
#[pyfunction]
fn _panic(py: Python<'_>, message: String) {
    py.detach(move || panic!("{message}"))
}

/// Aeropad's model: the steady characteristic of a grooved air pad fed through a
/// diaphragm valve (Ghodsiyeh et al. 2019), with the CLI's numbers and messages.
#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("Error", py.get_type::<errors::Error>())?;
    m.add("ParamError", py.get_type::<errors::ParamError>())?;
    m.add("InputError", py.get_type::<errors::InputError>())?;
    m.add("SolveError", py.get_type::<errors::SolveError>())?;
    m.add("_PAGE_VIEW_KEYS", params::PAGE_VIEW_KEYS.to_vec())?;
    m.add_class::<params::PyParams>()?;
    m.add_class::<tolerance::PyStudy>()?;
    m.add_function(wrap_pyfunction!(params::keys, m)?)?;
    m.add_function(wrap_pyfunction!(steady::curve, m)?)?;
    m.add_function(wrap_pyfunction!(steady::point, m)?)?;
    m.add_function(wrap_pyfunction!(steady::design, m)?)?;
    m.add_function(wrap_pyfunction!(map::map, m)?)?;
    m.add_function(wrap_pyfunction!(map::_map_rows, m)?)?;
    m.add_function(wrap_pyfunction!(map::_map_table, m)?)?;
    m.add_function(wrap_pyfunction!(fit::_fit, m)?)?;
    m.add_function(wrap_pyfunction!(_panic, m)?)?;
    Ok(())
}
