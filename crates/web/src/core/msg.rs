//! Everything that can happen to the page, as one enum of features: each DOM
//! listener, worker event and timer turns its event into one [`Msg`] and hands it to
//! the shell's `Sender`. Plain data (no DOM handles): [`crate::core::update`]
//! is tested natively with these.

use crate::core::fmt::sig;
use aeropad_worker::protocol::{Fault, FromWorker, TuneTarget};

/// One event for [`crate::core::update::update`], by feature.
#[derive(Debug, Clone, PartialEq)]
pub enum Msg {
    /// The design map, its pool of workers or its design panel (see [`crate::core::map`]).
    Map(crate::core::map::MapMsg),
    /// The page is built: start the worker and ask for the first curves.
    Start,
    /// A parameter's control: its slider, number field or reset, a preset, "Reset all".
    Param(ParamMsg),
    /// The film-model select's value (`lumped`, `reynolds`).
    Film(String),
    /// The charts: pointer and keys on the steady charts, the step animation, sizes,
    /// theme, frames and which canvases are near the screen.
    Chart(ChartMsg),
    /// Pointer over the pressure map at backend pixel (`x`, `y`); `None`: it left.
    PressurePointer(Option<(f64, f64)>),
    /// The lab's inputs (operating load, step, duration, tuning) and the pins.
    Lab(LabMsg),
    /// "Copy link".
    CopyLink,
    /// "Export CSV".
    ExportCsv,
    /// A chart's PNG button (chart index).
    ExportPng(usize),
    /// Embed code, tables, SVG, live region ([`crate::core::classroom`]).
    Classroom(crate::core::classroom::ClassMsg),
    /// The page is about to print (`beforeprint`): every canvas is painted now.
    Print,
    /// The address bar's timer fired: write the URL if the state has stood still
    /// [`crate::core::update::url::URL_QUIET_MS`].
    UrlDue,
    /// The model worker: its messages and failures, its timers, test faults.
    Worker(WorkerMsg),
    /// A lesson control or key.
    Lesson(LessonMsg),
    /// The Measurements panel and its fit worker ([`crate::core::fit`]).
    Fit(crate::core::fit::FitMsg),
    /// The Tolerances panel and its tolerance worker ([`crate::core::tolerance`]).
    Tolerance(crate::core::tolerance::TolMsg),
}

/// What can happen to the parameters' controls.
#[derive(Debug, Clone, PartialEq)]
pub enum ParamMsg {
    /// Key `key`'s slider moved to `value` (display units).
    Range {
        /// Key index in `KEYS`.
        key: usize,
        /// The value (display units).
        value: f64,
    },
    /// Text typed into key `key`'s number field.
    Typed {
        /// Key index in `KEYS`.
        key: usize,
        /// The field's text.
        text: String,
    },
    /// Key `key`'s number field lost the focus (or Enter): show the value in force.
    TypingDone(usize),
    /// Key `key`'s reset button.
    ResetKey(usize),
    /// A preset button (its name).
    Preset(&'static str),
    /// "Reset all".
    ResetAll,
}

/// What can happen to the lab's inputs and the pins.
#[derive(Debug, Clone, PartialEq)]
pub enum LabMsg {
    /// The lab's load slider \[N\].
    LoadRange(f64),
    /// Text typed into the lab's load field.
    LoadTyped(String),
    /// The lab's step slider \[N\].
    StepRange(f64),
    /// Text typed into the lab's step field.
    StepTyped(String),
    /// The run-duration select's value \[s\].
    Duration(String),
    /// "Find infinite stiffness" for this parameter.
    FindInfinite(TuneTarget),
    /// "Pin" the current configuration.
    Pin,
    /// Remove pin number `n`.
    Unpin(usize),
}

/// What can happen to the charts and their canvases.
#[derive(Debug, Clone, PartialEq)]
pub enum ChartMsg {
    /// Pointer at backend pixel (`x`, `y`) of steady chart `chart` (hover or press).
    Pointer {
        /// Steady chart index.
        chart: usize,
        /// Backend pixel x.
        x: f64,
        /// Backend pixel y.
        y: f64,
    },
    /// A click on the load chart at backend pixel (`x`, `y`): the operating point moves.
    LoadChartClick {
        /// Backend pixel x.
        x: f64,
        /// Backend pixel y.
        y: f64,
    },
    /// A keyboard move of the picked point.
    Navigate(Nav),
    /// Enter on a chart: the picked point becomes the operating point.
    PickedToLoad,
    /// Play, pause or restart the step animation.
    Play(PlayAction),
    /// The slow-motion select's value.
    Speed(String),
    /// A chart changed size (layout, zoom, devicePixelRatio).
    Resized,
    /// The colour scheme changed (`true`: dark).
    Theme(bool),
    /// The animation frame fired at this time stamp \[ms\].
    Frame(f64),
    /// The step-force lab (`#lab`) came into view (`true`) or left it (the
    /// animation does not run off screen).
    LabOnScreen(bool),
    /// The canvases' observer reported canvases that came within half a screen
    /// (`near`) or left that band (`far`): [`crate::core::charts::near`].
    CanvasesSeen {
        /// Canvases now near the screen.
        near: crate::core::charts::canvases::Canvases,
        /// Canvases now far from it.
        far: crate::core::charts::canvases::Canvases,
    },
}

/// What comes from the model worker, and the timers that watch it.
#[derive(Debug, Clone, PartialEq)]
pub enum WorkerMsg {
    /// The watchdog timer armed to fire at `fire_at` \[ms\] fired.
    WatchdogDue {
        /// When it was armed to fire \[ms\].
        fire_at: f64,
    },
    /// The drag-pause timer fired: the lab and the pressure field may be asked for
    /// ([`crate::core::worker::schedule::Settle`]).
    Settled,
    /// A message from worker number `gen`.
    Message {
        /// The worker's number.
        gen: u32,
        /// The message.
        msg: Box<FromWorker>,
    },
    /// Something from worker `gen` that is not a protocol message (what was wrong).
    Unreadable {
        /// The worker's number.
        gen: u32,
        /// What was wrong.
        what: String,
    },
    /// Worker `gen` failed (an `error` event).
    Failed {
        /// The worker's number.
        gen: u32,
        /// How it was lost.
        loss: Loss,
    },
    /// The worker could not be started (the browser's reason).
    SpawnFailed(String),
    /// Posting request `id` failed: nothing is in flight after all.
    PostFailed {
        /// The request id.
        id: u64,
    },
    /// Test hook: post this fault to the worker.
    InjectFault(Fault),
}

/// What can happen inside a lesson.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum LessonMsg {
    /// Open this step (a link, or the page's URL at start).
    Open(aeropad_lessons::LessonLink),
    /// The URL's lesson part is unusable (the message).
    LinkError(String),
    /// Next step (→, PageDown, "Next").
    Next,
    /// Previous step (←, PageUp, "Previous").
    Prev,
    /// "Show answer".
    ShowAnswer,
    /// "Play" the step's animation.
    PlayStep,
    /// Presenter mode on or off.
    Presenter,
    /// Leave the lesson for the free app in its current state (Escape, "Leave lesson").
    Leave,
}

