//! The tolerance worker: a [`JobLink`] under the name [`TOL_WORKER_NAME`], whose events
//! are [`TolMsg`]s tagged with its start number. Cancelling a study terminates it.

use crate::core::msg::Msg;
use crate::core::tolerance::{TolMsg, TOL_WORKER_NAME};
use crate::shell::dom::JsResult;
use crate::shell::send::Sender;
use crate::shell::worker::job::{Heard, JobLink};
use aeropad_worker::protocol::ToWorker;
use aeropad_worker::toljob::TolRequest;

/// The tolerance worker, if one runs.
#[derive(Debug, Default)]
pub struct TolLink(JobLink);

impl TolLink {
    /// Terminate the running worker, if any, and start one as number `gen`.
    pub fn spawn(&mut self, gen: u32, d: &Sender) -> JsResult<()> {
        self.0.spawn(TOL_WORKER_NAME, gen, d, tol_msg)
    }

    /// Terminate the worker (its pending events are ignored by their number).
    pub fn terminate(&mut self) {
        self.0.terminate();
    }

    /// Post a study.
    pub fn post(&self, req: TolRequest) -> JsResult<()> {
        self.0.post(&ToWorker::Tolerance(req))
    }
}

fn tol_msg(gen: u32, heard: Heard) -> Msg {
    Msg::Tolerance(match heard {
        Ok(msg) => TolMsg::Worker { gen, msg },
        Err(why) => TolMsg::Lost { gen, why },
    })
}
