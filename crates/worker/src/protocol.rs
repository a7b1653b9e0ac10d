//! The worker protocol: exactly one message type each way, [`ToWorker`] (page → worker)
//! and [`FromWorker`] (worker → page). Plain serde types without wasm dependencies, so
//! the page, the worker and native tests share this one definition.
//!
//! Conversation: the worker posts [`FromWorker::Ready`] once its wasm has started; the
//! page sends nothing before that. Each [`ToWorker::Solve`] carries an `id` (strictly
//! increasing on the page) and is answered by exactly one [`FromWorker::Done`] or
//! [`FromWorker::Failed`] with the same `id`. All physical values are SI (see
//! [`aeropad_model::steady::CurvePoint`]); stiffness may be ±∞ at folds, which the
//! wire's exact `f64` bits carry (no JSON on this path).
//!
//! Version 4 adds the design map's pool jobs ([`ToWorker::Map`] → [`FromWorker::Map`],
//! types in [`crate::mapjob`]).
//!
//! Version 3 adds the teaching lab: a [`SolveRequest`] may carry a [`LabRequest`]
//! (operating load, load step, moving mass from the parameters) answered in
//! [`Curves::lab`] by a [`LabResult`] (operating point, its stability, the stability flags
//! along the primary curve, the step transient with its static prediction, the dynamic
//! stiffness), and a [`TuneTarget`] answered in [`Curves::tuned`] (the primary
//! configuration is tuned for infinite stiffness before anything is traced).
//!
//! Version 5 adds the film model: [`SolveRequest::film`] = `Reynolds` traces
//! the curves with the 2-D film and also answers the lumped film's curves in
//! [`Curves::lumped`] for comparison; the lab (dynamics) stays on the lumped curve.
//!
//! Version 5 also adds the pressure map: [`ToWorker::Field`] asks for the 2-D
//! film's field at one operating point (P1, h), answered by [`FromWorker::Field`]. The
//! page asks for it only when no curve request is in flight or waiting, so a field
//! never goes before the curves (a curve request posted during a field solve waits for
//! that one solve); only the answer to its newest field request is drawn.
//!
//! Version 6 adds the lessons: [`ToWorker::Lesson`] asks for one lesson
//! step's text, rendered from the model at the step's state, answered by
//! [`FromWorker::Lesson`] (or [`FromWorker::Failed`] naming the unknown lesson or step).
//!
//! Version 7 packs every traced curve's points into one byte block (a `Uint8Array` in
//! JS, see [`crate::packed`]) instead of one JS object per point; the Rust types are
//! unchanged.
//!
//! Version 12 sends every message as one `Uint8Array` of postcard bytes instead of a
//! JS object (see [`crate::js`]); the Rust types are unchanged. Postcard cannot read
//! the model's `kind`-tagged enums, so they cross in the plain enum form
//! ([`crate::packed::tags`]).
//!
//! Version 13 adds the fit to measurements: [`ToWorker::Fit`] (a
//! [`crate::fitjob::FitRequest`]) is answered by [`FromWorker::Fit`] messages of its
//! `id`: progress after each start of the multi-start search, then the result or why
//! it failed (types in [`crate::fitjob`]). The page sends it to a fit worker of its own.
//!
//! Version 14 adds the tolerance study: [`ToWorker::Tolerance`] (a
//! [`crate::toljob::TolRequest`]: the study at the page's nominal point, optionally
//! with the design for yield) is answered by [`FromWorker::Tolerance`] messages of its
//! `id`: progress after each chunk of samples, then the summary or the input at fault
//! (types in [`crate::toljob`]). The page sends it to a tolerance worker of its own.
//!
//! Failure: a panic in the worker posts [`FromWorker::Panicked`] just before the wasm
//! traps; the page then restarts the worker. [`ToWorker::Fault`] provokes a panic or a
//! hang for the end-to-end tests and is honoured only by a worker started under the name
//! [`TEST_FAULTS_WORKER_NAME`] (the page does that only for a test harness, never for a link).

use aeropad_model::dynamics::{DynamicStiffness, Stability, Transient};
use aeropad_model::film2d::{FieldSolution, Film};
use aeropad_model::params::{Params, KEYS};
use aeropad_model::query::format_number;
use aeropad_model::steady::{CurveOptions, CurvePoint, SteadyCurve};
use serde::{Deserialize, Serialize};

