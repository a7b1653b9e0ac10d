//! The Tolerances panel's DOM side: a box a continuous key (`#tol-<key>`, written into
//! `index.html` from the key table by [`html`]: the main keys in plain view, the
//! others in a `<details>`), `#tol-spec`, `#tol-run`, `#tol-design`, `#tol-cancel`, the
//! progress, the `role="alert"` `#tol-alert`, the result, the spread histogram
//! `#chart-tol-hist` and the sensitivity bars `#chart-tol-sens` with their text
//! descriptions, and the tolerance worker ([`worker`]). Everything shown is read from
//! [`crate::core::tolerance::TolState`] and the page state.
//!
//! Test hooks on `#tolerance-panel`: `data-tol-state` (`idle`, `running`, `done`,
//! `failed`, `cancelled`), `data-tol-done` (samples evaluated in the running or last
//! study), `data-tol-ms` (the last study's time in the worker).

pub mod html;
pub mod worker;

use crate::core::model::Model;
use crate::core::msg::Msg;
use crate::core::state::tolerance::width_text;
use crate::core::tolerance::scene::{band_csv, histogram_scene, sensitivity_scene, TolChart};
use crate::core::tolerance::text::{
    describe_band, describe_histogram, describe_sensitivity, progress_line, result_lines,
    yield_line,
};
use crate::core::tolerance::{tolerable, TolFx, TolMsg, TolRun};
use crate::shell::charts::canvas::BatchedCanvas;
use crate::shell::charts::root::canvas_root;
use crate::shell::dom::{self, by_id, listen, log_error, set_text, JsResult};
use crate::shell::export::download_text;
use crate::shell::send::Sender;
use aeropad_charts::tolerance::{draw_histogram, draw_sensitivity, histogram_svg, sensitivity_svg};
use aeropad_model::query::format_number;
use wasm_bindgen::JsValue;
use web_sys::HtmlProgressElement;
use web_sys::{Document, HtmlButtonElement, HtmlCanvasElement, HtmlElement, HtmlInputElement};

/// The panel's elements and the tolerance worker.
#[derive(Debug)]
pub struct TolShell {
    doc: Document,
    panel: HtmlElement,
    boxes: Vec<(usize, HtmlInputElement)>,
    spec: HtmlInputElement,
    alert: HtmlElement,
    run: HtmlButtonElement,
    design: HtmlButtonElement,
    cancel: HtmlButtonElement,
    exports: Vec<(HtmlButtonElement, TolMsg)>,
    progress: HtmlElement,
    bar: HtmlProgressElement,
    progress_text: HtmlElement,
    status: HtmlElement,
    failure: HtmlElement,
    yield_line: HtmlElement,
    result: HtmlElement,
    charts: HtmlElement,
    hist: HtmlCanvasElement,
    sens: HtmlCanvasElement,
    hist_desc: HtmlElement,
    sens_desc: HtmlElement,
    band_desc: HtmlElement,
    link: worker::TolLink,
}

impl TolShell {
    /// Look the elements up.
    pub fn build(doc: &Document) -> JsResult<TolShell> {
        let mut boxes = Vec::new();
        for (i, key) in tolerable() {
            boxes.push((i, by_id(doc, &html::box_id(key.key))?));
        }
        Ok(TolShell {
            doc: doc.clone(),
            panel: by_id(doc, "tolerance-panel")?,
            boxes,
            spec: by_id(doc, "tol-spec")?,
            alert: by_id(doc, "tol-alert")?,
            run: by_id(doc, "tol-run")?,
            design: by_id(doc, "tol-design")?,
            cancel: by_id(doc, "tol-cancel")?,
            exports: vec![
                (by_id(doc, "tol-csv")?, TolMsg::ExportCsv),
                (
                    by_id(doc, "tol-svg-hist")?,
                    TolMsg::ExportSvg(TolChart::Histogram),
                ),
                (
                    by_id(doc, "tol-svg-sens")?,
                    TolMsg::ExportSvg(TolChart::Sensitivity),
                ),
            ],
            progress: by_id(doc, "tol-progress")?,
            bar: by_id(doc, "tol-progress-bar")?,
            progress_text: by_id(doc, "tol-progress-text")?,
            status: by_id(doc, "tol-status")?,
            failure: by_id(doc, "tol-failure")?,
            yield_line: by_id(doc, "tol-yield")?,
            result: by_id(doc, "tol-result")?,
            charts: by_id(doc, "tol-charts")?,
            hist: by_id(doc, "chart-tol-hist")?,
            sens: by_id(doc, "chart-tol-sens")?,
            hist_desc: by_id(doc, "desc-tol-hist")?,
            sens_desc: by_id(doc, "desc-tol-sens")?,
            band_desc: by_id(doc, "desc-tol-band")?,
            link: worker::TolLink::default(),
        })
    }

