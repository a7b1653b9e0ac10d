//! Where a traced characteristic lies: the gap window it is resolved over,
//! and a physical description when it is degenerate or lies outside the paper's window.

use super::{CurveOptions, Node, Zone};
use crate::params::{self, Params};
use serde::{Deserialize, Serialize};

/// The gap range a curve is resolved over \[m\]: the paper's 0.5–40 µm when the
/// characteristic passes through it (the presets), otherwise chosen from the curve.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct GapWindow {
    /// Smallest gap of the window \[m\].
    pub h_min: f64,
    /// Largest gap of the window \[m\].
    pub h_max: f64,
}

impl Default for GapWindow {
    fn default() -> Self {
        GapWindow::of(&CurveOptions::default())
    }
}

impl GapWindow {
    /// The window of `opts`.
    pub fn of(opts: &CurveOptions) -> GapWindow {
        GapWindow {
            h_min: opts.h_min,
            h_max: opts.h_max,
        }
    }

    /// Whether gap `h` \[m\] lies in the window (ends included).
    pub fn contains(&self, h: f64) -> bool {
        h >= self.h_min && h <= self.h_max
    }

    /// The window spanned by the nodes' gaps, widened outwards to the 1–2–5 sequence
    /// (so chart axes get round ends). `None` for fewer than two distinct gaps.
    pub(super) fn around(nodes: &[Node]) -> Option<GapWindow> {
        let (lo, hi) = nodes.iter().fold((f64::INFINITY, 0f64), |(lo, hi), n| {
            (lo.min(n.pt.h), hi.max(n.pt.h))
        });
        (lo < hi).then(|| GapWindow {
            h_min: nice(lo, false),
            h_max: nice(hi, true),
        })
    }
}

/// The nearest 1, 2 or 5 × 10^k below (`up` false) or above (`up` true) `v` > 0.
fn nice(v: f64, up: bool) -> f64 {
    let decade = 10f64.powf(v.log10().floor());
    let steps = [1.0, 2.0, 5.0, 10.0];
    if up {
        let m = steps.iter().find(|&&m| m * decade >= v).unwrap_or(&10.0);
        m * decade
    } else {
        let m = steps
            .iter()
            .rev()
            .find(|&&m| m * decade <= v)
            .unwrap_or(&1.0);
        m * decade
    }
}

/// A physical description of a curve that is degenerate or lies elsewhere than the
/// paper's window. Its [`Display`](std::fmt::Display) is one sentence for the page and
/// the CLI. SI fields.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum CurveNote {
    /// The valve stays in by-pass along the whole curve: its one zone, a fixed restrictor.
    /// `p1_b` is the valve pressure at which the membrane would leave its by-pass stop;
    /// at or above the supply `ps` it never does, below it the pad already floats off
    /// the resolvable gaps (above 1 mm) or its equilibrium cannot be resolved there.
    ValveNeverRegulates {
        /// Valve pressure at which the membrane would leave x_bp \[Pa\].
        p1_b: f64,
        /// Supply pressure \[Pa\].
        ps: f64,
    },
    /// The membrane leaves its by-pass stop at a chamber pressure so low (a soft
    /// membrane for its area) that the pad still floats above 1 mm there: the by-pass
    /// zone is not part of the curve, which starts in regulation.
    BypassOffCurve {
        /// Valve pressure at point B \[Pa\].
        p1_b: f64,
        /// Ambient pressure \[Pa\].
        pa: f64,
    },
    /// The characteristic does not pass through the requested window (its gaps are all
    /// larger or all smaller): it is resolved over `window` instead.
    WindowMoved {
        /// The window the curve was resolved over.
        window: GapWindow,
        /// The window that was asked for.
        requested: GapWindow,
    },
    /// No valve pressure between Pa and Ps gives an equilibrium gap between 1 nm and
    /// 1 mm (the orifices or grooves pass too little or too much air for this film):
    /// the valve-fed curve is empty.
    PadNeverLifts,
}

impl CurveNote {
    /// Short snake_case name of the kind (for counts and logs).
    pub fn kind(&self) -> &'static str {
        match self {
            CurveNote::ValveNeverRegulates { .. } => "valve_never_regulates",
            CurveNote::BypassOffCurve { .. } => "bypass_off_curve",
            CurveNote::WindowMoved { .. } => "window_moved",
            CurveNote::PadNeverLifts => "pad_never_lifts",
        }
    }

    /// Which zone the valve stays in, when the curve has only one.
    pub fn only_zone(&self) -> Option<Zone> {
        match self {
            CurveNote::ValveNeverRegulates { .. } => Some(Zone::Bypass),
            _ => None,
        }
    }
}

