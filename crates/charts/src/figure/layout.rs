//! Where everything of a figure goes: margins from the tick labels, the legend rows,
//! the plot rectangle; the sizes of text and swatches.

use super::{Axis, Figure, LegendEntry, Style};
use crate::axis::{ticks_with_step, AxisScale, Layout, PixelRect};
pub(crate) use crate::pen::SWATCH_W;
use crate::pen::{text_width, DrawResult};
use crate::ChartError;

// Sizes in CSS px (× scale).
pub(crate) const PAD: f64 = 8.0;
pub(crate) const FONT_TICK: f64 = 11.0;
pub(crate) const FONT_AXIS: f64 = 12.0;
pub(crate) const FONT_TITLE: f64 = 13.0;
pub(crate) const FONT_LEGEND: f64 = 11.0;
pub(crate) const FONT_NOTE: f64 = 10.0;
pub(crate) const LEGEND_ROW: f64 = 1.45;
/// Below this width \[CSS px\] legend entries use their short labels.
pub(crate) const NARROW: f64 = 480.0;
pub(crate) const TICK_LEN: f64 = 4.0;

/// Smallest plot area accepted \[CSS px\].
pub(crate) const MIN_PLOT: (f64, f64) = (60.0, 40.0);

/// Where everything of a figure goes on an area of w × h backend px.
pub(crate) struct Plan {
    pub(crate) pad: f64,
    pub(crate) narrow: bool,
    pub(crate) legend_rows: Vec<Vec<usize>>,
    pub(crate) x_axis_h: f64,
    pub(crate) plot_w: f64,
    pub(crate) plot_h: f64,
    pub(crate) y_ticks: Vec<(f64, String)>,
    pub(crate) x_ticks: Vec<(f64, String)>,
    pub(crate) layout: Layout,
}

/// Ticks of `axis` for about `target` ticks (its fixed step, doubled until they fit).
pub(crate) fn axis_ticks(axis: &Axis, target: usize) -> Vec<(f64, String)> {
    match (axis.step, axis.range.scale) {
        (Some(step), AxisScale::Linear) if step > 0.0 && step.is_finite() => {
            let (lo, hi) = (axis.range.min, axis.range.max);
            let mut st = step;
            for _ in 0..60 {
                if (hi - lo) / st <= target.max(1) as f64 + 1.0 {
                    break;
                }
                st *= 2.0;
            }
            let t = ticks_with_step(lo, hi, st);
            if t.len() >= 2 {
                t
            } else {
                axis.range.ticks(target)
            }
        }
        _ => axis.range.ticks(target),
    }
}

/// Lays `fig` out on an area of `w` × `h` backend px: margins, ticks, legend rows.
pub(crate) fn plan(fig: &Figure, style: &Style, w: u32, h: u32) -> DrawResult<Plan> {
    let s = style.scale;
    if !(s.is_finite() && s > 0.0 && s <= 16.0) {
        return Err(ChartError::BadScale(s));
    }
    let (wf, hf) = (w as f64, h as f64);

    // --- Vertical budget: title, plot, x ticks, x label, legend.
    let pad = PAD * s;
    let top = match &fig.title {
        Some(_) => pad + FONT_TITLE * s * 1.5,
        None => pad + FONT_TICK * s * 0.6,
    };
    let narrow = wf / s < NARROW;
    let legend_rows = legend_rows(&fig.legend, (wf - 2.0 * pad).max(1.0), s, narrow);
    let legend_h = legend_rows.len() as f64 * FONT_LEGEND * s * LEGEND_ROW;
    let x_label_h = if fig.x.label.is_empty() {
        0.0
    } else {
        FONT_AXIS * s * 1.5
    };
    let x_axis_h = TICK_LEN * s + 3.0 * s + FONT_TICK * s * 1.25 + x_label_h;
    let bottom_h = x_axis_h + legend_h + pad * if legend_rows.is_empty() { 1.0 } else { 0.6 };
    let plot_h = hf - top - bottom_h;

    let (y_ticks, left) = y_ticks_and_left(fig, s, pad, plot_h);
    let (x_ticks, plot_w) = fit_x_ticks(fig, s, pad, wf, left);

    if !(plot_w >= MIN_PLOT.0 * s && plot_h >= MIN_PLOT.1 * s) {
        return Err(ChartError::AreaTooSmall {
            width: w,
            height: h,
            scale: s,
        });
    }
    let plot = PixelRect {
        left: left.round() as i32,
        top: top.round() as i32,
        right: (left + plot_w).round() as i32,
        bottom: (top + plot_h).round() as i32,
    };
    Ok(Plan {
        pad,
        narrow,
        legend_rows,
        x_axis_h,
        plot_w,
        plot_h,
        y_ticks,
        x_ticks,
        layout: Layout {
            plot,
            x: fig.x.range,
            y: fig.y.range,
        },
    })
}

