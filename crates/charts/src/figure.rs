//! A small, backend-generic 2-D figure: the description of one chart (axes, shaded
//! bands, lines, markers, legend) and its renderer. The steady charts are built as a
//! [`Figure`]; later charts (step response, dynamic stiffness on log axes) can be too.
//!
//! Everything is drawn with plotters' basic elements on a `DrawingArea<DB, Shift>`, with
//! this module's own axes, clipping and legend layout. Text is never measured through
//! the backend (on wasm that would append a span to the DOM per label): widths are
//! estimated from the character count, conservatively, and text is placed by anchors.

use crate::axis::{ticks_with_step, AxisRange, AxisScale, Layout, PixelRect};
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

/// One axis of a figure: its range and label.
#[derive(Debug, Clone, PartialEq)]
pub struct Axis {
    /// Data range and scale (display units).
    pub range: AxisRange,
    /// Label with unit, e.g. `gap h [µm]`.
    pub label: String,
    /// Shorter label used when the full one does not fit (e.g. on a phone).
    pub short_label: Option<String>,
    /// Fixed tick step of a linear axis (doubled until the ticks fit, e.g. 45° for a
    /// phase); `None` picks a "nice" step. Ignored on log axes.
    pub step: Option<f64>,
}

impl Axis {
    /// An axis over `range` with `label`, an optional short label and automatic ticks.
    pub fn new(range: AxisRange, label: impl Into<String>, short_label: Option<&str>) -> Axis {
        Axis {
            range,
            label: label.into(),
            short_label: short_label.map(str::to_string),
            step: None,
        }
    }
}

/// How a line is stroked.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Dash {
    /// Continuous.
    #[default]
    Solid,
    /// Long dashes.
    Dashed,
    /// Short dots.
    Dotted,
}

/// A polyline in data coordinates. A non-finite coordinate breaks the line there.
#[derive(Debug, Clone, PartialEq)]
pub struct Line {
    /// Points (x, y), display units.
    pub points: Vec<(f64, f64)>,
    /// Colour.
    pub color: RGBColor,
    /// Opacity 0…1.
    pub alpha: f64,
    /// Stroke width \[CSS px\] (multiplied by the style's scale).
    pub width: f64,
    /// Stroke pattern.
    pub dash: Dash,
}

/// Which axis a [`Band`] spans.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BandAxis {
    /// A vertical strip between two x values.
    X,
    /// A horizontal strip between two y values.
    Y,
}

/// A shaded strip across the plot between two values of one axis, with an optional
/// label placed inside it where it covers the least data.
#[derive(Debug, Clone, PartialEq)]
pub struct Band {
    /// The axis whose values `from` and `to` are.
    pub axis: BandAxis,
    /// One edge (display units; clipped to the axis).
    pub from: f64,
    /// The other edge.
    pub to: f64,
    /// Fill colour.
    pub color: RGBColor,
    /// Fill opacity 0…1.
    pub alpha: f64,
    /// Label candidates, longest first; the first that fits the band is drawn.
    pub labels: Vec<String>,
}

/// A straight reference line across the whole plot (e.g. k = 0, or a fold's gap).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RefLine {
    /// Position (display units).
    pub at: f64,
    /// True: vertical line at x = `at`; false: horizontal at y = `at`.
    pub vertical: bool,
    /// Colour.
    pub color: RGBColor,
    /// Opacity.
    pub alpha: f64,
    /// Width \[CSS px\].
    pub width: f64,
    /// Stroke pattern.
    pub dash: Dash,
}

/// Marker symbols.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Shape {
    /// Disc.
    Circle,
    /// Square rotated by 45°.
    Diamond,
    /// Axis-aligned square.
    Square,
    /// Triangle pointing up.
    TriangleUp,
    /// Triangle pointing down.
    TriangleDown,
    /// A ring with a crosshair through it (no fill): the operating point.
    Target,
}

