//! The design map's texts: the hovered cell and the design result.

use crate::core::fmt::sig;
use crate::core::map::MapModel;
use aeropad_model::params::AIR_CONSUMPTION;

/// The hovered (or cursor) cell as one line.
pub fn readout(map: &MapModel) -> String {
    let (Some((i, j)), Some(spec)) = (map.hover.or(map.cursor), map.spec) else {
        return "Point at the map: k_m, x_n, class and flat band of a cell; click sets both sliders.".into();
    };
    let head = format!(
        "k_m {} N/m, x_n {} µm",
        sig(spec.km(i), 3),
        sig(spec.xn(j) * 1e6, 3)
    );
    match map.cells.get(j * spec.n + i).and_then(Option::as_ref) {
        None => format!("{head}: not computed yet"),
        Some(c) => match c.band {
            Some(b) => format!(
                "{head}: {} · flat band {} N (F₁ {} – F₂ {} N, gap ≈ {} µm)",
                c.class.as_str(),
                sig(b.width(), 3),
                sig(b.load_lo, 4),
                sig(b.load_hi, 4),
                sig(b.h_mid() * 1e6, 3)
            ),
            None => format!("{head}: {} · no flat band", c.class.as_str()),
        },
    }
}

/// The design result as text (empty before the first design).
pub fn design_text(map: &MapModel) -> String {
    let Some((d, lo, hi)) = &map.result else {
        return if map.design_job.is_some() {
            "Designing…".into()
        } else {
            String::new()
        };
    };
    // The design belongs to the map's parameters (its flows are Nl/min of their gas).
    let params = map.for_params.unwrap_or_default();
    format!(
        "For {} – {} N: k_m {} N/m, x_n {} µm · gap spread {} µm ({}) · h {} µm at F_lo, {} µm at F_hi · mean stiffness {} N/µm · flow {} / {} Nl/min",
        sig(*lo, 4),
        sig(*hi, 4),
        sig(d.km, 4),
        sig(d.xn * 1e6, 4),
        sig(d.spread * 1e6, 3),
        if d.meets_tolerance { "meets the tolerance" } else { "does not meet the tolerance" },
        sig(d.h_at_min * 1e6, 4),
        sig(d.h_at_max * 1e6, 4),
        sig(d.mean_stiffness * 1e-6, 3),
        sig(AIR_CONSUMPTION.from_si(&params, d.flow_at_min), 3),
        sig(AIR_CONSUMPTION.from_si(&params, d.flow_at_max), 3),
    )
}
