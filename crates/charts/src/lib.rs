//! Aeropad's charts: the steady characteristic of the valve-fed pad drawn with plotters,
//! generic over [`DrawingBackend`], so the page draws to a canvas (plotters-canvas) and
//! the very same charts go to SVG ([`render_svg`] and friends, native and wasm: the
//! page's SVG download, the tests, the previews).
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
//! - Gap window: [`gap_window_um`] picks [`Scene::h_range_um`] from the curves (the
//!   paper's 0–40 µm when the regulation region lies inside it, else a nice range
//!   covering the characteristic); the load, flow and stiffness axes follow the data.
//! - Out of range: a marker beyond an axis sits at the plot edge with an arrow
//!   pointing out and its true value ("−97"); a curve beyond an axis leaves the plot
//!   (clipped at the frame, never squashed).
//! - SVG export: [`render_svg`]`(kind, &scene, w, h)` → `Result<String, _>` for the
//!   steady and step charts ([`render_svg_layout`] also returns the layout);
//!   [`render_chart_svg`]`(&scene, w, h)` for the single drawings (design map,
//!   schematic, dynamic stiffness) → the document and the drawing's layout or info.
//! - One backend type: a program that draws on a canvas and to SVG draws on
//!   [`EitherBackend`]`<Canvas, SVGBackend>` for both (the `_beside` functions), so each
//!   chart is compiled once ([`either`]).
//! - Two kinds of scene: [`Figures`] ([`Scene`], [`StepScene`]) are drawn as one of
//!   their chart kinds by [`draw`] / [`render_svg`]; a [`Chart`] ([`map::MapScene`],
//!   [`SchematicScene`], [`DynStiffScene`]) is one drawing, by [`draw_chart`] /
//!   [`render_chart_svg`].
//! - Accessibility: [`describe`]`(kind, &scene)` is a sentence from the data, e.g.
//!   "Load capacity: by-pass above 10.9 µm, regulation from 10.9 to 8.2 µm with
//!   negative stiffness between 10.2 and 9.1 µm, saturation below 8.2 µm; maximum
//!   load 528 N at 0.5 µm"; [`table`]`(kind, &scene)` the plotted numbers
//!   ([`Table`]: caption, headers, rows, display units).
//!
//! # Files
//!
//! `render` (the shared [`View`]: dark, scale, title; SVG output), `either` (two
//! backends as one type), `pen` (the one pen), `figure/` (the generic chart:
//! description, layout, paint, marks, notes, clip, occupancy), `steady/`, `step/`,
//! `dynstiff`, `schematic/` (frame, colours, valve, pad, readout), `describe`,
//! `window`, `axis`, `theme`.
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
//! # Operating point and stability on the steady charts
//!
//! [`Scene::operating`] marks the operating point on every chart as a large ring with
//! a crosshair ([`figure::Shape::Target`], legend [`LEGEND_OPERATING`]), distinct from
//! the hover disc [`Scene::marker`]. [`Scene::stability`] ([`StabilityMarks`]: one
//! `Option<Vec<bool>>` per series, from `dynamics::stability_along`, and the mass)
//! overdraws the dynamically unstable stretches thick and dashed in
//! [`Theme::unstable`], legend [`legend_unstable`]`(M)` ("dynamically unstable at
//! M = 0.5 kg", dimmed when nothing is unstable). A flag list whose length differs
//! from its curve is [`ChartError::LengthMismatch`].
//!
//! # Step-force lab ([`step`])
//!
//! [`draw`]`(root, `[`StepKind`]`::{Gap, P1, X, Flow}, &`[`StepScene`]`)` draws
//! h \[µm\], P1 \[MPa\], x \[µm\] or Q \[Nl/min\] against t \[ms\] from a
//! `dynamics::Transient`. `StepScene { t_now_s: Some(t), prediction, unstable, .. }`
//! (start from [`StepScene::new`]`(&run)`): the axes span the whole run (they do not
//! move while animating), the trajectory is drawn up to `t_now_s` with a dot and its
//! value there; the value before the step is a faint line, [`Prediction::Steady`] the
//! dashed static prediction for F + ΔF. Notes make every outcome explicit:
//! "touchdown at t = … ms" (with the contact line h_c on the gap chart) and
//! "lift-off at t = … ms" once the clock reaches the event, [`NOTE_UNSTABLE`] when
//! `unstable` is set, "no equilibrium at F + ΔF = … N" for
//! [`Prediction::NoEquilibrium`], "still moving at t = … ms" at the end of an
//! unsettled run.
//!
//! # Dynamic stiffness ([`dynstiff`])
//!
//! [`draw_chart`]`(root, &`[`DynStiffScene`]`)`: |K| \[N/µm\] (log axis
//! when it spans more than ×4) above the phase \[deg, 45° ticks\], both over log
//! frequency with lined-up axes; dashed |k_static| and dotted film K∞ reference lines
//! when supplied ([`DynStiffScene::new`] takes both from the sweep). Returns a
//! [`DynStiffLayout`] with both panels' layouts in the area's pixels.
//!
//! # Schematic ([`schematic`])
//!
//! [`draw_chart`]`(root, &`[`SchematicScene`]`)`: a section of valve and pad,
//! pressures as colour (YlGnBu from Pa to Ps, with a colour bar marking P1 and P0),
//! flows G1, G2 (per orifice), G3 as arrows of thickness ∝ mass flow (scale fixed by
//! `flow_ref`), x and h exaggerated by the printed factors ("x ×20", "gap h ×100"),
//! and a readout of P1, P0, x, h, Q, G2, G3, F. Build the scene with
//! [`SchematicScene::from_point`] (steady) or [`SchematicScene::from_sample`]
//! (transient). Needs at least 300 × 300 CSS px.
//!
//! # Other charts
//!
//! [`figure::Figure`] + [`figure::draw_figure`] is a small generic chart (linear or
//! log axes, bands, lines, markers, notes, legend); every chart here is one or two
//! `Figure`s and gets the same look, clipping and layout.

