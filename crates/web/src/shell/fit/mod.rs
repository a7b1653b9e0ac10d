//! The Measurements panel's DOM side: the file input `#data-file` and a drop on the
//! load chart (read in [`read`]), the checklist of parameters (`#fit-key-<key>`, written
//! into `index.html` from the key table by [`html`]), `#fit-run`, `#fit-cancel`,
//! `#fit-apply`, the progress, `#fit-result`, the warnings and alerts, the residual
//! chart `#chart-residuals` under the load chart, and the fit worker ([`worker`]).
//! Everything shown is read from [`crate::core::fit::FitState`].
//!
//! Test hooks: `data-measured-points` on `#chart-load` (the measured points drawn on
//! it), `data-fit-state` on `#fit-panel` (`idle`, `running`, `done`, `failed`) and
//! `data-fit-ms` (the last fit's time in the fit worker).

pub mod html;
pub mod read;
pub mod worker;

use crate::core::charts::canvases::CHARTS;
use crate::core::effects::Draw;
use crate::core::fit::text::{file_line, progress_line, summary_line, value_line, warning};
use crate::core::fit::{FitFx, FitMsg};
use crate::core::model::Model;
use crate::core::msg::Msg;
use crate::shell::charts::root::canvas_root;
use crate::shell::dom::{self, by_id, listen, log_error, set_text, JsResult};
use crate::shell::send::Sender;
use aeropad_charts::fit::{draw_residuals, ResidualScene};
use aeropad_charts::ChartKind;
use wasm_bindgen::JsValue;
use web_sys::{Document, DragEvent, HtmlButtonElement, HtmlCanvasElement, HtmlElement};
use web_sys::{HtmlInputElement, HtmlProgressElement};

/// The panel's elements and the fit worker.
#[derive(Debug)]
pub struct FitShell {
    doc: Document,
    panel: HtmlElement,
    file: HtmlInputElement,
    summary: HtmlElement,
    alert: HtmlElement,
    keys: Vec<(usize, HtmlInputElement)>,
    run: HtmlButtonElement,
    cancel: HtmlButtonElement,
    apply: HtmlButtonElement,
    progress: HtmlElement,
    bar: HtmlProgressElement,
    progress_text: HtmlElement,
    result: HtmlElement,
    warning: HtmlElement,
    failure: HtmlElement,
    residuals_box: HtmlElement,
    residuals: HtmlCanvasElement,
    load_chart: HtmlCanvasElement,
    link: worker::FitLink,
}

impl FitShell {
    /// Look the elements up.
    pub fn build(doc: &Document) -> JsResult<FitShell> {
        let mut keys = Vec::new();
        for (i, key) in html::fittable() {
            keys.push((i, by_id(doc, &html::checkbox_id(key.key))?));
        }
        Ok(FitShell {
            doc: doc.clone(),
            panel: by_id(doc, "fit-panel")?,
            file: by_id(doc, "data-file")?,
            summary: by_id(doc, "data-summary")?,
            alert: by_id(doc, "data-alert")?,
            keys,
            run: by_id(doc, "fit-run")?,
            cancel: by_id(doc, "fit-cancel")?,
            apply: by_id(doc, "fit-apply")?,
            progress: by_id(doc, "fit-progress")?,
            bar: by_id(doc, "fit-progress-bar")?,
            progress_text: by_id(doc, "fit-progress-text")?,
            result: by_id(doc, "fit-result")?,
            warning: by_id(doc, "fit-warning")?,
            failure: by_id(doc, "fit-failure")?,
            residuals_box: by_id(doc, "fit-residuals")?,
            residuals: by_id(doc, "chart-residuals")?,
            load_chart: by_id(doc, "chart-load")?,
            link: worker::FitLink::default(),
        })
    }

    /// Wire the file input, the drop on the load chart, the checklist and the buttons.
    pub fn wire(&self, d: &Sender) -> JsResult<()> {
        let (d1, input) = (d.clone(), self.file.clone());
        listen(&self.file, "change", move |_: web_sys::Event| {
            if let Some(f) = input.files().and_then(|l| l.get(0)) {
                read::read(&f, &d1);
            }
        })?;
        listen(&self.load_chart, "dragover", move |ev: DragEvent| {
            ev.prevent_default(); // a drop is welcome here
        })?;
        let d2 = d.clone();
        listen(&self.load_chart, "drop", move |ev: DragEvent| {
            ev.prevent_default();
            let file = ev
                .data_transfer()
                .and_then(|t| t.files())
                .and_then(|l| l.get(0));
            if let Some(f) = file {
                read::read(&f, &d2);
            }
        })?;
        for (key, b) in &self.keys {
            let (d3, own, key) = (d.clone(), b.clone(), *key);
            listen(b, "change", move |_: web_sys::Event| {
                d3.send(Msg::Fit(FitMsg::Key {
                    key,
                    on: own.checked(),
                }));
            })?;
        }
        for (button, msg) in [
            (&self.run, FitMsg::Run),
            (&self.cancel, FitMsg::Cancel),
            (&self.apply, FitMsg::Apply),
        ] {
            let d4 = d.clone();
            listen(button, "click", move |_: web_sys::Event| {
                d4.send(Msg::Fit(msg.clone()));
            })?;
        }
        Ok(())
    }

