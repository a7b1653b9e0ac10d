//! The worker link's logic: request planning, answers (newest only), `Ready` before
//! work, the watchdog and the restart after a loss.

pub mod accept;
pub mod job;
pub mod request;
pub mod schedule;

use crate::core::effects::{Effects, Render};
use crate::core::film::update::{on_field, post_field};
use crate::core::fmt::{sig, MAX_DIGITS};
use crate::core::model::Model;
use crate::core::msg::{Loss, WorkerMsg};
use crate::core::state::unit_suffix;
use crate::core::update::redraw::{describe, draw_steady};
use crate::core::update::timer::arm_settle;
use crate::core::worker::schedule::{Awaited, Recovery, Verdict, MAX_LOSSES_IN_A_ROW};
use accept::accept;
use aeropad_worker::protocol::{
    Curves, Fault, FromWorker, ToWorker, WorkerError, PROTOCOL_VERSION,
};
use request::{arm_watchdog, post, request, start_worker};

/// Worker events, timers and test faults.
pub(crate) fn worker(m: &mut Model, msg: WorkerMsg, fx: &mut Effects) {
    let current = |gen: u32, m: &Model| gen == m.worker_gen && m.worker_alive;
    match msg {
        // The events of a replaced (terminated) worker are ignored.
        WorkerMsg::Message { gen, msg } => {
            if current(gen, m) {
                on_message(m, fx, *msg);
            }
        }
        WorkerMsg::Unreadable { gen, what } => {
            if current(gen, m) {
                unreadable(m, fx, &what);
            }
        }
        WorkerMsg::Failed { gen, loss } => {
            if current(gen, m) {
                lost(m, fx, loss);
            }
        }
        WorkerMsg::WatchdogDue { fire_at } => {
            if m.watchdog_timer_at == Some(fire_at) {
                m.watchdog_timer_at = None;
            }
            match m.watchdog.overdue(m.now_ms) {
                // The deadline moved (a newer post): wait for the new one.
                None => arm_watchdog(m, fx),
                Some(Awaited::Ready) => lost(m, fx, Loss::NoReady(m.watchdog.startup_ms)),
                Some(Awaited::Answer(id)) => {
                    lost(m, fx, Loss::NoAnswer(id, m.watchdog.budget_ms()));
                }
            }
        }
        WorkerMsg::Settled => {
            m.settle.fired(m.now_ms);
            if m.settle
                .wait_ms(m.now_ms, crate::core::worker::schedule::SETTLE_MS)
                .is_none()
            {
                describe(m, fx); // the drag has paused, not only this timer
            }
            follow_up(m, fx);
            post_field(m, fx);
            fx.render(Render::Busy);
        }
        WorkerMsg::SpawnFailed(why) => {
            m.worker_alive = false;
            let what = m.loss_notice.as_ref().map_or_else(
                || format!("The model worker could not be started ({why})."),
                |(w, _)| w.clone(),
            );
            let text = format!("{what} It could not be restarted: reload the page.");
            fx.render(Render::WorkerAlert(Some(text)));
        }
        WorkerMsg::PostFailed { id } => {
            // Nothing is in flight after all.
            m.watchdog.satisfied();
            let (_, next) = m.scheduler.on_answer(Some(id));
            if let Some(next) = next {
                post(m, fx, next);
            }
            fx.render(Render::Busy);
        }
        WorkerMsg::InjectFault(fault) => {
            fx.post.push(ToWorker::Fault(fault));
            if matches!(fault, Fault::Hang { .. }) {
                // A request behind the hang, so that the watchdog has an answer to wait for.
                request(m, fx);
            }
        }
    }
}

/// The worker panicked, failed or timed out: terminate it, say so, and start a new
/// one that gets the newest request (see [`crate::core::worker::schedule::Scheduler::on_worker_lost`]).
fn lost(m: &mut Model, fx: &mut Effects, loss: Loss) {
    fx.terminate_worker = true;
    m.worker_alive = false;
    m.watchdog.satisfied();
    let recovery = m.scheduler.on_worker_lost();
    m.field.on_worker_lost();
    show_loss(m, fx, &loss, &recovery);
    fx.render(Render::Busy);
    if recovery.restart {
        start_worker(m, fx);
    }
}

fn show_loss(m: &mut Model, fx: &mut Effects, loss: &Loss, recovery: &Recovery) {
    let what = loss.describe();
    let text = if !recovery.restart {
        format!(
            "{what} It failed {MAX_LOSSES_IN_A_ROW} times in a row and is not restarted again: reload the page."
        )
    } else if recovery.dropped.is_some() {
        format!(
            "{what} It was restarted; the current configuration stopped it twice and is \
             not sent again: change a parameter."
        )
    } else if recovery.resend.is_some() {
        format!("{what} Restarting it and computing the curves again…")
    } else {
        format!("{what} Restarting it…")
    };
    fx.render(Render::WorkerAlert(Some(text)));
    m.loss_notice = Some((what, m.scheduler.newest_id()));
    let status = if recovery.restart {
        "Restarting the model worker…"
    } else {
        "The model worker is not running."
    };
    fx.render(Render::Status(status.into()));
}

