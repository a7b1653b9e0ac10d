//! Text around the data: boxed notes placed where they hide the least, the title,
//! the legend rows, and the message drawn instead of a chart.

use super::canvas::Canvas;
use super::layout::*;
use super::occupancy::{Occupancy, OUT_OF_AREA};
use super::{Dash, Style};
use crate::pen::{backend_err, stroke_style, text_width, DrawResult, Pen, CHAR_EM};
use plotters::coord::Shift;
use plotters::drawing::DrawingArea;
use plotters::prelude::DrawingBackend;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use plotters::style::{Color, FontStyle, RGBColor};

/// Notes: boxed, where they hide the least data and reference lines, not over each other.
pub(crate) fn paint_notes<DB: DrawingBackend>(
    c: &Canvas<'_, DB>,
    occupied: &Occupancy,
) -> DrawResult<()> {
    let (s, (l, t, r, b)) = (c.s, c.edges);
    if c.fig.notes.is_empty() {
        return Ok(());
    }
    let mut taken = notes_obstacles(c, occupied);
    let font = FONT_NOTE * s * 1.1;
    let (inset, pad_x) = (4.0 * s, 4.0 * s);
    for note in &c.fig.notes {
        let room = r - l - 2.0 * inset;
        let text = match &note.short_text {
            Some(short) if text_width(&note.text, font) + 2.0 * pad_x > room => short,
            _ => &note.text,
        };
        let (bw, bh) = (text_width(text, font) + 2.0 * pad_x, font * 1.6);
        // Beside its data point when it has one (even over some data: a value far
        // from its dot is worse), else in the freest corner.
        let near = note
            .near
            .map_or_else(Vec::new, |at| note_spots(c, at, (bw, bh)));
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
        draw_note(c, text, note.color, (bx, by, bw, bh), font, pad_x)?;
    }
    Ok(())
}

/// What notes avoid: the data already drawn and the reference lines in range.
fn notes_obstacles<DB: DrawingBackend>(c: &Canvas<'_, DB>, occupied: &Occupancy) -> Occupancy {
    let (l, t, r, b) = c.edges;
    let mut taken = occupied.clone();
    for rl in &c.fig.ref_lines {
        if rl.vertical && c.fig.x.range.contains(rl.at) {
            let (px, _) = c.plan.layout.to_px_f(rl.at, c.fig.y.range.min);
            taken.mark_polyline(&[(px, t), (px, b)], 0.0);
        } else if !rl.vertical && c.fig.y.range.contains(rl.at) {
            let (_, py) = c.plan.layout.to_px_f(c.fig.x.range.min, rl.at);
            taken.mark_polyline(&[(l, py), (r, py)], 0.0);
        }
    }
    taken
}

/// Places for a `bw` × `bh` note box around its data point `(nx, ny)` (none off the chart).
fn note_spots<DB: DrawingBackend>(
    c: &Canvas<'_, DB>,
    (nx, ny): (f64, f64),
    (bw, bh): (f64, f64),
) -> Vec<(f64, f64)> {
    let (s, (l, t, r, b)) = (c.s, c.edges);
    let (px, py) = c.plan.layout.to_px_f(nx, ny);
    if !(px.is_finite() && py.is_finite()) {
        return Vec::new();
    }
    let (px, py) = (px.clamp(l, r), py.clamp(t, b));
    let off = 6.0 * s;
    vec![
        (px + off, py - bh - off),
        (px + off, py + off),
        (px - bw - off, py - bh - off),
        (px - bw - off, py + off),
        (px + off + 2.0 * s, py - bh / 2.0),
        (px - bw - off - 2.0 * s, py - bh / 2.0),
        (px - bw / 2.0, py - bh - off),
        (px - bw / 2.0, py + off),
    ]
}

/// One note: a box of the background colour, a frame of the note's colour, bold text.
fn draw_note<DB: DrawingBackend>(
    c: &Canvas<'_, DB>,
    text: &str,
    color: RGBColor,
    (bx, by, bw, bh): (f64, f64, f64, f64),
    font: f64,
    pad_x: f64,
) -> DrawResult<()> {
    let pen = &c.pen;
    pen.rect((bx, by), (bx + bw, by + bh), c.theme.background.mix(0.9))?;
    let frame = stroke_style(color.mix(0.7), 1.0, c.s);
    let outline = [
        (bx, by),
        (bx + bw, by),
        (bx + bw, by + bh),
        (bx, by + bh),
        (bx, by),
    ];
    pen.polyline(&outline, frame, Dash::Solid)?;
    pen.text(
        text,
        (bx + pad_x, by + bh / 2.0),
        font,
        FontStyle::Bold,
        color.to_rgba(),
        Pos::new(HPos::Left, VPos::Center),
        false,
    )
}

/// The title, long or short.
pub(crate) fn paint_title<DB: DrawingBackend>(c: &Canvas<'_, DB>) -> DrawResult<()> {
    let pen = &c.pen;
    let (s, wf, l, pad, text_c) = (c.s, c.wf, c.edges.0, c.plan.pad, c.text_c);
    // --- Title.
    if let Some((long, short)) = &c.fig.title {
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

    Ok(())
}

/// Legend rows.
pub(crate) fn paint_legend<DB: DrawingBackend>(c: &Canvas<'_, DB>) -> DrawResult<()> {
    let pen = &c.pen;
    let (s, b, pad, narrow, x_axis_h, text_c) = (
        c.s,
        c.edges.3,
        c.plan.pad,
        c.plan.narrow,
        c.plan.x_axis_h,
        c.text_c,
    );
    let legend_rows = &c.plan.legend_rows;
    // --- Legend rows.
    let mut y = b + x_axis_h + FONT_LEGEND * s * 0.8;
    for row in legend_rows {
        let mut x = pad;
        for &i in row {
            let e = &c.fig.legend[i];
            let color = if e.dimmed {
                c.theme.muted.mix(0.55)
            } else {
                text_c
            };
            pen.swatch(&e.swatch, (x, y), s, e.dimmed, c.theme)?;
            pen.text(
                entry_label(e, narrow),
                (x + SWATCH_W * s + 5.0 * s, y),
                FONT_LEGEND * s,
                FontStyle::Normal,
                color,
                Pos::new(HPos::Left, VPos::Center),
                false,
            )?;
            x += entry_width(e, s, narrow);
        }
        y += FONT_LEGEND * s * LEGEND_ROW;
    }
    Ok(())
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