    /// Apply the fit effects in order.
    pub fn apply(&mut self, fx: Vec<FitFx>, m: &Model, d: &Sender) {
        for e in fx {
            match e {
                FitFx::Spawn { gen } => {
                    if let Err(e) = self.link.spawn(gen, d) {
                        log_error("cannot start the fit worker", &e);
                        d.send(Msg::Fit(FitMsg::Lost {
                            gen,
                            why: js_text(&e),
                        }));
                    }
                }
                FitFx::Post(req) => {
                    if let Err(e) = self.link.post(*req) {
                        log_error("cannot post to the fit worker", &e);
                        let gen = m.fit.worker.gen;
                        d.send(Msg::Fit(FitMsg::Lost {
                            gen,
                            why: js_text(&e),
                        }));
                    }
                }
                FitFx::Terminate => self.link.terminate(),
                FitFx::Panel => self.panel(m),
                FitFx::Residuals => self.draw_residuals(m),
            }
        }
    }

    /// After a draw: `data-measured-points` on `#chart-load`, the measured points inside
    /// its axes as drawn.
    pub fn after_draw(&self, m: &Model, draw: Draw) {
        let Some(i) = CHARTS.iter().position(|c| c.0 == ChartKind::Load) else {
            return;
        };
        if !(draw.steady || draw.steady_part == Some(i) || draw.revive.is_some()) {
            return;
        }
        let Some(Some(layout)) = m.layouts.get(i) else {
            return;
        };
        let inside = |v: f64, r: &aeropad_charts::AxisRange| v >= r.min && v <= r.max;
        let drawn = m
            .fit
            .points()
            .iter()
            .filter(|p| inside(p.h_um, &layout.x) && inside(p.load_n, &layout.y))
            .count();
        dom::set_attr(&self.load_chart, "data-measured-points", &drawn.to_string());
    }

    /// The panel from the model.
    fn panel(&self, m: &Model) {
        let f = &m.fit;
        let summary = f
            .loaded
            .as_ref()
            .map_or_else(|| "No measurements loaded.".to_string(), file_line);
        set_text(&self.summary, &summary);
        show(&self.alert, f.alert.as_deref());
        for (key, b) in &self.keys {
            b.set_checked(f.keys.contains(key));
        }
        let running = f.running.is_some();
        dom::set_hidden(&self.cancel, !running);
        self.apply.set_disabled(f.result.is_none() || running);
        let slow = f.running.filter(|r| r.slow);
        dom::set_hidden(&self.progress, slow.is_none());
        if let Some(r) = slow {
            self.bar.set_max(r.total.max(1) as f64);
            self.bar.set_value(r.done as f64);
            set_text(&self.progress_text, &progress_line(&r));
        }
        self.result.set_text_content(None);
        if let Some(s) = f.result.as_ref().filter(|_| !running) {
            let lines = s.fitted.iter().map(value_line).chain([summary_line(s)]);
            for line in lines {
                if let Ok(p) = dom::create::<HtmlElement>(&self.doc, "p", "") {
                    p.set_text_content(Some(&line));
                    let _ = self.result.append_child(&p);
                }
            }
        }
        let shown = f.result.as_ref().filter(|_| !running);
        show(&self.warning, shown.and_then(warning).as_deref());
        show(&self.failure, f.failure.as_deref());
        dom::set_hidden(&self.residuals_box, shown.is_none());
        let state = match (running, &f.result, &f.failure) {
            (true, _, _) => "running",
            (false, _, Some(_)) => "failed",
            (false, Some(_), None) => "done",
            (false, None, None) => "idle",
        };
        dom::set_attr(&self.panel, "data-fit-state", state);
        if let Some(r) = &f.result {
            dom::set_attr(&self.panel, "data-fit-ms", &format!("{:.1}", r.ms));
        }
    }

    /// The residual chart of the last result (gap residuals against the load).
    fn draw_residuals(&self, m: &Model) {
        let Some(s) = m.fit.result.as_ref() else {
            return;
        };
        let Some(gap) = s.columns.iter().position(|c| c == "h_um") else {
            return;
        };
        let dpr = dom::window()
            .map_or(1.0, |w| w.device_pixel_ratio())
            .clamp(0.5, 8.0);
        let Some(root) = canvas_root(&self.residuals, dpr) else {
            return;
        };
        let scene = ResidualScene {
            rows: s
                .rows
                .iter()
                .filter_map(|r| Some((r.load_n, *r.residual.get(gap)?)))
                .collect(),
            dark: m.dark,
            scale: dpr,
        };
        if let Err(e) = draw_residuals(&root, &scene) {
            log_error(
                "cannot draw the residuals",
                &JsValue::from_str(&e.to_string()),
            );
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
