//! The classroom features' DOM side (logic in [`crate::core::classroom`]): embed
//! mode (`<html data-embed="1">`, the "Open in Aeropad" link), "Copy embed code", a
//! text description per steady chart (`aria-describedby` of its canvas), the "Show as
//! table" tables, the polite live region and the SVG downloads. Every element is made
//! with `createElement` and text nodes: nothing from the URL becomes HTML.

use crate::core::charts::canvases::Canvas;
use crate::core::charts::canvases::{CHARTS, STEP_CANVASES};
use crate::core::classroom::{self, text, ClassEffect, ClassMsg, Described, SvgChart};
use crate::core::effects::Draw;
use crate::core::film::scene::pressure_map;
use crate::core::map::scene::map_scene;
use crate::core::model::Model;
use crate::core::msg::Msg;
use crate::shell::charts::canvas::BatchedCanvas;
use crate::shell::dom::{self, by_id, create, listen, log_error, set_text, JsResult};
use crate::shell::export;
use crate::shell::lab;
use crate::shell::send::Sender;
use crate::shell::ui::Ui;
use aeropad_charts::{DynStiffScene, StepScene};
use wasm_bindgen::JsValue;
use web_sys::{Document, Element, HtmlElement, HtmlInputElement};

/// Id of the polite live region announcing the operating point.
pub const ANNOUNCE_ID: &str = "op-announce";

fn desc_id(d: Described) -> String {
    format!("desc-{}", d.name())
}

fn table_id(d: Described) -> String {
    format!("table-{}", d.name())
}

fn toggle_id(d: Described) -> String {
    format!("table-toggle-{}", d.name())
}

/// The page's address without query and hash.
fn base_href() -> String {
    dom::window()
        .and_then(|w| {
            let loc = w.location();
            Ok(format!("{}{}", loc.origin()?, loc.pathname()?))
        })
        .unwrap_or_default()
}

/// Make the classroom elements, switch embed mode on when the link asks for it, and
/// listen to them. `query` is the state's query (no `?`).
pub fn install(ui: &Ui, d: &Sender, query: &str) -> JsResult<()> {
    let search = dom::window()?.location().search()?;
    let embed = classroom::embed_requested(&search);
    if embed {
        if let Some(root) = ui.doc.document_element() {
            root.set_attribute("data-embed", "1")?;
        }
    }
    embed_tools(ui, d, embed)?;
    chart_extras(ui, d)?;
    svg_buttons(ui, d)?;
    live_region(ui)?;
    for c in &ui.controls {
        let d = d.clone();
        listen(&c.range, "change", move |_: web_sys::Event| {
            d.send(Msg::Classroom(ClassMsg::Settled));
        })?;
    }
    state_changed(&ui.doc, query);
    Ok(())
}

/// The "Open in Aeropad" link (embed mode only) and "Copy embed code", before the
/// share box in the controls.
fn embed_tools(ui: &Ui, d: &Sender, embed: bool) -> JsResult<()> {
    let doc = &ui.doc;
    let class = if embed {
        "embed-tools embed-only"
    } else {
        "embed-tools"
    };
    let tools: HtmlElement = create(doc, "div", class)?;
    tools.set_id("embed-tools");
    let open: HtmlElement = create(doc, "a", "embed-only open-full")?;
    open.set_id("open-full");
    open.set_attribute("target", "_blank")?;
    open.set_attribute("rel", "noopener")?;
    set_text(&open, "Open in Aeropad");
    let copy: HtmlElement = create(doc, "button", "")?;
    copy.set_id("copy-embed");
    copy.set_attribute("type", "button")?;
    set_text(&copy, "Copy embed code");
    let field: HtmlInputElement = create(doc, "input", "embed-code")?;
    field.set_id("embed-code");
    field.set_read_only(true);
    field.set_attribute("aria-label", "Embed code for a course page")?;
    field.set_hidden(true);
    let msg: HtmlElement = create(doc, "p", "hint")?;
    msg.set_id("embed-msg");
    msg.set_attribute("role", "status")?;
    for el in [&open, &copy, &field, &msg] {
        tools.append_child(el)?;
    }
    let share: Element = by_id(doc, "share")?;
    match share.parent_node() {
        Some(parent) => parent.insert_before(&tools, Some(&share))?,
        None => doc.body().ok_or("no body")?.append_child(&tools)?,
    };
    let d = d.clone();
    listen(&copy, "click", move |_: web_sys::Event| {
        d.send(Msg::Classroom(ClassMsg::CopyEmbed));
    })
}

