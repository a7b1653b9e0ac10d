//! The Tolerances panel's messages ([`TolMsg`]): a box's text is checked here (a bad
//! one leaves the value in force and says why, naming the field; a good one changes
//! the state and the URL follows), a study is posted to the tolerance worker once it
//! is ready and watched by its progress, and a cancel terminates the worker.

use crate::core::effects::Effects;
use crate::core::model::Model;
use crate::core::state::tolerance::parse_spec;
use crate::core::tolerance::{InputError, TolFx, TolMsg, TolRun, SAMPLES, SEED};
use crate::core::update::redraw::draw_steady;
use crate::core::update::url::url_changed;
use crate::core::worker::job::Dispatch;
use aeropad_model::params::KEYS;
use aeropad_tolerance::{check_tolerance, Study, Tolerance};
use aeropad_worker::protocol::{FromWorker, PROTOCOL_VERSION};
use aeropad_worker::toljob::{TolAnswer, TolEvent, TolRequest, WireStudy};

/// Handle one message of the Tolerances panel or the tolerance worker.
pub(crate) fn tolerance(m: &mut Model, msg: TolMsg, fx: &mut Effects) {
    match msg {
        TolMsg::Width { key, text } => width(m, key, &text, fx),
        TolMsg::Spec(text) => {
            match parse_spec(&text) {
                Ok(v) => {
                    m.tol.set_error("spec", None);
                    if v != m.state.tolerance.spec_um {
                        m.state.tolerance.spec_um = v;
                        url_changed(m, fx);
                    }
                }
                Err(e) => m.tol.set_error("spec", Some(InputError::Spec(e))),
            }
            fx.tol.push(TolFx::Panel);
        }
        TolMsg::Run => run(m, false, fx),
        TolMsg::Design => run(m, true, fx),
        TolMsg::Cancel => {
            if matches!(m.tol.run, TolRun::Running { .. }) {
                m.tol.waiting = None;
                stop_worker(m, fx);
                m.tol.run = TolRun::Cancelled;
                fx.tol.push(TolFx::Panel);
            }
        }
        TolMsg::ExportCsv => {
            if m.tol.result.is_some() {
                fx.tol.push(TolFx::Csv);
            }
        }
        TolMsg::ExportSvg(c) => {
            if m.tol.result.is_some() {
                fx.tol.push(TolFx::Svg(c));
            }
        }
        TolMsg::Worker { gen, msg } if gen == m.tol.worker.gen => worker(m, *msg, fx),
        TolMsg::Lost { gen, why } if gen == m.tol.worker.gen => lost(m, &why, fx),
        // An older tolerance worker's last words: it has been replaced.
        TolMsg::Worker { .. } | TolMsg::Lost { .. } => {}
    }
}

/// Key `key`'s box: empty drops its tolerance; a half-width the key's range allows
/// around the nominal becomes its tolerance; anything else is refused by name.
fn width(m: &mut Model, key: usize, text: &str, fx: &mut Effects) {
    let Some(k) = KEYS.get(key) else {
        return;
    };
    let parsed = if text.trim().is_empty() {
        Ok(None)
    } else {
        Tolerance::parse(&format!("{}={}", k.key, text.trim()))
            .and_then(|t| check_tolerance(&m.state.params, &t).map(|()| Some(t)))
    };
    match parsed {
        Ok(t) => {
            m.tol.set_error(k.key, None);
            if m.state.tolerance.of(k.key) != t.as_ref() {
                m.state.tolerance.set(k.key, t);
                url_changed(m, fx);
            }
        }
        Err(e) => m.tol.set_error(k.key, Some(InputError::Tolerance(e))),
    }
    fx.tol.push(TolFx::Panel);
}

/// The study of the page: its parameters, tolerances, spec and design load range.
pub fn study(m: &Model) -> Study {
    let range = m.state.design.unwrap_or_default();
    let t = &m.state.tolerance;
    let mut s = Study::new(
        m.state.params,
        t.tolerances.clone(),
        (range.lo_n, range.hi_n),
        t.spec_um * 1e-6,
    );
    s.samples = SAMPLES;
    s.seed = SEED;
    s
}

