//! The tolerance study's part of the protocol (version 14): the page's tolerance
//! worker gets one [`TolRequest`] (the study as a [`WireStudy`], the page's nominal
//! point) and answers with [`TolAnswer`]s of the same `id`: a [`TolEvent::Progress`]
//! after every chunk of samples but the last, then one [`TolEvent::Done`] (a
//! [`TolSummary`]) or [`TolEvent::Failed`] naming the input at fault. The study itself
//! is `aeropad_tolerance` (`draw`, `evaluate`, `summarise`); every sample is a function
//! of (seed, index), so the summary is the CLI's for the same study whatever the
//! chunking. Cancelling a study is the page terminating the tolerance worker.
//!
//! [`WireStudy`] is the study as it crosses: the tolerances name their key as text
//! (the tolerance crate's `Tolerance` holds the key table's `&'static str`), rebuilt
//! against the key table on arrival.

use aeropad_model::params::{self, Params};
use aeropad_tolerance::{
    band_loads, draw, evaluate_one, robust_design, summarise, Dist, Report, RobustDesign, Role,
    SampleResult, Study, StudyError, Tolerance, Width,
};
use serde::{Deserialize, Serialize};

/// Parts the design for yield judges each of its candidates on (its search judges
/// some sixty): at most this many of the study's, drawn from the same seed.
pub const ROBUST_PARTS: usize = 200;

/// Chunks a study's samples are evaluated in (a progress answer after each but the last).
pub const CHUNKS: usize = 20;

/// Run the tolerance study `study` (and, with `robust`, the design for yield).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TolRequest {
    /// Request id, strictly increasing per page (its own sequence); echoed in every answer.
    pub id: u64,
    /// The study.
    pub study: WireStudy,
    /// Also search the design for yield (`aeropad_tolerance::robust_design`) after the study.
    pub robust: bool,
}

/// One answer to a [`TolRequest`], carried by [`crate::protocol::FromWorker::Tolerance`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TolAnswer {
    /// The request's id.
    pub id: u64,
    /// What happened.
    pub event: TolEvent,
}

/// How far a study is, or how it ended.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
// `Done` is large, but it is built once per study and moved straight into bytes.
#[allow(clippy::large_enum_variant)]
pub enum TolEvent {
    /// `done` of `total` samples are evaluated.
    Progress {
        /// Samples evaluated.
        done: usize,
        /// Samples in all.
        total: usize,
    },
    /// The study's result.
    Done(TolSummary),
    /// The study cannot run: the input at fault (`tol`, `spec`, `load_min`, a key …)
    /// and one line for the user.
    Failed {
        /// The input at fault ([`StudyError::field`]).
        field: String,
        /// The message.
        message: String,
    },
}

/// How much one toleranced key drives the spread (owned: it crosses the wire).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TolSensitivity {
    /// The key.
    pub key: String,
    /// Its display unit.
    pub unit: String,
    /// The half-width in display units.
    pub half_width: Option<f64>,
    /// Spearman's rank correlation with the spread.
    pub spearman: Option<f64>,
    /// First-order Sobol index.
    pub sobol_first: Option<f64>,
    /// Total Sobol index.
    pub sobol_total: Option<f64>,
}

/// What the page shows of a study's [`Report`], display units (µm, N).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TolSummary {
    /// Parts.
    pub parts: usize,
    /// Model evaluations in all.
    pub evaluations: usize,
    /// The seed.
    pub seed: u64,
    /// Load range \[N\].
    pub load_n: (f64, f64),
    /// The spec \[µm\].
    pub spec_um: f64,
    /// The nominal design's spread \[µm\].
    pub nominal_spread_um: Option<f64>,
    /// Parts within spec.
    pub passed: usize,
    /// Share within spec.
    pub yield_share: f64,
    /// Its 95 % Wilson interval.
    pub yield_ci95: [f64; 2],
    /// Parts without an equilibrium somewhere in the range (failing).
    pub no_equilibrium: usize,
    /// 5 / 50 / 95 % quantiles of the spread \[µm\].
    pub spread_q_um: [Option<f64>; 3],
    /// Band loads \[N\].
    pub band_load_n: Vec<f64>,
    /// 5 / 50 / 95 % of the gap at each band load \[µm\].
    pub band_h_um: [Vec<Option<f64>>; 3],
    /// The toleranced keys, most influential first.
    pub sensitivity: Vec<TolSensitivity>,
    /// The sensitivity measures, in words.
    pub sensitivity_method: String,
    /// Every part's spread \[µm\] (parts with an equilibrium everywhere), ascending:
    /// the histogram's data.
    pub spreads_um: Vec<f64>,
    /// The nominal and the robust design, when asked for.
    pub robust: Option<RobustDesign>,
    /// Computing time in the worker \[ms\].
    pub ms: f64,
}

