//! Every chart's drawing area: the page's one backend type, a canvas's backing store
//! sized to its CSS size × the device pixel ratio (the CSS size from the resize
//! observers' reports), and a message instead of a blank chart.

use crate::shell::charts::canvas::BatchedCanvas;
use crate::shell::dom::log_error;
use aeropad_charts::{EitherBackend, Scene, SvgBeside};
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
    /// (reading it from layout, `getBoundingClientRect`, forced a layout in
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
