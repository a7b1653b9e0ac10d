//! A worker of its own for one long job (a fit, a tolerance study): the same wasm as
//! the page, started from the model worker's loader ([`super::link::worker_url`]) under
//! the job's name, so the curves' worker is never kept waiting. Its answers and its
//! failures become one [`Msg`] each through the job's `to_msg`, tagged with the start
//! number `gen` (the events of a worker since replaced are told apart by it).
//! Cancelling a job terminates its worker.

use crate::core::msg::Msg;
use crate::shell::dom::{listen, JsResult};
use crate::shell::send::Sender;
use aeropad_worker::js::{from_js, to_js, transferables};
use aeropad_worker::protocol::{FromWorker, ToWorker};
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;
use web_sys::{ErrorEvent, MessageEvent, Worker, WorkerOptions, WorkerType};

/// What a job's worker said: an answer, or why it is lost (a message that would not
/// decode, an `error` event).
pub type Heard = Result<Box<FromWorker>, String>;

/// A job's worker, if one runs.
#[derive(Debug, Default)]
pub struct JobLink {
    worker: Option<Worker>,
    name: &'static str,
}

impl JobLink {
    /// Terminate the running worker, if any, and start one named `name` as number `gen`.
    pub fn spawn(
        &mut self,
        name: &'static str,
        gen: u32,
        d: &Sender,
        to_msg: fn(u32, Heard) -> Msg,
    ) -> JsResult<()> {
        self.terminate();
        let opts = WorkerOptions::new();
        opts.set_type(WorkerType::Module);
        opts.set_name(name);
        let worker = Worker::new_with_options(&super::link::worker_url(), &opts)?;
        let d1 = d.clone();
        listen(&worker, "message", move |ev: MessageEvent| {
            let heard = from_js::<FromWorker>(ev.data())
                .map(Box::new)
                .map_err(|e| e.to_string());
            d1.send(to_msg(gen, heard));
        })?;
        let d2 = d.clone();
        listen(&worker, "error", move |ev: web_sys::Event| {
            ev.prevent_default();
            let why = ev
                .dyn_ref::<ErrorEvent>()
                .map(|e| e.message())
                .filter(|m| !m.is_empty())
                .unwrap_or_else(|| "it could not be loaded or started".into());
            d2.send(to_msg(gen, Err(why)));
        })?;
        self.worker = Some(worker);
        self.name = name;
        Ok(())
    }

    /// Terminate the worker (its pending events are ignored by their number).
    pub fn terminate(&mut self) {
        if let Some(w) = self.worker.take() {
            w.terminate();
        }
    }

    /// Post `msg` to the running worker.
    pub fn post(&self, msg: &ToWorker) -> JsResult<()> {
        let w = self
            .worker
            .as_ref()
            .ok_or_else(|| JsValue::from_str(&format!("no {} worker is running", self.name)))?;
        let value = to_js(msg).map_err(|e| JsValue::from_str(&e.to_string()))?;
        w.post_message_with_transfer(&value, &transferables(&value))
    }
}
