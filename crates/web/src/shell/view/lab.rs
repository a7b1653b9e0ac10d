//! The lab's operating-point panel: the load slider's span, the eq-24 terms and the
//! stability of the drawn lab.

use crate::core::fmt::sig;
use crate::core::lab;
use crate::core::model::Model;
use crate::shell::dom::set_text;
use crate::shell::ui::Ui;
use crate::shell::view::controls::focused;
use aeropad_model::query::format_number;

/// Show the model's lab (nothing without one).
pub fn show(ui: &Ui, m: &Model) {
    let Some(l) = &m.lab else { return };
    let ui = &ui.lab;
    let (lo, hi) = l.load_span;
    for field in [&ui.load, &ui.load_num] {
        field.set_min(&format_number(lo.floor()));
        field.set_max(&format_number(hi.ceil()));
    }
    ui.load.set_value(&format_number(l.load_n));
    if !focused(&ui.load_num) {
        crate::shell::dom::set_number(&ui.load_num, l.load_n);
    }
    let _ = ui
        .load
        .set_attribute("aria-valuetext", &format!("{} N", sig(l.load_n, 4)));
    let p = &l.operating;
    let [h, k, kp, kv, d, zone, stable, crit, sentence] = &ui.op;
    set_text(h, &format!("{} µm", sig(p.h * 1e6, 4)));
    set_text(k, &lab::n_per_um(p.stiffness));
    set_text(kp, &lab::n_per_um(p.k_passive));
    set_text(kv, &lab::n_per_um(p.k_valve));
    set_text(d, &lab::denominator_text(p.denominator));
    set_text(zone, p.zone.as_str());
    match &l.stability {
        Ok(s) => {
            set_text(stable, &lab::stability_text(s));
            set_text(crit, &lab::critical_text(&s.critical_mass));
        }
        Err(e) => {
            set_text(stable, &format!("not computed: {}", e.message));
            set_text(crit, "—");
        }
    }
    set_text(sentence, &lab::sentence(p, l.stability.as_ref().ok()));
}
