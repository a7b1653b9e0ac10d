//! The readout of the picked point.

use crate::core::fmt::sig;
use crate::core::model::Model;
use crate::shell::dom::set_text;
use crate::shell::ui::Readout;
use aeropad_model::params::AIR_CONSUMPTION;
use aeropad_model::steady::Zone;

/// Show the picked point (dashes when none is picked).
pub fn show(r: &Readout, m: &Model) {
    let (label, p, gas_r) = match (m.picked, m.picked_point(), m.scene.as_ref()) {
        (Some(pk), Some(p), Some(scene)) => {
            let label = match pk.series {
                Some(i) => scene.series[i].label.clone(),
                None => aeropad_charts::LEGEND_PASSIVE.to_string(),
            };
            (label, p, scene.gas_r)
        }
        _ => {
            for el in [&r.series, &r.h, &r.load, &r.k, &r.q, &r.p1, &r.x, &r.zone] {
                set_text(el, "—");
            }
            return;
        }
    };
    set_text(&r.series, &label);
    set_text(&r.h, &format!("{} µm", sig(p.h * 1e6, 4)));
    set_text(&r.load, &format!("{} N", sig(p.load, 4)));
    set_text(&r.k, &format!("{} N/µm", sig(p.stiffness * 1e-6, 4)));
    set_text(
        &r.q,
        &format!(
            "{} Nl/min",
            sig(AIR_CONSUMPTION.from_si_gas(gas_r, p.flow), 4)
        ),
    );
    set_text(&r.p1, &format!("{} MPa", sig(p.p1 * 1e-6, 4)));
    if p.zone == Zone::Passive {
        set_text(&r.x, "— (no valve)");
    } else {
        set_text(&r.x, &format!("{} µm", sig(p.x * 1e6, 4)));
    }
    let zone = if p.fold {
        format!("{} (fold: infinite stiffness)", p.zone.as_str())
    } else if p.stiffness < 0.0 {
        format!("{} (negative stiffness)", p.zone.as_str())
    } else {
        p.zone.as_str().to_string()
    };
    set_text(&r.zone, &zone);
}
