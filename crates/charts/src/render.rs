//! Drawing every chart kind on a canvas, and its SVG output (plotters' `SVGBackend::with_string`, pure Rust, so
//! it runs in the page too: the SVG download is drawn by the same code as the canvas).

pub use crate::svg::{SvgBeside, SVG_FONT_FACTOR};
pub use crate::view::{Render, View};

use crate::dynstiff::{self, DynStiffLayout, DynStiffScene};
use crate::figure::{self, draw_figure, Figure, Style};
use crate::map::{self, MapLayout, MapScene};
use crate::pressure::{self, PressureLayout, PressureMap};
use crate::scene::{ChartKind, Scene};
use crate::schematic::{self, SchematicInfo, SchematicScene};
use crate::step::{self, StepKind, StepScene};
use crate::svg::{svg_with, SvgAlone};
use crate::{steady, ChartError, Layout};
use plotters::coord::Shift;
use plotters::prelude::{DrawingArea, DrawingBackend};

macro_rules! impl_render {
    ($($t:ty),*) => {$(
        impl Render for $t {
            fn view(&self) -> View {
                View { dark: self.dark, scale: self.scale, title: self.title }
            }
        }
    )*};
}
impl_render!(
    Scene,
    StepScene<'_>,
    DynStiffScene<'_>,
    SchematicScene,
    MapScene
);

/// The pressure map has no title switch: its title is always drawn.
impl Render for PressureMap {
    fn view(&self) -> View {
        View {
            dark: self.dark,
            scale: self.scale,
            title: true,
        }
    }
}

/// A scene drawn as one of several [`Figure`]s, chosen by its `Kind`: the steady
/// charts ([`Scene`], [`ChartKind`]) and the step lab ([`StepScene`], [`StepKind`]).
pub trait Figures: Render {
    /// Which of the scene's charts.
    type Kind: Copy;
    /// The figure of chart `kind`.
    fn figure(&self, kind: Self::Kind) -> Result<Figure, ChartError>;
}

impl Figures for Scene {
    type Kind = ChartKind;
    fn figure(&self, kind: ChartKind) -> Result<Figure, ChartError> {
        steady::figure(kind, self)
    }
}

impl Figures for StepScene<'_> {
    type Kind = StepKind;
    fn figure(&self, kind: StepKind) -> Result<Figure, ChartError> {
        step::figure(kind, self)
    }
}

/// A scene that is one drawing of its own make (not a [`Figure`]): the design map, the
/// pressure map, the schematic, the dynamic stiffness chart.
pub trait Chart {
    /// What the drawing reports back: its layout, or the scales it used.
    type Info;
    /// Draw on `root` (the whole area is used and cleared); `font_factor` corrects the
    /// backend's text size (1 on a canvas, [`SVG_FONT_FACTOR`] in SVG).
    fn draw_on<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
        font_factor: f64,
    ) -> Result<Self::Info, ChartError>;
}

/// Each single drawing is drawn by its module's `draw_styled(root, scene, &style)`.
macro_rules! impl_chart {
    ($($t:ty => $module:ident, $info:ty);* $(;)?) => {$(
        impl Chart for $t {
            type Info = $info;
            fn draw_on<DB: DrawingBackend>(
                &self,
                root: &DrawingArea<DB, Shift>,
                font_factor: f64,
            ) -> Result<$info, ChartError> {
                $module::draw_styled(root, self, &self.view().style(font_factor))
            }
        }
    )*};
}
impl_chart!(
    MapScene => map, MapLayout;
    PressureMap => pressure, PressureLayout;
    SchematicScene => schematic, SchematicInfo;
    DynStiffScene<'_> => dynstiff, DynStiffLayout;
);

/// Draw chart `kind` of `scene` on `root` (the whole area is used and cleared).
pub fn draw<DB: DrawingBackend, S: Figures>(
    root: &DrawingArea<DB, Shift>,
    kind: S::Kind,
    scene: &S,
) -> Result<Layout, ChartError> {
    draw_figure(root, &scene.figure(kind)?, &scene.view().style(1.0))
}

/// Chart `kind` of `scene` as an SVG document of `width` × `height` px, with its layout.
pub fn render_svg_layout<S: Figures>(
    kind: S::Kind,
    scene: &S,
    width: u32,
    height: u32,
) -> Result<(String, Layout), ChartError> {
    render_svg_layout_beside::<SvgAlone, S>(kind, scene, width, height)
}

/// [`render_svg_layout`], drawn on [`SvgBeside`]`<L>`.
pub fn render_svg_layout_beside<L: DrawingBackend, S: Figures>(
    kind: S::Kind,
    scene: &S,
    width: u32,
    height: u32,
) -> Result<(String, Layout), ChartError> {
    let fig = scene.figure(kind)?;
    let style = scene.view().style(SVG_FONT_FACTOR);
    svg_with::<L, _, _>(width, height, |root| draw_figure(root, &fig, &style))
}

/// Chart `kind` of `scene` as an SVG document of `width` × `height` px (the same
/// drawing as [`draw`] on a canvas of that size).
pub fn render_svg<S: Figures>(
    kind: S::Kind,
    scene: &S,
    width: u32,
    height: u32,
) -> Result<String, ChartError> {
    render_svg_beside::<SvgAlone, S>(kind, scene, width, height)
}

/// [`render_svg`], drawn on [`SvgBeside`]`<L>`.
pub fn render_svg_beside<L: DrawingBackend, S: Figures>(
    kind: S::Kind,
    scene: &S,
    width: u32,
    height: u32,
) -> Result<String, ChartError> {
    render_svg_layout_beside::<L, S>(kind, scene, width, height).map(|(svg, _)| svg)
}

/// Any [`Figure`] as an SVG document (`style.font_factor` is set for SVG here).
pub fn render_figure_svg(
    fig: &Figure,
    style: &Style,
    width: u32,
    height: u32,
) -> Result<(String, Layout), ChartError> {
    let style = Style {
        font_factor: SVG_FONT_FACTOR,
        ..*style
    };
    svg_with::<SvgAlone, _, _>(width, height, |root| draw_figure(root, fig, &style))
}

/// Draw `chart` on `root` (the whole area is used and cleared): the canvas drawing of
/// the design map, the schematic or the dynamic stiffness chart.
pub fn draw_chart<DB: DrawingBackend, C: Chart>(
    root: &DrawingArea<DB, Shift>,
    chart: &C,
) -> Result<C::Info, ChartError> {
    chart.draw_on(root, 1.0)
}

/// `chart` as an SVG document of `width` × `height` px, with what the drawing reports
/// (the same drawing as [`draw_chart`] on a canvas of that size).
pub fn render_chart_svg<C: Chart>(
    chart: &C,
    width: u32,
    height: u32,
) -> Result<(String, C::Info), ChartError> {
    render_chart_svg_beside::<SvgAlone, C>(chart, width, height)
}

/// [`render_chart_svg`], drawn on [`SvgBeside`]`<L>`.
pub fn render_chart_svg_beside<L: DrawingBackend, C: Chart>(
    chart: &C,
    width: u32,
    height: u32,
) -> Result<(String, C::Info), ChartError> {
    svg_with::<L, _, _>(width, height, |root| chart.draw_on(root, SVG_FONT_FACTOR))
}

/// Clear `root` and write `message` centred on it, in the scene's theme and scale.
pub fn draw_message<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    message: &str,
    scene: &Scene,
) -> Result<(), ChartError> {
    figure::draw_message(root, message, &scene.view().style(1.0))
}
