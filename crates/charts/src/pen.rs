//! The one pen every drawing uses: plotters' basic elements (rectangles, polygons,
//! paths, circles, text) on one `DrawingArea`, in units of `unit` backend pixels (1
//! for the figures, which lay out in backend px; the scale for the schematic, which
//! lays out in CSS px), with one dash pattern splitter.

use crate::figure::{Dash, Shape, Style, Swatch, HALO_WIDTH};
use crate::theme::Theme;
use crate::ChartError;
use plotters::coord::Shift;
use plotters::drawing::DrawingArea;
use plotters::element::{Circle, PathElement, Polygon, Rectangle};
use plotters::prelude::DrawingBackend;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use plotters::style::{
    Color, FontDesc, FontFamily, FontStyle, FontTransform, RGBAColor, RGBColor, ShapeStyle,
    TextStyle,
};

/// Font stack used for all text (the canvas and SVG both accept a CSS family list).
pub(crate) const FONT: &str =
    "system-ui, -apple-system, Segoe UI, Roboto, Helvetica, Arial, sans-serif";

/// Width of a legend swatch \[CSS px\].
pub(crate) const SWATCH_W: f64 = 22.0;

/// Average advance of a character as a fraction of the font size: a slightly
/// generous estimate for sans-serif text (mixed text measures ≈ 0.5 em, digits 0.55).
pub(crate) const CHAR_EM: f64 = 0.55;

pub(crate) fn text_width(text: &str, font_px: f64) -> f64 {
    text.chars().count() as f64 * font_px * CHAR_EM
}

pub(crate) fn px_width(css: f64, s: f64) -> u32 {
    (css * s).round().max(1.0) as u32
}

pub(crate) type DrawResult<T> = Result<T, ChartError>;

/// A point (x, y) in a pen's units.
pub(crate) type Pt = (f64, f64);

pub(crate) fn backend_err<E: std::error::Error + Send + Sync>(
    e: plotters::drawing::DrawingAreaErrorKind<E>,
) -> ChartError {
    ChartError::Backend(e.to_string())
}

pub(crate) struct Pen<'a, DB: DrawingBackend> {
    /// The area drawn on.
    pub(crate) root: &'a DrawingArea<DB, Shift>,
    /// Scale (line widths), theme and font correction.
    pub(crate) style: &'a Style,
    /// Backend pixels per unit of the coordinates passed in (1: backend px).
    pub(crate) unit: f64,
}

