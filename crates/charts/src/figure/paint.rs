//! Painting a planned [`Figure`]: bands, grid, axes, lines, markers (with the edge
//! arrow of an out-of-range value), notes, title and legend.

use super::canvas::Canvas;
use super::layout::*;
use super::marks::paint_markers;
pub use super::notes::draw_message;
use super::notes::{paint_legend, paint_notes, paint_title};
use super::occupancy::{label_at_best, Occupancy};
use super::{clip_polyline, BandAxis, Figure, Style};
use crate::axis::Layout;
use crate::pen::{backend_err, stroke_style, text_width, DrawResult};
use plotters::coord::Shift;
use plotters::drawing::DrawingArea;
use plotters::prelude::DrawingBackend;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use plotters::style::{Color, FontStyle};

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
    let c = Canvas::new(root, fig, style, plan(fig, style, w, h)?);
    let (runs, occupied) = clip_and_occupy(&c, w, h);
    root.fill(&style.theme.background).map_err(backend_err)?;
    let band_px = band_rects(&c);
    paint_bands(&c, &band_px)?;
    paint_grid(&c)?;
    paint_band_labels(&c, &band_px, &occupied)?;
    paint_ref_lines(&c)?;
    paint_lines(&c, &runs)?;
    paint_axes(&c)?;
    paint_axis_labels(&c)?;
    paint_markers(&c, &occupied)?;
    paint_notes(&c, &occupied)?;
    paint_title(&c)?;
    paint_legend(&c)?;
    Ok(c.plan.layout)
}

/// The visible runs of one data line (backend px).
type Runs = Vec<Vec<(f64, f64)>>;

/// Clip all data lines first: they are drawn later, and they tell the label
/// placement where the data are (with the markers and their guides).
fn clip_and_occupy<DB: DrawingBackend>(
    c: &Canvas<'_, DB>,
    w: u32,
    h: u32,
) -> (Vec<Runs>, Occupancy) {
    let (fig, layout, s) = (c.fig, &c.plan.layout, c.s);
    let (l, t, r, b) = c.edges;
    let runs: Vec<Runs> = fig
        .lines
        .iter()
        .map(|line| clip_polyline(layout, &line.points))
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

    (runs, occupied)
}

/// The bands' pixel rectangles, clipped to the plot (None: not visible).
fn band_rects<DB: DrawingBackend>(c: &Canvas<'_, DB>) -> Vec<Option<(f64, f64, f64, f64)>> {
    let (fig, layout) = (c.fig, &c.plan.layout);
    let (l, t, r, b) = c.edges;
    fig.bands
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
        .collect()
}

/// Shaded bands, clipped to the plot.
fn paint_bands<DB: DrawingBackend>(
    c: &Canvas<'_, DB>,
    band_px: &[Option<(f64, f64, f64, f64)>],
) -> DrawResult<()> {
    let pen = &c.pen;
    for (band, rect) in c.fig.bands.iter().zip(band_px) {
        if let Some((x0, y0, x1, y1)) = *rect {
            pen.rect((x0, y0), (x1, y1), band.color.mix(band.alpha))?;
        }
    }
    Ok(())
}

/// Grid lines at the ticks.
fn paint_grid<DB: DrawingBackend>(c: &Canvas<'_, DB>) -> DrawResult<()> {
    let pen = &c.pen;
    let (s, (l, t, r, b)) = (c.s, c.edges);
    let y_ticks = &c.plan.y_ticks;
    let x_ticks = &c.plan.x_ticks;
    // --- Grid.
    let grid = stroke_style(c.theme.grid.to_rgba(), 1.0, s);
    for (v, _) in y_ticks {
        let (_, py) = c.plan.layout.to_px_f(c.fig.x.range.min, *v);
        pen.segment((l, py), (r, py), grid)?;
    }
    for (v, _) in x_ticks {
        let (px, _) = c.plan.layout.to_px_f(*v, c.fig.y.range.min);
        pen.segment((px, t), (px, b), grid)?;
    }
    Ok(())
}

/// Band labels (over the grid, under the data), where they cover the least data.
fn paint_band_labels<DB: DrawingBackend>(
    c: &Canvas<'_, DB>,
    band_px: &[Option<(f64, f64, f64, f64)>],
    occupied: &Occupancy,
) -> DrawResult<()> {
    let pen = &c.pen;
    let s = c.s;
    // --- Band labels (over the grid, under the data), where they cover the least data.
    let note = FONT_NOTE * s;
    for (band, rect) in c.fig.bands.iter().zip(band_px) {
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
        let look = (note, FontStyle::Normal, c.theme.muted.to_rgba());
        label_at_best(pen, occupied, &candidates, label, (tw, th), look)?;
    }
    Ok(())
}