pub mod axis;
pub mod clipped;
pub mod describe;
pub mod dynstiff;
pub mod either;
pub mod figure;
pub mod map;
mod pen;
pub mod pressure;
pub mod render;
pub mod schematic;
pub mod simplify;
pub mod steady;
pub mod step;
#[cfg(test)]
mod test_util;
pub mod theme;
pub mod window;

pub use aeropad_model::{CurvePoint, SteadyCurve};
pub use axis::{AxisRange, AxisScale, Layout, PixelRect};
pub use clipped::clipped_labels;
pub use describe::{describe, table, Table};
pub use dynstiff::{DynStiffLayout, DynStiffScene, LEGEND_MAGNITUDE, LEGEND_PHASE};
pub use either::{EitherBackend, EitherError};
pub use figure::{draw_figure, Figure, Style};
pub use render::{
    draw, draw_chart, render_chart_svg, render_chart_svg_beside, render_figure_svg, render_svg,
    render_svg_beside, render_svg_layout, render_svg_layout_beside, Chart, Figures, Render,
    SvgBeside, View,
};
pub use schematic::{pressure_color, SchematicInfo, SchematicScene};
pub use steady::{
    chart_xy, legend_unstable, nearest, Hit, LEGEND_FOLD, LEGEND_NEGATIVE, LEGEND_OPERATING,
    LEGEND_PASSIVE,
};
pub use step::{Prediction, StepKind, StepScene, LEGEND_RESPONSE, NOTE_UNSTABLE};
pub use theme::Theme;
pub use window::{gap_window_um, PAPER_GAP_WINDOW_UM};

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
    /// Hovered (or picked) point, marked on every chart as a filled disc with dashed
    /// guides to the axes. Outside the axes (e.g. near a fold on the stiffness chart)
    /// it is drawn at the plot edge with an arrow pointing out and its true value.
    pub marker: Option<CurvePoint>,
    /// The operating point (the load the lab is set to), marked on every chart as a
    /// large ring with a crosshair, distinct from [`Scene::marker`]; outside the axes
    /// it gets the edge arrow and its true value likewise (k = −97 N/µm on an axis
    /// that stops at −35: an arrow on the bottom edge labelled "−97").
    pub operating: Option<CurvePoint>,
    /// Dynamic stability along the curves at one moving mass: the unstable stretches
    /// are overdrawn thick, dashed in [`Theme::unstable`], on every chart.
    pub stability: Option<StabilityMarks>,
    /// Gap window \[µm\]: the h axis range, and the points that set the other ranges
    /// (the load, flow and stiffness axes follow the data inside it). Default (0, 40),
    /// the paper's; [`gap_window_um`] picks it from the curves. Must satisfy
    /// 0 ≤ min < max.
    pub h_range_um: (f64, f64),
    /// A load range \[N\] to mark on the load chart (the design's F_lo–F_hi, issue 10):
    /// a band labelled with it between two dashed lines. Ignored unless lo < hi, both
    /// finite; not drawn on the other charts.
    pub load_range: Option<(f64, f64)>,
    /// Dark theme.
    pub dark: bool,
    /// Backend pixels per CSS pixel (devicePixelRatio): scales lines, markers and
    /// text. Default 1; accepted range (0, 16].
    pub scale: f64,
    /// Draw the chart's title inside the drawing (useful in PNG exports). Default true.
    pub title: bool,
    /// Curves drawn thin and dashed in their series' colours for comparison (the
    /// lumped film's curves when [`Scene::series`] come from the 2-D film), with one
    /// legend entry [`LEGEND_COMPARISON`]. Not used for the axis ranges. Default empty.
    pub comparison: Vec<Series>,
    /// Gas constant R of the curves' parameters \[J/(kg K)\]: the air-consumption chart
    /// shows their mass flow in Nl/min of that gas (`params::AIR_CONSUMPTION`). Default
    /// the parameters' default (air).
    pub gas_r: f64,
}

