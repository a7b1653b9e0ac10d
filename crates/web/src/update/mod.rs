//! The one place where the page's logic runs: [`update`] takes the [`Model`] and one
//! [`Msg`] and returns the [`Effects`] to apply. Pure (no DOM, time from
//! [`Model::now_ms`]); tested natively in `tests.rs`.
//!
//! Split by topic: [`controls`] (parameters, presets, the lab's inputs, pins),
//! [`charts`] (picking, frames, the animation), [`worker`] (requests, answers,
//! supervision), [`accept`] (an answer becomes the drawn scene) and [`pressure`] (the
//! pressure map's field requests and hover).

mod accept;
mod charts;
mod controls;
mod lesson;
mod map;
#[cfg(test)]
mod map_tests;
mod pressure;
#[cfg(test)]
mod tests;
mod worker;

use crate::effects::Effects;
use crate::model::{Model, URL_INTERVAL_MS};
use crate::msg::Msg;
use aeropad_model::presets;
use aeropad_worker::protocol::same_configuration;

/// Handle one message: change `m`, say what the page must do.
pub fn update(m: &mut Model, msg: Msg) -> Effects {
    let mut fx = Effects::default();
    if matches!(msg, Msg::Resized | Msg::Theme(_)) {
        m.map.dirty = true;
    }
    match msg {
        Msg::Map(msg) => map::map(m, msg, &mut fx),
        Msg::Start => worker::start(m, &mut fx),
        Msg::Range { .. }
        | Msg::Typed { .. }
        | Msg::TypingDone(_)
        | Msg::ResetKey(_)
        | Msg::Preset(_)
        | Msg::ResetAll => controls::parameters(m, msg, &mut fx),
        Msg::Film(v) => {
            if let Some(f) = aeropad_model::film2d::Film::parse(&v) {
                m.state.film = f;
                state_changed(m, &mut fx);
            }
        }
        Msg::LoadRange(_)
        | Msg::LoadTyped(_)
        | Msg::StepRange(_)
        | Msg::StepTyped(_)
        | Msg::Duration(_)
        | Msg::FindInfinite(_)
        | Msg::Pin
        | Msg::Unpin(_) => controls::lab(m, msg, &mut fx),
        Msg::Pointer { .. }
        | Msg::LoadChartClick { .. }
        | Msg::Navigate(_)
        | Msg::PickedToLoad
        | Msg::Play(_)
        | Msg::Speed(_)
        | Msg::Resized
        | Msg::Theme(_)
        | Msg::Frame(_)
        | Msg::LabOnScreen(_) => charts::charts(m, msg, &mut fx),
        Msg::PressurePointer(at) => pressure::pointer(m, &mut fx, at),
        Msg::UrlDue => {
            m.url_timer = false;
            write_url(m, &mut fx);
        }
        Msg::CopyLink => {
            write_url(m, &mut fx);
            fx.copy_link = true;
        }
        Msg::ExportCsv => fx.export_csv = true,
        Msg::ExportPng(n) => fx.export_png = Some(n),
        Msg::Classroom(c) => crate::classroom::update(m, c, &mut fx),
        Msg::WatchdogDue { .. }
        | Msg::Settled
        | Msg::Worker { .. }
        | Msg::WorkerUnreadable { .. }
        | Msg::WorkerFailed { .. }
        | Msg::SpawnFailed(_)
        | Msg::PostFailed { .. }
        | Msg::InjectFault(_) => worker::worker(m, msg, &mut fx),
        Msg::Lesson(l) => lesson::lesson(m, l, &mut fx),
    }
    map::sync(m, &mut fx);
    crate::classroom::after_answer(m, &mut fx);
    fx
}

/// The state changed: ask for its curves and keep the address bar current.
fn state_changed(m: &mut Model, fx: &mut Effects) {
    worker::request(m, fx);
    url_changed(m, fx);
}

/// A preset's family belongs to its exact parameters: forget the preset once the
/// parameters no longer match it.
fn clear_stale_preset(m: &mut Model) {
    if m.state
        .preset
        .and_then(presets::preset)
        .is_some_and(|p| !same_configuration(&p.params, &m.state.params))
    {
        m.state.preset = None;
    }
}

/// Keep the address bar current, at most every [`URL_INTERVAL_MS`].
fn url_changed(m: &mut Model, fx: &mut Effects) {
    let since = m.now_ms - m.url_written_at;
    if since >= URL_INTERVAL_MS {
        write_url(m, fx);
    } else if !m.url_timer {
        m.url_timer = true;
        fx.timers
            .push(((URL_INTERVAL_MS - since).ceil(), Msg::UrlDue));
    }
}

fn write_url(m: &mut Model, fx: &mut Effects) {
    m.url_written_at = m.now_ms;
    fx.write_url = Some(m.lesson.query().unwrap_or_else(|| m.state.to_query()));
}

/// Ask for a steady redraw at the next animation frame.
fn schedule_frame(m: &mut Model, fx: &mut Effects) {
    m.frame_wanted = true;
    fx.frame = true;
}

/// Let the animation have the next frame (when it plays and has none yet).
fn schedule_anim(m: &mut Model, fx: &mut Effects) {
    if m.anim_pending || !m.lab_on_screen || m.clock.play != crate::lab::Play::Playing {
        return;
    }
    m.anim_pending = true;
    fx.frame = true;
}

/// Draw the steady charts now (and the lab when it is dirty); `new_answer`: they show
/// a new worker answer (`data-curves-seq`).
fn draw_steady(m: &mut Model, fx: &mut Effects, new_answer: bool) {
    if m.scene.is_none() {
        return;
    }
    fx.draw.steady = true;
    m.render_seq += 1;
    if new_answer {
        m.curves_seq += 1;
    }
    // Hovering redraws only the steady charts; a new lab, a resize or a theme change
    // redraws the lab and the pressure map too, at the next animation frame: a task of
    // their own, so that no one task draws every canvas of the page (issue 13: at 4×
    // CPU the page's first answer drew them all in a 460 ms task).
    if m.lab_dirty || m.pressure_dirty {
        m.after_steady_due = true;
        fx.frame = true;
    }
}

/// At an animation frame after a steady redraw: the lab's charts and the pressure map
/// that [`draw_steady`] left for it.
fn draw_after_steady(m: &mut Model, fx: &mut Effects) {
    if !std::mem::take(&mut m.after_steady_due) {
        return;
    }
    if std::mem::take(&mut m.lab_dirty) {
        fx.draw.dynstiff = true;
        fx.draw.lab_frame = true;
    }
    if std::mem::take(&mut m.pressure_dirty) {
        fx.draw.pressure = true;
    }
}
