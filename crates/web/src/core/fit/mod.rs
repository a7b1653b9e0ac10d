//! Measurements from a test rig and the fit of the model to them, as plain data: the
//! loaded file (parsed here, in the core, by `aeropad_fit::parse_measurements`), the
//! parameters checked for fitting, the fit worker's bookkeeping, the running fit and
//! its result. [`update`] handles [`FitMsg`]; [`text`] words the result; the shell's
//! `fit` room reads files, runs the fit worker and writes the Measurements panel.
//!
//! The fit runs in a worker of its own (not the model worker), so curve redraws are
//! not blocked while it runs; cancelling a fit terminates that worker, and the next
//! fit starts a new one. The file's bytes never leave the page but to that worker.

pub mod text;
pub mod update;

#[cfg(test)]
mod tests;

use aeropad_charts::fit::MeasuredPoint;
use aeropad_fit::{Measurements, Quantity};
use aeropad_model::params::KEYS;
use aeropad_worker::fitjob::{FitRequest, FitSummary};
use aeropad_worker::protocol::FromWorker;

/// The parameters checked for fitting when the page opens.
pub const DEFAULT_KEYS: [&str; 3] = ["km", "xn", "xbp"];
/// Starts of the multi-start search the page asks for.
pub const STARTS: usize = aeropad_fit::DEFAULT_STARTS;
/// A fit that runs longer than this shows its progress \[ms\].
pub const SLOW_MS: f64 = 300.0;
/// The fit worker's name (`WorkerOptions.name`).
pub const FIT_WORKER_NAME: &str = "aeropad-fit";

/// One event of the Measurements panel or the fit worker.
#[derive(Debug, Clone, PartialEq)]
pub enum FitMsg {
    /// A measurement file was read (the file input or a drop on the load chart).
    File {
        /// The file's name.
        name: String,
        /// Its bytes.
        bytes: Vec<u8>,
    },
    /// A file larger than `aeropad_fit::MAX_BYTES` was chosen: it is not read.
    FileTooLarge {
        /// The file's name.
        name: String,
        /// Its size \[bytes\].
        size: u64,
    },
    /// The browser could not read the chosen file (its reason).
    FileUnreadable {
        /// The file's name.
        name: String,
        /// Why.
        why: String,
    },
    /// Key `key` (index in `KEYS`) checked (`on`) or unchecked for fitting.
    Key {
        /// Index in `KEYS`.
        key: usize,
        /// Checked.
        on: bool,
    },
    /// "Fit" (`#fit-run`).
    Run,
    /// "Cancel" (`#fit-cancel`): the fit worker is terminated.
    Cancel,
    /// "Apply" (`#fit-apply`): the fitted values become the parameters.
    Apply,
    /// Fit worker number `gen` posted `msg`.
    Worker {
        /// Its start number.
        gen: u32,
        /// The message.
        msg: Box<FromWorker>,
    },
    /// Fit worker number `gen` failed (error event, unreadable message: why).
    Lost {
        /// Its start number.
        gen: u32,
        /// What happened.
        why: String,
    },
    /// The fit `id` has run [`SLOW_MS`]: show its progress if it still runs.
    SlowDue {
        /// The fit's request id.
        id: u64,
    },
}

/// What the shell's fit room must do, in order.
#[derive(Debug, Clone, PartialEq)]
pub enum FitFx {
    /// Terminate the fit worker, if one runs, and start one as number `gen`.
    Spawn {
        /// Its start number.
        gen: u32,
    },
    /// Post this request to the fit worker.
    Post(Box<FitRequest>),
    /// Terminate the fit worker (a cancel).
    Terminate,
    /// Rewrite the Measurements panel (file, alert, progress, result, buttons).
    Panel,
    /// Draw the residual chart (`#chart-residuals`).
    Residuals,
}

/// A measurement file that parsed.
#[derive(Debug, Clone, PartialEq)]
pub struct Loaded {
    /// The file's name.
    pub name: String,
    /// Its bytes (sent to the fit worker).
    pub bytes: Vec<u8>,
    /// The parsed measurements.
    pub data: Measurements,
    /// The points the charts draw (display units).
    pub points: Vec<MeasuredPoint>,
}

/// A fit in progress.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Running {
    /// Its request id.
    pub id: u64,
    /// When it was asked for \[ms\].
    pub started_ms: f64,
    /// Starts run so far, of `total` (0 of 0 before the first progress).
    pub done: usize,
    /// Starts in all.
    pub total: usize,
    /// It has run longer than [`SLOW_MS`]: its progress is shown.
    pub slow: bool,
}

/// The fit worker as the page knows it.
pub type FitWorker = crate::core::worker::job::JobWorker;

/// The Measurements panel's state.
#[derive(Debug, Clone, PartialEq)]
pub struct FitState {
    /// The measurements in use.
    pub loaded: Option<Loaded>,
    /// Why the last file was refused (the data in use stay).
    pub alert: Option<String>,
    /// The keys checked for fitting (indices in `KEYS`, in `KEYS` order).
    pub keys: Vec<usize>,
    /// The fit worker.
    pub worker: FitWorker,
    /// The next request id.
    pub next_id: u64,
    /// The running fit.
    pub running: Option<Running>,
    /// A request waiting for the worker's `Ready`.
    pub waiting: Option<FitRequest>,
    /// The last fit's result.
    pub result: Option<FitSummary>,
    /// Why the last fit failed or stopped (one line).
    pub failure: Option<String>,
}

impl Default for FitState {
    fn default() -> Self {
        FitState {
            loaded: None,
            alert: None,
            keys: DEFAULT_KEYS
                .iter()
                .filter_map(|k| KEYS.iter().position(|q| q.key == *k))
                .collect(),
            worker: FitWorker::default(),
            next_id: 1,
            running: None,
            waiting: None,
            result: None,
            failure: None,
        }
    }
}

impl FitState {
    /// The measured points the charts draw (none without data).
    pub fn points(&self) -> &[MeasuredPoint] {
        self.loaded.as_ref().map_or(&[], |l| &l.points)
    }
}

/// The charts' points of `data`: gap and load always, flow, P1 (in MPa, from either
/// of its columns) and x where measured.
pub fn measured_points(data: &Measurements) -> Vec<MeasuredPoint> {
    let column = |q: Quantity| data.series_of(q);
    let (gap, flow, p1, x) = (
        column(Quantity::Gap),
        column(Quantity::Flow),
        column(Quantity::P1),
        column(Quantity::X),
    );
    (0..data.len())
        .map(|i| MeasuredPoint {
            h_um: gap.map_or(f64::NAN, |s| s.values[i]),
            load_n: data.load[i],
            flow_nl_min: flow.map(|s| s.values[i]),
            p1_mpa: p1.map(|s| s.values[i] / s.per_si * 1e-6),
            x_um: x.map(|s| s.values[i]),
        })
        .collect()
}