pub use crate::error::{ErrorKind, WorkerError};

/// Version of this protocol, announced in [`FromWorker::Ready`]; the page refuses a
/// worker that speaks another one (a stale cached worker after a deploy).
pub const PROTOCOL_VERSION: u32 = 14;

/// Most family members one request may carry (a preset family, later pinned configurations).
pub const MAX_FAMILY: usize = 12;

/// Most points one curve may be asked to have (bounds the work of one request).
pub const MAX_POINTS: usize = 20_000;

/// The worker's name (`new Worker(…, { name })`) in normal use.
pub const WORKER_NAME: &str = "aeropad-model";

/// The worker's name when test faults ([`ToWorker::Fault`]) are to be honoured.
pub const TEST_FAULTS_WORKER_NAME: &str = "aeropad-model+test-faults";

/// Longest test hang \[ms\]: a hung worker that nobody terminates recovers by itself.
pub const MAX_HANG_MS: u32 = 120_000;

/// A message from the page to the worker.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
// `Solve` is large, but each message is built once and moved straight into a JsValue.
#[allow(clippy::large_enum_variant)]
pub enum ToWorker {
    /// Trace the characteristic of a configuration, its family and the passive pad.
    Solve(SolveRequest),
    /// The 2-D film's pressure field at one operating point.
    Field(FieldRequest),
    /// Test only: misbehave on purpose, so that the page's recovery can be tested.
    /// Refused with [`FromWorker::Failed`] (`id: None`, [`ErrorKind::Protocol`]) unless
    /// the worker runs under [`TEST_FAULTS_WORKER_NAME`].
    Fault(Fault),
    /// Version 6: compute a lesson step's text and state (answered by
    /// [`FromWorker::Lesson`]).
    Lesson(crate::lesson::LessonRequest),
    /// Version 4: a design-map pool job (cells, threshold rows or a design), answered
    /// by [`FromWorker::Map`] (see [`crate::mapjob`]).
    Map(crate::mapjob::MapJob),
    /// Version 13: fit parameters to measurements, answered by [`FromWorker::Fit`]s.
    Fit(crate::fitjob::FitRequest),
    /// Version 14: a tolerance study, answered by [`FromWorker::Tolerance`]s.
    Tolerance(crate::toljob::TolRequest),
}

/// The 2-D film at one operating point, for the pressure map ([`ToWorker::Field`]).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct FieldRequest {
    /// Field request id, strictly increasing per page (its own sequence, not the
    /// curves'); echoed in the answer.
    pub id: u64,
    /// The configuration, SI.
    pub params: Params,
    /// Valve pressure P1 of the operating point \[Pa\].
    pub p1: f64,
    /// Gap h of the operating point \[m\].
    pub h: f64,
}

/// A deliberate worker failure (test only, see [`ToWorker::Fault`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Fault {
    /// Panic: the worker posts [`FromWorker::Panicked`], then its wasm traps.
    Panic,
    /// Stay busy for `ms` milliseconds (at most [`MAX_HANG_MS`]) without answering
    /// anything, then carry on; messages queue up meanwhile.
    Hang {
        /// Duration of the hang \[ms\].
        ms: u32,
    },
}

/// What to compute for one redraw.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SolveRequest {
    /// Request id, strictly increasing per page; echoed in the answer.
    pub id: u64,
    /// The primary configuration (what the controls show), SI.
    pub params: Params,
    /// Further labelled configurations drawn with it (a preset's family), in legend
    /// order. A member whose parameters equal `params` is not solved twice.
    pub family: Vec<FamilyMember>,
    /// Also trace the passive pad (orifices fed straight from Ps) of `params`.
    pub passive: bool,
    /// Resolution and gap window of every curve.
    pub options: CurveOptions,
    /// The teaching lab at an operating point of the primary configuration (`None`:
    /// curves only). Computed for the primary configuration alone.
    pub lab: Option<LabRequest>,
    /// Tune the primary configuration for infinite stiffness first: the curves (and the
    /// lab) are then those of the tuned configuration, reported in [`Curves::tuned`].
    pub tune: Option<TuneTarget>,
    /// The film model of the curves. Default [`Film::Lumped`].
    #[serde(default)]
    pub film: Film,
}

