//! The canvases: the four steady charts ([`draw`]), and the helpers every chart uses
//! (sizing the backing store, a message instead of a blank chart). A canvas that is not
//! laid out (hidden, zero size) is skipped until its next resize.

use crate::canvas::BatchedCanvas;
use crate::dom::{self, log_error, now_ms, set_text};
use crate::draw_lab;
use crate::effects::Draw;
use crate::fmt::sig;
use crate::model::Model;
use crate::near::{Canvas, Canvases};
use crate::ui::{Ui, CHARTS};
use aeropad_charts::{ChartKind, EitherBackend, Layout, Scene, SvgBeside};
use plotters::coord::Shift;
use plotters::drawing::DrawingArea;
use plotters::prelude::IntoDrawingArea;
use std::cell::RefCell;
use wasm_bindgen::JsValue;
use web_sys::HtmlCanvasElement;

/// The page's one backend type, for its canvases and its SVG downloads alike: every
/// chart is compiled once for it, not once per backend (`aeropad_charts::either`).
pub type PageBackend = SvgBeside<'static, BatchedCanvas>;

/// A canvas's drawing area at the device's pixel ratio.
pub type Root = DrawingArea<PageBackend, Shift>;

/// Draw what `what` asks for, but for the canvases it skips (far from the screen:
/// [`crate::near`]); then mark the stale canvases (`data-stale`).
pub fn draw(ui: &Ui, m: &mut Model, what: Draw) {
    let dpr = device_pixel_ratio();
    let all = CHARTS.len();
    let skip = what.skip;
    if what.steady {
        steady(ui, m, dpr, 0..all, skip);
    } else if let Some(i) = what.steady_part {
        steady(ui, m, dpr, i..i + 1, skip);
    }
    if what.dynstiff && !skip.contains(Canvas::Dynstiff) {
        draw_lab::dynstiff(ui, m, dpr);
    }
    let steps = aeropad_charts::StepKind::ALL.len();
    if what.lab_frame {
        draw_lab::frame(ui, m, dpr, 0..steps, skip);
    } else if let Some(i) = what.lab_part {
        draw_lab::frame(ui, m, dpr, i..i + 1, skip);
    }
    if what.schematic && !skip.contains(Canvas::Schematic) {
        draw_lab::schematic_now(ui, m, dpr);
    }
    if what.pressure {
        crate::draw_pressure::pressure(ui, m, dpr, skip.contains(Canvas::Pressure));
    }
    if let Some(c) = what.revive {
        revive(ui, m, dpr, c);
    }
    mark_stale(ui, m);
}

/// Draw stale canvas `c` alone, now that it is near the screen.
fn revive(ui: &Ui, m: &mut Model, dpr: f64, c: Canvas) {
    match c {
        Canvas::Steady(i) => {
            dress_scene(m, dpr);
            if let Some(scene) = m.scene.as_ref() {
                draw_steady_chart(ui, m.layouts.get_mut(i), scene, i, dpr);
            }
        }
        Canvas::Step(i) => draw_lab::frame(ui, m, dpr, i..i + 1, Canvases::NONE),
        Canvas::Dynstiff => draw_lab::dynstiff(ui, m, dpr),
        Canvas::Schematic => draw_lab::schematic_now(ui, m, dpr),
        Canvas::Pressure => crate::draw_pressure::pressure(ui, m, dpr, false),
    }
}

/// `data-stale` on the canvases a draw left out, written where it changed.
fn mark_stale(ui: &Ui, m: &mut Model) {
    let (stale, shown) = (m.near.stale, m.stale_marked);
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
    m.stale_marked = stale;
}

/// Make the model's scene (if there is one yet) the one the steady charts draw at
/// `dpr`: the picked point's marker, the theme, the lesson's zoom, the design's load
/// range. The default charts' previews in `web/preview/` are this scene's SVG.
pub fn dress_scene(m: &mut Model, dpr: f64) {
    let marker = m.picked_point();
    let zoom = m.lesson.chart_zoom();
    let (dark, load_range) = (m.dark, m.state.design.and_then(|d| d.load_range()));
    if let Some(scene) = m.scene.as_mut() {
        scene.scale = dpr * zoom;
        scene.dark = dark;
        scene.marker = marker;
        scene.load_range = load_range;
    }
}

