//! The layers of a steady figure: the chart's lines through a curve, zone bands,
//! negative-stiffness runs, folds, and the functions that add each layer (passive pad,
//! highlights, series, unstable stretches, folds, B and C, points, legend).

use super::*;
use crate::axis::AxisRange;
use crate::figure::{
    Band, BandAxis, Dash, LegendEntry, Line, Marker, RefLine, Shape, Swatch, HALO_WIDTH,
};
use aeropad_model::{SteadyCurve, Zone};

/// The chart's line through a curve: display coordinates, broken (NaN) where the
/// stiffness jumps through infinity between two points (a fold with no exact point)
/// or jumps at a zone boundary (the corner at B).
pub(crate) fn line_points(
    kind: ChartKind,
    scene: &Scene,
    c: &SteadyCurve,
    y_span: f64,
) -> Vec<(f64, f64)> {
    let mut out = Vec::with_capacity(c.points.len() + 4);
    let mut prev: Option<(f64, f64)> = None;
    let mut prev_zone: Option<Zone> = None;
    for p in c.points.iter().filter(|p| shown(kind, p)) {
        let q = chart_xy(kind, scene, p);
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
    runs_where(c.points.len(), |i| c.points[i].stiffness < 0.0, widen)
}

/// Fold indices of a curve: the solver's list plus any point flagged `fold`.
pub(crate) fn fold_indices(c: &SteadyCurve) -> Vec<usize> {
    // Marked, then read in order: sorted and without repeats, with no sort compiled.
    let mut fold: Vec<bool> = c.points.iter().map(|p| p.fold).collect();
    for &i in &c.folds {
        if let Some(f) = fold.get_mut(i) {
            *f = true;
        }
    }
    (0..fold.len()).filter(|&i| fold[i]).collect()
}

/// The span of `coord` over each zone's points (by-pass, regulation, saturation), with
/// its first and last finite value along the curve. None for passive or empty curves.
#[allow(clippy::type_complexity)]
fn zone_spans(
    c: &SteadyCurve,
    coord: fn(&CurvePoint) -> f64,
) -> Option<([Option<(f64, f64)>; 3], f64, f64)> {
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
    Some((span, first?, last?))
}

/// Zone bands of one curve. Each zone covers the span of its points along one axis:
/// the load on the load chart (monotone along the curve, so the bands are exact), the
/// valve pressure on the membrane chart, the gap elsewhere. The gap is not monotone
/// where the curve folds: there the regulation band takes the whole span of the
/// regulating branch and the other two zones lie on either side of it. The outer
/// bands reach the axis ends. None for passive or empty curves.
pub(crate) fn zone_bands(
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
    let (span, first, last) = zone_spans(c, coord)?;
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

/// The passive pad, dashed, under everything else.
pub(crate) fn add_passive(b: &Build<'_>, fig: &mut Figure) {
    let (kind, y_span) = (b.kind, b.y_span);
    let scene = b.scene;
    let theme = &b.theme;
    if let (Some(p), true) = (&scene.passive, kind != ChartKind::Membrane) {
        fig.lines.push(Line {
            points: line_points(kind, b.scene, p, y_span),
            color: theme.passive,
            alpha: 1.0,
            width: 1.6,
            dash: Dash::Dashed,
        });
    }
}

/// Negative-stiffness highlights; whether there are any.
pub(crate) fn add_negative(b: &Build<'_>, fig: &mut Figure) -> bool {
    let kind = b.kind;
    let scene = b.scene;
    let theme = &b.theme;
    let mut any_negative = false;
    for s in &scene.series {
        for (a, b) in negative_runs(&s.curve, kind != ChartKind::Stiffness) {
            any_negative = true;
            let pts: Vec<(f64, f64)> = s.curve.points[a..=b]
                .iter()
                .filter(|p| shown(kind, p))
                .map(|p| chart_xy(kind, scene, p))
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
    any_negative
}

/// The series, primary last (on top).
pub(crate) fn add_series(b: &Build<'_>, fig: &mut Figure) {
    let (kind, y_span) = (b.kind, b.y_span);
    let scene = b.scene;
    let theme = &b.theme;
    let order = &b.order;
    for &i in order {
        let s = &scene.series[i];
        fig.lines.push(Line {
            points: line_points(kind, b.scene, &s.curve, y_span),
            color: theme.series(s.color),
            alpha: 1.0,
            width: b.line_w(i),
            dash: Dash::Solid,
        });
    }
}

/// Dynamically unstable stretches: thick dashes over the curves; whether any is drawn.
pub(crate) fn add_unstable(b: &Build<'_>, fig: &mut Figure) -> bool {
    let (kind, y_span) = (b.kind, b.y_span);
    let scene = b.scene;
    let theme = &b.theme;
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
                let pts = line_points(kind, scene, &piece, y_span);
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

    any_unstable
}

/// Folds: a diamond on the curve; on the stiffness chart (k = ±∞) a dotted vertical
/// at the fold's gap and the diamond on the plot edge. Whether there are any.
pub(crate) fn add_folds(b: &Build<'_>, fig: &mut Figure) -> bool {
    let kind = b.kind;
    let scene = b.scene;
    let theme = &b.theme;
    let order = &b.order;
    let mut any_fold = false;
    for &i in order {
        let c = &scene.series[i].curve;
        for f in fold_indices(c) {
            let p = &c.points[f];
            if !shown(kind, p) {
                continue;
            }
            any_fold = true;
            let at = chart_xy(kind, scene, p);
            if kind == ChartKind::Stiffness {
                fig.ref_lines
                    .push(RefLine::vertical(at.0, theme.fold, 0.45, 1.0, Dash::Dotted));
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
                edge_label: false,
            });
        }
    }

    any_fold
}

/// B and C on the primary curve (one marker "B = C" when they coincide: a regulation
/// zone of a single point).
pub(crate) fn add_b_c(b: &Build<'_>, fig: &mut Figure) {
    let (kind, primary) = (b.kind, b.primary);
    let scene = b.scene;
    let theme = &b.theme;
    let pcurve = &b.scene.series[b.primary].curve;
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
                at: chart_xy(kind, scene, p),
                shape: Shape::Circle,
                size: 3.5,
                fill: Some(theme.background),
                stroke: Some(pcolor),
                label: Some(name.to_string()),
                guides: false,
                clamp: false,
                edge_label: false,
            });
        }
    }
}

