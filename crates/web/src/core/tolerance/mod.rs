//! The Tolerances panel as plain data: the half-widths and the spec live in the
//! shareable state ([`crate::core::state::ToleranceLink`], URL `tol`, `tspec`); here
//! are what was typed wrong ([`InputError`], one per field, each naming it), the
//! tolerance worker's bookkeeping, the running study and its result. [`update`]
//! handles [`TolMsg`]; [`text`] words the result and describes its charts for screen
//! readers; the shell's `tolerance` room writes the panel and draws the charts.
//!
//! The study runs in a worker of its own (not the model worker), so curve redraws are
//! not blocked while it runs; cancelling a study terminates that worker, and the next
//! run starts a new one. Its nominal point is the page's parameters, its load range
//! the design panel's (`dlo`, `dhi`; 150–250 N until one is chosen).

pub mod scene;
pub mod text;
pub mod update;

#[cfg(test)]
mod tests;

use crate::core::state::tolerance::SpecError;
use aeropad_model::params::{Group, Key, KEYS};
use aeropad_tolerance::StudyError;
use aeropad_worker::protocol::FromWorker;
use aeropad_worker::toljob::{TolRequest, TolSummary};

/// Parts the page's study draws (the CLI's default).
pub const SAMPLES: usize = 2000;
/// Seed of the page's study (the CLI's default): the same page gives the same result.
pub const SEED: u64 = 1;
/// The tolerance worker's name (`WorkerOptions.name`).
pub const TOL_WORKER_NAME: &str = "aeropad-tolerance";

/// The keys that can take a tolerance (continuous ones), in key-table order, with
/// whether they are main keys (a box in plain view) or advanced (on demand).
pub fn tolerable() -> impl Iterator<Item = (usize, &'static Key)> {
    KEYS.iter().enumerate().filter(|(_, k)| !k.integer)
}

/// Whether key `k` has its tolerance box in plain view.
pub fn is_main(k: &Key) -> bool {
    k.group == Group::Main
}

/// One event of the Tolerances panel or the tolerance worker.
#[derive(Debug, Clone, PartialEq)]
pub enum TolMsg {
    /// Text in key `key`'s tolerance box (index in `KEYS`; empty: not toleranced).
    Width {
        /// Index in `KEYS`.
        key: usize,
        /// The box's text (`5%`, `1`, `±0.01`).
        text: String,
    },
    /// Text in the spec box \[µm\].
    Spec(String),
    /// "Run" (`#tol-run`).
    Run,
    /// "Design for yield" (`#tol-design`): the study and the robust design.
    Design,
    /// "Cancel" (`#tol-cancel`): the tolerance worker is terminated.
    Cancel,
    /// "CSV" (`#tol-csv`): the result's gap band.
    ExportCsv,
    /// An SVG button (`#tol-svg-hist`, `#tol-svg-sens`): that chart of the result.
    ExportSvg(TolChart),
    /// Tolerance worker number `gen` posted `msg`.
    Worker {
        /// Its start number.
        gen: u32,
        /// The message.
        msg: Box<FromWorker>,
    },
    /// Tolerance worker number `gen` failed (error event, unreadable message: why).
    Lost {
        /// Its start number.
        gen: u32,
        /// What happened.
        why: String,
    },
}

/// One of the result's charts (its SVG download).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TolChart {
    /// The spread histogram (`#chart-tol-hist`).
    Histogram,
    /// The sensitivity bars (`#chart-tol-sens`).
    Sensitivity,
}

impl TolChart {
    /// Its download's file name.
    pub fn file_name(self) -> &'static str {
        match self {
            TolChart::Histogram => "aeropad-tolerance-histogram.svg",
            TolChart::Sensitivity => "aeropad-tolerance-sensitivity.svg",
        }
    }
}

/// What the shell's tolerance room must do, in order.
#[derive(Debug, Clone, PartialEq)]
pub enum TolFx {
    /// Terminate the tolerance worker, if one runs, and start one as number `gen`.
    Spawn {
        /// Its start number.
        gen: u32,
    },
    /// Post this request to the tolerance worker.
    Post(Box<TolRequest>),
    /// Terminate the tolerance worker (a cancel).
    Terminate,
    /// Rewrite the panel (boxes, alert, progress, result, buttons).
    Panel,
    /// Draw the histogram and the sensitivity bars of the result.
    Charts,
    /// Download the result's gap band as CSV.
    Csv,
    /// Download this chart of the result as SVG.
    Svg(TolChart),
}

