//! The pressure map's canvas (`#chart-pressure`): the drawn field with its
//! summary line, its note when there is no field, and the test hooks
//! `data-field-seq` (fields drawn) and `data-field-ms` (the worker's time for the field).

use crate::core::film::pressure::{self, map_of};
use crate::core::model::Model;
use crate::shell::charts::root::{canvas_message, canvas_root};
use crate::shell::dom::set_text;
use crate::shell::ui::Ui;
use aeropad_charts::pressure::{draw_pressure_image, HeatImage, PressureLayout};
use wasm_bindgen::{Clamped, JsCast};
use web_sys::{CanvasRenderingContext2d, HtmlCanvasElement, ImageData};

/// Draw the field of `m.field_view` (nothing before the first one); `far`: only its
/// texts and hooks, not the canvas (far from the screen: [`crate::core::charts::near`]).
/// Returns its layout if it drew the canvas (`Some(None)`: a message).
pub fn pressure(ui: &Ui, m: &Model, dpr: f64, far: bool) -> Option<Option<PressureLayout>> {
    let view = m.field_view.as_ref()?;
    let p = &ui.pressure;
    set_text(&p.summary, &pressure::summary(view));
    let _ = p
        .canvas
        .set_attribute("data-field-seq", &m.field_seq.to_string());
    let _ = p
        .canvas
        .set_attribute("data-field-ms", &format!("{:.1}", view.ms));
    let sol = match &view.result {
        Ok(sol) => sol,
        Err(e) => {
            let text = format!("Pressure map: {}", e.message);
            set_text(&p.note, &text);
            p.note.set_hidden(false);
            if !far {
                canvas_message(&p.canvas, &text, m.dark, dpr);
            }
            return Some(None);
        }
    };
    if !p.note.hidden() {
        p.note.set_text_content(None);
        p.note.set_hidden(true);
    }
    if far {
        return None;
    }
    let root = canvas_root(&p.canvas, dpr)?;
    let map = map_of(sol, &view.params, m.dark, dpr);
    // The image goes straight to the canvas: what the backend collected is drawn first.
    let put = |img: &HeatImage| {
        root.present().map_err(|e| e.to_string())?;
        put_image(&p.canvas, img)
    };
    Some(match draw_pressure_image(&root, &map, put) {
        Ok(layout) => Some(layout),
        Err(e) => {
            canvas_message(&p.canvas, &e.to_string(), m.dark, dpr);
            None
        }
    })
}

/// Write the heat map's pixels on `canvas` at once (one `putImageData`, where
/// a rectangle a block cost the canvas ~12 800 colour strings and fills a draw).
fn put_image(canvas: &HtmlCanvasElement, img: &HeatImage) -> Result<(), String> {
    let why = |e: wasm_bindgen::JsValue| format!("{e:?}");
    let ctx = canvas
        .get_context("2d")
        .map_err(why)?
        .and_then(|c| c.dyn_into::<CanvasRenderingContext2d>().ok())
        .ok_or_else(|| "no 2-D context".to_string())?;
    let (w, h) = img.size;
    let data =
        ImageData::new_with_u8_clamped_array_and_sh(Clamped(&img.rgba), w, h).map_err(why)?;
    ctx.put_image_data(&data, f64::from(img.at.0), f64::from(img.at.1))
        .map_err(why)
}

/// The hover readout of the drawn map at the pointer (empty off the map).
pub fn hover_text(m: &Model) -> String {
    let (Some(view), Some(layout), Some((x, y))) =
        (&m.field_view, &m.pressure_layout, m.pressure_hover)
    else {
        return String::new();
    };
    let Ok(sol) = &view.result else {
        return String::new();
    };
    // The map's values only (the style does not matter for the readout).
    let map = map_of(sol, &view.params, m.dark, 1.0);
    pressure::hover_text(&map, layout, x, y)
}
