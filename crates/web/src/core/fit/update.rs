//! The Measurements panel's messages ([`FitMsg`]): a file is parsed here (a bad one
//! leaves the data in use as they were), a fit is posted to the fit worker once it is
//! ready and watched by its progress, a cancel terminates the worker, and "Apply" sets
//! the fitted values through the same path as a preset: the controls, the curves and
//! the URL follow.

use crate::core::effects::{Effects, Render};
use crate::core::fit::text::rounded;
use crate::core::fit::{measured_points, FitFx, FitMsg, Loaded, Running, SLOW_MS, STARTS};
use crate::core::model::Model;
use crate::core::msg::Msg;
use crate::core::update::redraw::draw_steady;
use crate::core::worker::job::Dispatch;
use crate::core::worker::request::state_changed;
use aeropad_fit::{parse_measurement_bytes, DataError, MAX_BYTES};
use aeropad_model::params::{self, KEYS};
use aeropad_worker::fitjob::{FitAnswer, FitEvent, FitRequest};
use aeropad_worker::protocol::{FromWorker, PROTOCOL_VERSION};

/// Handle one message of the Measurements panel or the fit worker.
pub(crate) fn fit(m: &mut Model, msg: FitMsg, fx: &mut Effects) {
    match msg {
        FitMsg::File { name, bytes } => file(m, name, bytes, fx),
        FitMsg::FileTooLarge { name, size } => {
            let e = DataError::TooLarge {
                bytes: size,
                limit: MAX_BYTES,
            };
            refuse(m, &name, &e.to_string(), fx);
        }
        FitMsg::FileUnreadable { name, why } => refuse(m, &name, &why, fx),
        FitMsg::Key { key, on } => {
            let keys = &mut m.fit.keys;
            keys.retain(|&k| k != key);
            if on && key < KEYS.len() {
                keys.push(key);
                keys.sort_unstable();
            }
            fx.fit.push(FitFx::Panel);
        }
        FitMsg::Run => run(m, fx),
        FitMsg::Cancel => {
            if m.fit.running.take().is_some() {
                m.fit.waiting = None;
                stop_worker(m, fx);
                m.fit.failure = Some("The fit was cancelled.".into());
                fx.fit.push(FitFx::Panel);
            }
        }
        FitMsg::Apply => apply(m, fx),
        FitMsg::Worker { gen, msg } if gen == m.fit.worker.gen => worker(m, *msg, fx),
        FitMsg::Lost { gen, why } if gen == m.fit.worker.gen => lost(m, &why, fx),
        // An older fit worker's last words: it has been replaced.
        FitMsg::Worker { .. } | FitMsg::Lost { .. } => {}
        FitMsg::SlowDue { id } => {
            if let Some(r) = m.fit.running.as_mut().filter(|r| r.id == id) {
                r.slow = true;
                fx.fit.push(FitFx::Panel);
            }
        }
    }
}

/// A file's bytes: parsed, it replaces the data in use (and the old result); refused,
/// the data in use stay and the alert names the row and column.
fn file(m: &mut Model, name: String, bytes: Vec<u8>, fx: &mut Effects) {
    match parse_measurement_bytes(&bytes) {
        Ok(data) => {
            let points = measured_points(&data);
            m.fit.loaded = Some(Loaded {
                name,
                bytes,
                data,
                points,
            });
            m.fit.alert = None;
            m.fit.result = None;
            m.fit.failure = None;
            fx.fit.push(FitFx::Panel);
            fx.fit.push(FitFx::Residuals);
            // The points join the load chart: a redraw like any other (`data-render-seq`).
            draw_steady(m, fx, false);
        }
        Err(e) => refuse(m, &name, &e.to_string(), fx),
    }
}

fn refuse(m: &mut Model, name: &str, why: &str, fx: &mut Effects) {
    let kept = if m.fit.loaded.is_some() {
        " The measurements loaded before are still in use."
    } else {
        ""
    };
    m.fit.alert = Some(format!("{name}: {why}.{kept}"));
    fx.fit.push(FitFx::Panel);
}