impl<DB: DrawingBackend> Pen<'_, DB> {
    /// A figure pen: coordinates in backend px.
    pub(crate) fn new<'a>(root: &'a DrawingArea<DB, Shift>, style: &'a Style) -> Pen<'a, DB> {
        Pen {
            root,
            style,
            unit: 1.0,
        }
    }

    /// Backend pixel of point `p` (rounded).
    pub(crate) fn px(&self, p: Pt) -> (i32, i32) {
        (
            (p.0 * self.unit).round() as i32,
            (p.1 * self.unit).round() as i32,
        )
    }
    pub(crate) fn rect(&self, a: Pt, b: Pt, color: RGBAColor) -> DrawResult<()> {
        let st = ShapeStyle {
            color,
            filled: true,
            stroke_width: 0,
        };
        self.root
            .draw(&Rectangle::new([self.px(a), self.px(b)], st))
            .map_err(backend_err)
    }

    pub(crate) fn polygon(&self, pts: &[Pt], color: RGBAColor) -> DrawResult<()> {
        let pts: Vec<(i32, i32)> = pts.iter().copied().map(|q| self.px(q)).collect();
        self.root
            .draw(&Polygon::new(pts, color.filled()))
            .map_err(backend_err)
    }

    pub(crate) fn segment(&self, a: Pt, b: Pt, st: ShapeStyle) -> DrawResult<()> {
        self.root
            .draw(&PathElement::new(vec![self.px(a), self.px(b)], st))
            .map_err(backend_err)
    }

    /// A polyline in pixels, solid or split into dashes (the dash phase carries across
    /// vertices). Consecutive duplicate integer points are dropped.
    pub(crate) fn polyline(&self, pts: &[Pt], st: ShapeStyle, dash: Dash) -> DrawResult<()> {
        if pts.is_empty() {
            return Ok(());
        }
        let s = self.style.scale;
        let pattern = match dash {
            Dash::Solid => None,
            Dash::Dashed => Some((6.0 * s, 4.0 * s)),
            Dash::Dotted => Some((1.5 * s, 3.0 * s)),
        };
        match pattern {
            None => {
                let mut ip: Vec<(i32, i32)> = Vec::with_capacity(pts.len());
                for &p in pts {
                    let q = self.px(p);
                    if ip.last() != Some(&q) {
                        ip.push(q);
                    }
                }
                if ip.len() == 1 {
                    // A lone point: a dot of the line's width.
                    let r = (st.stroke_width / 2).max(1);
                    return self
                        .root
                        .draw(&Circle::new(ip[0], r, st.filled()))
                        .map_err(backend_err);
                }
                self.root
                    .draw(&PathElement::new(ip, st))
                    .map_err(backend_err)
            }
            Some((on, off)) => {
                for d in dashes(pts, on, off) {
                    self.root
                        .draw(&PathElement::new(
                            d.into_iter().map(|q| self.px(q)).collect::<Vec<_>>(),
                            st,
                        ))
                        .map_err(backend_err)?;
                }
                Ok(())
            }
        }
    }

    #[allow(clippy::too_many_arguments)]
    pub(crate) fn text(
        &self,
        text: &str,
        at: Pt,
        size: f64,
        weight: FontStyle,
        color: RGBAColor,
        pos: Pos,
        rotate: bool,
    ) -> DrawResult<()> {
        let mut font = FontDesc::new(
            FontFamily::Name(FONT),
            size * self.unit * self.style.font_factor,
            weight,
        );
        if rotate {
            font = font.transform(FontTransform::Rotate270);
        }
        let ts = TextStyle::from(font).color(&color).pos(pos);
        self.root
            .draw_text(text, &ts, self.px(at))
            .map_err(backend_err)
    }

    pub(crate) fn marker(
        &self,
        c: Pt,
        shape: Shape,
        r: f64,
        fill: Option<RGBColor>,
        stroke: Option<RGBColor>,
        halo: RGBColor,
    ) -> DrawResult<()> {
        let s = self.style.scale;
        let outline = stroke_style(stroke.unwrap_or(halo).to_rgba(), 1.5, s);
        let outline = stroke.map(|_| outline);
        match shape {
            Shape::Target => self.target_marker(c, r, stroke.or(fill), halo),
            Shape::Circle => self.circle_marker(c, r, fill, outline, halo),
            _ => self.polygon_marker(c, shape, r, fill, outline, halo),
        }
    }

    /// A ring with four ticks over a halo, and a dot in the middle.
    fn target_marker(
        &self,
        c: Pt,
        r: f64,
        color: Option<RGBColor>,
        halo: RGBColor,
    ) -> DrawResult<()> {
        let s = self.style.scale;
        let ic = self.px(c);
        let color = color.unwrap_or(self.style.theme.marker);
        let ring = r.round().max(2.0) as u32;
        let ticks = [
            ((r * 0.45, 0.0), (r * 1.65, 0.0)),
            ((-r * 0.45, 0.0), (-r * 1.65, 0.0)),
            ((0.0, r * 0.45), (0.0, r * 1.65)),
            ((0.0, -r * 0.45), (0.0, -r * 1.65)),
        ];
        // A halo of the background colour under ring and ticks, then the symbol.
        for (col, width) in [(halo, 4.5), (color, 2.0)] {
            let st = stroke_style(col.to_rgba(), width, s);
            self.root
                .draw(&Circle::new(ic, ring, st))
                .map_err(backend_err)?;
            for (a, b) in ticks {
                self.segment((c.0 + a.0, c.1 + a.1), (c.0 + b.0, c.1 + b.1), st)?;
            }
        }
        self.root
            .draw(&Circle::new(ic, px_width(1.6, s), color.filled()))
            .map_err(backend_err)
    }

    /// A disc over a ring of the background colour, which keeps it readable on lines.
    fn circle_marker(
        &self,
        c: Pt,
        r: f64,
        fill: Option<RGBColor>,
        outline: Option<ShapeStyle>,
        halo: RGBColor,
    ) -> DrawResult<()> {
        let ic = self.px(c);
        let ring = (r + 1.5 * self.style.scale).round() as u32;
        self.root
            .draw(&Circle::new(ic, ring, halo.filled()))
            .map_err(backend_err)?;
        let inner = r.round().max(1.0) as u32;
        if let Some(f) = fill {
            self.root
                .draw(&Circle::new(ic, inner, f.filled()))
                .map_err(backend_err)?;
        }
        if let Some(st) = outline {
            self.root
                .draw(&Circle::new(ic, inner, st))
                .map_err(backend_err)?;
        }
        Ok(())
    }

    /// A diamond, square or triangle over a halo of the background colour.
    fn polygon_marker(
        &self,
        c: Pt,
        shape: Shape,
        r: f64,
        fill: Option<RGBColor>,
        outline: Option<ShapeStyle>,
        halo: RGBColor,
    ) -> DrawResult<()> {
        let poly = |r: f64| -> Vec<(i32, i32)> {
            polygon_corners(shape, r)
                .into_iter()
                .map(|(dx, dy)| self.px((c.0 + dx, c.1 + dy)))
                .collect()
        };
        self.root
            .draw(&Polygon::new(
                poly(r + 1.5 * self.style.scale),
                halo.filled(),
            ))
            .map_err(backend_err)?;
        if let Some(f) = fill {
            self.root
                .draw(&Polygon::new(poly(r), f.filled()))
                .map_err(backend_err)?;
        }
        if let Some(st) = outline {
            let mut p = poly(r);
            if let Some(&first) = p.first() {
                p.push(first);
            }
            self.root
                .draw(&PathElement::new(p, st))
                .map_err(backend_err)?;
        }
        Ok(())
    }

    pub(crate) fn swatch(
        &self,
        sw: &Swatch,
        (x, y): Pt,
        s: f64,
        dimmed: bool,
        theme: &Theme,
    ) -> DrawResult<()> {
        let a = if dimmed { 0.35 } else { 1.0 };
        let (x0, x1) = (x, x + SWATCH_W * s);
        match *sw {
            Swatch::Line { color, width, dash } => {
                let st = stroke_style(color.mix(a), width, s);
                self.polyline(&[(x0, y), (x1, y)], st, dash)
            }
            Swatch::Halo { color, core } => {
                let wide = stroke_style(color.mix(theme.negative_alpha * a), HALO_WIDTH, s);
                self.polyline(&[(x0, y), (x1, y)], wide, Dash::Solid)?;
                let thin = stroke_style(core.mix(a), 1.6, s);
                self.polyline(&[(x0, y), (x1, y)], thin, Dash::Solid)
            }
            Swatch::Marker {
                shape,
                fill,
                stroke,
            } => {
                let fade = |c: Option<RGBColor>| {
                    c.map(|c| {
                        if dimmed {
                            mix(c, theme.background, 0.6)
                        } else {
                            c
                        }
                    })
                };
                let size = if shape == Shape::Target { 5.0 } else { 4.0 };
                self.marker(
                    ((x0 + x1) / 2.0, y),
                    shape,
                    size * s,
                    fade(fill),
                    fade(stroke),
                    theme.background,
                )
            }
        }
    }
}

