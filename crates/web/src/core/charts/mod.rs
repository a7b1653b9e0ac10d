//! The steady charts' picking and keyboard navigation, redraw frames, and the step
//! animation's clock.

pub mod canvases;
pub mod dress;
pub mod near;
pub mod pick;

use crate::core::charts::canvases::CHARTS;
use crate::core::controls::set_load;
use crate::core::effects::{Effects, Render};
use crate::core::lab::Play;
use crate::core::model::{Model, Picked, ANIM_FRAME_MS, PICK_RADIUS_CSS};
use crate::core::msg::{finite_number, ChartMsg, Nav, PlayAction};
use crate::core::update::redraw::{draw_after_steady, draw_steady, schedule_anim, schedule_frame};

/// Pointer, keyboard, theme, size and frame messages.
pub(crate) fn charts(m: &mut Model, msg: ChartMsg, fx: &mut Effects) {
    match msg {
        ChartMsg::Pointer { chart, x, y } => {
            pick_at(m, fx, chart, x, y);
            schedule_frame(m, fx);
        }
        // Clicking (tapping) the load chart moves the operating point to the nearest
        // point's load.
        ChartMsg::LoadChartClick { x, y } => {
            pick_at(m, fx, 0, x, y);
            picked_to_load(m, fx);
        }
        ChartMsg::Navigate(nav) => {
            navigate(m, nav);
            fx.render(Render::Readout);
            schedule_frame(m, fx);
        }
        ChartMsg::PickedToLoad => picked_to_load(m, fx),
        ChartMsg::Play(action) => {
            match action {
                PlayAction::Play => m.anim.clock.play(),
                PlayAction::Pause => m.anim.clock.pause(),
                PlayAction::Restart => m.anim.clock.restart(),
            }
            m.anim.last_ms = None;
            fx.draw.lab_frame = true;
            fx.draw.schematic = true;
            schedule_anim(m, fx);
        }
        ChartMsg::Speed(text) => {
            if let Some(v) = finite_number(&text).filter(|v| *v > 0.0) {
                m.anim.clock.speed = v;
            }
        }
        ChartMsg::Resized => {
            m.lab_dirty = true;
            m.pressure_dirty = true;
            schedule_frame(m, fx);
        }
        ChartMsg::Theme(dark) => {
            m.dark = dark;
            m.lab_dirty = true;
            m.pressure_dirty = true;
            fx.render(Render::Pins);
            schedule_frame(m, fx);
        }
        ChartMsg::Frame(ts) => frame(m, fx, ts),
        ChartMsg::LabOnScreen(on) => {
            m.anim.on_screen = on;
            // Back in view: the clock goes on from where it stood (no jump).
            m.anim.last_ms = None;
            schedule_anim(m, fx);
        }
        ChartMsg::CanvasesSeen { near, far } => {
            fx.frame |= crate::core::charts::near::seen(&mut m.near, near, far);
        }
    }
}

/// The readout's point becomes the operating point.
fn picked_to_load(m: &mut Model, fx: &mut Effects) {
    if let Some(p) = m.picked_point() {
        set_load(m, fx, p.load, false);
    }
}

/// One animation frame: the steady redraw it was asked for, and the animation's step.
fn frame(m: &mut Model, fx: &mut Effects, ts: f64) {
    // A canvas group a previous steady redraw left (before this frame's own steady
    // redraw, which may leave more for the next frames).
    let staged = draw_after_steady(m, fx);
    if std::mem::take(&mut m.frame_wanted) {
        draw_steady(m, fx, false);
    }
    if !std::mem::take(&mut m.anim.pending) {
        return;
    }
    if !m.anim.on_screen {
        m.anim.last_ms = None; // off screen: the clock stands still until it is back
        return;
    }
    if let Some(last) = m.anim.last_ms {
        m.anim.clock.advance(ts - last);
    }
    m.anim.last_ms = Some(ts);
    // Slow motion needs no 60 fps: draw at most every 30 ms, and not at all while the
    // worker is busy with a newer state (its answer will replace this lab), so that
    // the animation never delays a slider's redraw. The last frame is always drawn.
    let due = m.anim.drawn_ms.is_none_or(|d| ts - d >= ANIM_FRAME_MS);
    let playing = m.anim.clock.play == Play::Playing;
    if staged {
        // This frame drew a canvas a steady redraw left (a new lab's step charts are
        // among them, one a frame): the lab's frame waits for the next one (the last
        // frame is not lost).
        m.after_steady.lab_frame |= !playing;
        m.after_steady.schematic |= !playing;
        fx.frame |= !playing;
    } else if !playing || (due && !m.busy()) {
        fx.draw.lab_frame = true;
        fx.draw.schematic = true;
        m.anim.drawn_ms = Some(ts);
    }
    if playing {
        schedule_anim(m, fx);
    } else {
        m.anim.last_ms = None;
    }
}

/// Pick the point nearest to backend pixel (`x`, `y`) of steady chart `chart`.
fn pick_at(m: &mut Model, fx: &mut Effects, chart: usize, x: f64, y: f64) {
    let (Some(scene), Some(Some(layout))) = (m.scene.as_ref(), m.layouts.get(chart)) else {
        return;
    };
    let radius = PICK_RADIUS_CSS * scene.scale;
    if let Some(hit) = aeropad_charts::nearest(CHARTS[chart].0, scene, layout, x, y) {
        if hit.distance_px <= radius {
            m.picked = Some(Picked {
                series: hit.series,
                index: hit.index,
            });
            fx.render(Render::Readout);
        }
    }
}

/// Move the picked point along its curve (the primary curve when none is picked).
fn navigate(m: &mut Model, nav: Nav) {
    let Some(scene) = m.scene.as_ref() else {
        return;
    };
    let primary = scene.series.iter().position(|s| s.primary).unwrap_or(0);
    let series = m.picked.map_or(Some(primary), |p| p.series);
    let len = match series {
        Some(i) => scene.series.get(i).map_or(0, |s| s.curve.points.len()),
        None => scene.passive.as_ref().map_or(0, |c| c.points.len()),
    };
    if len == 0 || nav == Nav::Clear {
        m.picked = None;
        return;
    }
    let index = match nav {
        Nav::First | Nav::Clear => 0,
        Nav::Last => len - 1,
        Nav::By(by) => match m.picked {
            Some(p) => pick::step(p.index, by, len),
            // Nothing picked yet: start at the end the step points away from.
            None if by > 0 => 0,
            None => len - 1,
        },
    };
    m.picked = Some(Picked { series, index });
}
