//! The running page: state, worker link, drawing and every event handler.
//!
//! One [`App`] lives in an `Rc<RefCell<…>>`; handlers borrow it briefly and never call
//! back into the DOM in ways that fire synchronous events. Flow: a control changes
//! [`PageState`] → [`Scheduler::submit`] → worker → `Done` → the four charts are drawn
//! with plotters-canvas → `data-render-seq` on `<body>` is incremented.
//!
//! Supervision: a worker that panics ([`FromWorker::Panicked`] or an `error` event),
//! does not say `Ready` in time or does not answer in time ([`Watchdog`]) is terminated
//! and replaced, the newest request is resent, and `#worker-alert` says what happened.
//! `data-worker-gen` on `<body>` counts the workers started (a test hook, like
//! `data-render-seq`).
//!
//! Teaching lab (issue 5): every request carries the operating load and the step; the
//! answer's lab marks the operating point on the steady charts, fills the eq-24 panel,
//! and feeds the step-force lab, whose requestAnimationFrame loop draws the four step
//! charts and the schematic at the animation clock ([`Clock`]). Test hooks: on
//! `#charts`, `data-folds` (folds of the primary curve) and `data-unstable-points`
//! (dynamically unstable points of it at the current mass); on `#lab`,
//! `data-step-state` (`playing` / `paused` / `ended`) and `data-step-t` (ms).

use crate::dom::{self, listen, log_error, now_ms, set_text, JsResult};
use crate::fmt::sig;
use crate::lab::{self, Clock, Play};
use crate::pick;
use crate::schedule::{Awaited, Recovery, Scheduler, Verdict, Watchdog, STARTUP_TIMEOUT_MS};
use crate::state::{check_field, unit_suffix, LinkProblem, PageState, MAX_PINS};
use crate::test_hook::TestHook;
use crate::ui::{Ui, CHARTS};
use aeropad_charts::{
    ChartKind, DynStiffScene, Layout, Prediction, Scene, SchematicScene, Series, StabilityMarks,
    StepKind, StepScene, Theme,
};
use aeropad_model::params::{Params, KEYS};
use aeropad_model::presets;
use aeropad_model::query::format_number;
use aeropad_model::steady::{CurvePoint, Zone};
use aeropad_worker::js::{from_js, to_js};
use aeropad_worker::protocol::{
    same_configuration, Curves, FamilyMember, Fault, FromWorker, LabRequest, LabResult, Predicted,
    SolveRequest, ToWorker, TuneTarget, Tuned, WorkerError, PROTOCOL_VERSION,
    TEST_FAULTS_WORKER_NAME, WORKER_NAME,
};
use plotters::coord::Shift;
use plotters::drawing::DrawingArea;
use plotters::prelude::IntoDrawingArea;
use plotters_canvas::CanvasBackend;
use std::cell::RefCell;
use std::rc::Rc;
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;
use web_sys::{
    ErrorEvent, HtmlCanvasElement, KeyboardEvent, MessageEvent, PointerEvent, Worker,
    WorkerOptions, WorkerType,
};

/// The worker script Trunk writes for the `data-type="worker"` link (`<bin>_loader.js`).
const WORKER_URL: &str = "./aeropad-worker_loader.js";
/// Longest distance from the pointer to a picked point \[CSS px\].
const PICK_RADIUS_CSS: f64 = 48.0;
/// Shortest interval between two `history.replaceState` calls \[ms\] (browsers throttle
/// more than ~100 per 10 s); the last state is always written.
const URL_INTERVAL_MS: f64 = 150.0;
/// Default slow-motion factor of the step animation (simulated s per real s).
const DEFAULT_SPEED: f64 = 0.005;
/// Default simulated duration of the step response \[s\].
const DEFAULT_DURATION_S: f64 = 0.06;

type Shared = Rc<RefCell<App>>;
/// The step animation's requestAnimationFrame callback (its argument: the frame time, ms).
type AnimCallback = Rc<Closure<dyn FnMut(f64)>>;

/// Which point the readout and the markers show: a series of the scene (or the passive
/// pad) and a point index in it.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Picked {
    series: Option<usize>,
    index: usize,
}

/// The page.
struct App {
    ui: Ui,
    state: PageState,
    scheduler: Scheduler,
    /// The model worker (`None` between its loss and its replacement, or after giving up).
    worker: Option<Worker>,
    /// Number of workers started so far; events of older workers are ignored.
    worker_gen: u32,
    /// Test faults enabled by the test hook (the worker is named for them).
    faults: bool,
    watchdog: Watchdog,
    watchdog_cb: Option<Rc<Closure<dyn FnMut()>>>,
    /// The armed watchdog timer: its handle and when it fires \[ms, `performance.now()`\].
    watchdog_timer: Option<(i32, f64)>,
    /// What happened to the last lost worker, shown until an answer to a request made
    /// after the loss is drawn; with the newest request id at the time of the loss.
    loss_notice: Option<(String, u64)>,
    /// The last drawn answer (curves as chart series), with the marker.
    scene: Option<Scene>,
    layouts: Vec<Option<Layout>>,
    picked: Option<Picked>,
    render_seq: u64,
    frame_pending: bool,
    frame_cb: Option<Rc<Closure<dyn FnMut()>>>,
    dark: bool,
    url_written_at: f64,
    url_timer: bool,
    url_cb: Option<Rc<Closure<dyn FnMut()>>>,
    /// Worker time and point count of the drawn answer, for the status line.
    last_worker_ms: f64,
    last_points: usize,
    last_lab_ms: f64,
    /// The lab's charts need redrawing at the next redraw (not only the steady ones).
    lab_dirty: bool,
    /// The drawn curves came without their lab; a complete request follows when idle.
    lab_missing: bool,
    /// What the newest request's curves were computed for (parameters, family).
    requested_curves: Option<(Params, Vec<FamilyMember>)>,
    /// What the drawn curves were computed for.
    drawn_curves: Option<(Params, Vec<FamilyMember>)>,
    /// The parameters (valve keys at their defaults) of the drawn passive-pad curve.
    drawn_passive: Option<Params>,
    /// The lab of the drawn answer and the parameters it belongs to.
    lab: Option<LabResult>,
    lab_params: Params,
    /// The step animation's clock.
    clock: Clock,
    anim_pending: bool,
    anim_last_ms: Option<f64>,
    /// Time stamp of the last drawn animation frame \[ms\].
    anim_drawn_ms: Option<f64>,
    anim_cb: Option<AnimCallback>,
    /// Tuning to send with the next request (the "Find infinite stiffness" button).
    tune_next: Option<TuneTarget>,
}

/// Build the page and start the worker. Called once from `main`.
pub fn start() -> JsResult<()> {
    console_error_panic_hook::set_once();
    let doc = dom::document()?;
    let ui = Ui::build(&doc)?;
    let window = dom::window()?;
    let restored = PageState::from_query(&window.location().search()?);
    let dark = window
        .match_media("(prefers-color-scheme: dark)")?
        .is_some_and(|m| m.matches());
    let hook = TestHook::read(&window);
    let app = Rc::new(RefCell::new(App {
        ui,
        state: restored.state,
        scheduler: Scheduler::new(),
        worker: None,
        worker_gen: 0,
        faults: hook.faults,
        watchdog: Watchdog::new(hook.answer_timeout_ms, STARTUP_TIMEOUT_MS),
        watchdog_cb: None,
        watchdog_timer: None,
        loss_notice: None,
        scene: None,
        layouts: vec![None; CHARTS.len()],
        picked: None,
        render_seq: 0,
        frame_pending: false,
        frame_cb: None,
        dark,
        url_written_at: f64::NEG_INFINITY,
        url_timer: false,
        url_cb: None,
        last_worker_ms: 0.0,
        last_points: 0,
        last_lab_ms: 0.0,
        lab_dirty: true,
        lab_missing: false,
        requested_curves: None,
        drawn_curves: None,
        drawn_passive: None,
        lab: None,
        lab_params: Params::default(),
        clock: Clock {
            play: Play::Paused,
            t_s: 0.0,
            end_s: 0.0,
            speed: DEFAULT_SPEED,
        },
        anim_pending: false,
        anim_last_ms: None,
        anim_drawn_ms: None,
        anim_cb: None,
        tune_next: None,
    }));
    {
        let a = app.borrow_mut();
        a.show_link_problems(&restored.problems, restored.unlisted)?;
        a.show_state(None);
        set_text(&a.ui.status, "Starting the model worker…");
    }
    let a = app.clone();
    let watchdog = Closure::<dyn FnMut()>::new(move || App::on_watchdog(&a));
    app.borrow_mut().watchdog_cb = Some(Rc::new(watchdog));
    App::start_worker(&app)?;
    wire_controls(&app)?;
    wire_charts(&app)?;
    wire_actions(&app)?;
    wire_environment(&app)?;
    wire_lab(&app)?;
    App::render_pins(&app);
    if hook.faults {
        install_fault_hooks(&app, &hook)?;
    }
    app.borrow_mut().request();
    Ok(())
}

