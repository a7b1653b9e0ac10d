//! The fit's part of the protocol (version 13): the page's fit worker gets one
//! [`FitRequest`] (the measurement file's text, the keys to fit, the configuration
//! whose other parameters stay fixed) and answers with [`FitAnswer`]s of the same
//! `id`: a [`FitEvent::Progress`] after every start of the multi-start search but the
//! last, then one [`FitEvent::Done`] or [`FitEvent::Failed`]. The fit itself is
//! `aeropad_fit` ([`aeropad_fit::Fitter`], start by start); cancelling it is the page
//! terminating the fit worker.

use aeropad_fit::{parse_measurement_bytes, FitReport, FitSpec, Fitter, DEFAULT_SEED};
use aeropad_model::params::Params;
use serde::{Deserialize, Serialize};

/// Most starts one request may ask for (each is a full Levenberg–Marquardt run).
pub const MAX_FIT_STARTS: usize = 64;

/// Fit `keys` of `params` to the measurements in `data`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FitRequest {
    /// Request id, strictly increasing per page (its own sequence); echoed in every answer.
    pub id: u64,
    /// The configuration: the fitted keys start from its values, the others stay.
    pub params: Params,
    /// The measurement file's bytes (a CSV, see [`aeropad_fit::data`]); the page has
    /// already parsed them once, the worker parses them again (a few µs a row).
    pub data: Vec<u8>,
    /// The keys of [`aeropad_model::KEYS`] to fit, in order.
    pub keys: Vec<String>,
    /// Number of starts, 1 … [`MAX_FIT_STARTS`].
    pub starts: usize,
}

/// One answer to a [`FitRequest`], carried by [`crate::protocol::FromWorker::Fit`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FitAnswer {
    /// The request's id.
    pub id: u64,
    /// What happened.
    pub event: FitEvent,
}

/// How far a fit is, or how it ended.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
// `Done` is large, but it is built once per fit and moved straight into bytes.
#[allow(clippy::large_enum_variant)]
pub enum FitEvent {
    /// `done` of `total` starts have run.
    Progress {
        /// Starts run.
        done: usize,
        /// Starts in all.
        total: usize,
    },
    /// The fit's result.
    Done(FitSummary),
    /// The fit could not run or found no minimum (one line for the user).
    Failed(String),
}

/// One fitted parameter, in its key's display unit.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FitValue {
    /// The key (`km`).
    pub key: String,
    /// Best-fit value.
    pub value: f64,
    /// Standard error (`None` where JᵀJ is numerically singular).
    pub std_error: Option<f64>,
    /// 95 % interval (`None` with the standard error).
    pub ci95: Option<[f64; 2]>,
    /// Display unit.
    pub unit: String,
}

/// The model's prediction at one data row, in the data's column units.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FitRow {
    /// Data row, 1-based.
    pub row: usize,
    /// Measured load \[N\].
    pub load_n: f64,
    /// Whether the fitted curve carries this load.
    pub on_curve: bool,
    /// Predicted value per measured column ([`FitSummary::columns`]).
    pub predicted: Vec<f64>,
    /// Measured − predicted, per measured column.
    pub residual: Vec<f64>,
}

/// What the page shows of a [`FitReport`] (owned strings: it crosses the wire).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FitSummary {
    /// Fitted values in fit order.
    pub fitted: Vec<FitValue>,
    /// False when a pair is confounded or JᵀJ is numerically singular.
    pub identifiable: bool,
    /// Pairs of keys this data cannot tell apart.
    pub confounded: Vec<(String, String)>,
    /// Why, in one sentence (the CLI's explanation); `None` if identifiable.
    pub explanation: Option<String>,
    /// The measured columns (`h_um`, `flow_nl_min`, …), in the data's order.
    pub columns: Vec<String>,
    /// RMS of measured − predicted per column, in [`FitSummary::columns`]' order.
    pub residual_rms: Vec<f64>,
    /// Data rows.
    pub points: usize,
    /// Starts run.
    pub starts: usize,
    /// Starts that ended at the best minimum.
    pub starts_at_best: usize,
    /// Whether the best start converged.
    pub converged: bool,
    /// Prediction and residual per data row.
    pub rows: Vec<FitRow>,
    /// The configuration with the fitted values set (SI).
    pub params: Params,
    /// Computing time in the worker \[ms\].
    pub ms: f64,
}

impl FitSummary {
    /// The page's view of `report`, computed in `ms`.
    pub fn of(report: &FitReport, ms: f64) -> FitSummary {
        FitSummary {
            fitted: report
                .fitted
                .0
                .iter()
                .map(|v| FitValue {
                    key: v.key.to_string(),
                    value: v.value,
                    std_error: v.std_error,
                    ci95: v.ci95,
                    unit: v.unit.to_string(),
                })
                .collect(),
            identifiable: report.identifiable,
            confounded: report
                .confounded
                .iter()
                .map(|[a, b]| (a.to_string(), b.to_string()))
                .collect(),
            explanation: report.explanation.clone(),
            columns: report
                .residual_rms
                .0
                .iter()
                .map(|(c, _)| c.to_string())
                .collect(),
            residual_rms: report.residual_rms.0.iter().map(|&(_, v)| v).collect(),
            points: report.points,
            starts: report.starts,
            starts_at_best: report.starts_at_best,
            converged: report.converged,
            rows: report
                .rows
                .iter()
                .map(|r| FitRow {
                    row: r.row,
                    load_n: r.load_n,
                    on_curve: r.on_curve,
                    predicted: r.predicted.clone(),
                    residual: r.residual.clone(),
                })
                .collect(),
            params: report.params,
            ms,
        }
    }
}

