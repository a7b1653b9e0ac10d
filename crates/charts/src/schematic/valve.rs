//! The valve's section: body, cap, chamber at P1, nozzle, membrane (x exaggerated by a
//! round factor) with its x dimension, labels, and the supply inlet with G1.

use super::colors::text_on;
use super::frame::{factor_text, nice_floor, Ctx, F_LABEL, F_SMALL};
use crate::pen::{text_width, DrawResult, Look, LEFT_BOTTOM, LEFT_TOP};
use plotters::prelude::DrawingBackend;

/// Where the valve's parts are \[CSS px\], and its membrane scale.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Valve {
    /// The body (l, t, r, b).
    pub(crate) body: (f64, f64, f64, f64),
    pub(crate) cx0: f64,
    pub(crate) cx1: f64,
    pub(crate) cw: f64,
    pub(crate) cc: f64,
    pub(crate) y_ch0: f64,
    pub(crate) y_ch1: f64,
    pub(crate) y_floor: f64,
    pub(crate) inner_top: f64,
    pub(crate) membrane_factor: f64,
    pub(crate) y_tip: f64,
    pub(crate) y_rim: f64,
    pub(crate) y_mem: f64,
    pub(crate) nz_bore: f64,
    pub(crate) nz_out: f64,
    pub(crate) pipe_w: f64,
    /// The outlet pipe's bend (x, y): its centre line runs from the chamber across at
    /// y, then down at x into the pad.
    pub(crate) pipe: (f64, f64),
}

impl Valve {
    /// The valve's geometry in the upper section of `c`.
    pub(crate) fn new<DB: DrawingBackend>(c: &Ctx<'_, DB>) -> Valve {
        let (w, m) = (c.w, c.m);
        let pipe_x = (w / 2.0).round();
        let inlet = if c.narrow { 52.0 } else { 72.0 };
        let vx0 = m + inlet;
        let vx1 = (vx0 + 230.0).min(pipe_x - 22.0);
        let vy0 = c.main_top + 4.0;
        let vy1 = c.upper_bot - 6.0;
        let wall = 8.0;
        let cx0 = vx0 + wall;
        let cx1 = vx1 - wall;
        let cw = cx1 - cx0;
        let cc = (cx0 + cx1) / 2.0;
        let ch_band = 9.0; // supply channel height
        let y_ch1 = vy1 - wall * 0.7; // supply channel bottom
        let y_ch0 = y_ch1 - ch_band;
        let y_floor = y_ch0 - 7.0; // chamber floor
        let inner_top = vy0 + wall; // top of the cap cavity
                                    // Membrane travel: from min(x_n, 0) to x_max, in 70 % of the cap + chamber height.
        let x_lo = c.sc.xn.min(0.0);
        let x_hi = c.sc.x_max.max(c.sc.x).max(c.sc.xbp);
        let span_px = 0.7 * (y_floor - inner_top - 26.0);
        let valve_scale = cw / c.sc.membrane_diameter; // px per m, horizontal
        let membrane_factor = nice_floor(span_px / ((x_hi - x_lo) * valve_scale));
        let kx = membrane_factor * valve_scale;
        let y_at = |xv: f64, y_tip: f64| y_tip - xv * kx;
        let y_tip = inner_top + 6.0 + x_hi * kx;
        let nz_bore = (c.sc.nozzle_diameter * valve_scale).max(4.0);
        let nz_wall = 4.0;
        // Outlet pipe: from the chamber's right wall to above the pad, then down.
        let pipe_w = 8.0;
        let y_pipe = (y_floor - 14.0)
            .max(y_tip + 4.0)
            .min(y_floor - pipe_w / 2.0 - 1.0);
        Valve {
            body: (vx0, vy0, vx1, vy1),
            cx0,
            cx1,
            cw,
            cc,
            y_ch0,
            y_ch1,
            y_floor,
            inner_top,
            membrane_factor,
            y_tip,
            y_rim: y_at(c.sc.xn, y_tip),
            y_mem: y_at(c.sc.x, y_tip),
            nz_bore,
            nz_out: nz_bore / 2.0 + nz_wall,
            pipe_w,
            pipe: (pipe_x, y_pipe),
        }
    }

