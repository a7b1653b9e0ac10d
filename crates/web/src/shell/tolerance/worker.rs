//! The tolerance worker's DOM side: the same wasm as the page, started from the same
//! loader as the model, map and fit workers
//! ([`crate::shell::worker::link::worker_url`]) under the name [`TOL_WORKER_NAME`]; its
//! events → [`TolMsg`]s tagged with its start number. Cancelling a study terminates it.

use crate::core::msg::Msg;
use crate::core::tolerance::{TolMsg, TOL_WORKER_NAME};
use crate::shell::dom::{listen, JsResult};
use crate::shell::send::Sender;
use aeropad_worker::js::{from_js, to_js, transferables};
use aeropad_worker::protocol::{FromWorker, ToWorker};
use aeropad_worker::toljob::TolRequest;
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;
use web_sys::{ErrorEvent, MessageEvent, Worker, WorkerOptions, WorkerType};

/// The tolerance worker, if one runs.
#[derive(Debug, Default)]
pub struct TolLink {
    worker: Option<Worker>,
}

impl TolLink {
    /// Terminate the running worker, if any, and start one as number `gen`.
    pub fn spawn(&mut self, gen: u32, d: &Sender) -> JsResult<()> {
        self.terminate();
        let opts = WorkerOptions::new();
        opts.set_type(WorkerType::Module);
        opts.set_name(TOL_WORKER_NAME);
        let worker = Worker::new_with_options(&crate::shell::worker::link::worker_url(), &opts)?;
        let d1 = d.clone();
        listen(&worker, "message", move |ev: MessageEvent| {
            d1.send(Msg::Tolerance(match from_js::<FromWorker>(ev.data()) {
                Ok(msg) => TolMsg::Worker {
                    gen,
                    msg: Box::new(msg),
                },
                Err(e) => TolMsg::Lost {
                    gen,
                    why: e.to_string(),
                },
            }));
        })?;
        let d2 = d.clone();
        listen(&worker, "error", move |ev: web_sys::Event| {
            ev.prevent_default();
            let why = ev
                .dyn_ref::<ErrorEvent>()
                .map(|e| e.message())
                .filter(|m| !m.is_empty())
                .unwrap_or_else(|| "it could not be loaded or started".into());
            d2.send(Msg::Tolerance(TolMsg::Lost { gen, why }));
        })?;
        self.worker = Some(worker);
        Ok(())
    }

    /// Terminate the worker (its pending events are ignored by their number).
    pub fn terminate(&mut self) {
        if let Some(w) = self.worker.take() {
            w.terminate();
        }
    }

    /// Post a study.
    pub fn post(&self, req: TolRequest) -> JsResult<()> {
        let w = self
            .worker
            .as_ref()
            .ok_or_else(|| JsValue::from_str("no tolerance worker is running"))?;
        let value =
            to_js(&ToWorker::Tolerance(req)).map_err(|e| JsValue::from_str(&e.to_string()))?;
        w.post_message_with_transfer(&value, &transferables(&value))
    }
}