/// Start a model worker; `faults`: under the name that makes it honour test faults.
fn spawn_worker(faults: bool) -> JsResult<Worker> {
    let opts = WorkerOptions::new();
    opts.set_type(WorkerType::Module);
    opts.set_name(if faults {
        TEST_FAULTS_WORKER_NAME
    } else {
        WORKER_NAME
    });
    Worker::new_with_options(WORKER_URL, &opts)
}

/// Give the test harness's hook object `panicWorker()` and `hangWorker(ms)` (only when
/// it asked for them with `faults: true`, see [`TestHook`]).
fn install_fault_hooks(app: &Shared, hook: &TestHook) -> JsResult<()> {
    let a = app.clone();
    let panic = Closure::<dyn FnMut()>::new(move || App::inject_fault(&a, Fault::Panic));
    let a = app.clone();
    let hang = Closure::<dyn FnMut(f64)>::new(move |ms: f64| {
        // Saturating cast: NaN → 0, negative → 0, huge → u32::MAX (capped by the worker).
        App::inject_fault(&a, Fault::Hang { ms: ms as u32 });
    });
    hook.define("panicWorker", panic.as_ref())?;
    hook.define("hangWorker", hang.as_ref())?;
    // The hooks live as long as the page.
    panic.forget();
    hang.forget();
    Ok(())
}

// ---------------------------------------------------------------------------------
// Wiring

/// Listen to worker number `gen`; its events are ignored once it has been replaced.
fn wire_worker(app: &Shared, worker: &Worker, gen: u32) -> JsResult<()> {
    let current = move |a: &Shared| {
        let a = a.borrow();
        a.worker_gen == gen && a.worker.is_some()
    };
    let a = app.clone();
    listen(worker, "message", move |ev: MessageEvent| {
        if current(&a) {
            App::on_worker_message(&a, ev.data());
        }
    })?;
    let a = app.clone();
    listen(worker, "messageerror", move |_: MessageEvent| {
        if current(&a) {
            App::on_unreadable(&a, "a message from the model worker could not be received");
        }
    })?;
    let a = app.clone();
    // An uncaught exception in the worker (a wasm trap after a panic) is an ErrorEvent;
    // a worker script that cannot be loaded fires a plain Event.
    listen(worker, "error", move |ev: web_sys::Event| {
        ev.prevent_default();
        if !current(&a) {
            return;
        }
        let message = ev
            .dyn_ref::<ErrorEvent>()
            .map(|e| e.message())
            .filter(|m| !m.is_empty());
        let loss = match message {
            Some(m) => Loss::Error(m),
            None => Loss::NotLoaded,
        };
        App::worker_lost(&a, loss);
    })?;
    Ok(())
}

fn wire_controls(app: &Shared) -> JsResult<()> {
    let controls = app.borrow().ui.controls.clone();
    for (i, c) in controls.iter().enumerate() {
        let a = app.clone();
        let range = c.range.clone();
        listen(&c.range, "input", move |_: web_sys::Event| {
            a.borrow_mut()
                .set_key(i, range.value_as_number(), Source::Range);
        })?;
        let a = app.clone();
        let number = c.number.clone();
        listen(&c.number, "input", move |_: web_sys::Event| {
            a.borrow_mut().typed(i, &number.value());
        })?;
        let a = app.clone();
        listen(&c.number, "change", move |_: web_sys::Event| {
            a.borrow_mut().typing_done(i);
        })?;
        let a = app.clone();
        listen(&c.reset, "click", move |_: web_sys::Event| {
            let v = KEYS[i].default_display();
            a.borrow_mut().set_key(i, v, Source::Reset);
        })?;
    }
    let presets = app.borrow().ui.presets.clone();
    for (name, button) in presets {
        let a = app.clone();
        listen(&button, "click", move |_: web_sys::Event| {
            if let Some(p) = presets::preset(name) {
                a.borrow_mut().set_state(PageState::from_preset(&p));
            }
        })?;
    }
    let reset_all = app.borrow().ui.reset_all.clone();
    let a = app.clone();
    listen(&reset_all, "click", move |_: web_sys::Event| {
        a.borrow_mut().set_state(PageState::default());
    })?;
    Ok(())
}

fn wire_charts(app: &Shared) -> JsResult<()> {
    let canvases = app.borrow().ui.canvases.clone();
    for (i, canvas) in canvases.iter().enumerate() {
        for event in ["pointermove", "pointerdown"] {
            let a = app.clone();
            let c = canvas.clone();
            listen(canvas, event, move |ev: PointerEvent| {
                let (px, py) = backend_px(&c, ev.offset_x() as f64, ev.offset_y() as f64);
                a.borrow_mut().pick_at(i, px, py);
                App::schedule_frame(&a);
            })?;
        }
        let a = app.clone();
        // Points are ordered by P1 (load rising, gap falling): on the gap charts "right"
        // (towards larger gaps) is backwards along the curve.
        let sign: isize = if CHARTS[i].0 == ChartKind::Membrane {
            1
        } else {
            -1
        };
        listen(canvas, "keydown", move |ev: KeyboardEvent| {
            let big = if ev.shift_key() { 10 } else { 1 };
            let nav = match ev.key().as_str() {
                "ArrowRight" | "ArrowUp" => Nav::By(sign * big),
                "ArrowLeft" | "ArrowDown" => Nav::By(-sign * big),
                "PageUp" => Nav::By(sign * 50),
                "PageDown" => Nav::By(-sign * 50),
                "Home" => Nav::First,
                "End" => Nav::Last,
                "Escape" => Nav::Clear,
                // Enter: the readout's point becomes the operating point (as a click on
                // the load chart does).
                "Enter" => {
                    ev.prevent_default();
                    let mut app = a.borrow_mut();
                    if let Some(p) = app.picked_point() {
                        app.set_load(p.load, false);
                    }
                    return;
                }
                _ => return,
            };
            ev.prevent_default();
            {
                let mut app = a.borrow_mut();
                app.navigate(nav);
                app.show_readout();
            }
            App::schedule_frame(&a);
        })?;
    }
    Ok(())
}

fn wire_actions(app: &Shared) -> JsResult<()> {
    let ui = app.borrow().ui.clone();
    let a = app.clone();
    listen(&ui.copy_link, "click", move |_: web_sys::Event| {
        App::copy_link(&a);
    })?;
    let a = app.clone();
    listen(&ui.export_csv, "click", move |_: web_sys::Event| {
        if let Err(e) = a.borrow().export_csv() {
            log_error("CSV export failed", &e);
        }
    })?;
    for (i, button) in ui.png_buttons.iter().enumerate() {
        let canvas = ui.canvases[i].clone();
        let doc = ui.doc.clone();
        let file = format!("aeropad-{}.png", CHARTS[i].2);
        listen(button, "click", move |_: web_sys::Event| {
            let doc = doc.clone();
            let file = file.clone();
            let cb = Closure::once_into_js(move |blob: Option<web_sys::Blob>| {
                if let Some(blob) = blob {
                    if let Err(e) = dom::download_blob(&doc, &blob, &file) {
                        log_error("PNG download failed", &e);
                    }
                }
            });
            if let Err(e) = canvas.to_blob(cb.unchecked_ref()) {
                log_error("PNG export failed", &e);
            }
        })?;
    }
    Ok(())
}

