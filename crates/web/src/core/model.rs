//! The page's state as plain data ([`Model`]): what the user set ([`PageState`]), the
//! worker link's bookkeeping, the drawn answer and the step animation. No DOM handle:
//! [`crate::core::update`] changes it, the shell (`shell::view`, the
//! charts) reads it.

use crate::core::charts::canvases::CHARTS;
use crate::core::film::pressure::{FieldSlot, FieldView};
use crate::core::fmt::{sig, MAX_DIGITS};
use crate::core::lab::{Clock, Play};
use crate::core::state::PageState;
use crate::core::worker::schedule::{Scheduler, Settle, Watchdog};
use aeropad_charts::pressure::PressureLayout;
use aeropad_charts::{Layout, Scene};
use aeropad_model::film2d::Film;
use aeropad_model::params::Params;
use aeropad_model::steady::CurvePoint;
use aeropad_worker::protocol::{FamilyMember, LabResult, TuneTarget, MAX_STEP_DURATION_S};

/// Default slow-motion factor of the step animation (simulated s per real s).
pub const DEFAULT_SPEED: f64 = 0.005;
/// Default simulated duration of the step response \[s\].
pub const DEFAULT_DURATION_S: f64 = 0.06;
/// Least time between two drawn frames of the step animation \[ms\].
pub const ANIM_FRAME_MS: f64 = 30.0;
/// Longest distance from the pointer to a picked point \[CSS px\].
pub const PICK_RADIUS_CSS: f64 = 48.0;

/// Which point the readout and the markers show: a series of the scene (`None`: the
/// passive pad) and a point index in it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Picked {
    /// Series index (`None`: the passive pad).
    pub series: Option<usize>,
    /// Point index.
    pub index: usize,
}

/// What a set of curves was computed for: parameters and family.
pub type CurvesKey = (Params, Vec<FamilyMember>);

/// The step animation: its clock and the frames it asks for.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Anim {
    /// The simulated time shown and how it runs.
    pub clock: Clock,
    /// The animation wants the next frame.
    pub pending: bool,
    /// The lab panel is on screen (an IntersectionObserver says; true until it speaks).
    /// Off screen the clock stands still and no frame is asked for.
    pub on_screen: bool,
    /// Time stamp of the previous frame \[ms\].
    pub last_ms: Option<f64>,
    /// Time stamp of the last drawn frame \[ms\].
    pub drawn_ms: Option<f64>,
}

impl Default for Anim {
    fn default() -> Self {
        Anim {
            clock: Clock {
                play: Play::Paused,
                t_s: 0.0,
                end_s: 0.0,
                speed: DEFAULT_SPEED,
            },
            pending: false,
            on_screen: true,
            last_ms: None,
            drawn_ms: None,
        }
    }
}

