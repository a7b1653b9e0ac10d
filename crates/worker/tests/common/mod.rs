//! What the worker's test files share: one constructed curve point.

use aeropad_model::steady::{CurvePoint, Zone};

/// A point of `zone` with stiffness `stiffness`: at a fold (`fold`) the valve's share is
/// the same stiffness and D = 0, otherwise an ordinary negative-stiffness regulating point.
pub fn point(stiffness: f64, fold: bool, zone: Zone) -> CurvePoint {
    CurvePoint {
        p1: 3.1e5,
        p2: 2.9e5,
        p0: 2.2e5,
        h: 11.5e-6,
        x: -3.25e-6,
        load: 212.5,
        flow: 1.25e-5,
        stiffness,
        k_passive: 2.0e7,
        k_valve: if fold { stiffness } else { -4.5e6 },
        denominator: if fold { 0.0 } else { -1.5e-11 },
        zone,
        fold,
    }
}
