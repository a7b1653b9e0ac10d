//! The canvases: the four steady charts ([`draw`]), and the helpers every chart uses
//! (sizing the backing store, a message instead of a blank chart). A canvas that is not
//! laid out (hidden, zero size) is skipped until its next resize.

pub mod canvas;
pub mod root;

use crate::core::charts::canvases::CHARTS;
use crate::core::charts::canvases::{Canvas, Canvases};
use crate::core::effects::Draw;
use crate::core::fmt::sig;
use crate::core::model::Model;
use crate::core::update::drawn::Drawn;
use crate::shell::charts::root::canvas_root;
use crate::shell::dom::{self, log_error, now_ms, set_text};
use crate::shell::lab;
use crate::shell::ui::Ui;
use aeropad_charts::{ChartKind, Layout, Scene};
use wasm_bindgen::JsValue;
use web_sys::HtmlCanvasElement;

/// What the canvases show that the model does not say: kept by the shell between draws.
#[derive(Debug, Default)]
pub struct Painted {
    /// The stale canvases as their `data-stale` attributes show them.
    stale_marked: Canvases,
    /// Drawing time of the first part of a steady redraw drawn in parts \[ms\].
    steady_part_ms: f64,
}

/// Draw what `what` asks for, but for the canvases it skips (far from the screen:
/// [`crate::core::charts::near`]); then mark the stale canvases (`data-stale`).
/// Returns the layouts drawn, for [`crate::core::update::drawn::drawn`].
pub fn draw(ui: &Ui, m: &Model, what: Draw, painted: &mut Painted) -> Drawn {
    let dpr = device_pixel_ratio();
    let mut drawn = Drawn::default();
    let all = CHARTS.len();
    let skip = what.skip;
    if what.steady {
        steady(ui, m, dpr, 0..all, skip, painted, &mut drawn);
    } else if let Some(i) = what.steady_part {
        steady(ui, m, dpr, i..i + 1, skip, painted, &mut drawn);
    }
    if what.dynstiff && !skip.contains(Canvas::Dynstiff) {
        lab::dynstiff(ui, m, dpr);
    }
    let steps = aeropad_charts::StepKind::ALL.len();
    if what.lab_frame {
        lab::frame(ui, m, dpr, 0..steps, skip);
    } else if let Some(i) = what.lab_part {
        lab::frame(ui, m, dpr, i..i + 1, skip);
    }
    if what.schematic && !skip.contains(Canvas::Schematic) {
        lab::schematic_now(ui, m, dpr);
    }
    if what.pressure {
        drawn.pressure = crate::shell::film::pressure(ui, m, dpr, skip.contains(Canvas::Pressure));
    }
    if let Some(c) = what.revive {
        revive(ui, m, dpr, c, &mut drawn);
    }
    mark_stale(ui, m, painted);
    drawn
}

/// Draw stale canvas `c` alone, now that it is near the screen.
fn revive(ui: &Ui, m: &Model, dpr: f64, c: Canvas, drawn: &mut Drawn) {
    match c {
        Canvas::Steady(i) => {
            if let (Some(scene), Some(slot)) = (m.scene.as_ref(), drawn.steady.get_mut(i)) {
                *slot = Some(draw_steady_chart(ui, scene, i, dpr));
            }
        }
        Canvas::Step(i) => lab::frame(ui, m, dpr, i..i + 1, Canvases::NONE),
        Canvas::Dynstiff => lab::dynstiff(ui, m, dpr),
        Canvas::Schematic => lab::schematic_now(ui, m, dpr),
        Canvas::Pressure => drawn.pressure = crate::shell::film::pressure(ui, m, dpr, false),
    }
}

/// `data-stale` on the canvases a draw left out, written where it changed.
fn mark_stale(ui: &Ui, m: &Model, painted: &mut Painted) {
    let (stale, shown) = (m.near.stale, painted.stale_marked);
    if stale == shown {
        return;
    }
    for c in Canvas::all() {
        if stale.contains(c) != shown.contains(c) {
            let el = ui.canvas(c);
            let _ = if stale.contains(c) {
                el.set_attribute("data-stale", "")
            } else {
                el.remove_attribute("data-stale")
            };
        }
    }
    painted.stale_marked = stale;
}