impl TolSummary {
    /// The page's view of `report` and of the parts' `results`.
    pub fn of(report: &Report, results: &[SampleResult], ms: f64) -> TolSummary {
        let mut spreads_um: Vec<f64> = results
            .iter()
            .filter(|r| r.role == Role::A)
            .filter_map(|r| r.spread.map(|s| s * 1e6))
            .collect();
        spreads_um.sort_by(f64::total_cmp);
        let q = &report.spread_um;
        let b = &report.gap_band;
        TolSummary {
            parts: report.parts,
            evaluations: report.evaluations,
            seed: report.seed,
            load_n: (report.load_min_n, report.load_max_n),
            spec_um: report.spec_um,
            nominal_spread_um: report.nominal_spread_um,
            passed: report.passed,
            yield_share: report.yield_share,
            yield_ci95: report.yield_ci95,
            no_equilibrium: report.no_equilibrium.count,
            spread_q_um: [q.q05_um, q.q50_um, q.q95_um],
            band_load_n: b.load_n.clone(),
            band_h_um: [b.h05_um.clone(), b.h50_um.clone(), b.h95_um.clone()],
            sensitivity: report
                .sensitivity
                .iter()
                .map(|s| TolSensitivity {
                    key: s.key.to_string(),
                    unit: s.unit.to_string(),
                    half_width: s.half_width,
                    spearman: s.spearman,
                    sobol_first: s.sobol_first,
                    sobol_total: s.sobol_total,
                })
                .collect(),
            sensitivity_method: report.sensitivity_method.to_string(),
            spreads_um,
            robust: None,
            ms,
        }
    }
}

/// Run the study of `req`, calling `progress` with a [`TolEvent::Progress`] answer after
/// every chunk but the last; returns the final answer. `clock` in ms as in
/// [`crate::compute::handle`].
pub fn run(
    req: &TolRequest,
    clock: &dyn Fn() -> f64,
    progress: &mut dyn FnMut(TolAnswer),
) -> TolAnswer {
    let t0 = clock();
    let event = match study(req, clock, t0, progress) {
        Ok(summary) => TolEvent::Done(summary),
        Err(e) => TolEvent::Failed {
            field: e.field().to_string(),
            message: e.to_string(),
        },
    };
    TolAnswer { id: req.id, event }
}

fn study(
    req: &TolRequest,
    clock: &dyn Fn() -> f64,
    t0: f64,
    progress: &mut dyn FnMut(TolAnswer),
) -> Result<TolSummary, StudyError> {
    let s = req.study.study()?;
    s.check()?;
    let loads = band_loads(&s);
    let total = s.total_samples();
    let step = total.div_ceil(CHUNKS).max(1);
    let mut results = Vec::with_capacity(total);
    let mut start = 0;
    while start < total {
        let end = (start + step).min(total);
        let samples = draw(&s, start..end)?;
        results.extend(samples.iter().map(|x| evaluate_one(&s, x, &loads)));
        if end < total {
            progress(TolAnswer {
                id: req.id,
                event: TolEvent::Progress { done: end, total },
            });
        }
        start = end;
    }
    let report = summarise(&s, &results)?;
    let mut summary = TolSummary::of(&report, &results, 0.0);
    if req.robust {
        let mut r = s.clone();
        r.samples = r.samples.min(ROBUST_PARTS);
        summary.robust = Some(robust_design(&r)?);
    }
    summary.ms = clock() - t0;
    Ok(summary)
}

/// A drawn tolerance study as it crosses to a worker. SI units (loads N, spec m).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct WireStudy {
    /// The nominal parameters.
    pub nominal: Params,
    /// (key, half-width) per toleranced key, in the study's order.
    pub tolerances: Vec<(String, Width)>,
    /// The distribution of the toleranced keys.
    pub dist: Dist,
    /// Parts N.
    pub samples: usize,
    /// Seed of the sample streams.
    pub seed: u64,
    /// Lower end of the load range \[N\].
    pub load_min: f64,
    /// Upper end \[N\].
    pub load_max: f64,
    /// The largest allowed gap spread \[m\].
    pub spec: f64,
    /// The Saltelli design for the Sobol indices.
    pub sobol: bool,
}

