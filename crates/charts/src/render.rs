//! The one render style every scene shares ([`View`]: dark, scale, title), and the
//! SVG output of every chart kind (plotters' `SVGBackend::with_string`, pure Rust, so
//! it runs in the page too: the SVG download is drawn by the same code as the canvas).

use crate::figure::{draw_figure, Figure, Style};
use crate::step::{self, StepKind, StepScene};
use crate::{dynstiff, schematic, steady};
use crate::{ChartError, ChartKind, DynStiffLayout, DynStiffScene, Layout, Scene};
use crate::{SchematicInfo, SchematicScene, Theme};
use plotters::coord::Shift;
use plotters::prelude::{DrawingArea, IntoDrawingArea, SVGBackend};

/// How a drawing looks, independent of what it shows: every scene type carries these
/// three fields and hands them over through [`Render::view`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct View {
    /// Dark theme.
    pub dark: bool,
    /// Backend pixels per CSS pixel (devicePixelRatio), in (0, 16].
    pub scale: f64,
    /// Draw the chart's title inside the drawing.
    pub title: bool,
}

impl Default for View {
    fn default() -> Self {
        View {
            dark: false,
            scale: 1.0,
            title: true,
        }
    }
}

impl View {
    /// The figure style of this view; `font_factor` corrects the backend's text size
    /// (1 on a canvas, [`SVG_FONT_FACTOR`] in SVG).
    pub fn style(self, font_factor: f64) -> Style {
        Style {
            scale: self.scale,
            theme: Theme::new(self.dark),
            font_factor,
        }
    }

    /// [`ChartError::BadScale`] unless the scale is a finite ratio in (0, 16].
    pub fn check_scale(self) -> Result<(), ChartError> {
        if self.scale.is_finite() && self.scale > 0.0 && self.scale <= 16.0 {
            Ok(())
        } else {
            Err(ChartError::BadScale(self.scale))
        }
    }
}

/// A scene that can be drawn: it knows its [`View`].
pub trait Render {
    /// Theme, scale and title of this scene.
    fn view(&self) -> View;
}

macro_rules! impl_render {
    ($($t:ty),*) => {$(
        impl Render for $t {
            fn view(&self) -> View {
                View { dark: self.dark, scale: self.scale, title: self.title }
            }
        }
    )*};
}
impl_render!(Scene, StepScene<'_>, DynStiffScene<'_>, SchematicScene);

/// plotters-svg writes `font-size = size / 1.24`; this undoes it so SVG text has the
/// size the canvas gets.
pub const SVG_FONT_FACTOR: f64 = 1.24;

/// Run `draw` on a fresh SVG drawing of `width` × `height` px; the document and what
/// `draw` returned.
fn svg_with<T>(
    width: u32,
    height: u32,
    draw: impl FnOnce(&DrawingArea<SVGBackend<'_>, Shift>) -> Result<T, ChartError>,
) -> Result<(String, T), ChartError> {
    let mut buf = String::new();
    let out = {
        let root = SVGBackend::with_string(&mut buf, (width, height)).into_drawing_area();
        draw(&root)?
    };
    Ok((buf, out))
}

/// Chart `kind` of `scene` as an SVG document of `width` × `height` px, with its layout.
pub fn render_svg_layout(
    kind: ChartKind,
    scene: &Scene,
    width: u32,
    height: u32,
) -> Result<(String, Layout), ChartError> {
    let fig = steady::figure(kind, scene)?;
    render_figure_svg(&fig, &scene.view().style(SVG_FONT_FACTOR), width, height)
}

/// Chart `kind` of `scene` as an SVG document of `width` × `height` px (the same
/// drawing as [`crate::draw`] on a canvas of that size).
pub fn render_svg(
    kind: ChartKind,
    scene: &Scene,
    width: u32,
    height: u32,
) -> Result<String, ChartError> {
    render_svg_layout(kind, scene, width, height).map(|(svg, _)| svg)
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
    svg_with(width, height, |root| draw_figure(root, fig, &style))
}

/// Step chart `kind` of `scene` as an SVG document, with its layout.
pub fn render_step_svg_layout(
    kind: StepKind,
    scene: &StepScene,
    width: u32,
    height: u32,
) -> Result<(String, Layout), ChartError> {
    let fig = step::figure(kind, scene)?;
    render_figure_svg(&fig, &scene.view().style(SVG_FONT_FACTOR), width, height)
}

/// Step chart `kind` of `scene` as an SVG document of `width` × `height` px.
pub fn render_step_svg(
    kind: StepKind,
    scene: &StepScene,
    width: u32,
    height: u32,
) -> Result<String, ChartError> {
    render_step_svg_layout(kind, scene, width, height).map(|(svg, _)| svg)
}

/// The dynamic stiffness chart as an SVG document, with its panel layouts.
pub fn render_dynamic_stiffness_svg_layout(
    scene: &DynStiffScene,
    width: u32,
    height: u32,
) -> Result<(String, DynStiffLayout), ChartError> {
    let style = scene.view().style(SVG_FONT_FACTOR);
    svg_with(width, height, |root| {
        dynstiff::draw_styled(root, scene, &style)
    })
}

/// The dynamic stiffness chart as an SVG document of `width` × `height` px.
pub fn render_dynamic_stiffness_svg(
    scene: &DynStiffScene,
    width: u32,
    height: u32,
) -> Result<String, ChartError> {
    render_dynamic_stiffness_svg_layout(scene, width, height).map(|(svg, _)| svg)
}

/// The schematic as an SVG document, with the scales it used.
pub fn render_schematic_svg_info(
    scene: &SchematicScene,
    width: u32,
    height: u32,
) -> Result<(String, SchematicInfo), ChartError> {
    svg_with(width, height, |root| {
        schematic::draw_with(root, scene, SVG_FONT_FACTOR)
    })
}

/// The schematic as an SVG document of `width` × `height` px.
pub fn render_schematic_svg(
    scene: &SchematicScene,
    width: u32,
    height: u32,
) -> Result<String, ChartError> {
    render_schematic_svg_info(scene, width, height).map(|(svg, _)| svg)
}
