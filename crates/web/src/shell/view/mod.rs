//! Each panel's DOM writes: [`render`] applies one [`Render`] effect by reading the
//! model. Text only (nothing is inserted as HTML).

pub mod controls;
mod lab;
pub mod lesson;
mod pins;
mod readout;

use crate::core::effects::Render;
use crate::core::model::Model;
use crate::core::state::LinkProblem;
use crate::shell::dom::{self, listen, set_text, JsResult};
use crate::shell::send::Sender;
use crate::shell::ui::Ui;

/// Apply one panel effect.
pub fn render(ui: &Ui, m: &Model, r: &Render, d: &Sender) {
    match r {
        Render::Controls { typing } => controls::show_state(ui, m, *typing),
        Render::ControlError { key, message } => ui.controls[*key].set_error(message.as_deref()),
        Render::ClearControlErrors => ui.controls.iter().for_each(|c| c.set_error(None)),
        Render::ControlValue(key) => ui.controls[*key].show(&m.state.params, false),
        Render::LoadField(v) => controls::show_load(ui, *v),
        Render::StepField { value, to_range } => controls::show_step(ui, *value, *to_range),
        Render::LabPanel => lab::show(ui, m),
        Render::Lesson => lesson::show(m),
        Render::Readout => readout::show(&ui.readout, m),
        Render::Pins => pins::show(ui, m, d),
        Render::Busy => {
            let busy = if m.charts_busy() { "true" } else { "false" };
            dom::set_attr(&ui.charts.section, "aria-busy", busy);
        }
        Render::Status(text) => set_text(&ui.status, text),
        Render::WorkerAlert(text) => worker_alert(ui, text.as_deref()),
        Render::TuneStatus(text) => set_text(&ui.lab.tune_status, text),
        Render::ChartHooks { folds, unstable } => {
            dom::set_attr(&ui.charts.section, "data-folds", &folds.to_string());
            dom::set_attr(
                &ui.charts.section,
                "data-unstable-points",
                &unstable.to_string(),
            );
        }
        Render::PressureReadout => {
            set_text(&ui.pressure.readout, &crate::shell::film::hover_text(m));
        }
        Render::Descriptions => crate::shell::classroom::describe(ui, m),
        Render::WorkerGen(gen) => {
            let _ = ui.body.set_attribute("data-worker-gen", &gen.to_string());
        }
    }
}

fn worker_alert(ui: &Ui, text: Option<&str>) {
    let el = &ui.worker_alert;
    match text {
        Some(t) => {
            set_text(el, t);
            el.set_hidden(false);
        }
        None => {
            if !el.hidden() {
                el.set_text_content(None);
                el.set_hidden(true);
            }
        }
    }
}

/// One dismissable `role="alert"` paragraph per problem of the link (text only),
/// and one more saying how many were not listed (`unlisted` > 0).
pub fn show_link_problems(ui: &Ui, problems: &[LinkProblem], unlisted: usize) -> JsResult<()> {
    for p in problems {
        add_link_alert(ui, &p.message, Some(&p.key))?;
    }
    if unlisted > 0 {
        let noun = if unlisted == 1 { "problem" } else { "problems" };
        let text =
            format!("Link: and {unlisted} more {noun}, not listed; defaults are used for them.");
        add_link_alert(ui, &text, None)?;
    }
    Ok(())
}

fn add_link_alert(ui: &Ui, message: &str, key: Option<&str>) -> JsResult<()> {
    let doc = &ui.doc;
    let el: web_sys::HtmlElement = dom::create(doc, "p", "alert")?;
    el.set_attribute("role", "alert")?;
    if let Some(key) = key {
        el.set_attribute("data-key", key)?;
    }
    dom::append_text(doc, &el, message)?;
    let close: web_sys::HtmlButtonElement = dom::create(doc, "button", "alert-close")?;
    close.set_type("button");
    close.set_attribute("aria-label", "Dismiss this message")?;
    dom::append_text(doc, &close, "×")?;
    // The one listener that sends no message: it only removes its own paragraph,
    // which no state remembers.
    let target = el.clone();
    listen(&close, "click", move |_: web_sys::Event| target.remove())?;
    el.append_child(&close)?;
    ui.link_alerts.append_child(&el)?;
    Ok(())
}
