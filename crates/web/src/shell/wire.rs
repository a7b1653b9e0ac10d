//! Every long-lived DOM listener of the page: each turns its event into one [`Msg`]
//! (reading only what the event or its own element says) and sends it.

use crate::core::charts::canvases::CHARTS;
use crate::core::msg::{chart_key, ChartMsg, LabMsg, Msg, ParamMsg, PlayAction};
use crate::shell::dom::{self, listen, JsResult};
use crate::shell::send::Sender;
use crate::shell::ui::Ui;
use aeropad_charts::ChartKind;
use aeropad_worker::protocol::TuneTarget;
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;
use web_sys::{Event, EventTarget, HtmlCanvasElement, KeyboardEvent, MouseEvent, PointerEvent};

/// Wire every control, chart, button and the environment (size, colour scheme).
pub fn all(ui: &Ui, d: &Sender) -> JsResult<()> {
    controls(ui, d)?;
    charts(ui, d)?;
    actions(ui, d)?;
    lab(ui, d)?;
    environment(ui, d)
}

/// Send `make(event)` on each `event` at `target` (no message: `None`).
fn on<E: JsCast + 'static>(
    target: &EventTarget,
    event: &str,
    d: &Sender,
    make: impl Fn(&E) -> Option<Msg> + 'static,
) -> JsResult<()> {
    let d = d.clone();
    listen(target, event, move |ev: E| {
        if let Some(msg) = make(&ev) {
            d.send(msg);
        }
    })
}

/// Send `make(el)` on each `event` at `el` (a message from the element's own value).
fn on_el<T: AsRef<EventTarget> + Clone + 'static>(
    el: &T,
    event: &str,
    d: &Sender,
    make: impl Fn(&T) -> Msg + 'static,
) -> JsResult<()> {
    let own = el.clone();
    on(el.as_ref(), event, d, move |_: &Event| Some(make(&own)))
}

/// Send `msg` on each `event` at `target`.
fn on_msg(target: &EventTarget, event: &str, d: &Sender, msg: Msg) -> JsResult<()> {
    on(target, event, d, move |_: &Event| Some(msg.clone()))
}

fn controls(ui: &Ui, d: &Sender) -> JsResult<()> {
    for (key, c) in ui.controls.iter().enumerate() {
        on_el(&c.range, "input", d, move |e| {
            Msg::Param(ParamMsg::Range {
                key,
                value: e.value_as_number(),
            })
        })?;
        on_el(&c.number, "input", d, move |e| {
            Msg::Param(ParamMsg::Typed {
                key,
                text: e.value(),
            })
        })?;
        on_msg(
            &c.number,
            "change",
            d,
            Msg::Param(ParamMsg::TypingDone(key)),
        )?;
        on_msg(&c.reset, "click", d, Msg::Param(ParamMsg::ResetKey(key)))?;
    }
    for (name, button) in &ui.presets {
        on_msg(button, "click", d, Msg::Param(ParamMsg::Preset(name)))?;
    }
    on_el(&ui.film, "change", d, |e| Msg::Film(e.value()))?;
    on_msg(&ui.reset_all, "click", d, Msg::Param(ParamMsg::ResetAll))
}

