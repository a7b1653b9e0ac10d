//! When the canvases are drawn: the steady charts at once or at the next frame, the
//! rest one canvas group an animation frame after them, and the texts that describe
//! the drawn curves.

use crate::core::charts::canvases::CHARTS;
use crate::core::effects::{Draw, Effects, Render};
use crate::core::lab::Play;
use crate::core::model::Model;

/// Ask for a steady redraw at the next animation frame.
pub fn schedule_frame(m: &mut Model, fx: &mut Effects) {
    m.frame_wanted = true;
    fx.frame = true;
}

/// Let the animation have the next frame (when it plays and has none yet).
pub fn schedule_anim(m: &mut Model, fx: &mut Effects) {
    if m.anim.pending || !m.anim.on_screen || m.anim.clock.play != Play::Playing {
        return;
    }
    m.anim.pending = true;
    fx.frame = true;
}

/// Draw the steady charts now (and the lab when it is dirty); `new_answer`: they show
/// a new worker answer (`data-curves-seq`).
pub fn draw_steady(m: &mut Model, fx: &mut Effects, new_answer: bool) {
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
    // page (at 4× CPU the first answers drew them all in 460 ms tasks).
    let later = &mut m.after_steady;
    // The page's first answer: its load chart at the next frame, each of the other
    // three at one of the frames after (the task of the first answer, which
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
pub fn describe(m: &mut Model, fx: &mut Effects) {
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
fn lab_part_due(later: &mut Draw) -> Option<usize> {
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
pub fn draw_after_steady(m: &mut Model, fx: &mut Effects) -> bool {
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
        // Last, a stale canvas that came near ([`crate::core::charts::near`]).
        fx.draw.revive = crate::core::charts::near::next_due(&mut m.near);
        fx.draw.revive.is_some()
    };
    fx.frame |= m.after_steady.any() || !m.near.due.is_empty();
    drew
}
