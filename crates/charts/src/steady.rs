//! The four steady charts (load, flow, membrane, stiffness vs gap or valve pressure)
//! built as [`Figure`]s from a [`Scene`]: data in display units, robust axis ranges,
//! zone bands with B and C, negative-stiffness highlights, fold markers, the legend.

use crate::axis::{widen_degenerate, AxisRange, AxisScale, Layout};
use crate::figure::{
    Axis, Band, BandAxis, Dash, Figure, LegendEntry, Line, Marker, RefLine, Shape, Swatch,
    HALO_WIDTH,
};
use crate::theme::Theme;
use crate::{ChartError, ChartKind, Scene};
use aeropad_model::{CurvePoint, SteadyCurve, Zone};

/// Display coordinates of point `p` in chart `kind`: µm, N, Nl/min, MPa, N/µm.
/// The stiffness is ±∞ at a fold (the caller clamps it to the plot edge).
pub fn chart_xy(kind: ChartKind, p: &CurvePoint) -> (f64, f64) {
    match kind {
        ChartKind::Load => (p.h * 1e6, p.load),
        ChartKind::Flow => (p.h * 1e6, p.flow_nl_min),
        ChartKind::Membrane => (p.p1 * 1e-6, p.x * 1e6),
        ChartKind::Stiffness => (p.h * 1e6, p.stiffness * 1e-6),
    }
}

/// Whether point `p` is drawn in chart `kind` at all (the passive pad has no membrane).
fn shown(kind: ChartKind, p: &CurvePoint) -> bool {
    !(kind == ChartKind::Membrane && p.zone == Zone::Passive)
}

fn in_window(scene: &Scene, p: &CurvePoint) -> bool {
    let h = p.h * 1e6;
    h.is_finite() && h >= scene.h_range_um.0 && h <= scene.h_range_um.1
}

/// Checks the scene's own fields (not the curves, which may be anything).
pub(crate) fn validate(scene: &Scene) -> Result<(), ChartError> {
    if scene.series.is_empty() {
        return Err(ChartError::NoSeries);
    }
    let (lo, hi) = scene.h_range_um;
    if !(lo.is_finite() && hi.is_finite() && lo >= 0.0 && lo < hi) {
        return Err(ChartError::BadRange {
            axis: "h_range_um",
            min: lo,
            max: hi,
        });
    }
    if !(scene.scale.is_finite() && scene.scale > 0.0 && scene.scale <= 16.0) {
        return Err(ChartError::BadScale(scene.scale));
    }
    if let Some(st) = &scene.stability {
        if !(st.mass_kg.is_finite() && st.mass_kg > 0.0) {
            return Err(ChartError::BadValue {
                field: "stability.mass_kg",
                value: st.mass_kg,
                rule: "must be positive and finite",
            });
        }
        if st.series.len() > scene.series.len() {
            return Err(ChartError::LengthMismatch {
                what: "stability.series (one entry per series)".into(),
                expected: scene.series.len(),
                got: st.series.len(),
            });
        }
        for (i, flags) in st.series.iter().enumerate() {
            if let Some(f) = flags {
                let n = scene.series[i].curve.points.len();
                if f.len() != n {
                    return Err(ChartError::LengthMismatch {
                        what: format!("stability.series[{i}]"),
                        expected: n,
                        got: f.len(),
                    });
                }
            }
        }
        if let Some(f) = &st.passive {
            let n = scene.passive.as_ref().map_or(0, |c| c.points.len());
            if f.len() != n {
                return Err(ChartError::LengthMismatch {
                    what: "stability.passive".into(),
                    expected: n,
                    got: f.len(),
                });
            }
        }
    }
    Ok(())
}

/// Index runs of `false` (unstable) flags; with `widen`, one more point on both sides
/// so the overlay joins the curve where stability changes.
pub(crate) fn unstable_runs(flags: &[bool], widen: bool) -> Vec<(usize, usize)> {
    let n = flags.len();
    let mut runs = Vec::new();
    let mut i = 0;
    while i < n {
        if !flags[i] {
            let start = i;
            while i < n && !flags[i] {
                i += 1;
            }
            if widen {
                runs.push((start.saturating_sub(1), i.min(n - 1)));
            } else {
                runs.push((start, i - 1));
            }
        } else {
            i += 1;
        }
    }
    runs
}

