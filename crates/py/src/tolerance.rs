//! `aeropad.Study`: a tolerance study as the CLI's `aeropad tolerance` builds it (the same
//! flags, the same checks and messages), run whole on all cores ([`PyStudy::run`]) or
//! in the crate's three stages so a cluster can share it: [`PyStudy::evaluate`] draws
//! and evaluates any index range (each sample a pure function of the seed and its
//! index), [`PyStudy::summarise`] builds the report from the chunks in any order. The
//! same seed gives the same report however the indices are split.

use crate::columns::{csv_columns, json_value, Kind};
use crate::errors::{cli_error, input_error};
use crate::params::PyParams;
use crate::transport::{decode, encode};
use aeropad_cli::cmd::tolerance::{study_error, DistArg, TolFlags};

use aeropad_cli::CliError;
use aeropad_tolerance::{
    draw, evaluate, parse_samples_csv, part_records, run, summarise, write_parts_csv, Report,
    SampleResult, Study, StudyError,
};
use numpy::{PyArray1, PyReadonlyArray1};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyString, PyTuple};

/// A tolerance study (immutable, picklable): nominal parameters, tolerances, parts, seed,
/// load range and spec, checked as `aeropad tolerance` checks its flags.
///
/// `tol`: key → half-width, a number in the key's display unit or text such as `"5%"`
/// (of the nominal) or `"±0.01"`. `dist`: "uniform" or "normal" (half-width = 3σ).
/// `sobol`: add the Saltelli design for Sobol indices (samples × (d + 2) curves).
/// `samples_csv`: parameter sets instead of drawn parts (the CLI's `--samples-file`).
#[pyclass(name = "Study", module = "aeropad._native", frozen)]
#[derive(Debug)]
pub struct PyStudy {
    study: Study,
    /// The constructor's arguments, for pickling.
    args: Args,
}

#[derive(Debug, Clone)]
struct Args {
    params: PyParams,
    tol: Vec<(String, String)>,
    samples: usize,
    seed: u64,
    load_min: f64,
    load_max: f64,
    spec_um: f64,
    dist: String,
    sobol: bool,
    samples_csv: Option<String>,
}

/// A half-width as the text after `KEY=` of the CLI's `--tol KEY=W`.
fn width_text(value: &Bound<'_, PyAny>) -> PyResult<String> {
    if value.is_instance_of::<PyString>() {
        return value.extract();
    }
    match value.extract::<f64>() {
        Ok(v) => Ok(format!("{v:e}")),
        Err(_) => Ok(value.repr()?.extract::<String>()?),
    }
}

/// `tol` (key → half-width) as (key, the CLI's text of the half-width) pairs.
pub fn widths(tol: Option<&Bound<'_, PyDict>>) -> PyResult<Vec<(String, String)>> {
    let mut out = Vec::new();
    for (k, w) in tol.into_iter().flat_map(|d| d.iter()) {
        out.push((k.extract::<String>()?, width_text(&w)?));
    }
    Ok(out)
}

/// The CLI's `--tol KEY=W … --dist D --seed S [--spec-um X]` flags.
pub fn tol_flags(
    tol: &[(String, String)],
    dist: &str,
    seed: u64,
    spec_um: Option<f64>,
) -> Result<TolFlags, CliError> {
    let dist = match dist {
        "uniform" => DistArg::Uniform,
        "normal" => DistArg::Normal,
        d => {
            let rule = format!("`{d}` is not a distribution: use uniform or normal");
            return Err(CliError::input("--dist", rule));
        }
    };
    Ok(TolFlags {
        tol: tol.iter().map(|(k, w)| format!("{k}={w}")).collect(),
        dist,
        seed,
        spec_um,
    })
}

/// The study of `args`, exactly as `aeropad tolerance` makes it from its flags.
fn build(a: &Args) -> Result<Study, CliError> {
    let flags = tol_flags(&a.tol, &a.dist, a.seed, Some(a.spec_um))?;
    let dist = flags.dist;
    let nominal = &a.params.inner;
    let load = (a.load_min, a.load_max);
    let mut s = if a.samples_csv.is_some() && a.tol.is_empty() {
        let mut s = Study::new(*nominal, Vec::new(), load, a.spec_um * 1e-6);
        s.dist = dist.into();
        s.seed = a.seed;
        s
    } else {
        flags.study(nominal, load, a.samples)?
    };
    s.sobol = a.sobol;
    if let Some(text) = &a.samples_csv {
        s.source =
            parse_samples_csv(nominal, text).map_err(|e| study_error(StudyError::File(e)))?;
    }
    s.check().map_err(study_error)?;
    Ok(s)
}

