//! The page's elements: the static skeleton of index.html looked up by id, with one
//! labelled slider + number field + reset button per row of
//! [`aeropad_model::params::KEYS`] (label, unit, range, step), written into index.html
//! from the table and kept equal to it by a test (`ui/html.rs`).

#[cfg(test)]
mod html;

use crate::core::charts::canvases::{CHARTS, STEP_CANVASES};
use crate::core::fmt::{sig, MAX_DIGITS};
use crate::core::state::unit_suffix;
use crate::shell::dom::{self, by_id, JsResult};
use aeropad_model::params::{Key, Params, KEYS};
use aeropad_model::query::format_number;
use std::cell::RefCell;
use web_sys::{
    Document, Element, HtmlButtonElement, HtmlCanvasElement, HtmlElement, HtmlInputElement,
};

/// The four steady charts: their section, canvases and PNG buttons.
#[derive(Debug, Clone)]
pub struct ChartsUi {
    /// `#charts` (`aria-busy` while computing; `data-folds`, `data-unstable-points`).
    pub section: HtmlElement,
    /// The chart canvases, in [`CHARTS`] order.
    pub canvases: [HtmlCanvasElement; CHARTS.len()],
    /// The PNG buttons, in [`CHARTS`] order.
    pub png_buttons: [HtmlButtonElement; CHARTS.len()],
}

impl ChartsUi {
    fn build(doc: &Document) -> JsResult<ChartsUi> {
        let mut canvases = Vec::new();
        let mut png_buttons = Vec::new();
        for (_, id, file) in CHARTS {
            canvases.push(by_id(doc, id)?);
            png_buttons.push(by_id(doc, &format!("png-{file}"))?);
        }
        let one_each = || wasm_bindgen::JsValue::from_str("one canvas and button per chart");
        Ok(ChartsUi {
            section: by_id(doc, "charts")?,
            canvases: canvases.try_into().map_err(|_| one_each())?,
            png_buttons: png_buttons.try_into().map_err(|_| one_each())?,
        })
    }
}

/// The controls of one key.
#[derive(Debug, Clone)]
pub struct Control {
    /// Its table row.
    pub key: &'static Key,
    /// Range slider, id = the key (`#km`).
    pub range: HtmlInputElement,
    /// Number field, id `<key>-num`.
    pub number: HtmlInputElement,
    /// Reset button, id `<key>-reset`.
    pub reset: HtmlButtonElement,
    /// Field error message, id `<key>-err` (hidden when empty).
    pub error: HtmlElement,
    /// The value (display units) and its text the slider last showed: a drag move
    /// shows every control, and only the dragged one changes.
    shown: RefCell<Option<(f64, String)>>,
}

/// The readout panel's value cells.
#[derive(Debug, Clone)]
pub struct Readout {
    /// Series label.
    pub series: Element,
    /// Gap h \[µm\].
    pub h: Element,
    /// Load F \[N\].
    pub load: Element,
    /// Stiffness k \[N/µm\].
    pub k: Element,
    /// Air consumption Q \[Nl/min\].
    pub q: Element,
    /// Valve pressure P1 \[MPa\].
    pub p1: Element,
    /// Membrane–nozzle distance x \[µm\].
    pub x: Element,
    /// Zone.
    pub zone: Element,
}