/// A symbol at one data point.
#[derive(Debug, Clone, PartialEq)]
pub struct Marker {
    /// Position (display units). ±∞ or out-of-range values are clamped to the plot
    /// edge when `clamp` is set, and the marker is then not drawn otherwise.
    pub at: (f64, f64),
    /// Symbol.
    pub shape: Shape,
    /// Half-size \[CSS px\].
    pub size: f64,
    /// Fill colour, if filled.
    pub fill: Option<RGBColor>,
    /// Outline colour, if outlined.
    pub stroke: Option<RGBColor>,
    /// Text drawn beside the marker (above right), e.g. `B`.
    pub label: Option<String>,
    /// Draw dashed guide lines from the marker to both axes.
    pub guides: bool,
    /// Clamp an out-of-range position to the plot edge instead of skipping it.
    pub clamp: bool,
    /// When clamped: an arrow at the edge pointing out of the plot and the true
    /// out-of-range value beside it (e.g. "−97" for k = −97 N/µm on an axis that stops
    /// at −35), so a marker on the clip line is never read as the value there.
    pub edge_label: bool,
}

/// What a legend entry shows left of its text.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Swatch {
    /// A line sample.
    Line {
        /// Colour.
        color: RGBColor,
        /// Width \[CSS px\].
        width: f64,
        /// Pattern.
        dash: Dash,
    },
    /// A wide translucent highlight with a thin line over it.
    Halo {
        /// Highlight colour.
        color: RGBColor,
        /// Colour of the line over it.
        core: RGBColor,
    },
    /// A marker symbol.
    Marker {
        /// Symbol.
        shape: Shape,
        /// Fill colour.
        fill: Option<RGBColor>,
        /// Outline colour.
        stroke: Option<RGBColor>,
    },
}

/// One legend entry.
#[derive(Debug, Clone, PartialEq)]
pub struct LegendEntry {
    /// Text.
    pub label: String,
    /// Shorter text used on narrow drawings (below 480 CSS px).
    pub short_label: Option<String>,
    /// Sample.
    pub swatch: Swatch,
    /// Drawn faded: the feature exists in this chart kind but not in the current data
    /// (keeps the legend, hence the plot area, the same size while a slider moves).
    pub dimmed: bool,
}

/// The full description of one chart.
#[derive(Debug, Clone, PartialEq)]
pub struct Figure {
    /// Title drawn above the plot; the short variant is used when the long one does not fit.
    pub title: Option<(String, String)>,
    /// Horizontal axis.
    pub x: Axis,
    /// Vertical axis.
    pub y: Axis,
    /// Shaded bands (drawn first).
    pub bands: Vec<Band>,
    /// Reference lines (over the grid, under the data).
    pub ref_lines: Vec<RefLine>,
    /// Data lines, drawn in order (later on top).
    pub lines: Vec<Line>,
    /// Markers, drawn in order after the lines.
    pub markers: Vec<Marker>,
    /// Legend entries (the legend is laid out in rows under the plot).
    pub legend: Vec<LegendEntry>,
    /// Text annotations inside the plot (outcomes, warnings), drawn last.
    pub notes: Vec<Note>,
    /// Smallest left margin \[CSS px\] (0 = automatic): stacked panels pass the larger
    /// of their automatic margins so that their x axes line up.
    pub min_left: f64,
}

impl Figure {
    /// An empty figure with these axes (add bands, lines, markers, legend, notes).
    pub fn new(x: Axis, y: Axis) -> Figure {
        Figure {
            title: None,
            x,
            y,
            bands: Vec::new(),
            ref_lines: Vec::new(),
            lines: Vec::new(),
            markers: Vec::new(),
            legend: Vec::new(),
            notes: Vec::new(),
            min_left: 0.0,
        }
    }
}

/// A boxed text annotation inside the plot area, e.g. "touchdown at t = 3.2 ms". It is
/// placed where it hides the least data: beside `near` if given, else in a free corner.
#[derive(Debug, Clone, PartialEq)]
pub struct Note {
    /// Text (one line).
    pub text: String,
    /// Shorter text used when the full one does not fit the plot width.
    pub short_text: Option<String>,
    /// Text and frame colour.
    pub color: RGBColor,
    /// Data position (display units) the note belongs to, if any.
    pub near: Option<(f64, f64)>,
}

/// Sizes of the rendering: `scale` multiplies every length (CSS px → backend px), so a
/// canvas sized by devicePixelRatio stays sharp and readable.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Style {
    /// Backend pixels per CSS pixel (devicePixelRatio for a canvas, 1 for plain SVG).
    pub scale: f64,
    /// Colours.
    pub theme: Theme,
    /// Factor between the font size asked for and the size passed to plotters. The
    /// canvas backend uses it as-is (`1.0`); plotters-svg writes `size / 1.24`, so
    /// `render_svg` (feature `svg`) passes 1.24 to get the same text size as the canvas.
    pub font_factor: f64,
}