/// The steady charts `charts` (indices into [`CHARTS`]) of the current scene at the
/// canvases' current size; with the last of them the status line and the test hooks
/// `data-render-seq` and `data-curves-seq` (a redraw in parts completes with its last).
fn steady(ui: &Ui, m: &mut Model, dpr: f64, charts: std::ops::Range<usize>, skip: Canvases) {
    let t0 = now_ms();
    dress_scene(m, dpr);
    let Some(scene) = m.scene.as_mut() else {
        return;
    };
    for i in charts.clone() {
        if !skip.contains(Canvas::Steady(i)) {
            draw_steady_chart(ui, m.layouts.get_mut(i), scene, i, dpr);
        }
    }
    // The time of the redraw's earlier parts, if it came in parts.
    let draw_ms = std::mem::take(&mut m.steady_part_ms) + now_ms() - t0;
    if charts.end < CHARTS.len() {
        m.steady_part_ms = draw_ms;
        return;
    }
    curve_note(ui, scene);
    let _ = ui
        .body
        .set_attribute("data-render-seq", &m.render_seq.to_string());
    let _ = ui
        .body
        .set_attribute("data-curves-seq", &m.curves_seq.to_string());
    crate::classroom_dom::after_steady(ui, m);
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

/// Steady chart `i` of `scene`, its layout kept in `layout` (for picking) and its hooks.
fn draw_steady_chart(
    ui: &Ui,
    layout: Option<&mut Option<Layout>>,
    scene: &Scene,
    i: usize,
    dpr: f64,
) {
    let (kind, canvas) = (CHARTS[i].0, &ui.charts.canvases[i]);
    let drawn = draw_chart(canvas, kind, scene, dpr);
    clipped_hook(canvas, kind, scene, drawn.as_ref());
    if let Some(layout) = layout {
        *layout = drawn;
    }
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

/// Size `canvas`'s backing store to its CSS size × `dpr` and give its drawing area
/// (`None`: the canvas is not laid out, e.g. hidden).
pub fn canvas_root(canvas: &HtmlCanvasElement, dpr: f64) -> Option<Root> {
    let (css_w, css_h) = css_size(canvas);
    let (w, h) = ((css_w * dpr).round() as u32, (css_h * dpr).round() as u32);
    if w == 0 || h == 0 {
        return None;
    }
    if canvas.width() != w {
        canvas.set_width(w);
    }
    if canvas.height() != h {
        canvas.set_height(h);
    }
    Some(EitherBackend::Left(BatchedCanvas::new(canvas.clone())?).into_drawing_area())
}

thread_local! {
    /// The CSS size of each observed canvas, as its resize observer last reported it
    /// (issue 13: reading it from layout, `getBoundingClientRect`, forced a layout in
    /// every redraw of a drag, 0.7 ms a move at 1× in `scripts/profile-drag.mjs`).
    static CSS_SIZES: RefCell<Vec<(HtmlCanvasElement, (f64, f64))>> = const { RefCell::new(Vec::new()) };
}

/// Note `canvas`'s CSS size (width, height) \[px\]: a resize observer's report
/// (`wire.rs`), which comes after every layout that changed it and before its paint.
pub fn note_css_size(canvas: &HtmlCanvasElement, size: (f64, f64)) {
    CSS_SIZES.with(|sizes| {
        let mut sizes = sizes.borrow_mut();
        match sizes.iter_mut().find(|(c, _)| c == canvas) {
            Some((_, noted)) => *noted = size,
            None => sizes.push((canvas.clone(), size)),
        }
    });
}

/// `canvas`'s CSS size: its resize observer's last report, else (not observed, or not
/// laid out at that report: just shown) from layout.
fn css_size(canvas: &HtmlCanvasElement) -> (f64, f64) {
    let noted = CSS_SIZES.with(|sizes| {
        let sizes = sizes.borrow();
        sizes
            .iter()
            .find(|(c, _)| c == canvas)
            .map(|(_, size)| *size)
    });
    match noted {
        Some((w, h)) if w > 0.0 && h > 0.0 => (w, h),
        _ => {
            let rect = canvas.get_bounding_client_rect();
            (rect.width(), rect.height())
        }
    }
}

/// Write `message` on the canvas (a chart that cannot be drawn says why, never blank).
pub fn canvas_message(canvas: &HtmlCanvasElement, message: &str, dark: bool, dpr: f64) {
    let Some(root) = canvas_root(canvas, dpr) else {
        return;
    };
    let style = Scene {
        dark,
        scale: dpr,
        ..Scene::default()
    };
    if let Err(e) = aeropad_charts::draw_message(&root, message, &style) {
        log_error("cannot draw a message", &JsValue::from_str(&e.to_string()));
    }
}

fn device_pixel_ratio() -> f64 {
    dom::window()
        .map_or(1.0, |w| w.device_pixel_ratio())
        .clamp(0.5, 8.0)
}
