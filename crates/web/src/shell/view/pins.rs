//! The pins' list: colour swatch, label and a remove button sending [`LabMsg::Unpin`].

use crate::core::model::Model;
use crate::core::msg::{LabMsg, Msg};
use crate::core::state::Pin;
use crate::shell::dom::{self, listen, log_error, JsResult};
use crate::shell::send::Sender;
use crate::shell::ui::Ui;
use aeropad_charts::Theme;

/// Rebuild the list from the model's pins.
pub fn show(ui: &Ui, m: &Model, d: &Sender) {
    let list = &ui.lab.pins;
    list.set_text_content(None);
    let theme = Theme::new(m.dark);
    for (i, pin) in m.state.pins.iter().enumerate() {
        if let Err(e) = pin_item(ui, &theme, i, pin, d) {
            log_error("cannot show a pin", &e);
        }
    }
    let _ = list.set_attribute("data-count", &m.state.pins.len().to_string());
}

fn pin_item(ui: &Ui, theme: &Theme, i: usize, pin: &Pin, d: &Sender) -> JsResult<()> {
    let doc = &ui.doc;
    let li: web_sys::HtmlElement = dom::create(doc, "li", "pin")?;
    let sw: web_sys::HtmlElement = dom::create(doc, "span", "swatch")?;
    let c = theme.series(pin.color);
    sw.style()
        .set_property("background", &format!("rgb({}, {}, {})", c.0, c.1, c.2))?;
    sw.set_attribute("aria-hidden", "true")?;
    li.append_child(&sw)?;
    let label: web_sys::HtmlElement = dom::create(doc, "span", "pin-label")?;
    let text = pin.label();
    dom::append_text(doc, &label, &text)?;
    li.append_child(&label)?;
    let rm: web_sys::HtmlButtonElement = dom::create(doc, "button", "pin-remove")?;
    rm.set_type("button");
    rm.set_attribute("aria-label", &format!("Remove the pin {text}"))?;
    dom::append_text(doc, &rm, "×")?;
    let d = d.clone();
    listen(&rm, "click", move |_: web_sys::Event| {
        d.send(Msg::Lab(LabMsg::Unpin(i)))
    })?;
    li.append_child(&rm)?;
    ui.lab.pins.append_child(&li)?;
    Ok(())
}
