//! The readout (P1, P0, x, h, Q, G2, G3) and the colour bar with its ticks and the
//! marks of P0 and P1.

use super::colors::pressure_color;
use super::frame::{Ctx, F_LABEL, F_SMALL};
use super::valve::Valve;
use crate::axis::{nice_step, num};
use crate::pen::{text_width, DrawResult, Look, LEFT_TOP, RIGHT_TOP};
use plotters::prelude::DrawingBackend;
use plotters::style::text_anchor::{HPos, VPos};

/// Where the colour bar is \[CSS px\].
#[derive(Debug, Clone, Copy)]
pub(crate) struct Bar {
    /// Top of the caption above the bar.
    pub(crate) y_cap: f64,
    /// The bar's box (l, t, r, b): Pa at the left edge, Ps at the right.
    pub(crate) rect: (f64, f64, f64, f64),
}

impl Bar {
    /// The colour bar under the main drawing of `c`.
    pub(crate) fn new<DB: DrawingBackend>(c: &Ctx<'_, DB>) -> Bar {
        let y_cap = c.main_bot + 6.0;
        let top = y_cap + F_SMALL * 1.4 + 12.0;
        Bar {
            y_cap,
            rect: (c.m + 4.0, top, c.w - c.m - 4.0, top + 9.0),
        }
    }

    /// The x \[CSS px\] of pressure `p` \[Pa\] on the bar (clamped to it).
    pub(crate) fn at<DB: DrawingBackend>(&self, c: &Ctx<'_, DB>, p: f64) -> f64 {
        let (l, _, r, _) = self.rect;
        l + (r - l) * c.frac(p).clamp(0.0, 1.0)
    }

    /// Draw the bar, its ticks and the marks of P0 and P1.
    pub(crate) fn draw<DB: DrawingBackend>(&self, c: &Ctx<'_, DB>) -> DrawResult<()> {
        bar_scale(c, self)?;
        bar_ticks(c, self)?;
        bar_marks(c, self)
    }
}

pub(crate) fn readout<DB: DrawingBackend>(c: &Ctx<'_, DB>, v: &Valve) -> DrawResult<()> {
    let pen = &c.pen;
    let (main_top, upper_bot) = (c.main_top, c.upper_bot);
    // ------------------------------------------------------------------ readout
    let n = f64::from(c.sc.orifices);
    let rows: Vec<(&str, String)> = vec![
        ("P1", format!("{} MPa", num(c.sc.p1 * 1e-6, 4))),
        ("P0", format!("{} MPa", num(c.sc.p0 * 1e-6, 4))),
        (
            "x",
            format!(
                "{} µm{}",
                num(c.sc.x * 1e6, 2),
                if c.sc.x <= c.sc.xbp * (1.0 + 1e-9) {
                    " by-pass"
                } else {
                    ""
                }
            ),
        ),
        ("h", format!("{} µm", num(c.sc.h * 1e6, 2))),
        ("Q = G1", format!("{} Nl/min", num(c.nl(c.sc.g1), 3))),
        (
            "G2",
            format!("{} Nl/min ×{}", num(c.nl(c.sc.g2), 3), num(n, 0)),
        ),
        ("G3", format!("{} Nl/min", num(c.nl(c.sc.g3), 3))),
    ];
    let rx = v.pipe.0 + v.pipe_w / 2.0 + 14.0;
    let name_w = rows
        .iter()
        .map(|r| text_width(r.0, F_LABEL))
        .fold(0.0, f64::max);
    let row_h = ((upper_bot - main_top - 8.0) / rows.len() as f64).min(F_LABEL * 1.55);
    let mut ry = main_top + 6.0;
    for (name, value) in &rows {
        pen.label(
            name,
            (rx + name_w, ry),
            Look::new(F_LABEL, true, c.theme.text, RIGHT_TOP),
        )?;
        pen.label(
            value,
            (rx + name_w + 8.0, ry),
            Look::new(F_LABEL, false, c.theme.text, LEFT_TOP),
        )?;
        ry += row_h;
    }

    Ok(())
}