/// Something arrived from the worker that is not a protocol message.
fn unreadable(m: &mut Model, fx: &mut Effects, what: &str) {
    m.watchdog.satisfied();
    let text = format!("Unreadable answer from the model worker: {what}");
    fx.render(Render::WorkerAlert(Some(text)));
    answered(m, fx, None);
    fx.render(Render::Busy);
}

/// An answer (or an unreadable message) ended the request in flight: post the next
/// one first (the worker computes while the page draws). Returns the verdict.
fn answered(m: &mut Model, fx: &mut Effects, id: Option<u64>) -> Verdict {
    let (verdict, next) = m.scheduler.on_answer(id);
    if let Some(next) = next {
        post(m, fx, next);
    }
    verdict
}

fn on_message(m: &mut Model, fx: &mut Effects, msg: FromWorker) {
    match msg {
        FromWorker::Ready { protocol } => {
            m.watchdog.satisfied();
            if protocol != PROTOCOL_VERSION {
                let text = format!(
                    "The model worker speaks protocol {protocol}, this page {PROTOCOL_VERSION}: reload the page."
                );
                fx.render(Render::WorkerAlert(Some(text)));
                return;
            }
            fx.render(Render::Status("Computing…".into()));
            crate::core::lessons::update::on_ready(m, fx);
            if let Some(req) = m.scheduler.on_ready() {
                post(m, fx, req);
            }
        }
        FromWorker::Done { id, curves } => {
            m.watchdog.satisfied();
            if answered(m, fx, Some(id)) == Verdict::Newest {
                done(m, fx, id, curves);
            }
        }
        FromWorker::Failed {
            id: Some(id),
            error,
        } if m.lesson.pending == Some(id) => {
            return crate::core::lessons::update::failed(m, fx, &error);
        }
        FromWorker::Failed { id, error } => {
            m.watchdog.satisfied();
            if answered(m, fx, id) == Verdict::Newest {
                show_failure(fx, &error);
            }
        }
        // Not watched: the field is posted only when no curve request is out.
        FromWorker::Field { id, result, ms } => on_field(m, fx, id, result, ms),
        // The worker traps right after reporting its panic: replace it.
        FromWorker::Panicked { message } => return lost(m, fx, Loss::Panicked(message)),
        FromWorker::Lesson { id, answer } => {
            return crate::core::lessons::update::answered(m, fx, id, answer)
        }
        // Pool answers go to update::map, fit and tolerance answers to their own rooms:
        // never to this worker.
        FromWorker::Map(_) | FromWorker::Fit(_) | FromWorker::Tolerance(_) => {}
    }
    post_field(m, fx);
    fx.render(Render::Busy);
}

/// The newest answer: draw it; when it came without its lab (asked for during a drag),
/// ask for the complete state once nothing else is queued and the drag has paused.
fn done(m: &mut Model, fx: &mut Effects, id: u64, curves: Curves) {
    show_recovered(m, fx, id);
    accept(m, fx, curves);
    draw_steady(m, fx, true);
    follow_up(m, fx);
}

/// Ask for the lab the drawn curves came without, when the worker is idle and the
/// curves have stood still [`crate::core::worker::schedule::SETTLE_MS`] (else arm the pause timer).
fn follow_up(m: &mut Model, fx: &mut Effects) {
    if !m.lab_missing || m.busy() {
        return;
    }
    match m
        .settle
        .wait_ms(m.now_ms, crate::core::worker::schedule::SETTLE_MS)
    {
        Some(wait) => arm_settle(m, fx, wait),
        None => request(m, fx),
    }
}

/// The newest answer (`id`) is about to be drawn: clear the worker alert, or, right
/// after a restart, say that the worker was restarted and the charts redrawn.
fn show_recovered(m: &mut Model, fx: &mut Effects, id: u64) {
    match &m.loss_notice {
        Some((what, newest_at_loss)) if id <= *newest_at_loss => {
            let text = format!("{what} It was restarted and the charts redrawn.");
            fx.render(Render::WorkerAlert(Some(text)));
        }
        _ => {
            m.loss_notice = None;
            fx.render(Render::WorkerAlert(None));
        }
    }
}

fn show_failure(fx: &mut Effects, error: &WorkerError) {
    let mut text = format!("Cannot compute this configuration: {}", error.message);
    if let Some(k) = error.key.as_deref().and_then(aeropad_model::params::key) {
        text.push_str(&format!(
            " (parameter {}, default {}{}).",
            k.key,
            sig(k.default_display(), MAX_DIGITS),
            unit_suffix(k.unit)
        ));
    }
    fx.render(Render::WorkerAlert(Some(text)));
    fx.render(Render::Status(
        "The last change could not be computed; the charts show the previous result.".into(),
    ));
}
