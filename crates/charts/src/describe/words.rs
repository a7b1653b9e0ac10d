//! The words and numbers the descriptions share: a gap in µm, a zone's name.

use crate::axis::num;
use aeropad_model::{SteadyCurve, Zone};

/// Gap \[µm\] of point `i` of `c`, one decimal.
pub(super) fn gap_at(c: &SteadyCurve, i: Option<usize>) -> Option<f64> {
    i.and_then(|i| c.points.get(i)).map(|p| p.h * 1e6)
}

pub(super) fn um(v: f64) -> String {
    num(v, 1)
}

/// A zone in words.
pub(super) fn zone_name(z: Zone) -> &'static str {
    match z {
        Zone::Bypass => "by-pass",
        Zone::Regulation => "regulation",
        Zone::Saturation => "saturation",
        Zone::Passive => "passive",
    }
}
