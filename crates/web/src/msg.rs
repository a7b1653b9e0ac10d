//! Everything that can happen to the page, as one enum: each DOM listener, worker
//! event and timer turns its event into one [`Msg`] and hands it to
//! [`crate::app::Dispatcher::send`]. Plain data (no DOM handles): [`crate::update`]
//! is tested natively with these.

use aeropad_model::query::format_number;
use aeropad_worker::protocol::{Fault, FromWorker, TuneTarget};

/// One event for [`crate::update::update`].
#[derive(Debug, Clone, PartialEq)]
pub enum Msg {
    /// The design map, its pool of workers or its design panel (see [`crate::map`]).
    Map(crate::map::MapMsg),
    /// The page is built: start the worker and ask for the first curves.
    Start,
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
    /// The film-model select's value (`lumped`, `reynolds`; issue 11).
    Film(String),
    /// Pointer at backend pixel (`x`, `y`) of steady chart `chart` (hover or press).
    Pointer {
        /// Steady chart index.
        chart: usize,
        /// Backend pixel x.
        x: f64,
        /// Backend pixel y.
        y: f64,
    },
    /// Pointer over the pressure map at backend pixel (`x`, `y`); `None`: it left.
    PressurePointer(Option<(f64, f64)>),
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
    /// The lab's load slider \[N\].
    LoadRange(f64),
    /// Text typed into the lab's load field.
    LoadTyped(String),
    /// The lab's step slider \[N\].
    StepRange(f64),
    /// Text typed into the lab's step field.
    StepTyped(String),
    /// Play, pause or restart the step animation.
    Play(PlayAction),
    /// The slow-motion select's value.
    Speed(String),
    /// The run-duration select's value \[s\].
    Duration(String),
    /// "Find infinite stiffness" for this parameter.
    FindInfinite(TuneTarget),
    /// "Pin" the current configuration.
    Pin,
    /// Remove pin number `n`.
    Unpin(usize),
    /// "Copy link".
    CopyLink,
    /// "Export CSV".
    ExportCsv,
    /// A chart's PNG button (chart index).
    ExportPng(usize),
    /// Embed code, tables, SVG, live region (issue 15, [`crate::classroom`]).
    Classroom(crate::classroom::ClassMsg),
    /// A chart changed size (layout, zoom, devicePixelRatio).
    Resized,
    /// The colour scheme changed (`true`: dark).
    Theme(bool),
    /// The animation frame fired at this time stamp \[ms\].
    Frame(f64),
    /// The step-force lab (`#lab`) came into view (`true`) or left it (issue 13: the
    /// animation does not run off screen).
    LabOnScreen(bool),
    /// The canvases' observer reported canvases that came within half a screen
    /// (`near`) or left that band (`far`): [`crate::near`].
    CanvasesSeen {
        /// Canvases now near the screen.
        near: crate::near::Canvases,
        /// Canvases now far from it.
        far: crate::near::Canvases,
    },
    /// The page is about to print (`beforeprint`): every canvas is painted now.
    Print,
    /// The address bar's timer fired: write the URL if the state has stood still
    /// [`crate::update::URL_QUIET_MS`].
    UrlDue,
    /// The drag-pause timer fired: the lab and the pressure field may be asked for
    /// ([`crate::schedule::Settle`]).
    Settled,
    /// The watchdog timer armed to fire at `fire_at` \[ms\] fired.
    WatchdogDue {
        /// When it was armed to fire \[ms\].
        fire_at: f64,
    },
    /// A message from worker number `gen`.
    Worker {
        /// The worker's number.
        gen: u32,
        /// The message.
        msg: Box<FromWorker>,
    },
    /// Something from worker `gen` that is not a protocol message (what was wrong).
    WorkerUnreadable {
        /// The worker's number.
        gen: u32,
        /// What was wrong.
        what: String,
    },
    /// Worker `gen` failed (an `error` event).
    WorkerFailed {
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
    /// A lesson control or key (issue 14).
    Lesson(LessonMsg),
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
        let secs = |ms: f64| format_number(ms / 1000.0);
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
        "Enter" => return Some(Msg::PickedToLoad),
        _ => return None,
    };
    Some(Msg::Navigate(nav))
}

/// A number typed in a field, if it is one (finite).
pub fn finite_number(text: &str) -> Option<f64> {
    text.trim().parse::<f64>().ok().filter(|v| v.is_finite())
}
