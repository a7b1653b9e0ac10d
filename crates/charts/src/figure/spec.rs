//! The description of one chart: a [`Figure`] and its parts (axes, bands, lines,
//! reference lines, markers, notes, legend entries) and the [`Style`] it is drawn in.
//! Plain data: the layout, paint and pen files read it, it reads none of them.

use crate::axis::AxisRange;
use crate::theme::Theme;
use plotters::style::RGBColor;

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

impl RefLine {
    /// A horizontal line at y = `at`.
    pub fn horizontal(at: f64, color: RGBColor, alpha: f64, width: f64, dash: Dash) -> RefLine {
        RefLine {
            at,
            vertical: false,
            color,
            alpha,
            width,
            dash,
        }
    }

    /// A vertical line at x = `at`.
    pub fn vertical(at: f64, color: RGBColor, alpha: f64, width: f64, dash: Dash) -> RefLine {
        RefLine {
            vertical: true,
            ..RefLine::horizontal(at, color, alpha, width, dash)
        }
    }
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

impl LegendEntry {
    /// A marker `shape` filled with `fill` and outlined in `stroke` (no short text, not
    /// dimmed).
    pub fn marker(
        label: &str,
        shape: Shape,
        fill: Option<RGBColor>,
        stroke: Option<RGBColor>,
    ) -> LegendEntry {
        let swatch = Swatch::Marker {
            shape,
            fill,
            stroke,
        };
        LegendEntry::of(label, swatch)
    }

    /// A line of `color`, `width` \[CSS px\] and `dash` (no short text, not dimmed).
    pub fn line(label: &str, color: RGBColor, width: f64, dash: Dash) -> LegendEntry {
        LegendEntry::of(label, Swatch::Line { color, width, dash })
    }

    fn of(label: &str, swatch: Swatch) -> LegendEntry {
        LegendEntry {
            label: label.into(),
            short_label: None,
            swatch,
            dimmed: false,
        }
    }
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

/// Width of the negative-stiffness highlight \[CSS px\].
pub const HALO_WIDTH: f64 = 7.0;
