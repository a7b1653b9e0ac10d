//! The design map's DOM side: its elements ([`MapUi`]), the `#chart-map` drawing and
//! the panels (progress `#map-progress`, hover readout `#map-readout`, the design
//! result `#design-result` and its alert `#design-alert`), all read from
//! [`crate::core::map::MapModel`]; and the listeners that turn their events into [`MapMsg`]s.

pub mod pool;

use crate::core::fmt::sig;
use crate::core::map::scene::map_scene;
use crate::core::map::text::{design_text, readout};
use crate::core::map::MapMsg;
use crate::core::model::Model;
use crate::core::msg::Msg;
use crate::shell::charts::device_pixel_ratio;
use crate::shell::charts::root::canvas_root;
use crate::shell::dom::{self, by_id, listen, log_error, set_text, JsResult};
use crate::shell::send::Sender;
use crate::shell::wire::backend_px;
use aeropad_charts::map::MapLayout;
use wasm_bindgen::JsValue;
use web_sys::{Document, HtmlButtonElement, HtmlCanvasElement, HtmlElement, HtmlInputElement};
use web_sys::{KeyboardEvent, PointerEvent};

/// The map panel's elements.
#[derive(Debug, Clone)]
pub struct MapUi {
    canvas: HtmlCanvasElement,
    show: HtmlInputElement,
    progress: HtmlElement,
    readout: HtmlElement,
    fields: [HtmlInputElement; 3],
    run: HtmlButtonElement,
    result: HtmlElement,
    alert: HtmlElement,
    figure: HtmlElement,
    body: HtmlElement,
}

impl MapUi {
    /// Look the elements up.
    pub fn build(doc: &Document) -> JsResult<MapUi> {
        Ok(MapUi {
            canvas: by_id(doc, "chart-map")?,
            show: by_id(doc, "map-show")?,
            progress: by_id(doc, "map-progress")?,
            readout: by_id(doc, "map-readout")?,
            fields: [
                by_id(doc, "design-lo")?,
                by_id(doc, "design-hi")?,
                by_id(doc, "design-tol")?,
            ],
            run: by_id(doc, "design-run")?,
            result: by_id(doc, "design-result")?,
            alert: by_id(doc, "design-alert")?,
            figure: by_id(doc, "map-figure")?,
            body: doc.body().ok_or_else(|| JsValue::from_str("no <body>"))?,
        })
    }

    /// Show the model's design inputs and the switch (at start).
    pub fn show_state(&self, m: &Model) {
        self.show.set_checked(m.state.map);
        dom::set_hidden(&self.figure, !m.state.map);
        let d = &m.map.design;
        for (f, v) in self.fields.iter().zip([&d.lo, &d.hi, &d.tol]) {
            f.set_value(v);
        }
    }

    /// Wire the switch, the canvas and the design panel.
    pub fn wire(&self, d: &Sender) -> JsResult<()> {
        let (d1, show) = (d.clone(), self.show.clone());
        listen(&self.show, "change", move |_: web_sys::Event| {
            d1.send(Msg::Map(MapMsg::Show(show.checked())));
        })?;
        for (event, click) in [("pointermove", false), ("pointerdown", true)] {
            let (d2, c) = (d.clone(), self.canvas.clone());
            listen(&self.canvas, event, move |ev: PointerEvent| {
                let (x, y) = backend_px(&c, f64::from(ev.offset_x()), f64::from(ev.offset_y()));
                d2.send(Msg::Map(MapMsg::Pointer { x, y, click }));
            })?;
        }
        let d3 = d.clone();
        listen(&self.canvas, "pointerleave", move |_: PointerEvent| {
            d3.send(Msg::Map(MapMsg::Leave));
        })?;
        let d4 = d.clone();
        listen(&self.canvas, "keydown", move |ev: KeyboardEvent| {
            let key = ev.key();
            if key.starts_with("Arrow") || key == "Enter" {
                ev.prevent_default();
                d4.send(Msg::Map(MapMsg::Key(key)));
            }
        })?;
        for (i, f) in self.fields.iter().enumerate() {
            let (d5, own) = (d.clone(), f.clone());
            listen(f, "input", move |_: web_sys::Event| {
                d5.send(Msg::Map(MapMsg::DesignField(i, own.value())));
            })?;
        }
        let d6 = d.clone();
        listen(&self.run, "click", move |_: web_sys::Event| {
            d6.send(Msg::Map(MapMsg::DesignRun));
        })
    }

    /// Draw the map (crosshair at the current k_m, x_n); its layout, if drawn.
    pub fn draw(&self, m: &Model) -> Option<MapLayout> {
        let dpr = device_pixel_ratio();
        let scene = map_scene(m, dpr)?;
        let root = canvas_root(&self.canvas, dpr)?;
        let drawn = aeropad_charts::draw_chart(&root, &scene);
        if let Err(e) = &drawn {
            log_error("cannot draw the map", &JsValue::from_str(&e.to_string()));
        }
        let done = m.map.done();
        let _ = self.body.set_attribute("data-map-cells", &done.to_string());
        drawn.ok()
    }

    /// The map's figure (hidden while the map is off), progress, readout, design
    /// result and alert.
    pub fn panels(&self, m: &Model) {
        dom::set_hidden(&self.figure, !m.state.map);
        let map = &m.map;
        let pct = map.percent();
        let _ = self
            .progress
            .set_attribute("aria-valuenow", &pct.to_string());
        let timing = match (map.first_ms, map.done_ms) {
            (_, Some(t)) => format!(" · complete in {} ms", sig(t, 3)),
            (Some(t), None) => format!(" · first picture after {} ms", sig(t, 3)),
            _ => String::new(),
        };
        let progress = if m.state.map {
            format!(
                "Map {pct} % ({} / {} cells){timing}",
                map.done(),
                map.cells.len()
            )
        } else {
            "Map off".to_string()
        };
        set_text(&self.progress, &progress);
        // Test and benchmark hooks (scripts/design-bench.mjs): the map's and the design's times.
        for (name, value) in [
            ("data-map-first-ms", map.first_ms),
            ("data-map-done-ms", map.done_ms),
            ("data-design-ms", map.design_ms),
        ] {
            let _ = match value {
                Some(v) => self.body.set_attribute(name, &format!("{v:.1}")),
                None => self.body.remove_attribute(name),
            };
        }
        set_text(&self.readout, &readout(map));
        match &map.design_error {
            Some((_, message)) => {
                set_text(&self.alert, message);
                dom::set_hidden(&self.alert, false);
            }
            None => {
                set_text(&self.alert, "");
                dom::set_hidden(&self.alert, true);
            }
        }
        set_text(&self.result, &design_text(map));
        self.run.set_disabled(map.design_job.is_some());
    }
}