    /// The membrane's line: bulging from its rim (at x_n) to x at the centre.
    pub(crate) fn membrane(&self) -> Vec<(f64, f64)> {
        let (cx0, cw, y_rim, y_mem) = (self.cx0, self.cw, self.y_rim, self.y_mem);
        (0..=40)
            .map(|i| {
                let u = i as f64 / 40.0;
                let xi = 2.0 * u - 1.0;
                let bulge = (1.0 - xi * xi).powi(2);
                (cx0 + u * cw, y_rim + (y_mem - y_rim) * bulge)
            })
            .collect()
    }

    /// Draw the valve.
    pub(crate) fn draw<DB: DrawingBackend>(&self, c: &Ctx<'_, DB>) -> DrawResult<()> {
        valve_body(c, self)?;
        valve_membrane(c, self)?;
        valve_labels(c, self)?;
        valve_supply(c, self)
    }
}

/// The body, the cap cavity and the chamber, the vent, the supply channel and the outlet.
fn valve_body<DB: DrawingBackend>(c: &Ctx<'_, DB>, v: &Valve) -> DrawResult<()> {
    let pen = &c.pen;
    let (vx0, vy0, vx1, vy1) = v.body;
    // Body.
    pen.block(vx0, vy0, vx1, vy1, c.metal.body)?;
    // Cap cavity above the membrane (vented: ambient) and chamber below it (P1).
    let membrane = v.membrane();
    let mut cap = vec![(v.cx0, v.inner_top), (v.cx1, v.inner_top)];
    cap.extend(membrane.iter().rev().copied());
    pen.fill(&cap, c.col(c.sc.pa))?;
    let mut chamber = membrane.clone();
    chamber.extend([(v.cx1, v.y_floor), (v.cx0, v.y_floor)]);
    pen.fill(&chamber, c.col(c.sc.p1))?;
    // Vent in the cap's top wall.
    let vent = v.cc + v.cw * 0.28;
    pen.block(vent, vy0, vent + 6.0, v.inner_top, c.col(c.sc.pa))?;
    // Supply channel in the body: from the left face to under the nozzle.
    let bore = v.nz_bore / 2.0;
    pen.block(vx0, v.y_ch0, v.cc + bore, v.y_ch1, c.col(c.sc.ps))?;
    valve_nozzle(c, v)?;
    // Outlet pipe: from the chamber's right wall to above the pad, then down (below).
    let (half, y_pipe) = (v.pipe_w / 2.0, v.pipe.1);
    pen.block(
        v.cx1 - 1.0,
        y_pipe - half,
        vx1,
        y_pipe + half,
        c.col(c.sc.p1),
    )
}

/// The nozzle: a tube from the floor up to its tip, with the bore at Ps.
fn valve_nozzle<DB: DrawingBackend>(c: &Ctx<'_, DB>, v: &Valve) -> DrawResult<()> {
    let pen = &c.pen;
    let (cc, bore, out) = (v.cc, v.nz_bore / 2.0, v.nz_out);
    pen.block(cc - out, v.y_tip, cc + out, v.y_floor + 1.0, c.metal.body)?;
    pen.block(cc - bore, v.y_tip, cc + bore, v.y_ch1, c.col(c.sc.ps))?;
    for side in [-1.0, 1.0] {
        let wall = [
            (cc + side * out, v.y_floor),
            (cc + side * out, v.y_tip),
            (cc + side * bore, v.y_tip),
        ];
        pen.stroke(&wall, c.metal.edge, 1.0)?;
    }
    Ok(())
}