    /// The boxes show the state's tolerances and spec (at the start: a link's).
    pub fn show_state(&self, m: &Model) {
        let t = &m.state.tolerance;
        for (key, b) in &self.boxes {
            let k = &aeropad_model::params::KEYS[*key];
            b.set_value(&t.of(k.key).map(width_text).unwrap_or_default());
        }
        self.spec.set_value(&format_number(t.spec_um));
        self.panel(m);
    }

    /// Wire the boxes and the buttons.
    pub fn wire(&self, d: &Sender) -> JsResult<()> {
        for (key, b) in &self.boxes {
            let (d1, own, key) = (d.clone(), b.clone(), *key);
            listen(b, "input", move |_: web_sys::Event| {
                d1.send(Msg::Tolerance(TolMsg::Width {
                    key,
                    text: own.value(),
                }));
            })?;
        }
        let (d2, spec) = (d.clone(), self.spec.clone());
        listen(&self.spec, "input", move |_: web_sys::Event| {
            d2.send(Msg::Tolerance(TolMsg::Spec(spec.value())));
        })?;
        let buttons = [
            (&self.run, TolMsg::Run),
            (&self.design, TolMsg::Design),
            (&self.cancel, TolMsg::Cancel),
        ];
        let exports = self.exports.iter().map(|(b, msg)| (b, msg.clone()));
        for (button, msg) in buttons.into_iter().chain(exports) {
            let d3 = d.clone();
            listen(button, "click", move |_: web_sys::Event| {
                d3.send(Msg::Tolerance(msg.clone()));
            })?;
        }
        Ok(())
    }

    /// Apply the tolerance effects in order.
    pub fn apply(&mut self, fx: Vec<TolFx>, m: &Model, d: &Sender) {
        for e in fx {
            match e {
                TolFx::Spawn { gen } => {
                    if let Err(e) = self.link.spawn(gen, d) {
                        log_error("cannot start the tolerance worker", &e);
                        let why = js_text(&e);
                        d.send(Msg::Tolerance(TolMsg::Lost { gen, why }));
                    }
                }
                TolFx::Post(req) => {
                    if let Err(e) = self.link.post(*req) {
                        log_error("cannot post to the tolerance worker", &e);
                        let (gen, why) = (m.tol.worker.gen, js_text(&e));
                        d.send(Msg::Tolerance(TolMsg::Lost { gen, why }));
                    }
                }
                TolFx::Terminate => self.link.terminate(),
                TolFx::Panel => self.panel(m),
                TolFx::Charts => self.draw_charts(m),
                TolFx::Csv => self.export(m, None),
                TolFx::Svg(c) => self.export(m, Some(c)),
            }
        }
    }

    /// The panel from the model.
    fn panel(&self, m: &Model) {
        let t = &m.tol;
        for (key, b) in &self.boxes {
            let bad = t.error_of(aeropad_model::params::KEYS[*key].key).is_some();
            dom::set_attr(b, "aria-invalid", if bad { "true" } else { "false" });
        }
        let spec_bad = t.error_of("spec").is_some();
        dom::set_attr(
            &self.spec,
            "aria-invalid",
            if spec_bad { "true" } else { "false" },
        );
        let alert: Vec<String> = t.errors.iter().map(|e| format!("{e}.")).collect();
        show(
            &self.alert,
            (!alert.is_empty()).then(|| alert.join(" ")).as_deref(),
        );
        let running = matches!(t.run, TolRun::Running { .. });
        dom::set_hidden(&self.cancel, !running);
        self.run.set_disabled(running);
        self.design.set_disabled(running);
        dom::set_hidden(&self.progress, !running);
        if let TolRun::Running { done, total, .. } = t.run {
            self.bar.set_max(total.max(1) as f64);
            self.bar.set_value(done as f64);
            dom::set_attr(&self.panel, "data-tol-done", &done.to_string());
        }
        set_text(
            &self.progress_text,
            &progress_line(&t.run).unwrap_or_default(),
        );
        let status = match &t.run {
            TolRun::Cancelled => Some("The study was cancelled."),
            TolRun::Idle | TolRun::Running { .. } | TolRun::Done | TolRun::Failed(_) => None,
        };
        show(&self.status, status);
        let failure = match &t.run {
            TolRun::Failed(why) => Some(why.as_str()),
            TolRun::Idle | TolRun::Running { .. } | TolRun::Done | TolRun::Cancelled => None,
        };
        show(&self.failure, failure);
        self.result(m);
        dom::set_attr(&self.panel, "data-tol-state", t.run.name());
    }