/// Drawing in layout units (the schematic's CSS px): filled boxes and polygons,
/// strokes, arrows, labels.
impl<DB: DrawingBackend> Pen<'_, DB> {
    pub(crate) fn block(&self, x0: f64, y0: f64, x1: f64, y1: f64, c: RGBColor) -> DrawResult<()> {
        let st = ShapeStyle {
            color: c.to_rgba(),
            filled: true,
            stroke_width: 0,
        };
        self.root
            .draw(&Rectangle::new([self.px((x0, y0)), self.px((x1, y1))], st))
            .map_err(backend_err)
    }

    pub(crate) fn fill(&self, pts: &[Pt], c: RGBColor) -> DrawResult<()> {
        let v: Vec<(i32, i32)> = pts.iter().map(|&q| self.px(q)).collect();
        self.root
            .draw(&Polygon::new(v, c.filled()))
            .map_err(backend_err)
    }

    pub(crate) fn stroke(&self, pts: &[Pt], c: RGBColor, width: f64) -> DrawResult<()> {
        let st = stroke_style(c.to_rgba(), width, self.style.scale);
        let v: Vec<(i32, i32)> = pts.iter().map(|&q| self.px(q)).collect();
        self.root
            .draw(&PathElement::new(v, st))
            .map_err(backend_err)
    }

    /// A dashed segment (4 on, 3 off, in this pen's units).
    pub(crate) fn dashed(&self, a: Pt, b: Pt, c: RGBColor, width: f64) -> DrawResult<()> {
        for d in dashes(&[a, b], 4.0, 3.0) {
            self.stroke(&d, c, width)?;
        }
        Ok(())
    }

    /// Draws `text` at `at` (CSS px) as `look` says.
    pub(crate) fn label(&self, text: &str, at: Pt, look: Look) -> DrawResult<()> {
        let weight = if look.bold {
            FontStyle::Bold
        } else {
            FontStyle::Normal
        };
        let (h, v) = look.anchor;
        let color = look.color.to_rgba();
        self.text(text, at, look.size, weight, color, Pos::new(h, v), false)
    }

    /// A filled arrow from `a` to `b` with shaft thickness `t` (CSS px).
    pub(crate) fn arrow(&self, a: Pt, b: Pt, t: f64, c: RGBColor) -> DrawResult<()> {
        let (dx, dy) = (b.0 - a.0, b.1 - a.1);
        let len = (dx * dx + dy * dy).sqrt();
        if !(len > 1.0) {
            return Ok(());
        }
        let (ux, uy) = (dx / len, dy / len);
        let (nx, ny) = (-uy, ux);
        let head_l = (t * 1.6 + 5.0).min(len * 0.7);
        let head_w = t + 7.0;
        let base = (b.0 - ux * head_l, b.1 - uy * head_l);
        let ht = t / 2.0;
        let pts = [
            (a.0 + nx * ht, a.1 + ny * ht),
            (base.0 + nx * ht, base.1 + ny * ht),
            (base.0 + nx * head_w / 2.0, base.1 + ny * head_w / 2.0),
            b,
            (base.0 - nx * head_w / 2.0, base.1 - ny * head_w / 2.0),
            (base.0 - nx * ht, base.1 - ny * ht),
            (a.0 - nx * ht, a.1 - ny * ht),
        ];
        self.fill(&pts, c)
    }

    /// A rectangle outline.
    pub(crate) fn frame(
        &self,
        x0: f64,
        y0: f64,
        x1: f64,
        y1: f64,
        c: RGBColor,
        w: f64,
    ) -> DrawResult<()> {
        self.stroke(&[(x0, y0), (x1, y0), (x1, y1), (x0, y1), (x0, y0)], c, w)
    }
}

