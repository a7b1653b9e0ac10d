//! The page's one requestAnimationFrame helper (at most one frame pending; the frame
//! becomes [`ChartMsg::Frame`]) and its one timer helper (a timeout becomes a message).

use crate::core::msg::{ChartMsg, Msg};
use crate::shell::dom::{self, log_error};
use crate::shell::send::Sender;
use std::cell::Cell;
use std::rc::Rc;
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;

/// The animation-frame request: one callback for the page's lifetime, one frame at most.
#[allow(missing_debug_implementations)] // holds a JS closure
pub struct Frames {
    pending: Rc<Cell<bool>>,
    callback: Closure<dyn FnMut(f64)>,
}

impl Frames {
    /// The frame callback sends [`ChartMsg::Frame`] to `d`.
    pub fn new(d: &Sender) -> Self {
        let pending = Rc::new(Cell::new(false));
        let (p, d) = (pending.clone(), d.clone());
        let callback = Closure::<dyn FnMut(f64)>::new(move |ts: f64| {
            p.set(false);
            d.send(Msg::Chart(ChartMsg::Frame(ts)));
        });
        Frames { pending, callback }
    }

    /// Ask for the next animation frame (nothing when one is pending).
    pub fn request(&self) {
        if self.pending.get() {
            return;
        }
        let asked = dom::window()
            .and_then(|w| w.request_animation_frame(self.callback.as_ref().unchecked_ref()));
        match asked {
            Ok(_) => self.pending.set(true),
            Err(e) => log_error("cannot request an animation frame", &e),
        }
    }
}

/// Send `msg` to `d` after `wait_ms` (a one-shot timeout).
pub fn after(d: &Sender, wait_ms: f64, msg: Msg) {
    let d = d.clone();
    let cb = Closure::once_into_js(move || d.send(msg));
    let wait = wait_ms.clamp(0.0, f64::from(i32::MAX)) as i32;
    let set = dom::window().and_then(|w| {
        w.set_timeout_with_callback_and_timeout_and_arguments_0(cb.unchecked_ref(), wait)
    });
    if let Err(e) = set {
        log_error("cannot start a timer", &e);
    }
}

/// Run `f` in a task of its own, after the tasks already queued (a zero timeout): the
/// page's start in parts (no task of the start is a long one).
pub fn next_task(f: impl FnOnce() + 'static) {
    let cb = Closure::once_into_js(f);
    let set = dom::window().and_then(|w| {
        w.set_timeout_with_callback_and_timeout_and_arguments_0(cb.unchecked_ref(), 0)
    });
    if let Err(e) = set {
        log_error("cannot start a timer", &e);
    }
}
