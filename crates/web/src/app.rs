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

use crate::dom::{self, listen, log_error, now_ms, set_text, JsResult};
use crate::fmt::sig;
use crate::pick;
use crate::schedule::{Awaited, Recovery, Scheduler, Verdict, Watchdog, STARTUP_TIMEOUT_MS};
use crate::state::{check_field, unit_suffix, LinkProblem, PageState};
use crate::test_hook::TestHook;
use crate::ui::{Ui, CHARTS};
use aeropad_charts::{ChartKind, Layout, Scene, Series};
use aeropad_model::params::{Params, KEYS};
use aeropad_model::presets;
use aeropad_model::query::format_number;
use aeropad_model::steady::{CurvePoint, Zone};
use aeropad_worker::js::{from_js, to_js};
use aeropad_worker::protocol::{
    same_configuration, Curves, Fault, FromWorker, SolveRequest, ToWorker, WorkerError,
    PROTOCOL_VERSION, TEST_FAULTS_WORKER_NAME, WORKER_NAME,
};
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

type Shared = Rc<RefCell<App>>;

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
    let on_resize = Closure::<dyn FnMut()>::new(move || App::schedule_frame(&a));
    let observer = web_sys::ResizeObserver::new(on_resize.as_ref().unchecked_ref())?;
    on_resize.forget();
    for canvas in &app.borrow().ui.canvases {
        if let Some(parent) = canvas.parent_element() {
            observer.observe(&parent);
        }
    }
    // devicePixelRatio changes (zoom, moving to another screen) fire `resize`.
    let a = app.clone();
    listen(&window, "resize", move |_: web_sys::Event| {
        App::schedule_frame(&a)
    })?;
    if let Some(mq) = window.match_media("(prefers-color-scheme: dark)")? {
        let a = app.clone();
        let m = mq.clone();
        listen(&mq, "change", move |_: web_sys::Event| {
            a.borrow_mut().dark = m.matches();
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
    fn set_state(&mut self, state: PageState) {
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
    }

    // -----------------------------------------------------------------------------
    // Worker

    /// Ask for the curves of the current state (coalesced).
    fn request(&mut self) {
        let state = self.state.clone();
        let req = self.scheduler.submit(|id| SolveRequest {
            family: state.family(),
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
        let picked_h = self.picked_point().map(|p| p.h);
        let old_series = self.picked.map(|p| p.series);
        let mut series: Vec<Series> = Vec::with_capacity(curves.family.len() + 1);
        let has_primary_member = curves.family.iter().any(|m| m.primary);
        for (i, m) in curves.family.into_iter().enumerate() {
            series.push(Series {
                label: m.label,
                color: i,
                curve: m.curve,
                primary: m.primary,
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
        let scene = Scene {
            series,
            passive: curves.passive,
            ..Scene::default()
        };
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
        self.render_seq += 1;
        let _ = self
            .ui
            .body
            .set_attribute("data-render-seq", &self.render_seq.to_string());
        let draw_ms = now_ms() - t0;
        set_text(
            &self.ui.status,
            &format!(
                "Model worker: {} ms for {} points · charts drawn in {} ms",
                sig(self.last_worker_ms, 3),
                self.last_points,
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
    let backend = CanvasBackend::with_canvas_object(canvas.clone())?;
    let root = backend.into_drawing_area();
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
