//! Painting a planned [`Figure`]: bands, grid, axes, lines, markers (with the edge
//! arrow of an out-of-range value), notes, title and legend.

use super::layout::*;
use super::occupancy::{Occupancy, OUT_OF_AREA};
use super::{clip_polyline, BandAxis, Dash, Figure, Marker, Style};
use crate::axis::Layout;
use crate::pen::{backend_err, px_width, text_width, DrawResult, Pen, CHAR_EM};
use plotters::coord::Shift;
use plotters::drawing::DrawingArea;
use plotters::prelude::DrawingBackend;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use plotters::style::{Color, FontStyle, RGBAColor, ShapeStyle};

/// Draw `fig` on `root` and return where the plot area ended up.
///
/// Fails with [`ChartError::AreaTooSmall`] if the area cannot hold a plot at this
/// scale, or [`ChartError::Backend`] if the backend fails; nothing panics on odd data
/// (non-finite points break lines, out-of-range ones are clipped).
pub fn draw_figure<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    fig: &Figure,
    style: &Style,
) -> DrawResult<Layout> {
    let layout = paint_figure(root, fig, style)?;
    root.present().map_err(backend_err)?;
    Ok(layout)
}

/// [`draw_figure`] without presenting the result: for one of several panels drawn on
/// parts of one area (the caller presents the whole area once at the end).
pub fn paint_figure<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    fig: &Figure,
    style: &Style,
) -> DrawResult<Layout> {
    let (w, h) = root.dim_in_pixel();
    let Plan {
        pad,
        narrow,
        legend_rows,
        x_axis_h,
        plot_w,
        plot_h,
        y_ticks,
        x_ticks,
        layout,
    } = plan(fig, style, w, h)?;
    let s = style.scale;
    let wf = w as f64;
    let pen = Pen::new(root, style);
    let plot = layout.plot;
    let theme = &style.theme;
    let (l, t, r, b) = (
        plot.left as f64,
        plot.top as f64,
        plot.right as f64,
        plot.bottom as f64,
    );

    // Clip all data lines first: the runs are drawn below, and they tell the label
    // placement where the data are.
    let runs: Vec<Vec<Vec<(f64, f64)>>> = fig
        .lines
        .iter()
        .map(|line| clip_polyline(&layout, &line.points))
        .collect();
    let mut occupied = Occupancy::new(w, h, 3.0 * s, (l, t, r, b));
    for (line, line_runs) in fig.lines.iter().zip(&runs) {
        for run in line_runs {
            occupied.mark_polyline(run, line.width * s * 0.5);
        }
    }
    for m in &fig.markers {
        let (px, py) = layout.to_px_f(m.at.0, m.at.1);
        if px.is_finite() && py.is_finite() {
            let (px, py) = (px.clamp(l, r), py.clamp(t, b));
            let rad = (m.size + 2.0) * s;
            occupied.mark_box((px - rad, py - rad, px + rad, py + rad));
            if m.guides {
                occupied.mark_polyline(&[(l, py), (px, py), (px, b)], 0.0);
            }
        }
    }

    root.fill(&theme.background).map_err(backend_err)?;

    // --- Bands: their pixel extent, clipped to the plot.
    let band_px: Vec<Option<(f64, f64, f64, f64)>> = fig
        .bands
        .iter()
        .map(|band| {
            let range = match band.axis {
                BandAxis::X => &layout.x,
                BandAxis::Y => &layout.y,
            };
            let (fa, fb) = (range.fraction(band.from), range.fraction(band.to));
            if !(fa.is_finite() && fb.is_finite()) {
                return None;
            }
            let (fa, fb) = (fa.min(fb).clamp(0.0, 1.0), fa.max(fb).clamp(0.0, 1.0));
            let rect = match band.axis {
                BandAxis::X => (l + fa * (r - l), t, l + fb * (r - l), b),
                BandAxis::Y => (l, b - fb * (b - t), r, b - fa * (b - t)),
            };
            (rect.2 - rect.0 >= 0.5 && rect.3 - rect.1 >= 0.5).then_some(rect)
        })
        .collect();
    for (band, rect) in fig.bands.iter().zip(&band_px) {
        if let Some((x0, y0, x1, y1)) = *rect {
            pen.rect((x0, y0), (x1, y1), band.color.mix(band.alpha))?;
        }
    }

    // --- Grid.
    let grid = ShapeStyle {
        color: theme.grid.to_rgba(),
        filled: false,
        stroke_width: px_width(1.0, s),
    };
    for (v, _) in &y_ticks {
        let (_, py) = layout.to_px_f(fig.x.range.min, *v);
        pen.segment((l, py), (r, py), grid)?;
    }
    for (v, _) in &x_ticks {
        let (px, _) = layout.to_px_f(*v, fig.y.range.min);
        pen.segment((px, t), (px, b), grid)?;
    }

    // --- Band labels (over the grid, under the data), where they cover the least data.
    let note = FONT_NOTE * s;
    for (band, rect) in fig.bands.iter().zip(&band_px) {
        let Some((x0, y0, x1, y1)) = *rect else {
            continue;
        };
        let inset = 3.0 * s;
        let Some(label) = band
            .labels
            .iter()
            .find(|lb| text_width(lb, note) <= x1 - x0 - 2.0 * inset)
        else {
            continue;
        };
        if y1 - y0 < note * 1.3 {
            continue;
        }
        let tw = text_width(label, note);
        let th = note * 1.1;
        let (cx, cy) = ((x0 + x1) / 2.0, (y0 + y1) / 2.0);
        // Candidate top-left corners of the label box.
        let candidates: Vec<(f64, f64)> = match band.axis {
            BandAxis::X => vec![
                (cx - tw / 2.0, y0 + inset),
                (cx - tw / 2.0, y1 - inset - th),
                (cx - tw / 2.0, cy - th / 2.0),
            ],
            BandAxis::Y => vec![
                (x0 + inset + 2.0 * s, cy - th / 2.0),
                (x1 - inset - 2.0 * s - tw, cy - th / 2.0),
                (cx - tw / 2.0, cy - th / 2.0),
            ],
        };
        let (bx, by) = occupied.best(&candidates, tw, th);
        pen.text(
            label,
            (bx, by + th / 2.0),
            note,
            FontStyle::Normal,
            theme.muted.to_rgba(),
            Pos::new(HPos::Left, VPos::Center),
            false,
        )?;
    }

    // --- Reference lines.
    for rl in &fig.ref_lines {
        let st = ShapeStyle {
            color: rl.color.mix(rl.alpha),
            filled: false,
            stroke_width: px_width(rl.width, s),
        };
        let pts = if rl.vertical {
            if !fig.x.range.contains(rl.at) {
                continue;
            }
            let (px, _) = layout.to_px_f(rl.at, fig.y.range.min);
            vec![(px, t), (px, b)]
        } else {
            if !fig.y.range.contains(rl.at) {
                continue;
            }
            let (_, py) = layout.to_px_f(fig.x.range.min, rl.at);
            vec![(l, py), (r, py)]
        };
        pen.polyline(&pts, st, rl.dash)?;
    }

    // --- Data lines, clipped to the plot area.
    for (line, line_runs) in fig.lines.iter().zip(&runs) {
        let st = ShapeStyle {
            color: line.color.mix(line.alpha),
            filled: false,
            stroke_width: px_width(line.width, s),
        };
        for run in line_runs {
            pen.polyline(run, st, line.dash)?;
        }
    }

    // --- Axis frame, ticks and tick labels.
    let axis_st = ShapeStyle {
        color: theme.axis.to_rgba(),
        filled: false,
        stroke_width: px_width(1.0, s),
    };
    pen.segment((l, b), (r, b), axis_st)?;
    pen.segment((l, t), (l, b), axis_st)?;
    let frame = ShapeStyle {
        color: theme.grid.to_rgba(),
        filled: false,
        stroke_width: px_width(1.0, s),
    };
    pen.segment((l, t), (r, t), frame)?;
    pen.segment((r, t), (r, b), frame)?;
    let text_c = theme.text.to_rgba();
    for (v, label) in &y_ticks {
        let (_, py) = layout.to_px_f(fig.x.range.min, *v);
        pen.segment((l - TICK_LEN * s, py), (l, py), axis_st)?;
        pen.text(
            label,
            (l - TICK_LEN * s - 3.0 * s, py),
            FONT_TICK * s,
            FontStyle::Normal,
            text_c,
            Pos::new(HPos::Right, VPos::Center),
            false,
        )?;
    }
    for (v, label) in &x_ticks {
        let (px, _) = layout.to_px_f(*v, fig.y.range.min);
        pen.segment((px, b), (px, b + TICK_LEN * s), axis_st)?;
        pen.text(
            label,
            (px, b + TICK_LEN * s + 2.0 * s),
            FONT_TICK * s,
            FontStyle::Normal,
            text_c,
            Pos::new(HPos::Center, VPos::Top),
            false,
        )?;
    }

    // --- Axis labels.
    if !fig.x.label.is_empty() {
        let x_label = fit_label(&fig.x, plot_w, FONT_AXIS * s);
        pen.text(
            x_label,
            (
                (l + r) / 2.0,
                b + TICK_LEN * s + 2.0 * s + FONT_TICK * s * 1.25 + 2.0 * s,
            ),
            FONT_AXIS * s,
            FontStyle::Normal,
            text_c,
            Pos::new(HPos::Center, VPos::Top),
            false,
        )?;
    }
    let y_label = fit_label(&fig.y, plot_h, FONT_AXIS * s);
    pen.text(
        y_label,
        (pad, (t + b) / 2.0),
        FONT_AXIS * s,
        FontStyle::Normal,
        text_c,
        Pos::new(HPos::Center, VPos::Top),
        true,
    )?;

    // --- Markers.
    for m in &fig.markers {
        let (mut px, mut py) = layout.to_px_f(m.at.0, m.at.1);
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
                let color = m.stroke.or(m.fill).unwrap_or(theme.marker).to_rgba();
                edge_arrow(&pen, m, out, (px, py), (l, t, r, b), color)?;
            }
        }
        if m.guides {
            let gst = ShapeStyle {
                color: m.fill.or(m.stroke).unwrap_or(theme.marker).mix(0.55),
                filled: false,
                stroke_width: px_width(1.0, s),
            };
            pen.polyline(&[(l, py), (px, py)], gst, Dash::Dashed)?;
            pen.polyline(&[(px, py), (px, b)], gst, Dash::Dashed)?;
        }
        pen.marker(
            (px, py),
            m.shape,
            m.size * s,
            m.fill,
            m.stroke,
            theme.background,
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
            let (bx, by) = occupied.best(&candidates, tw, th);
            pen.text(
                label,
                (bx, by + th / 2.0),
                font,
                FontStyle::Bold,
                text_c,
                Pos::new(HPos::Left, VPos::Center),
                false,
            )?;
        }
    }

    // --- Notes: boxed, where they hide the least data and reference lines, not over
    // each other.
    if !fig.notes.is_empty() {
        let mut taken = occupied.clone();
        for rl in &fig.ref_lines {
            if rl.vertical && fig.x.range.contains(rl.at) {
                let (px, _) = layout.to_px_f(rl.at, fig.y.range.min);
                taken.mark_polyline(&[(px, t), (px, b)], 0.0);
            } else if !rl.vertical && fig.y.range.contains(rl.at) {
                let (_, py) = layout.to_px_f(fig.x.range.min, rl.at);
                taken.mark_polyline(&[(l, py), (r, py)], 0.0);
            }
        }
        let font = FONT_NOTE * s * 1.1;
        let (inset, pad_x) = (4.0 * s, 4.0 * s);
        for note in &fig.notes {
            let room = r - l - 2.0 * inset;
            let text = match &note.short_text {
                Some(short) if text_width(&note.text, font) + 2.0 * pad_x > room => short,
                _ => &note.text,
            };
            let (bw, bh) = (text_width(text, font) + 2.0 * pad_x, font * 1.6);
            // Beside its data point when it has one (even over some data: a value far
            // from its dot is worse), else in the freest corner.
            let mut near: Vec<(f64, f64)> = Vec::new();
            if let Some((nx, ny)) = note.near {
                let (px, py) = layout.to_px_f(nx, ny);
                if px.is_finite() && py.is_finite() {
                    let (px, py) = (px.clamp(l, r), py.clamp(t, b));
                    let off = 6.0 * s;
                    near.extend([
                        (px + off, py - bh - off),
                        (px + off, py + off),
                        (px - bw - off, py - bh - off),
                        (px - bw - off, py + off),
                        (px + off + 2.0 * s, py - bh / 2.0),
                        (px - bw - off - 2.0 * s, py - bh / 2.0),
                        (px - bw / 2.0, py - bh - off),
                        (px - bw / 2.0, py + off),
                    ]);
                }
            }
            let corners = [
                (r - inset - bw, t + inset),
                (l + inset, t + inset),
                ((l + r - bw) / 2.0, t + inset),
                (r - inset - bw, b - inset - bh),
                (l + inset, b - inset - bh),
                ((l + r - bw) / 2.0, b - inset - bh),
            ];
            let beside = (!near.is_empty())
                .then(|| taken.best(&near, bw, bh))
                .filter(|&(x, y)| taken.cost(x, y, bw, bh) < OUT_OF_AREA);
            let (bx, by) = beside.unwrap_or_else(|| taken.best(&corners, bw, bh));
            taken.mark_box((bx, by, bx + bw, by + bh));
            pen.rect((bx, by), (bx + bw, by + bh), theme.background.mix(0.9))?;
            let frame = ShapeStyle {
                color: note.color.mix(0.7),
                filled: false,
                stroke_width: px_width(1.0, s),
            };
            pen.polyline(
                &[
                    (bx, by),
                    (bx + bw, by),
                    (bx + bw, by + bh),
                    (bx, by + bh),
                    (bx, by),
                ],
                frame,
                Dash::Solid,
            )?;
            pen.text(
                text,
                (bx + pad_x, by + bh / 2.0),
                font,
                FontStyle::Bold,
                note.color.to_rgba(),
                Pos::new(HPos::Left, VPos::Center),
                false,
            )?;
        }
    }

    // --- Title.
    if let Some((long, short)) = &fig.title {
        // The title starts at the plot's left edge; bold text runs ~8 % wider.
        let room = wf - l.min(wf / 2.0) - pad;
        let title = if text_width(long, FONT_TITLE * s) * 1.08 <= room {
            long
        } else {
            short
        };
        pen.text(
            title,
            (l.min(wf / 2.0), pad),
            FONT_TITLE * s,
            FontStyle::Bold,
            text_c,
            Pos::new(HPos::Left, VPos::Top),
            false,
        )?;
    }

    // --- Legend rows.
    let mut y = b + x_axis_h + FONT_LEGEND * s * 0.8;
    for row in &legend_rows {
        let mut x = pad;
        for &i in row {
            let e = &fig.legend[i];
            let c = if e.dimmed {
                theme.muted.mix(0.55)
            } else {
                text_c
            };
            pen.swatch(&e.swatch, (x, y), s, e.dimmed, theme)?;
            pen.text(
                entry_label(e, narrow),
                (x + SWATCH_W * s + 5.0 * s, y),
                FONT_LEGEND * s,
                FontStyle::Normal,
                c,
                Pos::new(HPos::Left, VPos::Center),
                false,
            )?;
            x += entry_width(e, s, narrow);
        }
        y += FONT_LEGEND * s * LEGEND_ROW;
    }
    Ok(layout)
}

