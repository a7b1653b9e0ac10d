//! What every painting step of a figure shares ([`Canvas`]): kept apart from the paint
//! order so that the marks and notes files paint on it without depending on the file
//! that calls them.

use super::layout::Plan;
use super::{Figure, Style};
use crate::pen::Pen;
use crate::theme::Theme;
use plotters::coord::Shift;
use plotters::drawing::DrawingArea;
use plotters::prelude::DrawingBackend;
use plotters::style::{Color, RGBAColor};

/// What every painting step shares: the pen, the figure, its plan, the plot's `edges`
/// (l, t, r, b) in backend px.
pub(crate) struct Canvas<'a, DB: DrawingBackend> {
    pub(crate) pen: Pen<'a, DB>,
    pub(crate) fig: &'a Figure,
    pub(crate) plan: Plan,
    pub(crate) theme: &'a Theme,
    pub(crate) text_c: RGBAColor,
    pub(crate) s: f64,
    pub(crate) wf: f64,
    pub(crate) edges: (f64, f64, f64, f64),
}

impl<'a, DB: DrawingBackend> Canvas<'a, DB> {
    pub(super) fn new(
        root: &'a DrawingArea<DB, Shift>,
        fig: &'a Figure,
        style: &'a Style,
        plan: Plan,
    ) -> Self {
        let plot = plan.layout.plot;
        Canvas {
            pen: Pen::new(root, style),
            fig,
            theme: &style.theme,
            text_c: style.theme.text.to_rgba(),
            s: style.scale,
            wf: root.dim_in_pixel().0 as f64,
            edges: (
                plot.left as f64,
                plot.top as f64,
                plot.right as f64,
                plot.bottom as f64,
            ),
            plan,
        }
    }
}
