//! A tolerance study on the charts: the 5–95 % gap band of the built parts over the
//! load range on the load chart ([`GapBand`], in [`crate::Scene::gap_band`]; its layer
//! is `steady::band`, in the one steady render path), the histogram of the parts' gap
//! spreads with the spec line ([`HistogramScene`]) and the sensitivity bars
//! ([`SensitivityScene`]). Both small charts are [`Figure`]s, so they draw on any
//! plotters backend (canvas in the page, SVG for export) through [`draw_figure`].

use crate::axis::{widen_degenerate, AxisRange, AxisScale, Layout};
use crate::figure::{
    draw_figure, Axis, Dash, Figure, LegendEntry, Line, Marker, Note, RefLine, Shape, Swatch,
};
use crate::svg::{svg_with, SVG_FONT_FACTOR};
use crate::theme::Theme;
use crate::view::View;
use crate::ChartError;
use plotters::coord::Shift;
use plotters::drawing::DrawingArea;
use plotters::prelude::DrawingBackend;

/// Legend text of the gap band on the load chart.
pub const LEGEND_GAP_BAND: &str = "built parts: 5–95 % of the gap";

/// Bins of the spread histogram.
pub const HISTOGRAM_BINS: usize = 24;

/// The gap band of a tolerance study: at each load, the 5 % and 95 % quantiles of the
/// parts' first-equilibrium gap (display units; `None` where no quantile exists).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct GapBand {
    /// Loads \[N\], ascending.
    pub load_n: Vec<f64>,
    /// 5 % quantile of the gap at each load \[µm\].
    pub h05_um: Vec<Option<f64>>,
    /// 95 % quantile \[µm\].
    pub h95_um: Vec<Option<f64>>,
}

impl GapBand {
    /// The band's outline on the load chart (x = gap, y = load): up the 5 % edge, down
    /// the 95 % edge, closed; a load without both quantiles breaks it (NaN).
    pub fn outline(&self) -> Vec<(f64, f64)> {
        let edge = |hs: &[Option<f64>]| -> Vec<(f64, f64)> {
            self.load_n
                .iter()
                .zip(hs)
                .map(|(&f, h)| (h.unwrap_or(f64::NAN), f))
                .collect()
        };
        let mut pts = edge(&self.h05_um);
        let mut back = edge(&self.h95_um);
        back.reverse();
        let first = pts.first().copied();
        pts.extend(back);
        pts.extend(first);
        pts
    }
}

/// The spread histogram: every part's gap spread over the load range and the spec.
#[derive(Debug, Clone, PartialEq)]
pub struct HistogramScene {
    /// The parts' spreads \[µm\] (parts with an equilibrium everywhere in the range).
    pub spreads_um: Vec<f64>,
    /// The spec \[µm\].
    pub spec_um: f64,
    /// The note in the plot, e.g. `yield 87.2 % (85.6–88.6 %)`.
    pub note: String,
    /// Dark theme.
    pub dark: bool,
    /// Backend pixels per CSS pixel.
    pub scale: f64,
}

/// The bins of `spreads` over `lo..hi`: (left edge, right edge, count) per bin.
pub fn bins(spreads: &[f64], lo: f64, hi: f64, n: usize) -> Vec<(f64, f64, usize)> {
    let n = n.max(1);
    let w = (hi - lo) / n as f64;
    let mut counts = vec![0usize; n];
    for &s in spreads.iter().filter(|s| s.is_finite()) {
        let i = (((s - lo) / w).floor().max(0.0) as usize).min(n - 1);
        counts[i] += 1;
    }
    counts
        .into_iter()
        .enumerate()
        .map(|(i, c)| (lo + w * i as f64, lo + w * (i + 1) as f64, c))
        .collect()
}