fn wire_lab(app: &Shared) -> JsResult<()> {
    let ui = app.borrow().ui.lab.clone();
    let a = app.clone();
    let range = ui.load.clone();
    listen(&ui.load, "input", move |_: web_sys::Event| {
        let v = range.value_as_number();
        a.borrow_mut().set_load(v, false);
    })?;
    let a = app.clone();
    let num = ui.load_num.clone();
    listen(&ui.load_num, "input", move |_: web_sys::Event| {
        if let Some(v) = finite_number(&num.value()) {
            a.borrow_mut().set_load(v, true);
        }
    })?;
    let a = app.clone();
    let range = ui.step.clone();
    listen(&ui.step, "input", move |_: web_sys::Event| {
        let v = range.value_as_number();
        a.borrow_mut().set_step(v, false);
    })?;
    let a = app.clone();
    let num = ui.step_num.clone();
    listen(&ui.step_num, "input", move |_: web_sys::Event| {
        if let Some(v) =
            finite_number(&num.value()).filter(|v| v.abs() <= crate::state::MAX_FORCE_N)
        {
            a.borrow_mut().set_step(v, true);
        }
    })?;
    // Clicking (tapping) the load chart moves the operating point to the nearest point's load.
    let a = app.clone();
    let canvas = app.borrow().ui.canvases[0].clone();
    let c = canvas.clone();
    listen(&canvas, "click", move |ev: web_sys::MouseEvent| {
        let (px, py) = backend_px(&c, ev.offset_x() as f64, ev.offset_y() as f64);
        let mut app = a.borrow_mut();
        app.pick_at(0, px, py);
        if let Some(p) = app.picked_point() {
            app.set_load(p.load, false);
        }
    })?;
    for (button, action) in [
        (&ui.play, Play::Playing),
        (&ui.pause, Play::Paused),
        (&ui.restart, Play::Ended),
    ] {
        let a = app.clone();
        listen(button, "click", move |_: web_sys::Event| {
            let mut app = a.borrow_mut();
            match action {
                Play::Playing => app.clock.play(),
                Play::Paused => app.clock.pause(),
                // (Ended stands for "restart" here.)
                Play::Ended => app.clock.restart(),
            }
            app.anim_last_ms = None;
            app.draw_lab_frame();
            app.schedule_anim();
        })?;
    }
    let a = app.clone();
    let speed = ui.speed.clone();
    listen(&ui.speed, "change", move |_: web_sys::Event| {
        if let Some(v) = finite_number(&speed.value()).filter(|v| *v > 0.0) {
            a.borrow_mut().clock.speed = v;
        }
    })?;
    let a = app.clone();
    listen(&ui.duration, "change", move |_: web_sys::Event| {
        a.borrow_mut().request();
    })?;
    let a = app.clone();
    let target = ui.tune_target.clone();
    listen(&ui.find_infinite, "click", move |_: web_sys::Event| {
        let t = if target.value() == "xn" {
            TuneTarget::Xn
        } else {
            TuneTarget::Km
        };
        let mut app = a.borrow_mut();
        app.tune_next = Some(t);
        set_text(
            &app.ui.lab.tune_status,
            &format!("Searching the {} of infinite stiffness…", t.key()),
        );
        app.request();
    })?;
    let a = app.clone();
    listen(&ui.pin, "click", move |_: web_sys::Event| {
        let pinned = {
            let mut app = a.borrow_mut();
            let ok = app.state.pin();
            if !ok {
                let why = if app.state.pins.len() >= MAX_PINS {
                    format!("At most {MAX_PINS} pins: remove one first.")
                } else {
                    "This configuration is already pinned.".to_string()
                };
                set_text(&app.ui.lab.tune_status, &why);
            }
            ok
        };
        if pinned {
            App::render_pins(&a);
            let mut app = a.borrow_mut();
            app.request();
            app.url_changed();
        }
    })?;
    let a = app.clone();
    let anim = Closure::<dyn FnMut(f64)>::new(move |ts: f64| {
        let mut app = a.borrow_mut();
        app.anim_pending = false;
        if let Some(last) = app.anim_last_ms {
            app.clock.advance(ts - last);
        }
        app.anim_last_ms = Some(ts);
        // Slow motion needs no 60 fps: draw at most every 30 ms, and not at all while the
        // worker is busy with a newer state (its answer will replace this lab), so that
        // the animation never delays a slider's redraw. The last frame is always drawn.
        let busy = app.scheduler.in_flight().is_some() || app.scheduler.has_pending();
        let due = app.anim_drawn_ms.is_none_or(|d| ts - d >= ANIM_FRAME_MS);
        let playing = app.clock.play == Play::Playing;
        if !playing || (due && !busy) {
            app.draw_lab_frame();
            app.anim_drawn_ms = Some(ts);
        }
        if playing {
            app.schedule_anim();
        } else {
            app.anim_last_ms = None;
        }
    });
    app.borrow_mut().anim_cb = Some(Rc::new(anim));
    Ok(())
}

/// Least time between two drawn frames of the step animation \[ms\].
const ANIM_FRAME_MS: f64 = 30.0;

/// A number typed in a field, if it is one (finite).
fn finite_number(text: &str) -> Option<f64> {
    text.trim().parse::<f64>().ok().filter(|v| v.is_finite())
}

fn wire_environment(app: &Shared) -> JsResult<()> {
    let window = dom::window()?;
    // Redraws are coalesced to one per animation frame.
    let a = app.clone();
    let frame = Closure::<dyn FnMut()>::new(move || {
        let mut app = a.borrow_mut();
        app.frame_pending = false;
        app.redraw();
    });
    app.borrow_mut().frame_cb = Some(Rc::new(frame));
    let a = app.clone();
    let url = Closure::<dyn FnMut()>::new(move || {
        let mut app = a.borrow_mut();
        app.url_timer = false;
        app.write_url();
    });
    app.borrow_mut().url_cb = Some(Rc::new(url));

    // Size changes of any chart (layout, rotation, zoom) → redraw at the new size.
    let a = app.clone();
    let on_resize = Closure::<dyn FnMut()>::new(move || {
        a.borrow_mut().lab_dirty = true;
        App::schedule_frame(&a)
    });
    let observer = web_sys::ResizeObserver::new(on_resize.as_ref().unchecked_ref())?;
    on_resize.forget();
    {
        let a = app.borrow();
        let lab = &a.ui.lab;
        let all =
            a.ui.canvases
                .iter()
                .chain(lab.step_canvases.iter())
                .chain([&lab.dynstiff, &lab.schematic]);
        for canvas in all {
            if let Some(parent) = canvas.parent_element() {
                observer.observe(&parent);
            }
        }
    }
    // devicePixelRatio changes (zoom, moving to another screen) fire `resize`.
    let a = app.clone();
    listen(&window, "resize", move |_: web_sys::Event| {
        a.borrow_mut().lab_dirty = true;
        App::schedule_frame(&a)
    })?;
    if let Some(mq) = window.match_media("(prefers-color-scheme: dark)")? {
        let a = app.clone();
        let m = mq.clone();
        listen(&mq, "change", move |_: web_sys::Event| {
            {
                let mut app = a.borrow_mut();
                app.dark = m.matches();
                app.lab_dirty = true;
            }
            App::render_pins(&a);
            App::schedule_frame(&a);
        })?;
    }
    Ok(())
}

/// Pointer position (CSS px inside the canvas) → backend pixels of its backing store.
fn backend_px(canvas: &HtmlCanvasElement, x: f64, y: f64) -> (f64, f64) {
    let rect = canvas.get_bounding_client_rect();
    let sx = if rect.width() > 0.0 {
        canvas.width() as f64 / rect.width()
    } else {
        1.0
    };
    let sy = if rect.height() > 0.0 {
        canvas.height() as f64 / rect.height()
    } else {
        1.0
    };
    (x * sx, y * sy)
}

/// A keyboard move of the picked point.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Nav {
    /// This many points along the curve (negative: back).
    By(isize),
    /// The curve's first point (lowest P1).
    First,
    /// Its last point.
    Last,
    /// No point.
    Clear,
}

/// How a worker was lost.
#[derive(Debug, Clone, PartialEq)]
enum Loss {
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
    fn describe(&self) -> String {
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

/// Where a parameter change came from (the field being typed in is not rewritten).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Source {
    Range,
    Number,
    Reset,
}

impl App {
    // -----------------------------------------------------------------------------
    // State changes

    /// Set key `i` to `value` (display units) from a control.
    fn set_key(&mut self, i: usize, value: f64, source: Source) {
        let key = &KEYS[i];
        let mut params = self.state.params;
        if let Err(e) = params.set_display(key, value) {
            self.ui.controls[i].set_error(Some(&e.to_string()));
            return;
        }
        self.ui.controls[i].set_error(None);
        if params == self.state.params && source == Source::Range {
            return;
        }
        self.state.params = params;
        // A preset's family belongs to its exact parameters.
        if self
            .state
            .preset
            .and_then(presets::preset)
            .is_some_and(|p| !same_configuration(&p.params, &params))
        {
            self.state.preset = None;
        }
        self.show_state(if source == Source::Number {
            Some(i)
        } else {
            None
        });
        self.request();
        self.url_changed();
    }