/// The report and the per-part records of `results` as the Python result dict.
fn result_dict<'py>(
    py: Python<'py>,
    study: &Study,
    report: &Report,
    results: &[SampleResult],
) -> PyResult<Bound<'py, PyAny>> {
    let json = serde_json::to_string(report).map_err(|e| input_error("--tol", e.to_string()))?;
    let out = json_value(py, &json)?;
    let mut csv = Vec::new();
    write_parts_csv(study, &part_records(study, results), &mut csv)
        .map_err(|e| cli_error(e.into()))?;
    let kind = |name: &str| match name {
        "part" => Kind::Int,
        "pass" => Kind::Bool,
        _ => Kind::Float,
    };
    let per_sample = csv_columns(py, &String::from_utf8_lossy(&csv), kind)?;
    out.set_item("per_sample", per_sample)?;
    Ok(out)
}

#[pymethods]
impl PyStudy {
    #[new]
    #[pyo3(signature = (params, tol, *, samples = 2000, seed = 1, load_min, load_max, spec_um, dist = "uniform", sobol = true, samples_csv = None))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        params: PyParams,
        tol: Option<&Bound<'_, PyDict>>,
        samples: usize,
        seed: u64,
        load_min: f64,
        load_max: f64,
        spec_um: f64,
        dist: &str,
        sobol: bool,
        samples_csv: Option<String>,
    ) -> PyResult<Self> {
        let args = Args {
            params,
            tol: widths(tol)?,
            samples,
            seed,
            load_min,
            load_max,
            spec_um,
            dist: dist.to_string(),
            sobol,
            samples_csv,
        };
        let study = build(&args).map_err(cli_error)?;
        Ok(PyStudy { study, args })
    }

    /// Evaluations in all (parts × (d + 2) with Sobol, else parts): the indices
    /// `evaluate` takes are `0 … total - 1`.
    #[getter]
    fn total(&self) -> usize {
        self.study.total_samples()
    }

    /// Draw and evaluate samples `start … stop - 1` (without the GIL, on this thread):
    /// an opaque float64 array that `summarise` reads.
    fn evaluate<'py>(
        &self,
        py: Python<'py>,
        start: usize,
        stop: usize,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let study = &self.study;
        let flat = py
            .detach(|| draw(study, start..stop).map(|s| encode(&evaluate(study, &s))))
            .map_err(|e| cli_error(study_error(e)))?;
        Ok(PyArray1::from_vec(py, flat))
    }

    /// The result (report and per-part arrays) from the arrays of `evaluate`, any order
    /// (arrays that crossed a process boundary may arrive unaligned: copied then).
    fn summarise<'py>(
        &self,
        py: Python<'py>,
        chunks: Vec<Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let require = py.import("numpy")?.getattr("require")?;
        let mut results = Vec::new();
        for c in chunks {
            let array = require.call1((c, "float64", ["C", "A"]))?;
            let array: PyReadonlyArray1<'py, f64> = array.extract()?;
            results.extend(decode(array.as_slice()?).map_err(|e| input_error("chunks", e))?);
        }
        let study = &self.study;
        let report = py
            .detach(|| summarise(study, &results))
            .map_err(|e| cli_error(study_error(e)))?;
        result_dict(py, study, &report, &results)
    }

    /// The whole study on all cores of this machine (rayon), as `aeropad tolerance`.
    fn run<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let study = &self.study;
        let done = py
            .detach(|| run(study))
            .map_err(|e| cli_error(study_error(e)))?;
        result_dict(py, study, &done.report, &done.results)
    }

    /// Pickling (Dask ships the study to workers): its constructor's arguments.
    fn __reduce__<'py>(
        slf: &Bound<'py, Self>,
    ) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyTuple>)> {
        let py = slf.py();
        let a = &slf.get().args;
        let kwargs = PyDict::new(py);
        kwargs.set_item("samples", a.samples)?;
        kwargs.set_item("seed", a.seed)?;
        kwargs.set_item("load_min", a.load_min)?;
        kwargs.set_item("load_max", a.load_max)?;
        kwargs.set_item("spec_um", a.spec_um)?;
        kwargs.set_item("dist", &a.dist)?;
        kwargs.set_item("sobol", a.sobol)?;
        kwargs.set_item("samples_csv", &a.samples_csv)?;
        let tol = PyDict::new(py);
        for (k, w) in &a.tol {
            tol.set_item(k, w)?;
        }
        let rebuild = py.import("aeropad")?.getattr("_study_from_args")?;
        let params = Bound::new(py, a.params.clone())?;
        let args = [params.into_any(), tol.into_any(), kwargs.into_any()];
        Ok((rebuild, PyTuple::new(py, args)?))
    }
}
