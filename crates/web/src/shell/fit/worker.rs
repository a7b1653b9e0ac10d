//! The fit worker: a [`JobLink`] under the name [`FIT_WORKER_NAME`], whose events are
//! [`FitMsg`]s tagged with its start number. Cancelling a fit terminates it.

use crate::core::fit::{FitMsg, FIT_WORKER_NAME};
use crate::core::msg::Msg;
use crate::shell::dom::JsResult;
use crate::shell::send::Sender;
use crate::shell::worker::job::{Heard, JobLink};
use aeropad_worker::fitjob::FitRequest;
use aeropad_worker::protocol::ToWorker;

/// The fit worker, if one runs.
#[derive(Debug, Default)]
pub struct FitLink(JobLink);

impl FitLink {
    /// Terminate the running worker, if any, and start one as number `gen`.
    pub fn spawn(&mut self, gen: u32, d: &Sender) -> JsResult<()> {
        self.0.spawn(FIT_WORKER_NAME, gen, d, fit_msg)
    }

    /// Terminate the worker (its pending events are ignored by their number).
    pub fn terminate(&mut self) {
        self.0.terminate();
    }

    /// Post a fit request.
    pub fn post(&self, req: FitRequest) -> JsResult<()> {
        self.0.post(&ToWorker::Fit(req))
    }
}

fn fit_msg(gen: u32, heard: Heard) -> Msg {
    Msg::Fit(match heard {
        Ok(msg) => FitMsg::Worker { gen, msg },
        Err(why) => FitMsg::Lost { gen, why },
    })
}
