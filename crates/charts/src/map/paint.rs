//! Painting the map: cells, threshold line, crosshair, optimum, frame and colour bar
//! over the axes and legend that [`crate::figure::paint_figure`] draws.

use super::scene::{MapLayout, MapScene, COLORBAR_LABEL};
use crate::figure::{backend_err, mix, paint_figure, Figure, Style};
use crate::theme::Theme;
use crate::ChartError;
use aeropad_model::design::Class;
use plotters::coord::Shift;
use plotters::drawing::DrawingArea;
use plotters::element::{Circle, PathElement, Polygon, Rectangle, Text};
use plotters::prelude::DrawingBackend;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use plotters::style::{Color, FontDesc, FontFamily, FontStyle, RGBColor, ShapeStyle, TextStyle};

/// Width of the colour bar's column \[CSS px\].
const BAR_COLUMN: f64 = 66.0;
/// Lightest shade (a cell with no band) as a fraction of the class colour.
const SHADE_MIN: f64 = 0.22;

/// The full colour of a class: `none` grey, `compensated` blue, `overcompensated` the
/// negative-stiffness red of the steady charts.
pub fn class_color(class: Class, theme: &Theme) -> RGBColor {
    match class {
        Class::Unregulated => theme.passive,
        Class::Compensated => theme.palette[0],
        Class::Overcompensated => theme.negative,
    }
}

/// A class colour shaded by band fraction `t` ∈ \[0, 1\] (0: faint, 1: full).
fn shaded(class: Class, t: f64, theme: &Theme) -> RGBColor {
    let t = if t.is_finite() {
        t.clamp(0.0, 1.0)
    } else {
        0.0
    };
    mix(
        theme.background,
        class_color(class, theme),
        SHADE_MIN + (1.0 - SHADE_MIN) * t,
    )
}

type R = Result<(), ChartError>;

fn ip(p: (f64, f64)) -> (i32, i32) {
    (p.0.round() as i32, p.1.round() as i32)
}

pub(super) fn paint<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    scene: &MapScene,
    fig: &Figure,
    style: &Style,
) -> Result<MapLayout, ChartError> {
    let s = style.scale;
    let (w, h) = root.dim_in_pixel();
    let bar_w = (BAR_COLUMN * s).round() as u32;
    if w <= 3 * bar_w || h < 120 {
        return Err(ChartError::AreaTooSmall {
            width: w,
            height: h,
            scale: s,
        });
    }
    let (left, right) = root.split_horizontally(w - bar_w);
    let axes = paint_figure(&left, fig, style)?;
    right.fill(&style.theme.background).map_err(backend_err)?;
    let layout = MapLayout {
        plot: axes.plot,
        spec: scene.spec,
    };
    let max_band = scene.max_band();
    let map = Painter {
        root,
        scene,
        layout,
        style,
    };
    map.cells(max_band)?;
    map.threshold()?;
    map.marks()?;
    let p = layout.plot;
    let frame = ShapeStyle {
        color: style.theme.axis.to_rgba(),
        filled: false,
        stroke_width: (s.round() as u32).max(1),
    };
    root.draw(&Rectangle::new(
        [(p.left, p.top), (p.right, p.bottom)],
        frame,
    ))
    .map_err(backend_err)?;
    map.colour_bar(max_band, w - bar_w)?;
    Ok(layout)
}

/// What every layer of one map is painted with: the area, the scene, where the plot
/// went and the style.
struct Painter<'a, DB: DrawingBackend> {
    root: &'a DrawingArea<DB, Shift>,
    scene: &'a MapScene,
    layout: MapLayout,
    style: &'a Style,
}