/// The histogram's figure: the bins as a step outline from zero, the spec as a
/// vertical dashed line, the yield as a note.
pub fn histogram_figure(scene: &HistogramScene) -> Result<Figure, ChartError> {
    let spreads: Vec<f64> = scene
        .spreads_um
        .iter()
        .copied()
        .filter(|s| s.is_finite())
        .collect();
    if spreads.is_empty() {
        return Err(ChartError::NoSamples);
    }
    let theme = Theme::new(scene.dark);
    let hi_data = spreads.iter().fold(0.0_f64, |a, &s| a.max(s));
    let spec = if scene.spec_um.is_finite() {
        scene.spec_um
    } else {
        0.0
    };
    let (lo, hi) = widen_degenerate(0.0, 1.08 * hi_data.max(spec));
    let counted = bins(&spreads, lo, hi, HISTOGRAM_BINS);
    let most = counted.iter().map(|b| b.2).max().unwrap_or(1).max(1) as f64;
    let x = Axis::new(
        AxisRange::new("x", lo, hi, AxisScale::Linear)?,
        "gap spread over the load range [µm]",
        Some("spread [µm]"),
    );
    let y = Axis::new(
        AxisRange::new("y", 0.0, 1.12 * most, AxisScale::Linear)?,
        "parts",
        None,
    );
    let mut fig = Figure::new(x, y);
    let mut steps = vec![(lo, 0.0)];
    for &(a, b, c) in &counted {
        steps.push((a, c as f64));
        steps.push((b, c as f64));
    }
    steps.push((hi, 0.0));
    fig.lines.push(Line {
        points: steps,
        color: theme.series(0),
        alpha: 1.0,
        width: 1.6,
        dash: Dash::Solid,
    });
    fig.ref_lines.push(RefLine::vertical(
        spec,
        theme.negative,
        0.95,
        1.6,
        Dash::Dashed,
    ));
    fig.legend.push(LegendEntry {
        label: format!("spec {} µm", crate::axis::num(spec, 2)),
        short_label: Some("spec".into()),
        swatch: Swatch::Line {
            color: theme.negative,
            width: 1.6,
            dash: Dash::Dashed,
        },
        dimmed: false,
    });
    if !scene.note.is_empty() {
        fig.notes.push(Note {
            text: scene.note.clone(),
            short_text: None,
            color: theme.text,
            near: None,
        });
    }
    Ok(fig)
}

/// Draw the histogram on `root` (the whole area is used and cleared).
pub fn draw_histogram<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    scene: &HistogramScene,
) -> Result<Layout, ChartError> {
    crate::view::draw_small(root, scene.dark, scene.scale, || histogram_figure(scene))
}

/// The histogram as an SVG document of `width` × `height` px, drawn on
/// [`crate::SvgBeside`]`<L>` (the page's backend: one copy of the painter).
pub fn histogram_svg<L: DrawingBackend>(
    scene: &HistogramScene,
    width: u32,
    height: u32,
) -> Result<String, ChartError> {
    small_svg::<L>(scene.dark, histogram_figure(scene)?, width, height)
}

/// The sensitivity bars as an SVG document, as [`histogram_svg`].
pub fn sensitivity_svg<L: DrawingBackend>(
    scene: &SensitivityScene,
    width: u32,
    height: u32,
) -> Result<String, ChartError> {
    small_svg::<L>(scene.dark, sensitivity_figure(scene)?, width, height)
}

/// `figure` as an SVG document of `width` × `height` px in the `dark` or light theme.
fn small_svg<L: DrawingBackend>(
    dark: bool,
    figure: Figure,
    width: u32,
    height: u32,
) -> Result<String, ChartError> {
    let view = View {
        dark,
        scale: 1.0,
        title: false,
    };
    let style = view.style(SVG_FONT_FACTOR);
    svg_with::<L, _, _>(width, height, |root| draw_figure(root, &figure, &style)).map(|(s, _)| s)
}

/// The sensitivity bars: one bar a toleranced key, most influential on top.
#[derive(Debug, Clone, PartialEq)]
pub struct SensitivityScene {
    /// (label, value) per key, most influential first; a value is in −1 … 1 (a Sobol
    /// index or a rank correlation).
    pub rows: Vec<(String, f64)>,
    /// What the values are, e.g. `first-order Sobol index of the spread`.
    pub measure: String,
    /// Dark theme.
    pub dark: bool,
    /// Backend pixels per CSS pixel.
    pub scale: f64,
}

/// The bars' figure: horizontal bars from zero (thick lines), each labelled with its
/// key and value; row i from the top at y = n − i.
pub fn sensitivity_figure(scene: &SensitivityScene) -> Result<Figure, ChartError> {
    let rows: Vec<&(String, f64)> = scene.rows.iter().filter(|r| r.1.is_finite()).collect();
    if rows.is_empty() {
        return Err(ChartError::NoSamples);
    }
    let theme = Theme::new(scene.dark);
    let low = rows.iter().fold(0.0_f64, |a, r| a.min(r.1));
    let high = rows.iter().fold(0.0_f64, |a, r| a.max(r.1));
    let (x0, x1) = widen_degenerate(low.min(0.0) * 1.1, (high * 1.35).max(0.1));
    let n = rows.len() as f64;
    let x = Axis::new(
        AxisRange::new("x", x0, x1, AxisScale::Linear)?,
        scene.measure.clone(),
        Some("sensitivity"),
    );
    let mut y = Axis::new(
        AxisRange::new("y", 0.4, n + 0.6, AxisScale::Linear)?,
        "",
        None,
    );
    // The rows are categories, labelled at their bars: no numbers on this axis.
    y.step = Some(1e9);
    let mut fig = Figure::new(x, y);
    fig.ref_lines
        .push(RefLine::vertical(0.0, theme.axis, 0.8, 1.0, Dash::Solid));
    for (i, (label, v)) in rows.iter().enumerate() {
        let at = n - i as f64;
        fig.lines.push(Line {
            points: vec![(0.0, at), (*v, at)],
            color: theme.series(0),
            alpha: 0.85,
            width: 12.0,
            dash: Dash::Solid,
        });
        fig.markers.push(Marker {
            at: (v.max(0.0), at),
            shape: Shape::Circle,
            size: 0.5,
            fill: Some(theme.series(0)),
            stroke: None,
            label: Some(format!("{label} {}", crate::axis::num(*v, 2))),
            guides: false,
            clamp: true,
            edge_label: false,
        });
    }
    Ok(fig)
}

