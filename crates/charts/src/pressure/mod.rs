//! The pressure map of the 2-D film: a heat map of p(x, y) over the whole pad (the
//! solved quarter mirrored), the groove loop and the orifices outlined, and a colour
//! bar in MPa. Generic over [`DrawingBackend`]; [`pressure_at`] is the pure hover
//! helper and [`PressureLayout::to_xy`] turns a pointer position into pad coordinates.
//!
//! The input [`PressureMap`] is this crate's own type (grid dimensions, spacing, values
//! in Pa, geometry in m): the page converts the model's field into it. Like every
//! single drawing it is a [`crate::Chart`] ([`crate::draw_chart`],
//! [`crate::render_chart_svg`]); [`describe_pressure`] and [`pressure_table`] give it in
//! words and as a table, like the steady charts' [`crate::describe()`] and
//! [`crate::table()`].
//!
//! Files: this one the drawing (title, outlines, colour bar); `field` the map's data,
//! checks and hover helper; `heat` the heat map; `describe` the text and the table.

mod describe;
mod field;
mod heat;

pub use describe::{describe_pressure, pressure_table, PRESSURE_CAPTION, TABLE_NODES};
pub use field::{pressure_at, PressureLayout, PressureMap};
pub use heat::HeatImage;

use crate::figure::Style;
use crate::pen::backend_err;
use crate::schematic::pressure_color;
use crate::ChartError;
use plotters::coord::Shift;
use plotters::prelude::{Circle, DrawingArea, DrawingBackend, PathElement, Rectangle};
use plotters::style::text_anchor::{HPos, Pos, VPos};
use plotters::style::{Color, FontDesc, FontFamily, FontStyle, RGBColor, TextStyle};

/// Colour-bar tick values \[MPa\]: 3–6 round steps across (lo, hi).
pub fn ticks_mpa(lo: f64, hi: f64) -> Vec<f64> {
    let span = (hi - lo).max(1e-9);
    let raw = span / 4.0;
    let mag = 10f64.powf(raw.log10().floor());
    let m = [1.0, 2.0, 5.0, 10.0]
        .into_iter()
        .find(|m| span / (m * mag) <= 5.0)
        .unwrap_or(10.0);
    // n·m·10^e written as n·m / 10^−e for e < 0, so 0.3 prints and compares as 0.3.
    let value = |n: f64| {
        if mag < 1.0 {
            n * m / (1.0 / mag).round()
        } else {
            n * m * mag
        }
    };
    let first = (lo / (m * mag)).ceil();
    (0..)
        .map(|k| value(first + f64::from(k)))
        .take_while(|&v| v <= hi * (1.0 + 1e-12))
        .take(12)
        .collect()
}

/// Draw the pressure map on `root` (the whole area is cleared), its heat map as one
/// filled rectangle a block.
pub fn draw_pressure<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    map: &PressureMap,
) -> Result<PressureLayout, ChartError> {
    draw_with(root, map, |layout| heat::heat_map(root, map, layout))
}

/// [`draw_pressure`] with its heat map written by `put` as one image of the same pixels
/// (the page's canvas: one `putImageData` instead of ~12 800 rectangles, each a colour
/// string and a fill call; issue 13). `put`'s error is the backend's.
pub fn draw_pressure_image<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    map: &PressureMap,
    put: impl FnOnce(&HeatImage) -> Result<(), String>,
) -> Result<PressureLayout, ChartError> {
    draw_with(root, map, |layout| {
        put(&heat::heat_image(map, layout, colors(map.dark).0)).map_err(ChartError::Backend)
    })
}

/// Background and foreground of the map.
fn colors(dark: bool) -> (RGBColor, RGBColor) {
    if dark {
        (RGBColor(17, 24, 39), RGBColor(229, 231, 235))
    } else {
        (RGBColor(255, 255, 255), RGBColor(17, 24, 39))
    }
}

/// The map with its heat map painted by `heat` (after the title, before the outlines).
fn draw_with<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    map: &PressureMap,
    heat: impl FnOnce(&PressureLayout) -> Result<(), ChartError>,
) -> Result<PressureLayout, ChartError> {
    map.validate()?;
    let s = map.scale;
    let (wp, hp) = root.dim_in_pixel();
    let (w, h) = (f64::from(wp), f64::from(hp));
    if w < 200.0 * s || h < 120.0 * s {
        return Err(ChartError::AreaTooSmall {
            width: wp,
            height: hp,
            scale: s,
        });
    }
    let (bg, fg) = colors(map.dark);
    root.fill(&bg).map_err(backend_err)?;
    let lo = map.pa_pa;
    let hi = map
        .p_top_pa
        .unwrap_or_else(|| map.p_pa.iter().copied().fold(lo, f64::max))
        .max(lo * (1.0 + 1e-9));
    let font = |px: f64| {
        TextStyle::from(FontDesc::new(
            FontFamily::SansSerif,
            px * s,
            FontStyle::Normal,
        ))
        .color(&fg)
    };
    // Layout: title on top, colour bar on the right, the pad keeps its aspect.
    let (top, bottom, left, bar_w) = (22.0 * s, 8.0 * s, 8.0 * s, 64.0 * s);
    let (aw, ah) = (w - left - bar_w - 8.0 * s, h - top - bottom);
    let (hx, hy) = map.half();
    let k = (aw / (2.0 * hx)).min(ah / (2.0 * hy));
    let (pw, ph) = (2.0 * hx * k, 2.0 * hy * k);
    let (l, t) = (left + (aw - pw) / 2.0, top + (ah - ph) / 2.0);
    let layout = PressureLayout {
        pad_px: (l, t, l + pw, t + ph),
        half_m: (hx, hy),
        range_pa: (lo, hi),
    };
    root.draw_text(
        "pressure p(x, y), whole pad",
        &font(13.0).pos(Pos::new(HPos::Left, VPos::Top)),
        (left as i32, (4.0 * s) as i32),
    )
    .map_err(backend_err)?;
    heat(&layout)?;
    outlines(root, map, &layout, &fg)?;
    draw_bar(
        root,
        map,
        (l + pw + 16.0 * s, t, 14.0 * s, ph),
        (lo, hi),
        &fg,
    )?;
    Ok(layout)
}

