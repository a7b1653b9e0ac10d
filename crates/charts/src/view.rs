//! The one render style every scene shares ([`View`]: dark, scale, title) and the trait
//! that hands it over ([`Render`]). Every chart module reads it; it reads none of them.

use crate::figure::Style;
use crate::{ChartError, Theme};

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
    /// (1 on a canvas, [`SVG_FONT_FACTOR`](crate::render::SVG_FONT_FACTOR) in SVG).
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

/// Draw a small untitled chart's `figure` (the fit's residuals, the tolerance
/// histogram and bars) on `root` in the `dark` or light theme at `scale`; the whole
/// area is used and cleared.
pub(crate) fn draw_small<DB: plotters::prelude::DrawingBackend>(
    root: &plotters::drawing::DrawingArea<DB, plotters::coord::Shift>,
    dark: bool,
    scale: f64,
    figure: impl FnOnce() -> Result<crate::figure::Figure, ChartError>,
) -> Result<crate::axis::Layout, ChartError> {
    let view = View {
        dark,
        scale,
        title: false,
    };
    view.check_scale()?;
    crate::figure::draw_figure(root, &figure()?, &view.style(1.0))
}
