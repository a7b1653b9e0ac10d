//! Measurements from a test rig on the charts: the measured points the steady charts
//! draw over the model's curves ([`MeasuredPoint`], in [`crate::Scene::measured`]; the
//! layer is `steady::measured`), and the small residual chart of a fit
//! ([`ResidualScene`]: measured − predicted gap against the measured load).

use crate::axis::{widen_degenerate, AxisRange, AxisScale, Layout};
use crate::figure::{Axis, Dash, Figure, Marker, RefLine, Shape};
use crate::theme::Theme;
use crate::ChartError;
use plotters::coord::Shift;
use plotters::drawing::DrawingArea;
use plotters::prelude::DrawingBackend;

/// Legend text of the measured points.
pub const LEGEND_MEASURED: &str = "measured";

/// One measured operating point, in the charts' display units. The load and the gap
/// are always measured; the others where the file has them.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MeasuredPoint {
    /// Gap h \[µm\].
    pub h_um: f64,
    /// Load F \[N\].
    pub load_n: f64,
    /// Air consumption Q \[Nl/min\].
    pub flow_nl_min: Option<f64>,
    /// Valve pressure P1, absolute \[MPa\].
    pub p1_mpa: Option<f64>,
    /// Membrane–nozzle distance x \[µm\].
    pub x_um: Option<f64>,
}

/// The residual chart: the gap residual of every data row against its load.
#[derive(Debug, Clone, PartialEq)]
pub struct ResidualScene {
    /// (measured load \[N\], measured − predicted gap \[µm\]) per data row.
    pub rows: Vec<(f64, f64)>,
    /// Dark theme.
    pub dark: bool,
    /// Backend pixels per CSS pixel.
    pub scale: f64,
}

/// The residual chart's figure: the residuals as discs around a zero line, the
/// vertical axis symmetric about zero.
pub fn residual_figure(scene: &ResidualScene) -> Result<Figure, ChartError> {
    let rows: Vec<(f64, f64)> = scene
        .rows
        .iter()
        .copied()
        .filter(|(f, r)| f.is_finite() && r.is_finite())
        .collect();
    if rows.is_empty() {
        return Err(ChartError::NoSamples);
    }
    let theme = Theme::new(scene.dark);
    let (f0, f1) = rows
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &(f, _)| {
            (a.min(f), b.max(f))
        });
    let pad = 0.05 * (f1 - f0).max(1.0);
    let (f0, f1) = widen_degenerate(f0 - pad, f1 + pad);
    let big = rows.iter().fold(0.0_f64, |a, &(_, r)| a.max(r.abs()));
    let half = if big > 0.0 { 1.15 * big } else { 1.0 };
    let x = Axis::new(
        AxisRange::new("x", f0, f1, AxisScale::Linear)?,
        "load F [N]",
        Some("F [N]"),
    );
    let y = Axis::new(
        AxisRange::new("y", -half, half, AxisScale::Linear)?,
        "gap residual [µm]",
        Some("Δh [µm]"),
    );
    let mut fig = Figure::new(x, y);
    fig.ref_lines
        .push(RefLine::horizontal(0.0, theme.axis, 0.8, 1.0, Dash::Solid));
    fig.markers = rows
        .iter()
        .map(|&at| Marker {
            at,
            shape: Shape::Circle,
            size: 3.0,
            fill: Some(theme.series(0)),
            stroke: None,
            label: None,
            guides: false,
            clamp: false,
            edge_label: false,
        })
        .collect();
    Ok(fig)
}

/// Draw the residual chart on `root` (the whole area is used and cleared).
pub fn draw_residuals<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    scene: &ResidualScene,
) -> Result<Layout, ChartError> {
    crate::view::draw_small(root, scene.dark, scene.scale, || residual_figure(scene))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scene(rows: Vec<(f64, f64)>) -> ResidualScene {
        ResidualScene {
            rows,
            dark: false,
            scale: 1.0,
        }
    }

    #[test]
    fn the_residual_axis_is_symmetric_and_holds_every_residual() {
        let fig = residual_figure(&scene(vec![(10.0, 0.2), (50.0, -0.5), (90.0, 0.1)])).unwrap();
        let (lo, hi) = (fig.y.range.min, fig.y.range.max);
        assert_eq!(lo, -hi);
        assert!(hi > 0.5 && hi < 0.6, "{hi}");
        assert!(fig.x.range.min < 10.0 && fig.x.range.max > 90.0);
        assert_eq!(fig.markers.len(), 3);
    }

    #[test]
    fn rows_that_are_not_numbers_are_left_out_and_none_is_an_error() {
        let fig = residual_figure(&scene(vec![(10.0, f64::NAN), (20.0, 0.1)])).unwrap();
        assert_eq!(fig.markers.len(), 1);
        assert!(matches!(
            residual_figure(&scene(vec![(f64::NAN, 0.0)])),
            Err(ChartError::NoSamples)
        ));
    }

    #[test]
    fn the_residual_chart_draws_as_svg() {
        let s = scene(vec![(10.0, 0.2), (50.0, -0.5)]);
        let (svg, layout) = crate::render::render_figure_svg(
            &residual_figure(&s).unwrap(),
            &crate::Style::default(),
            400,
            160,
        )
        .unwrap();
        assert!(svg.contains("<svg"));
        assert!(layout.plot.right > layout.plot.left);
    }
}
