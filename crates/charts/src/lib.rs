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
mod error;
pub mod figure;
pub mod fit;
pub mod map;
pub mod number;
mod pen;
pub mod pressure;
pub mod render;
mod scene;
pub mod schematic;
pub mod simplify;
pub mod steady;
pub mod step;
mod svg;
#[cfg(test)]
mod test_util;
pub mod theme;
pub mod tolerance;
mod view;
pub mod window;

pub use aeropad_model::{CurvePoint, SteadyCurve};
pub use axis::{AxisRange, AxisScale, Layout, PixelRect};
pub use clipped::clipped_labels;
pub use describe::{describe, table, Table};
pub use dynstiff::{DynStiffLayout, DynStiffScene, LEGEND_MAGNITUDE, LEGEND_PHASE};
pub use either::{EitherBackend, EitherError};
pub use error::ChartError;
pub use figure::{draw_figure, Figure, Style};
pub use map::{describe_map, map_table};
pub use plotters::prelude::DrawingBackend;
pub use pressure::{describe_pressure, pressure_table};
pub use render::{
    draw, draw_chart, draw_message, render_chart_svg, render_chart_svg_beside, render_figure_svg,
    render_svg, render_svg_beside, render_svg_layout, render_svg_layout_beside, Chart, Figures,
    SvgBeside,
};
pub use scene::{ChartKind, Scene, Series, StabilityMarks, LEGEND_COMPARISON};
pub use schematic::{pressure_color, SchematicInfo, SchematicScene};
pub use steady::{
    chart_xy, legend_unstable, nearest, Hit, LEGEND_FOLD, LEGEND_NEGATIVE, LEGEND_OPERATING,
    LEGEND_PASSIVE,
};
pub use step::{Prediction, StepKind, StepScene, LEGEND_RESPONSE, NOTE_UNSTABLE};
pub use theme::Theme;
pub use view::{Render, View};
pub use window::{gap_window_um, PAPER_GAP_WINDOW_UM};