/// Ask for a study (with `robust`, also the design for yield). Refused while a box
/// holds a bad value or the study cannot run: the alert says why, the result stays.
fn run(m: &mut Model, robust: bool, fx: &mut Effects) {
    fx.tol.push(TolFx::Panel);
    m.tol.errors.retain(|e| !matches!(e, InputError::Study(_)));
    if !m.tol.errors.is_empty() {
        return;
    }
    let s = study(m);
    if let Err(e) = s.check() {
        m.tol.errors.push(InputError::Study(e));
        return;
    }
    let id = m.tol.next_id;
    m.tol.next_id += 1;
    let req = TolRequest {
        id,
        study: WireStudy::from_study(&s),
        robust,
    };
    if matches!(m.tol.run, TolRun::Running { .. }) {
        stop_worker(m, fx); // a new study replaces the running one
    }
    m.tol.run = TolRun::Running {
        id,
        done: 0,
        total: s.total_samples(),
        robust,
    };
    match m.tol.worker.dispatch() {
        Dispatch::Post => fx.tol.push(TolFx::Post(Box::new(req))),
        Dispatch::Spawn { gen } => {
            fx.tol.push(TolFx::Spawn { gen });
            m.tol.waiting = Some(req);
        }
        Dispatch::Wait => m.tol.waiting = Some(req),
    }
}

fn stop_worker(m: &mut Model, fx: &mut Effects) {
    m.tol.worker.stop();
    fx.tol.push(TolFx::Terminate);
}

fn worker(m: &mut Model, msg: FromWorker, fx: &mut Effects) {
    match msg {
        FromWorker::Ready { protocol } if protocol == PROTOCOL_VERSION => {
            m.tol.worker.ready = true;
            if let Some(req) = m.tol.waiting.take() {
                fx.tol.push(TolFx::Post(Box::new(req)));
            }
        }
        FromWorker::Ready { protocol } => lost(
            m,
            &format!(
                "it speaks protocol {protocol}, this page {PROTOCOL_VERSION}: reload the page"
            ),
            fx,
        ),
        FromWorker::Tolerance(answer) => answered(m, answer, fx),
        FromWorker::Panicked { message } => lost(m, &format!("it panicked: {message}"), fx),
        FromWorker::Failed { error, .. } => {
            if matches!(m.tol.run, TolRun::Running { .. }) {
                m.tol.run = TolRun::Failed(format!("The study failed: {error}"));
                fx.tol.push(TolFx::Panel);
            }
        }
        // The tolerance worker is asked for studies only.
        FromWorker::Done { .. }
        | FromWorker::Field { .. }
        | FromWorker::Lesson { .. }
        | FromWorker::Map(_)
        | FromWorker::Fit(_) => {}
    }
}

fn answered(m: &mut Model, a: TolAnswer, fx: &mut Effects) {
    let TolRun::Running {
        id, done, total, ..
    } = &mut m.tol.run
    else {
        return;
    };
    if *id != a.id {
        return; // the answer of a replaced study
    }
    match a.event {
        TolEvent::Progress { done: d, total: t } => {
            *done = d;
            *total = t;
            fx.tol.push(TolFx::Panel);
        }
        TolEvent::Done(summary) => {
            m.tol.run = TolRun::Done;
            m.tol.result = Some(summary);
            fx.tol.push(TolFx::Panel);
            fx.tol.push(TolFx::Charts);
            draw_steady(m, fx, false); // the gap band on the load chart
        }
        TolEvent::Failed { field, message } => {
            m.tol.run = TolRun::Failed(format!("The study cannot run ({field}): {message}"));
            fx.tol.push(TolFx::Panel);
        }
    }
}

/// The tolerance worker is gone: a running study ends with the reason; the next run
/// starts a new worker.
fn lost(m: &mut Model, why: &str, fx: &mut Effects) {
    stop_worker(m, fx);
    m.tol.waiting = None;
    if matches!(m.tol.run, TolRun::Running { .. }) {
        m.tol.run = TolRun::Failed(format!("The tolerance worker stopped ({why})."));
    }
    fx.tol.push(TolFx::Panel);
}