    /// Text typed into key `i`'s number field.
    /// Only a value inside the key's allowed range reaches the state (and the worker);
    /// anything else marks the field invalid and keeps the last valid value.
    fn typed(&mut self, i: usize, text: &str) {
        match check_field(&KEYS[i], text) {
            Ok(v) => self.set_key(i, v, Source::Number),
            Err(message) => self.ui.controls[i].set_error(Some(&message)),
        }
    }

    /// The number field of key `i` lost focus or Enter was pressed: show the value in force.
    fn typing_done(&mut self, i: usize) {
        self.ui.controls[i].set_error(None);
        self.ui.controls[i].show(&self.state.params, false);
    }

    /// Replace the whole state (preset, reset all).
    fn set_state(&mut self, mut state: PageState) {
        // Pins survive presets and "reset all": they are there to compare against.
        state.pins = std::mem::take(&mut self.state.pins);
        self.state = state;
        for c in &self.ui.controls {
            c.set_error(None);
        }
        self.show_state(None);
        self.request();
        self.url_changed();
    }

    /// Show the state in the controls (`typing` = the number field to leave alone).
    fn show_state(&self, typing: Option<usize>) {
        for (i, c) in self.ui.controls.iter().enumerate() {
            c.show(&self.state.params, typing == Some(i));
        }
        for (name, button) in &self.ui.presets {
            let on = self.state.preset == Some(*name);
            let _ = button.set_attribute("aria-pressed", if on { "true" } else { "false" });
        }
        let desc = self
            .state
            .preset
            .and_then(presets::preset)
            .map(|p| format!("{}: {}", p.name, p.description))
            .unwrap_or_default();
        set_text(&self.ui.preset_desc, &desc);
        let lab = &self.ui.lab;
        let step = format_number(self.state.step());
        lab.step.set_value(&step);
        if typing_lab(&lab.step_num) {
            return;
        }
        lab.step_num.set_value(&step);
    }

    /// Move the operating point to `load_n` \[N\] (`typed`: from the number field).
    fn set_load(&mut self, load_n: f64, typed: bool) {
        if !load_n.is_finite() {
            return;
        }
        self.state.load_n = Some(load_n);
        if !typed {
            self.ui.lab.load_num.set_value(&format_number(load_n));
        }
        self.request();
        self.url_changed();
    }

    /// Set the lab's load step ΔF \[N\] (`typed`: from the number field).
    fn set_step(&mut self, step_n: f64, typed: bool) {
        if !step_n.is_finite() {
            return;
        }
        self.state.step_n = Some(step_n);
        if typed {
            self.ui.lab.step.set_value(&format_number(step_n));
        } else {
            self.ui.lab.step_num.set_value(&format_number(step_n));
        }
        self.request();
        self.url_changed();
    }

    /// Draw the pins' list (colour swatch, label, remove button).
    fn render_pins(app: &Shared) {
        let (doc, list, pins, dark) = {
            let a = app.borrow();
            (
                a.ui.doc.clone(),
                a.ui.lab.pins.clone(),
                a.state.pins.clone(),
                a.dark,
            )
        };
        list.set_text_content(None);
        let theme = Theme::new(dark);
        for (i, pin) in pins.iter().enumerate() {
            let built = (|| -> JsResult<()> {
                let li: web_sys::HtmlElement = dom::create(&doc, "li", "pin")?;
                let sw: web_sys::HtmlElement = dom::create(&doc, "span", "swatch")?;
                let c = theme.series(pin.color);
                sw.style()
                    .set_property("background", &format!("rgb({}, {}, {})", c.0, c.1, c.2))?;
                sw.set_attribute("aria-hidden", "true")?;
                li.append_child(&sw)?;
                let label: web_sys::HtmlElement = dom::create(&doc, "span", "pin-label")?;
                let text = pin.label();
                dom::append_text(&doc, &label, &text)?;
                li.append_child(&label)?;
                let rm: web_sys::HtmlButtonElement = dom::create(&doc, "button", "pin-remove")?;
                rm.set_type("button");
                rm.set_attribute("aria-label", &format!("Remove the pin {text}"))?;
                dom::append_text(&doc, &rm, "×")?;
                let a = app.clone();
                listen(&rm, "click", move |_: web_sys::Event| {
                    {
                        let mut app = a.borrow_mut();
                        if i < app.state.pins.len() {
                            app.state.pins.remove(i);
                        }
                        app.request();
                        app.url_changed();
                    }
                    App::render_pins(&a);
                })?;
                li.append_child(&rm)?;
                list.append_child(&li)?;
                Ok(())
            })();
            if let Err(e) = built {
                log_error("cannot show a pin", &e);
            }
        }
        let _ = list.set_attribute("data-count", &pins.len().to_string());
    }

    // -----------------------------------------------------------------------------
    // Worker

    /// Ask for the curves of the current state (coalesced).
    fn request(&mut self) {
        let state = self.state.clone();
        let lab = LabRequest {
            load_n: state.load_n,
            step_n: state.step(),
            duration_s: finite_number(&self.ui.lab.duration.value())
                .filter(|d| *d > 0.0 && *d <= aeropad_worker::protocol::MAX_STEP_DURATION_S)
                .unwrap_or(DEFAULT_DURATION_S),
            ..LabRequest::default()
        };
        let tune = self.tune_next.take();
        let mut family = state.family();
        family.extend(state.pin_members());
        // Curves first: when the curves change, ask for them alone (a few ms) and draw
        // them; the lab (transient, stability, K(ω): the heavy part) follows in a second
        // request once the worker is idle. When only the lab's inputs changed (load,
        // step, duration), ask for everything at once.
        let curves_key = (state.params, family.clone());
        let with_lab = tune.is_some() || self.drawn_curves.as_ref() == Some(&curves_key);
        self.requested_curves = Some(curves_key);
        // The passive pad does not depend on the valve: trace it again only when one of
        // its own parameters changed (it is 40 % of an answer's points).
        let with_passive = self.drawn_passive.as_ref() != Some(&passive_pad_params(&state.params));
        let req = self.scheduler.submit(|id| SolveRequest {
            family,
            passive: with_passive,
            lab: with_lab.then_some(lab),
            tune,
            ..SolveRequest::new(id, state.params)
        });
        if let Some(req) = req {
            self.post(req);
        }
        self.show_busy();
    }

    /// `aria-busy` on the charts while a request is in flight or waiting (also a test hook:
    /// `false` means the drawn charts belong to the current state, or it failed).
    fn show_busy(&self) {
        let busy = self.scheduler.in_flight().is_some() || self.scheduler.has_pending();
        let _ = self
            .ui
            .charts
            .set_attribute("aria-busy", if busy { "true" } else { "false" });
    }

    fn post(&mut self, req: SolveRequest) {
        let id = req.id;
        let sent = self.send(&ToWorker::Solve(req));
        if sent.is_ok() {
            self.watchdog.posted(id, now_ms());
            self.arm_watchdog();
        }
        if let Err(e) = sent {
            log_error("cannot post to the worker", &e);
            // Nothing is in flight after all.
            let (_, next) = self.scheduler.on_answer(Some(id));
            if let Some(next) = next {
                self.post(next);
            }
        }
    }

    /// Post a message to the current worker.
    fn send(&self, msg: &ToWorker) -> JsResult<()> {
        let worker = self
            .worker
            .as_ref()
            .ok_or_else(|| JsValue::from_str("no model worker is running"))?;
        let value = to_js(msg).map_err(|e| JsValue::from_str(&e.to_string()))?;
        worker.post_message(&value)
    }

    /// Start a new worker (the first, or the replacement of a lost one) and listen to it.
    fn start_worker(app: &Shared) -> JsResult<()> {
        let (worker, gen) = {
            let mut a = app.borrow_mut();
            let worker = spawn_worker(a.faults)?;
            a.worker_gen += 1;
            a.worker = Some(worker.clone());
            a.watchdog.started(now_ms());
            a.arm_watchdog();
            let _ =
                a.ui.body
                    .set_attribute("data-worker-gen", &a.worker_gen.to_string());
            (worker, a.worker_gen)
        };
        wire_worker(app, &worker, gen)
    }