/// Longest step-response duration a request may ask for \[s\].
pub const MAX_STEP_DURATION_S: f64 = 2.0;

/// Most output samples of one step response.
pub const MAX_STEP_SAMPLES: usize = 5_000;

/// What the lab computes at the operating point. The moving mass is the parameters' `mass`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct LabRequest {
    /// Operating load \[N\], clamped to the primary curve's load span; `None`: the
    /// middle of the span.
    pub load_n: Option<f64>,
    /// Load step ΔF \[N\] (negative: the load decreases, the pad lifts).
    pub step_n: f64,
    /// Simulated time after the step \[s\], in (0, [`MAX_STEP_DURATION_S`]].
    pub duration_s: f64,
    /// Output samples of the step response, 2 … [`MAX_STEP_SAMPLES`].
    pub samples: usize,
    /// Also sweep the dynamic stiffness at the operating point.
    pub dynamic_stiffness: bool,
}

impl Default for LabRequest {
    fn default() -> Self {
        LabRequest {
            load_n: None,
            step_n: -20.0,
            duration_s: 0.06,
            samples: 601,
            dynamic_stiffness: true,
        }
    }
}

/// Which parameter the infinite-stiffness tuning sets.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum TuneTarget {
    /// The membrane stiffness k_m (`km`).
    Km,
    /// The nozzle preload x_n (`xn`).
    Xn,
}

impl TuneTarget {
    /// The key table's key of the parameter set.
    pub fn key(self) -> &'static str {
        match self {
            TuneTarget::Km => "km",
            TuneTarget::Xn => "xn",
        }
    }
}

/// One labelled configuration of a family.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FamilyMember {
    /// Legend label, e.g. `x_n = -30 µm`.
    pub label: String,
    /// Its parameters, SI.
    pub params: Params,
}

impl From<aeropad_model::presets::Member> for FamilyMember {
    /// A preset's family member as a request entry.
    fn from(m: aeropad_model::presets::Member) -> Self {
        FamilyMember {
            label: m.label,
            params: m.params,
        }
    }
}

/// A message from the worker to the page.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
// `Done` is large, but it is built once per answer and moved straight into a JsValue.
#[allow(clippy::large_enum_variant)]
pub enum FromWorker {
    /// The worker's wasm has started and it listens; sent once, first. Keep it the first
    /// variant, with its one field: postcard writes a variant as its index, so every
    /// version reads another version's `Ready` (bytes `[0, protocol]`) and can refuse it.
    Ready {
        /// [`PROTOCOL_VERSION`] of the worker.
        protocol: u32,
    },
    /// The curves of request `id`.
    Done {
        /// The request's id.
        id: u64,
        /// The traced curves.
        curves: Curves,
    },
    /// The answer to [`ToWorker::Field`] `id`: the field on the default 0.25 mm grid,
    /// or why it cannot be solved (e.g. `n` ≠ 4), and the worker's time for it.
    Field {
        /// The field request's id.
        id: u64,
        /// The field at (P1, h) (quarter pad, whole-pad totals).
        result: Result<FieldSolution, WorkerError>,
        /// Computing time in the worker \[ms\].
        ms: f64,
    },
    /// Request `id` could not be answered (`None`: the message itself could not be decoded).
    Failed {
        /// The request's id, if it could be read.
        id: Option<u64>,
        /// What went wrong, naming the parameter when one is at fault.
        error: WorkerError,
    },
    /// The worker's wasm panicked and is about to trap: it answers nothing more and
    /// must be restarted. Posted by the worker's panic hook.
    Panicked {
        /// The panic message with its source location (at most [`MAX_PANIC_MESSAGE`] characters).
        message: String,
    },
    /// The lesson step of request `id`.
    Lesson {
        /// The request's id.
        id: u64,
        /// The step's text, numbers and state.
        answer: crate::lesson::LessonAnswer,
    },
    /// Version 4: the answer to a [`ToWorker::Map`] job.
    Map(crate::mapjob::MapAnswer),
    /// Version 13: a fit's progress or its end ([`ToWorker::Fit`]).
    Fit(crate::fitjob::FitAnswer),
    /// Version 14: a tolerance study's progress or its end ([`ToWorker::Tolerance`]).
    Tolerance(crate::toljob::TolAnswer),
}