fn charts(ui: &Ui, d: &Sender) -> JsResult<()> {
    for (chart, canvas) in ui.charts.canvases.iter().enumerate() {
        for event in ["pointermove", "pointerdown"] {
            let c = canvas.clone();
            on(canvas, event, d, move |ev: &PointerEvent| {
                let (x, y) = backend_px(&c, ev.offset_x() as f64, ev.offset_y() as f64);
                Some(Msg::Chart(ChartMsg::Pointer { chart, x, y }))
            })?;
        }
        // Points are ordered by P1 (load rising, gap falling): on the gap charts "right"
        // (towards larger gaps) is backwards along the curve.
        let sign: isize = if CHARTS[chart].0 == ChartKind::Membrane {
            1
        } else {
            -1
        };
        on(canvas, "keydown", d, move |ev: &KeyboardEvent| {
            let msg = chart_key(&ev.key(), ev.shift_key(), sign)?;
            ev.prevent_default();
            Some(msg)
        })?;
    }
    let c = ui.pressure.canvas.clone();
    for event in ["pointermove", "pointerdown"] {
        let c = c.clone();
        on(&ui.pressure.canvas, event, d, move |ev: &PointerEvent| {
            let at = backend_px(&c, ev.offset_x() as f64, ev.offset_y() as f64);
            Some(Msg::PressurePointer(Some(at)))
        })?;
    }
    on(&c, "pointerleave", d, |_: &PointerEvent| {
        Some(Msg::PressurePointer(None))
    })?;
    let c = ui.charts.canvases[0].clone();
    on(
        &ui.charts.canvases[0],
        "click",
        d,
        move |ev: &MouseEvent| {
            let (x, y) = backend_px(&c, ev.offset_x() as f64, ev.offset_y() as f64);
            Some(Msg::Chart(ChartMsg::LoadChartClick { x, y }))
        },
    )
}

fn actions(ui: &Ui, d: &Sender) -> JsResult<()> {
    on_msg(&ui.share.button, "click", d, Msg::CopyLink)?;
    on_msg(&ui.export_csv, "click", d, Msg::ExportCsv)?;
    for (n, button) in ui.charts.png_buttons.iter().enumerate() {
        on_msg(button, "click", d, Msg::ExportPng(n))?;
    }
    Ok(())
}

fn lab(ui: &Ui, d: &Sender) -> JsResult<()> {
    let lab = &ui.lab;
    on_el(&lab.load, "input", d, |e| {
        Msg::Lab(LabMsg::LoadRange(e.value_as_number()))
    })?;
    on_el(&lab.load_num, "input", d, |e| {
        Msg::Lab(LabMsg::LoadTyped(e.value()))
    })?;
    on_el(&lab.step, "input", d, |e| {
        Msg::Lab(LabMsg::StepRange(e.value_as_number()))
    })?;
    on_el(&lab.step_num, "input", d, |e| {
        Msg::Lab(LabMsg::StepTyped(e.value()))
    })?;
    on_msg(
        &lab.play,
        "click",
        d,
        Msg::Chart(ChartMsg::Play(PlayAction::Play)),
    )?;
    on_msg(
        &lab.pause,
        "click",
        d,
        Msg::Chart(ChartMsg::Play(PlayAction::Pause)),
    )?;
    on_msg(
        &lab.restart,
        "click",
        d,
        Msg::Chart(ChartMsg::Play(PlayAction::Restart)),
    )?;
    on_el(&lab.speed, "change", d, |e| {
        Msg::Chart(ChartMsg::Speed(e.value()))
    })?;
    on_el(&lab.duration, "change", d, |e| {
        Msg::Lab(LabMsg::Duration(e.value()))
    })?;
    let target = lab.tune_target.clone();
    on(&lab.find_infinite, "click", d, move |_: &Event| {
        let t = if target.value() == "xn" {
            TuneTarget::Xn
        } else {
            TuneTarget::Km
        };
        Some(Msg::Lab(LabMsg::FindInfinite(t)))
    })?;
    on_msg(&lab.pin, "click", d, Msg::Lab(LabMsg::Pin))
}

