//! The design map (`#chart-map`): the k_m × x_n plane, each cell coloured by its class
//! and shaded by its flat-band width, with tune's threshold line, a crosshair at the
//! current (k_m, x_n), the design optimum, a legend and a colour bar. k_m is on a log
//! axis, x_n linear. Generic over [`DrawingBackend`].
//!
//! Build a [`MapScene`] (cells as they arrive: a missing cell is drawn with its nearest
//! coarser parent, see `aeropad_model::design::coarse_to_fine`), call [`crate::draw_chart`],
//! keep the returned [`MapLayout`] and use [`MapLayout::pick`] for hover and click
//! (pixel → cell, pure). Moving the crosshair only needs a redraw, not new cells.

mod paint;

use crate::axis::{AxisRange, AxisScale, PixelRect};
use crate::figure::{Axis, Dash, Figure, LegendEntry, Shape, Style};
use crate::theme::Theme;
use crate::ChartError;
use aeropad_model::design::{Class, MapCell, MapSpec};
use plotters::coord::Shift;
use plotters::drawing::DrawingArea;
use plotters::prelude::DrawingBackend;

pub use paint::class_color;

/// Legend text of the threshold line.
pub const LEGEND_THRESHOLD: &str = "threshold (tune: S-bend just vanishes)";
/// Legend text of the crosshair.
pub const LEGEND_CURRENT: &str = "current k_m, x_n";
/// Legend text of the optimum marker.
pub const LEGEND_OPTIMUM: &str = "design optimum";
/// Label of the colour bar.
pub const COLORBAR_LABEL: &str = "flat band [N]";

/// Everything the map shows. SI units, as the model's map types.
#[derive(Debug, Clone, PartialEq)]
pub struct MapScene {
    /// The grid (cells per side, axis ranges).
    pub spec: MapSpec,
    /// `spec.n²` entries, row by row (x_n outer, k_m inner); `None` = not computed yet.
    pub cells: Vec<Option<MapCell>>,
    /// Threshold line: (x_n \[m\], k_m \[N/m\]) per column where tune found one
    /// (`None` breaks the line).
    pub threshold: Vec<(f64, Option<f64>)>,
    /// Current (k_m \[N/m\], x_n \[m\]): the crosshair.
    pub current: Option<(f64, f64)>,
    /// Design optimum (k_m \[N/m\], x_n \[m\]).
    pub optimum: Option<(f64, f64)>,
    /// Dark theme.
    pub dark: bool,
    /// Backend pixels per CSS pixel. Default 1, range (0, 16].
    pub scale: f64,
    /// Draw the title. Default true.
    pub title: bool,
}

impl MapScene {
    /// An empty map over `spec` (no cells yet).
    pub fn new(spec: MapSpec) -> MapScene {
        MapScene {
            spec,
            cells: vec![None; spec.n * spec.n],
            threshold: Vec::new(),
            current: None,
            optimum: None,
            dark: false,
            scale: 1.0,
            title: true,
        }
    }

    /// The cell drawn at (i, j): its own if computed, else its nearest computed coarser
    /// parent (i − i mod s, j − j mod s) for s = 2, 4, 8, …
    pub fn shown(&self, i: usize, j: usize) -> Option<&MapCell> {
        let n = self.spec.n;
        let mut s = 1;
        while s < 2 * n {
            let (pi, pj) = (i - i % s, j - j % s);
            if let Some(Some(c)) = self.cells.get(pj * n + pi) {
                return Some(c);
            }
            s *= 2;
        }
        None
    }

    /// Largest band width among the computed cells \[N\] (the colour bar's top).
    pub fn max_band(&self) -> f64 {
        self.cells
            .iter()
            .flatten()
            .map(MapCell::band_width)
            .fold(0.0, f64::max)
    }

    /// Computed cells.
    pub fn done(&self) -> usize {
        self.cells.iter().flatten().count()
    }
}

/// Where the map was drawn: the plot rectangle and the grid, for [`MapLayout::pick`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MapLayout {
    /// Plot area \[backend px\].
    pub plot: PixelRect,
    /// The grid.
    pub spec: MapSpec,
}

impl MapLayout {
    /// The cell (i, j) under backend pixel (px, py), `None` outside the plot area.
    /// Pure: the same arithmetic as the drawing (x: ln k_m, y: x_n upwards).
    pub fn pick(&self, px: f64, py: f64) -> Option<(usize, usize)> {
        let p = self.plot;
        let (w, h) = (p.width() as f64, p.height() as f64);
        let fx = (px - p.left as f64) / w;
        let fy = (p.bottom as f64 - py) / h;
        if !(0.0..=1.0).contains(&fx) || !(0.0..=1.0).contains(&fy) {
            return None;
        }
        let n = self.spec.n;
        let idx = |f: f64| ((f * n as f64).floor() as usize).min(n - 1);
        Some((idx(fx), idx(fy)))
    }

    /// Backend pixel of (k_m \[N/m\], x_n \[m\]) (may lie outside the plot).
    pub fn to_px(&self, km: f64, xn: f64) -> (f64, f64) {
        let p = self.plot;
        let (a, b) = self.spec.km_range;
        let fx = (km.ln() - a.ln()) / (b.ln() - a.ln());
        let (c, d) = self.spec.xn_range;
        let fy = (xn - c) / (d - c);
        (
            p.left as f64 + fx * p.width() as f64,
            p.bottom as f64 - fy * p.height() as f64,
        )
    }

    /// The pixel rectangle of cell (i, j): (left, top, right, bottom), on whole pixels,
    /// so neighbouring cells share their edges exactly.
    pub fn cell_rect(&self, i: usize, j: usize) -> (f64, f64, f64, f64) {
        let p = self.plot;
        let n = self.spec.n as f64;
        let x = |k: usize| (p.left as f64 + k as f64 * p.width() as f64 / n).round();
        let y = |k: usize| (p.bottom as f64 - k as f64 * p.height() as f64 / n).round();
        (x(i), y(j + 1), x(i + 1), y(j))
    }
}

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
        Axis::new(x, "membrane stiffness k_m [N/m]", Some("k_m [N/m]")),
        Axis::new(y, "nozzle preload x_n [µm]", Some("x_n [µm]")),
    );
    if scene.title {
        fig.title = Some(("Design map: k_m × x_n".into(), "class, flat band".into()));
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
