//! The four steady charts (load, flow, membrane, stiffness vs gap or valve pressure)
//! built as [`Figure`]s from a [`Scene`]: data in display units, robust axis ranges,
//! zone bands with B and C, negative-stiffness highlights, fold markers, the legend.
//!
//! Files: this one the order of the layers and the hover hit test; `build` the points,
//! the scene checks and what the layers share; `ranges` the axis ranges, `layers` each
//! layer, `comparison` the dashed comparison curves.

mod band;
mod build;
mod comparison;
mod layers;
mod measured;
mod ranges;

pub(crate) use build::*;
pub use build::{
    chart_xy, legend_unstable, LEGEND_FOLD, LEGEND_NEGATIVE, LEGEND_OPERATING, LEGEND_PASSIVE,
    UNSTABLE_WIDTH,
};
use layers::*;
pub(crate) use layers::{fold_indices, negative_runs};
pub(crate) use ranges::ranges;

use crate::axis::Layout;
use crate::figure::{Axis, Dash, Figure, RefLine};
use crate::theme::Theme;
use crate::{ChartError, ChartKind, Scene};
use aeropad_model::CurvePoint;

/// Build the figure of chart `kind` for `scene`.
pub fn figure(kind: ChartKind, scene: &Scene) -> Result<Figure, ChartError> {
    validate(scene)?;
    let theme = Theme::new(scene.dark);
    let (xr, yr) = ranges(kind, scene)?;
    let ((xl, xs), (yl, ys)) = labels(kind);
    let primary = primary_index(scene);
    let mut order: Vec<usize> = (0..scene.series.len()).filter(|&i| i != primary).collect();
    order.push(primary);
    let b = Build {
        kind,
        scene,
        theme,
        primary,
        family: scene.series.len() > 1,
        y_span: yr.max - yr.min,
        order,
    };
    let mut fig = Figure {
        title: scene
            .title
            .then(|| (title(kind).0.to_string(), title(kind).1.to_string())),
        ..Figure::new(Axis::new(xr, xl, Some(xs)), Axis::new(yr, yl, Some(ys)))
    };

    let pcurve = &scene.series[primary].curve;
    if let Some(b) = zone_bands(kind, pcurve, &xr, &yr, &theme) {
        fig.bands = b;
    }
    add_load_range(&b, &mut fig);
    if kind == ChartKind::Stiffness {
        fig.ref_lines
            .push(RefLine::horizontal(0.0, theme.axis, 0.8, 1.0, Dash::Solid));
    }

    add_passive(&b, &mut fig);
    let negative = add_negative(&b, &mut fig);
    comparison::add_comparison(&b, &mut fig);
    add_series(&b, &mut fig);
    let unstable = add_unstable(&b, &mut fig);
    let fold = add_folds(&b, &mut fig);
    add_b_c(&b, &mut fig);
    add_points(&b, &mut fig);
    let highlights = Highlights {
        negative,
        fold,
        unstable,
    };
    add_legend(&b, &mut fig, highlights);
    comparison::add_comparison_legend(&b, &mut fig);
    measured::add_measured(&b, &mut fig);
    band::add_gap_band(kind, scene.gap_band.as_ref(), &b.theme, &mut fig);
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
            let (x, y) = chart_xy(kind, scene, p);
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
    use crate::axis::AxisRange;
    use crate::figure::BandAxis;
    use crate::Series;
    use aeropad_model::{solve_curve, CurveOptions, Params, Zone};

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
        let kb = chart_xy(ChartKind::Stiffness, &scene, &c.points[c.b.expect("B")]).1;
        assert!(kb < 0.0 && y.min < kb, "k(B) = {kb}, axis {y:?}");
        // Next to the fold |k| is orders of magnitude larger: clipped, not scaled to.
        let f = c.folds[0];
        let k_next = chart_xy(ChartKind::Stiffness, &scene, &c.points[f + 1])
            .1
            .abs();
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

    /// The zone bands of chart `kind` for the default scene's first curve, as (from, to)
    /// in drawing order, with the chart's axis ranges.
    fn default_band_edges(kind: ChartKind) -> (Scene, AxisRange, AxisRange, Vec<(f64, f64)>) {
        let scene = default_scene();
        let (x, y) = ranges(kind, &scene).expect("ranges");
        let c = &scene.series[0].curve;
        let bands = zone_bands(kind, c, &x, &y, &Theme::LIGHT).expect("bands");
        assert!(
            bands.iter().all(|b| b.axis == kind_band_axis(kind)),
            "{kind:?}"
        );
        let edges = bands.iter().map(|b| (b.from, b.to)).collect();
        (scene, x, y, edges)
    }

    /// Load bands run along y on the load chart; the other charts band the gap axis x.
    fn kind_band_axis(kind: ChartKind) -> BandAxis {
        if kind == ChartKind::Load {
            BandAxis::Y
        } else {
            BandAxis::X
        }
    }

    #[test]
    fn load_chart_zones_are_load_bands_meeting_at_b_and_c() {
        let (scene, _, y, edges) = default_band_edges(ChartKind::Load);
        let c = &scene.series[0].curve;
        let fb = c.points[c.b.expect("B")].load;
        let fc = c.points[c.c.expect("C")].load;
        assert_eq!(edges, [(y.min, fb), (fb, fc), (fc, y.max)]);
    }

    #[test]
    fn gap_bands_give_the_whole_regulating_branch_to_regulation() {
        let (scene, x, _, edges) = default_band_edges(ChartKind::Flow);
        let c = &scene.series[0].curve;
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
        assert_eq!(edges, [(x.max, hi), (hi, lo), (lo, x.min)]);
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
