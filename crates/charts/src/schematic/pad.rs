//! The pad's section: the film coloured by its pressure profile, the hatched base,
//! the pad body with manifold, bores and grooves, the pipe from the valve, the flows
//! G2 and G3, the gap dimension (h exaggerated by a round factor), the load arrows and
//! the foot line with the scales.

use super::colors::text_on;
use super::frame::{factor_text, nice_floor, Ctx, F_LABEL, F_SMALL};
use super::valve::Valve;
use crate::axis::num;
use crate::pen::{
    text_width, DrawResult, Look, CENTER_TOP, LEFT_BOTTOM, LEFT_CENTER, LEFT_TOP, RIGHT_BOTTOM,
    RIGHT_TOP,
};
use plotters::prelude::DrawingBackend;

/// Where the pad's parts are \[CSS px\], and its gap scale.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Pad {
    pub(crate) y_base: f64,
    pub(crate) base_h: f64,
    /// The pad's left and right ends.
    pub(crate) ends: (f64, f64),
    pub(crate) plen: f64,
    pub(crate) pcx: f64,
    pub(crate) gap_factor: f64,
    pub(crate) gap_clipped: bool,
    /// The gap as drawn (clipped to its room) \[CSS px\].
    pub(crate) gap_px: f64,
    pub(crate) pad_h: f64,
    pub(crate) y_pb: f64,
    pub(crate) y_pt: f64,
    pub(crate) half_a: f64,
    pub(crate) bx0: f64,
    pub(crate) bx1: f64,
    pub(crate) bore: f64,
    pub(crate) y_man: f64,
    pub(crate) man_h: f64,
    pub(crate) xs_or: [f64; 2],
    pub(crate) neck: f64,
    /// The groove's notch at each orifice: width and depth.
    pub(crate) notch: (f64, f64),
}

impl Pad {
    /// The pad's geometry in the lower section of `c`.
    pub(crate) fn new<DB: DrawingBackend>(c: &Ctx<'_, DB>) -> Pad {
        let (w, m) = (c.w, c.m);
        let lower_bot = c.main_bot;
        let lz = lower_bot - c.lower_top;
        let foot = 16.0;
        let base_h = 12.0;
        let y_base = lower_bot - foot - base_h;
        let px0 = m + 34.0;
        let px1 = w - m - 34.0;
        let plen = px1 - px0;
        let pcx = (px0 + px1) / 2.0;
        let pad_scale = plen / c.sc.pad_length; // px per m along the pad
        let gap_room = (0.2 * lz).clamp(14.0, 50.0);
        let gap_factor = nice_floor(gap_room / (c.sc.h_max * pad_scale));
        let kh = gap_factor * pad_scale;
        let gap_px_raw = c.sc.h * kh;
        let gap_px = gap_px_raw.min(gap_room * 1.15);
        let pad_h = (0.4 * lz).clamp(34.0, 80.0);
        let y_pb = y_base - gap_px;
        let y_pt = y_pb - pad_h;
        let half_a = c.sc.groove_length / 2.0 * pad_scale;
        Pad {
            y_base,
            base_h,
            ends: (px0, px1),
            plen,
            pcx,
            gap_factor,
            gap_clipped: gap_px_raw > gap_room * 1.15,
            gap_px,
            pad_h,
            y_pb,
            y_pt,
            half_a,
            bx0: px0 - 26.0,
            bx1: px1 + 26.0,
            bore: (c.sc.orifice_diameter * pad_scale).clamp(4.0, 10.0),
            y_man: y_pt + 0.32 * pad_h,
            man_h: 7.0,
            xs_or: [pcx - half_a, pcx + half_a],
            neck: 5.0,
            notch: (12.0, 5.0_f64.min(pad_h * 0.15)),
        }
    }

    /// Where an orifice's bore meets its restriction (the neck above the notch).
    pub(crate) fn y_orifice(&self) -> f64 {
        self.y_pb - self.neck - self.notch.1
    }

    /// Draw the pad (and the pipe from valve `v` into it).
    pub(crate) fn draw<DB: DrawingBackend>(&self, c: &Ctx<'_, DB>, v: &Valve) -> DrawResult<()> {
        pad_film(c, self)?;
        pad_base(c, self)?;
        pad_body(c, self)?;
        pad_pipe(c, v, self)?;
        pad_flows(c, self)?;
        pad_gap(c, self)?;
        pad_labels(c, self)?;
        pad_load(c, self)?;
        pad_foot(c, self)
    }
}