/// Per described chart, listen to its "Show as table" toggle (the description, the
/// toggle and the hidden table box stand after the plot in its figure in index.html).
fn chart_extras(ui: &Ui, d: &Sender) -> JsResult<()> {
    for (i, chart) in Described::ALL.into_iter().enumerate() {
        // In index.html (so that nothing moves when the page's code starts).
        let toggle: HtmlElement = by_id(&ui.doc, &toggle_id(chart))?;
        let d = d.clone();
        listen(&toggle, "click", move |_: web_sys::Event| {
            d.send(Msg::Classroom(ClassMsg::ToggleTable(i)));
        })?;
    }
    Ok(())
}

/// Visible text and accessible name (which contains it) of a chart's SVG button.
fn svg_label(c: SvgChart) -> (String, String) {
    let text = c.name();
    (text.clone(), format!("{text} chart as SVG (download)"))
}

/// One SVG button per chart, in a group after the PNG buttons.
fn svg_buttons(ui: &Ui, d: &Sender) -> JsResult<()> {
    let doc = &ui.doc;
    let group: HtmlElement = create(doc, "div", "actions png-actions svg-actions")?;
    group.set_attribute("role", "group")?;
    group.set_attribute("aria-label", "Charts as SVG images")?;
    let hint: HtmlElement = create(doc, "span", "hint")?;
    set_text(&hint, "SVG:");
    group.append_child(&hint)?;
    for c in SvgChart::all() {
        let (text, label) = svg_label(c);
        let b: HtmlElement = create(doc, "button", "svg")?;
        b.set_id(&format!("svg-{}", c.name()));
        b.set_attribute("type", "button")?;
        b.set_attribute("aria-label", &label)?;
        set_text(&b, &text);
        group.append_child(&b)?;
        let d = d.clone();
        listen(&b, "click", move |_: web_sys::Event| {
            d.send(Msg::Classroom(ClassMsg::ExportSvg(c)));
        })?;
    }
    let png = ui
        .charts
        .png_buttons
        .first()
        .and_then(|b| b.parent_element());
    match png {
        Some(p) => p.after_with_node_1(&group)?,
        None => doc
            .body()
            .ok_or("no body")?
            .append_child(&group)
            .map(|_| ())?,
    }
    Ok(())
}

/// The polite live region (visually hidden) inside `<main>`.
fn live_region(ui: &Ui) -> JsResult<()> {
    let p: HtmlElement = create(&ui.doc, "p", "visually-hidden")?;
    p.set_id(ANNOUNCE_ID);
    p.set_attribute("role", "status")?;
    p.set_attribute("aria-live", "polite")?;
    let parent: Element = match ui.doc.query_selector("main")? {
        Some(m) => m,
        None => ui.doc.body().ok_or("no body")?.into(),
    };
    parent.append_child(&p)?;
    Ok(())
}

/// The state's query changed (`query`, no `?`): point "Open in Aeropad" at it and
/// return what the address bar shows (with `embed=1` in embed mode).
pub fn state_changed(doc: &Document, query: &str) -> String {
    if let Some(a) = doc.get_element_by_id("open-full") {
        let href = classroom::page_href(&base_href(), query);
        if let Err(e) = a.set_attribute("href", &href) {
            log_error("cannot set the Open in Aeropad link", &e);
        }
    }
    let embed = doc
        .document_element()
        .is_some_and(|r| r.has_attribute("data-embed"));
    if embed {
        classroom::embed_query(query)
    } else {
        query.to_string()
    }
}

/// The steady charts' text descriptions, from the drawn curves.
pub fn describe(ui: &Ui, m: &Model) {
    for chart in STEADY {
        if let (Some(el), Some(text)) = (
            ui.doc.get_element_by_id(&desc_id(chart)),
            text::description(m, chart),
        ) {
            set_text(&el, &text);
        }
    }
}

/// The steady charts among [`Described::ALL`].
const STEADY: [Described; CHARTS.len()] = [
    Described::ALL[0],
    Described::ALL[1],
    Described::ALL[2],
    Described::ALL[3],
];

/// After a steady redraw: the shown tables, when the curves changed.
pub fn after_steady(ui: &Ui, m: &Model) {
    if let Err(e) = tables(ui, m, &STEADY, false) {
        log_error("cannot show a chart's table", &e);
    }
}

