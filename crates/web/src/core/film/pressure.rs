//! The pressure map's logic, pure: where the operating point is on the drawn
//! primary curve, the field request slot (newest only, posted only when no curve
//! request is in flight or waiting), the chart's input and its texts (summary, hover).
//!
//! The field is always the 2-D film's: with the lumped film it is the 2-D field at the
//! lumped operating point (P1, h), with `film=reynolds` at the 2-D curve's.

use crate::core::fmt::sig;
use aeropad_charts::pressure::{pressure_at, PressureLayout, PressureMap};
use aeropad_model::film2d::{FieldSolution, Film};
use aeropad_model::params::{Params, AIR_CONSUMPTION};
use aeropad_model::steady::{CurvePoint, SteadyCurve};
use aeropad_worker::protocol::{FieldRequest, WorkerError};

/// What a field was asked for: the configuration and the operating point (P1, h).
pub type FieldKey = (Params, f64, f64);

/// The field request slot: at most one field request in flight, the newest wanted one
/// waiting; only the answer to the newest request is used.
#[derive(Debug, Default, Clone, PartialEq)]
pub struct FieldSlot {
    last_id: u64,
    in_flight: Option<u64>,
    wanted: Option<FieldRequest>,
    asked: Option<FieldKey>,
    /// The field that was in flight when a worker was lost (asked again once only).
    lost_once: Option<FieldKey>,
}

/// The drawn field, with what it is for.
#[derive(Debug, Clone, PartialEq)]
pub struct FieldView {
    /// The field (or why it could not be solved).
    pub result: Result<FieldSolution, WorkerError>,
    /// The configuration it belongs to.
    pub params: Params,
    /// The film of the curves it was asked for from.
    pub film: Film,
    /// The operating load of the drawn curves \[N\].
    pub load_n: f64,
    /// The worker's time for it \[ms\].
    pub ms: f64,
}

impl FieldSlot {
    /// Want the field of `key` (`film`'s operating point). Returns false when it is the
    /// field already asked for last (nothing to do).
    pub fn want(&mut self, key: FieldKey) -> bool {
        if self.asked == Some(key) {
            return false;
        }
        self.asked = Some(key);
        self.last_id += 1;
        self.wanted = Some(FieldRequest {
            id: self.last_id,
            params: key.0,
            p1: key.1,
            h: key.2,
        });
        true
    }

    /// Whether a field waits to be posted (none in flight).
    pub fn is_wanted(&self) -> bool {
        self.wanted.is_some() && self.in_flight.is_none()
    }

    /// The request to post now, if one is wanted, none is in flight and the curves'
    /// worker is idle (`busy`: a curve request is in flight or waiting).
    pub fn take(&mut self, busy: bool) -> Option<FieldRequest> {
        if busy || self.in_flight.is_some() {
            return None;
        }
        let req = self.wanted.take()?;
        self.in_flight = Some(req.id);
        Some(req)
    }

    /// An answer to field request `id` arrived: whether it is the newest one's.
    pub fn on_answer(&mut self, id: u64) -> bool {
        if self.in_flight == Some(id) {
            self.in_flight = None;
        }
        id == self.last_id
    }

    /// The worker was lost: a field in flight may be asked for again (by the next
    /// [`FieldSlot::want`] of its point), once: a field in flight at two losses is not
    /// asked for again, so a field that kills the worker cannot loop.
    pub fn on_worker_lost(&mut self) {
        if self.in_flight.take().is_none() || self.wanted.is_some() {
            return;
        }
        if self.lost_once != self.asked {
            self.lost_once = self.asked;
            self.asked = None;
        }
    }

    /// Whether a field request is in flight.
    pub fn in_flight(&self) -> bool {
        self.in_flight.is_some()
    }
}

/// The operating point (P1, h, F) on `curve` at `load` \[N\] (`None`: the middle of
/// the curve's load span; clamped to it): the first crossing along P1 (the largest-gap
/// equilibrium, as the lab's), linear between the two points around it.
pub fn operating_point(curve: &SteadyCurve, load: Option<f64>) -> Option<(f64, f64, f64)> {
    let (lo, hi) = curve.load_span();
    if !(lo.is_finite() && hi.is_finite()) {
        return None;
    }
    let f = load.unwrap_or(0.5 * (lo + hi)).clamp(lo, hi);
    let pts = &curve.points;
    let i = (0..pts.len().saturating_sub(1))
        .find(|&i| (pts[i].load - f) * (pts[i + 1].load - f) <= 0.0)?;
    let (a, b) = (pts[i], pts[i + 1]);
    let t = if b.load == a.load {
        0.0
    } else {
        (f - a.load) / (b.load - a.load)
    };
    let lerp = |u: f64, v: f64| u + t * (v - u);
    Some((lerp(a.p1, b.p1), lerp(a.h, b.h), f))
}

/// The field to ask for and its operating load \[N\]: at the lab's operating point
/// when it belongs to these curves (the lumped film), else at the interpolated one on
/// `curve` (the 2-D curve; the lab stays on the lumped one).
pub fn operating_key(
    params: Params,
    film: Film,
    curve: &SteadyCurve,
    lab: Option<(CurvePoint, f64)>,
    load: Option<f64>,
) -> Option<(FieldKey, f64)> {
    match (film, lab) {
        (Film::Lumped, Some((p, f))) => Some(((params, p.p1, p.h), f)),
        _ => operating_point(curve, load).map(|(p1, h, f)| ((params, p1, h), f)),
    }
}

/// The chart's input: the quarter field, the colour bar from Pa to P1.
pub fn map_of(sol: &FieldSolution, params: &Params, dark: bool, scale: f64) -> PressureMap {
    PressureMap {
        scale,
        dark,
        ..PressureMap::from_field(sol, params)
    }
}