    /// The result's lines, the yield and the descriptions (hidden without a result).
    fn result(&self, m: &Model) {
        let s = m.tol.result.as_ref();
        show(&self.yield_line, s.map(yield_line).as_deref());
        dom::set_hidden(&self.charts, s.is_none());
        for (b, _) in &self.exports {
            b.set_disabled(s.is_none());
        }
        self.result.set_text_content(None);
        let Some(s) = s else {
            show(&self.band_desc, None);
            return;
        };
        for line in result_lines(s).into_iter().skip(1) {
            if let Ok(p) = dom::create::<HtmlElement>(&self.doc, "p", "") {
                p.set_text_content(Some(&line));
                let _ = self.result.append_child(&p);
            }
        }
        set_text(&self.hist_desc, &describe_histogram(s));
        set_text(&self.sens_desc, &describe_sensitivity(s));
        show(&self.band_desc, Some(&describe_band(s)));
        dom::set_attr(&self.panel, "data-tol-ms", &format!("{:.1}", s.ms));
    }

    /// The histogram and the sensitivity bars of the last result.
    fn draw_charts(&self, m: &Model) {
        let Some(s) = m.tol.result.as_ref() else {
            return;
        };
        let dpr = dom::window()
            .map_or(1.0, |w| w.device_pixel_ratio())
            .clamp(0.5, 8.0);
        if let Some(root) = canvas_root(&self.hist, dpr) {
            if let Err(e) = draw_histogram(&root, &histogram_scene(s, m.dark, dpr)) {
                log_error(
                    "cannot draw the histogram",
                    &JsValue::from_str(&e.to_string()),
                );
            }
        }
        if let Some(root) = canvas_root(&self.sens, dpr) {
            if let Err(e) = draw_sensitivity(&root, &sensitivity_scene(s, m.dark, dpr)) {
                log_error(
                    "cannot draw the sensitivity bars",
                    &JsValue::from_str(&e.to_string()),
                );
            }
        }
    }

    /// Download the result's gap band (CSV) or one of its charts (SVG, at the canvas's
    /// CSS size, light theme).
    fn export(&self, m: &Model, what: Option<TolChart>) {
        let Some(s) = m.tol.result.as_ref() else {
            return;
        };
        let done = match what {
            None => download_text(
                &self.doc,
                &band_csv(s),
                "text/csv;charset=utf-8",
                "aeropad-tolerance-band.csv",
            ),
            Some(c) => {
                let canvas = match c {
                    TolChart::Histogram => &self.hist,
                    TolChart::Sensitivity => &self.sens,
                };
                let r = canvas.get_bounding_client_rect();
                let (w, h) = (
                    (r.width().round() as u32).max(400),
                    (r.height().round() as u32).max(240),
                );
                let svg = match c {
                    TolChart::Histogram => {
                        histogram_svg::<BatchedCanvas>(&histogram_scene(s, false, 1.0), w, h)
                    }
                    TolChart::Sensitivity => {
                        sensitivity_svg::<BatchedCanvas>(&sensitivity_scene(s, false, 1.0), w, h)
                    }
                };
                match svg {
                    Ok(text) => download_text(&self.doc, &text, "image/svg+xml", c.file_name()),
                    Err(e) => Err(JsValue::from_str(&e.to_string())),
                }
            }
        };
        if let Err(e) = done {
            log_error("the tolerance export failed", &e);
        }
    }
}

/// Show `text` in `el`, or hide it.
fn show(el: &HtmlElement, text: Option<&str>) {
    set_text(el, text.unwrap_or(""));
    dom::set_hidden(el, text.is_none());
}

fn js_text(e: &JsValue) -> String {
    e.as_string().unwrap_or_else(|| format!("{e:?}"))
}
