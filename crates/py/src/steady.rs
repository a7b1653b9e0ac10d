//! `aeropad.curve`, `aeropad.point`, `aeropad.design`: the CLI's `curve`, `point` and
//! `design` subcommands run in-process on a [`PyParams`], their CSV / JSON read back into
//! Python (numpy arrays / dicts), so every number is the CLI's. The GIL is released
//! while the model solves.

use crate::columns::{csv_columns, json_value, Kind};
use crate::errors::{cli_error, input_error};
use crate::params::PyParams;
use crate::tolerance::{tol_flags, widths};
use aeropad_cli::args::ParamFlags;
use aeropad_cli::cmd::curve::{CurveArgs, Method};
use aeropad_cli::cmd::design::DesignArgs;
use aeropad_cli::cmd::field::parse_film;
use aeropad_cli::cmd::point::PointArgs;
use aeropad_cli::CliError;
use pyo3::exceptions::PyUserWarning;
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// Run a CLI subcommand's writer without the GIL and return its text.
pub fn cli_text(
    py: Python<'_>,
    run: impl FnOnce(&mut Vec<u8>) -> Result<(), CliError> + Send,
) -> PyResult<String> {
    let bytes = py
        .detach(|| {
            let mut out = Vec::new();
            run(&mut out).map(|()| out)
        })
        .map_err(cli_error)?;
    Ok(String::from_utf8_lossy(&bytes).into_owned())
}

/// The curve CSV's column kinds.
fn curve_kind(name: &str) -> Kind {
    match name {
        "zone" | "mark" => Kind::Text,
        "fold" | "stable" => Kind::Bool,
        _ => Kind::Float,
    }
}

/// The load–gap characteristic of `params`, as `aeropad curve`: a dict of numpy arrays
/// keyed by the CLI's CSV columns, one entry per point ordered by P1.
///
/// Columns: p1_pa, p2_pa, p0_pa [Pa], h_um, x_um [µm], load_n [N], flow_kg_s [kg/s],
/// flow_nl_min [Nl/min], stiffness_n_per_um [N/µm] (±inf at a fold), zone (str),
/// k_passive_n_per_um, k_valve_n_per_um [N/µm], denominator, fold (bool), mark (str:
/// "B", "C" or ""), stable (bool: linear dynamic stability at the moving mass).
///
/// `n`: least number of points with h in 0.5–40 µm (None: the CLI's 400, and exactly
/// its output). `passive`: the pad fed straight from Ps, no valve. `method`: "fast"
/// (the adaptive P1 sweep) or "paper" (the paper's time stepping: seconds).
/// `film`: "lumped" (the paper's eq 9–10) or "reynolds" (the 2-D film).
/// A curve outside the paper's gap window gives the CLI's note as a UserWarning.
#[pyfunction]
#[pyo3(signature = (params, *, n = None, passive = false, method = "fast", film = "lumped"))]
pub fn curve<'py>(
    py: Python<'py>,
    params: &PyParams,
    n: Option<usize>,
    passive: bool,
    method: &str,
    film: &str,
) -> PyResult<Bound<'py, PyDict>> {
    let method = match method {
        "fast" => Method::Fast,
        "paper" => Method::Paper,
        m => {
            return Err(input_error(
                "--method",
                format!("`{m}` is not a method: use fast or paper"),
            ))
        }
    };
    let film = parse_film(film).map_err(|rule| input_error("--film", rule))?;
    let args = CurveArgs {
        passive,
        method,
        family: false,
        film,
        params: ParamFlags::default(),
    };
    let p = params.inner;
    let mut note = None;
    let text = cli_text(py, |out| {
        let curve = crate::trace::trace(&args, &p, n)?;
        note.clone_from(&curve.note);
        crate::trace::write_csv(out, &p, &curve)
    })?;
    if let Some(note) = note {
        let category = py.get_type::<PyUserWarning>();
        PyErr::warn(py, &category, &std::ffi::CString::new(note.to_string())?, 1)?;
    }
    csv_columns(py, &text, curve_kind)
}

/// The equilibrium at one external `load` [N], as `aeropad point --load LOAD`: a dict
/// with the curve's field names (the one with the largest gap that carries the load;
/// `stiffness_n_per_um` and `k_valve_n_per_um` are None at a fold).
/// A load no equilibrium carries raises InputError (the CLI's message).
#[pyfunction]
pub fn point<'py>(py: Python<'py>, params: &PyParams, load: f64) -> PyResult<Bound<'py, PyAny>> {
    let args = PointArgs {
        load,
        params: ParamFlags::default(),
    };
    let p = params.inner;
    let text = cli_text(py, |out| args.run(&p, out))?;
    json_value(py, &text)
}

/// The (k_m, x_n) within the slider ranges that minimises the spread of all equilibrium
/// gaps over loads `load_min` … `load_max` [N], as `aeropad design`: a dict with
/// km_n_per_m, xn_um, gap_spread_um, h_at_min_um, h_at_max_um, mean_stiffness_n_per_um,
/// flow_nl_min_at_min, flow_nl_min_at_max, meets_tolerance (spread ≤ `tol_um` [µm]),
/// load_min_n, load_max_n, tol_um and curves (traced by the search). The k_m and x_n of
/// `params` do not matter; its other keys set the pad and valve.
///
/// `robust=True` (as `--robust`) also maximises the yield of built parts: `tol` (key →
/// half-width, as in `aeropad.tolerance`), `spec_um`, `samples` parts per candidate,
/// `seed` and `dist`; the dict then holds the nominal and the robust design side by side.
#[pyfunction]
#[pyo3(signature = (params, load_min, load_max, *, tol_um = 0.2, robust = false, tol = None, spec_um = None, samples = 400, seed = 1, dist = "uniform"))]
#[allow(clippy::too_many_arguments)]
pub fn design<'py>(
    py: Python<'py>,
    params: &PyParams,
    load_min: f64,
    load_max: f64,
    tol_um: f64,
    robust: bool,
    tol: Option<&Bound<'py, PyDict>>,
    spec_um: Option<f64>,
    samples: usize,
    seed: u64,
    dist: &str,
) -> PyResult<Bound<'py, PyAny>> {
    let tols = tol_flags(&widths(tol)?, dist, seed, spec_um).map_err(cli_error)?;
    let args = DesignArgs {
        load_min,
        load_max,
        tol_um,
        robust,
        samples,
        tols,
        params: ParamFlags::default(),
    };
    let p = params.inner;
    let text = cli_text(py, |out| args.run(&p, out))?;
    json_value(py, &text)
}
