//! A fresh SVG drawing for any chart ([`svg_with`]): plotters' `SVGBackend::with_string`,
//! pure Rust, so it runs in the page too and the SVG download is drawn by the same code
//! as the canvas. Every chart's SVG output goes through here.

use crate::either::EitherBackend;
use plotters::coord::Shift;
use plotters::prelude::{DrawingArea, DrawingBackend, IntoDrawingArea, SVGBackend};

/// plotters-svg writes `font-size = size / 1.24`; this undoes it so SVG text has the
/// size the canvas gets.
pub const SVG_FONT_FACTOR: f64 = 1.24;

/// The SVG backend paired with a program's other backend `L` ([`EitherBackend`]): a
/// program that draws on an `L` too (the page: [`EitherBackend::Left`] of its canvas)
/// asks for its SVG documents on this type through the `_beside` functions, and gets
/// one copy of every chart instead of one per backend.
pub type SvgBeside<'a, L> = EitherBackend<L, SVGBackend<'a>>;

/// The `L` of the SVG-only functions ([`crate::render_svg`] and friends): SVG is both sides.
pub(crate) type SvgAlone = SVGBackend<'static>;

/// Run `draw` on a fresh SVG drawing of `width` × `height` px; the document and what
/// `draw` returned.
pub(crate) fn svg_with<L: DrawingBackend, T, E>(
    width: u32,
    height: u32,
    draw: impl FnOnce(&DrawingArea<SvgBeside<'_, L>, Shift>) -> Result<T, E>,
) -> Result<(String, T), E> {
    let mut buf = String::new();
    let out = {
        let svg = SVGBackend::with_string(&mut buf, (width, height));
        let root = EitherBackend::Right(svg).into_drawing_area();
        draw(&root)?
    };
    Ok((buf, out))
}
