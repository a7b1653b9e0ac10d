//! `aeropad.Params`: one parameter set, given by the key table's names in display units
//! (`Params(km=2.5e5, xn=-25)`), resolved exactly as the CLI resolves `--km 2.5e5 --xn
//! -25` (the same [`ParamFlags`], so the same errors), plus presets and the page's URL
//! query. `aeropad.keys()` is the table itself, read from [`KEYS`].

use crate::errors::{cli_error, param_error, param_errors};
use aeropad_cli::args::ParamFlags;
use aeropad_model::params::{self, Group, Key, ParamError, Params, KEYS};
use aeropad_model::query::{decoded_pairs, encode_query, parse_query};
use pyo3::exceptions::PyAttributeError;
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyString, PyTuple};

/// Query entries of the page's links that describe its view (the lab's load, pins, the
/// map, the film, the Tolerances panel), not the pad: [`PyParams::from_url`] accepts and ignores them. The
/// page's list is `EXTRA_KEYS` in crates/web/src/core/state/mod.rs (a test compares the two).
pub const PAGE_VIEW_KEYS: &[&str] = &[
    "load", "step", "pin", "embed", "map", "dlo", "dhi", "dtol", "film", "tol", "tspec",
];

/// A parameter set of the valve-fed pad (immutable). Keys and display units are those
/// of `aeropad.keys()` (the CLI's `--KEY` flags and the page's URL keys): e.g.
/// `Params(km=2.5e5, xn=-25)` is `aeropad point --km 2.5e5 --xn -25`. Unnamed keys keep
/// their defaults. Values are numbers (or the CLI's text, e.g. `"2.5e5"`).
///
/// Read a value as an attribute (`p.km`, display units), all of them with `to_dict()`.
/// Raises `aeropad.ParamError` (its `.key` names the key) with the CLI's message.
#[pyclass(name = "Params", module = "aeropad", frozen, eq, from_py_object)]
#[derive(Debug, Clone, PartialEq)]
pub struct PyParams {
    /// The SI parameters.
    pub inner: Params,
}