/// The operating-point panel, the step-force lab, the stability view and the pins.
#[derive(Debug, Clone)]
pub struct LabUi {
    /// Operating load slider \[N\] (`#load`) and its number field (`#load-num`).
    pub load: HtmlInputElement,
    /// See `load`.
    pub load_num: HtmlInputElement,
    /// Load step slider \[N\] (`#step`) and its number field (`#step-num`).
    pub step: HtmlInputElement,
    /// See `step`.
    pub step_num: HtmlInputElement,
    /// Operating point readouts: gap, k, passive term, valve term, D, zone, stability,
    /// critical mass, and the sentence.
    pub op: [Element; 9],
    /// Tuning target (`km` / `xn`) and the button.
    pub tune_target: web_sys::HtmlSelectElement,
    /// "Find infinite stiffness".
    pub find_infinite: HtmlButtonElement,
    /// What the tuning did.
    pub tune_status: HtmlElement,
    /// "Pin this configuration".
    pub pin: HtmlButtonElement,
    /// The list of pins.
    pub pins: HtmlElement,
    /// The lab's container (carries `data-step-state` and `data-step-t`).
    pub lab: HtmlElement,
    /// Play, pause, restart.
    pub play: HtmlButtonElement,
    /// See `play`.
    pub pause: HtmlButtonElement,
    /// See `play`.
    pub restart: HtmlButtonElement,
    /// Slow-motion factor (simulated seconds per real second).
    pub speed: web_sys::HtmlSelectElement,
    /// Simulated duration \[s\].
    pub duration: web_sys::HtmlSelectElement,
    /// Step readouts: time, gap now, final gap, predicted gap, outcome.
    pub step_ro: [Element; 5],
    /// The four step charts, in [`STEP_CANVASES`] order.
    pub step_canvases: Vec<HtmlCanvasElement>,
    /// The dynamic stiffness chart.
    pub dynstiff: HtmlCanvasElement,
    /// The schematic.
    pub schematic: HtmlCanvasElement,
}

/// Every element the page drives.
#[derive(Debug, Clone)]
pub struct Ui {
    /// The document.
    pub doc: Document,
    /// `<body>` (carries `data-render-seq`).
    pub body: HtmlElement,
    /// The four steady charts.
    pub charts: ChartsUi,
    /// One control per key, in [`KEYS`] order.
    pub controls: Vec<Control>,
    /// Preset buttons (`data-preset` = name).
    pub presets: Vec<(&'static str, HtmlButtonElement)>,
    /// Description of the active preset.
    pub preset_desc: HtmlElement,
    /// The film-model select.
    pub film: web_sys::HtmlSelectElement,
    /// Where link problems are listed (each a `role="alert"` paragraph).
    pub link_alerts: HtmlElement,
    /// The worker's error (`role="alert"`), hidden when there is none.
    pub worker_alert: HtmlElement,
    /// Status line: computing time and point count.
    pub status: HtmlElement,
    /// The primary curve's note (`role="status"`), hidden when it has none.
    pub curve_note: HtmlElement,
    /// Readout cells.
    pub readout: Readout,
    /// "Reset all".
    pub reset_all: HtmlButtonElement,
    /// "Copy link" and the box that shows the link.
    pub share: ShareUi,
    /// "Download CSV".
    pub export_csv: HtmlButtonElement,
    /// The teaching panels.
    pub lab: LabUi,
    /// The pressure map.
    pub pressure: PressureUi,
}

/// "Copy link" and the box it opens.
#[derive(Debug, Clone)]
pub struct ShareUi {
    /// "Copy link".
    pub button: HtmlButtonElement,
    /// The box around the link, hidden until the first copy.
    pub panel: HtmlElement,
    /// Read-only field showing the link (the clipboard fallback).
    pub url: HtmlInputElement,
    /// What happened to the copy.
    pub msg: HtmlElement,
}

/// The pressure map's elements.
#[derive(Debug, Clone)]
pub struct PressureUi {
    /// `#chart-pressure` (carries `data-field-seq`, `data-field-ms`).
    pub canvas: HtmlCanvasElement,
    /// What the map shows: the operating point and the 2-D film's totals there.
    pub summary: HtmlElement,
    /// The hover readout of p.
    pub readout: HtmlElement,
    /// Why there is no map (`role="status"`: the 2-D film places exactly four
    /// orifices; with the 2-D film the curves' own failure is the worker alert), hidden
    /// when there is a map.
    pub note: HtmlElement,
}

impl Ui {
    /// The element of canvas `c` (one drawn only near the screen: [`crate::core::charts::near`]).
    pub fn canvas(&self, c: crate::core::charts::canvases::Canvas) -> &HtmlCanvasElement {
        use crate::core::charts::canvases::Canvas;
        match c {
            Canvas::Steady(i) => &self.charts.canvases[i],
            Canvas::Step(i) => &self.lab.step_canvases[i],
            Canvas::Dynstiff => &self.lab.dynstiff,
            Canvas::Schematic => &self.lab.schematic,
            Canvas::Pressure => &self.pressure.canvas,
        }
    }

