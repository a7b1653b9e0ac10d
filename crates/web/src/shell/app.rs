//! The running page: one [`Page`] (the [`Model`] plus its DOM handles) behind one
//! [`Dispatcher`]. Every listener, worker event and timer sends a [`Msg`]; the
//! dispatcher borrows the page once, runs [`update`] and applies the [`Effects`]
//! (worker, timers, URL, panels, canvases, frames). A message sent while another is
//! being handled (a DOM call that fires an event synchronously) waits in the queue
//! and is handled right after it.

use crate::core::effects::{Effects, Export};
use crate::core::model::Model;
use crate::core::msg::{Msg, WorkerMsg};
use crate::core::state::PageState;
use crate::core::update::{self, update_at, Env};
use crate::core::worker::schedule::{Watchdog, STARTUP_TIMEOUT_MS};
use crate::shell::charts::Painted;
use crate::shell::dom::{self, log_error, now_ms, JsResult};
use crate::shell::send::Sender;
use crate::shell::test_hook::TestHook;
use crate::shell::timing::{self, Frames};
use crate::shell::ui::Ui;
use crate::shell::worker::link::Link;
use crate::shell::{charts, classroom, export, view, wire};
use aeropad_worker::protocol::{Fault, ToWorker};
use std::cell::RefCell;
use std::collections::VecDeque;
use std::rc::Rc;
use wasm_bindgen::prelude::*;

/// The page: model and DOM handles.
pub struct Page {
    /// The elements.
    pub ui: Ui,
    /// The state.
    pub model: Model,
    link: Link,
    frames: Frames,
    pool: crate::shell::map::pool::Pool,
    map_ui: crate::shell::map::MapUi,
    painted: Painted,
    sender: Sender,
    fit: crate::shell::fit::FitShell,
    tol: crate::shell::tolerance::TolShell,
}

impl std::fmt::Debug for Page {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Page")
            .field("model", &self.model)
            .finish_non_exhaustive()
    }
}

#[derive(Default)]
struct Inner {
    page: RefCell<Option<Page>>,
    queue: RefCell<VecDeque<Msg>>,
}

/// Where messages go: cheap to clone, one per page.
#[derive(Clone, Default)]
pub struct Dispatcher(Rc<Inner>);

impl std::fmt::Debug for Dispatcher {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("Dispatcher")
    }
}

impl Dispatcher {
    /// A [`Sender`] to this dispatcher, for the shell's listeners, links and timers.
    fn sender(&self) -> Sender {
        let d = self.clone();
        Sender::new(move |msg| d.send(msg))
    }

    /// Run `f` with the page (`Err` before it is built), then handle what was sent
    /// meanwhile.
    fn with_page<T>(&self, f: impl FnOnce(&Page) -> JsResult<T>) -> JsResult<T> {
        let out = match self.0.page.try_borrow() {
            Ok(page) => match page.as_ref() {
                Some(page) => f(page),
                None => Err(JsValue::from_str("the page is not built")),
            },
            Err(_) => Err(JsValue::from_str("the page is busy")),
        };
        self.drain();
        out
    }

    /// Handle `msg` now, or right after the message being handled.
    pub fn send(&self, msg: Msg) {
        self.0.queue.borrow_mut().push_back(msg);
        self.drain();
    }

    /// Handle the queued messages in order, unless the page is borrowed (then its
    /// borrower drains them).
    fn drain(&self) {
        let Ok(mut page) = self.0.page.try_borrow_mut() else {
            return;
        };
        loop {
            let next = self.0.queue.borrow_mut().pop_front();
            let (Some(msg), Some(page)) = (next, page.as_mut()) else {
                break;
            };
            page.handle(msg);
        }
    }
}

/// Build the page and start the worker. Called once from `main`. The start comes in
/// two tasks (at 4× CPU it was one task of 120–220 ms, most of it compiling
/// the code it ran for the first time): this one shows the link's state, builds what
/// the page shows and sends the first request; the next adds the listeners.
pub fn start() -> JsResult<()> {
    console_error_panic_hook::set_once();
    let doc = dom::document()?;
    let ui = Ui::build(&doc)?;
    let window = dom::window()?;
    let search = window.location().search()?;
    let restored = PageState::from_query(crate::core::lessons::free_query(&search));
    let dark = window
        .match_media("(prefers-color-scheme: dark)")?
        .is_some_and(|m| m.matches());
    let hook = TestHook::read(&window);
    let model = Model::at_start(
        restored.state,
        dark,
        Watchdog::new(hook.answer_timeout_ms, STARTUP_TIMEOUT_MS),
        &ui.lab.duration.value(),
        window.navigator().hardware_concurrency(),
    );
    view::show_link_problems(&ui, &restored.problems, restored.unlisted)?;
    view::controls::show_state(&ui, &model, None);
    dom::set_text(&ui.status, "Starting the model worker…");
    let map_ui = crate::shell::map::MapUi::build(&doc)?;
    map_ui.show_state(&model);
    let fit = crate::shell::fit::FitShell::build(&doc)?;
    let tol = crate::shell::tolerance::TolShell::build(&doc)?;
    tol.show_state(&model);
    let d = Dispatcher::default();
    let s = d.sender();
    // The embed mode and the classroom's elements change the layout: in this task.
    classroom::install(&ui, &s, &model.state.to_query())?;
    let frames = Frames::new(&s);
    *d.0.page.borrow_mut() = Some(Page {
        ui,
        model,
        link: Link::new(hook.faults),
        frames,
        pool: crate::shell::map::pool::Pool::default(),
        map_ui,
        painted: Painted::default(),
        sender: s.clone(),
        fit,
        tol,
    });
    if hook.faults {
        install_fault_hooks(&s, &hook)?;
    }
    d.send(Msg::Start);
    lesson_from_url(&s, &search);
    timing::next_task(move || {
        if let Err(e) = listen_all(&d, &s) {
            show_start_failure(&e);
        }
    });
    Ok(())
}