    /// The worker panicked, failed or timed out: terminate it, say so, and start a new
    /// one that gets the newest request (see [`Scheduler::on_worker_lost`]).
    fn worker_lost(app: &Shared, loss: Loss) {
        let restart = {
            let mut a = app.borrow_mut();
            if let Some(w) = a.worker.take() {
                w.terminate();
            }
            a.watchdog.satisfied();
            let recovery = a.scheduler.on_worker_lost();
            a.show_loss(&loss, &recovery);
            a.show_busy();
            recovery.restart
        };
        if restart {
            if let Err(e) = App::start_worker(app) {
                log_error("cannot restart the model worker", &e);
                let a = app.borrow();
                a.show_worker_error(Some(&format!(
                    "{} It could not be restarted: reload the page.",
                    loss.describe()
                )));
            }
        }
    }

    fn show_loss(&mut self, loss: &Loss, recovery: &Recovery) {
        let what = loss.describe();
        let text = if !recovery.restart {
            format!(
                "{what} It failed {} times in a row and is not restarted again: reload the page.",
                crate::schedule::MAX_LOSSES_IN_A_ROW
            )
        } else if recovery.dropped.is_some() {
            format!(
                "{what} It was restarted; the current configuration stopped it twice and is \
                 not sent again: change a parameter."
            )
        } else if recovery.resend.is_some() {
            format!("{what} Restarting it and computing the curves again…")
        } else {
            format!("{what} Restarting it…")
        };
        self.show_worker_error(Some(&text));
        self.loss_notice = Some((what, self.scheduler.newest_id()));
        set_text(
            &self.ui.status,
            if recovery.restart {
                "Restarting the model worker…"
            } else {
                "The model worker is not running."
            },
        );
    }

    /// Test hook: post a fault to the worker (only installed when faults are enabled).
    fn inject_fault(app: &Shared, fault: Fault) {
        let mut a = app.borrow_mut();
        if let Err(e) = a.send(&ToWorker::Fault(fault)) {
            log_error("cannot post the test fault", &e);
            return;
        }
        if matches!(fault, Fault::Hang { .. }) {
            // A request behind the hang, so that the watchdog has an answer to wait for.
            a.request();
        }
    }

    /// Arm the watchdog timer for the current deadline (unless an earlier one is armed).
    fn arm_watchdog(&mut self) {
        let Some((at, _)) = self.watchdog.deadline() else {
            return;
        };
        let Ok(w) = dom::window() else { return };
        if let Some((handle, fire_at)) = self.watchdog_timer {
            if fire_at <= at {
                return;
            }
            w.clear_timeout_with_handle(handle);
            self.watchdog_timer = None;
        }
        let Some(cb) = self.watchdog_cb.clone() else {
            return;
        };
        let now = now_ms();
        // +1 ms: timers may fire a little early relative to performance.now().
        let wait = ((at - now).max(0.0).ceil() + 1.0).min(f64::from(i32::MAX));
        match w.set_timeout_with_callback_and_timeout_and_arguments_0(
            (*cb).as_ref().unchecked_ref(),
            wait as i32,
        ) {
            Ok(handle) => self.watchdog_timer = Some((handle, now + wait)),
            Err(e) => log_error("cannot arm the worker watchdog", &e),
        }
    }

    fn on_watchdog(app: &Shared) {
        let overdue = {
            let mut a = app.borrow_mut();
            a.watchdog_timer = None;
            let overdue = a.watchdog.overdue(now_ms());
            if overdue.is_none() {
                // The deadline moved (a newer post): wait for the new one.
                a.arm_watchdog();
            }
            overdue.map(|what| match what {
                Awaited::Ready => Loss::NoReady(a.watchdog.startup_ms),
                Awaited::Answer(id) => Loss::NoAnswer(id, a.watchdog.answer_ms),
            })
        };
        if let Some(loss) = overdue {
            App::worker_lost(app, loss);
        }
    }

    /// Something arrived from the worker that is not a protocol message.
    fn on_unreadable(app: &Shared, what: &str) {
        let mut a = app.borrow_mut();
        a.watchdog.satisfied();
        a.show_worker_error(Some(&format!(
            "Unreadable answer from the model worker: {what}"
        )));
        let (_, next) = a.scheduler.on_answer(None);
        if let Some(next) = next {
            a.post(next);
        }
        a.show_busy();
    }

    fn on_worker_message(app: &Shared, data: JsValue) {
        let msg = match from_js::<FromWorker>(data) {
            Ok(m) => m,
            Err(e) => return App::on_unreadable(app, &e.to_string()),
        };
        let lost = {
            let mut a = app.borrow_mut();
            let lost = match msg {
                FromWorker::Ready { protocol } => {
                    a.watchdog.satisfied();
                    if protocol != PROTOCOL_VERSION {
                        a.show_worker_error(Some(&format!(
                            "The model worker speaks protocol {protocol}, this page {PROTOCOL_VERSION}: reload the page."
                        )));
                        return;
                    }
                    set_text(&a.ui.status, "Computing…");
                    if let Some(req) = a.scheduler.on_ready() {
                        a.post(req);
                    }
                    None
                }
                FromWorker::Done { id, curves } => {
                    a.watchdog.satisfied();
                    let (verdict, next) = a.scheduler.on_answer(Some(id));
                    // Post the next request first: the worker computes while we draw.
                    if let Some(next) = next {
                        a.post(next);
                    }
                    if verdict == Verdict::Newest {
                        a.show_recovered(id);
                        a.accept(curves);
                        a.redraw();
                        // The curves came without their lab (asked for during a drag):
                        // now that nothing else is queued, ask for the complete state.
                        let idle = a.scheduler.in_flight().is_none() && !a.scheduler.has_pending();
                        if a.lab_missing && idle {
                            a.request();
                        }
                    }
                    None
                }
                FromWorker::Failed { id, error } => {
                    a.watchdog.satisfied();
                    let (verdict, next) = a.scheduler.on_answer(id);
                    if let Some(next) = next {
                        a.post(next);
                    }
                    if verdict == Verdict::Newest {
                        a.show_failure(&error);
                    }
                    None
                }
                FromWorker::Panicked { message } => Some(Loss::Panicked(message)),
            };
            a.show_busy();
            lost
        };
        // The worker traps right after reporting its panic: replace it.
        if let Some(loss) = lost {
            App::worker_lost(app, loss);
        }
    }

    /// The newest answer (`id`) is about to be drawn: clear the worker alert, or, right
    /// after a restart, say that the worker was restarted and the charts redrawn.
    fn show_recovered(&mut self, id: u64) {
        match &self.loss_notice {
            Some((what, newest_at_loss)) if id <= *newest_at_loss => {
                let text = format!("{what} It was restarted and the charts redrawn.");
                self.show_worker_error(Some(&text));
            }
            _ => {
                self.loss_notice = None;
                self.show_worker_error(None);
            }
        }
    }

    fn show_failure(&mut self, error: &WorkerError) {
        let mut text = format!("Cannot compute this configuration: {}", error.message);
        if let Some(k) = error.key.as_deref().and_then(aeropad_model::params::key) {
            text.push_str(&format!(
                " (parameter {}, default {}{}).",
                k.key,
                format_number(k.default_display()),
                unit_suffix(k.unit)
            ));
        }
        self.show_worker_error(Some(&text));
        set_text(
            &self.ui.status,
            "The last change could not be computed; the charts show the previous result.",
        );
    }

    fn show_worker_error(&self, text: Option<&str>) {
        let el = &self.ui.worker_alert;
        match text {
            Some(t) => {
                set_text(el, t);
                el.set_hidden(false);
            }
            None => {
                if !el.hidden() {
                    el.set_text_content(None);
                    el.set_hidden(true);
                }
            }
        }
    }

