//! Markers: symbols, guides and labels; a marker beyond the axes is drawn at the
//! edge with an arrow pointing out and its true value.

use super::canvas::Canvas;
use super::layout::*;
use super::occupancy::{label_at_best, Occupancy};
use super::{Dash, Marker};
use crate::pen::{stroke_style, text_width, DrawResult, Pen};
use plotters::prelude::DrawingBackend;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use plotters::style::{Color, FontStyle, RGBAColor};

/// Markers (with their labels and, beyond the axes, the edge arrow).
pub(crate) fn paint_markers<DB: DrawingBackend>(
    c: &Canvas<'_, DB>,
    occupied: &Occupancy,
) -> DrawResult<()> {
    let pen = &c.pen;
    let (s, (l, t, r, b), text_c) = (c.s, c.edges, c.text_c);
    // --- Markers.
    for m in &c.fig.markers {
        let (mut px, mut py) = c.plan.layout.to_px_f(m.at.0, m.at.1);
        if px.is_nan() || py.is_nan() {
            continue;
        }
        let inside = px >= l - 0.5 && px <= r + 0.5 && py >= t - 0.5 && py <= b + 0.5;
        if !inside {
            if !m.clamp {
                continue;
            }
            // Fully inside the frame, so the symbol is not cut by the title or axes.
            let inset = (m.size + 1.5) * s;
            let out = (px, py);
            px = px.clamp(l + inset, r - inset);
            py = py.clamp(t + inset, b - inset);
            if m.edge_label {
                let color = m.stroke.or(m.fill).unwrap_or(c.theme.marker).to_rgba();
                edge_arrow(pen, m, out, (px, py), (l, t, r, b), color)?;
            }
        }
        if m.guides {
            let gst = stroke_style(
                m.fill.or(m.stroke).unwrap_or(c.theme.marker).mix(0.55),
                1.0,
                s,
            );
            pen.polyline(&[(l, py), (px, py)], gst, Dash::Dashed)?;
            pen.polyline(&[(px, py), (px, b)], gst, Dash::Dashed)?;
        }
        pen.marker(
            (px, py),
            m.shape,
            m.size * s,
            m.fill,
            m.stroke,
            c.theme.background,
        )?;
        if let Some(label) = &m.label {
            let off = m.size * s + 2.0 * s;
            let font = FONT_TICK * s;
            let (tw, th) = (text_width(label, font), font * 1.1);
            // Beside the marker, on the side with the least data under the text.
            let candidates = [
                (px + off, py - off - th),
                (px - off - tw, py - off - th),
                (px + off, py + off),
                (px - off - tw, py + off),
                (px + off + 1.0 * s, py - th / 2.0),
                (px - off - tw - 1.0 * s, py - th / 2.0),
                (px - tw / 2.0, py - off - th - 1.0 * s),
                (px - tw / 2.0, py + off + 1.0 * s),
            ];
            let look = (font, FontStyle::Bold, text_c);
            label_at_best(pen, occupied, &candidates, label, (tw, th), look)?;
        }
    }

    Ok(())
}

/// The edge arrow and true value of marker `m`, whose position `out` (px) lies outside
/// the plot `(l, t, r, b)` and which is drawn clamped at `at`: for a value beyond the
/// bottom or top, a triangle on that edge beside the marker pointing out of the plot
/// and the y value; beyond the left or right edge, likewise with the x value.
fn edge_arrow<DB: DrawingBackend>(
    pen: &Pen<'_, DB>,
    m: &Marker,
    out: (f64, f64),
    at: (f64, f64),
    (l, t, r, b): (f64, f64, f64, f64),
    color: RGBAColor,
) -> DrawResult<()> {
    let s = pen.style.scale;
    let font = FONT_TICK * s;
    let (len, half) = (8.0 * s, 4.5 * s);
    // Beside the symbol (the target's crosshair reaches 1.65 × its radius).
    let side = (m.size * 1.7 + 4.0) * s;
    let vertical = out.1 > b + 0.5 || out.1 < t - 0.5;
    let (value, arrow) = if vertical {
        let down = out.1 > b;
        let tip_y = if down { b - 1.0 * s } else { t + 1.0 * s };
        let base_y = if down { tip_y - len } else { tip_y + len };
        let label = edge_value(m.at.1);
        let room = text_width(&label, font) + half + side + 4.0 * s;
        let x = if at.0 + room <= r {
            at.0 + side
        } else {
            at.0 - side
        };
        let tri = [(x, tip_y), (x - half, base_y), (x + half, base_y)];
        let dir = if at.0 + room <= r { 1.0 } else { -1.0 };
        (
            label,
            (
                tri,
                (x + dir * (half + 2.0 * s), (tip_y + base_y) / 2.0),
                dir,
            ),
        )
    } else {
        let right = out.0 > r;
        let tip_x = if right { r - 1.0 * s } else { l + 1.0 * s };
        let base_x = if right { tip_x - len } else { tip_x + len };
        let y = if at.1 - side - half >= t {
            at.1 - side
        } else {
            at.1 + side
        };
        let tri = [(tip_x, y), (base_x, y - half), (base_x, y + half)];
        let dir = if right { -1.0 } else { 1.0 };
        let label_x = if right {
            base_x - 2.0 * s
        } else {
            base_x + 2.0 * s
        };
        (edge_value(m.at.0), (tri, (label_x, y), dir))
    };
    let (tri, label_at, dir) = arrow;
    pen.polygon(&tri, color)?;
    let h = if dir > 0.0 { HPos::Left } else { HPos::Right };
    pen.text(
        &value,
        label_at,
        font,
        FontStyle::Bold,
        color,
        Pos::new(h, VPos::Center),
        false,
    )
}

/// The true value of an out-of-range marker coordinate: two significant digits, at
/// least the units digit ("−97", "3.4", "0.52"), "∞" for an infinite one.
pub(crate) fn edge_value(v: f64) -> String {
    if !v.is_finite() || v == 0.0 {
        return crate::axis::num(v, 0);
    }
    let d = (1.0 - v.abs().log10().floor()).clamp(0.0, 3.0) as usize;
    crate::axis::num(v, d)
}

#[cfg(test)]
mod tests {
    use super::edge_value;

    #[test]
    fn edge_values_keep_two_significant_digits_and_a_true_minus() {
        assert_eq!(edge_value(-97.3), "\u{2212}97");
        assert_eq!(edge_value(52.4), "52");
        assert_eq!(edge_value(3.44), "3.4");
        assert_eq!(edge_value(0.523), "0.52");
        assert_eq!(edge_value(1234.0), "1234");
        assert_eq!(edge_value(f64::NEG_INFINITY), "\u{2212}∞");
    }
}