fn pad_film<DB: DrawingBackend>(c: &Ctx<'_, DB>, p: &Pad) -> DrawResult<()> {
    let (px0, _) = p.ends;
    let pen = &c.pen;
    // Film: the pressure profile along the section: P0 inside ±a/2, linear to Pa at
    // the pad's ends (eq 13's distribution), P2 in the grooves at the orifices.
    let strips = 96;
    for i in 0..strips {
        let u0 = px0 + p.plen * i as f64 / strips as f64;
        let u1 = px0 + p.plen * (i + 1) as f64 / strips as f64;
        let d = ((u0 + u1) / 2.0 - p.pcx).abs();
        let film = if d <= p.half_a {
            c.sc.p0
        } else {
            let f = ((d - p.half_a) / (p.plen / 2.0 - p.half_a)).clamp(0.0, 1.0);
            c.sc.p0 + (c.sc.pa - c.sc.p0) * f
        };
        pen.block(
            u0,
            p.y_pb,
            u1 + 0.6,
            p.y_base.max(p.y_pb + 1.0),
            c.col(film),
        )?;
    }
    Ok(())
}

fn pad_base<DB: DrawingBackend>(c: &Ctx<'_, DB>, p: &Pad) -> DrawResult<()> {
    let pen = &c.pen;
    // Base (guideway), hatched.
    pen.block(p.bx0, p.y_base, p.bx1, p.y_base + p.base_h, c.metal.base)?;
    let mut hx = p.bx0;
    while hx < p.bx1 {
        pen.stroke(
            &[
                (hx, p.y_base + p.base_h),
                ((hx + p.base_h).min(p.bx1), p.y_base),
            ],
            c.metal.hatch,
            0.8,
        )?;
        hx += 7.0;
    }
    pen.stroke(&[(p.bx0, p.y_base), (p.bx1, p.y_base)], c.metal.edge, 1.2)?;

    Ok(())
}

fn pad_body<DB: DrawingBackend>(c: &Ctx<'_, DB>, p: &Pad) -> DrawResult<()> {
    let (px0, px1) = p.ends;
    let (notch_w, notch_d) = p.notch;
    let pen = &c.pen;
    // Pad body with manifold, orifice bores and groove notches.
    pen.block(px0, p.y_pt, px1, p.y_pb, c.metal.body)?;
    pen.block(
        p.xs_or[0] - p.bore / 2.0,
        p.y_man - p.man_h / 2.0,
        p.xs_or[1] + p.bore / 2.0,
        p.y_man + p.man_h / 2.0,
        c.col(c.sc.p1),
    )?;
    for &xo in &p.xs_or {
        pen.block(
            xo - p.bore / 2.0,
            p.y_man,
            xo + p.bore / 2.0,
            p.y_orifice(),
            c.col(c.sc.p1),
        )?;
        // The orifice: a short c.narrow restriction into the groove.
        pen.block(
            xo - p.bore * 0.22,
            p.y_orifice() - 0.5,
            xo + p.bore * 0.22,
            p.y_pb - notch_d + 0.5,
            c.col(c.sc.p2),
        )?;
        pen.fill(
            &[
                (xo - notch_w / 2.0, p.y_pb),
                (xo + notch_w / 2.0, p.y_pb),
                (xo, p.y_pb - notch_d - 0.5),
            ],
            c.col(c.sc.p2),
        )?;
    }
    pen.frame(px0, p.y_pt, px1, p.y_pb, c.metal.edge, 1.2)?;

    Ok(())
}