/// The widest of the tick labels at `font` backend px.
fn widest_label(ticks: &[(f64, String)], font: f64) -> f64 {
    ticks
        .iter()
        .map(|t| text_width(&t.1, font))
        .fold(0.0, f64::max)
}

/// Y ticks for a plot `plot_h` high, and the left margin their labels need.
fn y_ticks_and_left(fig: &Figure, s: f64, pad: f64, plot_h: f64) -> (Vec<(f64, String)>, f64) {
    let y_target = ((plot_h / (38.0 * s)).floor() as usize).clamp(2, 10);
    let y_ticks = axis_ticks(&fig.y, y_target);
    let y_label_w = widest_label(&y_ticks, FONT_TICK * s);
    let left = (pad + FONT_AXIS * s * 1.4 + y_label_w + TICK_LEN * s + 4.0 * s).max(
        if fig.min_left.is_finite() {
            fig.min_left * s
        } else {
            0.0
        },
    );
    (y_ticks, left)
}

/// X ticks: as many as fit without overlapping labels; with the plot width they leave.
fn fit_x_ticks(fig: &Figure, s: f64, pad: f64, wf: f64, left: f64) -> (Vec<(f64, String)>, f64) {
    let x_last_half = |ticks: &[(f64, String)]| {
        ticks
            .last()
            .map(|t| text_width(&t.1, FONT_TICK * s) / 2.0)
            .unwrap_or(0.0)
    };
    let mut plot_w = wf - left - pad * 1.5;
    let mut x_target = ((plot_w / (62.0 * s)).floor() as usize).clamp(2, 12);
    let mut x_ticks = axis_ticks(&fig.x, x_target);
    loop {
        let right_margin = (pad * 1.5).max(x_last_half(&x_ticks) + pad * 0.5);
        plot_w = wf - left - right_margin;
        let widest = widest_label(&x_ticks, FONT_TICK * s);
        let fits = x_ticks.len() < 2 || (plot_w / (x_ticks.len() as f64 - 0.5)) > widest + 6.0 * s;
        if fits || x_target <= 2 {
            break;
        }
        x_target -= 1;
        x_ticks = axis_ticks(&fig.x, x_target);
    }
    (x_ticks, plot_w)
}

/// The plot area `fig` would get on an area of `w` × `h` backend px, without drawing
/// (e.g. to line up stacked panels, or to split an area between them).
pub fn plan_layout(fig: &Figure, style: &Style, w: u32, h: u32) -> DrawResult<Layout> {
    plan(fig, style, w, h).map(|p| p.layout)
}

pub(crate) fn fit_label(axis: &Axis, room: f64, font: f64) -> &str {
    match &axis.short_label {
        Some(short) if text_width(&axis.label, font) > room => short,
        _ => &axis.label,
    }
}

pub(crate) fn entry_label(e: &LegendEntry, narrow: bool) -> &str {
    match (&e.short_label, narrow) {
        (Some(short), true) => short,
        _ => &e.label,
    }
}

pub(crate) fn entry_width(e: &LegendEntry, s: f64, narrow: bool) -> f64 {
    SWATCH_W * s + 5.0 * s + text_width(entry_label(e, narrow), FONT_LEGEND * s) + 14.0 * s
}

/// Greedy row layout of the legend entries within `width` backend px.
pub(crate) fn legend_rows(
    entries: &[LegendEntry],
    width: f64,
    s: f64,
    narrow: bool,
) -> Vec<Vec<usize>> {
    let mut rows: Vec<Vec<usize>> = Vec::new();
    let mut used = 0.0;
    for (i, e) in entries.iter().enumerate() {
        let w = entry_width(e, s, narrow);
        match rows.last_mut() {
            Some(row) if used + w <= width => {
                row.push(i);
                used += w;
            }
            _ => {
                rows.push(vec![i]);
                used = w;
            }
        }
    }
    rows
}
