//! The schematic's colours: the pressure ramp (YlGnBu), readable text on a colour,
//! the hardware's greys.

use crate::pen::mix;
use plotters::style::RGBColor;

/// ColorBrewer YlGnBu (sequential, colour-blind safe): pale = ambient, dark blue = supply.
pub(crate) const RAMP: [(u8, u8, u8); 9] = [
    (255, 255, 217),
    (237, 248, 177),
    (199, 233, 180),
    (127, 205, 187),
    (65, 182, 196),
    (29, 145, 192),
    (34, 94, 168),
    (37, 52, 148),
    (8, 29, 88),
];

/// Colour of fraction `f` (0 = Pa, 1 = Ps) of the pressure ramp (clamped).
pub fn pressure_color(f: f64) -> RGBColor {
    let f = if f.is_finite() {
        f.clamp(0.0, 1.0)
    } else {
        0.0
    };
    let t = f * (RAMP.len() - 1) as f64;
    let i = (t.floor() as usize).min(RAMP.len() - 2);
    let w = t - i as f64;
    let (a, b) = (RAMP[i], RAMP[i + 1]);
    mix(RGBColor(a.0, a.1, a.2), RGBColor(b.0, b.1, b.2), w)
}

pub(crate) fn luminance(c: RGBColor) -> f64 {
    (0.299 * c.0 as f64 + 0.587 * c.1 as f64 + 0.114 * c.2 as f64) / 255.0
}

/// Black or white text, whichever reads on `bg`.
pub(crate) fn text_on(bg: RGBColor) -> RGBColor {
    if luminance(bg) > 0.55 {
        RGBColor(17, 24, 39)
    } else {
        RGBColor(255, 255, 255)
    }
}

/// Colours of the hardware.
pub(crate) struct Metal {
    pub(crate) body: RGBColor,
    pub(crate) edge: RGBColor,
    pub(crate) membrane: RGBColor,
    pub(crate) base: RGBColor,
    pub(crate) hatch: RGBColor,
    pub(crate) arrow: RGBColor,
    pub(crate) load: RGBColor,
}

impl Metal {
    pub(crate) fn new(dark: bool) -> Metal {
        if dark {
            Metal {
                body: RGBColor(71, 85, 105),
                edge: RGBColor(148, 163, 184),
                membrane: RGBColor(226, 232, 240),
                base: RGBColor(51, 65, 85),
                hatch: RGBColor(100, 116, 139),
                arrow: RGBColor(251, 146, 60),
                load: RGBColor(229, 231, 235),
            }
        } else {
            Metal {
                body: RGBColor(203, 213, 225),
                edge: RGBColor(71, 85, 105),
                membrane: RGBColor(30, 41, 59),
                base: RGBColor(226, 232, 240),
                hatch: RGBColor(148, 163, 184),
                arrow: RGBColor(194, 65, 12),
                load: RGBColor(30, 41, 59),
            }
        }
    }
}