/// Legend text of [`Scene::comparison`].
pub const LEGEND_COMPARISON: &str = "lumped film (dashed)";

impl Default for Scene {
    fn default() -> Self {
        Scene {
            series: Vec::new(),
            passive: None,
            marker: None,
            operating: None,
            stability: None,
            h_range_um: (0.0, 40.0),
            load_range: None,
            dark: false,
            scale: 1.0,
            title: true,
            comparison: Vec::new(),
            gas_r: aeropad_model::Params::default().gas_r,
        }
    }
}

/// Dynamic stability flags along the scene's curves, for one moving mass (from
/// `aeropad_model::dynamics::stability_along`).
#[derive(Debug, Clone, PartialEq)]
pub struct StabilityMarks {
    /// The moving mass M the flags hold for \[kg\] (named in the legend). Finite, > 0.
    pub mass_kg: f64,
    /// Per entry of [`Scene::series`], in order: `None` = not computed, or one flag per
    /// point of that curve (`true` = dynamically stable). Missing trailing entries
    /// count as `None`; a flag list of the wrong length is an error.
    pub series: Vec<Option<Vec<bool>>>,
    /// Flags for [`Scene::passive`] (same rules).
    pub passive: Option<Vec<bool>>,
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
    /// A step or dynamic-stiffness scene without any data point.
    #[error("nothing to draw: the run or sweep has no samples")]
    NoSamples,
    /// A scene value that is not usable (`field` names it, e.g. `t_now_s`, `mass_kg`).
    #[error("invalid {field}: {value} ({rule})")]
    BadValue {
        /// The field at fault.
        field: &'static str,
        /// Its value.
        value: f64,
        /// What it must satisfy.
        rule: &'static str,
    },
    /// A per-point list does not match its curve (`what` names it, e.g.
    /// `stability.series[0]`).
    #[error("{what} has {got} entries for a curve of {expected} points")]
    LengthMismatch {
        /// Which list.
        what: String,
        /// Points of the curve.
        expected: usize,
        /// Entries given.
        got: usize,
    },
    /// The model rejected the parameters a scene was built from.
    #[error("parameters: {0}")]
    Model(String),
    /// The drawing backend failed (canvas / SVG error text).
    #[error("drawing backend: {0}")]
    Backend(String),
}

/// Clear `root` and write `message` centred on it, in the scene's theme and scale.
pub fn draw_message<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    message: &str,
    scene: &Scene,
) -> Result<(), ChartError> {
    figure::draw_message(root, message, &scene.view().style(1.0))
}