/// The pad's edge, the groove loop and the four orifices, outlined in `fg`.
fn outlines<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    map: &PressureMap,
    layout: &PressureLayout,
    fg: &RGBColor,
) -> Result<(), ChartError> {
    let s = map.scale;
    let (l, t, r, b) = layout.pad_px;
    let (hx, hy) = layout.half_m;
    let px = |x: f64, y: f64| {
        (
            (l + (x + hx) / (2.0 * hx) * (r - l)) as i32,
            (t + (hy - y) / (2.0 * hy) * (b - t)) as i32,
        )
    };
    let outline = fg.stroke_width((1.5 * s).max(1.0) as u32);
    let rect = |a: f64, b: f64| vec![px(-a, -b), px(a, -b), px(a, b), px(-a, b), px(-a, -b)];
    root.draw(&PathElement::new(rect(hx, hy), outline))
        .map_err(backend_err)?;
    let (la, lb) = (map.loop_m.0 / 2.0, map.loop_m.1 / 2.0);
    root.draw(&PathElement::new(rect(la, lb), outline))
        .map_err(backend_err)?;
    let k = (r - l) / (2.0 * hx);
    let rad = ((map.orifice_d_m / 2.0 * k) as i32).max((3.0 * s) as i32);
    for (x, y) in [(la, 0.0), (-la, 0.0), (0.0, lb), (0.0, -lb)] {
        root.draw(&Circle::new(px(x, y), rad, outline))
            .map_err(backend_err)?;
    }
    Ok(())
}

/// The colour bar at (x, y, width, height) px with MPa ticks.
fn draw_bar<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    map: &PressureMap,
    (x, y, bw, bh): (f64, f64, f64, f64),
    (lo, hi): (f64, f64),
    fg: &RGBColor,
) -> Result<(), ChartError> {
    let s = map.scale;
    let steps = 48;
    for i in 0..steps {
        let f0 = i as f64 / steps as f64;
        let (y1, y0) = (
            y + bh * (1.0 - f0),
            y + bh * (1.0 - f0 - 1.0 / steps as f64),
        );
        let col = pressure_color(f0 + 0.5 / steps as f64);
        root.draw(&Rectangle::new(
            [(x as i32, y0 as i32), ((x + bw) as i32, y1.ceil() as i32)],
            col.filled(),
        ))
        .map_err(backend_err)?;
    }
    let font = TextStyle::from(FontDesc::new(
        FontFamily::SansSerif,
        11.0 * s,
        FontStyle::Normal,
    ))
    .color(fg);
    for t in ticks_mpa(lo * 1e-6, hi * 1e-6) {
        let py = y + bh * (1.0 - (t * 1e6 - lo) / (hi - lo));
        root.draw(&PathElement::new(
            vec![
                ((x + bw) as i32, py as i32),
                ((x + bw + 4.0 * s) as i32, py as i32),
            ],
            fg.stroke_width(1),
        ))
        .map_err(backend_err)?;
        root.draw_text(
            &format!("{t:.2}"),
            &font.pos(Pos::new(HPos::Left, VPos::Center)),
            ((x + bw + 6.0 * s) as i32, py as i32),
        )
        .map_err(backend_err)?;
    }
    root.draw_text(
        "p [MPa]",
        &font.pos(Pos::new(HPos::Left, VPos::Bottom)),
        ((x - 4.0 * s) as i32, (y - 3.0 * s) as i32),
    )
    .map_err(backend_err)?;
    Ok(())
}

/// Draw the map on `root` and present it: the pressure map as a [`crate::Chart`]
/// ([`crate::draw_chart`] on a canvas, [`crate::render_chart_svg`] for its SVG). The
/// map keeps its own colours and text sizes, so `style` (the view's theme, scale and
/// SVG font factor) changes nothing: the canvas and the SVG draw the same picture as
/// [`draw_pressure`] always has.
pub(crate) fn draw_styled<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    map: &PressureMap,
    _style: &Style,
) -> Result<PressureLayout, ChartError> {
    let layout = draw_pressure(root, map)?;
    root.present().map_err(backend_err)?;
    Ok(layout)
}

/// The map as an SVG document of `width` × `height` px (the same document as
/// [`crate::render_chart_svg`]`(map, width, height)`).
pub fn render_pressure_svg(
    map: &PressureMap,
    width: u32,
    height: u32,
) -> Result<(String, PressureLayout), ChartError> {
    crate::svg::svg_with::<crate::svg::SvgAlone, _, _>(width, height, |root| {
        draw_styled(root, map, &Style::default())
    })
}