/// `--KEY` flags from Python keyword arguments, in the table's order (as clap gives
/// them), values as the CLI's text: numbers in exponent form (exact: the shortest
/// digits that read back to the same float), text as given.
fn flags(preset: Option<String>, keys: Option<&Bound<'_, PyDict>>) -> PyResult<ParamFlags> {
    let mut given: Vec<(&'static Key, String)> = Vec::new();
    if let Some(keys) = keys {
        for (name, value) in keys.iter() {
            let name: String = name.extract()?;
            let Some(k) = params::key(&name) else {
                return Err(param_error(ParamError::UnknownKey {
                    key: name.chars().take(40).collect(),
                    known: params::known_keys(),
                }));
            };
            given.push((k, value_text(k, &value)?));
        }
    }
    let position = |k: &Key| KEYS.iter().position(|t| t.key == k.key);
    given.sort_by_key(|(k, _)| position(k));
    Ok(ParamFlags {
        preset,
        values: given,
    })
}

/// A Python value as the text a `--KEY` flag would carry.
fn value_text(k: &'static Key, value: &Bound<'_, PyAny>) -> PyResult<String> {
    if value.is_instance_of::<PyString>() {
        return value.extract::<String>();
    }
    let number = if value.is_instance_of::<PyBool>() {
        None
    } else {
        value.extract::<f64>().ok()
    };
    match number {
        Some(v) => Ok(format!("{v:e}")),
        None => Err(param_error(ParamError::NotANumber {
            key: k.key,
            text: value
                .repr()?
                .extract::<String>()?
                .chars()
                .take(40)
                .collect(),
        })),
    }
}

/// Resolve flags against `base` as the CLI does (the preset's set, else the defaults).
fn resolve(flags: &ParamFlags, base: Option<Params>) -> PyResult<PyParams> {
    let inner = match base {
        Some(base) => flags.apply(base).map_err(param_error)?,
        None => flags.resolve().map_err(cli_error)?,
    };
    Ok(PyParams { inner })
}

/// The table's keys a query gives, with their decoded text, in the table's order.
fn given_keys(query: &str) -> Vec<(&'static Key, String)> {
    let pairs = decoded_pairs(query);
    KEYS.iter()
        .filter_map(|k| {
            let (_, v) = pairs.iter().find(|(name, _)| name == k.key)?;
            Some((k, v.clone()))
        })
        .collect()
}

/// The part of a link after `?` and before `#` (the whole text if it has no `?`).
fn query_of(url: &str) -> &str {
    let q = url.split_once('?').map_or(url, |(_, q)| q);
    q.split_once('#').map_or(q, |(q, _)| q)
}

#[pymethods]
impl PyParams {
    #[new]
    #[pyo3(signature = (**keys))]
    fn new(keys: Option<&Bound<'_, PyDict>>) -> PyResult<Self> {
        resolve(&flags(None, keys)?, None)
    }

    /// The primary parameter set of a preset (`fig7`, `fig10`, `fig11`), with `keys`
    /// applied after it, as `--preset NAME --KEY …`.
    #[staticmethod]
    #[pyo3(signature = (name, **keys))]
    fn preset(name: String, keys: Option<&Bound<'_, PyDict>>) -> PyResult<Self> {
        resolve(&flags(Some(name), keys)?, None)
    }

    /// The parameters of a page link or its query (`"?km=250000&xn=-25"`, or the whole
    /// URL): `preset=NAME` starts from that preset and the listed keys override it; the
    /// page's view entries (load, pins, map, …) are ignored. Any bad entry raises
    /// `ParamError` naming its key (every problem in the message).
    #[staticmethod]
    fn from_url(url: &str) -> PyResult<Self> {
        let query = query_of(url);
        let mut extras = vec!["preset"];
        extras.extend_from_slice(PAGE_VIEW_KEYS);
        let q = parse_query(query, &extras);
        if !q.errors.is_empty() {
            return Err(param_errors(&q.errors, q.total_errors));
        }
        let preset = q.extras.iter().find(|(k, _)| k == "preset");
        match preset {
            None => Ok(PyParams { inner: q.params }),
            // As the page: the preset's set, with every key the link gave copied over.
            Some((_, name)) => resolve(
                &ParamFlags {
                    preset: Some(name.clone()),
                    values: given_keys(query),
                },
                None,
            ),
        }
    }

    /// The page's link query for these parameters (no leading `?`; empty for the
    /// defaults): every key whose value differs from the default, in display units.
    fn to_url(&self) -> String {
        encode_query(&self.inner, &[])
    }

    /// A copy with `keys` changed (display units), checked as `Params(**keys)`.
    #[pyo3(signature = (**keys))]
    fn replace(&self, keys: Option<&Bound<'_, PyDict>>) -> PyResult<Self> {
        resolve(&flags(None, keys)?, Some(self.inner))
    }

    /// Every key's value in display units, in the table's order.
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        for k in KEYS {
            d.set_item(k.key, display_value(py, k, &self.inner)?)?;
        }
        Ok(d)
    }

    fn __getattr__<'py>(&self, py: Python<'py>, name: &str) -> PyResult<Bound<'py, PyAny>> {
        match params::key(name) {
            Some(k) => display_value(py, k, &self.inner),
            None => Err(PyAttributeError::new_err(format!(
                "Params has no key `{name}` (known: {})",
                params::known_keys()
            ))),
        }
    }

    fn __dir__(&self) -> Vec<&'static str> {
        let mut names: Vec<&'static str> = KEYS.iter().map(|k| k.key).collect();
        names.extend(["preset", "from_url", "to_url", "replace", "to_dict"]);
        names
    }

    fn __repr__(&self) -> String {
        let shown: Vec<String> = self
            .inner
            .non_defaults()
            .into_iter()
            .map(|(k, v)| format!("{}={}", k.key, aeropad_model::query::format_number(v)))
            .collect();
        format!("Params({})", shown.join(", "))
    }

    /// Pickling (Dask ships parameters to workers): the exact SI values, table order.
    fn __reduce__<'py>(
        &self,
        py: Python<'py>,
    ) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyTuple>)> {
        let rebuild = py.import("aeropad")?.getattr("_params_from_si")?;
        let si: Vec<f64> = KEYS.iter().map(|k| (k.get)(&self.inner)).collect();
        Ok((rebuild, PyTuple::new(py, [si])?))
    }

    /// The parameters from SI values in the table's order (the inverse of pickling).
    #[staticmethod]
    fn _from_si(si: Vec<f64>) -> PyResult<Self> {
        let mut inner = Params::default();
        if si.len() != KEYS.len() {
            return Err(pyo3::exceptions::PyValueError::new_err(
                "one SI value per key",
            ));
        }
        for (k, v) in KEYS.iter().zip(si) {
            (k.set)(&mut inner, v);
        }
        inner.validate().map_err(param_error)?;
        Ok(PyParams { inner })
    }
}

/// A key's display value as a Python number (an int for whole-number keys).
fn display_value<'py>(py: Python<'py>, k: &Key, p: &Params) -> PyResult<Bound<'py, PyAny>> {
    let v = k.display(p);
    if k.integer {
        Ok((v as i64).into_pyobject(py)?.into_any())
    } else {
        Ok(v.into_pyobject(py)?.into_any())
    }
}

/// The key table: one dict per key (key, symbol, label, unit, default, min, max,
/// slider, step, integer, group), in the table's order, display units.
#[pyfunction]
pub fn keys(py: Python<'_>) -> PyResult<Vec<Bound<'_, PyDict>>> {
    KEYS.iter()
        .map(|k| {
            let d = PyDict::new(py);
            d.set_item("key", k.key)?;
            d.set_item("symbol", k.symbol)?;
            d.set_item("label", k.label)?;
            d.set_item("unit", k.unit)?;
            d.set_item("default", k.default_display())?;
            d.set_item("min", k.min)?;
            d.set_item("max", k.max)?;
            d.set_item("slider", k.slider)?;
            d.set_item("step", k.step)?;
            d.set_item("integer", k.integer)?;
            let group = if k.group == Group::Main {
                "main"
            } else {
                "advanced"
            };
            d.set_item("group", group)?;
            Ok(d)
        })
        .collect()
}