/// Reference lines.
fn paint_ref_lines<DB: DrawingBackend>(c: &Canvas<'_, DB>) -> DrawResult<()> {
    let pen = &c.pen;
    let (s, (l, t, r, b)) = (c.s, c.edges);
    // --- Reference lines.
    for rl in &c.fig.ref_lines {
        let st = stroke_style(rl.color.mix(rl.alpha), rl.width, s);
        let pts = if rl.vertical {
            if !c.fig.x.range.contains(rl.at) {
                continue;
            }
            let (px, _) = c.plan.layout.to_px_f(rl.at, c.fig.y.range.min);
            vec![(px, t), (px, b)]
        } else {
            if !c.fig.y.range.contains(rl.at) {
                continue;
            }
            let (_, py) = c.plan.layout.to_px_f(c.fig.x.range.min, rl.at);
            vec![(l, py), (r, py)]
        };
        pen.polyline(&pts, st, rl.dash)?;
    }
    Ok(())
}

/// Data lines, clipped to the plot area.
fn paint_lines<DB: DrawingBackend>(c: &Canvas<'_, DB>, runs: &[Runs]) -> DrawResult<()> {
    let pen = &c.pen;
    let s = c.s;
    // --- Data lines, clipped to the plot area.
    for (line, line_runs) in c.fig.lines.iter().zip(runs) {
        let st = stroke_style(line.color.mix(line.alpha), line.width, s);
        for run in line_runs {
            pen.polyline(run, st, line.dash)?;
        }
    }
    Ok(())
}

/// Axis frame, ticks and tick labels.
///
/// The tick marks are drawn before any label: a canvas strokes a run of same-coloured
/// segments as one path, and a label drawn between two marks ends the run (issue 13:
/// 15 strokes of one segment each per chart). Marks and labels do not overlap, so the
/// order does not change a pixel.
fn paint_axes<DB: DrawingBackend>(c: &Canvas<'_, DB>) -> DrawResult<()> {
    let pen = &c.pen;
    let (s, (l, t, r, b), text_c) = (c.s, c.edges, c.text_c);
    let y_ticks = &c.plan.y_ticks;
    let x_ticks = &c.plan.x_ticks;
    // --- Axis frame, ticks and tick labels.
    let axis_st = stroke_style(c.theme.axis.to_rgba(), 1.0, s);
    pen.segment((l, b), (r, b), axis_st)?;
    pen.segment((l, t), (l, b), axis_st)?;
    let frame = stroke_style(c.theme.grid.to_rgba(), 1.0, s);
    pen.segment((l, t), (r, t), frame)?;
    pen.segment((r, t), (r, b), frame)?;
    for (v, _) in y_ticks {
        let (_, py) = c.plan.layout.to_px_f(c.fig.x.range.min, *v);
        pen.segment((l - TICK_LEN * s, py), (l, py), axis_st)?;
    }
    for (v, _) in x_ticks {
        let (px, _) = c.plan.layout.to_px_f(*v, c.fig.y.range.min);
        pen.segment((px, b), (px, b + TICK_LEN * s), axis_st)?;
    }
    for (v, label) in y_ticks {
        let (_, py) = c.plan.layout.to_px_f(c.fig.x.range.min, *v);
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
    for (v, label) in x_ticks {
        let (px, _) = c.plan.layout.to_px_f(*v, c.fig.y.range.min);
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

    Ok(())
}

/// Axis labels.
fn paint_axis_labels<DB: DrawingBackend>(c: &Canvas<'_, DB>) -> DrawResult<()> {
    let pen = &c.pen;
    let (s, (l, t, r, b), pad, plot_w, plot_h, text_c) = (
        c.s,
        c.edges,
        c.plan.pad,
        c.plan.plot_w,
        c.plan.plot_h,
        c.text_c,
    );
    // --- Axis labels.
    if !c.fig.x.label.is_empty() {
        let x_label = fit_label(&c.fig.x, plot_w, FONT_AXIS * s);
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
    let y_label = fit_label(&c.fig.y, plot_h, FONT_AXIS * s);
    pen.text(
        y_label,
        (pad, (t + b) / 2.0),
        FONT_AXIS * s,
        FontStyle::Normal,
        text_c,
        Pos::new(HPos::Center, VPos::Top),
        true,
    )?;

    Ok(())
}