/// After a draw of the pressure map or the design map: its description and its shown
/// table, when what it shows changed.
pub fn after_draw(ui: &Ui, m: &Model, draw: &Draw) {
    let pressure = draw.pressure || draw.revive == Some(Canvas::Pressure);
    let charts: &[Described] = match (pressure, draw.map) {
        (true, true) => &[Described::Pressure, Described::Map],
        (true, false) => &[Described::Pressure],
        (false, true) => &[Described::Map],
        (false, false) => return,
    };
    let result = charts
        .iter()
        .try_for_each(|&chart| describe_one(ui, m, chart))
        .and_then(|()| tables(ui, m, charts, false));
    if let Err(e) = result {
        log_error("cannot describe a chart", &e);
    }
}

/// Chart `chart`'s description, written when its data changed.
fn describe_one(ui: &Ui, m: &Model, chart: Described) -> JsResult<()> {
    let el: Element = by_id(&ui.doc, &desc_id(chart))?;
    let version = text::version(m, chart);
    if el.get_attribute("data-seq").as_deref() == Some(version.as_str()) {
        return Ok(());
    }
    if let Some(t) = text::description(m, chart) {
        set_text(&el, &t);
        el.set_attribute("data-seq", &version)?;
    }
    Ok(())
}

/// Show or hide the tables of `charts` as the classroom state says; (re)build a shown
/// one whose data changed (or every shown one when `force`).
fn tables(ui: &Ui, m: &Model, charts: &[Described], force: bool) -> JsResult<()> {
    for &chart in charts {
        let Some(i) = Described::ALL.iter().position(|c| *c == chart) else {
            continue;
        };
        let shown = m.class.tables[i];
        let boxed: HtmlElement = by_id(&ui.doc, &table_id(chart))?;
        let toggle: HtmlElement = by_id(&ui.doc, &toggle_id(chart))?;
        dom::set_attr(
            &toggle,
            "aria-expanded",
            if shown { "true" } else { "false" },
        );
        set_text(&toggle, if shown { "Hide table" } else { "Show as table" });
        dom::set_hidden(&boxed, !shown);
        if !shown {
            continue;
        }
        let version = text::version(m, chart);
        let stale = boxed.get_attribute("data-seq").as_deref() != Some(version.as_str());
        if let (true, Some(table)) = (stale || force, text::table(m, chart)) {
            boxed.replace_children_with_node_0();
            let el = table_element(&ui.doc, &table)?;
            boxed.append_child(&el)?;
            boxed.set_attribute("data-seq", &version)?;
        }
    }
    Ok(())
}

/// An HTML `<table>` of `t`, from elements and text only.
fn table_element(doc: &Document, t: &aeropad_charts::Table) -> JsResult<Element> {
    let table: Element = create(doc, "table", "")?;
    let caption: Element = create(doc, "caption", "")?;
    set_text(&caption, &t.caption);
    table.append_child(&caption)?;
    let head: Element = create(doc, "thead", "")?;
    let tr: Element = create(doc, "tr", "")?;
    for h in &t.headers {
        let th: Element = create(doc, "th", "")?;
        th.set_attribute("scope", "col")?;
        set_text(&th, h);
        tr.append_child(&th)?;
    }
    head.append_child(&tr)?;
    table.append_child(&head)?;
    let body: Element = create(doc, "tbody", "")?;
    for row in &t.rows {
        let tr: Element = create(doc, "tr", "")?;
        for cell in row {
            let td: Element = create(doc, "td", "")?;
            set_text(&td, cell);
            tr.append_child(&td)?;
        }
        body.append_child(&tr)?;
    }
    table.append_child(&body)?;
    Ok(table)
}

/// Do what the classroom logic asked for.
pub fn apply(ui: &Ui, m: &Model, effects: &[ClassEffect]) {
    for fx in effects {
        let result = match fx {
            ClassEffect::CopyEmbed => copy_embed(ui, m),
            ClassEffect::Tables => tables(ui, m, &Described::ALL, true),
            ClassEffect::Svg(c) => svg(ui, m, *c),
            ClassEffect::Announce(text) => by_id::<Element>(&ui.doc, ANNOUNCE_ID).map(|el| {
                set_text(&el, text);
            }),
        };
        if let Err(e) = result {
            log_error("classroom", &e);
        }
    }
}

