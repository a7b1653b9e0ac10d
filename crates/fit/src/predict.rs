//! The model at a measured operating point: the equilibrium at the measured load on the
//! branch of the load curve nearest the measured gap.
//!
//! The curve is traced by the model's P1 sweep ([`aeropad_model::steady::Tracer`]), which
//! follows folds; between two successive curve points the load is monotonic (folds are
//! curve points), so every segment whose end loads bracket the measured load holds one
//! equilibrium: one per branch. The branch whose interpolated gap is nearest the measured
//! gap is chosen and its equilibrium refined exactly (Brent's method in the sweep
//! parameter u, as `point_at_load` does). The refined point does not depend on where the
//! curve's nodes fall, so it changes smoothly with the parameters; the choice of branch
//! changes only where the measured gap is equally far from two branches, where the gap
//! residual has the same size on both. A load the curve does not carry takes the curve
//! point of nearest load (`on_curve` false): continuous at the end of the load span.

use crate::data::{Quantity, Series};
use aeropad_model::params::{Params, AIR_CONSUMPTION};
use aeropad_model::roots::brent;
use aeropad_model::steady::Tracer;
use aeropad_model::{CurveOptions, CurvePoint, SolveError, SteadyCurve, Zone};

/// Points the curve is resolved with in the data's gap window: enough to separate the
/// branches of a fold (the folds are located exactly anyway), few enough for a fit
/// that traces hundreds of curves.
const MIN_POINTS: usize = 60;
/// Most points of a traced curve.
const MAX_POINTS: usize = 400;

/// The prediction at one measured point.
#[derive(Debug, Clone, Copy)]
pub struct Prediction {
    /// The equilibrium (SI).
    pub point: CurvePoint,
    /// Whether the curve carries the measured load.
    pub on_curve: bool,
    /// Number of equilibria at the load (branches).
    pub branches: usize,
    /// The curve segment's end points around the equilibrium (for slopes dq/dF).
    pub segment: (CurvePoint, CurvePoint),
}

/// A traced curve of one parameter set.
#[derive(Debug, Clone)]
pub struct ModelCurve {
    /// The parameters.
    pub params: Params,
    tracer: Tracer,
    curve: SteadyCurve,
}

/// The curve window for measured gaps `h_min`…`h_max` \[m\]: the data's range widened
/// by 2 each way, inside 0.05 µm … 900 µm.
pub fn window_for(h_min: f64, h_max: f64) -> CurveOptions {
    CurveOptions {
        h_min: (0.5 * h_min).clamp(0.05e-6, 100e-6),
        h_max: (2.0 * h_max).clamp(1e-6, 900e-6),
        min_points: MIN_POINTS,
        max_points: MAX_POINTS,
    }
}

impl ModelCurve {
    /// Trace the curve of `params` over `opts`.
    pub fn trace(params: &Params, opts: &CurveOptions) -> Result<ModelCurve, SolveError> {
        let tracer = Tracer::new(params)?;
        let curve = tracer.curve(opts)?;
        Ok(ModelCurve {
            params: *params,
            tracer,
            curve,
        })
    }

    /// Whether the curve has any point.
    pub fn is_empty(&self) -> bool {
        self.curve.points.is_empty()
    }

    /// The equilibrium at `load` \[N\] nearest the measured gap `h` \[m\].
    pub fn at(&self, load: f64, h: f64) -> Option<Prediction> {
        let pts = &self.curve.points;
        let brackets: Vec<usize> = (0..pts.len().saturating_sub(1))
            .filter(|&i| (pts[i].load - load) * (pts[i + 1].load - load) <= 0.0)
            .collect();
        let nearest = brackets.iter().copied().min_by(|&i, &j| {
            let d = |k: usize| (interpolate(&pts[k], &pts[k + 1], load).h - h).abs();
            d(i).total_cmp(&d(j))
        });
        let Some(i) = nearest else {
            let end = pts
                .iter()
                .min_by(|a, b| (a.load - load).abs().total_cmp(&(b.load - load).abs()))?;
            return Some(Prediction {
                point: *end,
                on_curve: false,
                branches: 0,
                segment: (*end, *end),
            });
        };
        let (a, b) = (pts[i], pts[i + 1]);
        Some(Prediction {
            point: self.refine(&a, &b, load),
            on_curve: true,
            branches: brackets.len(),
            segment: (a, b),
        })
    }

    /// The exact equilibrium at `load` between curve points `a` and `b` (their loads
    /// bracket it); the straight-segment value if the refinement fails.
    fn refine(&self, a: &CurvePoint, b: &CurvePoint, load: f64) -> CurvePoint {
        if a.load == load {
            return *a;
        }
        if b.load == load {
            return *b;
        }
        let t = &self.tracer;
        let guess = (a.h * b.h).sqrt();
        let reg = (a.zone != Zone::Bypass && b.zone != Zone::Bypass).then_some(true);
        let at_u = |u: f64| t.point_at_p1(t.p1_of_u(u), guess, reg);
        let f = |u: f64| at_u(u).map(|p| p.load - load).unwrap_or(f64::NAN);
        brent(f, t.u_of_p1(a.p1), t.u_of_p1(b.p1), 1e-14)
            .ok()
            .and_then(|u| at_u(u).ok())
            .unwrap_or_else(|| interpolate(a, b, load))
    }
}

/// The straight-segment point between `a` and `b` at `load` (every number interpolated).
fn interpolate(a: &CurvePoint, b: &CurvePoint, load: f64) -> CurvePoint {
    let t = if b.load == a.load {
        0.0
    } else {
        ((load - a.load) / (b.load - a.load)).clamp(0.0, 1.0)
    };
    let (na, nb) = (a.numbers(), b.numbers());
    let mix: [f64; 11] = std::array::from_fn(|k| na[k] + t * (nb[k] - na[k]));
    CurvePoint::from_numbers(mix, a.zone, false)
}

/// The value of `series`' quantity at `point`, in the series' display unit.
pub fn value_of(series: &Series, params: &Params, point: &CurvePoint) -> f64 {
    match series.quantity {
        Quantity::Gap => point.h * series.per_si,
        Quantity::Flow => AIR_CONSUMPTION.from_si(params, point.flow),
        Quantity::P1 => point.p1 * series.per_si,
        Quantity::X => point.x * series.per_si,
    }
}

/// d(value)/dF of `series` along the curve segment of `pred` (display unit per N; 0
/// where the segment has no load change).
pub fn slope_of(series: &Series, params: &Params, pred: &Prediction) -> f64 {
    let (a, b) = &pred.segment;
    let df = b.load - a.load;
    if df == 0.0 {
        return 0.0;
    }
    let s = (value_of(series, params, b) - value_of(series, params, a)) / df;
    if s.is_finite() {
        s
    } else {
        0.0
    }
}