/// Legend text of the unstable overlay for moving mass `mass_kg`.
pub fn legend_unstable(mass_kg: f64) -> String {
    format!("dynamically unstable at M = {} kg", format_mass(mass_kg))
}

/// Legend text of the operating point marker.
pub const LEGEND_OPERATING: &str = "operating point";

/// A mass for people: up to 3 significant digits, no trailing zeros.
fn format_mass(m: f64) -> String {
    let digits = if m >= 100.0 {
        0
    } else if m >= 10.0 {
        1
    } else if m >= 1.0 {
        2
    } else {
        3
    };
    let s = format!("{m:.digits$}");
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}

/// Index of the primary series (the first flagged one, else the first).
pub(crate) fn primary_index(scene: &Scene) -> usize {
    scene.series.iter().position(|s| s.primary).unwrap_or(0)
}

/// All curves of the scene drawn in this chart, with their series index (None = passive).
fn curves(kind: ChartKind, scene: &Scene) -> Vec<(Option<usize>, &SteadyCurve)> {
    let mut v: Vec<(Option<usize>, &SteadyCurve)> = scene
        .series
        .iter()
        .enumerate()
        .map(|(i, s)| (Some(i), &s.curve))
        .collect();
    if kind != ChartKind::Membrane {
        if let Some(p) = &scene.passive {
            v.push((None, p));
        }
    }
    v
}

/// Axis labels: (long, short).
fn labels(kind: ChartKind) -> ((&'static str, &'static str), (&'static str, &'static str)) {
    const GAP: (&str, &str) = ("gap h [µm]", "h [µm]");
    match kind {
        ChartKind::Load => (GAP, ("load capacity F [N]", "F [N]")),
        ChartKind::Flow => (GAP, ("air consumption Q [Nl/min]", "Q [Nl/min]")),
        ChartKind::Membrane => (
            ("valve pressure P1 (absolute) [MPa]", "P1 [MPa]"),
            ("membrane–nozzle distance x [µm]", "x [µm]"),
        ),
        ChartKind::Stiffness => (GAP, ("static stiffness k [N/µm]", "k [N/µm]")),
    }
}

