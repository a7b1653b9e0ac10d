//! Colours of the charts: a light and a dark theme, and the series palette. The
//! palette is colour-blind safe (Okabe–Ito based) and leaves out red, which is
//! reserved for negative-stiffness stretches.

use plotters::style::RGBColor;

/// The colours one chart is drawn with.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Theme {
    /// Whether this is the dark theme.
    pub dark: bool,
    /// Background of the whole drawing area.
    pub background: RGBColor,
    /// Main text (tick labels, axis labels, legend).
    pub text: RGBColor,
    /// Secondary text (zone labels, dimmed legend entries).
    pub muted: RGBColor,
    /// Grid lines.
    pub grid: RGBColor,
    /// Axis frame and tick marks.
    pub axis: RGBColor,
    /// The passive pad's curve.
    pub passive: RGBColor,
    /// Negative-stiffness (overcompensation) stretches.
    pub negative: RGBColor,
    /// Opacity of the negative-stiffness highlight.
    pub negative_alpha: f64,
    /// Fold (infinite stiffness) markers.
    pub fold: RGBColor,
    /// The hovered point marker (and the moving dot of the step charts' clock).
    pub marker: RGBColor,
    /// The operating point (ring with crosshair).
    pub operating: RGBColor,
    /// Dynamically unstable stretches of a curve, outcome warnings.
    pub unstable: RGBColor,
    /// Zone bands: by-pass, regulation, saturation.
    pub zones: [RGBColor; 3],
    /// Opacity of the zone bands.
    pub zone_alpha: f64,
    /// Series colours, indexed by [`crate::Series::color`] (cycled).
    pub palette: [RGBColor; 7],
}

impl Theme {
    /// The light theme (white background).
    pub const LIGHT: Theme = Theme {
        dark: false,
        background: RGBColor(255, 255, 255),
        text: RGBColor(33, 37, 41),
        muted: RGBColor(108, 117, 125),
        grid: RGBColor(226, 230, 234),
        axis: RGBColor(73, 80, 87),
        passive: RGBColor(120, 124, 130),
        negative: RGBColor(220, 38, 38),
        negative_alpha: 0.42,
        fold: RGBColor(17, 24, 39),
        marker: RGBColor(17, 24, 39),
        operating: RGBColor(17, 24, 39),
        unstable: RGBColor(153, 27, 27),
        zones: [
            RGBColor(96, 165, 250),
            RGBColor(52, 211, 153),
            RGBColor(251, 191, 36),
        ],
        zone_alpha: 0.10,
        palette: [
            RGBColor(0, 114, 178),
            RGBColor(230, 159, 0),
            RGBColor(0, 158, 115),
            RGBColor(204, 121, 167),
            RGBColor(86, 180, 233),
            RGBColor(120, 94, 240),
            RGBColor(70, 70, 70),
        ],
    };

    /// The dark theme (near-black background, brighter lines).
    pub const DARK: Theme = Theme {
        dark: true,
        background: RGBColor(17, 24, 39),
        text: RGBColor(229, 231, 235),
        muted: RGBColor(156, 163, 175),
        grid: RGBColor(45, 55, 72),
        axis: RGBColor(156, 163, 175),
        passive: RGBColor(148, 155, 165),
        negative: RGBColor(248, 113, 113),
        negative_alpha: 0.6,
        fold: RGBColor(243, 244, 246),
        marker: RGBColor(250, 250, 250),
        operating: RGBColor(250, 250, 250),
        unstable: RGBColor(254, 178, 178),
        zones: [
            RGBColor(96, 165, 250),
            RGBColor(52, 211, 153),
            RGBColor(251, 191, 36),
        ],
        zone_alpha: 0.13,
        palette: [
            RGBColor(86, 168, 232),
            RGBColor(242, 177, 52),
            RGBColor(52, 195, 143),
            RGBColor(229, 143, 195),
            RGBColor(140, 211, 255),
            RGBColor(167, 139, 250),
            RGBColor(200, 200, 200),
        ],
    };

    /// The light or the dark theme.
    pub fn new(dark: bool) -> Theme {
        if dark {
            Theme::DARK
        } else {
            Theme::LIGHT
        }
    }

    /// Colour of palette index `i` (cycled, so any index is valid).
    pub fn series(&self, i: usize) -> RGBColor {
        self.palette[i % self.palette.len()]
    }
}