/// `a` blended towards `b` by `t` (0 = a, 1 = b).
pub fn mix(a: RGBColor, b: RGBColor, t: f64) -> RGBColor {
    let f = |x: u8, y: u8| {
        (x as f64 + (y as f64 - x as f64) * t)
            .round()
            .clamp(0.0, 255.0) as u8
    };
    RGBColor(f(a.0, b.0), f(a.1, b.1), f(a.2, b.2))
}

/// Split a pixel polyline into dashes of length `on` separated by gaps `off`.
pub(crate) fn dashes(pts: &[Pt], on: f64, off: f64) -> Vec<Vec<Pt>> {
    let mut out: Vec<Vec<Pt>> = Vec::new();
    let mut cur: Vec<Pt> = Vec::new();
    let mut drawing = true;
    let mut left = on;
    if let Some(&p) = pts.first() {
        cur.push(p);
    }
    for w in pts.windows(2) {
        let (a, b) = (w[0], w[1]);
        let len = ((b.0 - a.0).powi(2) + (b.1 - a.1).powi(2)).sqrt();
        if !(len > 0.0) {
            continue;
        }
        let mut t = 0.0;
        while len - t > left {
            t += left;
            let p = (a.0 + (b.0 - a.0) * t / len, a.1 + (b.1 - a.1) * t / len);
            if drawing {
                cur.push(p);
                out.push(std::mem::take(&mut cur));
            } else {
                cur.push(p);
            }
            drawing = !drawing;
            left = if drawing { on } else { off };
            if out.len() > 100_000 {
                return out;
            }
        }
        left -= len - t;
        if drawing {
            cur.push(b);
        } else {
            cur.clear();
        }
    }
    if drawing && cur.len() >= 2 {
        out.push(cur);
    }
    // Gap-phase points are only anchors for the next dash: keep dashes only.
    out.retain(|d| d.len() >= 2);
    out
}