fn title(kind: ChartKind) -> (&'static str, &'static str) {
    match kind {
        ChartKind::Load => ("Load capacity F vs gap h", "Load vs gap"),
        ChartKind::Flow => ("Air consumption Q vs gap h", "Air flow vs gap"),
        ChartKind::Membrane => (
            "Membrane–nozzle distance x vs valve pressure P1",
            "Membrane vs P1",
        ),
        ChartKind::Stiffness => ("Static stiffness k vs gap h", "Stiffness vs gap"),
    }
}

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
    match kind {
        ChartKind::Load | ChartKind::Flow => {
            let x = AxisRange::new(
                xa,
                scene.h_range_um.0,
                scene.h_range_um.1,
                AxisScale::Linear,
            )?;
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
            let x = AxisRange::new(
                xa,
                scene.h_range_um.0,
                scene.h_range_um.1,
                AxisScale::Linear,
            )?;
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
fn gap_weighted(kind: ChartKind, scene: &Scene, c: &SteadyCurve) -> Vec<(f64, f64, f64)> {
    let n = c.points.len();
    let h = |i: usize| c.points[i].h * 1e6;
    (0..n)
        .filter(|&i| {
            let p = &c.points[i];
            shown(kind, p) && in_window(scene, p)
        })
        .filter_map(|i| {
            let (x, y) = chart_xy(kind, &c.points[i]);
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
fn weighted_quantile(v: &[(f64, f64)], q: f64) -> f64 {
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
fn stiffness_range(pts: &[(f64, f64, f64)], folds: bool) -> (f64, f64) {
    let mut v: Vec<(f64, f64)> = pts.iter().map(|p| (p.1, p.2)).collect();
    v.sort_by(|a, b| a.0.total_cmp(&b.0));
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

/// The chart's line through a curve: display coordinates, broken (NaN) where the
/// stiffness jumps through infinity between two points (a fold with no exact point)
/// or jumps at a zone boundary (the corner at B).
fn line_points(kind: ChartKind, c: &SteadyCurve, y_span: f64) -> Vec<(f64, f64)> {
    let mut out = Vec::with_capacity(c.points.len() + 4);
    let mut prev: Option<(f64, f64)> = None;
    let mut prev_zone: Option<Zone> = None;
    for p in c.points.iter().filter(|p| shown(kind, p)) {
        let q = chart_xy(kind, p);
        if kind == ChartKind::Stiffness {
            if let Some(a) = prev {
                let through_infinity =
                    a.1.signum() != q.1.signum() && a.1.abs().min(q.1.abs()) > y_span;
                // At B the slope of F(h) has a corner: k jumps, it does not pass between.
                let jump = prev_zone != Some(p.zone) && (q.1 - a.1).abs() > 0.1 * y_span;
                if through_infinity || jump {
                    out.push((f64::NAN, f64::NAN));
                }
            }
        }
        out.push(q);
        prev = Some(q);
        prev_zone = Some(p.zone);
    }
    out
}

/// Index runs of negative stiffness (−∞ included); with `widen`, each run takes one
/// more point on both sides so the highlight joins the line where k changes sign
/// (not on the stiffness chart itself, where k jumps at B).
pub(crate) fn negative_runs(c: &SteadyCurve, widen: bool) -> Vec<(usize, usize)> {
    let n = c.points.len();
    let mut runs = Vec::new();
    let mut i = 0;
    while i < n {
        if c.points[i].stiffness < 0.0 {
            let start = i;
            while i < n && c.points[i].stiffness < 0.0 {
                i += 1;
            }
            if widen {
                runs.push((start.saturating_sub(1), i.min(n - 1)));
            } else {
                runs.push((start, i - 1));
            }
        } else {
            i += 1;
        }
    }
    runs
}

/// Fold indices of a curve: the solver's list plus any point flagged `fold`.
fn fold_indices(c: &SteadyCurve) -> Vec<usize> {
    let mut v: Vec<usize> = c
        .folds
        .iter()
        .copied()
        .filter(|&i| i < c.points.len())
        .collect();
    v.extend(
        c.points
            .iter()
            .enumerate()
            .filter(|(_, p)| p.fold)
            .map(|(i, _)| i),
    );
    v.sort_unstable();
    v.dedup();
    v
}

/// Zone bands of one curve. Each zone covers the span of its points along one axis:
/// the load on the load chart (monotone along the curve, so the bands are exact), the
/// valve pressure on the membrane chart, the gap elsewhere. The gap is not monotone
/// where the curve folds: there the regulation band takes the whole span of the
/// regulating branch and the other two zones lie on either side of it. The outer
/// bands reach the axis ends. None for passive or empty curves.
fn zone_bands(
    kind: ChartKind,
    c: &SteadyCurve,
    x: &AxisRange,
    y: &AxisRange,
    theme: &Theme,
) -> Option<Vec<Band>> {
    let (axis, range, coord): (BandAxis, &AxisRange, fn(&CurvePoint) -> f64) = match kind {
        ChartKind::Load => (BandAxis::Y, y, |p| p.load),
        ChartKind::Membrane => (BandAxis::X, x, |p| p.p1 * 1e-6),
        ChartKind::Flow | ChartKind::Stiffness => (BandAxis::X, x, |p| p.h * 1e6),
    };
    // Span of each zone: by-pass, regulation, saturation.
    let mut span: [Option<(f64, f64)>; 3] = [None; 3];
    let (mut first, mut last) = (None, None);
    for p in &c.points {
        let k = match p.zone {
            Zone::Bypass => 0,
            Zone::Regulation => 1,
            Zone::Saturation => 2,
            Zone::Passive => return None,
        };
        let u = coord(p);
        if !u.is_finite() {
            continue;
        }
        first.get_or_insert(u);
        last = Some(u);
        span[k] = Some(match span[k] {
            Some((a, b)) => (a.min(u), b.max(u)),
            None => (u, u),
        });
    }
    let (first, last) = (first?, last?);
    // Along the curve the by-pass comes first: at large gaps, small loads and pressures.
    let decreasing = last < first;
    let (start_end, finish_end) = if decreasing {
        (range.max, range.min)
    } else {
        (range.min, range.max)
    };
    let near = |sp: (f64, f64)| if decreasing { sp.1 } else { sp.0 };
    let far = |sp: (f64, f64)| if decreasing { sp.0 } else { sp.1 };
    let mut edges: [Option<(f64, f64)>; 3] = [None; 3];
    match (span[0], span[1], span[2]) {
        (_, Some(reg), _) => {
            edges[1] = Some((near(reg), far(reg)));
            if span[0].is_some() {
                edges[0] = Some((start_end, near(reg)));
            }
            if span[2].is_some() {
                edges[2] = Some((far(reg), finish_end));
            }
        }
        (Some(_), None, Some(sat)) => {
            edges[0] = Some((start_end, near(sat)));
            edges[2] = Some((near(sat), finish_end));
        }
        (Some(_), None, None) => edges[0] = Some((start_end, finish_end)),
        (None, None, Some(_)) => edges[2] = Some((start_end, finish_end)),
        (None, None, None) => return None,
    }
    const LABELS: [[&str; 2]; 3] = [
        ["by-pass", "b.p."],
        ["regulation", "reg."],
        ["saturation", "sat."],
    ];
    Some(
        edges
            .iter()
            .enumerate()
            .filter_map(|(k, e)| {
                e.map(|(from, to)| Band {
                    axis,
                    from,
                    to,
                    color: theme.zones[k],
                    alpha: theme.zone_alpha,
                    labels: LABELS[k].iter().map(|s| s.to_string()).collect(),
                })
            })
            .collect(),
    )
}

/// Width of the dynamically-unstable overlay \[CSS px\].
pub const UNSTABLE_WIDTH: f64 = 4.0;

/// Legend texts (stable: the tests and the page may look for them).
pub const LEGEND_PASSIVE: &str = "passive pad (no valve)";
/// Legend text of the negative-stiffness highlight.
pub const LEGEND_NEGATIVE: &str = "negative stiffness (overcompensation)";
/// Legend text of the fold markers.
pub const LEGEND_FOLD: &str = "fold: infinite stiffness";

/// Build the figure of chart `kind` for `scene`.
pub fn figure(kind: ChartKind, scene: &Scene) -> Result<Figure, ChartError> {
    validate(scene)?;
    let theme = Theme::new(scene.dark);
    let (xr, yr) = ranges(kind, scene)?;
    let ((xl, xs), (yl, ys)) = labels(kind);
    let primary = primary_index(scene);
    let family = scene.series.len() > 1;
    let y_span = yr.max - yr.min;

    let mut fig = Figure {
        title: scene
            .title
            .then(|| (title(kind).0.to_string(), title(kind).1.to_string())),
        x: Axis::new(xr, xl, Some(xs)),
        y: Axis::new(yr, yl, Some(ys)),
        bands: Vec::new(),
        ref_lines: Vec::new(),
        lines: Vec::new(),
        markers: Vec::new(),
        legend: Vec::new(),
        notes: Vec::new(),
        min_left: 0.0,
    };

    let pcurve = &scene.series[primary].curve;
    if let Some(b) = zone_bands(kind, pcurve, &xr, &yr, &theme) {
        fig.bands = b;
    }
    if kind == ChartKind::Stiffness {
        fig.ref_lines.push(RefLine {
            at: 0.0,
            vertical: false,
            color: theme.axis,
            alpha: 0.8,
            width: 1.0,
            dash: Dash::Solid,
        });
    }

    // Passive pad under everything else.
    let line_w = |i: usize| if !family || i == primary { 2.2 } else { 1.6 };
    if let (Some(p), true) = (&scene.passive, kind != ChartKind::Membrane) {
        fig.lines.push(Line {
            points: line_points(kind, p, y_span),
            color: theme.passive,
            alpha: 1.0,
            width: 1.6,
            dash: Dash::Dashed,
        });
    }

    // Negative-stiffness highlights, then the series (primary last, on top).
    let mut any_negative = false;
    for s in &scene.series {
        for (a, b) in negative_runs(&s.curve, kind != ChartKind::Stiffness) {
            any_negative = true;
            let pts: Vec<(f64, f64)> = s.curve.points[a..=b]
                .iter()
                .filter(|p| shown(kind, p))
                .map(|p| chart_xy(kind, p))
                .collect();
            fig.lines.push(Line {
                points: pts,
                color: theme.negative,
                alpha: theme.negative_alpha,
                width: HALO_WIDTH,
                dash: Dash::Solid,
            });
        }
    }
    let mut order: Vec<usize> = (0..scene.series.len()).filter(|&i| i != primary).collect();
    order.push(primary);
    for &i in &order {
        let s = &scene.series[i];
        fig.lines.push(Line {
            points: line_points(kind, &s.curve, y_span),
            color: theme.series(s.color),
            alpha: 1.0,
            width: line_w(i),
            dash: Dash::Solid,
        });
    }

    // Dynamically unstable stretches: thick dashes over the curves.
    let mut any_unstable = false;
    if let Some(st) = &scene.stability {
        let mut overlays: Vec<(&SteadyCurve, &[bool])> = Vec::new();
        for (i, flags) in st.series.iter().enumerate() {
            if let Some(f) = flags {
                overlays.push((&scene.series[i].curve, f));
            }
        }
        if let (Some(c), Some(f), true) = (&scene.passive, &st.passive, kind != ChartKind::Membrane)
        {
            overlays.push((c, f));
        }
        for (c, flags) in overlays {
            for (a, b) in unstable_runs(flags, kind != ChartKind::Stiffness) {
                let piece = SteadyCurve {
                    points: c.points[a..=b].to_vec(),
                    b: None,
                    c: None,
                    folds: Vec::new(),
                    ..SteadyCurve::default()
                };
                let pts = line_points(kind, &piece, y_span);
                if pts.iter().any(|p| p.0.is_finite()) {
                    any_unstable = true;
                }
                fig.lines.push(Line {
                    points: pts,
                    color: theme.unstable,
                    alpha: 1.0,
                    width: UNSTABLE_WIDTH,
                    dash: Dash::Dashed,
                });
            }
        }
    }

    // Folds: a diamond on the curve; on the stiffness chart (k = ±∞) a dotted
    // vertical at the fold's gap and the diamond on the plot edge.
    let mut any_fold = false;
    for &i in &order {
        let c = &scene.series[i].curve;
        for f in fold_indices(c) {
            let p = &c.points[f];
            if !shown(kind, p) {
                continue;
            }
            any_fold = true;
            let at = chart_xy(kind, p);
            if kind == ChartKind::Stiffness {
                fig.ref_lines.push(RefLine {
                    at: at.0,
                    vertical: true,
                    color: theme.fold,
                    alpha: 0.45,
                    width: 1.0,
                    dash: Dash::Dotted,
                });
            }
            fig.markers.push(Marker {
                at,
                shape: Shape::Diamond,
                size: 4.0,
                fill: Some(theme.fold),
                stroke: None,
                label: None,
                guides: false,
                clamp: kind == ChartKind::Stiffness,
            });
        }
    }

    // B and C on the primary curve (one marker "B = C" when they coincide: a
    // regulation zone of a single point).
    let pcolor = theme.series(scene.series[primary].color);
    let b_c: Vec<(Option<usize>, &str)> = if pcurve.b.is_some() && pcurve.b == pcurve.c {
        vec![(pcurve.b, "B = C")]
    } else {
        vec![(pcurve.b, "B"), (pcurve.c, "C")]
    };
    for (idx, name) in b_c {
        if let Some(p) = idx.and_then(|i| pcurve.points.get(i)) {
            if !shown(kind, p) {
                continue;
            }
            fig.markers.push(Marker {
                at: chart_xy(kind, p),
                shape: Shape::Circle,
                size: 3.5,
                fill: Some(theme.background),
                stroke: Some(pcolor),
                label: Some(name.to_string()),
                guides: false,
                clamp: false,
            });
        }
    }

    // The operating point: a ring with a crosshair, under the hover marker.
    if let Some(m) = &scene.operating {
        if shown(kind, m) {
            fig.markers.push(Marker {
                at: chart_xy(kind, m),
                shape: Shape::Target,
                size: 8.0,
                fill: None,
                stroke: Some(theme.operating),
                label: None,
                guides: false,
                clamp: true,
            });
        }
    }

    // The hovered point, on every chart.
    if let Some(m) = &scene.marker {
        if shown(kind, m) {
            fig.markers.push(Marker {
                at: chart_xy(kind, m),
                shape: Shape::Circle,
                size: 4.5,
                fill: Some(theme.marker),
                stroke: None,
                label: None,
                guides: true,
                clamp: true,
            });
        }
    }

    // Legend: series, passive pad, then the key to the highlights (kept even when
    // absent, dimmed, so the layout does not jump while a slider moves).
    for s in &scene.series {
        if !s.label.is_empty() {
            fig.legend.push(LegendEntry {
                label: s.label.clone(),
                short_label: None,
                swatch: Swatch::Line {
                    color: theme.series(s.color),
                    width: 2.2,
                    dash: Dash::Solid,
                },
                dimmed: false,
            });
        }
    }
    if scene.passive.is_some() && kind != ChartKind::Membrane {
        fig.legend.push(LegendEntry {
            label: LEGEND_PASSIVE.into(),
            short_label: Some("passive pad".into()),
            swatch: Swatch::Line {
                color: theme.passive,
                width: 1.6,
                dash: Dash::Dashed,
            },
            dimmed: false,
        });
    }
    fig.legend.push(LegendEntry {
        label: LEGEND_NEGATIVE.into(),
        short_label: Some("negative stiffness".into()),
        swatch: Swatch::Halo {
            color: theme.negative,
            core: pcolor,
        },
        dimmed: !any_negative,
    });
    fig.legend.push(LegendEntry {
        label: LEGEND_FOLD.into(),
        short_label: Some("fold (k = ∞)".into()),
        swatch: Swatch::Marker {
            shape: Shape::Diamond,
            fill: Some(theme.fold),
            stroke: None,
        },
        dimmed: !any_fold,
    });
    if let Some(st) = &scene.stability {
        fig.legend.push(LegendEntry {
            label: legend_unstable(st.mass_kg),
            short_label: Some(format!("unstable (M = {} kg)", format_mass(st.mass_kg))),
            swatch: Swatch::Line {
                color: theme.unstable,
                width: UNSTABLE_WIDTH,
                dash: Dash::Dashed,
            },
            dimmed: !any_unstable,
        });
    }
    if scene.operating.is_some() {
        fig.legend.push(LegendEntry {
            label: LEGEND_OPERATING.into(),
            short_label: None,
            swatch: Swatch::Marker {
                shape: Shape::Target,
                fill: None,
                stroke: Some(theme.operating),
            },
            dimmed: false,
        });
    }
    Ok(fig)
}

/// The point nearest to pixel (px, py) in a drawn chart.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Hit {
    /// Index into [`Scene::series`], or `None` for the passive pad.
    pub series: Option<usize>,
    /// Index into that curve's points.
    pub index: usize,
    /// The point itself (SI units).
    pub point: CurvePoint,
    /// Distance from the pointer to the drawn point \[backend px\].
    pub distance_px: f64,
}

/// The point of `scene` drawn nearest to pixel (px, py) in chart `kind` with `layout`
/// (as returned by [`crate::draw`]); only points inside the gap window and drawn in
/// this chart count, ±∞ stiffness counts at the plot edge. None if there is none.
pub fn nearest(kind: ChartKind, scene: &Scene, layout: &Layout, px: f64, py: f64) -> Option<Hit> {
    let r = &layout.plot;
    let mut best: Option<Hit> = None;
    for (series, c) in curves(kind, scene) {
        for (index, p) in c.points.iter().enumerate() {
            if !(shown(kind, p) && in_window(scene, p)) {
                continue;
            }
            let (x, y) = chart_xy(kind, p);
            if x.is_nan() || y.is_nan() {
                continue;
            }
            let (qx, qy) = layout.to_px_f(x, y);
            if qx.is_nan() || qy.is_nan() {
                continue;
            }
            let qx = qx.clamp(r.left as f64, r.right as f64);
            let qy = qy.clamp(r.top as f64, r.bottom as f64);
            let d = ((qx - px).powi(2) + (qy - py).powi(2)).sqrt();
            if best.as_ref().is_none_or(|b| d < b.distance_px) {
                best = Some(Hit {
                    series,
                    index,
                    point: *p,
                    distance_px: d,
                });
            }
        }
    }
    best
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Series;
    use aeropad_model::{solve_curve, CurveOptions, Params};

    fn default_scene() -> Scene {
        let curve = solve_curve(&Params::default(), &CurveOptions::default()).expect("curve");
        Scene {
            series: vec![Series::new("d", 0, curve)],
            ..Scene::default()
        }
    }

    #[test]
    fn stiffness_axis_shows_the_negative_branch_and_ignores_the_fold_spike() {
        let scene = default_scene();
        let c = &scene.series[0].curve;
        let (_, y) = ranges(ChartKind::Stiffness, &scene).expect("ranges");
        // The negative branch starts at B with k(B) < 0: it must be on the chart.
        let kb = chart_xy(ChartKind::Stiffness, &c.points[c.b.expect("B")]).1;
        assert!(kb < 0.0 && y.min < kb, "k(B) = {kb}, axis {y:?}");
        // Next to the fold |k| is orders of magnitude larger: clipped, not scaled to.
        let f = c.folds[0];
        let k_next = chart_xy(ChartKind::Stiffness, &c.points[f + 1]).1.abs();
        assert!(k_next > 10.0 * y.max.max(-y.min), "{k_next} vs {y:?}");
        // Most of the curve (by gap) lies inside the axis.
        let inside = c
            .points
            .iter()
            .filter(|p| p.h * 1e6 <= 40.0)
            .filter(|p| y.contains(p.stiffness * 1e-6))
            .count();
        let all = c.points.iter().filter(|p| p.h * 1e6 <= 40.0).count();
        assert!(inside as f64 > 0.8 * all as f64, "{inside}/{all}");
    }

    #[test]
    fn load_chart_zones_are_load_bands_meeting_at_b_and_c() {
        let scene = default_scene();
        let c = &scene.series[0].curve;
        let (x, y) = ranges(ChartKind::Load, &scene).expect("ranges");
        let bands = zone_bands(ChartKind::Load, c, &x, &y, &Theme::LIGHT).expect("bands");
        assert_eq!(bands.len(), 3);
        assert!(bands.iter().all(|b| b.axis == BandAxis::Y));
        let fb = c.points[c.b.expect("B")].load;
        let fc = c.points[c.c.expect("C")].load;
        assert_eq!((bands[0].from, bands[0].to), (y.min, fb));
        assert_eq!((bands[1].from, bands[1].to), (fb, fc));
        assert_eq!((bands[2].from, bands[2].to), (fc, y.max));
    }

    #[test]
    fn gap_bands_give_the_whole_regulating_branch_to_regulation() {
        let scene = default_scene();
        let c = &scene.series[0].curve;
        let (x, y) = ranges(ChartKind::Flow, &scene).expect("ranges");
        let bands = zone_bands(ChartKind::Flow, c, &x, &y, &Theme::LIGHT).expect("bands");
        let reg: Vec<f64> = c
            .points
            .iter()
            .filter(|p| p.zone == Zone::Regulation)
            .map(|p| p.h * 1e6)
            .collect();
        let (lo, hi) = reg
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &h| {
                (a.min(h), b.max(h))
            });
        // By-pass from the right end down to the top of the regulating branch, etc.
        assert_eq!((bands[0].from, bands[0].to), (x.max, hi));
        assert_eq!((bands[1].from, bands[1].to), (hi, lo));
        assert_eq!((bands[2].from, bands[2].to), (lo, x.min));
    }

    #[test]
    fn negative_runs_cover_exactly_the_negative_points() {
        let scene = default_scene();
        let c = &scene.series[0].curve;
        let runs = negative_runs(c, false);
        let n_neg = c.points.iter().filter(|p| p.stiffness < 0.0).count();
        assert!(n_neg > 0);
        assert_eq!(runs.iter().map(|(a, b)| b - a + 1).sum::<usize>(), n_neg);
        assert!(runs
            .iter()
            .all(|&(a, b)| c.points[a..=b].iter().all(|p| p.stiffness < 0.0)));
        let wide = negative_runs(c, true);
        assert_eq!(wide.len(), runs.len());
        assert!(wide
            .iter()
            .zip(&runs)
            .all(|(w, r)| w.0 + 1 == r.0 || w.0 == 0));
    }
}