/// Why a box's text is refused: the field at fault and why.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum InputError {
    /// A tolerance box: not a number, negative or zero, too large for the key's range.
    #[error("{0}")]
    Tolerance(StudyError),
    /// The spec box.
    #[error("{0}")]
    Spec(SpecError),
    /// The study as a whole cannot run (e.g. an empty load range, nothing toleranced).
    #[error("{0}")]
    Study(StudyError),
}

impl InputError {
    /// The field at fault: a tolerance box's key (`km`), `spec`, or the study's field.
    pub fn field(&self) -> &str {
        match self {
            InputError::Tolerance(e) | InputError::Study(e) => study_field(e),
            InputError::Spec(_) => "spec",
        }
    }
}

/// The field of a study error: the key of a tolerance at fault, else the study's field.
fn study_field(e: &StudyError) -> &str {
    match e {
        StudyError::NotANumber { key, .. }
        | StudyError::NotPositive { key, .. }
        | StudyError::TooLarge { key, .. }
        | StudyError::WholeNumberKey { key }
        | StudyError::Repeated { key } => key,
        StudyError::Syntax { .. }
        | StudyError::UnknownKey { .. }
        | StudyError::NoTolerance
        | StudyError::Samples { .. }
        | StudyError::Spec { .. }
        | StudyError::Loads(_)
        | StudyError::Param(_)
        | StudyError::Solve(_)
        | StudyError::Range { .. }
        | StudyError::File(_) => e.field(),
    }
}

/// Where a study is.
#[derive(Debug, Clone, PartialEq)]
pub enum TolRun {
    /// Nothing run yet.
    Idle,
    /// Running: `done` of `total` samples evaluated.
    Running {
        /// Its request id.
        id: u64,
        /// Samples evaluated.
        done: usize,
        /// Samples in all (0 before the first progress).
        total: usize,
        /// With the design for yield.
        robust: bool,
    },
    /// The last study finished ([`TolState::result`]).
    Done,
    /// The last study failed (one line).
    Failed(String),
    /// The last study was cancelled.
    Cancelled,
}

impl TolRun {
    /// Its name in the `data-tol-state` hook.
    pub fn name(&self) -> &'static str {
        match self {
            TolRun::Idle => "idle",
            TolRun::Running { .. } => "running",
            TolRun::Done => "done",
            TolRun::Failed(_) => "failed",
            TolRun::Cancelled => "cancelled",
        }
    }
}

/// The tolerance worker as the page knows it.
pub type TolWorker = crate::core::worker::job::JobWorker;

/// The Tolerances panel's state (the half-widths and spec are in the page state).
#[derive(Debug, Clone, PartialEq)]
pub struct TolState {
    /// What was typed wrong, one per field (the values in force stay).
    pub errors: Vec<InputError>,
    /// The tolerance worker.
    pub worker: TolWorker,
    /// The next request id.
    pub next_id: u64,
    /// Where the study is.
    pub run: TolRun,
    /// A request waiting for the worker's `Ready`.
    pub waiting: Option<TolRequest>,
    /// The last finished study's result (kept through a cancel or a refused input).
    pub result: Option<TolSummary>,
}

impl Default for TolState {
    fn default() -> Self {
        TolState {
            errors: Vec::new(),
            worker: TolWorker::default(),
            next_id: 1,
            run: TolRun::Idle,
            waiting: None,
            result: None,
        }
    }
}

impl TolState {
    /// The error of field `field`, if any.
    pub fn error_of(&self, field: &str) -> Option<&InputError> {
        self.errors.iter().find(|e| e.field() == field)
    }

    /// Replace the error of `field` (`None`: clear it).
    pub fn set_error(&mut self, field: &str, e: Option<InputError>) {
        self.errors.retain(|o| o.field() != field);
        self.errors.extend(e);
    }

    /// The result's gap band for the load chart.
    pub fn gap_band(&self) -> Option<aeropad_charts::tolerance::GapBand> {
        self.result
            .as_ref()
            .map(|s| aeropad_charts::tolerance::GapBand {
                load_n: s.band_load_n.clone(),
                h05_um: s.band_h_um[0].clone(),
                h95_um: s.band_h_um[2].clone(),
            })
    }
}