/// Ask for a fit of the checked keys to the data in use, from the current parameters.
fn run(m: &mut Model, fx: &mut Effects) {
    let Some(loaded) = m.fit.loaded.as_ref() else {
        m.fit.failure = Some("Load a measurement file first.".into());
        fx.fit.push(FitFx::Panel);
        return;
    };
    if m.fit.keys.is_empty() {
        m.fit.failure = Some("Check at least one parameter to fit.".into());
        fx.fit.push(FitFx::Panel);
        return;
    }
    let id = m.fit.next_id;
    m.fit.next_id += 1;
    let req = FitRequest {
        id,
        params: m.state.params,
        data: loaded.bytes.clone(),
        keys: m
            .fit
            .keys
            .iter()
            .map(|&k| KEYS[k].key.to_string())
            .collect(),
        starts: STARTS,
    };
    if m.fit.running.is_some() {
        stop_worker(m, fx); // a new fit replaces the running one
    }
    m.fit.running = Some(Running {
        id,
        started_ms: m.now_ms,
        done: 0,
        total: STARTS,
        slow: false,
    });
    m.fit.failure = None;
    fx.timers.push((SLOW_MS, Msg::Fit(FitMsg::SlowDue { id })));
    match m.fit.worker.dispatch() {
        Dispatch::Post => fx.fit.push(FitFx::Post(Box::new(req))),
        Dispatch::Spawn { gen } => {
            fx.fit.push(FitFx::Spawn { gen });
            m.fit.waiting = Some(req);
        }
        Dispatch::Wait => m.fit.waiting = Some(req),
    }
    fx.fit.push(FitFx::Panel);
}

fn stop_worker(m: &mut Model, fx: &mut Effects) {
    m.fit.worker.stop();
    fx.fit.push(FitFx::Terminate);
}

fn worker(m: &mut Model, msg: FromWorker, fx: &mut Effects) {
    match msg {
        FromWorker::Ready { protocol } if protocol == PROTOCOL_VERSION => {
            m.fit.worker.ready = true;
            if let Some(req) = m.fit.waiting.take() {
                fx.fit.push(FitFx::Post(Box::new(req)));
            }
        }
        FromWorker::Ready { protocol } => lost(
            m,
            &format!(
                "it speaks protocol {protocol}, this page {PROTOCOL_VERSION}: reload the page"
            ),
            fx,
        ),
        FromWorker::Fit(answer) => answered(m, answer, fx),
        FromWorker::Panicked { message } => lost(m, &format!("it panicked: {message}"), fx),
        FromWorker::Failed { error, .. } => {
            if m.fit.running.take().is_some() {
                m.fit.failure = Some(format!("The fit failed: {error}"));
                fx.fit.push(FitFx::Panel);
            }
        }
        // The fit worker is asked for fits only.
        FromWorker::Done { .. }
        | FromWorker::Field { .. }
        | FromWorker::Lesson { .. }
        | FromWorker::Map(_)
        | FromWorker::Tolerance(_) => {}
    }
}

fn answered(m: &mut Model, a: FitAnswer, fx: &mut Effects) {
    let Some(run) = m.fit.running.as_mut().filter(|r| r.id == a.id) else {
        return; // the answer of a replaced fit
    };
    match a.event {
        FitEvent::Progress { done, total } => {
            run.done = done;
            run.total = total;
            if run.slow {
                fx.fit.push(FitFx::Panel);
            }
        }
        FitEvent::Done(summary) => {
            m.fit.running = None;
            m.fit.result = Some(summary);
            fx.fit.push(FitFx::Panel);
            fx.fit.push(FitFx::Residuals);
        }
        FitEvent::Failed(message) => {
            m.fit.running = None;
            m.fit.failure = Some(format!("The fit failed: {message}"));
            fx.fit.push(FitFx::Panel);
        }
    }
}

/// The fit worker is gone: a running fit ends with the reason; the next fit starts a
/// new worker.
fn lost(m: &mut Model, why: &str, fx: &mut Effects) {
    stop_worker(m, fx);
    m.fit.waiting = None;
    if m.fit.running.take().is_some() {
        m.fit.failure = Some(format!("The fit worker stopped ({why})."));
    }
    fx.fit.push(FitFx::Panel);
}

/// The fitted values, rounded as the result shows them, become the parameters: the
/// controls show them, the curves are traced for them and the URL follows.
fn apply(m: &mut Model, fx: &mut Effects) {
    let Some(result) = m.fit.result.as_ref() else {
        return;
    };
    let mut params = m.state.params;
    for v in &result.fitted {
        if let Some(k) = params::key(&v.key) {
            // A value the key's rules refuse (none: the fit is bounded by them) is left.
            let _ = params.set_display(k, rounded(v.value, v.ci95));
        }
    }
    if params == m.state.params {
        return;
    }
    m.state.params = params;
    m.state.clear_stale_preset();
    fx.render(Render::ClearControlErrors);
    fx.render(Render::Controls { typing: None });
    state_changed(m, fx);
}
