//! Constructed curves for the unit tests (numbers chosen by hand, SI inside).

use crate::axis::{AxisRange, AxisScale, Layout, PixelRect};
use aeropad_model::params::AIR_CONSUMPTION;
use aeropad_model::{CurvePoint, Params, SteadyCurve, Zone};

/// A layout with the plot at `[left, top, right, bottom]` \[px\] over the data ranges
/// `x` and `y` (lo, hi, scale).
pub fn layout(plot: [i32; 4], x: (f64, f64, AxisScale), y: (f64, f64, AxisScale)) -> Layout {
    let [left, top, right, bottom] = plot;
    Layout {
        plot: PixelRect {
            left,
            top,
            right,
            bottom,
        },
        x: AxisRange::new("x", x.0, x.1, x.2).unwrap(),
        y: AxisRange::new("y", y.0, y.1, y.2).unwrap(),
    }
}

/// A point at gap `h_um` \[µm\] in `zone` with load \[N\] and stiffness \[N/µm\]; the
/// valve values grow with the load so the membrane and flow charts have data (the flow
/// is 0.5 Nl/min of air per µm of gap).
pub fn point(h_um: f64, zone: Zone, load: f64, k_n_per_um: f64) -> CurvePoint {
    CurvePoint {
        p1: 2e5 + 1e3 * load,
        p2: 1.8e5 + 1e3 * load,
        p0: 1.5e5 + 1e3 * load,
        h: h_um * 1e-6,
        x: (10.0 + 0.01 * load) * 1e-6,
        load,
        flow: 0.5 * h_um / AIR_CONSUMPTION.from_si(&Params::default(), 1.0),
        stiffness: k_n_per_um * 1e6,
        k_passive: k_n_per_um * 1e6,
        k_valve: 0.0,
        denominator: 1.0,
        zone,
        fold: false,
    }
}

/// A curve through these points (ordered as given), B and C where the zones change.
pub fn curve(points: Vec<CurvePoint>) -> SteadyCurve {
    let b = points.iter().position(|p| p.zone == Zone::Regulation);
    let c = points.iter().position(|p| p.zone == Zone::Saturation);
    SteadyCurve {
        points,
        b,
        c,
        folds: Vec::new(),
        ..SteadyCurve::default()
    }
}
