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
#[cfg(test)]
mod drag_tests;
mod lesson;
mod map;
#[cfg(test)]
mod map_tests;
#[cfg(test)]
mod near_tests;
mod pressure;
#[cfg(test)]
mod preview_tests;
#[cfg(test)]
mod start_tests;
#[cfg(test)]
mod tests;
mod worker;

use crate::effects::{Effects, Export, Render};
use crate::model::Model;
use crate::msg::Msg;
use crate::schedule::Settle;
use crate::ui::CHARTS;
use aeropad_model::presets;
use aeropad_worker::protocol::same_configuration;

/// Shortest interval between two `history.replaceState` calls \[ms\] (browsers refuse
/// more than ~100 per 10 s); the last state is always written.
pub const URL_INTERVAL_MS: f64 = 150.0;
/// A change less than this after the previous one \[ms\] is part of a burst (a drag):
/// the address bar waits until the state has stood still this long, since a
/// `replaceState` costs 5–15 ms of the main thread in Chromium.
pub const URL_QUIET_MS: f64 = 300.0;
/// Longest a burst holds the address bar back \[ms\].
pub const URL_MAX_WAIT_MS: f64 = 2000.0;

/// Handle one message: change `m`, say what the page must do.
pub fn update(m: &mut Model, msg: Msg) -> Effects {
    let mut fx = Effects::default();
    // Printing paints the far canvases too.
    let printing = matches!(msg, Msg::Print);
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
        | Msg::LabOnScreen(_)
        | Msg::CanvasesSeen { .. } => charts::charts(m, msg, &mut fx),
        Msg::Print => fx.draw = crate::near::print_all(&m.near, &mut m.after_steady),
        Msg::PressurePointer(at) => pressure::pointer(m, &mut fx, at),
        Msg::UrlDue => {
            m.url_settle.fired(m.now_ms);
            url_due(m, &mut fx);
        }
        Msg::CopyLink => {
            write_url(m, &mut fx);
            fx.export = Some(Export::CopyLink);
        }
        Msg::ExportCsv => fx.export = Some(Export::Csv),
        Msg::ExportPng(n) => fx.export = Some(Export::Png(n)),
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
    crate::near::defer_far(&mut m.near, &mut fx.draw, printing);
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

/// Keep the address bar current: the first change of a burst is written at once (at
/// most every [`URL_INTERVAL_MS`]); the rest of a burst, such as the moves of a drag,
/// once it pauses [`URL_QUIET_MS`].
fn url_changed(m: &mut Model, fx: &mut Effects) {
    let in_burst = m.url_settle.wait_ms(m.now_ms, URL_QUIET_MS).is_some();
    m.url_settle.moved(m.now_ms);
    if !in_burst && m.now_ms - m.url_written_at >= URL_INTERVAL_MS {
        write_url(m, fx);
    } else {
        arm_url(m, fx, URL_QUIET_MS);
    }
}

/// The URL timer fired: write once the state has stood still [`URL_QUIET_MS`] or the
/// last write is [`URL_MAX_WAIT_MS`] old, else wait on.
fn url_due(m: &mut Model, fx: &mut Effects) {
    let overdue = m.now_ms - m.url_written_at >= URL_MAX_WAIT_MS;
    match m.url_settle.wait_ms(m.now_ms, URL_QUIET_MS) {
        Some(wait) if !overdue => arm_url(m, fx, wait),
        _ => write_url(m, fx),
    }
}

/// Send [`Msg::UrlDue`] after `wait` ms (one timer at a time).
fn arm_url(m: &mut Model, fx: &mut Effects, wait: f64) {
    arm_timer(fx, &mut m.url_settle, m.now_ms, wait, Msg::UrlDue);
}

/// Send `msg` after `wait` ms from `now`, unless `timer` has one armed that fires as
/// early or earlier ([`Settle::arm`]): the one timer helper of the address bar and of
/// the drag pause ([`worker::arm_settle`]).
fn arm_timer(fx: &mut Effects, timer: &mut Settle, now: f64, wait: f64, msg: Msg) {
    if timer.arm(now, wait) {
        fx.timers.push((wait, msg));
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
    if m.anim.pending || !m.anim.on_screen || m.anim.clock.play != crate::lab::Play::Playing {
        return;
    }
    m.anim.pending = true;
    fx.frame = true;
}

/// Draw the steady charts now (and the lab when it is dirty); `new_answer`: they show
/// a new worker answer (`data-curves-seq`).
fn draw_steady(m: &mut Model, fx: &mut Effects, new_answer: bool) {
    if m.scene.is_none() {
        return;
    }
    m.render_seq += 1;
    if new_answer {
        m.curves_seq += 1;
        // A drag move's answer (its lab follows at the pause) is not described: the
        // text would change 60 times a second, each a layout of four paragraphs.
        if !m.lab_missing {
            describe(m, fx);
        }
    }
    // Hovering redraws only the steady charts; a new lab, a resize or a theme change
    // redraws the lab and the pressure map too, one canvas group an animation frame
    // after this one ([`draw_after_steady`]): no one task draws every canvas of the
    // page (issue 13: at 4× CPU the first answers drew them all in 460 ms tasks).
    let later = &mut m.after_steady;
    // The page's first answer: its load chart at the next frame, each of the other
    // three at one of the frames after (issue 13: the task of the first answer, which
    // also decodes it and renders the lab panel and the descriptions, was the page's
    // longest at 4× CPU with the load chart in it; and a canvas's first hand-over to
    // the compositor costs as much as its drawing). The next frame paints what it drew.
    let first_answer = new_answer && m.curves_seq == 1;
    fx.draw.steady = !first_answer;
    later.steady_part = first_answer.then_some(0);
    if std::mem::take(&mut m.lab_dirty) {
        later.dynstiff = true;
        later.lab_frame = true;
        later.schematic = true;
    }
    if std::mem::take(&mut m.pressure_dirty) {
        later.pressure = true;
    }
    fx.frame |= later.any();
}

/// Describe the drawn curves in text, unless that answer is described already.
fn describe(m: &mut Model, fx: &mut Effects) {
    if m.described_seq != m.curves_seq {
        m.described_seq = m.curves_seq;
        fx.render(Render::Descriptions);
    }
}

/// The part after part `i` of a redraw in `count` parts, if there is one.
fn next_part(i: usize, count: usize) -> Option<usize> {
    (i + 1 < count).then_some(i + 1)
}

/// The step chart left for this frame: a new lab's first (a new lab starts its step
/// charts again, one a frame), else the next of a redraw in parts.
fn lab_part_due(later: &mut crate::effects::Draw) -> Option<usize> {
    let new_lab = std::mem::take(&mut later.lab_frame);
    let next = later.lab_part.take();
    if new_lab {
        Some(0)
    } else {
        next
    }
}

/// At an animation frame: the first canvas [`draw_steady`] left (the page's first steady
/// charts one by one, the dynamic stiffness chart, then the step charts one by one, the
/// schematic, then the pressure map; then a stale canvas that came near),
/// and another frame while any is left. Not while a newer curve request is out: its
/// answer goes first (as the animation, it waits). Returns whether it drew one.
fn draw_after_steady(m: &mut Model, fx: &mut Effects) -> bool {
    let newer_curves = m.busy() && m.requested_curves != m.drawn_curves;
    let later = &mut m.after_steady;
    if newer_curves && (later.any() || !m.near.due.is_empty()) {
        fx.frame = true;
        return false;
    }
    let steps = aeropad_charts::StepKind::ALL.len();
    let drew = if let Some(i) = later.steady_part.take() {
        fx.draw.steady_part = Some(i);
        later.steady_part = next_part(i, CHARTS.len());
        true
    } else if std::mem::take(&mut later.dynstiff) {
        fx.draw.dynstiff = true;
        true
    } else if let Some(i) = lab_part_due(later) {
        fx.draw.lab_part = Some(i);
        later.lab_part = next_part(i, steps);
        true
    } else if std::mem::take(&mut later.schematic) {
        fx.draw.schematic = true;
        true
    } else if std::mem::take(&mut later.pressure) {
        fx.draw.pressure = true;
        true
    } else {
        // Last, a stale canvas that came near ([`crate::near`]).
        fx.draw.revive = crate::near::next_due(&mut m.near);
        fx.draw.revive.is_some()
    };
    fx.frame |= m.after_steady.any() || !m.near.due.is_empty();
    drew
}
