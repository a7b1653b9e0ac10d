//! The worker link's DOM side: spawn worker number `gen` (under the test-fault name
//! when asked), turn its events into [`Msg`]s tagged with `gen`, post, terminate.
//! What to send and when (Ready before work, newest only, watchdog, restart) is
//! decided in [`crate::core::update`].

use crate::core::msg::{Loss, Msg, WorkerMsg};
use crate::shell::dom::{listen, JsResult};
use crate::shell::send::Sender;
use aeropad_worker::js::{from_js, to_js, transferables};
use aeropad_worker::protocol::{FromWorker, ToWorker, TEST_FAULTS_WORKER_NAME, WORKER_NAME};
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;
use web_sys::{ErrorEvent, MessageEvent, Worker, WorkerOptions, WorkerType};

/// The worker script (`web/aeropad-worker_loader.js`, copied by Trunk): it instantiates
/// the page's own wasm, named in its query.
const WORKER_LOADER: &str = "./aeropad-worker_loader.js";

/// The URL a model or map worker is started from: the loader with the page's glue and
/// wasm (the hashed names Trunk wrote into the boot tag, as web/boot.js reads them) in
/// its query, `?js=…&wasm=…`. Without the boot tag (the single-file copy, whose boot
/// script hands this URL a worker of its own) the loader's bare URL.
pub fn worker_url() -> String {
    let tag = web_sys::window().and_then(|w| w.document()).and_then(|d| {
        d.query_selector("script[data-aeropad-js][data-aeropad-wasm]")
            .ok()
            .flatten()
    });
    let Some(tag) = tag else {
        return WORKER_LOADER.to_owned();
    };
    let attr = |name: &str| -> String {
        js_sys::encode_uri_component(&tag.get_attribute(name).unwrap_or_default()).into()
    };
    format!(
        "{WORKER_LOADER}?js={}&wasm={}",
        attr("data-aeropad-js"),
        attr("data-aeropad-wasm")
    )
}

/// The running worker, if any.
#[derive(Debug)]
pub struct Link {
    worker: Option<Worker>,
    /// Start workers under the name that makes them honour test faults.
    faults: bool,
}

impl Link {
    /// No worker yet; `faults`: the test hook asked for fault injection.
    pub fn new(faults: bool) -> Self {
        Link {
            worker: None,
            faults,
        }
    }

    /// Start worker number `gen` and listen to it. Number 1 is the worker web/boot.js
    /// started before the page's wasm, when there is one (not under the test-fault name).
    pub fn spawn(&mut self, gen: u32, d: &Sender) -> JsResult<()> {
        let early = EarlyWorker::take();
        let adopted = match early {
            Some(e) if gen == 1 && !self.faults => Some(e),
            Some(e) => {
                e.worker.terminate();
                None
            }
            None => None,
        };
        let worker = match &adopted {
            Some(e) => e.worker.clone(),
            None => {
                let opts = WorkerOptions::new();
                opts.set_type(WorkerType::Module);
                opts.set_name(if self.faults {
                    TEST_FAULTS_WORKER_NAME
                } else {
                    WORKER_NAME
                });
                Worker::new_with_options(&worker_url(), &opts)?
            }
        };
        wire(&worker, gen, d)?;
        if let Some(e) = adopted {
            e.replay()?;
        }
        self.worker = Some(worker);
        Ok(())
    }

    /// Terminate the worker (its pending events are ignored by their `gen`).
    pub fn terminate(&mut self) {
        if let Some(w) = self.worker.take() {
            w.terminate();
        }
    }

    /// Post a message to the worker.
    pub fn send(&self, msg: &ToWorker) -> JsResult<()> {
        let worker = self
            .worker
            .as_ref()
            .ok_or_else(|| JsValue::from_str("no model worker is running"))?;
        let value = to_js(msg).map_err(|e| JsValue::from_str(&e.to_string()))?;
        worker.post_message_with_transfer(&value, &transferables(&value))
    }
}

/// The worker web/boot.js started early (`window.aeropadEarlyWorker`), taken over.
struct EarlyWorker {
    worker: Worker,
    handle: JsValue,
}

impl EarlyWorker {
    /// Take it (at most once: boot.js forgets it), if boot.js started one.
    fn take() -> Option<EarlyWorker> {
        let handle = js_sys::Reflect::get(&js_sys::global(), &"aeropadEarlyWorker".into()).ok()?;
        // boot.js made it with `new Worker`; not `dyn_into`, whose `instanceof Worker`
        // fails when something (a test) wrapped `window.Worker`, which would leave
        // the taken worker running beside a second one.
        let worker: Worker = call(&handle, "take").ok()?.unchecked_into();
        Some(EarlyWorker { worker, handle })
    }

    /// Deliver what the worker said before the page listened (after [`wire`]).
    fn replay(&self) -> JsResult<()> {
        call(&self.handle, "replay").map(|_| ())
    }
}

/// Call method `name` of `obj` without arguments.
fn call(obj: &JsValue, name: &str) -> JsResult<JsValue> {
    let f: js_sys::Function = js_sys::Reflect::get(obj, &name.into())?.dyn_into()?;
    f.call0(obj)
}

/// Worker `gen`'s events as messages.
fn wire(worker: &Worker, gen: u32, d: &Sender) -> JsResult<()> {
    let d1 = d.clone();
    listen(worker, "message", move |ev: MessageEvent| {
        d1.send(match from_js::<FromWorker>(ev.data()) {
            Ok(msg) => Msg::Worker(WorkerMsg::Message {
                gen,
                msg: Box::new(msg),
            }),
            Err(e) => Msg::Worker(WorkerMsg::Unreadable {
                gen,
                what: e.to_string(),
            }),
        });
    })?;
    let d2 = d.clone();
    listen(worker, "messageerror", move |_: MessageEvent| {
        d2.send(Msg::Worker(WorkerMsg::Unreadable {
            gen,
            what: "a message from the model worker could not be received".into(),
        }));
    })?;
    let d3 = d.clone();
    // An uncaught exception in the worker (a wasm trap after a panic) is an ErrorEvent;
    // a worker script that cannot be loaded fires a plain Event.
    listen(worker, "error", move |ev: web_sys::Event| {
        ev.prevent_default();
        let message = ev
            .dyn_ref::<ErrorEvent>()
            .map(|e| e.message())
            .filter(|m| !m.is_empty());
        let loss = message.map_or(Loss::NotLoaded, Loss::Error);
        d3.send(Msg::Worker(WorkerMsg::Failed { gen, loss }));
    })?;
    Ok(())
}