fn environment(ui: &Ui, d: &Sender) -> JsResult<()> {
    let window = dom::window()?;
    // Size changes of any chart (layout, rotation, zoom) → its size noted for the
    // drawing (no layout read when a chart is drawn), and a redraw at the new size.
    let d1 = d.clone();
    let on_resize = Closure::<dyn FnMut(js_sys::Array)>::new(move |entries: js_sys::Array| {
        for entry in entries.iter() {
            let entry: web_sys::ResizeObserverEntry = entry.unchecked_into();
            if let Ok(canvas) = entry.target().dyn_into::<HtmlCanvasElement>() {
                let rect = entry.content_rect();
                crate::shell::charts::root::note_css_size(&canvas, (rect.width(), rect.height()));
            }
        }
        d1.send(Msg::Chart(ChartMsg::Resized));
    });
    let observer = web_sys::ResizeObserver::new(on_resize.as_ref().unchecked_ref())?;
    on_resize.forget();
    let lab = &ui.lab;
    let all = ui
        .charts
        .canvases
        .iter()
        .chain(lab.step_canvases.iter())
        .chain([&lab.dynstiff, &lab.schematic]);
    for canvas in all {
        observer.observe(canvas);
    }
    lab_visibility(ui, d)?;
    canvas_nearness(ui, d)?;
    // A printed page shows every canvas: the far ones are painted first.
    on_msg(&window, "beforeprint", d, Msg::Print)?;
    // devicePixelRatio changes (zoom, moving to another screen) fire `resize`.
    on_msg(&window, "resize", d, Msg::Chart(ChartMsg::Resized))?;
    if let Some(mq) = window.match_media("(prefers-color-scheme: dark)")? {
        let m = mq.clone();
        on(&mq, "change", d, move |_: &Event| {
            Some(Msg::Chart(ChartMsg::Theme(m.matches())))
        })?;
    }
    Ok(())
}

/// Whether the lab panel is on screen → `ChartMsg::LabOnScreen` (its animation stops off
/// screen; in a hidden tab the browser stops the animation frames by itself).
fn lab_visibility(ui: &Ui, d: &Sender) -> JsResult<()> {
    let d1 = d.clone();
    let on_change = Closure::<dyn FnMut(js_sys::Array)>::new(move |entries: js_sys::Array| {
        let last = entries.iter().last();
        if let Some(e) = last.and_then(|e| e.dyn_into::<web_sys::IntersectionObserverEntry>().ok())
        {
            d1.send(Msg::Chart(ChartMsg::LabOnScreen(e.is_intersecting())));
        }
    });
    let observer = web_sys::IntersectionObserver::new(on_change.as_ref().unchecked_ref())?;
    on_change.forget();
    observer.observe(&ui.lab.lab);
    Ok(())
}

/// Which chart canvases come within half a screen of the viewport, or leave that band
/// → `ChartMsg::CanvasesSeen` ([`crate::core::charts::near`]: a far canvas is drawn when it comes near).
fn canvas_nearness(ui: &Ui, d: &Sender) -> JsResult<()> {
    use crate::core::charts::canvases::{Canvas, Canvases};
    let d1 = d.clone();
    let on_change = Closure::<dyn FnMut(js_sys::Array)>::new(move |entries: js_sys::Array| {
        let (mut near, mut far) = (Canvases::NONE, Canvases::NONE);
        for entry in entries.iter() {
            let entry: web_sys::IntersectionObserverEntry = entry.unchecked_into();
            let id = entry.target().id();
            if let Some(c) = Canvas::all().find(|c| c.id() == id) {
                // Entries come in time order: the last one of a canvas stands.
                near.remove(c);
                far.remove(c);
                let set = if entry.is_intersecting() {
                    &mut near
                } else {
                    &mut far
                };
                set.insert(c);
            }
        }
        d1.send(Msg::Chart(ChartMsg::CanvasesSeen { near, far }));
    });
    let options = web_sys::IntersectionObserverInit::new();
    options.set_root_margin(NEAR_MARGIN);
    let observer = web_sys::IntersectionObserver::new_with_options(
        on_change.as_ref().unchecked_ref(),
        &options,
    )?;
    on_change.forget();
    for c in Canvas::all() {
        observer.observe(ui.canvas(c));
    }
    Ok(())
}

/// How far from the viewport a canvas counts as near: half a screen above and below
/// (as `watchdog.js` for the previews).
const NEAR_MARGIN: &str = "50% 0px";

/// Pointer position (CSS px inside the canvas) → backend pixels of its backing store.
pub(crate) fn backend_px(canvas: &HtmlCanvasElement, x: f64, y: f64) -> (f64, f64) {
    let rect = canvas.get_bounding_client_rect();
    let scale = |backing: u32, css: f64| {
        if css > 0.0 {
            f64::from(backing) / css
        } else {
            1.0
        }
    };
    (
        x * scale(canvas.width(), rect.width()),
        y * scale(canvas.height(), rect.height()),
    )
}