impl Default for Style {
    fn default() -> Self {
        Style {
            scale: 1.0,
            theme: Theme::LIGHT,
            font_factor: 1.0,
        }
    }
}

// Sizes in CSS px (× scale).
const PAD: f64 = 8.0;
const FONT_TICK: f64 = 11.0;
const FONT_AXIS: f64 = 12.0;
const FONT_TITLE: f64 = 13.0;
const FONT_LEGEND: f64 = 11.0;
const FONT_NOTE: f64 = 10.0;
const LEGEND_ROW: f64 = 1.45;
/// Below this width \[CSS px\] legend entries use their short labels.
const NARROW: f64 = 480.0;
const TICK_LEN: f64 = 4.0;
const SWATCH_W: f64 = 22.0;
/// Average advance of a character as a fraction of the font size: a slightly
/// generous estimate for sans-serif text (mixed text measures ≈ 0.5 em, digits 0.55).
const CHAR_EM: f64 = 0.55;

pub(crate) fn text_width(text: &str, font_px: f64) -> f64 {
    text.chars().count() as f64 * font_px * CHAR_EM
}

type DrawResult<T> = Result<T, ChartError>;

pub(crate) fn backend_err<E: std::error::Error + Send + Sync>(
    e: plotters::drawing::DrawingAreaErrorKind<E>,
) -> ChartError {
    ChartError::Backend(e.to_string())
}

/// Smallest plot area accepted \[CSS px\].
const MIN_PLOT: (f64, f64) = (60.0, 40.0);

/// Where everything of a figure goes on an area of w × h backend px.
struct Plan {
    pad: f64,
    narrow: bool,
    legend_rows: Vec<Vec<usize>>,
    x_axis_h: f64,
    plot_w: f64,
    plot_h: f64,
    y_ticks: Vec<(f64, String)>,
    x_ticks: Vec<(f64, String)>,
    layout: Layout,
}