    /// Turn an answer into the scene to draw; keep the picked point at the same gap.
    fn accept(&mut self, curves: Curves) {
        self.last_worker_ms = curves.timings.total_ms;
        self.last_points = curves.point_count();
        self.last_lab_ms = curves.timings.lab_ms;
        self.take_tuning(curves.tuned.as_ref());
        let folds = curves.primary.folds.len();
        let picked_h = self.picked_point().map(|p| p.h);
        let old_series = self.picked.map(|p| p.series);
        let mut series: Vec<Series> = Vec::with_capacity(curves.family.len() + 1);
        // The family is the preset's members, then the pins (never primary).
        let n_preset = self.state.family().len().min(curves.family.len());
        let has_primary_member = curves.family[..n_preset].iter().any(|m| m.primary);
        for (i, m) in curves.family.into_iter().enumerate() {
            let pin = i.checked_sub(n_preset).and_then(|j| self.state.pins.get(j));
            series.push(Series {
                label: m.label,
                color: pin.map_or(i, |p| p.color),
                curve: m.curve,
                primary: m.primary && pin.is_none(),
            });
        }
        if !has_primary_member {
            let label = if series.is_empty() {
                primary_label(&self.state.params)
            } else {
                format!("current: {}", primary_label(&self.state.params))
            };
            let color = series.len();
            series.push(Series {
                label,
                color,
                curve: curves.primary,
                primary: true,
            });
        }
        let primary_index = series.iter().position(|s| s.primary);
        let lab = curves.lab;
        let stability = match (&lab, primary_index) {
            (Some(l), Some(pi)) => l.along.as_ref().ok().map(|flags| {
                let mut per_series = vec![None; series.len()];
                per_series[pi] = Some(flags.clone());
                StabilityMarks {
                    mass_kg: l.mass_kg,
                    series: per_series,
                    passive: None,
                }
            }),
            _ => None,
        };
        let unstable = lab
            .as_ref()
            .and_then(|l| l.along.as_ref().ok())
            .map_or(0, |f| f.iter().filter(|s| !**s).count());
        let _ = self
            .ui
            .charts
            .set_attribute("data-folds", &folds.to_string());
        let _ = self
            .ui
            .charts
            .set_attribute("data-unstable-points", &unstable.to_string());
        let scene = Scene {
            series,
            passive: match curves.passive {
                Some(p) => {
                    self.drawn_passive = Some(passive_pad_params(&self.state.params));
                    Some(p)
                }
                // Not asked for: the drawn one is still the passive pad of these parameters.
                None => self.scene.as_mut().and_then(|s| s.passive.take()),
            },
            operating: lab.as_ref().map(|l| l.operating),
            stability,
            ..Scene::default()
        };
        // Without a lab (curves-only answer during a drag) the previous lab stays on its
        // panel and charts until the complete answer arrives; only its marks on the
        // steady charts, which belong to the old curve, are left out above.
        self.lab_missing = lab.is_none();
        self.drawn_curves = self.requested_curves.clone();
        if lab.is_some() {
            self.lab_params = self.state.params;
            self.accept_lab(lab);
        }
        self.picked = match (old_series, picked_h) {
            (Some(s), Some(h)) => {
                let curve = match s {
                    Some(i) => scene.series.get(i).map(|s| &s.curve),
                    None => scene.passive.as_ref(),
                };
                curve
                    .and_then(|c| pick::nearest_gap(c, h))
                    .map(|index| Picked { series: s, index })
            }
            _ => None,
        };
        self.scene = Some(scene);
        self.show_readout();
    }

    // -----------------------------------------------------------------------------
    // Drawing

    fn schedule_frame(app: &Shared) {
        let mut a = app.borrow_mut();
        if a.frame_pending {
            return;
        }
        let Some(cb) = a.frame_cb.clone() else { return };
        if let Ok(w) = dom::window() {
            if w.request_animation_frame((*cb).as_ref().unchecked_ref())
                .is_ok()
            {
                a.frame_pending = true;
            }
        }
    }

    /// Draw the four charts of the current scene at the canvases' current size.
    fn redraw(&mut self) {
        let marker = self.picked_point();
        let dark = self.dark;
        let Some(scene) = self.scene.as_mut() else {
            return;
        };
        let t0 = now_ms();
        let dpr = dom::window()
            .map_or(1.0, |w| w.device_pixel_ratio())
            .clamp(0.5, 8.0);
        scene.scale = dpr;
        scene.dark = dark;
        scene.marker = marker;
        for (i, (kind, _, _)) in CHARTS.iter().enumerate() {
            let canvas = &self.ui.canvases[i];
            self.layouts[i] = draw_chart(canvas, *kind, scene, dpr);
        }
        // Hovering redraws only the steady charts; a new answer, a resize or a theme
        // change redraws the lab too.
        if std::mem::take(&mut self.lab_dirty) {
            self.draw_dynstiff(dpr);
            self.draw_lab_frame();
        }
        self.render_seq += 1;
        let _ = self
            .ui
            .body
            .set_attribute("data-render-seq", &self.render_seq.to_string());
        let draw_ms = now_ms() - t0;
        set_text(
            &self.ui.status,
            &format!(
                "Model worker: {} ms for {} points (lab {} ms) · charts drawn in {} ms",
                sig(self.last_worker_ms, 3),
                self.last_points,
                sig(self.last_lab_ms, 3),
                sig(draw_ms, 3)
            ),
        );
    }

    // -----------------------------------------------------------------------------
    // Readout

    fn picked_point(&self) -> Option<CurvePoint> {
        let (scene, p) = (self.scene.as_ref()?, self.picked?);
        let curve = match p.series {
            Some(i) => &scene.series.get(i)?.curve,
            None => scene.passive.as_ref()?,
        };
        curve.points.get(p.index).copied()
    }

    fn pick_at(&mut self, chart: usize, px: f64, py: f64) {
        let (Some(scene), Some(Some(layout))) = (self.scene.as_ref(), self.layouts.get(chart))
        else {
            return;
        };
        let radius = PICK_RADIUS_CSS * scene.scale;
        if let Some(hit) = aeropad_charts::nearest(CHARTS[chart].0, scene, layout, px, py) {
            if hit.distance_px <= radius {
                self.picked = Some(Picked {
                    series: hit.series,
                    index: hit.index,
                });
                self.show_readout();
            }
        }
    }

    /// Move the picked point along its curve (the primary curve when none is picked).
    fn navigate(&mut self, nav: Nav) {
        let Some(scene) = self.scene.as_ref() else {
            return;
        };
        let primary = scene.series.iter().position(|s| s.primary).unwrap_or(0);
        let series = self.picked.map_or(Some(primary), |p| p.series);
        let len = match series {
            Some(i) => scene.series.get(i).map_or(0, |s| s.curve.points.len()),
            None => scene.passive.as_ref().map_or(0, |c| c.points.len()),
        };
        if len == 0 {
            self.picked = None;
            return;
        }
        let index = match nav {
            Nav::Clear => {
                self.picked = None;
                return;
            }
            Nav::First => 0,
            Nav::Last => len - 1,
            Nav::By(by) => match self.picked {
                Some(p) => pick::step(p.index, by, len),
                // Nothing picked yet: start at the end the step points away from.
                None if by > 0 => 0,
                None => len - 1,
            },
        };
        self.picked = Some(Picked { series, index });
    }

    fn show_readout(&self) {
        let r = &self.ui.readout;
        let (label, p) = match (self.picked, self.picked_point(), self.scene.as_ref()) {
            (Some(pk), Some(p), Some(scene)) => {
                let label = match pk.series {
                    Some(i) => scene.series[i].label.clone(),
                    None => aeropad_charts::LEGEND_PASSIVE.to_string(),
                };
                (label, p)
            }
            _ => {
                for el in [&r.series, &r.h, &r.load, &r.k, &r.q, &r.p1, &r.x, &r.zone] {
                    set_text(el, "—");
                }
                return;
            }
        };
        set_text(&r.series, &label);
        set_text(&r.h, &format!("{} µm", sig(p.h * 1e6, 4)));
        set_text(&r.load, &format!("{} N", sig(p.load, 4)));
        set_text(&r.k, &format!("{} N/µm", sig(p.stiffness * 1e-6, 4)));
        set_text(&r.q, &format!("{} Nl/min", sig(p.flow_nl_min, 4)));
        set_text(&r.p1, &format!("{} MPa", sig(p.p1 * 1e-6, 4)));
        if p.zone == Zone::Passive {
            set_text(&r.x, "— (no valve)");
        } else {
            set_text(&r.x, &format!("{} µm", sig(p.x * 1e6, 4)));
        }
        let zone = if p.fold {
            format!("{} (fold: infinite stiffness)", p.zone.as_str())
        } else if p.stiffness < 0.0 {
            format!("{} (negative stiffness)", p.zone.as_str())
        } else {
            p.zone.as_str().to_string()
        };
        set_text(&r.zone, &zone);
    }

    // -----------------------------------------------------------------------------
    // URL, link, export

