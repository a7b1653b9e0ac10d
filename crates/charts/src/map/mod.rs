//! The design map (`#chart-map`): the k_m × x_n plane, each cell coloured by its class
//! and shaded by its flat-band width, with tune's threshold line, a crosshair at the
//! current (k_m, x_n), the design optimum, a legend and a colour bar. k_m is on a log
//! axis, x_n linear. Generic over [`DrawingBackend`].
//!
//! Build a [`MapScene`] (cells as they arrive: a missing cell is drawn with its nearest
//! coarser parent, see `aeropad_model::design::coarse_to_fine`), call [`crate::draw_chart`],
//! keep the returned [`MapLayout`] and use [`MapLayout::pick`] for hover and click
//! (pixel → cell, pure). Moving the crosshair only needs a redraw, not new cells.
//! [`describe_map`] and [`map_table`] give the map in words and as a table, like the
//! steady charts' [`crate::describe()`] and [`crate::table()`].
//!
//! Files: this one the frame and the drawing order; `scene` what the map shows and
//! where it went; `paint` the cells and overlays; `describe` the text and the table.

mod describe;
mod paint;
mod scene;

pub use describe::{describe_map, map_table};
pub use scene::{
    MapLayout, MapScene, COLORBAR_LABEL, KM_AXIS_LABEL, LEGEND_CURRENT, LEGEND_OPTIMUM,
    LEGEND_THRESHOLD, MAP_CAPTION, XN_AXIS_LABEL,
};

use crate::axis::{AxisRange, AxisScale};
use crate::figure::{Axis, Dash, Figure, LegendEntry, Shape, Style};
use crate::theme::Theme;
use crate::ChartError;
use aeropad_model::design::Class;
use plotters::coord::Shift;
use plotters::drawing::DrawingArea;
use plotters::prelude::DrawingBackend;

pub use paint::class_color;

fn check(scene: &MapScene) -> Result<(), ChartError> {
    let n = scene.spec.n;
    if n == 0 {
        return Err(ChartError::BadValue {
            field: "spec.n",
            value: 0.0,
            rule: "at least one cell per side",
        });
    }
    if scene.cells.len() != n * n {
        return Err(ChartError::LengthMismatch {
            what: "cells".into(),
            expected: n * n,
            got: scene.cells.len(),
        });
    }
    if !(scene.scale.is_finite() && scene.scale > 0.0 && scene.scale <= 16.0) {
        return Err(ChartError::BadScale(scene.scale));
    }
    Ok(())
}

/// The axes, title and legend of the map as a [`Figure`] (the cells and overlays are
/// painted over its plot area).
fn frame(scene: &MapScene) -> Result<Figure, ChartError> {
    let (ka, kb) = scene.spec.km_range;
    let (xa, xb) = scene.spec.xn_range;
    let x = AxisRange::new("x", ka, kb, AxisScale::Log10)?;
    let y = AxisRange::new("y", xa * 1e6, xb * 1e6, AxisScale::Linear)?;
    let mut fig = Figure::new(
        Axis::new(x, KM_AXIS_LABEL, Some("k_m [N/m]")),
        Axis::new(y, XN_AXIS_LABEL, Some("x_n [µm]")),
    );
    if scene.title {
        fig.title = Some((MAP_CAPTION.into(), "class, flat band".into()));
    }
    let theme = Theme::new(scene.dark);
    for class in Class::ALL {
        let fill = Some(class_color(class, &theme));
        fig.legend.push(LegendEntry::marker(
            class.as_str(),
            Shape::Square,
            fill,
            None,
        ));
    }
    fig.legend.push(LegendEntry::line(
        LEGEND_THRESHOLD,
        theme.fold,
        2.0,
        Dash::Solid,
    ));
    let current = LegendEntry::marker(LEGEND_CURRENT, Shape::Target, None, Some(theme.operating));
    fig.legend.push(LegendEntry {
        short_label: Some("current".into()),
        dimmed: scene.current.is_none(),
        ..current
    });
    let (fill, stroke) = (Some(theme.marker), Some(theme.background));
    let optimum = LegendEntry::marker(LEGEND_OPTIMUM, Shape::Diamond, fill, stroke);
    fig.legend.push(LegendEntry {
        short_label: Some("optimum".into()),
        dimmed: scene.optimum.is_none(),
        ..optimum
    });
    Ok(fig)
}

/// Draw the map on `root` in `style` (the whole area is used and cleared); the page
/// calls it through [`crate::draw_chart`], SVG through [`crate::render_chart_svg`].
pub(crate) fn draw_styled<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    scene: &MapScene,
    style: &Style,
) -> Result<MapLayout, ChartError> {
    check(scene)?;
    let fig = frame(scene)?;
    let layout = paint::paint(root, scene, &fig, style)?;
    root.present().map_err(crate::figure::backend_err)?;
    Ok(layout)
}