    /// Look up the skeleton, the parameter controls included.
    pub fn build(doc: &Document) -> JsResult<Ui> {
        let body = doc
            .body()
            .ok_or_else(|| wasm_bindgen::JsValue::from_str("no <body>"))?;
        let controls = KEYS
            .iter()
            .map(|key| find_control(doc, key))
            .collect::<JsResult<Vec<_>>>()?;
        let mut presets = Vec::new();
        for name in aeropad_model::presets::NAMES {
            presets.push((*name, by_id(doc, &format!("preset-{name}"))?));
        }
        Ok(Ui {
            doc: doc.clone(),
            body,
            charts: ChartsUi::build(doc)?,
            controls,
            presets,
            preset_desc: by_id(doc, "preset-desc")?,
            film: by_id(doc, "film")?,
            link_alerts: by_id(doc, "link-alerts")?,
            worker_alert: by_id(doc, "worker-alert")?,
            status: by_id(doc, "status")?,
            curve_note: by_id(doc, "curve-note")?,
            readout: Readout::build(doc)?,
            reset_all: by_id(doc, "reset-all")?,
            share: ShareUi {
                button: by_id(doc, "copy-link")?,
                panel: by_id(doc, "share")?,
                url: by_id(doc, "share-url")?,
                msg: by_id(doc, "share-msg")?,
            },
            pressure: PressureUi {
                canvas: by_id(doc, "chart-pressure")?,
                summary: by_id(doc, "pressure-summary")?,
                readout: by_id(doc, "pressure-readout")?,
                note: by_id(doc, "pressure-note")?,
            },
            export_csv: by_id(doc, "export-csv")?,
            lab: LabUi::build(doc)?,
        })
    }
}

impl Readout {
    /// The cells `#ro-<field>`.
    fn build(doc: &Document) -> JsResult<Readout> {
        let cell = |field: &str| by_id::<Element>(doc, &format!("ro-{field}"));
        Ok(Readout {
            series: cell("series")?,
            h: cell("h")?,
            load: cell("load")?,
            k: cell("k")?,
            q: cell("q")?,
            p1: cell("p1")?,
            x: cell("x")?,
            zone: cell("zone")?,
        })
    }
}

impl LabUi {
    fn build(doc: &Document) -> JsResult<LabUi> {
        let el = |id: &str| by_id::<Element>(doc, id);
        let mut step_canvases = Vec::new();
        for id in STEP_CANVASES {
            step_canvases.push(by_id(doc, id)?);
        }
        Ok(LabUi {
            load: by_id(doc, "load")?,
            load_num: by_id(doc, "load-num")?,
            step: by_id(doc, "step")?,
            step_num: by_id(doc, "step-num")?,
            op: [
                el("op-h-val")?,
                el("op-k")?,
                el("op-kp")?,
                el("op-kv")?,
                el("op-d")?,
                el("op-zone")?,
                el("op-stable")?,
                el("op-crit")?,
                el("op-sentence")?,
            ],
            tune_target: by_id(doc, "tune-target")?,
            find_infinite: by_id(doc, "find-infinite")?,
            tune_status: by_id(doc, "tune-status")?,
            pin: by_id(doc, "pin")?,
            pins: by_id(doc, "pins")?,
            lab: by_id(doc, "lab")?,
            play: by_id(doc, "step-play")?,
            pause: by_id(doc, "step-pause")?,
            restart: by_id(doc, "step-restart")?,
            speed: by_id(doc, "step-speed")?,
            duration: by_id(doc, "step-duration")?,
            step_ro: [
                el("step-time")?,
                el("step-gap")?,
                el("step-final")?,
                el("step-predicted")?,
                el("step-outcome")?,
            ],
            step_canvases,
            dynstiff: by_id(doc, "chart-dynstiff")?,
            schematic: by_id(doc, "schematic")?,
        })
    }
}

/// The control of `key` in `index.html` (generated there from the key table,
/// the test in `ui/html.rs` keeps it so).
fn find_control(doc: &Document, key: &'static Key) -> JsResult<Control> {
    let id = key.key;
    Ok(Control {
        key,
        range: by_id(doc, id)?,
        number: by_id(doc, &format!("{id}-num"))?,
        reset: by_id(doc, &format!("{id}-reset"))?,
        error: by_id(doc, &format!("{id}-err"))?,
        shown: RefCell::new(None),
    })
}

impl Control {
    /// Show `params`' value of this key in both fields (the slider's range is widened to
    /// hold a value outside its usual span; `keep_number` leaves the field being typed in alone).
    /// The slider holds the value in full; the number field shows it rounded, unless
    /// its text already is this value ([`dom::set_number`]).
    pub fn show(&self, params: &Params, keep_number: bool) {
        // Each write only when it changes something: a drag move shows every control
        // again, and ~10 DOM writes × 15 controls per move cost more than its curves.
        // A slider that still shows this value (the user may have moved it since) is
        // left as it is, and so are its bounds, text and reset button.
        let v = self.key.display(params);
        let mut shown = self.shown.borrow_mut();
        match shown.as_ref() {
            Some((was, text)) if was.to_bits() == v.to_bits() && self.range.value() == *text => {}
            _ => {
                *shown = Some((v, self.show_slider(v)));
            }
        }
        if !keep_number {
            dom::set_number(&self.number, v);
        }
    }