/// Draw the sensitivity bars on `root` (the whole area is used and cleared).
pub fn draw_sensitivity<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    scene: &SensitivityScene,
) -> Result<Layout, ChartError> {
    crate::view::draw_small(root, scene.dark, scene.scale, || sensitivity_figure(scene))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn histogram(spreads: Vec<f64>) -> HistogramScene {
        HistogramScene {
            spreads_um: spreads,
            spec_um: 0.5,
            note: "yield 50 % (10–90 %)".into(),
            dark: false,
            scale: 1.0,
        }
    }

    #[test]
    fn every_spread_falls_in_one_bin() {
        let s = [0.0, 0.1, 0.25, 0.5, 0.99, 1.0];
        let b = bins(&s, 0.0, 1.0, 4);
        assert_eq!(b.len(), 4);
        assert_eq!(b.iter().map(|x| x.2).sum::<usize>(), s.len());
        assert_eq!(b[0].2, 2);
        assert_eq!(b[3].2, 2, "the top edge counts in the last bin");
        assert_eq!((b[1].0, b[1].1), (0.25, 0.5));
    }

    #[test]
    fn the_histogram_holds_the_spec_and_every_part() {
        let fig = histogram_figure(&histogram(vec![0.2, 0.3, 0.3, 0.8])).unwrap();
        assert!(fig.x.range.max >= 0.8 && fig.x.range.min == 0.0);
        assert_eq!(fig.ref_lines[0].at, 0.5);
        assert!(fig.ref_lines[0].vertical);
        assert_eq!(fig.notes.len(), 1);
        assert!(fig.y.range.max >= 2.0);
        assert!(matches!(
            histogram_figure(&histogram(vec![f64::NAN])),
            Err(ChartError::NoSamples)
        ));
    }

    #[test]
    fn the_bars_are_labelled_and_the_first_row_is_on_top() {
        let s = SensitivityScene {
            rows: vec![("x_n".into(), 0.7), ("k_m".into(), 0.2)],
            measure: "first-order Sobol index".into(),
            dark: false,
            scale: 1.0,
        };
        let fig = sensitivity_figure(&s).unwrap();
        assert_eq!(fig.lines.len(), 2);
        assert!(fig.lines[0].points[0].1 > fig.lines[1].points[0].1);
        assert_eq!(fig.markers[0].label.as_deref(), Some("x_n 0.70"));
    }

    #[test]
    fn the_band_outline_is_closed_and_breaks_where_a_quantile_is_missing() {
        let band = GapBand {
            load_n: vec![150.0, 200.0, 250.0],
            h05_um: vec![Some(10.0), Some(9.0), None],
            h95_um: vec![Some(11.0), Some(10.0), Some(9.5)],
        };
        let o = band.outline();
        assert_eq!(o.len(), 7);
        assert_eq!(o[0], o[6]);
        assert!(o[2].0.is_nan());
    }

    #[test]
    fn both_small_charts_draw_as_svg() {
        let svg =
            histogram_svg::<crate::svg::SvgAlone>(&histogram(vec![0.2, 0.4]), 640, 300).unwrap();
        assert!(
            svg.contains("<svg") && svg.contains("spec 0.50 µm"),
            "{svg}"
        );
        let bars = SensitivityScene {
            rows: vec![("k_m".into(), 0.66), ("x_n".into(), 0.07)],
            measure: "first-order Sobol index of the spread".into(),
            dark: false,
            scale: 1.0,
        };
        let svg = sensitivity_svg::<crate::svg::SvgAlone>(&bars, 640, 300).unwrap();
        assert!(svg.contains("k_m 0.66"), "{svg}");
        assert!(
            !svg.contains(">1.0<") && !svg.contains(">2.0<"),
            "no row numbers"
        );
    }
}
