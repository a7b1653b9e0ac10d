//! What leaves the page: the address bar (`history.replaceState`), the link copied to
//! the clipboard, the curves as CSV and a chart as PNG (SVG: [`crate::shell::classroom`]).

use crate::core::charts::canvases::CHARTS;
use crate::core::model::Model;
use crate::shell::dom::{self, log_error, set_text, JsResult};
use crate::shell::ui::Ui;
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;

/// Write `query` (no `?`) into the address bar, keeping the path and the hash.
pub fn write_url(query: &str) {
    let result = (|| -> JsResult<()> {
        let w = dom::window()?;
        let loc = w.location();
        let (path, hash) = (loc.pathname()?, loc.hash()?);
        let mut url = path.clone();
        if !query.is_empty() {
            url.push('?');
            url.push_str(query);
        }
        url.push_str(&hash);
        if format!("{path}{}{hash}", loc.search()?) == url {
            return Ok(());
        }
        w.history()?
            .replace_state_with_url(&JsValue::NULL, "", Some(&url))
    })();
    if let Err(e) = result {
        log_error("cannot update the address bar", &e);
    }
}

/// Show the page's link in the share box and copy it to the clipboard (or say to copy
/// it from the field where there is no clipboard).
pub fn copy_link(ui: &Ui) {
    let href = dom::window()
        .and_then(|w| w.location().href())
        .unwrap_or_default();
    ui.share.panel.set_hidden(false);
    copy_text(
        &href,
        &ui.share.url,
        &ui.share.msg,
        "Link copied to the clipboard.",
    );
}

/// Put `text` in `field` and copy it to the clipboard, then say `done` in `msg` (or,
/// where there is no clipboard, say to copy it from the field and select it).
pub fn copy_text(
    text: &str,
    field: &web_sys::HtmlInputElement,
    msg: &web_sys::Element,
    done: &str,
) {
    field.set_value(text);
    let fallback = {
        let (field, msg) = (field.clone(), msg.clone());
        move || {
            set_text(
                &msg,
                "The clipboard is not available here: copy the text from the field above.",
            );
            field.select();
        }
    };
    let clipboard = dom::window()
        .ok()
        .map(|w| w.navigator())
        .and_then(|n| js_sys::Reflect::get(&n, &JsValue::from_str("clipboard")).ok())
        .filter(|c| !c.is_undefined() && !c.is_null());
    let Some(clipboard) = clipboard else {
        fallback();
        return;
    };
    let clipboard: web_sys::Clipboard = clipboard.unchecked_into();
    let (msg, done) = (msg.clone(), done.to_string());
    let ok = Closure::once_into_js(move |_: JsValue| {
        set_text(&msg, &done);
    });
    let err = Closure::once_into_js(move |_: JsValue| fallback());
    // `promise.then(ok, err)` with one-shot closures (freed after they run).
    let promise = clipboard.write_text(text);
    let then = js_sys::Reflect::get(&promise, &JsValue::from_str("then"))
        .ok()
        .and_then(|f| f.dyn_into::<js_sys::Function>().ok());
    match then {
        Some(then) => {
            if let Err(e) = then.call2(&promise, &ok, &err) {
                log_error("clipboard", &e);
            }
        }
        None => log_error(
            "clipboard",
            &JsValue::from_str("writeText did not return a promise"),
        ),
    }
}

/// Download the drawn curves as `aeropad-curves.csv` (nothing before the first answer).
pub fn csv(ui: &Ui, m: &Model) -> JsResult<()> {
    let Some(scene) = m.scene.as_ref() else {
        return Ok(());
    };
    let params = m.drawn_curves.as_ref().map_or(m.state.params, |(p, _)| *p);
    let text = crate::core::csv::curves_csv(
        &params,
        scene
            .series
            .iter()
            .map(|s| (s.label.as_str(), &s.curve))
            .chain(scene.passive.as_ref().map(|c| ("passive", c))),
    );
    download_text(
        &ui.doc,
        &text,
        "text/csv;charset=utf-8",
        "aeropad-curves.csv",
    )
}

/// Download `text` as a file of type `mime` named `file` (Blob + object URL).
pub fn download_text(doc: &web_sys::Document, text: &str, mime: &str, file: &str) -> JsResult<()> {
    let parts = js_sys::Array::of1(&JsValue::from_str(text));
    let opts = web_sys::BlobPropertyBag::new();
    opts.set_type(mime);
    let blob = web_sys::Blob::new_with_str_sequence_and_options(&parts, &opts)?;
    dom::download_blob(doc, &blob, file)
}

/// Download steady chart `n` as `aeropad-<name>.png`.
pub fn png(ui: &Ui, n: usize) {
    let (Some(canvas), Some((_, _, name))) = (ui.charts.canvases.get(n), CHARTS.get(n)) else {
        return;
    };
    let doc = ui.doc.clone();
    let file = format!("aeropad-{name}.png");
    let cb = Closure::once_into_js(move |blob: Option<web_sys::Blob>| {
        if let Some(blob) = blob {
            if let Err(e) = dom::download_blob(&doc, &blob, &file) {
                log_error("PNG download failed", &e);
            }
        }
    });
    if let Err(e) = canvas.to_blob(cb.unchecked_ref()) {
        log_error("PNG export failed", &e);
    }
}
