//! A live schematic of the valve and the pad: supply Ps → valve nozzle → membrane →
//! chamber V1 → pipe → orifices → grooves → air gap → ambient. Pressures are colours
//! (with a colour bar from Pa to Ps), flows are arrows whose thickness is proportional
//! to the mass flow, the membrane–nozzle distance x and the gap h are drawn exaggerated
//! by stated factors. It takes one state (a steady point or a transient sample).

use crate::axis::nice_step;
use crate::axis::num;
use crate::pen::{backend_err, mix, text_width, DrawResult, Pen};
use crate::render::Render;
use crate::theme::Theme;
use crate::ChartError;
use aeropad_model::circuit::Circuit;
use aeropad_model::dynamics::Sample;
use aeropad_model::{CurvePoint, Params};
use plotters::coord::Shift;
use plotters::drawing::DrawingArea;
use plotters::prelude::DrawingBackend;
use plotters::style::text_anchor::{HPos, VPos};
use plotters::style::RGBColor;

/// One state of the valve and the pad, with the geometry and scales to draw it. SI
/// units (Pa absolute, m, kg/s, N). Build with [`SchematicScene::from_point`] or
/// [`SchematicScene::from_sample`], or fill every field yourself.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SchematicScene {
    /// Supply pressure Ps \[Pa\] (top of the colour scale).
    pub ps: f64,
    /// Ambient pressure Pa \[Pa\] (bottom of the colour scale). Must be below `ps`.
    pub pa: f64,
    /// Valve chamber pressure P1 \[Pa\].
    pub p1: f64,
    /// Orifice outlet pressure P2 \[Pa\].
    pub p2: f64,
    /// Mean groove pressure P0 \[Pa\].
    pub p0: f64,
    /// Gap h \[m\], ≥ 0.
    pub h: f64,
    /// Membrane–nozzle distance x \[m\], ≥ 0 (x_bp in the by-pass zone).
    pub x: f64,
    /// Initial membrane–nozzle distance x_n \[m\] (negative = preloaded membrane): drawn
    /// as the membrane's dashed rest position.
    pub xn: f64,
    /// By-pass distance x_bp \[m\]: at x ≤ x_bp the valve is in by-pass.
    pub xbp: f64,
    /// Flow through the valve nozzle G1 \[kg/s\] (the supply flow Q).
    pub g1: f64,
    /// Flow through one pad orifice G2 \[kg/s\].
    pub g2: f64,
    /// Film outflow to ambient G3 \[kg/s\] (all four sides).
    pub g3: f64,
    /// External load F \[N\] (pressing the pad down).
    pub load: f64,
    /// Number of pad orifices n (the section shows two of them).
    pub orifices: u32,
    /// Membrane diameter d_m \[m\]: the chamber is drawn this wide, to scale with the
    /// nozzle; x is exaggerated relative to it.
    pub membrane_diameter: f64,
    /// Nozzle diameter d_n \[m\].
    pub nozzle_diameter: f64,
    /// Pad length A \[m\]: the pad's length is the scale of the lower drawing; h is
    /// exaggerated relative to it.
    pub pad_length: f64,
    /// Length a of the grooved supply rectangle \[m\] (the orifices sit at ±a/2).
    pub groove_length: f64,
    /// Orifice diameter d_p \[m\].
    pub orifice_diameter: f64,
    /// Largest x the drawing makes room for \[m\] (e.g. x at P1 = Ps); fixes the
    /// membrane's exaggeration factor so it does not change while x moves.
    pub x_max: f64,
    /// Largest gap the drawing makes room for \[m\] (larger gaps are clipped and flagged).
    pub h_max: f64,
    /// Contact height h_c \[m\]: at h ≤ h_c the drawing says "touchdown" (0 = never).
    pub h_contact: f64,
    /// The mass flow drawn with the full arrow thickness \[kg/s\]; `None` = the largest
    /// of G1, n·G2, G3 of this state. Pass a fixed value while animating.
    pub flow_ref: Option<f64>,
    /// Nl/min per kg/s, for the flow labels (ANR air: 1/ρ_ANR · 6·10⁴).
    pub nl_min_per_kg_s: f64,
    /// Dark theme.
    pub dark: bool,
    /// Backend pixels per CSS pixel, in (0, 16].
    pub scale: f64,
    /// Draw the title.
    pub title: bool,
}

/// Largest gap drawn by default \[m\].
pub const DEFAULT_H_MAX: f64 = 30e-6;

