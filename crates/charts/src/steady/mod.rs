//! The four steady charts (load, flow, membrane, stiffness vs gap or valve pressure)
//! built as [`Figure`]s from a [`Scene`]: data in display units, robust axis ranges,
//! zone bands with B and C, negative-stiffness highlights, fold markers, the legend.
//!
//! Files: this one the points, the scene checks and the order of the layers;
//! `ranges` the axis ranges, `layers` each layer.

mod comparison;
mod layers;
mod ranges;

use layers::*;
pub(crate) use layers::{fold_indices, negative_runs};
pub(crate) use ranges::ranges;

use crate::axis::Layout;
use crate::figure::{Axis, Dash, Figure, RefLine};
use crate::render::Render;
use crate::theme::Theme;
use crate::{ChartError, ChartKind, Scene};
use aeropad_model::params::AIR_CONSUMPTION;
use aeropad_model::{CurvePoint, SteadyCurve, Zone};

/// Display coordinates of point `p` of `scene` in chart `kind`: µm, N, Nl/min (for the
/// scene's gas), MPa, N/µm. The stiffness is ±∞ at a fold (the caller clamps it to the
/// plot edge).
pub fn chart_xy(kind: ChartKind, scene: &Scene, p: &CurvePoint) -> (f64, f64) {
    match kind {
        ChartKind::Load => (p.h * 1e6, p.load),
        ChartKind::Flow => (p.h * 1e6, AIR_CONSUMPTION.from_si_gas(scene.gas_r, p.flow)),
        ChartKind::Membrane => (p.p1 * 1e-6, p.x * 1e6),
        ChartKind::Stiffness => (p.h * 1e6, p.stiffness * 1e-6),
    }
}

/// Whether point `p` is drawn in chart `kind` at all (the passive pad has no membrane).
pub(crate) fn shown(kind: ChartKind, p: &CurvePoint) -> bool {
    !(kind == ChartKind::Membrane && p.zone == Zone::Passive)
}

pub(crate) fn in_window(scene: &Scene, p: &CurvePoint) -> bool {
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
    scene.view().check_scale()?;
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
    runs_where(flags.len(), |i| !flags[i], widen)
}

/// Index runs (first, last) of the indices in 0..n where `hit` holds; with `widen`,
/// one more index on both sides (within 0..n).
pub(crate) fn runs_where(
    n: usize,
    hit: impl Fn(usize) -> bool,
    widen: bool,
) -> Vec<(usize, usize)> {
    let mut runs = Vec::new();
    let mut i = 0;
    while i < n {
        if hit(i) {
            let start = i;
            while i < n && hit(i) {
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
pub(crate) fn curves(kind: ChartKind, scene: &Scene) -> Vec<(Option<usize>, &SteadyCurve)> {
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
pub(crate) fn labels(
    kind: ChartKind,
) -> ((&'static str, &'static str), (&'static str, &'static str)) {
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

pub(crate) fn title(kind: ChartKind) -> (&'static str, &'static str) {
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

/// Width of the dynamically-unstable overlay \[CSS px\].
pub const UNSTABLE_WIDTH: f64 = 4.0;

/// Legend texts (stable: the tests and the page may look for them).
pub const LEGEND_PASSIVE: &str = "passive pad (no valve)";
/// Legend text of the negative-stiffness highlight.
pub const LEGEND_NEGATIVE: &str = "negative stiffness (overcompensation)";
/// Legend text of the fold markers.
pub const LEGEND_FOLD: &str = "fold: infinite stiffness";

/// Which highlights the data have (their legend entries are dimmed otherwise).
#[derive(Debug, Clone, Copy)]
pub(crate) struct Highlights {
    pub(crate) negative: bool,
    pub(crate) fold: bool,
    pub(crate) unstable: bool,
}

/// What the parts of one steady figure share.
pub(crate) struct Build<'a> {
    pub(crate) kind: ChartKind,
    pub(crate) scene: &'a Scene,
    pub(crate) theme: Theme,
    /// Index of the primary series.
    pub(crate) primary: usize,
    /// More than one series (a preset family).
    pub(crate) family: bool,
    /// Height of the y axis (display units), to tell jumps through infinity.
    pub(crate) y_span: f64,
    /// Series indices in drawing order (primary last).
    pub(crate) order: Vec<usize>,
}

impl Build<'_> {
    /// Line width of series `i` \[CSS px\].
    pub(crate) fn line_w(&self, i: usize) -> f64 {
        if !self.family || i == self.primary {
            2.2
        } else {
            1.6
        }
    }
}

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