/// The corners of a polygon marker of size `r` around the origin (none for round ones).
fn polygon_corners(shape: Shape, r: f64) -> Vec<Pt> {
    match shape {
        Shape::Diamond => vec![
            (0.0, -r * 1.25),
            (r * 1.25, 0.0),
            (0.0, r * 1.25),
            (-r * 1.25, 0.0),
        ],
        Shape::Square => vec![(-r, -r), (r, -r), (r, r), (-r, r)],
        Shape::TriangleUp => vec![(0.0, -r * 1.2), (r * 1.1, r * 0.8), (-r * 1.1, r * 0.8)],
        Shape::TriangleDown => vec![(0.0, r * 1.2), (r * 1.1, -r * 0.8), (-r * 1.1, -r * 0.8)],
        Shape::Circle | Shape::Target => Vec::new(),
    }
}

/// An outline (not filled) in `color`, `width` CSS px wide at `scale`.
pub(crate) fn stroke_style(color: RGBAColor, width: f64, scale: f64) -> ShapeStyle {
    ShapeStyle {
        color,
        filled: false,
        stroke_width: px_width(width, scale),
    }
}

/// Which point of a label sits at its position: horizontal, vertical.
pub(crate) type Anchor = (HPos, VPos);
/// Anchor: center, top.
pub(crate) const CENTER_TOP: Anchor = (HPos::Center, VPos::Top);
/// Anchor: left, bottom.
pub(crate) const LEFT_BOTTOM: Anchor = (HPos::Left, VPos::Bottom);
/// Anchor: left, center.
pub(crate) const LEFT_CENTER: Anchor = (HPos::Left, VPos::Center);
/// Anchor: left, top.
pub(crate) const LEFT_TOP: Anchor = (HPos::Left, VPos::Top);
/// Anchor: right, bottom.
pub(crate) const RIGHT_BOTTOM: Anchor = (HPos::Right, VPos::Bottom);
/// Anchor: right, top.
pub(crate) const RIGHT_TOP: Anchor = (HPos::Right, VPos::Top);

/// How a schematic label looks: size (CSS px), weight and colour, and which of its
/// points sits at the position it is drawn at.
#[derive(Clone, Copy)]
pub(crate) struct Look {
    pub(crate) size: f64,
    pub(crate) bold: bool,
    pub(crate) color: RGBColor,
    pub(crate) anchor: Anchor,
}

impl Look {
    /// A look of `size` CSS px, bold or not, in `color`, anchored at `anchor`.
    pub(crate) const fn new(size: f64, bold: bool, color: RGBColor, anchor: Anchor) -> Look {
        Look {
            size,
            bold,
            color,
            anchor,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    pub(crate) fn dashes_alternate_and_cover_the_length() {
        let d = dashes(&[(0.0, 0.0), (25.0, 0.0)], 6.0, 4.0);
        // 0–6, 10–16, 20–25.
        assert_eq!(d.len(), 3, "{d:?}");
        assert_eq!(d[0], vec![(0.0, 0.0), (6.0, 0.0)]);
        assert_eq!(d[2].last(), Some(&(25.0, 0.0)));
    }
}