impl SchematicScene {
    /// Geometry, pressures and scales of `params`, with the state of nothing yet
    /// (P1 = P2 = P0 = Pa, h = h_max / 2, x = x_bp, no flow).
    pub fn base(params: &Params) -> Result<SchematicScene, ChartError> {
        let c = Circuit::new(params).map_err(|e| ChartError::Model(e.to_string()))?;
        Ok(SchematicScene {
            ps: params.ps,
            pa: params.pa,
            p1: params.pa,
            p2: params.pa,
            p0: params.pa,
            h: DEFAULT_H_MAX / 2.0,
            x: params.xbp,
            xn: params.xn,
            xbp: params.xbp,
            g1: 0.0,
            g2: 0.0,
            g3: 0.0,
            load: 0.0,
            orifices: params.n,
            membrane_diameter: params.dm,
            nozzle_diameter: params.dn,
            pad_length: params.pad_a,
            groove_length: params.sup_a,
            orifice_diameter: params.dp,
            x_max: c.x_of_p1(params.ps).0,
            h_max: DEFAULT_H_MAX,
            h_contact: params.h_contact,
            flow_ref: None,
            nl_min_per_kg_s: c.nl_min(1.0),
            dark: false,
            scale: 1.0,
            title: true,
        })
    }

    /// A steady point of `params` (G1 = n·G2 = G3 = the point's flow).
    pub fn from_point(params: &Params, p: &CurvePoint) -> Result<SchematicScene, ChartError> {
        let n = f64::from(params.n.max(1));
        Ok(SchematicScene {
            p1: p.p1,
            p2: p.p2,
            p0: p.p0,
            h: p.h,
            x: p.x,
            g1: p.flow,
            g2: p.flow / n,
            g3: p.flow,
            load: p.load,
            ..SchematicScene::base(params)?
        })
    }

    /// One sample of a transient of `params`: G1 from the sample, G2 and G3 from the
    /// circuit at the sample's pressures and gap (they differ from G1 while the
    /// chamber and the film fill or empty). The load is the external load.
    pub fn from_sample(params: &Params, s: &Sample) -> Result<SchematicScene, ChartError> {
        let c = Circuit::new(params).map_err(|e| ChartError::Model(e.to_string()))?;
        let (g2, g3) = if s.h > 0.0 && s.h.is_finite() {
            (c.g2(s.p1, s.p2, s.h).g, c.g3(s.p0, s.h))
        } else {
            (0.0, 0.0)
        };
        Ok(SchematicScene {
            p1: s.p1,
            p2: s.p2,
            p0: s.p0,
            h: s.h.max(0.0),
            x: s.x,
            g1: s.flow,
            g2,
            g3,
            load: s.f_ext,
            ..SchematicScene::base(params)?
        })
    }

    fn validate(&self) -> Result<(), ChartError> {
        self.view().check_scale()?;
        let finite = [
            ("ps", self.ps),
            ("pa", self.pa),
            ("p1", self.p1),
            ("p2", self.p2),
            ("p0", self.p0),
            ("x", self.x),
            ("xn", self.xn),
            ("xbp", self.xbp),
            ("g1", self.g1),
            ("g2", self.g2),
            ("g3", self.g3),
            ("load", self.load),
        ];
        for (field, value) in finite {
            if !value.is_finite() {
                return Err(ChartError::BadValue {
                    field,
                    value,
                    rule: "must be finite",
                });
            }
        }
        let positive = [
            ("pa", self.pa),
            ("membrane_diameter", self.membrane_diameter),
            ("nozzle_diameter", self.nozzle_diameter),
            ("pad_length", self.pad_length),
            ("groove_length", self.groove_length),
            ("orifice_diameter", self.orifice_diameter),
            ("x_max", self.x_max),
            ("h_max", self.h_max),
            ("nl_min_per_kg_s", self.nl_min_per_kg_s),
        ];
        for (field, value) in positive {
            if !(value.is_finite() && value > 0.0) {
                return Err(ChartError::BadValue {
                    field,
                    value,
                    rule: "must be positive and finite",
                });
            }
        }
        if !(self.ps > self.pa) {
            return Err(ChartError::BadValue {
                field: "ps",
                value: self.ps,
                rule: "must exceed pa",
            });
        }
        if !(self.h.is_finite() && self.h >= 0.0) {
            return Err(ChartError::BadValue {
                field: "h",
                value: self.h,
                rule: "must be ≥ 0 and finite",
            });
        }
        if !(self.h_contact.is_finite() && self.h_contact >= 0.0) {
            return Err(ChartError::BadValue {
                field: "h_contact",
                value: self.h_contact,
                rule: "must be ≥ 0 and finite",
            });
        }
        if !(self.x >= 0.0) {
            return Err(ChartError::BadValue {
                field: "x",
                value: self.x,
                rule: "must be ≥ 0",
            });
        }
        if !(self.groove_length < self.pad_length) {
            return Err(ChartError::BadValue {
                field: "groove_length",
                value: self.groove_length,
                rule: "must be below pad_length",
            });
        }
        if let Some(g) = self.flow_ref {
            if !(g.is_finite() && g > 0.0) {
                return Err(ChartError::BadValue {
                    field: "flow_ref",
                    value: g,
                    rule: "must be positive and finite",
                });
            }
        }
        Ok(())
    }
}