fn valve_membrane<DB: DrawingBackend>(c: &Ctx<'_, DB>, v: &Valve) -> DrawResult<()> {
    let membrane = v.membrane();
    let pen = &c.pen;
    // Body outline and membrane.
    let (vx0, vy0, vx1, vy1) = v.body;
    pen.frame(vx0, vy0, vx1, vy1, c.metal.edge, 1.2)?;
    pen.frame(v.cx0, v.inner_top, v.cx1, v.y_floor, c.metal.edge, 0.8)?;
    // Rest position of the membrane (no pressure, no nozzle): x = x_n.
    pen.dashed(
        (v.cx0 + 4.0, v.y_rim),
        (v.cx1 - 4.0, v.y_rim),
        c.theme.muted,
        1.0,
    )?;
    pen.stroke(&membrane, c.metal.membrane, 2.6)?;
    // x: a dimension from the nozzle tip to the membrane, to the right of the nozzle.
    let dim_x = v.cc + v.nz_out + 6.0;
    let lbl_bg = c.col(c.sc.p1);
    let dim_c = text_on(lbl_bg);
    if (v.y_tip - v.y_mem) > 3.0 {
        pen.stroke(&[(dim_x, v.y_tip), (dim_x, v.y_mem)], dim_c, 1.0)?;
        for yy in [v.y_tip, v.y_mem] {
            pen.stroke(&[(dim_x - 3.0, yy), (dim_x + 3.0, yy)], dim_c, 1.0)?;
        }
    }
    let x_lbl = if c.sc.x <= c.sc.xbp * (1.0 + 1e-9) {
        "x (by-pass)"
    } else {
        "x"
    };
    // The label sits in the chamber just below the tip level, on a patch of its colour
    // (the membrane may pass behind it).
    let (lx, ly) = (dim_x + 5.0, v.y_tip + 2.0);
    pen.block(
        lx - 1.5,
        ly,
        lx + text_width(x_lbl, F_SMALL) + 1.5,
        ly + F_SMALL * 1.25,
        lbl_bg,
    )?;
    pen.label(x_lbl, (lx, ly), Look::new(F_SMALL, true, dim_c, LEFT_TOP))?;
    Ok(())
}

fn valve_labels<DB: DrawingBackend>(c: &Ctx<'_, DB>, v: &Valve) -> DrawResult<()> {
    let lbl_bg = c.col(c.sc.p1);
    let pen = &c.pen;
    // Labels inside the valve.
    let v1_label = if v.cw > 130.0 { "chamber V1" } else { "V1" };
    pen.label(
        v1_label,
        (v.cx0 + 4.0, v.y_floor - 3.0),
        Look::new(F_SMALL, true, text_on(lbl_bg), LEFT_BOTTOM),
    )?;
    let cap_room = v.y_rim.min(v.y_mem) - v.inner_top;
    if cap_room > 14.0 {
        let mem_label = if v.cw > 150.0 {
            format!("membrane deflection {}", factor_text(v.membrane_factor))
        } else {
            format!("membrane {}", factor_text(v.membrane_factor))
        };
        pen.label(
            &mem_label,
            (v.cx0 + 4.0, v.inner_top + 2.0),
            Look::new(F_SMALL, false, text_on(c.col(c.sc.pa)), LEFT_TOP),
        )?;
    }
    pen.label(
        "rest x_n",
        (v.cx0 + 4.0, v.y_rim + 2.0),
        Look::new(F_SMALL * 0.95, false, text_on(lbl_bg), LEFT_TOP),
    )?;

    Ok(())
}

fn valve_supply<DB: DrawingBackend>(c: &Ctx<'_, DB>, v: &Valve) -> DrawResult<()> {
    let pen = &c.pen;
    let (m, (vx0, vy0, _, _)) = (c.m, v.body);
    // Supply inlet and G1.
    pen.block(m, v.y_ch0, vx0, v.y_ch1, c.col(c.sc.ps))?;
    pen.stroke(&[(m, v.y_ch0), (vx0, v.y_ch0)], c.metal.edge, 1.0)?;
    pen.stroke(&[(m, v.y_ch1), (vx0, v.y_ch1)], c.metal.edge, 1.0)?;
    let g1_y = v.y_ch0 - 6.0 - c.thick(c.sc.g1) / 2.0;
    c.flow_arrow((m + 2.0, g1_y), (vx0 - 4.0, g1_y), c.sc.g1)?;
    pen.label(
        "G1",
        (m + 2.0, g1_y - c.thick(c.sc.g1) / 2.0 - 3.0),
        Look::new(F_LABEL, true, c.metal.arrow, LEFT_BOTTOM),
    )?;
    let y_sup = (g1_y - c.thick(c.sc.g1) / 2.0 - F_LABEL * 1.5).max(vy0 + F_LABEL * 1.2);
    pen.label(
        "supply",
        (m, y_sup - F_LABEL * 1.15),
        Look::new(F_SMALL, false, c.theme.muted, LEFT_BOTTOM),
    )?;
    pen.label(
        "Ps",
        (m, y_sup - 2.0),
        Look::new(F_LABEL, true, c.theme.text, LEFT_BOTTOM),
    )?;

    Ok(())
}
