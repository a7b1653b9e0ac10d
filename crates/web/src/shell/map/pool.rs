//! The pool of map workers' DOM side: the same wasm as the page and the model worker, one
//! `Worker` per member, each member's events → [`MapMsg`] tagged with (member, start
//! number). What each member computes is decided in [`crate::core::map`].

use crate::core::map::{MapMsg, PoolFx};
use crate::core::msg::Msg;
use crate::shell::dom::{listen, log_error, JsResult};
use crate::shell::send::Sender;
use aeropad_worker::js::{from_js, to_js, transferables};
use aeropad_worker::protocol::{FromWorker, ToWorker};
use wasm_bindgen::prelude::*;
use web_sys::{MessageEvent, Worker, WorkerOptions, WorkerType};

/// The start of a map worker's name (`WorkerOptions.name`): `aeropad-map-<member>`.
pub const MEMBER_NAME_PREFIX: &str = "aeropad-map-";

/// The members' workers.
#[derive(Debug, Default)]
pub struct Pool {
    workers: Vec<Option<(u32, Worker)>>,
}

impl Pool {
    /// Apply the pool effects in order.
    pub fn apply(&mut self, fx: Vec<PoolFx>, d: &Sender) {
        for e in fx {
            match e {
                PoolFx::Spawn { member, gen } => {
                    if let Err(e) = self.spawn(member, gen, d) {
                        log_error("cannot start a map worker", &e);
                    }
                }
                PoolFx::Post { member, job } => {
                    let sent = self.post(member, &ToWorker::Map(*job));
                    if let Err(e) = sent {
                        log_error("cannot post to a map worker", &e);
                        if let Some(Some((gen, _))) = self.workers.get(member) {
                            d.send(Msg::Map(MapMsg::Lost { member, gen: *gen }));
                        }
                    }
                }
            }
        }
    }

    fn spawn(&mut self, member: usize, gen: u32, d: &Sender) -> JsResult<()> {
        if self.workers.len() <= member {
            self.workers.resize(member + 1, None);
        }
        if let Some((_, old)) = self.workers[member].take() {
            old.terminate();
        }
        let opts = WorkerOptions::new();
        opts.set_type(WorkerType::Module);
        opts.set_name(&format!("{MEMBER_NAME_PREFIX}{member}"));
        let worker = Worker::new_with_options(&crate::shell::worker::link::worker_url(), &opts)?;
        let d1 = d.clone();
        listen(&worker, "message", move |ev: MessageEvent| {
            d1.send(Msg::Map(match from_js::<FromWorker>(ev.data()) {
                Ok(msg) => MapMsg::Worker {
                    member,
                    gen,
                    msg: Box::new(msg),
                },
                Err(_) => MapMsg::Lost { member, gen },
            }));
        })?;
        let d2 = d.clone();
        listen(&worker, "error", move |ev: web_sys::Event| {
            ev.prevent_default();
            d2.send(Msg::Map(MapMsg::Lost { member, gen }));
        })?;
        self.workers[member] = Some((gen, worker));
        Ok(())
    }

    fn post(&self, member: usize, msg: &ToWorker) -> JsResult<()> {
        let w = self
            .workers
            .get(member)
            .and_then(Option::as_ref)
            .map(|(_, w)| w)
            .ok_or_else(|| JsValue::from_str("no such map worker"))?;
        let value = to_js(msg).map_err(|e| JsValue::from_str(&e.to_string()))?;
        w.post_message_with_transfer(&value, &transferables(&value))
    }

    /// Terminate member `member` (test hook: a crashed member).
    pub fn kill(&mut self, member: usize) -> bool {
        match self.workers.get_mut(member).and_then(Option::take) {
            Some((_, w)) => {
                w.terminate();
                true
            }
            None => false,
        }
    }
}