/// Longest panic message carried by [`FromWorker::Panicked`] \[characters\].
pub const MAX_PANIC_MESSAGE: usize = 500;

/// Everything traced for one request.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Curves {
    /// The characteristic of the primary configuration.
    #[serde(with = "crate::packed::curve")]
    pub primary: SteadyCurve,
    /// One curve per requested family member, in request order.
    pub family: Vec<MemberCurve>,
    /// The passive pad of the primary configuration, if requested.
    #[serde(with = "crate::packed::opt_curve")]
    pub passive: Option<SteadyCurve>,
    /// The lab at the operating point, if requested.
    pub lab: Option<LabResult>,
    /// The outcome of the requested tuning, if any.
    pub tuned: Option<Tuned>,
    /// Where the worker's time went.
    pub timings: Timings,
    /// With [`SolveRequest::film`] = `Reynolds`: the same curves with the lumped film,
    /// for comparison (the lab ran on these). `None` with the lumped film.
    #[serde(default)]
    pub lumped: Option<LumpedCurves>,
}

/// The lumped film's curves next to a 2-D film answer ([`Curves::lumped`]).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LumpedCurves {
    /// The primary configuration's lumped curve.
    #[serde(with = "crate::packed::curve")]
    pub primary: SteadyCurve,
    /// One lumped curve per family member, in request order.
    pub family: Vec<MemberCurve>,
}

/// The outcome of a [`TuneTarget`] request.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum Tuned {
    /// The parameter was set: `params` is the tuned primary configuration (the one the
    /// curves belong to) and `value` the new value \[SI: N/m or m\].
    Set {
        /// Which parameter.
        target: TuneTarget,
        /// Its new value, SI: just past `threshold`, on the side without an S-bend.
        value: f64,
        /// The value at which the S-bend vanishes (the tuning result), SI.
        threshold: f64,
        /// The whole tuned configuration.
        params: Params,
    },
    /// No setting exists (or the tuning failed): the curves are of the untuned
    /// configuration.
    Failed {
        /// Which parameter.
        target: TuneTarget,
        /// Why, for the user.
        error: WorkerError,
    },
}

/// The static prediction for the load after the step, F + ΔF.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub enum Predicted {
    /// The equilibrium carrying F + ΔF (the largest-gap one).
    Steady(CurvePoint),
    /// No equilibrium carries F + ΔF.
    NoEquilibrium,
}

/// The lab at one operating point of the primary configuration.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LabResult {
    /// The operating load used \[N\] (the requested one, clamped to `load_span`).
    pub load_n: f64,
    /// Smallest and largest load of the primary curve \[N\].
    pub load_span: (f64, f64),
    /// The load step ΔF used \[N\].
    pub step_n: f64,
    /// The moving mass the stability holds for \[kg\].
    pub mass_kg: f64,
    /// The operating point (the largest-gap equilibrium carrying `load_n`).
    pub operating: CurvePoint,
    /// Its linear stability at `mass_kg`, with the critical mass (its `kind`-tagged
    /// critical mass in the plain enum form on the wire, [`crate::packed::tags`]).
    #[serde(with = "crate::packed::tags::stability")]
    pub stability: Result<Stability, WorkerError>,
    /// Dynamic stability of every point of the primary curve at `mass_kg`; one byte a
    /// point on the wire (protocol version 11, [`crate::packed::lab::along`]).
    #[serde(with = "crate::packed::lab::along")]
    pub along: Result<Vec<bool>, WorkerError>,
    /// The response to the step (starting at rest at the operating point); its samples
    /// cross as one byte block (protocol version 10, [`crate::packed::transient`]).
    #[serde(with = "crate::packed::transient")]
    pub transient: Result<Transient, WorkerError>,
    /// The static prediction for `load_n + step_n`.
    pub prediction: Predicted,
    /// The dynamic stiffness at the operating point, if requested; its sweep crosses as
    /// one byte block (protocol version 11, [`crate::packed::lab::dynstiff`]).
    #[serde(with = "crate::packed::lab::dynstiff")]
    pub dynamic_stiffness: Option<Result<DynamicStiffness, WorkerError>>,
}