/// A keyboard move of the picked point.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Nav {
    /// This many points along the curve (negative: back).
    By(isize),
    /// The curve's first point (lowest P1).
    First,
    /// Its last point.
    Last,
    /// No point.
    Clear,
}

/// The step animation's buttons.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PlayAction {
    /// Play (from the start if it ended).
    Play,
    /// Pause.
    Pause,
    /// From t = 0 again.
    Restart,
}

/// How a worker was lost.
#[derive(Debug, Clone, PartialEq)]
pub enum Loss {
    /// It reported a panic (its message).
    Panicked(String),
    /// An uncaught error in it (the event's message).
    Error(String),
    /// Its script could not be loaded or started.
    NotLoaded,
    /// No `Ready` within this many ms.
    NoReady(f64),
    /// Request `id` not answered within this many ms.
    NoAnswer(u64, f64),
}

impl Loss {
    /// What happened, in one sentence for the user.
    pub fn describe(&self) -> String {
        let secs = |ms: f64| sig(ms / 1000.0, 3);
        match self {
            Loss::Panicked(m) => format!("The model worker crashed (it panicked: {m})."),
            Loss::Error(m) => format!("The model worker stopped with an error: {m}."),
            Loss::NotLoaded => "The model worker could not be loaded or started.".into(),
            Loss::NoReady(ms) => format!("The model worker did not start within {} s.", secs(*ms)),
            Loss::NoAnswer(id, ms) => format!(
                "The model worker did not answer request {id} within {} s (it hung).",
                secs(*ms)
            ),
        }
    }
}

/// A keyboard key on a steady chart as a message (`sign`: +1 when "right" moves forward
/// along the curve, −1 on the gap charts, where points run towards smaller gaps).
pub fn chart_key(key: &str, shift: bool, sign: isize) -> Option<Msg> {
    let big = if shift { 10 } else { 1 };
    let nav = match key {
        "ArrowRight" | "ArrowUp" => Nav::By(sign * big),
        "ArrowLeft" | "ArrowDown" => Nav::By(-sign * big),
        "PageUp" => Nav::By(sign * 50),
        "PageDown" => Nav::By(-sign * 50),
        "Home" => Nav::First,
        "End" => Nav::Last,
        "Escape" => Nav::Clear,
        "Enter" => return Some(Msg::Chart(ChartMsg::PickedToLoad)),
        _ => return None,
    };
    Some(Msg::Chart(ChartMsg::Navigate(nav)))
}

/// A number typed in a field, if it is one (finite).
pub fn finite_number(text: &str) -> Option<f64> {
    text.trim().parse::<f64>().ok().filter(|v| v.is_finite())
}