/// The start's second task: every listener of the controls, charts, map and lessons.
fn listen_all(d: &Dispatcher, s: &Sender) -> JsResult<()> {
    d.with_page(|page| {
        wire::all(&page.ui, s)?;
        page.map_ui.wire(s)?;
        page.fit.wire(s)?;
        page.tol.wire(s)?;
        view::lesson::build(&page.ui.doc, s)
    })
}

/// A failure to start, logged and shown where the status line is.
pub fn show_start_failure(e: &JsValue) {
    log_error("the page could not start", e);
    if let Some(el) = dom::document()
        .ok()
        .and_then(|d| d.get_element_by_id("status"))
    {
        let what = e.as_string().unwrap_or_else(|| format!("{e:?}"));
        el.set_text_content(Some(&format!("The page could not start: {what}")));
    }
}

/// The lesson part of the page's URL: open its step, or say what is wrong.
fn lesson_from_url(d: &Sender, search: &str) {
    use crate::core::msg::LessonMsg;
    match aeropad_lessons::LessonLink::parse(search) {
        Ok(None) => {}
        Ok(Some(link)) => {
            if crate::core::lessons::presenter_in(search) {
                d.send(Msg::Lesson(LessonMsg::Presenter));
            }
            d.send(Msg::Lesson(LessonMsg::Open(link)));
        }
        Err(e) => d.send(Msg::Lesson(LessonMsg::LinkError(e.to_string()))),
    }
}

/// Give the test harness's hook object `panicWorker()` and `hangWorker(ms)` (only when
/// it asked for them with `faults: true`, see [`TestHook`]).
fn install_fault_hooks(d: &Sender, hook: &TestHook) -> JsResult<()> {
    let d1 = d.clone();
    let panic = Closure::<dyn FnMut()>::new(move || {
        d1.send(Msg::Worker(WorkerMsg::InjectFault(Fault::Panic)))
    });
    let d2 = d.clone();
    let hang = Closure::<dyn FnMut(f64)>::new(move |ms: f64| {
        // Saturating cast: NaN → 0, negative → 0, huge → u32::MAX (capped by the worker).
        d2.send(Msg::Worker(WorkerMsg::InjectFault(Fault::Hang {
            ms: ms as u32,
        })));
    });
    hook.define("panicWorker", panic.as_ref())?;
    hook.define("hangWorker", hang.as_ref())?;
    // The hooks live as long as the page.
    panic.forget();
    hang.forget();
    Ok(())
}

impl Page {
    fn handle(&mut self, msg: Msg) {
        let env = Env {
            now_ms: now_ms(),
            dpr: charts::device_pixel_ratio(),
        };
        let fx = update_at(&mut self.model, env, msg);
        let s = self.sender.clone();
        self.apply(fx, &s);
    }

    /// Apply the effects of one message, in [`Effects`]' field order.
    fn apply(&mut self, mut fx: Effects, d: &Sender) {
        self.pool.apply(std::mem::take(&mut fx.pool), d);
        if fx.terminate_worker {
            self.link.terminate();
        }
        if let Some(gen) = fx.spawn_worker {
            if let Err(e) = self.link.spawn(gen, d) {
                log_error("cannot start the model worker", &e);
                d.send(Msg::Worker(WorkerMsg::SpawnFailed(js_text(&e))));
            }
        }
        for msg in &fx.post {
            if let Err(e) = self.link.send(msg) {
                log_error("cannot post to the worker", &e);
                if let ToWorker::Solve(req) = msg {
                    d.send(Msg::Worker(WorkerMsg::PostFailed { id: req.id }));
                }
            }
        }
        for (wait, msg) in fx.timers {
            timing::after(d, wait, msg);
        }
        if let Some(query) = &fx.write_url {
            export::write_url(&classroom::state_changed(&self.ui.doc, query));
        }
        for r in &fx.render {
            view::render(&self.ui, &self.model, r, d);
        }
        let mut drawn = charts::draw(&self.ui, &self.model, fx.draw, &mut self.painted);
        self.fit.after_draw(&self.model, fx.draw);
        self.fit.apply(std::mem::take(&mut fx.fit), &self.model, d);
        self.tol.apply(std::mem::take(&mut fx.tol), &self.model, d);
        if fx.map_panel {
            self.map_ui.panels(&self.model);
        }
        if fx.draw.map {
            drawn.map = self.map_ui.draw(&self.model);
        }
        update::drawn::drawn(&mut self.model, drawn);
        classroom::after_draw(&self.ui, &self.model, &fx.draw);
        if fx.frame {
            self.frames.request();
        }
        match fx.export {
            Some(Export::CopyLink) => export::copy_link(&self.ui),
            Some(Export::Csv) => {
                if let Err(e) = export::csv(&self.ui, &self.model) {
                    log_error("CSV export failed", &e);
                }
            }
            Some(Export::Png(n)) => export::png(&self.ui, n),
            None => {}
        }
        classroom::apply(&self.ui, &self.model, &fx.classroom);
    }
}

/// A JS exception as text.
fn js_text(e: &JsValue) -> String {
    e.as_string().unwrap_or_else(|| format!("{e:?}"))
}
