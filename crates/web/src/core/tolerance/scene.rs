//! The result's two small charts as the charts crate draws them (canvas and SVG from
//! the same scene), and the gap band as CSV.

use crate::core::tolerance::text::{bar_measure, bar_value, percent, symbol};
use aeropad_charts::tolerance::{HistogramScene, SensitivityScene};
use aeropad_worker::toljob::TolSummary;

pub use crate::core::tolerance::TolChart;

/// The histogram of `s`.
pub fn histogram_scene(s: &TolSummary, dark: bool, scale: f64) -> HistogramScene {
    HistogramScene {
        spreads_um: s.spreads_um.clone(),
        spec_um: s.spec_um,
        note: format!("yield {}", percent(s.yield_share)),
        dark,
        scale,
    }
}

/// The sensitivity bars of `s` (keys without a value are left out).
pub fn sensitivity_scene(s: &TolSummary, dark: bool, scale: f64) -> SensitivityScene {
    SensitivityScene {
        rows: s
            .sensitivity
            .iter()
            .filter_map(|r| Some((symbol(&r.key).to_string(), bar_value(r)?)))
            .collect(),
        measure: bar_measure(s).to_string(),
        dark,
        scale,
    }
}

/// The gap band as CSV: `load_n,h05_um,h50_um,h95_um`, one row a band load (an empty
/// field where no quantile exists).
pub fn band_csv(s: &TolSummary) -> String {
    let cell = |v: Option<&Option<f64>>| {
        v.copied()
            .flatten()
            .map_or_else(String::new, |x| x.to_string())
    };
    let mut out = String::from("load_n,h05_um,h50_um,h95_um\n");
    for (i, f) in s.band_load_n.iter().enumerate() {
        out.push_str(&format!(
            "{f},{},{},{}\n",
            cell(s.band_h_um[0].get(i)),
            cell(s.band_h_um[1].get(i)),
            cell(s.band_h_um[2].get(i))
        ));
    }
    out
}
