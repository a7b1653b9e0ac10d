//! The worker's start (wasm32 only): the site has one wasm module for the page and its
//! workers (the code both need is downloaded once), and its start function
//! calls [`run`] when it finds no `window`, that is, inside a worker started from
//! `aeropad-worker_loader.js`. [`run`] installs a panic hook that reports
//! [`FromWorker::Panicked`] to the page, answers every message with
//! [`crate::js::answer`], then announces [`FromWorker::Ready`].

use crate::compute::Config;
use crate::js::{answer, encode_answer, transferables};
use crate::protocol::{FromWorker, PROTOCOL_VERSION};
use wasm_bindgen::prelude::*;
use web_sys::{DedicatedWorkerGlobalScope, MessageEvent};

/// What the site's module runs in the worker so that the page finds its code compiled
/// (`aeropad_web::rehearsal`; the page and its workers share one module's code).
#[derive(Debug, Clone, Copy)]
pub struct Rehearsals {
    /// Called once, with the worker's name, just after it has posted
    /// [`FromWorker::Ready`] and before it handles any message: the page's start.
    pub after_ready: fn(&str),
    /// Called once, with this worker's first encoded [`FromWorker::Done`], just before
    /// that answer is posted: the page's handling of it.
    pub before_first_done: fn(&JsValue),
}

/// Serve the page from this worker: its name (`WorkerOptions.name`) selects the
/// [`Config`]; the `onmessage` handler lives as long as the worker; `rehearsals` run
/// the page's code here first ([`Rehearsals`]).
pub fn run(rehearsals: Rehearsals) {
    // A panic aborts (panic = "abort": the wasm traps right after the hook). Log it to
    // the worker's console and tell the page, which restarts the worker.
    std::panic::set_hook(Box::new(|info| {
        console_error_panic_hook::hook(info);
        let scope: DedicatedWorkerGlobalScope = js_sys::global().unchecked_into();
        let report = encode_answer(&FromWorker::panicked(&info.to_string()));
        // Nothing more can be done if this fails: the page still sees the `error` event.
        let _ = scope.post_message(&report);
    }));
    let scope: DedicatedWorkerGlobalScope = js_sys::global().unchecked_into();
    let config = Config::from_worker_name(&scope.name());
    let perf = scope.performance();
    let clock = move || perf.as_ref().map_or_else(js_sys::Date::now, |p| p.now());
    let reply_scope = scope.clone();
    let mut first_done = Some(rehearsals.before_first_done);
    let on_message = Closure::<dyn FnMut(MessageEvent)>::new(move |ev: MessageEvent| {
        let Some(reply) = answer(ev.data(), config, &clock) else {
            return;
        };
        let done = matches!(reply, FromWorker::Done { .. });
        let encoded = encode_answer(&reply);
        if done {
            if let Some(hook) = first_done.take() {
                hook(&encoded);
            }
        }
        // The answer's bytes are moved, not copied (protocol version 12).
        let transfer = transferables(&encoded);
        if let Err(e) = reply_scope.post_message_with_transfer(&encoded, &transfer) {
            web_sys::console::error_2(&"aeropad-worker: postMessage failed".into(), &e);
        }
    });
    scope.set_onmessage(Some(on_message.as_ref().unchecked_ref()));
    // The handler lives as long as the worker.
    on_message.forget();
    let ready = FromWorker::Ready {
        protocol: PROTOCOL_VERSION,
    };
    if let Err(e) = scope.post_message(&encode_answer(&ready)) {
        web_sys::console::error_2(&"aeropad-worker: cannot announce readiness".into(), &e);
    }
    (rehearsals.after_ready)(&scope.name());
}
