//! Aeropad's charts: the steady characteristic of the valve-fed pad drawn with plotters,
//! generic over [`DrawingBackend`], so the page draws to a canvas (plotters-canvas) and
//! native tests draw the very same charts to SVG (feature `svg`).
//!
//! # Contract with the page
//!
//! - Build a [`Scene`] (one curve or a preset family, the passive pad, an optional
//!   operating/hovered point) and call [`draw`] once per [`ChartKind`] on that chart's
//!   canvas. Start from `Scene::default()` and set fields (`..Scene::default()`), so that
//!   fields added later do not break the caller.
//! - [`draw`] returns a [`Layout`]: the plot rectangle (backend px) and the data ranges.
//!   Hover/tap: [`nearest`] finds the drawn point under the pointer; or use
//!   [`Layout::to_data`] / [`Layout::to_px`] with [`chart_xy`] (display coordinates).
//! - High DPI: size the canvas backing store to CSS size × devicePixelRatio and set
//!   [`Scene::scale`] to that ratio (if the backend reports CSS pixels because the page
//!   scales the context itself, leave `scale = 1`). Every length and font scales with
//!   it; the charts stay usable down to about 320 × 240 CSS px (a 390 px phone).
//! - On error ([`ChartError`]) nothing useful was drawn; [`draw_message`] writes the
//!   error text centred on the canvas instead of leaving it blank.
//! - Text is never measured through the backend (plotters' web font code would add a
//!   DOM span per label): the layout estimates widths from character counts.
//!
//! ```ignore
//! // In the page (wasm32), per chart, after the worker answered:
//! let backend = plotters_canvas::CanvasBackend::with_canvas_object(canvas).ok_or(..)?;
//! let root = backend.into_drawing_area();           // size = canvas.width × height
//! let scene = Scene { series, passive: Some(passive), marker, scale: dpr, ..Scene::default() };
//! match aeropad_charts::draw(&root, ChartKind::Load, &scene) {
//!     Ok(layout) => { /* keep `layout` for hover: nearest(kind, &scene, &layout, px, py) */ }
//!     Err(e) => aeropad_charts::draw_message(&root, &e.to_string(), &scene)?,
//! }
//! ```
//!
//! Display units exist only here: gap µm, load N, air consumption Nl/min, valve
//! pressure P1 MPa (absolute), membrane–nozzle distance µm, stiffness N/µm.
//!
//! # Later charts
//!
//! [`figure::Figure`] + [`figure::draw_figure`] is a small generic chart (linear or
//! log axes, bands, lines, markers, legend); a step response or a dynamic stiffness
//! chart builds a `Figure` of its own and gets the same look, clipping and layout.

pub mod axis;
pub mod figure;
pub mod steady;
pub mod theme;

pub use aeropad_model::{CurvePoint, SteadyCurve};
pub use axis::{AxisRange, AxisScale, Layout, PixelRect};
pub use figure::{draw_figure, Figure, Style};
pub use steady::{chart_xy, nearest, Hit, LEGEND_FOLD, LEGEND_NEGATIVE, LEGEND_PASSIVE};
pub use theme::Theme;

use plotters::coord::Shift;
use plotters::drawing::DrawingArea;
pub use plotters::prelude::DrawingBackend;

/// The four steady charts of the page.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum ChartKind {
    /// Load capacity F \[N\] vs gap h \[µm\] (`#chart-load`).
    Load,
    /// Air consumption Q \[Nl/min\] vs gap h \[µm\] (`#chart-flow`).
    Flow,
    /// Membrane–nozzle distance x \[µm\] vs valve pressure P1 \[MPa\] (`#chart-membrane`).
    Membrane,
    /// Static stiffness k \[N/µm\] vs gap h \[µm\] (`#chart-stiffness`).
    Stiffness,
}

impl ChartKind {
    /// All charts, in page order.
    pub const ALL: [ChartKind; 4] = [
        ChartKind::Load,
        ChartKind::Flow,
        ChartKind::Membrane,
        ChartKind::Stiffness,
    ];

    /// Short name: `load`, `flow`, `membrane`, `stiffness`.
    pub fn name(self) -> &'static str {
        match self {
            ChartKind::Load => "load",
            ChartKind::Flow => "flow",
            ChartKind::Membrane => "membrane",
            ChartKind::Stiffness => "stiffness",
        }
    }

    /// The canvas element id in the page: `chart-load`, …
    pub fn element_id(self) -> &'static str {
        match self {
            ChartKind::Load => "chart-load",
            ChartKind::Flow => "chart-flow",
            ChartKind::Membrane => "chart-membrane",
            ChartKind::Stiffness => "chart-stiffness",
        }
    }

    /// The kind with this [`ChartKind::name`] or [`ChartKind::element_id`].
    pub fn from_name(name: &str) -> Option<ChartKind> {
        ChartKind::ALL
            .into_iter()
            .find(|k| k.name() == name || k.element_id() == name)
    }
}

/// One curve to draw.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    /// Legend text (empty: no legend entry), e.g. `x_n = −30 µm`.
    pub label: String,
    /// Palette index ([`Theme::series`], cycled).
    pub color: usize,
    /// The traced characteristic (SI units).
    pub curve: SteadyCurve,
    /// The primary curve gets the zone bands, B and C, and the thickest line. If no
    /// series is flagged, the first one is primary.
    pub primary: bool,
}

