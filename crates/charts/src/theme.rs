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

/// Zone band colours (by-pass, regulation, saturation), the same in both themes.
const ZONES: [RGBColor; 3] = [
    RGBColor(96, 165, 250),
    RGBColor(52, 211, 153),
    RGBColor(251, 191, 36),
];

/// Colours from `0xRRGGBB` values.
const fn rgbs<const N: usize>(hex: [u32; N]) -> [RGBColor; N] {
    let mut out = [RGBColor(0, 0, 0); N];
    let mut i = 0;
    while i < N {
        let h = hex[i];
        out[i] = RGBColor((h >> 16) as u8, (h >> 8) as u8, h as u8);
        i += 1;
    }
    out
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
        zones: ZONES,
        zone_alpha: 0.10,
        palette: rgbs([
            0x0072b2, 0xe69f00, 0x009e73, 0xcc79a7, 0x56b4e9, 0x785ef0, 0x464646,
        ]),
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
        zones: ZONES,
        zone_alpha: 0.13,
        palette: rgbs([
            0x56a8e8, 0xf2b134, 0x34c38f, 0xe58fc3, 0x8cd3ff, 0xa78bfa, 0xc8c8c8,
        ]),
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hex_colours_split_into_red_green_blue() {
        assert_eq!(
            rgbs([0x0072b2, 0xff0001]),
            [RGBColor(0, 114, 178), RGBColor(255, 0, 1)]
        );
    }

    #[test]
    fn both_themes_share_the_zone_colours() {
        assert_eq!(Theme::LIGHT.zones, Theme::DARK.zones);
        assert_ne!(Theme::LIGHT.palette, Theme::DARK.palette);
    }
}