/// The page's whole state.
#[derive(Debug)]
pub struct Model {
    /// The design map and its pool.
    pub map: crate::core::map::MapModel,
    /// Time of the message being handled \[ms, `performance.now()`\] (set by the dispatcher).
    pub now_ms: f64,
    /// The device's pixel ratio at this message (the steady charts' scene is dressed
    /// for it).
    pub dpr: f64,
    /// What the user set (mirrored in the URL).
    pub state: PageState,
    /// Request coalescing.
    pub scheduler: Scheduler,
    /// Deadlines of the worker.
    pub watchdog: Watchdog,
    /// When the armed watchdog timer fires \[ms\] (`None`: none armed).
    pub watchdog_timer_at: Option<f64>,
    /// Number of workers started so far; events of older workers are ignored.
    pub worker_gen: u32,
    /// Whether worker `worker_gen` is running (false between a loss and its replacement).
    pub worker_alive: bool,
    /// What happened to the last lost worker, shown until an answer to a request made
    /// after the loss is drawn; with the newest request id at the time of the loss.
    pub loss_notice: Option<(String, u64)>,
    /// The last drawn answer (curves as chart series), with the marker.
    pub scene: Option<Scene>,
    /// The steady charts' layouts as last drawn (`None`: not drawn).
    pub layouts: Vec<Option<Layout>>,
    /// The picked point.
    pub picked: Option<Picked>,
    /// Dark colour scheme.
    pub dark: bool,
    /// Steady redraws so far (`data-render-seq`).
    pub render_seq: u64,
    /// Steady redraws that showed a new worker answer (`data-curves-seq`).
    pub curves_seq: u64,
    /// The answer (its `curves_seq`) the charts' text descriptions were written for.
    pub described_seq: u64,
    /// When the URL was last written \[ms\].
    pub url_written_at: f64,
    /// When the state last changed, and the URL timer ([`Msg::UrlDue`]).
    pub url_settle: Settle,
    /// Worker time, point count and lab time of the drawn answer, for the status line.
    pub last_worker_ms: f64,
    /// The primary curve's time in the worker for the drawn answer \[ms\].
    pub last_primary_ms: f64,
    /// Points of the drawn answer.
    pub last_points: usize,
    /// Lab time of the drawn answer \[ms\].
    pub last_lab_ms: f64,
    /// The lab's charts need redrawing at the next steady redraw.
    pub lab_dirty: bool,
    /// The pressure map needs redrawing at the next steady redraw (a resize or a theme
    /// change; a new field answer draws it at once). A new curve answer does not: the
    /// drawn field stays until its own answer comes (no heat map per drag move).
    pub pressure_dirty: bool,
    /// The drawn curves came without their lab; a complete request follows when idle
    /// and the drag has paused ([`Model::settle`]).
    pub lab_missing: bool,
    /// Whether a drag goes on: the lab and the pressure field wait for it to pause.
    pub settle: Settle,
    /// The canvases a steady redraw left for the next frames (one group a frame).
    pub after_steady: crate::core::effects::Draw,
    /// Which canvases are far from the screen, and which of them a draw left out.
    pub near: crate::core::charts::near::Nearness,
    /// What the newest request's curves were computed for.
    pub requested_curves: Option<CurvesKey>,
    /// What the drawn curves were computed for.
    pub drawn_curves: Option<CurvesKey>,
    /// The parameters (valve keys at their defaults) of the drawn passive-pad curve.
    pub drawn_passive: Option<Params>,
    /// The lab of the drawn answer.
    pub lab: Option<LabResult>,
    /// The parameters the lab belongs to.
    pub lab_params: Params,
    /// The step animation.
    pub anim: Anim,
    /// The steady charts want the next frame.
    pub frame_wanted: bool,
    /// Tuning to send with the next request.
    pub tune_next: Option<TuneTarget>,
    /// Simulated duration of the step response \[s\].
    pub duration_s: f64,
    /// The lesson shown.
    pub lesson: crate::core::lessons::LessonState,
    /// Tables shown, announcement pending ([`crate::core::classroom`]).
    pub class: crate::core::classroom::ClassState,
    /// The pressure map's field requests.
    pub field: FieldSlot,
    /// Film, operating load and configuration of the newest wanted field.
    pub field_for: (Film, f64, Params),
    /// The drawn pressure field.
    pub field_view: Option<FieldView>,
    /// The pressure map's layout as last drawn (`None`: not drawn).
    pub pressure_layout: Option<PressureLayout>,
    /// Pointer over the pressure map \[backend px\] (`None`: not over it).
    pub pressure_hover: Option<(f64, f64)>,
    /// Pressure fields drawn so far (`data-field-seq` on `#chart-pressure`).
    pub field_seq: u64,
    /// The measurements and their fit ([`crate::core::fit`]).
    pub fit: crate::core::fit::FitState,
    /// The Tolerances panel's study ([`crate::core::tolerance`]).
    pub tol: crate::core::tolerance::TolState,
}