/// Draw a short message centred on the area (e.g. an error from [`crate::draw`]).
pub fn draw_message<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    message: &str,
    style: &Style,
) -> DrawResult<()> {
    let s = if style.scale.is_finite() && style.scale > 0.0 {
        style.scale.min(16.0)
    } else {
        1.0
    };
    let (w, h) = root.dim_in_pixel();
    let pen = Pen::new(root, style);
    root.fill(&style.theme.background).map_err(backend_err)?;
    // Wrap on words to the area's width.
    let font = FONT_AXIS * s;
    let max_chars = ((w as f64 - 4.0 * PAD * s) / (font * CHAR_EM)).max(8.0) as usize;
    let mut lines: Vec<String> = Vec::new();
    for word in message.split_whitespace() {
        match lines.last_mut() {
            Some(last) if last.chars().count() + 1 + word.chars().count() <= max_chars => {
                last.push(' ');
                last.push_str(word);
            }
            _ => lines.push(word.to_string()),
        }
    }
    let lh = font * 1.4;
    let y0 = h as f64 / 2.0 - lh * (lines.len() as f64 - 1.0) / 2.0;
    for (i, line) in lines.iter().enumerate() {
        pen.text(
            line,
            (w as f64 / 2.0, y0 + i as f64 * lh),
            font,
            FontStyle::Normal,
            style.theme.muted.to_rgba(),
            Pos::new(HPos::Center, VPos::Center),
            false,
        )?;
    }
    root.present().map_err(backend_err)?;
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