impl<DB: DrawingBackend> Painter<'_, DB> {
    /// The cells, each in its class colour shaded by its band width over `max_band`.
    fn cells(&self, max_band: f64) -> R {
        let (root, scene, layout, style) = (self.root, self.scene, &self.layout, self.style);
        let theme = &style.theme;
        let n = scene.spec.n;
        for j in 0..n {
            for i in 0..n {
                let Some(c) = scene.shown(i, j) else { continue };
                let t = if max_band > 0.0 {
                    c.band_width() / max_band
                } else {
                    0.0
                };
                let (l, t_, r, b) = layout.cell_rect(i, j);
                let st = shaded(c.class, t, theme).filled();
                root.draw(&Rectangle::new([ip((l, t_)), ip((r, b))], st))
                    .map_err(backend_err)?;
            }
        }
        Ok(())
    }

    /// The threshold polyline, cut where tune found nothing and clipped to the plot's
    /// left and right edges (k_m outside the slider range).
    fn threshold(&self) -> R {
        let (root, scene, layout, style) = (self.root, self.scene, &self.layout, self.style);
        let s = style.scale;
        let (l, r) = (layout.plot.left as f64, layout.plot.right as f64);
        let mut runs: Vec<Vec<(f64, f64)>> = vec![Vec::new()];
        let mut prev: Option<(f64, f64)> = None;
        for &(xn, km) in &scene.threshold {
            let Some(km) = km.filter(|k| k.is_finite() && *k > 0.0) else {
                runs.push(Vec::new());
                prev = None;
                continue;
            };
            let q = layout.to_px(km, xn);
            if let Some(p) = prev {
                if let Some((a, b)) = clip_x(p, q, l, r) {
                    let run = runs
                        .last_mut()
                        .unwrap_or_else(|| unreachable!("never empty"));
                    if run.last() != Some(&a) {
                        if !run.is_empty() {
                            runs.push(Vec::new());
                        }
                        runs.last_mut().unwrap_or_else(|| unreachable!()).push(a);
                    }
                    runs.last_mut().unwrap_or_else(|| unreachable!()).push(b);
                }
            }
            prev = Some(q);
        }
        let halo = ShapeStyle {
            color: style.theme.background.to_rgba(),
            filled: false,
            stroke_width: (4.5 * s).round().max(1.0) as u32,
        };
        let core = ShapeStyle {
            color: style.theme.fold.to_rgba(),
            filled: false,
            stroke_width: (2.0 * s).round().max(1.0) as u32,
        };
        for run in runs.iter().filter(|r| r.len() >= 2) {
            let pts: Vec<(i32, i32)> = run.iter().copied().map(ip).collect();
            root.draw(&PathElement::new(pts.clone(), halo))
                .map_err(backend_err)?;
            root.draw(&PathElement::new(pts, core))
                .map_err(backend_err)?;
        }
        Ok(())
    }
    /// Crosshair at the current setting and the optimum diamond.
    fn marks(&self) -> R {
        let (root, scene, layout, style) = (self.root, self.scene, &self.layout, self.style);
        let s = style.scale;
        let th = &style.theme;
        let p = layout.plot;
        let inside = |(x, y): (f64, f64)| {
            x >= p.left as f64 && x <= p.right as f64 && y >= p.top as f64 && y <= p.bottom as f64
        };
        if let Some((km, xn)) = scene.current {
            let c = layout.to_px(km, xn);
            if inside(c) {
                let thin = ShapeStyle {
                    color: th.operating.mix(0.7),
                    filled: false,
                    stroke_width: s.round().max(1.0) as u32,
                };
                let (cx, cy) = ip(c);
                for seg in [[(p.left, cy), (p.right, cy)], [(cx, p.top), (cx, p.bottom)]] {
                    root.draw(&PathElement::new(seg.to_vec(), thin))
                        .map_err(backend_err)?;
                }
                let ring = ShapeStyle {
                    color: th.operating.to_rgba(),
                    filled: false,
                    stroke_width: (2.0 * s).round().max(1.0) as u32,
                };
                root.draw(&Circle::new((cx, cy), (8.0 * s).round() as i32, ring))
                    .map_err(backend_err)?;
            }
        }
        if let Some((km, xn)) = scene.optimum {
            let (x, y) = layout.to_px(km, xn);
            if inside((x, y)) {
                let d = 8.0 * s;
                let pts = vec![
                    ip((x, y - d)),
                    ip((x + d, y)),
                    ip((x, y + d)),
                    ip((x - d, y)),
                ];
                root.draw(&Polygon::new(pts.clone(), th.marker.filled()))
                    .map_err(backend_err)?;
                let mut closed = pts;
                closed.push(closed[0]);
                let edge = ShapeStyle {
                    color: th.background.to_rgba(),
                    filled: false,
                    stroke_width: (1.5 * s).round().max(1.0) as u32,
                };
                root.draw(&PathElement::new(closed, edge))
                    .map_err(backend_err)?;
            }
        }
        Ok(())
    }
    /// The colour bar at `x0`: band width from 0 to the largest band `max_band`, in the
    /// compensated colour.
    fn colour_bar(&self, max_band: f64, x0: u32) -> R {
        let (root, layout, style) = (self.root, &self.layout, self.style);
        let s = style.scale;
        let th = &style.theme;
        let p = layout.plot;
        let (bl, br) = (x0 as f64 + 8.0 * s, x0 as f64 + 22.0 * s);
        let (top, bottom) = (p.top as f64, p.bottom as f64);
        let steps = 32;
        for k in 0..steps {
            let t = (k as f64 + 0.5) / steps as f64;
            let y1 = bottom - (bottom - top) * k as f64 / steps as f64;
            let y0 = bottom - (bottom - top) * (k + 1) as f64 / steps as f64;
            let c = shaded(Class::Compensated, t, th);
            root.draw(&Rectangle::new([ip((bl, y0)), ip((br, y1))], c.filled()))
                .map_err(backend_err)?;
        }
        let edge = ShapeStyle {
            color: th.axis.to_rgba(),
            filled: false,
            stroke_width: s.round().max(1.0) as u32,
        };
        root.draw(&Rectangle::new([ip((bl, top)), ip((br, bottom))], edge))
            .map_err(backend_err)?;
        let ticks: Vec<f64> = if max_band > 0.0 {
            vec![0.0, 0.5 * max_band, max_band]
        } else {
            vec![0.0]
        };
        for v in ticks {
            let frac = if max_band > 0.0 { v / max_band } else { 0.0 };
            let y = bottom - frac * (bottom - top);
            let st = text_style(style, 10.0, th.text, Pos::new(HPos::Left, VPos::Center));
            root.draw(&Text::new(band_label(v), ip((br + 3.0 * s, y)), st))
                .map_err(backend_err)?;
        }
        let st = text_style(style, 10.0, th.muted, Pos::new(HPos::Right, VPos::Bottom));
        let right = x0 as f64 + BAR_COLUMN * s - 2.0 * s;
        root.draw(&Text::new(
            COLORBAR_LABEL.to_string(),
            ip((right, top - 4.0 * s)),
            st,
        ))
        .map_err(backend_err)?;
        Ok(())
    }
}