/// Ticks of `axis` for about `target` ticks (its fixed step, doubled until they fit).
fn axis_ticks(axis: &Axis, target: usize) -> Vec<(f64, String)> {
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

fn plan(fig: &Figure, style: &Style, w: u32, h: u32) -> DrawResult<Plan> {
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

    // --- Y ticks (they decide the left margin).
    let y_target = ((plot_h / (38.0 * s)).floor() as usize).clamp(2, 10);
    let y_ticks = axis_ticks(&fig.y, y_target);
    let y_label_w = y_ticks
        .iter()
        .map(|t| text_width(&t.1, FONT_TICK * s))
        .fold(0.0, f64::max);
    let left = (pad + FONT_AXIS * s * 1.4 + y_label_w + TICK_LEN * s + 4.0 * s).max(
        if fig.min_left.is_finite() {
            fig.min_left * s
        } else {
            0.0
        },
    );

    // --- X ticks: as many as fit without overlapping labels.
    let x_last_half = |ticks: &[(f64, String)]| {
        ticks
            .last()
            .map(|t| text_width(&t.1, FONT_TICK * s) / 2.0)
            .unwrap_or(0.0)
    };
    let mut right_margin;
    let mut plot_w = wf - left - pad * 1.5;
    let mut x_target = ((plot_w / (62.0 * s)).floor() as usize).clamp(2, 12);
    let mut x_ticks = axis_ticks(&fig.x, x_target);
    loop {
        right_margin = (pad * 1.5).max(x_last_half(&x_ticks) + pad * 0.5);
        plot_w = wf - left - right_margin;
        let widest = x_ticks
            .iter()
            .map(|t| text_width(&t.1, FONT_TICK * s))
            .fold(0.0, f64::max);
        let fits = x_ticks.len() < 2 || (plot_w / (x_ticks.len() as f64 - 0.5)) > widest + 6.0 * s;
        if fits || x_target <= 2 {
            break;
        }
        x_target -= 1;
        x_ticks = axis_ticks(&fig.x, x_target);
    }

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

/// The plot area `fig` would get on an area of `w` × `h` backend px, without drawing
/// (e.g. to line up stacked panels, or to split an area between them).
pub fn plan_layout(fig: &Figure, style: &Style, w: u32, h: u32) -> DrawResult<Layout> {
    plan(fig, style, w, h).map(|p| p.layout)
}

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
    let pen = Pen { root, style };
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
    let pen = Pen { root, style };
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

fn fit_label(axis: &Axis, room: f64, font: f64) -> &str {
    match &axis.short_label {
        Some(short) if text_width(&axis.label, font) > room => short,
        _ => &axis.label,
    }
}

pub(crate) fn px_width(css: f64, s: f64) -> u32 {
    (css * s).round().max(1.0) as u32
}

fn entry_label(e: &LegendEntry, narrow: bool) -> &str {
    match (&e.short_label, narrow) {
        (Some(short), true) => short,
        _ => &e.label,
    }
}

fn entry_width(e: &LegendEntry, s: f64, narrow: bool) -> f64 {
    SWATCH_W * s + 5.0 * s + text_width(entry_label(e, narrow), FONT_LEGEND * s) + 14.0 * s
}

/// Greedy row layout of the legend entries within `width` backend px.
fn legend_rows(entries: &[LegendEntry], width: f64, s: f64, narrow: bool) -> Vec<Vec<usize>> {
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

/// Map a data polyline to pixels and clip it to the plot area: returns the visible
/// runs (sub-pixel coordinates). Non-finite points break the line.
pub(crate) fn clip_polyline(layout: &Layout, pts: &[(f64, f64)]) -> Vec<Vec<(f64, f64)>> {
    let r = &layout.plot;
    let rect = (r.left as f64, r.top as f64, r.right as f64, r.bottom as f64);
    let mut runs: Vec<Vec<(f64, f64)>> = Vec::new();
    let mut current: Vec<(f64, f64)> = Vec::new();
    let mut prev: Option<(f64, f64)> = None;
    let flush = |current: &mut Vec<(f64, f64)>, runs: &mut Vec<Vec<(f64, f64)>>| {
        if !current.is_empty() {
            runs.push(std::mem::take(current));
        }
    };
    for &(x, y) in pts {
        let p = if x.is_finite() && y.is_finite() {
            let q = layout.to_px_f(x, y);
            if q.0.is_finite() && q.1.is_finite() {
                Some(q)
            } else {
                None
            }
        } else {
            None
        };
        match (prev, p) {
            (_, None) => {
                flush(&mut current, &mut runs);
                prev = None;
            }
            (None, Some(q)) => {
                if inside(q, rect) {
                    current.push(q);
                }
                prev = Some(q);
            }
            (Some(a), Some(q)) => {
                match clip_segment(a, q, rect) {
                    Some((c0, c1)) => {
                        let continues = current.last().is_some_and(|l| {
                            (l.0 - c0.0).abs() < 1e-6 && (l.1 - c0.1).abs() < 1e-6
                        });
                        if !continues {
                            flush(&mut current, &mut runs);
                            current.push(c0);
                        }
                        current.push(c1);
                        // Leaving the area ends this run.
                        if !inside(q, rect) {
                            flush(&mut current, &mut runs);
                        }
                    }
                    None => flush(&mut current, &mut runs),
                }
                prev = Some(q);
            }
        }
    }
    flush(&mut current, &mut runs);
    runs
}

fn inside(p: (f64, f64), (x0, y0, x1, y1): (f64, f64, f64, f64)) -> bool {
    p.0 >= x0 && p.0 <= x1 && p.1 >= y0 && p.1 <= y1
}

/// Liang–Barsky clipping of segment a–b to the rectangle.
fn clip_segment(
    a: (f64, f64),
    b: (f64, f64),
    (x0, y0, x1, y1): (f64, f64, f64, f64),
) -> Option<((f64, f64), (f64, f64))> {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let mut t0: f64 = 0.0;
    let mut t1: f64 = 1.0;
    for (p, q) in [
        (-dx, a.0 - x0),
        (dx, x1 - a.0),
        (-dy, a.1 - y0),
        (dy, y1 - a.1),
    ] {
        if p == 0.0 {
            if q < 0.0 {
                return None;
            }
        } else {
            let t = q / p;
            if p < 0.0 {
                t0 = t0.max(t);
            } else {
                t1 = t1.min(t);
            }
        }
    }
    if t0 > t1 {
        return None;
    }
    Some((
        (a.0 + t0 * dx, a.1 + t0 * dy),
        (a.0 + t1 * dx, a.1 + t1 * dy),
    ))
}

/// Cost of a label box that leaves the plot area.
const OUT_OF_AREA: usize = 10_000;

/// Coarse grid of the pixels covered by data (lines, markers), to place labels where
/// they hide the least. Boxes leaving the bounds count as fully covered.
#[derive(Clone)]
struct Occupancy {
    cell: f64,
    cols: usize,
    rows: usize,
    bits: Vec<bool>,
    /// Labels must stay inside this rectangle (x0, y0, x1, y1): the plot area.
    bounds: (f64, f64, f64, f64),
}

impl Occupancy {
    fn new(w: u32, h: u32, cell: f64, bounds: (f64, f64, f64, f64)) -> Self {
        let cell = cell.max(1.0);
        let cols = (w as f64 / cell).ceil().max(1.0) as usize;
        let rows = (h as f64 / cell).ceil().max(1.0) as usize;
        Occupancy {
            cell,
            cols,
            rows,
            bits: vec![false; cols * rows],
            bounds,
        }
    }

    fn cell_of(&self, x: f64, y: f64) -> Option<(usize, usize)> {
        let (c, r) = ((x / self.cell).floor(), (y / self.cell).floor());
        (c >= 0.0 && r >= 0.0 && (c as usize) < self.cols && (r as usize) < self.rows)
            .then_some((c as usize, r as usize))
    }

    fn mark_box(&mut self, (x0, y0, x1, y1): (f64, f64, f64, f64)) {
        let clampc =
            |v: f64, n: usize| ((v / self.cell).floor().max(0.0) as usize).min(n.saturating_sub(1));
        let (c0, c1) = (clampc(x0, self.cols), clampc(x1, self.cols));
        let (r0, r1) = (clampc(y0, self.rows), clampc(y1, self.rows));
        for r in r0..=r1 {
            for c in c0..=c1 {
                self.bits[r * self.cols + c] = true;
            }
        }
    }

    fn mark_polyline(&mut self, pts: &[(f64, f64)], half_width: f64) {
        let step = self.cell * 0.5;
        for w in pts.windows(2) {
            let (a, b) = (w[0], w[1]);
            let len = ((b.0 - a.0).powi(2) + (b.1 - a.1).powi(2)).sqrt();
            let n = ((len / step).ceil() as usize).clamp(1, 100_000);
            for k in 0..=n {
                let f = k as f64 / n as f64;
                let (x, y) = (a.0 + f * (b.0 - a.0), a.1 + f * (b.1 - a.1));
                if half_width > self.cell {
                    self.mark_box((
                        x - half_width,
                        y - half_width,
                        x + half_width,
                        y + half_width,
                    ));
                } else if let Some((c, r)) = self.cell_of(x, y) {
                    self.bits[r * self.cols + c] = true;
                }
            }
        }
        if let [p] = pts {
            if let Some((c, r)) = self.cell_of(p.0, p.1) {
                self.bits[r * self.cols + c] = true;
            }
        }
    }

    /// Covered cells under the box (x, y, w, h); boxes leaving the area cost extra.
    fn cost(&self, x: f64, y: f64, w: f64, h: f64) -> usize {
        let (bx0, by0, bx1, by1) = self.bounds;
        let out_of_area = x < bx0 || y < by0 || x + w > bx1 || y + h > by1;
        let clampc =
            |v: f64, n: usize| ((v / self.cell).floor().max(0.0) as usize).min(n.saturating_sub(1));
        let (c0, c1) = (clampc(x, self.cols), clampc(x + w, self.cols));
        let (r0, r1) = (clampc(y, self.rows), clampc(y + h, self.rows));
        let mut n = 0;
        for r in r0..=r1 {
            for c in c0..=c1 {
                n += self.bits[r * self.cols + c] as usize;
            }
        }
        n + if out_of_area { OUT_OF_AREA } else { 0 }
    }

    /// The candidate top-left corner whose box covers the least data (first on ties).
    fn best(&self, candidates: &[(f64, f64)], w: f64, h: f64) -> (f64, f64) {
        candidates
            .iter()
            .copied()
            .min_by_key(|&(x, y)| self.cost(x, y, w, h))
            .unwrap_or((0.0, 0.0))
    }
}

/// Drawing helpers over one area.
struct Pen<'a, DB: DrawingBackend> {
    root: &'a DrawingArea<DB, Shift>,
    style: &'a Style,
}

fn ipt(p: (f64, f64)) -> (i32, i32) {
    (p.0.round() as i32, p.1.round() as i32)
}

impl<DB: DrawingBackend> Pen<'_, DB> {
    fn rect(&self, a: (f64, f64), b: (f64, f64), color: RGBAColor) -> DrawResult<()> {
        let st = ShapeStyle {
            color,
            filled: true,
            stroke_width: 0,
        };
        self.root
            .draw(&Rectangle::new([ipt(a), ipt(b)], st))
            .map_err(backend_err)
    }

    fn polygon(&self, pts: &[(f64, f64)], color: RGBAColor) -> DrawResult<()> {
        let pts: Vec<(i32, i32)> = pts.iter().copied().map(ipt).collect();
        self.root
            .draw(&Polygon::new(pts, color.filled()))
            .map_err(backend_err)
    }

    fn segment(&self, a: (f64, f64), b: (f64, f64), st: ShapeStyle) -> DrawResult<()> {
        self.root
            .draw(&PathElement::new(vec![ipt(a), ipt(b)], st))
            .map_err(backend_err)
    }

    /// A polyline in pixels, solid or split into dashes (the dash phase carries across
    /// vertices). Consecutive duplicate integer points are dropped.
    fn polyline(&self, pts: &[(f64, f64)], st: ShapeStyle, dash: Dash) -> DrawResult<()> {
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
                    let q = ipt(p);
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
                            d.into_iter().map(ipt).collect::<Vec<_>>(),
                            st,
                        ))
                        .map_err(backend_err)?;
                }
                Ok(())
            }
        }
    }

    #[allow(clippy::too_many_arguments)]
    fn text(
        &self,
        text: &str,
        at: (f64, f64),
        size: f64,
        weight: FontStyle,
        color: RGBAColor,
        pos: Pos,
        rotate: bool,
    ) -> DrawResult<()> {
        let mut font = FontDesc::new(
            FontFamily::Name(FONT),
            size * self.style.font_factor,
            weight,
        );
        if rotate {
            font = font.transform(FontTransform::Rotate270);
        }
        let ts = TextStyle::from(font).color(&color).pos(pos);
        self.root.draw_text(text, &ts, ipt(at)).map_err(backend_err)
    }

    fn marker(
        &self,
        c: (f64, f64),
        shape: Shape,
        r: f64,
        fill: Option<RGBColor>,
        stroke: Option<RGBColor>,
        halo: RGBColor,
    ) -> DrawResult<()> {
        let s = self.style.scale;
        let outline = ShapeStyle {
            color: stroke.unwrap_or(halo).to_rgba(),
            filled: false,
            stroke_width: px_width(1.5, s),
        };
        let ic = ipt(c);
        match shape {
            Shape::Target => {
                let color = stroke.or(fill).unwrap_or(self.style.theme.marker);
                let ring = r.round().max(2.0) as u32;
                let ticks = [
                    ((r * 0.45, 0.0), (r * 1.65, 0.0)),
                    ((-r * 0.45, 0.0), (-r * 1.65, 0.0)),
                    ((0.0, r * 0.45), (0.0, r * 1.65)),
                    ((0.0, -r * 0.45), (0.0, -r * 1.65)),
                ];
                // A halo of the background colour under ring and ticks, then the symbol.
                for (col, width) in [(halo, 4.5), (color, 2.0)] {
                    let st = ShapeStyle {
                        color: col.to_rgba(),
                        filled: false,
                        stroke_width: px_width(width, s),
                    };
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
            Shape::Circle => {
                // A ring of the background colour keeps markers readable on lines.
                let ring = (r + 1.5 * s).round() as u32;
                self.root
                    .draw(&Circle::new(ic, ring, halo.filled()))
                    .map_err(backend_err)?;
                if let Some(f) = fill {
                    self.root
                        .draw(&Circle::new(ic, r.round().max(1.0) as u32, f.filled()))
                        .map_err(backend_err)?;
                }
                if stroke.is_some() {
                    self.root
                        .draw(&Circle::new(ic, r.round().max(1.0) as u32, outline))
                        .map_err(backend_err)?;
                }
                Ok(())
            }
            _ => {
                let poly = |r: f64| -> Vec<(i32, i32)> {
                    let pts: Vec<(f64, f64)> = match shape {
                        Shape::Diamond => vec![
                            (0.0, -r * 1.25),
                            (r * 1.25, 0.0),
                            (0.0, r * 1.25),
                            (-r * 1.25, 0.0),
                        ],
                        Shape::Square => vec![(-r, -r), (r, -r), (r, r), (-r, r)],
                        Shape::TriangleUp => {
                            vec![(0.0, -r * 1.2), (r * 1.1, r * 0.8), (-r * 1.1, r * 0.8)]
                        }
                        Shape::TriangleDown => {
                            vec![(0.0, r * 1.2), (r * 1.1, -r * 0.8), (-r * 1.1, -r * 0.8)]
                        }
                        Shape::Circle | Shape::Target => Vec::new(),
                    };
                    pts.into_iter()
                        .map(|(dx, dy)| ipt((c.0 + dx, c.1 + dy)))
                        .collect()
                };
                self.root
                    .draw(&Polygon::new(poly(r + 1.5 * s), halo.filled()))
                    .map_err(backend_err)?;
                if let Some(f) = fill {
                    self.root
                        .draw(&Polygon::new(poly(r), f.filled()))
                        .map_err(backend_err)?;
                }
                if stroke.is_some() {
                    let mut p = poly(r);
                    if let Some(&first) = p.first() {
                        p.push(first);
                    }
                    self.root
                        .draw(&PathElement::new(p, outline))
                        .map_err(backend_err)?;
                }
                Ok(())
            }
        }
    }

    fn swatch(
        &self,
        sw: &Swatch,
        (x, y): (f64, f64),
        s: f64,
        dimmed: bool,
        theme: &Theme,
    ) -> DrawResult<()> {
        let a = if dimmed { 0.35 } else { 1.0 };
        let (x0, x1) = (x, x + SWATCH_W * s);
        match *sw {
            Swatch::Line { color, width, dash } => {
                let st = ShapeStyle {
                    color: color.mix(a),
                    filled: false,
                    stroke_width: px_width(width, s),
                };
                self.polyline(&[(x0, y), (x1, y)], st, dash)
            }
            Swatch::Halo { color, core } => {
                let wide = ShapeStyle {
                    color: color.mix(theme.negative_alpha * a),
                    filled: false,
                    stroke_width: px_width(HALO_WIDTH, s),
                };
                self.polyline(&[(x0, y), (x1, y)], wide, Dash::Solid)?;
                let thin = ShapeStyle {
                    color: core.mix(a),
                    filled: false,
                    stroke_width: px_width(1.6, s),
                };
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

/// Width of the negative-stiffness highlight \[CSS px\].
pub const HALO_WIDTH: f64 = 7.0;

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
fn dashes(pts: &[(f64, f64)], on: f64, off: f64) -> Vec<Vec<(f64, f64)>> {
    let mut out: Vec<Vec<(f64, f64)>> = Vec::new();
    let mut cur: Vec<(f64, f64)> = Vec::new();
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::axis::AxisScale;

    fn layout() -> Layout {
        Layout {
            plot: PixelRect {
                left: 0,
                top: 0,
                right: 100,
                bottom: 100,
            },
            x: AxisRange::new("x", 0.0, 10.0, AxisScale::Linear).unwrap(),
            y: AxisRange::new("y", 0.0, 10.0, AxisScale::Linear).unwrap(),
        }
    }

    #[test]
    fn clipping_cuts_at_the_frame_and_breaks_on_non_finite() {
        let l = layout();
        let runs = clip_polyline(
            &l,
            &[
                (5.0, 5.0),
                (5.0, 20.0),
                (6.0, 20.0),
                (6.0, 5.0),
                (f64::INFINITY, 1.0),
                (7.0, 5.0),
                (8.0, 5.0),
            ],
        );
        assert_eq!(runs.len(), 3, "{runs:?}");
        assert_eq!(runs[0], vec![(50.0, 50.0), (50.0, 0.0)]);
        assert_eq!(runs[1], vec![(60.0, 0.0), (60.0, 50.0)]);
        assert_eq!(runs[2], vec![(70.0, 50.0), (80.0, 50.0)]);
        // Huge values clip to the frame instead of overflowing.
        let runs = clip_polyline(&l, &[(5.0, 5.0), (5.0, 1e300)]);
        assert_eq!(runs, vec![vec![(50.0, 50.0), (50.0, 0.0)]]);
    }

    #[test]
    fn dashes_alternate_and_cover_the_length() {
        let d = dashes(&[(0.0, 0.0), (25.0, 0.0)], 6.0, 4.0);
        // 0–6, 10–16, 20–25.
        assert_eq!(d.len(), 3, "{d:?}");
        assert_eq!(d[0], vec![(0.0, 0.0), (6.0, 0.0)]);
        assert_eq!(d[2].last(), Some(&(25.0, 0.0)));
    }
}
