//! `aeropad.map` and the pieces `aeropad.dask.map` spreads over a cluster: the k_m × x_n
//! design map as `aeropad map` prints it, or any subset of its cells (each cell is a
//! pure function of the parameters and its indices, so cells computed anywhere and put
//! back in order are the whole map).

use crate::columns::{csv_columns, Kind};
use crate::errors::{cli_error, input_error};
use crate::params::PyParams;
use crate::steady::cli_text;
use aeropad_cli::args::ParamFlags;
use aeropad_cli::cmd::map::{map_row, MapArgs, MAP_COLUMNS};
use aeropad_cli::error::positive;
use aeropad_model::design::MapSpec;
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// Largest map side (as the CLI's `--cells`).
const MAX_CELLS: usize = 256;

fn map_kind(name: &str) -> Kind {
    match name {
        "i" | "j" => Kind::Int,
        "class" | "reason" => Kind::Text,
        _ => Kind::Float,
    }
}

/// The map's grid after checking `cells` and `tol_um` as the CLI does.
fn spec(cells: usize, tol_um: f64) -> PyResult<MapSpec> {
    if !(1..=MAX_CELLS).contains(&cells) {
        return Err(input_error(
            "--cells",
            format!("must be 1 … {MAX_CELLS} (got {cells})"),
        ));
    }
    positive("--tol-um", tol_um, |v| format!("must be > 0 µm (got {v})")).map_err(cli_error)?;
    Ok(MapSpec {
        delta: tol_um * 1e-6,
        ..MapSpec::new(cells)
    })
}

/// The k_m × x_n design map over the slider ranges (k_m log, x_n linear), as `aeropad
/// map --cells CELLS --tol-um TOL_UM`: a dict of numpy arrays keyed by its CSV columns
/// (i, j, km_n_per_m, xn_um, class, band_n, band_lo_n, band_hi_n, band_h_um, reason),
/// one entry per cell, x_n outer and k_m inner; a cell without a flat band has band_n 0
/// and NaN band ends.
#[pyfunction]
#[pyo3(signature = (params, *, cells = 48, tol_um = 0.2))]
pub fn map<'py>(
    py: Python<'py>,
    params: &PyParams,
    cells: usize,
    tol_um: f64,
) -> PyResult<Bound<'py, PyDict>> {
    spec(cells, tol_um)?;
    let args = MapArgs {
        cells: cells as u32,
        tol_um,
        params: ParamFlags::default(),
    };
    let p = params.inner;
    let text = cli_text(py, |out| args.run(&p, out))?;
    csv_columns(py, &text, map_kind)
}

/// The CSV rows (without header) of the map cells numbered `indices` (cell k is column
/// k mod cells, row k div cells), computed without the GIL.
#[pyfunction]
#[pyo3(signature = (params, indices, *, cells = 48, tol_um = 0.2))]
pub fn _map_rows(
    py: Python<'_>,
    params: &PyParams,
    indices: Vec<usize>,
    cells: usize,
    tol_um: f64,
) -> PyResult<Vec<String>> {
    let spec = spec(cells, tol_um)?;
    if let Some(k) = indices.iter().find(|&&k| k >= cells * cells) {
        return Err(input_error(
            "indices",
            format!("cell {k} is outside the {cells} × {cells} map"),
        ));
    }
    let p = params.inner;
    py.detach(|| {
        indices
            .iter()
            .map(|&k| {
                let (i, j) = (k % cells, k / cells);
                Ok(map_row(i, j, &spec.cell(&p, i, j)?))
            })
            .collect::<Result<Vec<String>, aeropad_model::SolveError>>()
    })
    .map_err(|e| cli_error(e.into()))
}

/// The map's columns from its CSV rows (in cell order), as [`map`] returns them.
#[pyfunction]
pub fn _map_table<'py>(py: Python<'py>, rows: Vec<String>) -> PyResult<Bound<'py, PyDict>> {
    let text = std::iter::once(MAP_COLUMNS.join(","))
        .chain(rows)
        .collect::<Vec<_>>()
        .join("\n");
    csv_columns(py, &text, map_kind)
}
