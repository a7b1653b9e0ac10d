//! Small DOM helpers for the page: element lookup and creation, text-only content
//! (nothing is ever inserted as HTML), long-lived event listeners and downloads.

use crate::core::fmt::field_text;
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;
use web_sys::{Document, Element, EventTarget, HtmlElement, HtmlInputElement, Window};

/// Result of a DOM call (errors are JS exceptions).
pub type JsResult<T> = Result<T, JsValue>;

/// The global `window`.
pub fn window() -> JsResult<Window> {
    web_sys::window()
        .ok_or_else(|| JsValue::from_str("no window: the page must run in a browser tab"))
}

/// The `document`.
pub fn document() -> JsResult<Document> {
    window()?
        .document()
        .ok_or_else(|| JsValue::from_str("no document"))
}

/// The element with `id`, as type `T`.
pub fn by_id<T: JsCast>(doc: &Document, id: &str) -> JsResult<T> {
    doc.get_element_by_id(id)
        .ok_or_else(|| JsValue::from_str(&format!("index.html lacks #{id}")))?
        .dyn_into::<T>()
        .map_err(|_| JsValue::from_str(&format!("#{id} has an unexpected element type")))
}

/// A new element `tag` as type `T`, with a `class` (empty: none).
pub fn create<T: JsCast>(doc: &Document, tag: &str, class: &str) -> JsResult<T> {
    let el = doc.create_element(tag)?;
    if !class.is_empty() {
        el.set_class_name(class);
    }
    el.dyn_into::<T>()
        .map_err(|_| JsValue::from_str(&format!("<{tag}> has an unexpected element type")))
}

/// Append a text node (the only way text from the model or the URL enters the page).
pub fn append_text(doc: &Document, parent: &Element, text: &str) -> JsResult<()> {
    parent.append_child(&doc.create_text_node(text))?;
    Ok(())
}

/// Replace the content of `el` by plain text (left alone when it already is that text:
/// a write would invalidate the layout for nothing, and every drag move writes the
/// same labels again).
pub fn set_text(el: &Element, text: &str) {
    if el.text_content().as_deref() != Some(text) {
        el.set_text_content(Some(text));
    }
}

/// Set attribute `name` of `el` to `value`, unless it already has it (as [`set_text`]).
pub fn set_attr(el: &Element, name: &str, value: &str) {
    if el.get_attribute(name).as_deref() != Some(value) {
        // Only fails for an invalid attribute name, which the callers never pass.
        let _ = el.set_attribute(name, value);
    }
}

/// Listen to `event` on `target` for the page's lifetime.
pub fn listen<E, F>(target: &EventTarget, event: &str, handler: F) -> JsResult<()>
where
    E: JsCast + 'static,
    F: FnMut(E) + 'static,
{
    let mut handler = handler;
    let closure = Closure::<dyn FnMut(web_sys::Event)>::new(move |ev: web_sys::Event| {
        if let Ok(ev) = ev.dyn_into::<E>() {
            handler(ev);
        }
    });
    target.add_event_listener_with_callback(event, closure.as_ref().unchecked_ref())?;
    // The listener lives as long as the page.
    closure.forget();
    Ok(())
}

/// Set an input's value, unless it already has it (as [`set_text`]).
pub fn set_value(el: &HtmlInputElement, value: &str) {
    if el.value() != value {
        el.set_value(value);
    }
}

/// Show the number `v` (display units) in a number field, rounded as the page shows
/// numbers ([`field_text`]), unless the field's text already is `v` (within float
/// rounding): a value the user typed stays as typed, while typing and after.
pub fn set_number(el: &HtmlInputElement, v: f64) {
    let typed = el
        .value()
        .trim()
        .parse::<f64>()
        .is_ok_and(|t| (t - v).abs() <= 1e-12 * v.abs());
    if !typed {
        set_value(el, &field_text(v));
    }
}

/// Show or hide an element (the `hidden` attribute), unless it already is (as
/// [`set_text`]).
pub fn set_hidden(el: &HtmlElement, hidden: bool) {
    if el.hidden() != hidden {
        el.set_hidden(hidden);
    }
}

/// Start downloading `url` as `filename` (a temporary `<a download>`).
pub fn download(doc: &Document, url: &str, filename: &str) -> JsResult<()> {
    let a: web_sys::HtmlAnchorElement = create(doc, "a", "")?;
    a.set_href(url);
    a.set_download(filename);
    a.set_hidden(true);
    let body = doc.body().ok_or_else(|| JsValue::from_str("no body"))?;
    body.append_child(&a)?;
    a.click();
    a.remove();
    Ok(())
}

/// Download `blob` as `filename`; the object URL is revoked a little later.
pub fn download_blob(doc: &Document, blob: &web_sys::Blob, filename: &str) -> JsResult<()> {
    let url = web_sys::Url::create_object_url_with_blob(blob)?;
    download(doc, &url, filename)?;
    let revoke = Closure::once_into_js(move || {
        // Revoking is best effort: a failure only keeps the blob alive.
        let _ = web_sys::Url::revoke_object_url(&url);
    });
    window()?
        .set_timeout_with_callback_and_timeout_and_arguments_0(revoke.unchecked_ref(), 10_000)?;
    Ok(())
}

/// `performance.now()` \[ms\], or `Date.now()` where there is no Performance object.
pub fn now_ms() -> f64 {
    web_sys::window()
        .and_then(|w| w.performance())
        .map_or_else(js_sys::Date::now, |p| p.now())
}

/// Log an error to the console with a prefix (for failures that have no UI place).
pub fn log_error(what: &str, err: &JsValue) {
    web_sys::console::error_2(&JsValue::from_str(&format!("aeropad: {what}")), err);
}