    /// One dismissable `role="alert"` paragraph per problem of the link (text only),
    /// and one more saying how many were not listed (`unlisted` > 0).
    fn show_link_problems(&self, problems: &[LinkProblem], unlisted: usize) -> JsResult<()> {
        for p in problems {
            self.add_link_alert(&p.message, Some(&p.key))?;
        }
        if unlisted > 0 {
            let noun = if unlisted == 1 { "problem" } else { "problems" };
            self.add_link_alert(
                &format!(
                    "Link: and {unlisted} more {noun}, not listed; defaults are used for them."
                ),
                None,
            )?;
        }
        Ok(())
    }

    fn add_link_alert(&self, message: &str, key: Option<&str>) -> JsResult<()> {
        let doc = &self.ui.doc;
        let el: web_sys::HtmlElement = dom::create(doc, "p", "alert")?;
        el.set_attribute("role", "alert")?;
        if let Some(key) = key {
            el.set_attribute("data-key", key)?;
        }
        dom::append_text(doc, &el, message)?;
        let close: web_sys::HtmlButtonElement = dom::create(doc, "button", "alert-close")?;
        close.set_type("button");
        close.set_attribute("aria-label", "Dismiss this message")?;
        dom::append_text(doc, &close, "×")?;
        let target = el.clone();
        listen(&close, "click", move |_: web_sys::Event| target.remove())?;
        el.append_child(&close)?;
        self.ui.link_alerts.append_child(&el)?;
        Ok(())
    }

    /// The page URL of the current state.
    fn url(&self) -> JsResult<String> {
        let loc = dom::window()?.location();
        let q = self.state.to_query();
        let mut url = loc.pathname()?;
        if !q.is_empty() {
            url.push('?');
            url.push_str(&q);
        }
        url.push_str(&loc.hash()?);
        Ok(url)
    }

    fn write_url(&mut self) {
        self.url_written_at = now_ms();
        let result = self.url().and_then(|url| {
            let w = dom::window()?;
            let current = format!(
                "{}{}{}",
                w.location().pathname()?,
                w.location().search()?,
                w.location().hash()?
            );
            if current == url {
                return Ok(());
            }
            w.history()?
                .replace_state_with_url(&JsValue::NULL, "", Some(&url))
        });
        if let Err(e) = result {
            log_error("cannot update the address bar", &e);
        }
    }

    /// Keep the address bar current, at most every [`URL_INTERVAL_MS`].
    fn url_changed(&mut self) {
        let since = now_ms() - self.url_written_at;
        if since >= URL_INTERVAL_MS {
            self.write_url();
        } else if !self.url_timer {
            let Some(cb) = self.url_cb.clone() else {
                return;
            };
            if let Ok(w) = dom::window() {
                let wait = (URL_INTERVAL_MS - since).ceil() as i32;
                if w.set_timeout_with_callback_and_timeout_and_arguments_0(
                    (*cb).as_ref().unchecked_ref(),
                    wait,
                )
                .is_ok()
                {
                    self.url_timer = true;
                }
            }
        }
    }

    fn copy_link(app: &Shared) {
        let (href, ui) = {
            let mut a = app.borrow_mut();
            a.write_url();
            let href = dom::window()
                .and_then(|w| w.location().href())
                .unwrap_or_default();
            (href, a.ui.clone())
        };
        ui.share_url.set_value(&href);
        ui.share_box.set_hidden(false);
        let fallback = {
            let ui = ui.clone();
            move || {
                set_text(
                    &ui.share_msg,
                    "The clipboard is not available here: copy the link from the field above.",
                );
                ui.share_url.select();
            }
        };
        let clipboard = dom::window()
            .ok()
            .map(|w| w.navigator())
            .and_then(|n| js_sys::Reflect::get(&n, &JsValue::from_str("clipboard")).ok())
            .filter(|c| !c.is_undefined() && !c.is_null());
        let Some(clipboard) = clipboard else {
            fallback();
            return;
        };
        let clipboard: web_sys::Clipboard = clipboard.unchecked_into();
        let ok_ui = ui.clone();
        let ok = Closure::once_into_js(move |_: JsValue| {
            set_text(&ok_ui.share_msg, "Link copied to the clipboard.");
        });
        let err = Closure::once_into_js(move |_: JsValue| fallback());
        // `promise.then(ok, err)` with one-shot closures (freed after they run).
        let promise = clipboard.write_text(&href);
        let then = js_sys::Reflect::get(&promise, &JsValue::from_str("then"))
            .ok()
            .and_then(|f| f.dyn_into::<js_sys::Function>().ok());
        match then {
            Some(then) => {
                if let Err(e) = then.call2(&promise, &ok, &err) {
                    log_error("clipboard", &e);
                }
            }
            None => log_error(
                "clipboard",
                &JsValue::from_str("writeText did not return a promise"),
            ),
        }
    }

    fn export_csv(&self) -> JsResult<()> {
        let Some(scene) = self.scene.as_ref() else {
            return Ok(());
        };
        let text = crate::csv::curves_csv(
            scene
                .series
                .iter()
                .map(|s| (s.label.as_str(), &s.curve))
                .chain(scene.passive.as_ref().map(|c| ("passive", c))),
        );
        let parts = js_sys::Array::of1(&JsValue::from_str(&text));
        let opts = web_sys::BlobPropertyBag::new();
        opts.set_type("text/csv;charset=utf-8");
        let blob = web_sys::Blob::new_with_str_sequence_and_options(&parts, &opts)?;
        dom::download_blob(&self.ui.doc, &blob, "aeropad-curves.csv")
    }
}

/// Legend label of a single curve: the two main parameters.
fn primary_label(p: &Params) -> String {
    format!(
        "k_m = {} N/m, x_n = {} µm",
        format_number(p.km),
        format_number(p.xn * 1e6)
    )
}

/// Size `canvas`'s backing store to its CSS size × `dpr` and draw `kind` on it.
fn draw_chart(
    canvas: &HtmlCanvasElement,
    kind: ChartKind,
    scene: &Scene,
    dpr: f64,
) -> Option<Layout> {
    let root = canvas_root(canvas, dpr)?;
    match aeropad_charts::draw(&root, kind, scene) {
        Ok(layout) => Some(layout),
        Err(e) => {
            if let Err(e2) = aeropad_charts::draw_message(&root, &e.to_string(), scene) {
                log_error(
                    "cannot draw a chart",
                    &JsValue::from_str(&format!("{e}; {e2}")),
                );
            }
            None
        }
    }
}

/// Whether the user is typing in `field` (it has the focus): it is then left alone.
fn typing_lab(field: &web_sys::HtmlInputElement) -> bool {
    dom::document()
        .ok()
        .and_then(|d| d.active_element())
        .is_some_and(|el| el == ***field)
}

/// Size `canvas`'s backing store to its CSS size × `dpr` and give its drawing area
/// (`None`: the canvas is not laid out, e.g. hidden).
fn canvas_root(canvas: &HtmlCanvasElement, dpr: f64) -> Option<DrawingArea<CanvasBackend, Shift>> {
    let rect = canvas.get_bounding_client_rect();
    let (w, h) = (
        (rect.width() * dpr).round() as u32,
        (rect.height() * dpr).round() as u32,
    );
    if w == 0 || h == 0 {
        return None;
    }
    if canvas.width() != w {
        canvas.set_width(w);
    }
    if canvas.height() != h {
        canvas.set_height(h);
    }
    Some(CanvasBackend::with_canvas_object(canvas.clone())?.into_drawing_area())
}

/// Write `message` on the canvas (a chart that cannot be drawn says why, never blank).
fn canvas_message(canvas: &HtmlCanvasElement, message: &str, dark: bool, dpr: f64) {
    let Some(root) = canvas_root(canvas, dpr) else {
        return;
    };
    let style = Scene {
        dark,
        scale: dpr,
        ..Scene::default()
    };
    if let Err(e) = aeropad_charts::draw_message(&root, message, &style) {
        log_error("cannot draw a message", &JsValue::from_str(&e.to_string()));
    }
}

fn device_pixel_ratio() -> f64 {
    dom::window()
        .map_or(1.0, |w| w.device_pixel_ratio())
        .clamp(0.5, 8.0)
}

impl App {
    /// Adopt the outcome of a tuning request: the curves belong to the tuned parameters.
    fn take_tuning(&mut self, tuned: Option<&Tuned>) {
        match tuned {
            Some(Tuned::Set {
                target,
                value,
                threshold,
                params,
            }) => {
                self.state.params = *params;
                if self
                    .state
                    .preset
                    .and_then(presets::preset)
                    .is_some_and(|p| !same_configuration(&p.params, params))
                {
                    self.state.preset = None;
                }
                for c in &self.ui.controls {
                    c.set_error(None);
                }
                self.show_state(None);
                self.url_changed();
                set_text(
                    &self.ui.lab.tune_status,
                    &lab::tune_done(*target, *value, *threshold, params),
                );
            }
            Some(Tuned::Failed { target, error }) => set_text(
                &self.ui.lab.tune_status,
                &format!(
                    "No {} gives infinite stiffness: {}",
                    target.key(),
                    error.message
                ),
            ),
            None => {}
        }
    }

