//! The data ranges of the steady charts: the gap window on x, robust y ranges (the
//! stiffness runs to ±∞ at folds, so percentiles, not min/max).

use super::*;
use crate::axis::{widen_degenerate, AxisRange, AxisScale};
use aeropad_model::SteadyCurve;

/// The data ranges of chart `kind` for `scene` (display units).
pub(crate) fn ranges(kind: ChartKind, scene: &Scene) -> Result<(AxisRange, AxisRange), ChartError> {
    // The passive pad consumes several times more air than the valve-fed one: on the
    // flow chart it would flatten the curves that matter, so it is left to leave the
    // top of the plot.
    let pts: Vec<(f64, f64, f64)> = curves(kind, scene)
        .into_iter()
        .filter(|(series, _)| !(kind == ChartKind::Flow && series.is_none()))
        .flat_map(|(_, c)| gap_weighted(kind, scene, c))
        .collect();
    if pts.is_empty() {
        return Err(ChartError::NoData {
            chart: kind.name(),
            h_min_um: scene.h_range_um.0,
            h_max_um: scene.h_range_um.1,
        });
    }
    let (xa, ya) = ("x", "y");
    let min_max = |f: &dyn Fn(&(f64, f64, f64)) -> f64| {
        pts.iter()
            .map(f)
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
                (a.min(v), b.max(v))
            })
    };
    // The gap window on x (all but the membrane chart).
    let gap_x = || {
        AxisRange::new(
            xa,
            scene.h_range_um.0,
            scene.h_range_um.1,
            AxisScale::Linear,
        )
    };
    match kind {
        ChartKind::Load | ChartKind::Flow => {
            let x = gap_x()?;
            let (lo, hi) = min_max(&|p| p.1);
            // A zero baseline when the data allow it, 6 % head room.
            let lo = lo.min(0.0);
            let (lo, hi) = widen_degenerate(lo, hi);
            let hi = hi + 0.1 * (hi - lo);
            Ok((x, AxisRange::new(ya, lo, hi, AxisScale::Linear)?))
        }
        ChartKind::Membrane => {
            let (x0, x1) = widen_degenerate(min_max(&|p| p.0).0, min_max(&|p| p.0).1);
            let (y0, y1) = widen_degenerate(min_max(&|p| p.1).0, min_max(&|p| p.1).1);
            let (dx, dy) = (0.03 * (x1 - x0), 0.08 * (y1 - y0));
            Ok((
                AxisRange::new(xa, x0 - dx, x1 + dx, AxisScale::Linear)?,
                AxisRange::new(ya, y0 - dy, y1 + dy, AxisScale::Linear)?,
            ))
        }
        ChartKind::Stiffness => {
            let x = gap_x()?;
            let folds = scene.series.iter().any(|s| {
                fold_indices(&s.curve)
                    .iter()
                    .any(|&i| in_window(scene, &s.curve.points[i]))
            });
            let (lo, hi) = stiffness_range(&pts, folds);
            Ok((x, AxisRange::new(ya, lo, hi, AxisScale::Linear)?))
        }
    }
}

/// Finite in-window points (x, y, weight) of one curve; the weight is the share of
/// the gap axis a point stands for (half the gap step to each neighbour, µm), so that
/// the refinement the solver puts near folds does not dominate robust statistics.
pub(crate) fn gap_weighted(
    kind: ChartKind,
    scene: &Scene,
    c: &SteadyCurve,
) -> Vec<(f64, f64, f64)> {
    let n = c.points.len();
    let h = |i: usize| c.points[i].h * 1e6;
    (0..n)
        .filter(|&i| {
            let p = &c.points[i];
            shown(kind, p) && in_window(scene, p)
        })
        .filter_map(|i| {
            let (x, y) = chart_xy(kind, scene, &c.points[i]);
            if !(x.is_finite() && y.is_finite()) {
                return None;
            }
            let a = if i > 0 { h(i - 1) } else { h(i) };
            let b = if i + 1 < n { h(i + 1) } else { h(i) };
            let w = ((b - a).abs() / 2.0).min(1e300);
            Some((x, y, if w.is_finite() { w } else { 0.0 }))
        })
        .collect()
}

/// Gap-weighted quantile `q` of the values of `v` (value, weight), sorted by value.
pub(crate) fn weighted_quantile(v: &[(f64, f64)], q: f64) -> f64 {
    let total: f64 = v.iter().map(|p| p.1).sum();
    if !(total > 0.0 && total.is_finite()) {
        // No usable weights (one point): plain order statistics.
        let i = ((v.len() - 1) as f64 * q).round() as usize;
        return v[i].0;
    }
    let mut acc = 0.0;
    for p in v {
        acc += p.1;
        if acc >= q * total {
            return p.0;
        }
    }
    v[v.len() - 1].0
}

/// Stiffness axis: the 2nd–98th gap-weighted percentiles of k, always including
/// k = 0, with 12 % margins; k → ±∞ at folds, so min/max would squash the chart.
/// A negative-stiffness branch is short in gap, so percentiles alone would hide it:
/// the axis then also reaches 2.5 × its (weighted) median; with a fold in view the top
/// gets 50 % more room, to show the regulating branch rising towards +∞.
pub(crate) fn stiffness_range(pts: &[(f64, f64, f64)], folds: bool) -> (f64, f64) {
    let mut v: Vec<(f64, f64)> = pts.iter().map(|p| (p.1, p.2)).collect();
    aeropad_model::sort::by_key(&mut v, |a| a.0);
    let mut lo = weighted_quantile(&v, 0.02).min(0.0);
    let mut hi = weighted_quantile(&v, 0.98).max(0.0);
    if folds {
        hi *= 1.5;
    }
    let negative: Vec<(f64, f64)> = v.iter().copied().filter(|p| p.0 < 0.0).collect();
    if !negative.is_empty() {
        lo = lo.min(2.5 * weighted_quantile(&negative, 0.5));
    }
    let (lo, hi) = widen_degenerate(lo, hi);
    let m = 0.12 * (hi - lo);
    (if lo < 0.0 { lo - m } else { lo }, hi + m)
}
