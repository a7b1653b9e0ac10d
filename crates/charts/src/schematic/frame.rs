//! What every part of the schematic shares: the drawing context ([`Ctx`]: pen,
//! scene, colours, the sections of the area), the font sizes, the flow arrows and the
//! round exaggeration factors.

use super::colors::{pressure_color, Metal};
use super::SchematicScene;
use crate::axis::num;
use crate::pen::{backend_err, text_width, DrawResult, Look, Pen, LEFT_TOP};
use crate::theme::Theme;
use plotters::prelude::DrawingBackend;
use plotters::style::RGBColor;

/// The largest round factor (1, 1.5, 2, 2.5, 3, 4, 5, 6, 8 × 10ⁿ) not above `v`; 1 for
/// anything not positive and finite.
pub(crate) fn nice_floor(v: f64) -> f64 {
    if !(v > 0.0 && v.is_finite()) {
        return 1.0;
    }
    let mag = 10f64.powf(v.log10().floor());
    let m = v / mag;
    let n = [8.0, 6.0, 5.0, 4.0, 3.0, 2.5, 2.0, 1.5]
        .into_iter()
        .find(|&c| m >= c * (1.0 - 1e-12))
        .unwrap_or(1.0);
    n * mag
}

/// A factor for a label: "×80", "×2.5".
pub(crate) fn factor_text(f: f64) -> String {
    if f >= 10.0 || f.fract() == 0.0 {
        format!("×{}", num(f, 0))
    } else {
        format!("×{f}")
    }
}

/// Font sizes \[CSS px\].
pub(crate) const F_TITLE: f64 = 13.0;
pub(crate) const F_LABEL: f64 = 11.0;
pub(crate) const F_SMALL: f64 = 9.5;
/// Largest arrow thickness \[CSS px\].
pub(crate) const ARROW_MAX: f64 = 11.0;

/// The drawing context: pen and scene, colours, and the sections of the area
/// \[CSS px\]: the main drawing between `main_top` and `main_bot` (valve above
/// `upper_bot`, pad below `lower_top`), the colour bar under it.
pub(crate) struct Ctx<'a, DB: DrawingBackend> {
    pub(crate) pen: Pen<'a, DB>,
    pub(crate) sc: &'a SchematicScene,
    pub(crate) theme: Theme,
    pub(crate) metal: Metal,
    pub(crate) w: f64,
    /// Margin.
    pub(crate) m: f64,
    pub(crate) narrow: bool,
    pub(crate) main_top: f64,
    pub(crate) main_bot: f64,
    pub(crate) upper_bot: f64,
    pub(crate) lower_top: f64,
    /// The mass flow drawn with the full arrow thickness \[kg/s\].
    pub(crate) g_ref: f64,
}

impl<'a, DB: DrawingBackend> Ctx<'a, DB> {
    /// Clear the area, draw the title and split the area into its sections.
    pub(crate) fn new(
        pen: Pen<'a, DB>,
        sc: &'a SchematicScene,
        w: f64,
        h: f64,
    ) -> DrawResult<Self> {
        let theme = Theme::new(sc.dark);
        pen.root.fill(&theme.background).map_err(backend_err)?;
        let m = 10.0;
        let mut top = m;
        if sc.title {
            let long = "Valve and pad: schematic section (pressures as colour, flows as arrows)";
            let short = "Valve and pad (schematic)";
            let t = if text_width(long, F_TITLE) <= w - 2.0 * m {
                long
            } else {
                short
            };
            pen.label(t, (m, m), Look::new(F_TITLE, true, theme.text, LEFT_TOP))?;
            top += F_TITLE * 1.6;
        }
        let bar_zone = 58.0;
        let main_top = top + 2.0;
        let main_bot = h - m - bar_zone;
        let main_h = main_bot - main_top;
        let upper_bot = main_top + 0.48 * main_h;
        // Arrow thickness per unit mass flow.
        let g_ref = sc.flow_ref.unwrap_or_else(|| {
            sc.g1
                .abs()
                .max(sc.g2.abs() * f64::from(sc.orifices.max(1)))
                .max(sc.g3.abs())
        });
        Ok(Ctx {
            pen,
            sc,
            theme,
            metal: Metal::new(sc.dark),
            w,
            m,
            narrow: w < 520.0,
            main_top,
            main_bot,
            upper_bot,
            lower_top: upper_bot,
            g_ref,
        })
    }

    /// Fraction of pressure `p` on the scale from Pa (0) to Ps (1).
    pub(crate) fn frac(&self, p: f64) -> f64 {
        (p - self.sc.pa) / (self.sc.ps - self.sc.pa)
    }

    /// The colour of pressure `p` \[Pa\].
    pub(crate) fn col(&self, p: f64) -> RGBColor {
        pressure_color(self.frac(p))
    }

    /// Arrow thickness \[CSS px\] of mass flow `g` (0: no arrow).
    pub(crate) fn thick(&self, g: f64) -> f64 {
        if self.g_ref > 0.0 && g.abs() > 0.0 {
            (ARROW_MAX * g.abs() / self.g_ref).clamp(1.2, 1.6 * ARROW_MAX)
        } else {
            0.0
        }
    }

    /// A flow arrow from `a` to `b` for mass flow `g` (reversed when g < 0).
    pub(crate) fn flow_arrow(&self, a: (f64, f64), b: (f64, f64), g: f64) -> DrawResult<()> {
        let t = self.thick(g);
        if t <= 0.0 {
            return Ok(());
        }
        if g < 0.0 {
            self.pen.arrow(b, a, t, self.metal.arrow)
        } else {
            self.pen.arrow(a, b, t, self.metal.arrow)
        }
    }

    /// Mass flow `g` \[kg/s\] in Nl/min.
    pub(crate) fn nl(&self, g: f64) -> f64 {
        g * self.sc.nl_min_per_kg_s
    }
}