fn pad_pipe<DB: DrawingBackend>(c: &Ctx<'_, DB>, v: &Valve, p: &Pad) -> DrawResult<()> {
    let pen = &c.pen;
    let (vx1, (pipe_x, y_pipe)) = (v.body.2, v.pipe);
    // Pipe from the valve down into the manifold.
    pen.block(
        vx1 - 1.0,
        y_pipe - v.pipe_w / 2.0,
        pipe_x + v.pipe_w / 2.0,
        y_pipe + v.pipe_w / 2.0,
        c.col(c.sc.p1),
    )?;
    pen.block(
        pipe_x - v.pipe_w / 2.0,
        y_pipe - v.pipe_w / 2.0,
        pipe_x + v.pipe_w / 2.0,
        p.y_man,
        c.col(c.sc.p1),
    )?;
    pen.stroke(
        &[
            (vx1, y_pipe - v.pipe_w / 2.0),
            (pipe_x + v.pipe_w / 2.0, y_pipe - v.pipe_w / 2.0),
            (pipe_x + v.pipe_w / 2.0, p.y_pt),
        ],
        c.metal.edge,
        1.0,
    )?;
    pen.stroke(
        &[
            (vx1, y_pipe + v.pipe_w / 2.0),
            (pipe_x - v.pipe_w / 2.0, y_pipe + v.pipe_w / 2.0),
            (pipe_x - v.pipe_w / 2.0, p.y_pt),
        ],
        c.metal.edge,
        1.0,
    )?;

    Ok(())
}

fn pad_flows<DB: DrawingBackend>(c: &Ctx<'_, DB>, p: &Pad) -> DrawResult<()> {
    let (px0, px1) = p.ends;
    let pen = &c.pen;
    // G2 beside each p.bore, G3 out of both ends of the film (half of G3 each).
    let g2_len = (p.y_orifice() - 2.0 - (p.y_man + p.man_h / 2.0 + 2.0)).max(6.0);
    for &xo in &p.xs_or {
        let ax = if xo < p.pcx {
            xo + p.bore / 2.0 + 4.0 + c.thick(c.sc.g2) / 2.0
        } else {
            xo - p.bore / 2.0 - 4.0 - c.thick(c.sc.g2) / 2.0
        };
        let ay = p.y_man + p.man_h / 2.0 + 2.0;
        c.flow_arrow((ax, ay), (ax, ay + g2_len), c.sc.g2)?;
    }
    pen.label(
        "G2",
        (
            p.xs_or[0] + p.bore / 2.0 + 6.0 + c.thick(c.sc.g2),
            p.y_man + p.man_h / 2.0 + 2.0,
        ),
        Look::new(F_LABEL, true, c.metal.arrow, LEFT_TOP),
    )?;
    let y_film = (p.y_pb + p.y_base) / 2.0;
    let g3_each = c.sc.g3 / 2.0;
    c.flow_arrow((px0 + 2.0, y_film), (px0 - 30.0, y_film), g3_each)?;
    c.flow_arrow((px1 - 2.0, y_film), (px1 + 30.0, y_film), g3_each)?;
    let t3 = c.thick(g3_each);
    pen.label(
        "G3/2",
        (px1 + 4.0, y_film - t3 / 2.0 - 3.0),
        Look::new(F_LABEL, true, c.metal.arrow, LEFT_BOTTOM),
    )?;
    pen.label(
        "Pa",
        (px0 - 28.0, y_film - t3 / 2.0 - 3.0),
        Look::new(F_LABEL, true, c.theme.text, LEFT_BOTTOM),
    )?;

    Ok(())
}

fn pad_gap<DB: DrawingBackend>(c: &Ctx<'_, DB>, p: &Pad) -> DrawResult<()> {
    let (gap_px, y_film) = (p.gap_px, (p.y_pb + p.y_base) / 2.0);
    let theme = &c.theme;
    let pen = &c.pen;
    // Gap dimension h at the pad centre, with P0 beside it.
    let dim = p.pcx + 16.0;
    let film_c = text_on(c.col(c.sc.p0));
    if gap_px >= 3.0 {
        pen.stroke(&[(dim, p.y_pb), (dim, p.y_base)], film_c, 1.0)?;
        for yy in [p.y_pb, p.y_base] {
            pen.stroke(&[(dim - 3.0, yy), (dim + 3.0, yy)], film_c, 1.0)?;
        }
    }
    if gap_px >= 11.0 {
        let bg = c.col(c.sc.p0);
        pen.label(
            "h",
            (dim + 5.0, y_film),
            Look::new(F_SMALL, true, text_on(bg), LEFT_CENTER),
        )?;
        pen.label(
            "P0",
            (p.pcx - 40.0, y_film),
            Look::new(F_SMALL, true, text_on(bg), LEFT_CENTER),
        )?;
    }
    if c.sc.h_contact > 0.0 && c.sc.h <= c.sc.h_contact * (1.0 + 1e-9) {
        let msg = "touchdown: the pad sits on the guideway";
        let (tx, tw) = (p.pcx - p.plen * 0.25, text_width(msg, F_SMALL) * 1.08);
        pen.block(
            tx - tw / 2.0 - 3.0,
            p.y_base + 0.5,
            tx + tw / 2.0 + 3.0,
            p.y_base + p.base_h - 0.5,
            theme.background,
        )?;
        pen.label(
            msg,
            (tx, p.y_base + 1.5),
            Look::new(F_SMALL, true, theme.unstable, CENTER_TOP),
        )?;
    }
    if p.gap_clipped {
        pen.label(
            "h off scale ↑",
            (dim + 16.0, p.y_pt - 2.0),
            Look::new(F_SMALL, true, theme.unstable, LEFT_BOTTOM),
        )?;
    }
    Ok(())
}