fn copy_embed(ui: &Ui, m: &Model) -> JsResult<()> {
    let snippet = classroom::embed_snippet(&base_href(), &m.state.to_query());
    let field: HtmlInputElement = by_id(&ui.doc, "embed-code")?;
    let msg: Element = by_id(&ui.doc, "embed-msg")?;
    field.set_hidden(false);
    export::copy_text(
        &snippet,
        &field,
        &msg,
        "Embed code copied to the clipboard.",
    );
    Ok(())
}

/// Size of the SVG of a canvas: its CSS size, else 800 × 500.
fn svg_size(canvas: &web_sys::HtmlCanvasElement) -> (u32, u32) {
    let r = canvas.get_bounding_client_rect();
    let (w, h) = (r.width().round() as u32, r.height().round() as u32);
    if w < 50 || h < 50 {
        (800, 500)
    } else {
        (w, h)
    }
}

/// Download chart `c` as SVG (nothing before the first answer).
fn svg(ui: &Ui, m: &Model, c: SvgChart) -> JsResult<()> {
    let text = match svg_text(ui, m, c) {
        Some(Ok(t)) => t,
        Some(Err(e)) => return Err(JsValue::from_str(&e.to_string())),
        None => return Ok(()),
    };
    export::download_text(&ui.doc, &text, "image/svg+xml", &c.file_name())
}

fn svg_text(ui: &Ui, m: &Model, c: SvgChart) -> Option<Result<String, aeropad_charts::ChartError>> {
    let dark = m.dark;
    match c {
        SvgChart::Steady(kind) => {
            let i = CHARTS.iter().position(|(k, _, _)| *k == kind)?;
            let (w, h) = svg_size(&ui.charts.canvases[i]);
            let mut scene = m.scene.clone()?;
            scene.scale = 1.0;
            Some(aeropad_charts::render_svg_beside::<BatchedCanvas, _>(
                kind, &scene, w, h,
            ))
        }
        SvgChart::Step(kind) => {
            let l = m.lab.as_ref()?;
            let run = l.transient.as_ref().ok()?;
            let i = aeropad_charts::StepKind::ALL
                .iter()
                .position(|k| *k == kind)?;
            let canvas: web_sys::HtmlCanvasElement = by_id(&ui.doc, STEP_CANVASES[i]).ok()?;
            let (w, h) = svg_size(&canvas);
            // The canvas's scene at SVG's own scale.
            let scene = StepScene {
                scale: 1.0,
                ..lab::step_scene(m, l, run, 1.0)
            };
            Some(aeropad_charts::render_svg_beside::<BatchedCanvas, _>(
                kind, &scene, w, h,
            ))
        }
        SvgChart::DynStiff => {
            let sweep = m.lab.as_ref()?.dynamic_stiffness.as_ref()?.as_ref().ok()?;
            let (w, h) = svg_size(&ui.lab.dynstiff);
            let scene = DynStiffScene {
                scale: 1.0,
                ..lab::dynstiff_scene(m, sweep, 1.0)
            };
            Some(
                aeropad_charts::render_chart_svg_beside::<BatchedCanvas, _>(&scene, w, h)
                    .map(|(svg, _)| svg),
            )
        }
        SvgChart::Map => {
            let canvas: web_sys::HtmlCanvasElement = by_id(&ui.doc, "chart-map").ok()?;
            let (w, h) = svg_size(&canvas);
            let scene = map_scene(m, 1.0)?;
            Some(
                aeropad_charts::render_chart_svg_beside::<BatchedCanvas, _>(&scene, w, h)
                    .map(|(svg, _)| svg),
            )
        }
        SvgChart::Pressure => {
            let (w, h) = svg_size(&ui.pressure.canvas);
            let map = pressure_map(m, 1.0)?;
            Some(
                aeropad_charts::render_chart_svg_beside::<BatchedCanvas, _>(&map, w, h)
                    .map(|(svg, _)| svg),
            )
        }
        SvgChart::Schematic => {
            let l = m.lab.as_ref()?;
            let (w, h) = svg_size(&ui.lab.schematic);
            let scene = lab::schematic_scene_now(m, l);
            Some(scene.and_then(|sc| {
                aeropad_charts::render_chart_svg_beside::<BatchedCanvas, _>(
                    &aeropad_charts::SchematicScene { dark, ..sc },
                    w,
                    h,
                )
                .map(|(svg, _)| svg)
            }))
        }
    }
}
