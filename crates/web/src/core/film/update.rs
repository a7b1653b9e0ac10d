//! The pressure map: a new scene wants the field at its operating point,
//! posted only when the curves' worker is idle; the newest field answer is drawn;
//! hovering the map updates its readout.

use crate::core::effects::{Effects, Render};
use crate::core::film::pressure::{operating_key, FieldView};
use crate::core::model::Model;
use aeropad_model::film2d::FieldSolution;
use aeropad_worker::protocol::{ToWorker, WorkerError};

/// The drawn scene's operating point: want its field (nothing when it is the one asked
/// for last, or when the curves have no operating point).
pub(crate) fn want_field(m: &mut Model) {
    let Some(curve) = m
        .scene
        .as_ref()
        .and_then(|s| s.series.iter().find(|s| s.primary))
        .map(|s| &s.curve)
    else {
        return;
    };
    let lab = m.lab.as_ref().map(|l| (l.operating, l.load_n));
    // The lab belongs to the drawn curves only when it came with them.
    let lab = lab.filter(|_| !m.lab_missing);
    let film = m.state.film;
    if let Some((key, load)) = operating_key(m.state.params, film, curve, lab, m.state.load_n) {
        if m.field.want(key) {
            m.field_for = (film, load, key.0);
        }
    }
}

/// Post the wanted field request when no curve request is in flight or waiting (the
/// field never goes before the curves) and the curves have stood still
/// [`crate::core::worker::schedule::FIELD_SETTLE_MS`] (a field between two moves, or just
/// after a short pause, would hold back the next move's curves).
pub(crate) fn post_field(m: &mut Model, fx: &mut Effects) {
    let busy = m.busy() || !m.worker_alive || !m.scheduler.is_ready();
    if !busy && m.field.is_wanted() {
        if let Some(wait) = m
            .settle
            .wait_ms(m.now_ms, crate::core::worker::schedule::FIELD_SETTLE_MS)
        {
            return crate::core::update::timer::arm_settle(m, fx, wait);
        }
    }
    if let Some(req) = m.field.take(busy) {
        fx.post.push(ToWorker::Field(req));
    }
}

/// The worker answered field request `id`: draw it when it is the newest.
pub(crate) fn on_field(
    m: &mut Model,
    fx: &mut Effects,
    id: u64,
    result: Result<FieldSolution, WorkerError>,
    ms: f64,
) {
    if !m.field.on_answer(id) {
        return;
    }
    let (film, load_n, params) = m.field_for;
    m.field_view = Some(FieldView {
        result,
        params,
        film,
        load_n,
        ms,
    });
    m.field_seq += 1;
    fx.draw.pressure = true;
    // Drawn now at the canvas's size and theme: a redraw that a resize or a theme
    // change left for later would draw the same map again (at load, the
    // resize observer's first call made the map be drawn twice, a long task each).
    m.pressure_dirty = false;
    m.after_steady.pressure = false;
    fx.render(Render::PressureReadout);
}

/// The pointer moved over the pressure map (or left it).
pub(crate) fn pointer(m: &mut Model, fx: &mut Effects, at: Option<(f64, f64)>) {
    m.pressure_hover = at;
    fx.render(Render::PressureReadout);
}