fn pad_labels<DB: DrawingBackend>(c: &Ctx<'_, DB>, p: &Pad) -> DrawResult<()> {
    let (px0, _) = p.ends;
    let pen = &c.pen;
    // Labels on the pad body.
    if p.pad_h > 40.0 {
        pen.label(
            if c.narrow {
                "pad"
            } else {
                "pad (section through 2 of the orifices)"
            },
            (px0 + 6.0, p.y_pt + 3.0),
            Look::new(F_SMALL, false, text_on(c.metal.body), LEFT_TOP),
        )?;
        pen.label(
            "orifice",
            (
                p.xs_or[1] - p.bore / 2.0 - 8.0 - c.thick(c.sc.g2),
                p.y_orifice() - 1.0,
            ),
            Look::new(F_SMALL, false, text_on(c.metal.body), RIGHT_BOTTOM),
        )?;
    }

    Ok(())
}

fn pad_load<DB: DrawingBackend>(c: &Ctx<'_, DB>, p: &Pad) -> DrawResult<()> {
    let pen = &c.pen;
    let lower_top = c.lower_top;
    // Load: two arrows pressing the pad down.
    let f_len = (p.y_pt - lower_top - 6.0).clamp(10.0, 30.0);
    for xf in [p.pcx - p.plen * 0.3, p.pcx + p.plen * 0.3] {
        pen.arrow(
            (xf, p.y_pt - 2.0 - f_len),
            (xf, p.y_pt - 2.0),
            3.0,
            c.metal.load,
        )?;
    }
    pen.label(
        &format!("F = {} N", num(c.sc.load, 0)),
        (p.pcx + p.plen * 0.3 + 8.0, p.y_pt - 2.0 - f_len / 2.0),
        Look::new(F_LABEL, true, c.theme.text, LEFT_CENTER),
    )?;

    Ok(())
}

fn pad_foot<DB: DrawingBackend>(c: &Ctx<'_, DB>, p: &Pad) -> DrawResult<()> {
    let pen = &c.pen;
    let (w, m) = (c.w, c.m);
    // Foot: the scales.
    let gap_note = format!(
        "gap h {} (pad length {} mm to scale)",
        factor_text(p.gap_factor),
        num(c.sc.pad_length * 1e3, 0)
    );
    let gap_short = format!("gap h {}", factor_text(p.gap_factor));
    let or_note = format!("{} orifices, 2 in this section", c.sc.orifices);
    let or_short = format!("{} orifices (2 shown)", c.sc.orifices);
    let y_foot = p.y_base + p.base_h + 3.0;
    let full = text_width(&gap_note, F_SMALL) + text_width(&or_note, F_SMALL) + 20.0 <= w - 2.0 * m;
    let (gn, on) = if full {
        (gap_note.as_str(), or_note.as_str())
    } else {
        (gap_short.as_str(), or_short.as_str())
    };
    pen.label(
        gn,
        (p.bx0, y_foot),
        Look::new(F_SMALL, false, c.theme.muted, LEFT_TOP),
    )?;
    pen.label(
        on,
        (p.bx1, y_foot),
        Look::new(F_SMALL, false, c.theme.muted, RIGHT_TOP),
    )?;

    Ok(())
}