impl Curves {
    /// Number of points traced for this answer (primary, distinct family members, passive).
    pub fn point_count(&self) -> usize {
        self.primary.points.len()
            + self
                .family
                .iter()
                .filter(|m| !m.primary)
                .map(|m| m.curve.points.len())
                .sum::<usize>()
            + self.passive.as_ref().map_or(0, |c| c.points.len())
    }
}

/// The curve of one family member.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MemberCurve {
    /// The member's label.
    pub label: String,
    /// True when the member's parameters are the primary configuration (its curve is a copy of it).
    pub primary: bool,
    /// Its characteristic.
    #[serde(with = "crate::packed::curve")]
    pub curve: SteadyCurve,
}

/// Computing time inside the worker \[ms\] (wall clock, `performance.now()`).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Timings {
    /// The whole request, from decoding to the answer being built.
    pub total_ms: f64,
    /// The primary curve.
    pub primary_ms: f64,
    /// All family members together.
    pub family_ms: f64,
    /// The passive curve.
    pub passive_ms: f64,
    /// The lab (operating point, stability, transient, dynamic stiffness) and tuning.
    pub lab_ms: f64,
}

impl FromWorker {
    /// The [`FromWorker::Panicked`] report of a panic message (cut at
    /// [`MAX_PANIC_MESSAGE`] characters, with `…` when cut).
    pub fn panicked(message: &str) -> Self {
        let mut chars = message.chars();
        let mut text: String = chars.by_ref().take(MAX_PANIC_MESSAGE).collect();
        if chars.next().is_some() {
            text.pop();
            text.push('…');
        }
        FromWorker::Panicked { message: text }
    }
}

impl SolveRequest {
    /// A request for `params` alone, with the passive pad and default resolution.
    pub fn new(id: u64, params: Params) -> Self {
        SolveRequest {
            id,
            params,
            family: Vec::new(),
            passive: true,
            options: CurveOptions::default(),
            lab: None,
            tune: None,
            film: Film::Lumped,
        }
    }

    /// Reject requests that ask for too much or for an empty gap window.
    pub fn check_bounds(&self) -> Result<(), WorkerError> {
        let o = &self.options;
        if !(o.h_min > 0.0 && o.h_max > o.h_min && o.h_max.is_finite()) {
            return Err(WorkerError::protocol(format!(
                "gap window {} … {} m is empty or not positive",
                o.h_min, o.h_max
            )));
        }
        if o.min_points < 2 || o.min_points > o.max_points || o.max_points > MAX_POINTS {
            return Err(WorkerError::protocol(format!(
                "point counts min {} / max {} must satisfy 2 ≤ min ≤ max ≤ {MAX_POINTS}",
                o.min_points, o.max_points
            )));
        }
        if self.family.len() > MAX_FAMILY {
            return Err(WorkerError::protocol(format!(
                "{} family members requested, at most {MAX_FAMILY}",
                self.family.len()
            )));
        }
        if let Some(lab) = &self.lab {
            let finite = |v: f64| v.is_finite();
            if !lab.load_n.is_none_or(finite) || !finite(lab.step_n) {
                return Err(WorkerError::protocol(
                    "the lab's load and step must be finite numbers",
                ));
            }
            if !(lab.duration_s > 0.0 && lab.duration_s <= MAX_STEP_DURATION_S) {
                return Err(WorkerError::protocol(format!(
                    "step duration {} s must lie in (0, {MAX_STEP_DURATION_S}] s",
                    lab.duration_s
                )));
            }
            if !(2..=MAX_STEP_SAMPLES).contains(&lab.samples) {
                return Err(WorkerError::protocol(format!(
                    "{} step samples requested, 2 … {MAX_STEP_SAMPLES} allowed",
                    lab.samples
                )));
            }
        }
        Ok(())
    }
}

/// Whether two configurations are the same as far as the key table can tell: every key
/// equal in display units to 12 significant digits (what a link carries). Bit-exact
/// comparison would call `-30 µm` parsed from a link and `-30e-6` typed in code different.
pub fn same_configuration(a: &Params, b: &Params) -> bool {
    a == b
        || KEYS
            .iter()
            .all(|k| format_number(k.display(a)) == format_number(k.display(b)))
}