/// The operating point (a ring with a crosshair) under the hovered point (a disc, with
/// guides to the axes), each clamped to the plot with its true value at the edge.
pub(crate) fn add_points(b: &Build<'_>, fig: &mut Figure) {
    let (kind, scene, theme) = (b.kind, b.scene, &b.theme);
    let points = [
        (
            &scene.operating,
            Shape::Target,
            8.0,
            None,
            Some(theme.operating),
            false,
        ),
        (
            &scene.marker,
            Shape::Circle,
            4.5,
            Some(theme.marker),
            None,
            true,
        ),
    ];
    for (point, shape, size, fill, stroke, guides) in points {
        let Some(m) = point.as_ref().filter(|m| shown(kind, m)) else {
            continue;
        };
        fig.markers.push(Marker {
            at: chart_xy(kind, scene, m),
            shape,
            size,
            fill,
            stroke,
            label: None,
            guides,
            clamp: true,
            edge_label: true,
        });
    }
}

/// Legend: series, passive pad, then the key to the highlights (kept even when
/// absent, dimmed, so the layout does not jump while a slider moves).
pub(crate) fn add_legend(b: &Build<'_>, fig: &mut Figure, highlights: Highlights) {
    let kind = b.kind;
    let scene = b.scene;
    let theme = &b.theme;
    let pcolor = b.theme.series(b.scene.series[b.primary].color);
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
        dimmed: !highlights.negative,
    });
    fig.legend.push(LegendEntry {
        label: LEGEND_FOLD.into(),
        short_label: Some("fold (k = ∞)".into()),
        swatch: Swatch::Marker {
            shape: Shape::Diamond,
            fill: Some(theme.fold),
            stroke: None,
        },
        dimmed: !highlights.fold,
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
            dimmed: !highlights.unstable,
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
}

/// The design's load range on the load chart: a band between two dashed lines.
pub(crate) fn add_load_range(b: &Build<'_>, fig: &mut Figure) {
    let Some((lo, hi)) = b.scene.load_range else {
        return;
    };
    if b.kind != ChartKind::Load || !(lo.is_finite() && hi.is_finite() && lo < hi) {
        return;
    }
    let color = b.theme.marker;
    let d = if lo.fract() == 0.0 && hi.fract() == 0.0 {
        0
    } else {
        1
    };
    let range = format!("{}–{} N", crate::axis::num(lo, d), crate::axis::num(hi, d));
    fig.bands.push(Band {
        axis: BandAxis::Y,
        from: lo,
        to: hi,
        color,
        alpha: 0.10,
        labels: vec![format!("design {range}"), "design".into()],
    });
    for at in [lo, hi] {
        fig.ref_lines
            .push(RefLine::horizontal(at, color, 0.9, 1.2, Dash::Dashed));
    }
}
