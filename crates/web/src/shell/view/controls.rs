//! The parameter controls, the preset buttons and the lab's load and step fields.

use crate::core::model::Model;
use crate::shell::dom::{self, set_text};
use crate::shell::ui::Ui;
use aeropad_model::presets;
use aeropad_model::query::format_number;
use web_sys::HtmlInputElement;

/// Show the state in the controls (`typing` = the number field to leave alone).
pub fn show_state(ui: &Ui, m: &Model, typing: Option<usize>) {
    let state = &m.state;
    for (i, c) in ui.controls.iter().enumerate() {
        c.show(&state.params, typing == Some(i));
    }
    for (name, button) in &ui.presets {
        let on = state.preset == Some(*name);
        dom::set_attr(button, "aria-pressed", if on { "true" } else { "false" });
    }
    let desc = state
        .preset
        .and_then(presets::preset)
        .map(|p| format!("{}: {}", p.name, p.description))
        .unwrap_or_default();
    set_text(&ui.preset_desc, &desc);
    // Each write only when it changes something (as `dom::set_value` for inputs):
    // setting a select's value re-selects its option, a style and layout change.
    if ui.film.value() != state.film.as_str() {
        ui.film.set_value(state.film.as_str());
    }
    let lab = &ui.lab;
    dom::set_value(&lab.step, &format_number(state.step()));
    if !focused(&lab.step_num) {
        dom::set_number(&lab.step_num, state.step());
    }
}

/// The load number field shows `load_n` \[N\].
pub fn show_load(ui: &Ui, load_n: f64) {
    dom::set_number(&ui.lab.load_num, load_n);
}

/// The step slider (`to_range`) or number field shows `step_n` \[N\].
pub fn show_step(ui: &Ui, step_n: f64, to_range: bool) {
    if to_range {
        ui.lab.step.set_value(&format_number(step_n));
    } else {
        dom::set_number(&ui.lab.step_num, step_n);
    }
}

/// Whether the user is typing in `field` (it has the focus): it is then left alone.
pub fn focused(field: &HtmlInputElement) -> bool {
    crate::shell::dom::document()
        .ok()
        .and_then(|d| d.active_element())
        .is_some_and(|el| el == ***field)
}
