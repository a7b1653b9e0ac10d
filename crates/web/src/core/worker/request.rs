//! Requests to the model worker: the curves of the current state (coalesced, the
//! heavy lab after a drag pauses), each post watched by the watchdog, and the start of
//! a worker.

use crate::core::effects::{Effects, Render};
use crate::core::model::{passive_pad_params, Model};
use crate::core::msg::{Msg, WorkerMsg};
use crate::core::update::url::url_changed;
use crate::core::worker::schedule::answer_budget_ms;
use aeropad_worker::protocol::{LabRequest, SolveRequest, ToWorker};

/// The state changed: ask for its curves and keep the address bar current.
pub fn state_changed(m: &mut Model, fx: &mut Effects) {
    request(m, fx);
    url_changed(m, fx);
}

/// Start the first worker, show the pins and ask for the first curves.
pub fn start(m: &mut Model, fx: &mut Effects) {
    start_worker(m, fx);
    fx.render(Render::Pins);
    request(m, fx);
}

/// Ask for the curves of the current state (coalesced).
pub fn request(m: &mut Model, fx: &mut Effects) {
    let state = &m.state;
    let lab = LabRequest {
        load_n: state.load_n,
        step_n: state.step(),
        duration_s: m.duration_s,
        ..LabRequest::default()
    };
    let tune = m.tune_next.take();
    let mut family = state.family();
    family.extend(state.pin_members());
    // Curves first: when the curves change, ask for them alone (a few ms) and draw
    // them; the lab (transient, stability, K(ω): the heavy part) follows in a second
    // request once the worker is idle. When only the lab's inputs changed (load,
    // step, duration), ask for everything at once; and for the page's first curves
    // (a second answer a moment later redrew the four charts, a 140 ms task
    // at 4× CPU in the page's start, and its lab still had to wait for it).
    let curves_key = (state.params, family.clone());
    let with_lab =
        tune.is_some() || m.drawn_curves.is_none() || m.drawn_curves.as_ref() == Some(&curves_key);
    // The passive pad does not depend on the valve: trace it again only when one of
    // its own parameters changed (it is 40 % of an answer's points).
    let with_passive = m.drawn_passive.as_ref() != Some(&passive_pad_params(&state.params));
    let params = state.params;
    let film = state.film;
    if !with_lab && m.drawn_curves.is_some() {
        // A move of a drag (not the first curves of the page): the lab waits for a pause.
        m.settle.moved(m.now_ms);
    }
    m.requested_curves = Some(curves_key);
    let req = m.scheduler.submit(|id| SolveRequest {
        family,
        passive: with_passive,
        lab: with_lab.then_some(lab),
        tune,
        film,
        ..SolveRequest::new(id, params)
    });
    if let Some(req) = req {
        post(m, fx, req);
    }
    fx.render(Render::Busy);
}

/// Post `req` and watch it: the watchdog's deadline is the answer's budget.
pub fn post(m: &mut Model, fx: &mut Effects, req: SolveRequest) {
    let budget = answer_budget_ms(&req, m.watchdog.answer_ms);
    m.watchdog.posted_within(req.id, m.now_ms, budget);
    fx.post.push(ToWorker::Solve(req));
    arm_watchdog(m, fx);
}

/// Start a new worker (the first, or the replacement of a lost one).
pub fn start_worker(m: &mut Model, fx: &mut Effects) {
    m.worker_gen += 1;
    m.worker_alive = true;
    m.lesson.worker_ready = false;
    fx.spawn_worker = Some(m.worker_gen);
    m.watchdog.started(m.now_ms);
    arm_watchdog(m, fx);
    fx.render(Render::WorkerGen(m.worker_gen));
}

/// Arm the watchdog timer for the current deadline (unless an earlier one is armed).
pub fn arm_watchdog(m: &mut Model, fx: &mut Effects) {
    let Some((at, _)) = m.watchdog.deadline() else {
        return;
    };
    if m.watchdog_timer_at.is_some_and(|t| t <= at) {
        return;
    }
    // +1 ms: timers may fire a little early relative to performance.now().
    let wait = ((at - m.now_ms).max(0.0).ceil() + 1.0).min(f64::from(i32::MAX));
    let fire_at = m.now_ms + wait;
    m.watchdog_timer_at = Some(fire_at);
    fx.timers
        .push((wait, Msg::Worker(WorkerMsg::WatchdogDue { fire_at })));
}
