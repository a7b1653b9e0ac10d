//! What [`crate::core::update::update`] asks the page to do: plain data, applied by
//! the shell (`shell::app`) after the model has been updated (so every panel reads the final state).

use crate::core::msg::Msg;
use aeropad_worker::protocol::ToWorker;

/// The effects of one message, applied in field order.
#[derive(Debug, Default, Clone, PartialEq)]
pub struct Effects {
    /// Terminate the current worker.
    pub terminate_worker: bool,
    /// Start worker number `gen` (after terminating the old one).
    pub spawn_worker: Option<u32>,
    /// Messages to post to the worker, in order.
    pub post: Vec<ToWorker>,
    /// Timers to start: after this many ms, send this message.
    pub timers: Vec<(f64, Msg)>,
    /// Write this query string (no `?`) into the address bar now.
    pub write_url: Option<String>,
    /// Panels to re-render, in order.
    pub render: Vec<Render>,
    /// Canvases to draw now.
    pub draw: Draw,
    /// Request an animation frame (coalesced: at most one is pending).
    pub frame: bool,
    /// What the user asked to take away (after `write_url`).
    pub export: Option<Export>,
    /// Pool work (start members, post jobs), in order.
    pub pool: Vec<crate::core::map::PoolFx>,
    /// Rewrite the map's panels (progress, readout, design result and alert).
    pub map_panel: bool,
    /// Classroom DOM work (embed code, tables, SVG, announcements).
    pub classroom: Vec<crate::core::classroom::ClassEffect>,
    /// The Measurements panel's and the fit worker's work, in order.
    pub fit: Vec<crate::core::fit::FitFx>,
    /// The Tolerances panel's and the tolerance worker's work, in order.
    pub tol: Vec<crate::core::tolerance::TolFx>,
}

impl Effects {
    /// Re-render `r` (once: a second identical request is dropped).
    pub fn render(&mut self, r: Render) {
        if !self.render.contains(&r) {
            self.render.push(r);
        }
    }

    /// Whether a posted message is a solve request.
    pub fn solves(&self) -> impl Iterator<Item = &aeropad_worker::protocol::SolveRequest> {
        self.post.iter().filter_map(|m| match m {
            ToWorker::Solve(r) => Some(r),
            _ => None,
        })
    }
}

/// Something the user takes away from the page.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Export {
    /// Copy the page URL to the clipboard.
    CopyLink,
    /// Download the drawn curves as CSV.
    Csv,
    /// Download steady chart number `n` as PNG.
    Png(usize),
}

/// Which canvases to draw.
#[derive(Debug, Default, Clone, Copy, PartialEq, Eq)]
pub struct Draw {
    /// The four steady charts (and the status line, `data-render-seq`, `data-curves-seq`).
    pub steady: bool,
    /// One steady chart (an index into [`crate::core::charts::canvases::CHARTS`]) of a redraw in parts: the
    /// page's first answer draws its charts one an animation frame, and the
    /// status line and the hooks change with the last.
    pub steady_part: Option<usize>,
    /// The dynamic stiffness chart.
    pub dynstiff: bool,
    /// The step charts at the animation clock, with the lab readouts.
    pub lab_frame: bool,
    /// One step chart (an index into [`aeropad_charts::StepKind::ALL`]), with the lab
    /// readouts: a new lab's step charts are drawn one an animation frame.
    pub lab_part: Option<usize>,
    /// The schematic at the animation clock (with every [`Draw::lab_frame`] but the
    /// lab's first, after which it comes a frame later).
    pub schematic: bool,
    /// The pressure map (`#chart-pressure`) and its texts.
    pub pressure: bool,
    /// The design map (`#chart-map`).
    pub map: bool,
    /// A stale canvas that came near, drawn alone ([`crate::core::charts::near`]).
    pub revive: Option<crate::core::charts::canvases::Canvas>,
    /// The canvases this draw leaves out because they are far from the screen
    /// ([`crate::core::charts::near::defer_far`] sets it): the rest of their draw (texts, hooks) is
    /// done.
    pub skip: crate::core::charts::canvases::Canvases,
}

impl Draw {
    /// Whether any canvas is to be drawn.
    pub fn any(&self) -> bool {
        self.steady
            || self.steady_part.is_some()
            || self.dynstiff
            || self.lab_frame
            || self.lab_part.is_some()
            || self.schematic
            || self.pressure
            || self.map
            || self.revive.is_some()
    }
}

/// One panel's DOM writes (each reads the model when applied).
#[derive(Debug, Clone, PartialEq)]
pub enum Render {
    /// Every control shows the state (`typing`: the number field left alone).
    Controls {
        /// The field being typed in.
        typing: Option<usize>,
    },
    /// Show or clear key `key`'s field error.
    ControlError {
        /// Key index.
        key: usize,
        /// The message (`None`: clear).
        message: Option<String>,
    },
    /// Clear every field error.
    ClearControlErrors,
    /// Key `key`'s number field shows the value in force.
    ControlValue(usize),
    /// The lab's load number field shows this load \[N\].
    LoadField(f64),
    /// The lab's step slider (`to_range`) or number field shows this step \[N\].
    StepField {
        /// The value \[N\].
        value: f64,
        /// Write the slider (else the number field).
        to_range: bool,
    },
    /// The lab's panel (load span, eq-24 terms, stability) from the model's lab.
    LabPanel,
    /// The readout of the picked point.
    Readout,
    /// The pins' list.
    Pins,
    /// `aria-busy` on the charts.
    Busy,
    /// The status line.
    Status(String),
    /// The worker alert (`None`: hidden).
    WorkerAlert(Option<String>),
    /// The tuning / pin status line.
    TuneStatus(String),
    /// `data-folds` and `data-unstable-points` on the charts.
    ChartHooks {
        /// Folds of the primary curve.
        folds: usize,
        /// Dynamically unstable points of it.
        unstable: usize,
    },
    /// The pressure map's hover readout.
    PressureReadout,
    /// `data-worker-gen` on `<body>`.
    WorkerGen(u32),
    /// The lesson panel, the highlighted target and presenter mode.
    Lesson,
    /// The steady charts' text descriptions (`#desc-<chart>`, each canvas's
    /// `aria-describedby`), from the drawn curves.
    Descriptions,
}