fn bar_scale<DB: DrawingBackend>(c: &Ctx<'_, DB>, bar: &Bar) -> DrawResult<()> {
    let pen = &c.pen;
    let (l, t, r, b) = bar.rect;
    // ------------------------------------------------------------------ colour bar
    pen.label(
        "pressure (absolute) [MPa]",
        (l, bar.y_cap),
        Look::new(F_SMALL, false, c.theme.muted, LEFT_TOP),
    )?;
    let cells = 120;
    for i in 0..cells {
        let u0 = l + (r - l) * i as f64 / cells as f64;
        let u1 = l + (r - l) * (i + 1) as f64 / cells as f64;
        pen.block(
            u0,
            t,
            u1 + 0.6,
            b,
            pressure_color((i as f64 + 0.5) / cells as f64),
        )?;
    }
    pen.frame(l, t, r, b, c.metal.edge, 0.8)?;
    Ok(())
}

fn bar_ticks<DB: DrawingBackend>(c: &Ctx<'_, DB>, bar: &Bar) -> DrawResult<()> {
    let pen = &c.pen;
    let (l, _, r, b) = bar.rect;
    // Ticks: Pa, Ps and round values between.
    let (lo, hi) = (c.sc.pa * 1e-6, c.sc.ps * 1e-6);
    let step = nice_step(hi - lo, if c.narrow { 3 } else { 6 });
    let mut ticks: Vec<(f64, String)> = vec![
        (c.sc.pa, format!("{} Pa", num(lo, 3))),
        (c.sc.ps, format!("{} Ps", num(hi, 3))),
    ];
    // Round ticks clear of the end labels.
    let clear_lo = l + text_width(&ticks[0].1, F_SMALL) + 14.0;
    let clear_hi = r - text_width(&ticks[1].1, F_SMALL) - 14.0;
    let mut v = (lo / step).floor() * step + step;
    while v < hi {
        let x = bar.at(c, v * 1e6);
        if x > clear_lo && x < clear_hi {
            ticks.push((v * 1e6, num(v, 2)));
        }
        v += step;
    }
    for (p, label) in &ticks {
        let x = bar.at(c, *p);
        pen.stroke(&[(x, b), (x, b + 3.0)], c.metal.edge, 1.0)?;
        let hpos = if (*p - c.sc.pa).abs() < 1e-9 {
            HPos::Left
        } else if (*p - c.sc.ps).abs() < 1e-9 {
            HPos::Right
        } else {
            HPos::Center
        };
        let x = match hpos {
            HPos::Left => l,
            HPos::Right => r,
            _ => x,
        };
        pen.label(
            label,
            (x, b + 4.0),
            Look::new(F_SMALL, false, c.theme.text, (hpos, VPos::Top)),
        )?;
    }
    Ok(())
}

fn bar_marks<DB: DrawingBackend>(c: &Ctx<'_, DB>, bar: &Bar) -> DrawResult<()> {
    let pen = &c.pen;
    let (_, t, r, _) = bar.rect;
    // Where P0 and P1 sit on the scale; when they are close, P0's label goes left.
    let (x0p, x1p) = (bar.at(c, c.sc.p0), bar.at(c, c.sc.p1));
    let close = (x1p - x0p).abs() < text_width("P0", F_SMALL) + 14.0;
    for (name, x, left) in [
        ("P0", x0p, close && x0p <= x1p),
        ("P1", x1p, close && x1p < x0p),
    ] {
        pen.fill(
            &[(x - 4.5, t - 8.0), (x + 4.5, t - 8.0), (x, t - 1.0)],
            c.theme.text,
        )?;
        // Off the scale (a squeezed film can exceed Ps): say so, and keep it inside.
        let p = if name == "P0" { c.sc.p0 } else { c.sc.p1 };
        let label = if p > c.sc.ps {
            format!("{name} > Ps")
        } else if p < c.sc.pa {
            format!("{name} < Pa")
        } else {
            name.to_string()
        };
        let tw = text_width(&label, F_SMALL);
        let (tx, hpos) = if left || x + 6.0 + tw > r {
            (x - 6.0, HPos::Right)
        } else {
            (x + 6.0, HPos::Left)
        };
        pen.label(
            &label,
            (tx, t - 5.0),
            Look::new(F_SMALL, true, c.theme.text, (hpos, VPos::Center)),
        )?;
    }
    Ok(())
}