impl WireStudy {
    /// The wire form of a drawn study.
    pub fn from_study(s: &Study) -> WireStudy {
        WireStudy {
            nominal: s.nominal,
            tolerances: s
                .tolerances
                .iter()
                .map(|t| (t.key.to_string(), t.width))
                .collect(),
            dist: s.dist,
            samples: s.samples,
            seed: s.seed,
            load_min: s.load_min,
            load_max: s.load_max,
            spec: s.spec,
            sobol: s.sobol,
        }
    }

    /// The study, its keys looked up in the key table (an unknown one is refused as
    /// [`StudyError::UnknownKey`]); not yet checked ([`Study::check`]).
    pub fn study(&self) -> Result<Study, StudyError> {
        let tolerances = self
            .tolerances
            .iter()
            .map(|(name, width)| {
                let key = params::key(name).ok_or_else(|| StudyError::UnknownKey {
                    key: name.chars().take(40).collect(),
                    known: params::KEYS
                        .iter()
                        .map(|k| k.key)
                        .collect::<Vec<_>>()
                        .join(", "),
                })?;
                Ok(Tolerance {
                    key: key.key,
                    width: *width,
                })
            })
            .collect::<Result<Vec<_>, StudyError>>()?;
        let mut s = Study::new(
            self.nominal,
            tolerances,
            (self.load_min, self.load_max),
            self.spec,
        );
        s.dist = self.dist;
        s.samples = self.samples;
        s.seed = self.seed;
        s.sobol = self.sobol;
        Ok(s)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn study() -> Study {
        let tols = ["km=5%", "xn=1", "dn=0.01"]
            .iter()
            .map(|t| Tolerance::parse(t).unwrap())
            .collect();
        let mut s = Study::new(Params::default(), tols, (150.0, 250.0), 0.5e-6);
        s.samples = 40;
        s.seed = 9;
        s
    }

    #[test]
    fn a_study_survives_the_wire_form() {
        let s = study();
        assert_eq!(WireStudy::from_study(&s).study().unwrap(), s);
    }

    fn request(s: &Study) -> TolRequest {
        TolRequest {
            id: 3,
            study: WireStudy::from_study(s),
            robust: false,
        }
    }

    #[test]
    fn a_study_reports_progress_per_chunk_then_the_report_of_the_tolerance_crate() {
        let s = study();
        let mut seen = Vec::new();
        let a = run(&request(&s), &|| 0.0, &mut |a| seen.push(a));
        let total = s.total_samples();
        assert_eq!(seen.len(), CHUNKS - 1);
        assert!(seen.iter().all(|a| a.id == 3));
        let TolEvent::Progress { done, total: t } = seen[0].event else {
            panic!("not progress: {:?}", seen[0].event);
        };
        assert_eq!((done, t), (total.div_ceil(CHUNKS), total));
        let TolEvent::Done(summary) = a.event else {
            panic!("no result: {:?}", a.event);
        };
        // The same study through the tolerance crate's own entry point.
        let direct = aeropad_tolerance::run(&s).unwrap();
        assert_eq!(
            summary,
            TolSummary::of(&direct.report, &direct.results, 0.0)
        );
        assert_eq!(summary.parts, 40);
        assert_eq!(summary.spreads_um.len(), 40 - summary.no_equilibrium);
        assert_eq!(summary.band_load_n.len(), aeropad_tolerance::BAND_LOADS);
    }

    #[test]
    fn the_same_seed_gives_the_same_summary_and_another_seed_another() {
        let s = study();
        let once = run(&request(&s), &|| 0.0, &mut |_| {});
        let again = run(&request(&s), &|| 0.0, &mut |_| {});
        assert_eq!(once, again);
        let mut other = s.clone();
        other.seed = 10;
        let TolEvent::Done(a) = once.event else {
            panic!("no result")
        };
        let TolEvent::Done(b) = run(&request(&other), &|| 0.0, &mut |_| {}).event else {
            panic!("no result")
        };
        assert_ne!(a.spreads_um, b.spreads_um);
    }

    #[test]
    fn a_bad_study_fails_naming_the_field_without_progress() {
        let mut s = study();
        s.spec = -1e-6;
        let a = run(&request(&s), &|| 0.0, &mut |_| {
            panic!("no progress for a refused study")
        });
        assert!(
            matches!(&a.event, TolEvent::Failed { field, .. } if field == "spec"),
            "{:?}",
            a.event
        );
    }

    #[test]
    fn an_unknown_key_on_the_wire_is_refused_by_name() {
        let mut w = WireStudy::from_study(&study());
        w.tolerances[0].0 = "nope".into();
        let e = w.study().unwrap_err();
        assert!(
            matches!(&e, StudyError::UnknownKey { key, .. } if key == "nope"),
            "{e}"
        );
    }
}