/// The scales a drawn schematic used (what it printed on the drawing).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SchematicInfo {
    /// x is drawn this many times larger than the valve's horizontal scale.
    pub membrane_factor: f64,
    /// h is drawn this many times larger than the pad's horizontal scale.
    pub gap_factor: f64,
    /// The gap did not fit (h > room): drawn at the limit, flagged "off scale".
    pub gap_clipped: bool,
}

/// The largest round factor (1, 1.5, 2, 2.5, 3, 4, 5, 6, 8 × 10ⁿ) not above `v`; 1 for
/// anything not positive and finite.
fn nice_floor(v: f64) -> f64 {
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
fn factor_text(f: f64) -> String {
    if f >= 10.0 || f.fract() == 0.0 {
        format!("×{}", num(f, 0))
    } else {
        format!("×{f}")
    }
}

/// ColorBrewer YlGnBu (sequential, colour-blind safe): pale = ambient, dark blue = supply.
const RAMP: [(u8, u8, u8); 9] = [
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

fn luminance(c: RGBColor) -> f64 {
    (0.299 * c.0 as f64 + 0.587 * c.1 as f64 + 0.114 * c.2 as f64) / 255.0
}

/// Black or white text, whichever reads on `bg`.
fn text_on(bg: RGBColor) -> RGBColor {
    if luminance(bg) > 0.55 {
        RGBColor(17, 24, 39)
    } else {
        RGBColor(255, 255, 255)
    }
}

/// Colours of the hardware.
struct Metal {
    body: RGBColor,
    edge: RGBColor,
    membrane: RGBColor,
    base: RGBColor,
    hatch: RGBColor,
    arrow: RGBColor,
    load: RGBColor,
}

impl Metal {
    fn new(dark: bool) -> Metal {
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

/// Font sizes \[CSS px\].
const F_TITLE: f64 = 13.0;
const F_LABEL: f64 = 11.0;
const F_SMALL: f64 = 9.5;
/// Largest arrow thickness \[CSS px\].
const ARROW_MAX: f64 = 11.0;

/// Draw the schematic of `scene` on `root` (the whole area is used and cleared).
pub fn draw_schematic<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    scene: &SchematicScene,
) -> Result<SchematicInfo, ChartError> {
    draw_with(root, scene, 1.0)
}

pub(crate) fn draw_with<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    sc: &SchematicScene,
    font_factor: f64,
) -> Result<SchematicInfo, ChartError> {
    sc.validate()?;
    let s = sc.scale;
    let (wp, hp) = root.dim_in_pixel();
    let (w, h) = (wp as f64 / s, hp as f64 / s);
    if w < 300.0 || h < 300.0 {
        return Err(ChartError::AreaTooSmall {
            width: wp,
            height: hp,
            scale: s,
        });
    }
    let theme = Theme::new(sc.dark);
    let metal = Metal::new(sc.dark);
    let style = sc.view().style(font_factor);
    let pen = Pen {
        root,
        style: &style,
        unit: s,
    };
    let text_c = theme.text;
    let muted = theme.muted;
    let frac = |p: f64| (p - sc.pa) / (sc.ps - sc.pa);
    let col = |p: f64| pressure_color(frac(p));
    let narrow = w < 520.0;
    root.fill(&theme.background).map_err(backend_err)?;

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
        pen.label(t, (m, m), F_TITLE, true, text_c, HPos::Left, VPos::Top)?;
        top += F_TITLE * 1.6;
    }
    let bar_zone = 58.0;
    let main_top = top + 2.0;
    let main_bot = h - m - bar_zone;
    let main_h = main_bot - main_top;
    let upper_bot = main_top + 0.48 * main_h;
    let lower_top = upper_bot;

    // Arrow thickness per unit mass flow.
    let g_ref = sc.flow_ref.unwrap_or_else(|| {
        sc.g1
            .abs()
            .max(sc.g2.abs() * f64::from(sc.orifices.max(1)))
            .max(sc.g3.abs())
    });
    let thick = |g: f64| -> f64 {
        if g_ref > 0.0 && g.abs() > 0.0 {
            (ARROW_MAX * g.abs() / g_ref).clamp(1.2, 1.6 * ARROW_MAX)
        } else {
            0.0
        }
    };
    let flow_arrow = |a: (f64, f64), b: (f64, f64), g: f64| -> DrawResult<()> {
        let t = thick(g);
        if t <= 0.0 {
            return Ok(());
        }
        if g < 0.0 {
            pen.arrow(b, a, t, metal.arrow)
        } else {
            pen.arrow(a, b, t, metal.arrow)
        }
    };
    let nl = |g: f64| g * sc.nl_min_per_kg_s;

    // ------------------------------------------------------------------ valve
    let pipe_x = (w / 2.0).round();
    let inlet = if narrow { 52.0 } else { 72.0 };
    let vx0 = m + inlet;
    let vx1 = (vx0 + 230.0).min(pipe_x - 22.0);
    let vy0 = main_top + 4.0;
    let vy1 = upper_bot - 6.0;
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
    let x_lo = sc.xn.min(0.0);
    let x_hi = sc.x_max.max(sc.x).max(sc.xbp);
    let span_px = 0.7 * (y_floor - inner_top - 26.0);
    let valve_scale = cw / sc.membrane_diameter; // px per m, horizontal
    let membrane_factor = nice_floor(span_px / ((x_hi - x_lo) * valve_scale));
    let kx = membrane_factor * valve_scale;
    let y_at = |xv: f64, y_tip: f64| y_tip - xv * kx;
    let y_tip = inner_top + 6.0 + x_hi * kx;
    let y_rim = y_at(sc.xn, y_tip);
    let y_mem = y_at(sc.x, y_tip);

    // Body.
    pen.block(vx0, vy0, vx1, vy1, metal.body)?;
    // Cap cavity above the membrane (vented: ambient) and chamber below it (P1).
    let membrane: Vec<(f64, f64)> = (0..=40)
        .map(|i| {
            let u = i as f64 / 40.0;
            let xi = 2.0 * u - 1.0;
            let bulge = (1.0 - xi * xi).powi(2);
            (cx0 + u * cw, y_rim + (y_mem - y_rim) * bulge)
        })
        .collect();
    let mut cap = vec![(cx0, inner_top), (cx1, inner_top)];
    cap.extend(membrane.iter().rev().copied());
    pen.fill(&cap, col(sc.pa))?;
    let mut chamber = membrane.clone();
    chamber.extend([(cx1, y_floor), (cx0, y_floor)]);
    pen.fill(&chamber, col(sc.p1))?;
    // Vent in the cap's top wall.
    pen.block(
        cc + cw * 0.28,
        vy0,
        cc + cw * 0.28 + 6.0,
        inner_top,
        col(sc.pa),
    )?;
    // Supply channel in the body: from the left face to under the nozzle.
    let nz_bore = (sc.nozzle_diameter * valve_scale).max(4.0);
    let nz_wall = 4.0;
    pen.block(vx0, y_ch0, cc + nz_bore / 2.0, y_ch1, col(sc.ps))?;
    // Nozzle: a tube from the floor up to its tip, with the bore at Ps.
    let nz_out = nz_bore / 2.0 + nz_wall;
    pen.block(cc - nz_out, y_tip, cc + nz_out, y_floor + 1.0, metal.body)?;
    pen.block(
        cc - nz_bore / 2.0,
        y_tip,
        cc + nz_bore / 2.0,
        y_ch1,
        col(sc.ps),
    )?;
    pen.stroke(
        &[
            (cc - nz_out, y_floor),
            (cc - nz_out, y_tip),
            (cc - nz_bore / 2.0, y_tip),
        ],
        metal.edge,
        1.0,
    )?;
    pen.stroke(
        &[
            (cc + nz_out, y_floor),
            (cc + nz_out, y_tip),
            (cc + nz_bore / 2.0, y_tip),
        ],
        metal.edge,
        1.0,
    )?;
    // Outlet pipe: from the chamber's right wall to above the pad, then down (below).
    let pipe_w = 8.0;
    let y_pipe = (y_floor - 14.0)
        .max(y_tip + 4.0)
        .min(y_floor - pipe_w / 2.0 - 1.0);
    pen.block(
        cx1 - 1.0,
        y_pipe - pipe_w / 2.0,
        vx1,
        y_pipe + pipe_w / 2.0,
        col(sc.p1),
    )?;
    // Body outline and membrane.
    pen.frame(vx0, vy0, vx1, vy1, metal.edge, 1.2)?;
    pen.frame(cx0, inner_top, cx1, y_floor, metal.edge, 0.8)?;
    // Rest position of the membrane (no pressure, no nozzle): x = x_n.
    pen.dashed((cx0 + 4.0, y_rim), (cx1 - 4.0, y_rim), muted, 1.0)?;
    pen.stroke(&membrane, metal.membrane, 2.6)?;
    // x: a dimension from the nozzle tip to the membrane, to the right of the nozzle.
    let dim_x = cc + nz_out + 6.0;
    let lbl_bg = col(sc.p1);
    let dim_c = text_on(lbl_bg);
    if (y_tip - y_mem) > 3.0 {
        pen.stroke(&[(dim_x, y_tip), (dim_x, y_mem)], dim_c, 1.0)?;
        for yy in [y_tip, y_mem] {
            pen.stroke(&[(dim_x - 3.0, yy), (dim_x + 3.0, yy)], dim_c, 1.0)?;
        }
    }
    let x_lbl = if sc.x <= sc.xbp * (1.0 + 1e-9) {
        "x (by-pass)"
    } else {
        "x"
    };
    // The label sits in the chamber just below the tip level, on a patch of its colour
    // (the membrane may pass behind it).
    let (lx, ly) = (dim_x + 5.0, y_tip + 2.0);
    pen.block(
        lx - 1.5,
        ly,
        lx + text_width(x_lbl, F_SMALL) + 1.5,
        ly + F_SMALL * 1.25,
        lbl_bg,
    )?;
    pen.label(x_lbl, (lx, ly), F_SMALL, true, dim_c, HPos::Left, VPos::Top)?;
    // Labels inside the valve.
    let v1_label = if cw > 130.0 { "chamber V1" } else { "V1" };
    pen.label(
        v1_label,
        (cx0 + 4.0, y_floor - 3.0),
        F_SMALL,
        true,
        text_on(lbl_bg),
        HPos::Left,
        VPos::Bottom,
    )?;
    let cap_room = y_rim.min(y_mem) - inner_top;
    if cap_room > 14.0 {
        let mem_label = if cw > 150.0 {
            format!("membrane deflection {}", factor_text(membrane_factor))
        } else {
            format!("membrane {}", factor_text(membrane_factor))
        };
        pen.label(
            &mem_label,
            (cx0 + 4.0, inner_top + 2.0),
            F_SMALL,
            false,
            text_on(col(sc.pa)),
            HPos::Left,
            VPos::Top,
        )?;
    }
    pen.label(
        "rest x_n",
        (cx0 + 4.0, y_rim + 2.0),
        F_SMALL * 0.95,
        false,
        text_on(lbl_bg),
        HPos::Left,
        VPos::Top,
    )?;

    // Supply inlet and G1.
    pen.block(m, y_ch0, vx0, y_ch1, col(sc.ps))?;
    pen.stroke(&[(m, y_ch0), (vx0, y_ch0)], metal.edge, 1.0)?;
    pen.stroke(&[(m, y_ch1), (vx0, y_ch1)], metal.edge, 1.0)?;
    let g1_y = y_ch0 - 6.0 - thick(sc.g1) / 2.0;
    flow_arrow((m + 2.0, g1_y), (vx0 - 4.0, g1_y), sc.g1)?;
    pen.label(
        "G1",
        (m + 2.0, g1_y - thick(sc.g1) / 2.0 - 3.0),
        F_LABEL,
        true,
        metal.arrow,
        HPos::Left,
        VPos::Bottom,
    )?;
    let y_sup = (g1_y - thick(sc.g1) / 2.0 - F_LABEL * 1.5).max(vy0 + F_LABEL * 1.2);
    pen.label(
        "supply",
        (m, y_sup - F_LABEL * 1.15),
        F_SMALL,
        false,
        muted,
        HPos::Left,
        VPos::Bottom,
    )?;
    pen.label(
        "Ps",
        (m, y_sup - 2.0),
        F_LABEL,
        true,
        text_c,
        HPos::Left,
        VPos::Bottom,
    )?;

    // ------------------------------------------------------------------ pad
    let lower_bot = main_bot;
    let lz = lower_bot - lower_top;
    let foot = 16.0;
    let base_h = 12.0;
    let y_base = lower_bot - foot - base_h;
    let px0 = m + 34.0;
    let px1 = w - m - 34.0;
    let plen = px1 - px0;
    let pcx = (px0 + px1) / 2.0;
    let pad_scale = plen / sc.pad_length; // px per m along the pad
    let gap_room = (0.2 * lz).clamp(14.0, 50.0);
    let gap_factor = nice_floor(gap_room / (sc.h_max * pad_scale));
    let kh = gap_factor * pad_scale;
    let gap_px_raw = sc.h * kh;
    let gap_clipped = gap_px_raw > gap_room * 1.15;
    let gap_px = gap_px_raw.min(gap_room * 1.15);
    let pad_h = (0.4 * lz).clamp(34.0, 80.0);
    let y_pb = y_base - gap_px;
    let y_pt = y_pb - pad_h;

    // Film: the pressure profile along the section: P0 inside ±a/2, linear to Pa at
    // the pad's ends (eq 13's distribution), P2 in the grooves at the orifices.
    let half_a = sc.groove_length / 2.0 * pad_scale;
    let strips = 96;
    for i in 0..strips {
        let u0 = px0 + plen * i as f64 / strips as f64;
        let u1 = px0 + plen * (i + 1) as f64 / strips as f64;
        let d = ((u0 + u1) / 2.0 - pcx).abs();
        let p = if d <= half_a {
            sc.p0
        } else {
            let f = ((d - half_a) / (plen / 2.0 - half_a)).clamp(0.0, 1.0);
            sc.p0 + (sc.pa - sc.p0) * f
        };
        pen.block(u0, y_pb, u1 + 0.6, y_base.max(y_pb + 1.0), col(p))?;
    }
    // Base (guideway), hatched.
    let bx0 = px0 - 26.0;
    let bx1 = px1 + 26.0;
    pen.block(bx0, y_base, bx1, y_base + base_h, metal.base)?;
    let mut hx = bx0;
    while hx < bx1 {
        pen.stroke(
            &[(hx, y_base + base_h), ((hx + base_h).min(bx1), y_base)],
            metal.hatch,
            0.8,
        )?;
        hx += 7.0;
    }
    pen.stroke(&[(bx0, y_base), (bx1, y_base)], metal.edge, 1.2)?;

    // Pad body with manifold, orifice bores and groove notches.
    pen.block(px0, y_pt, px1, y_pb, metal.body)?;
    let bore = (sc.orifice_diameter * pad_scale).clamp(4.0, 10.0);
    let y_man = y_pt + 0.32 * pad_h;
    let man_h = 7.0;
    let xs_or = [pcx - half_a, pcx + half_a];
    pen.block(
        xs_or[0] - bore / 2.0,
        y_man - man_h / 2.0,
        xs_or[1] + bore / 2.0,
        y_man + man_h / 2.0,
        col(sc.p1),
    )?;
    let neck = 5.0;
    let notch_w = 12.0;
    let notch_d = 5.0_f64.min(pad_h * 0.15);
    for &xo in &xs_or {
        pen.block(
            xo - bore / 2.0,
            y_man,
            xo + bore / 2.0,
            y_pb - neck - notch_d,
            col(sc.p1),
        )?;
        // The orifice: a short narrow restriction into the groove.
        pen.block(
            xo - bore * 0.22,
            y_pb - neck - notch_d - 0.5,
            xo + bore * 0.22,
            y_pb - notch_d + 0.5,
            col(sc.p2),
        )?;
        pen.fill(
            &[
                (xo - notch_w / 2.0, y_pb),
                (xo + notch_w / 2.0, y_pb),
                (xo, y_pb - notch_d - 0.5),
            ],
            col(sc.p2),
        )?;
    }
    pen.frame(px0, y_pt, px1, y_pb, metal.edge, 1.2)?;

    // Pipe from the valve down into the manifold.
    pen.block(
        vx1 - 1.0,
        y_pipe - pipe_w / 2.0,
        pipe_x + pipe_w / 2.0,
        y_pipe + pipe_w / 2.0,
        col(sc.p1),
    )?;
    pen.block(
        pipe_x - pipe_w / 2.0,
        y_pipe - pipe_w / 2.0,
        pipe_x + pipe_w / 2.0,
        y_man,
        col(sc.p1),
    )?;
    pen.stroke(
        &[
            (vx1, y_pipe - pipe_w / 2.0),
            (pipe_x + pipe_w / 2.0, y_pipe - pipe_w / 2.0),
            (pipe_x + pipe_w / 2.0, y_pt),
        ],
        metal.edge,
        1.0,
    )?;
    pen.stroke(
        &[
            (vx1, y_pipe + pipe_w / 2.0),
            (pipe_x - pipe_w / 2.0, y_pipe + pipe_w / 2.0),
            (pipe_x - pipe_w / 2.0, y_pt),
        ],
        metal.edge,
        1.0,
    )?;

    // G2 beside each bore, G3 out of both ends of the film (half of G3 each).
    let g2_len = (y_pb - neck - notch_d - 2.0 - (y_man + man_h / 2.0 + 2.0)).max(6.0);
    for &xo in &xs_or {
        let ax = if xo < pcx {
            xo + bore / 2.0 + 4.0 + thick(sc.g2) / 2.0
        } else {
            xo - bore / 2.0 - 4.0 - thick(sc.g2) / 2.0
        };
        let ay = y_man + man_h / 2.0 + 2.0;
        flow_arrow((ax, ay), (ax, ay + g2_len), sc.g2)?;
    }
    pen.label(
        "G2",
        (
            xs_or[0] + bore / 2.0 + 6.0 + thick(sc.g2),
            y_man + man_h / 2.0 + 2.0,
        ),
        F_LABEL,
        true,
        metal.arrow,
        HPos::Left,
        VPos::Top,
    )?;
    let y_film = (y_pb + y_base) / 2.0;
    let g3_each = sc.g3 / 2.0;
    flow_arrow((px0 + 2.0, y_film), (px0 - 30.0, y_film), g3_each)?;
    flow_arrow((px1 - 2.0, y_film), (px1 + 30.0, y_film), g3_each)?;
    let t3 = thick(g3_each);
    pen.label(
        "G3/2",
        (px1 + 4.0, y_film - t3 / 2.0 - 3.0),
        F_LABEL,
        true,
        metal.arrow,
        HPos::Left,
        VPos::Bottom,
    )?;
    pen.label(
        "Pa",
        (px0 - 28.0, y_film - t3 / 2.0 - 3.0),
        F_LABEL,
        true,
        text_c,
        HPos::Left,
        VPos::Bottom,
    )?;

    // Gap dimension h at the pad centre, with P0 beside it.
    let dim = pcx + 16.0;
    let film_c = text_on(col(sc.p0));
    if gap_px >= 3.0 {
        pen.stroke(&[(dim, y_pb), (dim, y_base)], film_c, 1.0)?;
        for yy in [y_pb, y_base] {
            pen.stroke(&[(dim - 3.0, yy), (dim + 3.0, yy)], film_c, 1.0)?;
        }
    }
    if gap_px >= 11.0 {
        let bg = col(sc.p0);
        pen.label(
            "h",
            (dim + 5.0, y_film),
            F_SMALL,
            true,
            text_on(bg),
            HPos::Left,
            VPos::Center,
        )?;
        pen.label(
            "P0",
            (pcx - 40.0, y_film),
            F_SMALL,
            true,
            text_on(bg),
            HPos::Left,
            VPos::Center,
        )?;
    }
    if sc.h_contact > 0.0 && sc.h <= sc.h_contact * (1.0 + 1e-9) {
        let msg = "touchdown: the pad sits on the guideway";
        let (tx, tw) = (pcx - plen * 0.25, text_width(msg, F_SMALL) * 1.08);
        pen.block(
            tx - tw / 2.0 - 3.0,
            y_base + 0.5,
            tx + tw / 2.0 + 3.0,
            y_base + base_h - 0.5,
            theme.background,
        )?;
        pen.label(
            msg,
            (tx, y_base + 1.5),
            F_SMALL,
            true,
            theme.unstable,
            HPos::Center,
            VPos::Top,
        )?;
    }
    if gap_clipped {
        pen.label(
            "h off scale ↑",
            (dim + 16.0, y_pt - 2.0),
            F_SMALL,
            true,
            theme.unstable,
            HPos::Left,
            VPos::Bottom,
        )?;
    }
    // Labels on the pad body.
    if pad_h > 40.0 {
        pen.label(
            if narrow {
                "pad"
            } else {
                "pad (section through 2 of the orifices)"
            },
            (px0 + 6.0, y_pt + 3.0),
            F_SMALL,
            false,
            text_on(metal.body),
            HPos::Left,
            VPos::Top,
        )?;
        pen.label(
            "orifice",
            (
                xs_or[1] - bore / 2.0 - 8.0 - thick(sc.g2),
                y_pb - neck - notch_d - 1.0,
            ),
            F_SMALL,
            false,
            text_on(metal.body),
            HPos::Right,
            VPos::Bottom,
        )?;
    }

    // Load: two arrows pressing the pad down.
    let f_len = (y_pt - lower_top - 6.0).clamp(10.0, 30.0);
    for xf in [pcx - plen * 0.3, pcx + plen * 0.3] {
        pen.arrow((xf, y_pt - 2.0 - f_len), (xf, y_pt - 2.0), 3.0, metal.load)?;
    }
    pen.label(
        &format!("F = {} N", num(sc.load, 0)),
        (pcx + plen * 0.3 + 8.0, y_pt - 2.0 - f_len / 2.0),
        F_LABEL,
        true,
        text_c,
        HPos::Left,
        VPos::Center,
    )?;

    // Foot: the scales.
    let gap_note = format!(
        "gap h {} (pad length {} mm to scale)",
        factor_text(gap_factor),
        num(sc.pad_length * 1e3, 0)
    );
    let gap_short = format!("gap h {}", factor_text(gap_factor));
    let or_note = format!("{} orifices, 2 in this section", sc.orifices);
    let or_short = format!("{} orifices (2 shown)", sc.orifices);
    let y_foot = y_base + base_h + 3.0;
    let full = text_width(&gap_note, F_SMALL) + text_width(&or_note, F_SMALL) + 20.0 <= w - 2.0 * m;
    let (gn, on) = if full {
        (gap_note.as_str(), or_note.as_str())
    } else {
        (gap_short.as_str(), or_short.as_str())
    };
    pen.label(
        gn,
        (bx0, y_foot),
        F_SMALL,
        false,
        muted,
        HPos::Left,
        VPos::Top,
    )?;
    pen.label(
        on,
        (bx1, y_foot),
        F_SMALL,
        false,
        muted,
        HPos::Right,
        VPos::Top,
    )?;

    // ------------------------------------------------------------------ readout
    let n = f64::from(sc.orifices);
    let rows: Vec<(&str, String)> = vec![
        ("P1", format!("{} MPa", num(sc.p1 * 1e-6, 4))),
        ("P0", format!("{} MPa", num(sc.p0 * 1e-6, 4))),
        (
            "x",
            format!(
                "{} µm{}",
                num(sc.x * 1e6, 2),
                if sc.x <= sc.xbp * (1.0 + 1e-9) {
                    " by-pass"
                } else {
                    ""
                }
            ),
        ),
        ("h", format!("{} µm", num(sc.h * 1e6, 2))),
        ("Q = G1", format!("{} Nl/min", num(nl(sc.g1), 3))),
        ("G2", format!("{} Nl/min ×{}", num(nl(sc.g2), 3), num(n, 0))),
        ("G3", format!("{} Nl/min", num(nl(sc.g3), 3))),
    ];
    let rx = pipe_x + pipe_w / 2.0 + 14.0;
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
            F_LABEL,
            true,
            text_c,
            HPos::Right,
            VPos::Top,
        )?;
        pen.label(
            value,
            (rx + name_w + 8.0, ry),
            F_LABEL,
            false,
            text_c,
            HPos::Left,
            VPos::Top,
        )?;
        ry += row_h;
    }

    // ------------------------------------------------------------------ colour bar
    let bar_x0 = m + 4.0;
    let bar_x1 = w - m - 4.0;
    let y_cap = main_bot + 6.0;
    let y_bar = y_cap + F_SMALL * 1.4 + 12.0;
    let bar_h = 9.0;
    pen.label(
        "pressure (absolute) [MPa]",
        (bar_x0, y_cap),
        F_SMALL,
        false,
        muted,
        HPos::Left,
        VPos::Top,
    )?;
    let cells = 120;
    for i in 0..cells {
        let u0 = bar_x0 + (bar_x1 - bar_x0) * i as f64 / cells as f64;
        let u1 = bar_x0 + (bar_x1 - bar_x0) * (i + 1) as f64 / cells as f64;
        pen.block(
            u0,
            y_bar,
            u1 + 0.6,
            y_bar + bar_h,
            pressure_color((i as f64 + 0.5) / cells as f64),
        )?;
    }
    pen.frame(bar_x0, y_bar, bar_x1, y_bar + bar_h, metal.edge, 0.8)?;
    let at = |p: f64| bar_x0 + (bar_x1 - bar_x0) * frac(p).clamp(0.0, 1.0);
    // Ticks: Pa, Ps and round values between.
    let (lo, hi) = (sc.pa * 1e-6, sc.ps * 1e-6);
    let step = nice_step(hi - lo, if narrow { 3 } else { 6 });
    let mut ticks: Vec<(f64, String)> = vec![
        (sc.pa, format!("{} Pa", num(lo, 3))),
        (sc.ps, format!("{} Ps", num(hi, 3))),
    ];
    // Round ticks clear of the end labels.
    let clear_lo = bar_x0 + text_width(&ticks[0].1, F_SMALL) + 14.0;
    let clear_hi = bar_x1 - text_width(&ticks[1].1, F_SMALL) - 14.0;
    let mut v = (lo / step).floor() * step + step;
    while v < hi {
        let x = at(v * 1e6);
        if x > clear_lo && x < clear_hi {
            ticks.push((v * 1e6, num(v, 2)));
        }
        v += step;
    }
    for (p, label) in &ticks {
        let x = at(*p);
        pen.stroke(
            &[(x, y_bar + bar_h), (x, y_bar + bar_h + 3.0)],
            metal.edge,
            1.0,
        )?;
        let hpos = if (*p - sc.pa).abs() < 1e-9 {
            HPos::Left
        } else if (*p - sc.ps).abs() < 1e-9 {
            HPos::Right
        } else {
            HPos::Center
        };
        let x = match hpos {
            HPos::Left => bar_x0,
            HPos::Right => bar_x1,
            _ => x,
        };
        pen.label(
            label,
            (x, y_bar + bar_h + 4.0),
            F_SMALL,
            false,
            text_c,
            hpos,
            VPos::Top,
        )?;
    }
    // Where P0 and P1 sit on the scale; when they are close, P0's label goes left.
    let (x0p, x1p) = (at(sc.p0), at(sc.p1));
    let close = (x1p - x0p).abs() < text_width("P0", F_SMALL) + 14.0;
    for (name, x, left) in [
        ("P0", x0p, close && x0p <= x1p),
        ("P1", x1p, close && x1p < x0p),
    ] {
        pen.fill(
            &[
                (x - 4.5, y_bar - 8.0),
                (x + 4.5, y_bar - 8.0),
                (x, y_bar - 1.0),
            ],
            text_c,
        )?;
        // Off the scale (a squeezed film can exceed Ps): say so, and keep it inside.
        let p = if name == "P0" { sc.p0 } else { sc.p1 };
        let label = if p > sc.ps {
            format!("{name} > Ps")
        } else if p < sc.pa {
            format!("{name} < Pa")
        } else {
            name.to_string()
        };
        let tw = text_width(&label, F_SMALL);
        let (tx, hpos) = if left || x + 6.0 + tw > bar_x1 {
            (x - 6.0, HPos::Right)
        } else {
            (x + 6.0, HPos::Left)
        };
        pen.label(
            &label,
            (tx, y_bar - 5.0),
            F_SMALL,
            true,
            text_c,
            hpos,
            VPos::Center,
        )?;
    }

    root.present().map_err(backend_err)?;
    Ok(SchematicInfo {
        membrane_factor,
        gap_factor,
        gap_clipped,
    })
}