/// `v` \[SI\] in the display unit of key `key`, 4 significant digits.
fn shown(key: &str, v: f64) -> String {
    match params::key(key) {
        Some(k) => format!("{} {}", sig4(k.from_si(v)), k.unit),
        None => format!("{v}"),
    }
}

fn sig4(v: f64) -> f64 {
    if v == 0.0 || !v.is_finite() {
        return v;
    }
    let digits = 3 - v.abs().log10().floor() as i32;
    let f = 10f64.powi(digits);
    (v * f).round() / f
}

/// A gap \[m\] in µm (the unit of the gap keys), 4 significant digits.
fn gap(h: f64) -> String {
    shown("hc", h)
}

impl std::fmt::Display for CurveNote {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match *self {
            CurveNote::ValveNeverRegulates { p1_b, ps } if p1_b >= ps => write!(
                f,
                "the valve stays in by-pass and acts as a fixed restrictor: its membrane would \
                 leave the by-pass stop only at a chamber pressure of {}, above the supply {}",
                shown("ps", p1_b),
                shown("ps", ps)
            ),
            CurveNote::ValveNeverRegulates { p1_b, .. } => write!(
                f,
                "the valve stays in by-pass along the curve and acts as a fixed restrictor: its \
                 membrane would leave the by-pass stop at a chamber pressure of {}, where the \
                 pad has no equilibrium between 1 nm and 1 mm",
                shown("ps", p1_b)
            ),
            CurveNote::BypassOffCurve { p1_b, pa } => write!(
                f,
                "the valve starts regulating already {} above ambient (a soft membrane for its \
                 size), while the pad still floats above 1 mm: the curve has no by-pass zone",
                shown("pa", p1_b - pa)
            ),
            CurveNote::WindowMoved { window, requested } => write!(
                f,
                "the characteristic lies outside the gaps {} … {}: it is drawn over {} … {}",
                gap(requested.h_min),
                gap(requested.h_max),
                gap(window.h_min),
                gap(window.h_max)
            ),
            CurveNote::PadNeverLifts => write!(
                f,
                "no valve pressure between ambient and supply gives the pad a gap between \
                 1 nm and 1 mm: the orifices and grooves pass too little or too much air for \
                 this film, so there is no valve-fed curve"
            ),
        }
    }
}

/// The note for a traced curve, most important first: the valve's one zone, the
/// missing by-pass zone, then a moved window. `dropped_bypass`: an earlier stretch of
/// by-pass nodes was left off the curve (the pad floated above 1 mm between).
pub(super) fn note_for(
    p: &Params,
    p1_b: f64,
    points_zones: (Option<Zone>, Option<Zone>),
    dropped_bypass: bool,
    moved: Option<(GapWindow, GapWindow)>,
) -> Option<CurveNote> {
    let (first, last) = points_zones;
    if first == Some(Zone::Bypass) && last == Some(Zone::Bypass) {
        return Some(CurveNote::ValveNeverRegulates { p1_b, ps: p.ps });
    }
    if dropped_bypass && first != Some(Zone::Bypass) {
        return Some(CurveNote::BypassOffCurve { p1_b, pa: p.pa });
    }
    moved.map(|(window, requested)| CurveNote::WindowMoved { window, requested })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nice_ends_bracket_the_value() {
        assert_eq!(nice(3.2e-5, true), 5e-5);
        assert_eq!(nice(3.2e-5, false), 2e-5);
        assert_eq!(nice(7e-7, true), 1e-6);
        assert_eq!(nice(1e-6, false), 1e-6);
        for v in [1.3e-9, 4.4e-7, 9.99e-4] {
            assert!(nice(v, false) <= v && nice(v, true) >= v, "{v}");
        }
    }

    #[test]
    fn sentences_name_the_zone_and_the_numbers() {
        let n = CurveNote::ValveNeverRegulates {
            p1_b: 0.7e6,
            ps: 0.6e6,
        };
        let s = n.to_string();
        assert!(s.contains("by-pass") && s.contains("0.7 MPa"), "{s}");
        assert_eq!(n.only_zone(), Some(Zone::Bypass));
        let w = CurveNote::WindowMoved {
            window: GapWindow {
                h_min: 50e-6,
                h_max: 1e-3,
            },
            requested: GapWindow::default(),
        };
        assert!(w.to_string().contains("50 µm"), "{w}");
    }
}