/// The steady charts `charts` (indices into [`CHARTS`]) of the current scene at the
/// canvases' current size; with the last of them the status line and the test hooks
/// `data-render-seq` and `data-curves-seq` (a redraw in parts completes with its last).
fn steady(
    ui: &Ui,
    m: &Model,
    dpr: f64,
    charts: std::ops::Range<usize>,
    skip: Canvases,
    painted: &mut Painted,
    drawn: &mut Drawn,
) {
    let t0 = now_ms();
    let Some(scene) = m.scene.as_ref() else {
        return;
    };
    for i in charts.clone() {
        if let (false, Some(slot)) = (skip.contains(Canvas::Steady(i)), drawn.steady.get_mut(i)) {
            *slot = Some(draw_steady_chart(ui, scene, i, dpr));
        }
    }
    // The time of the redraw's earlier parts, if it came in parts.
    let draw_ms = std::mem::take(&mut painted.steady_part_ms) + now_ms() - t0;
    if charts.end < CHARTS.len() {
        painted.steady_part_ms = draw_ms;
        return;
    }
    curve_note(ui, scene);
    let _ = ui
        .body
        .set_attribute("data-render-seq", &m.render_seq.to_string());
    let _ = ui
        .body
        .set_attribute("data-curves-seq", &m.curves_seq.to_string());
    crate::shell::classroom::after_steady(ui, m);
    // The worker's times of the drawn answer, for scripts/web-bench-film.mjs.
    let (worker_ms, primary_ms) = (m.last_worker_ms, m.last_primary_ms);
    dom::set_attr(&ui.status, "data-worker-ms", &format!("{worker_ms:.1}"));
    dom::set_attr(&ui.status, "data-primary-ms", &format!("{primary_ms:.1}"));
    set_text(
        &ui.status,
        &format!(
            "Model worker: {} ms for {} points (primary curve {} ms, lab {} ms) · charts drawn in {} ms",
            sig(m.last_worker_ms, 3),
            m.last_points,
            sig(m.last_primary_ms, 3),
            sig(m.last_lab_ms, 3),
            sig(draw_ms, 3)
        ),
    );
}

/// Steady chart `i` of `scene` and its hooks; its layout (for picking).
fn draw_steady_chart(ui: &Ui, scene: &Scene, i: usize, dpr: f64) -> Option<Layout> {
    let (kind, canvas) = (CHARTS[i].0, &ui.charts.canvases[i]);
    let drawn = draw_chart(canvas, kind, scene, dpr);
    clipped_hook(canvas, kind, scene, drawn.as_ref());
    drawn
}

/// Test hooks on a chart's canvas: `data-drawn` ("chart", or "message" when it could
/// not be drawn) and `data-clipped`, the edge labels (true values, "−97") of the
/// markers drawn at its edge, `|`-separated; empty when none is clipped.
fn clipped_hook(
    canvas: &HtmlCanvasElement,
    kind: ChartKind,
    scene: &Scene,
    layout: Option<&Layout>,
) {
    let labels = layout.map_or_else(Vec::new, |l| aeropad_charts::clipped_labels(kind, scene, l));
    dom::set_attr(canvas, "data-clipped", &labels.join("|"));
    let drawn = if layout.is_some() { "chart" } else { "message" };
    dom::set_attr(canvas, "data-drawn", drawn);
}

/// The primary curve's note (one physical sentence) in `#curve-note`, hidden without one.
fn curve_note(ui: &Ui, scene: &Scene) {
    let primary = scene
        .series
        .iter()
        .find(|s| s.primary)
        .or(scene.series.first());
    let note = primary
        .and_then(|s| s.curve.note.as_ref())
        .map(|n| n.to_string());
    set_text(&ui.curve_note, note.as_deref().unwrap_or(""));
    dom::set_hidden(&ui.curve_note, note.is_none());
}

/// Draw `kind` on `canvas` (`None`: not laid out, or it could not be drawn).
fn draw_chart(
    canvas: &HtmlCanvasElement,
    kind: ChartKind,
    scene: &Scene,
    dpr: f64,
) -> Option<Layout> {
    let root = canvas_root(canvas, dpr)?;
    match aeropad_charts::draw(&root, kind, scene) {
        Ok(layout) => Some(layout),
        Err(e) => {
            if let Err(e2) = aeropad_charts::draw_message(&root, &e.to_string(), scene) {
                log_error(
                    "cannot draw a chart",
                    &JsValue::from_str(&format!("{e}; {e2}")),
                );
            }
            None
        }
    }
}

/// The device's pixel ratio, within 0.5 … 8.
pub fn device_pixel_ratio() -> f64 {
    dom::window()
        .map_or(1.0, |w| w.device_pixel_ratio())
        .clamp(0.5, 8.0)
}