/// The line under the map: the operating point and the 2-D film's totals there.
pub fn summary(v: &FieldView) -> String {
    let s = match &v.result {
        Ok(s) => s,
        Err(e) => return format!("Pressure map: {}", e.message),
    };
    let at = format!(
        "2-D film at P1 = {} MPa, h = {} µm",
        sig(s.p1 * 1e-6, 4),
        sig(s.h * 1e6, 4)
    );
    let whose = match v.film {
        Film::Reynolds => "the operating point of the 2-D curves",
        Film::Lumped => "the lumped curves' operating point",
    };
    format!(
        "{at} ({whose}, {} N): F = {} N, Q = {} Nl/min, orifice pockets {} (short sides) / {} MPa (long sides), \
         L_2d = {} (paper L(h) = {}); solved in {} ms in the worker.",
        sig(v.load_n, 4),
        sig(s.load, 4),
        sig(AIR_CONSUMPTION.from_si(&v.params, s.flow), 3),
        sig(s.p2_short * 1e-6, 4),
        sig(s.p2_long * 1e-6, 4),
        sig(s.l_2d, 3),
        sig(s.l_paper, 3),
        sig(v.ms, 3)
    )
}

/// The hover readout at backend pixel (`x`, `y`) of the drawn map.
pub fn hover_text(map: &PressureMap, layout: &PressureLayout, x: f64, y: f64) -> String {
    let Some((px, py)) = layout.to_xy(x, y) else {
        return String::new();
    };
    match pressure_at(map, px, py) {
        Some(p) => format!(
            "p = {} MPa at x = {} mm, y = {} mm",
            sig(p * 1e-6, 4),
            sig(px * 1e3, 3),
            sig(py * 1e3, 3)
        ),
        None => String::new(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use aeropad_model::film2d::solve_field;
    use aeropad_model::steady::solve_curve;

    fn key(p1: f64) -> FieldKey {
        (Params::default(), p1, 12e-6)
    }

    #[test]
    fn field_slot_waits_for_idle_and_keeps_only_the_newest() {
        let mut s = FieldSlot::default();
        assert!(s.want(key(4.0e5)));
        assert!(!s.want(key(4.0e5)), "the same point is not asked twice");
        assert_eq!(s.take(true), None, "never while curves are busy");
        let first = s.take(false).expect("idle: post");
        assert!(s.want(key(4.1e5)));
        assert_eq!(s.take(false), None, "one in flight");
        assert!(s.want(key(4.2e5)));
        assert!(!s.on_answer(first.id), "an older answer is not drawn");
        let newest = s.take(false).expect("the newest waited");
        assert_eq!(newest.p1, 4.2e5);
        assert!(s.on_answer(newest.id));
        assert_eq!(s.take(false), None);
        // A loss forgets what was in flight: the same point is asked again, once.
        assert!(s.want(key(4.3e5)));
        let lost = s.take(false).expect("post");
        s.on_worker_lost();
        assert!(s.want(key(4.3e5)));
        assert!(s.take(false).expect("again").id > lost.id);
        s.on_worker_lost();
        assert!(!s.want(key(4.3e5)), "lost twice: not asked again");
        assert!(s.want(key(4.4e5)), "another point is");
        // A loss while idle asks for nothing again.
        let idle = s.take(false).expect("post");
        assert!(s.on_answer(idle.id));
        s.on_worker_lost();
        assert!(!s.want(key(4.4e5)));
    }

    #[test]
    fn operating_point_lies_on_the_curve_at_the_load() {
        let c = solve_curve(&Params::default(), &Default::default()).expect("curve");
        let (lo, hi) = c.load_span();
        let f = lo + 0.3 * (hi - lo);
        let (p1, h, at) = operating_point(&c, Some(f)).expect("inside");
        assert_eq!(at, f);
        let i = c
            .points
            .windows(2)
            .position(|w| (w[0].load - f) * (w[1].load - f) <= 0.0)
            .expect("bracket");
        let (a, b) = (c.points[i], c.points[i + 1]);
        assert!(p1 >= a.p1.min(b.p1) && p1 <= a.p1.max(b.p1));
        assert!(h >= a.h.min(b.h) && h <= a.h.max(b.h));
        // Beyond the span: clamped to its end, not refused.
        assert_eq!(operating_point(&c, Some(hi * 10.0)).map(|o| o.2), Some(hi));
        assert_ne!(operating_point(&c, Some(lo)), operating_point(&c, Some(hi)));
    }

    #[test]
    fn hover_reads_the_field_and_the_summary_names_the_point() {
        let p = Params::default();
        let sol = solve_field(&p, 0.45e6, 12e-6, 0.25e-3).expect("field");
        let map = map_of(&sol, &p, false, 1.0);
        let (svg, layout) =
            aeropad_charts::pressure::render_pressure_svg(&map, 480, 300).expect("draws");
        assert!(svg.contains("MPa"));
        let (l, t, r, b) = layout.pad_px;
        let centre = hover_text(&map, &layout, 0.5 * (l + r), 0.5 * (t + b));
        let corner = hover_text(&map, &layout, l + 1.0, t + 1.0);
        assert!(
            centre.starts_with("p = ") && centre.contains("MPa"),
            "{centre}"
        );
        assert_ne!(centre, corner, "the centre is fed, the corner near Pa");
        assert_eq!(hover_text(&map, &layout, l - 5.0, t), "");
        let v = FieldView {
            result: Ok(sol),
            params: p,
            film: Film::Reynolds,
            load_n: 150.0,
            ms: 12.0,
        };
        let text = summary(&v);
        assert!(
            text.contains("P1 = 0.45 MPa") && text.contains("h = 12 µm"),
            "{text}"
        );
    }
}
