//! The one timer helper: a message after a wait, one timer at a time per [`Settle`].

use crate::core::effects::Effects;
use crate::core::model::Model;
use crate::core::msg::{Msg, WorkerMsg};
use crate::core::worker::schedule::Settle;

/// Send `msg` after `wait` ms from `now`, unless `timer` has one armed that fires as
/// early or earlier ([`Settle::arm`]): the one timer helper of the address bar and of
/// the drag pause ([`arm_settle`]).
pub fn arm_timer(fx: &mut Effects, timer: &mut Settle, now: f64, wait: f64, msg: Msg) {
    if timer.arm(now, wait) {
        fx.timers.push((wait, msg));
    }
}

/// Send [`WorkerMsg::Settled`] after `wait` ms (one timer at a time): the drag pause.
pub fn arm_settle(m: &mut Model, fx: &mut Effects, wait: f64) {
    arm_timer(
        fx,
        &mut m.settle,
        m.now_ms,
        wait,
        Msg::Worker(WorkerMsg::Settled),
    );
}