impl Series {
    /// A series with palette colour `color`, not primary.
    pub fn new(label: impl Into<String>, color: usize, curve: SteadyCurve) -> Series {
        Series {
            label: label.into(),
            color,
            curve,
            primary: false,
        }
    }
}

/// Everything the four charts show at one moment.
#[derive(Debug, Clone, PartialEq)]
pub struct Scene {
    /// One curve, or a preset family (fig7: 4 curves, fig10: 3). Must not be empty.
    pub series: Vec<Series>,
    /// The passive pad (no valve), drawn dashed grey; not on the membrane chart.
    pub passive: Option<SteadyCurve>,
    /// Operating / hovered point, marked on every chart (clamped to the plot edge when
    /// outside, e.g. at a fold on the stiffness chart).
    pub marker: Option<CurvePoint>,
    /// Gap window \[µm\]: the h axis range, and the points that set the other ranges.
    /// Default (0, 40). Must satisfy 0 ≤ min < max.
    pub h_range_um: (f64, f64),
    /// Dark theme.
    pub dark: bool,
    /// Backend pixels per CSS pixel (devicePixelRatio): scales lines, markers and
    /// text. Default 1; accepted range (0, 16].
    pub scale: f64,
    /// Draw the chart's title inside the drawing (useful in PNG exports). Default true.
    pub title: bool,
}

impl Default for Scene {
    fn default() -> Self {
        Scene {
            series: Vec::new(),
            passive: None,
            marker: None,
            h_range_um: (0.0, 40.0),
            dark: false,
            scale: 1.0,
            title: true,
        }
    }
}

/// Why a chart could not be drawn.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ChartError {
    /// `Scene::series` is empty.
    #[error("nothing to draw: the scene has no series")]
    NoSeries,
    /// No drawable point has its gap inside `Scene::h_range_um`.
    #[error("{chart} chart: no finite point with the gap in {h_min_um}…{h_max_um} µm")]
    NoData {
        /// Chart name.
        chart: &'static str,
        /// Window lower end \[µm\].
        h_min_um: f64,
        /// Window upper end \[µm\].
        h_max_um: f64,
    },
    /// A range that is not finite, empty or reversed (`axis` names it: `h_range_um`,
    /// `x`, `y`).
    #[error("invalid {axis} range {min}…{max}: it must be finite with min < max")]
    BadRange {
        /// Which range.
        axis: &'static str,
        /// Lower end.
        min: f64,
        /// Upper end.
        max: f64,
    },
    /// `Scene::scale` outside (0, 16].
    #[error("invalid scale {0}: it must be a finite pixel ratio in (0, 16]")]
    BadScale(f64),
    /// The drawing area cannot hold a plot at this scale.
    #[error("drawing area {width}×{height} px is too small for a chart at scale {scale}")]
    AreaTooSmall {
        /// Width \[backend px\].
        width: u32,
        /// Height \[backend px\].
        height: u32,
        /// The scale asked for.
        scale: f64,
    },
    /// The drawing backend failed (canvas / SVG error text).
    #[error("drawing backend: {0}")]
    Backend(String),
}

fn style_of(scene: &Scene, font_factor: f64) -> Style {
    Style {
        scale: scene.scale,
        theme: Theme::new(scene.dark),
        font_factor,
    }
}

/// Draw chart `kind` of `scene` on `root` (the whole area is used and cleared).
pub fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    kind: ChartKind,
    scene: &Scene,
) -> Result<Layout, ChartError> {
    let fig = steady::figure(kind, scene)?;
    draw_figure(root, &fig, &style_of(scene, 1.0))
}

/// Clear `root` and write `message` centred on it, in the scene's theme and scale.
pub fn draw_message<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    message: &str,
    scene: &Scene,
) -> Result<(), ChartError> {
    figure::draw_message(root, message, &style_of(scene, 1.0))
}

/// plotters-svg writes `font-size = size / 1.24`; this undoes it so SVG text has the
/// size the canvas gets.
#[cfg(feature = "svg")]
const SVG_FONT_FACTOR: f64 = 1.24;

/// Chart `kind` of `scene` as an SVG document of `width` × `height` px, with its layout.
#[cfg(feature = "svg")]
pub fn render_svg_layout(
    kind: ChartKind,
    scene: &Scene,
    width: u32,
    height: u32,
) -> Result<(String, Layout), ChartError> {
    let fig = steady::figure(kind, scene)?;
    render_figure_svg(&fig, &style_of(scene, SVG_FONT_FACTOR), width, height)
}

/// Chart `kind` of `scene` as an SVG document of `width` × `height` px.
#[cfg(feature = "svg")]
pub fn render_svg(
    kind: ChartKind,
    scene: &Scene,
    width: u32,
    height: u32,
) -> Result<String, ChartError> {
    render_svg_layout(kind, scene, width, height).map(|(svg, _)| svg)
}

/// Any [`Figure`] as an SVG document (`style.font_factor` is set for SVG here).
#[cfg(feature = "svg")]
pub fn render_figure_svg(
    fig: &Figure,
    style: &Style,
    width: u32,
    height: u32,
) -> Result<(String, Layout), ChartError> {
    use plotters::prelude::{IntoDrawingArea, SVGBackend};
    let style = Style {
        font_factor: SVG_FONT_FACTOR,
        ..*style
    };
    let mut buf = String::new();
    let layout = {
        let root = SVGBackend::with_string(&mut buf, (width, height)).into_drawing_area();
        draw_figure(&root, fig, &style)?
    };
    Ok((buf, layout))
}