    /// Keep the lab of a new answer: sliders, panel, and the animation from t = 0.
    fn accept_lab(&mut self, lab: Option<LabResult>) {
        let Some(l) = lab else {
            self.lab = None;
            return;
        };
        let ui = &self.ui.lab;
        let (lo, hi) = l.load_span;
        ui.load.set_min(&format_number(lo.floor()));
        ui.load.set_max(&format_number(hi.ceil()));
        ui.load.set_value(&format_number(l.load_n));
        ui.load_num.set_min(&format_number(lo.floor()));
        ui.load_num.set_max(&format_number(hi.ceil()));
        if !typing_lab(&ui.load_num) {
            ui.load_num
                .set_value(&format_number((l.load_n * 1e3).round() / 1e3));
        }
        let _ = ui
            .load
            .set_attribute("aria-valuetext", &format!("{} N", sig(l.load_n, 4)));
        let p = &l.operating;
        let stab = l.stability.as_ref().ok();
        let [h, k, kp, kv, d, zone, stable, crit, sentence] = &ui.op;
        set_text(h, &format!("{} µm", sig(p.h * 1e6, 4)));
        set_text(k, &lab::n_per_um(p.stiffness));
        set_text(kp, &lab::n_per_um(p.k_passive));
        set_text(kv, &lab::n_per_um(p.k_valve));
        set_text(d, &lab::denominator_text(p.denominator));
        set_text(zone, p.zone.as_str());
        match &l.stability {
            Ok(s) => {
                set_text(stable, &lab::stability_text(s));
                set_text(crit, &lab::critical_text(&s.critical_mass));
            }
            Err(e) => {
                set_text(stable, &format!("not computed: {}", e.message));
                set_text(crit, "—");
            }
        }
        set_text(sentence, &lab::sentence(p, stab));
        let end_s = l
            .transient
            .as_ref()
            .ok()
            .and_then(|r| r.samples.last())
            .map_or(0.0, |s| s.t);
        self.clock = Clock::start(end_s, self.clock.speed);
        self.anim_last_ms = None;
        self.lab = Some(l);
        self.lab_dirty = true;
        self.schedule_anim();
    }

    fn schedule_anim(&mut self) {
        if self.anim_pending || self.clock.play != Play::Playing {
            return;
        }
        let Some(cb) = self.anim_cb.clone() else {
            return;
        };
        if let Ok(w) = dom::window() {
            if w.request_animation_frame((*cb).as_ref().unchecked_ref())
                .is_ok()
            {
                self.anim_pending = true;
            }
        }
    }

    /// The dynamic stiffness chart of the drawn lab.
    fn draw_dynstiff(&self, dpr: f64) {
        let canvas = &self.ui.lab.dynstiff;
        let Some(l) = &self.lab else { return };
        match &l.dynamic_stiffness {
            Some(Ok(sweep)) => {
                let Some(root) = canvas_root(canvas, dpr) else {
                    return;
                };
                let scene = DynStiffScene {
                    dark: self.dark,
                    scale: dpr,
                    ..DynStiffScene::new(sweep)
                };
                if let Err(e) = aeropad_charts::draw_dynamic_stiffness(&root, &scene) {
                    canvas_message(canvas, &e.to_string(), self.dark, dpr);
                }
            }
            Some(Err(e)) => canvas_message(
                canvas,
                &format!("Dynamic stiffness: {}", e.message),
                self.dark,
                dpr,
            ),
            None => {}
        }
    }

    /// The step charts and the schematic at the animation clock, and the lab's readouts
    /// and test hooks.
    fn draw_lab_frame(&self) {
        let Some(l) = &self.lab else { return };
        let dpr = device_pixel_ratio();
        let dark = self.dark;
        let ui = &self.ui.lab;
        let t = self.clock.t_s;
        let [time, gap_now, final_gap, predicted, outcome] = &ui.step_ro;
        let _ = ui
            .lab
            .set_attribute("data-step-state", self.clock.play.as_str());
        let _ = ui
            .lab
            .set_attribute("data-step-t", &format_number((t * 1e6).round() / 1e3));
        let unstable = l.stability.as_ref().is_ok_and(|s| !s.stable);
        let prediction = match l.prediction {
            Predicted::Steady(p) => Prediction::Steady(p),
            Predicted::NoEquilibrium => Prediction::NoEquilibrium,
        };
        set_text(
            predicted,
            &match l.prediction {
                Predicted::Steady(p) => {
                    format!("{} µm at F + ΔF = {} N", sig(p.h * 1e6, 4), sig(p.load, 4))
                }
                Predicted::NoEquilibrium => format!(
                    "no equilibrium at F + ΔF = {} N",
                    sig(l.load_n + l.step_n, 4)
                ),
            },
        );
        let run = match &l.transient {
            Ok(run) => run,
            Err(e) => {
                for canvas in &ui.step_canvases {
                    canvas_message(canvas, &format!("Step response: {}", e.message), dark, dpr);
                }
                for el in [time, gap_now, final_gap] {
                    set_text(el, "—");
                }
                set_text(outcome, &format!("not computed: {}", e.message));
                self.draw_schematic(
                    SchematicScene::from_point(&self.lab_params, &l.operating),
                    dpr,
                );
                return;
            }
        };
        for (canvas, kind) in ui.step_canvases.iter().zip(StepKind::ALL) {
            let scene = StepScene {
                t_now_s: Some(t),
                prediction,
                unstable,
                dark,
                scale: dpr,
                ..StepScene::new(run)
            };
            let Some(root) = canvas_root(canvas, dpr) else {
                continue;
            };
            if let Err(e) = aeropad_charts::draw_step(&root, kind, &scene) {
                canvas_message(canvas, &e.to_string(), dark, dpr);
            }
        }
        let now = lab::sample_at(&run.samples, t);
        set_text(time, &format!("{} ms", sig(t * 1e3, 3)));
        set_text(
            gap_now,
            &lab::value_at(&run.samples, t, |s| s.h)
                .map_or("—".into(), |h| format!("{} µm", sig(h * 1e6, 4))),
        );
        set_text(
            final_gap,
            &run.samples
                .last()
                .map_or("—".into(), |s| format!("{} µm", sig(s.h * 1e6, 4))),
        );
        let mut text = lab::outcome_text(&run.outcome);
        if unstable {
            text.push_str("; the operating point is dynamically unstable");
        }
        set_text(outcome, &text);
        let scene = match now {
            Some(s) => SchematicScene::from_sample(&self.lab_params, s),
            None => SchematicScene::from_point(&self.lab_params, &l.operating),
        };
        // Fixed scales over the whole run, so the drawing does not jump while it plays.
        let flow_ref = run
            .samples
            .iter()
            .map(|s| s.flow)
            .fold(l.operating.flow, f64::max);
        let h_top = run
            .samples
            .iter()
            .map(|s| s.h)
            .fold(l.operating.h, f64::max);
        let scene = scene.map(|sc| SchematicScene {
            flow_ref: (flow_ref > 0.0 && flow_ref.is_finite()).then_some(flow_ref),
            h_max: sc.h_max.max(1.25 * h_top),
            ..sc
        });
        self.draw_schematic(scene, dpr);
    }

    fn draw_schematic(&self, scene: Result<SchematicScene, aeropad_charts::ChartError>, dpr: f64) {
        let canvas = &self.ui.lab.schematic;
        let scene = scene.map(|sc| SchematicScene {
            dark: self.dark,
            scale: dpr,
            ..sc
        });
        let result = scene.and_then(|sc| {
            let root = canvas_root(canvas, dpr).ok_or(aeropad_charts::ChartError::NoSamples)?;
            aeropad_charts::draw_schematic(&root, &sc).map(|_| ())
        });
        if let Err(e) = result {
            canvas_message(canvas, &format!("Schematic: {e}"), self.dark, dpr);
        }
    }
}

/// `p` with every valve-only parameter at its default: two configurations with equal
/// results have the same passive pad (orifices fed straight from Ps).
fn passive_pad_params(p: &Params) -> Params {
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