/// A colour-bar label: whole newtons from 10 N up, one decimal below.
fn band_label(v: f64) -> String {
    if v >= 10.0 {
        format!("{v:.0}")
    } else {
        format!("{v:.1}")
    }
}

/// The part of segment p → q with l ≤ x ≤ r.
fn clip_x(p: (f64, f64), q: (f64, f64), l: f64, r: f64) -> Option<((f64, f64), (f64, f64))> {
    let at = |x: f64| {
        if q.0 == p.0 {
            p.1
        } else {
            p.1 + (x - p.0) / (q.0 - p.0) * (q.1 - p.1)
        }
    };
    let (x0, x1) = (p.0.min(q.0).max(l), p.0.max(q.0).min(r));
    if !(x0 <= x1) {
        return None;
    }
    let (a, b) = if p.0 <= q.0 { (x0, x1) } else { (x1, x0) };
    Some(((a, at(a)), (b, at(b))))
}

fn text_style(style: &Style, size: f64, color: RGBColor, pos: Pos) -> TextStyle<'static> {
    let font = FontDesc::new(
        FontFamily::SansSerif,
        size * style.scale * style.font_factor,
        FontStyle::Normal,
    );
    TextStyle {
        font,
        color: color.to_backend_color(),
        pos,
    }
}