/// Run the fit of `req`, calling `progress` with a [`FitEvent::Progress`] answer after
/// every start but the last; returns the final answer. `clock` in ms as in
/// [`crate::compute::handle`].
pub fn run(
    req: &FitRequest,
    clock: &dyn Fn() -> f64,
    progress: &mut dyn FnMut(FitAnswer),
) -> FitAnswer {
    let t0 = clock();
    let event = match fit(req, clock, t0, progress) {
        Ok(summary) => FitEvent::Done(summary),
        Err(message) => FitEvent::Failed(message),
    };
    FitAnswer { id: req.id, event }
}

fn fit(
    req: &FitRequest,
    clock: &dyn Fn() -> f64,
    t0: f64,
    progress: &mut dyn FnMut(FitAnswer),
) -> Result<FitSummary, String> {
    if !(1..=MAX_FIT_STARTS).contains(&req.starts) {
        return Err(format!(
            "{} starts requested; 1 … {MAX_FIT_STARTS} are allowed",
            req.starts
        ));
    }
    let data = parse_measurement_bytes(&req.data).map_err(|e| e.to_string())?;
    let spec = FitSpec::parse(&req.keys.join(","))
        .map_err(|e| e.to_string())?
        .with_starts(req.starts)
        .with_seed(DEFAULT_SEED);
    let mut fitter = Fitter::new(&req.params, &data, &spec).map_err(|e| e.to_string())?;
    let total = fitter.start_count();
    for i in 0..total {
        fitter.step_start(i);
        if i + 1 < total {
            progress(FitAnswer {
                id: req.id,
                event: FitEvent::Progress { done: i + 1, total },
            });
        }
    }
    let report = fitter.finish().map_err(|e| e.to_string())?;
    Ok(FitSummary::of(&report, clock() - t0))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn clock() -> f64 {
        0.0
    }

    fn rig(name: &str) -> Vec<u8> {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../../tests/data")
            .join(name);
        std::fs::read(path).expect("rig data")
    }

    fn request(data: Vec<u8>, keys: &[&str], starts: usize) -> FitRequest {
        FitRequest {
            id: 5,
            params: Params::default(),
            data,
            keys: keys.iter().map(|k| k.to_string()).collect(),
            starts,
        }
    }

    #[test]
    fn a_fit_reports_progress_between_starts_then_the_result_of_the_fit_crate() {
        let req = request(rig("rig_gap_flow.csv"), &["km", "xn", "xbp"], 3);
        let mut seen = Vec::new();
        let answer = run(&req, &clock, &mut |a| seen.push(a));
        let steps: Vec<_> = seen.iter().map(|a| (a.id, a.event.clone())).collect();
        assert_eq!(
            steps,
            vec![
                (5, FitEvent::Progress { done: 1, total: 3 }),
                (5, FitEvent::Progress { done: 2, total: 3 }),
            ]
        );
        let FitEvent::Done(s) = answer.event else {
            panic!("no result: {:?}", answer.event);
        };
        // The same fit through the fit crate's own entry point.
        let data = parse_measurement_bytes(&req.data).unwrap();
        let spec = FitSpec::parse("km,xn,xbp").unwrap().with_starts(3);
        let direct = aeropad_fit::fit(&Params::default(), &data, &spec).unwrap();
        assert_eq!(s, FitSummary::of(&direct, 0.0));
        assert_eq!(s.columns, ["h_um", "flow_nl_min"]);
        assert_eq!(s.rows.len(), data.len());
    }

    #[test]
    fn a_bad_file_or_key_fails_with_the_parsers_message() {
        let bad = request(b"load_n,h_um\n1,x\n".to_vec(), &["km"], 2);
        let a = run(&bad, &clock, &mut |_| {});
        assert!(
            matches!(&a.event, FitEvent::Failed(m) if m.contains("row 1") && m.contains("h_um")),
            "{:?}",
            a.event
        );
        let unknown = request(rig("rig_gap_only.csv"), &["nope"], 2);
        let a = run(&unknown, &clock, &mut |_| {
            panic!("no progress for a refused fit")
        });
        assert!(matches!(&a.event, FitEvent::Failed(m) if m.contains("nope")));
    }

    #[test]
    fn the_number_of_starts_is_bounded() {
        let req = request(rig("rig_gap_only.csv"), &["km"], MAX_FIT_STARTS + 1);
        let a = run(&req, &clock, &mut |_| {});
        assert!(matches!(a.event, FitEvent::Failed(_)));
    }
}