    /// Write `v` to the slider (bounds, value in full, spoken text rounded) and the
    /// reset button's at-default flag; the slider's value text.
    fn show_slider(&self, v: f64) -> String {
        let (lo, hi) = slider_bounds(self.key, v);
        dom::set_attr(&self.range, "min", &format_number(lo));
        dom::set_attr(&self.range, "max", &format_number(hi));
        let text = format_number(v);
        dom::set_value(&self.range, &text);
        let valuetext = format!("{}{}", sig(v, MAX_DIGITS), unit_suffix(self.key.unit));
        dom::set_attr(&self.range, "aria-valuetext", &valuetext);
        // Dimmed, not disabled: a disabled button would drop the keyboard focus just used to press it.
        let at_default = format_number(self.key.default_display()) == text;
        let flag = if at_default { "true" } else { "false" };
        dom::set_attr(&self.reset, "data-at-default", flag);
        text
    }

    /// Show or clear this field's error.
    pub fn set_error(&self, message: Option<&str>) {
        match message {
            Some(m) => {
                self.error.set_text_content(Some(m));
                self.error.set_hidden(false);
                let _ = self.number.set_attribute("aria-invalid", "true");
            }
            None if self.error.hidden() => {}
            None => {
                self.error.set_text_content(None);
                self.error.set_hidden(true);
                let _ = self.number.remove_attribute("aria-invalid");
            }
        }
    }
}

/// The slider's span while it shows `value` (display units): the table's suggested
/// span, widened to hold `value`, never beyond the allowed `min..=max`, so the slider
/// cannot produce a value the key table forbids.
pub fn slider_bounds(key: &Key, value: f64) -> (f64, f64) {
    let (lo, hi) = key.slider;
    (lo.min(value).max(key.min), hi.max(value).min(key.max))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sliders_stay_inside_the_allowed_range() {
        for k in KEYS {
            for v in [k.min, k.max, k.default_display(), k.slider.0, k.slider.1] {
                let (lo, hi) = slider_bounds(k, v);
                assert!(
                    k.min <= lo && lo <= v && v <= hi && hi <= k.max,
                    "{}: {v}",
                    k.key
                );
            }
            // A value outside the allowed range (never in the state) does not widen it.
            let (lo, hi) = slider_bounds(k, k.max * 10.0 + 1.0);
            assert!(hi <= k.max && lo >= k.min, "{}", k.key);
            assert_eq!(
                slider_bounds(k, k.default_display()).0,
                k.slider.0.min(k.default_display())
            );
        }
    }
}
