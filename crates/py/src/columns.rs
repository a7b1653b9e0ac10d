//! The CLI's CSV as Python columns: a dict from each header name to a numpy array
//! (float, int or bool) or, for text columns, a numpy array of str. Reading the CLI's
//! own text back is exact: every number is written as the shortest text that parses
//! to the same float (`aeropad_model::export::num`), so the arrays hold the CLI's
//! numbers to the last bit.

use numpy::PyArray1;
use pyo3::exceptions::PyRuntimeError;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::borrow::Cow;

/// How a column's text is read.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// A float; `inf`/`-inf` as such, an empty field as NaN.
    Float,
    /// A whole number.
    Int,
    /// `true` / `false`.
    Bool,
    /// Text as written (unquoted).
    Text,
}

/// Split one CSV line into fields (RFC 4180 quotes, as `export::csv_field` writes them).
/// A line without quotes (every line of the curve and map tables) is split in place.
fn fields(line: &str) -> Vec<Cow<'_, str>> {
    if !line.contains('"') {
        return line.split(',').map(Cow::Borrowed).collect();
    }
    let mut out = vec![String::new()];
    let mut quoted = false;
    let mut chars = line.chars().peekable();
    while let Some(c) = chars.next() {
        match (c, quoted) {
            ('"', true) if chars.peek() == Some(&'"') => {
                chars.next();
                push(&mut out, '"');
            }
            ('"', _) => quoted = !quoted,
            (',', false) => out.push(String::new()),
            (c, _) => push(&mut out, c),
        }
    }
    out.into_iter().map(Cow::Owned).collect()
}

fn push(fields: &mut [String], c: char) {
    if let Some(f) = fields.last_mut() {
        f.push(c);
    }
}

fn bad(column: &str, text: &str) -> PyErr {
    PyRuntimeError::new_err(format!("column `{column}`: cannot read `{text}`"))
}

/// One column of `rows` as a numpy array of its kind.
fn column<'py>(
    py: Python<'py>,
    name: &str,
    values: Vec<&str>,
    kind: Kind,
) -> PyResult<Bound<'py, PyAny>> {
    Ok(match kind {
        Kind::Float => {
            let v = values
                .iter()
                .map(|t| {
                    if t.is_empty() {
                        Ok(f64::NAN)
                    } else {
                        t.parse().map_err(|_| bad(name, t))
                    }
                })
                .collect::<PyResult<Vec<f64>>>()?;
            PyArray1::from_vec(py, v).into_any()
        }
        Kind::Int => {
            let v = values
                .iter()
                .map(|t| t.parse().map_err(|_| bad(name, t)))
                .collect::<PyResult<Vec<i64>>>()?;
            PyArray1::from_vec(py, v).into_any()
        }
        Kind::Bool => {
            let v = values
                .iter()
                .map(|t| match *t {
                    "true" => Ok(true),
                    "false" => Ok(false),
                    t => Err(bad(name, t)),
                })
                .collect::<PyResult<Vec<bool>>>()?;
            PyArray1::from_vec(py, v).into_any()
        }
        Kind::Text => {
            let numpy = py.import("numpy")?;
            numpy.call_method1("array", (values, "U"))?
        }
    })
}

/// The columns of a CSV text with a header line, each read as `kind_of(name)`.
pub fn csv_columns<'py>(
    py: Python<'py>,
    text: &str,
    kind_of: impl Fn(&str) -> Kind,
) -> PyResult<Bound<'py, PyDict>> {
    let mut lines = text.lines();
    let header = fields(lines.next().unwrap_or(""));
    let rows: Vec<Vec<Cow<str>>> = lines.map(fields).collect();
    let out = PyDict::new(py);
    for (c, name) in header.iter().enumerate() {
        let values: Vec<&str> = rows
            .iter()
            .map(|r| r.get(c).map_or("", |f| f.as_ref()))
            .collect();
        out.set_item(name, column(py, name, values, kind_of(name))?)?;
    }
    Ok(out)
}

/// Parse JSON text with Python's `json` module (exact for the shortest-text floats
/// serde_json writes; `null` is `None`).
pub fn json_value<'py>(py: Python<'py>, text: &str) -> PyResult<Bound<'py, PyAny>> {
    py.import("json")?.call_method1("loads", (text,))
}