impl Model {
    /// The model at start: `state` from the link, the colour scheme, the watchdog.
    /// The page's model at its start: `duration_text` is the run-duration select's
    /// value, `cores` the browser's `hardwareConcurrency` (the map's pool size), and a
    /// design in the link fills the design panel's inputs.
    pub fn at_start(
        state: PageState,
        dark: bool,
        watchdog: Watchdog,
        duration_text: &str,
        cores: f64,
    ) -> Self {
        let mut m = Model::new(state, dark, watchdog);
        m.duration_s = duration_s(duration_text);
        m.map.pool_size = crate::core::map::pool_size(cores);
        if let Some(d) = m.state.design {
            m.map.design = d.into();
        }
        m
    }

    /// A model of `state`: nothing asked for or drawn yet.
    pub fn new(state: PageState, dark: bool, watchdog: Watchdog) -> Self {
        Model {
            map: crate::core::map::MapModel::default(),
            now_ms: 0.0,
            dpr: 1.0,
            state,
            scheduler: Scheduler::new(),
            watchdog,
            watchdog_timer_at: None,
            worker_gen: 0,
            worker_alive: false,
            loss_notice: None,
            scene: None,
            layouts: vec![None; CHARTS.len()],
            picked: None,
            dark,
            render_seq: 0,
            curves_seq: 0,
            described_seq: 0,
            url_written_at: f64::NEG_INFINITY,
            url_settle: Settle::default(),
            last_worker_ms: 0.0,
            last_primary_ms: 0.0,
            last_points: 0,
            last_lab_ms: 0.0,
            lab_dirty: true,
            pressure_dirty: true,
            lab_missing: false,
            settle: Default::default(),
            after_steady: Default::default(),
            near: Default::default(),
            requested_curves: None,
            drawn_curves: None,
            drawn_passive: None,
            lab: None,
            lab_params: Params::default(),
            anim: Anim::default(),
            frame_wanted: false,
            tune_next: None,
            duration_s: DEFAULT_DURATION_S,
            lesson: Default::default(),
            class: Default::default(),
            field: FieldSlot::default(),
            field_for: (Film::Lumped, 0.0, Params::default()),
            field_view: None,
            pressure_layout: None,
            pressure_hover: None,
            field_seq: 0,
            fit: Default::default(),
            tol: Default::default(),
        }
    }

    /// Whether the charts are still to change (`aria-busy`): a request is in flight or
    /// waiting, or the drawn curves' lab (and with it their stability marks) waits for
    /// the drag to pause.
    pub fn charts_busy(&self) -> bool {
        self.busy() || (self.lab_missing && self.settle.armed())
    }

    /// Whether a request is in flight or waiting.
    pub fn busy(&self) -> bool {
        self.scheduler.in_flight().is_some() || self.scheduler.has_pending()
    }

    /// The picked point of the drawn scene.
    pub fn picked_point(&self) -> Option<CurvePoint> {
        let (scene, p) = (self.scene.as_ref()?, self.picked?);
        let curve = match p.series {
            Some(i) => &scene.series.get(i)?.curve,
            None => scene.passive.as_ref()?,
        };
        curve.points.get(p.index).copied()
    }
}

/// The run duration a select's value asks for \[s\] (else [`DEFAULT_DURATION_S`]).
pub fn duration_s(text: &str) -> f64 {
    crate::core::msg::finite_number(text)
        .filter(|d| *d > 0.0 && *d <= MAX_STEP_DURATION_S)
        .unwrap_or(DEFAULT_DURATION_S)
}

/// Legend label of a single curve: the two main parameters.
pub fn primary_label(p: &Params) -> String {
    format!(
        "k_m = {} N/m, x_n = {} µm",
        sig(p.km, MAX_DIGITS),
        sig(p.xn * 1e6, MAX_DIGITS)
    )
}

/// `p` with every valve-only parameter at its default: two configurations with equal
/// results have the same passive pad (orifices fed straight from Ps).
pub fn passive_pad_params(p: &Params) -> Params {
    let d = Params::default();
    Params {
        km: d.km,
        xn: d.xn,
        xbp: d.xbp,
        dn: d.dn,
        dm: d.dm,
        s: d.s,
        v1: d.v1,
        mass: d.mass,
        h_contact: d.h_contact,
        ..*p
    }
}
