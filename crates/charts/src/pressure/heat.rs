//! The pressure map's heat map: blocks of at least 3 CSS px, at most ~160 across the
//! pad, each filled with the colour of the field at its centre. Drawn as one rectangle
//! a block ([`heat_map`], any backend) or as one image of the same pixels
//! ([`heat_image`], for a surface that writes pixels at once).

use super::field::{interpolate, PressureLayout, PressureMap};
use crate::pen::backend_err;
use crate::schematic::pressure_color;
use crate::ChartError;
use plotters::coord::Shift;
use plotters::prelude::{DrawingArea, DrawingBackend, Rectangle};
use plotters::style::{Color, RGBColor};

/// One block: backend pixels `from` (inclusive) to `to` (exclusive), as a canvas fills
/// a rectangle at integer coordinates.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Block {
    from: (i32, i32),
    to: (i32, i32),
    color: RGBColor,
}

/// The heat map as pixels: `size` = (w, h) opaque RGBA pixels, row by row, whose top
/// left pixel is backend pixel `at`.
#[derive(Debug, Clone, PartialEq)]
pub struct HeatImage {
    /// Backend pixel of the image's top left corner.
    pub at: (i32, i32),
    /// Width and height \[px\].
    pub size: (u32, u32),
    /// 4 bytes (r, g, b, 255) a pixel.
    pub rgba: Vec<u8>,
}

/// The blocks, row by row, left to right (a block whose centre lies off the pad is left out).
fn blocks(map: &PressureMap, layout: &PressureLayout) -> Vec<Block> {
    let (l, t, r, b) = layout.pad_px;
    let (pw, ph) = (r - l, b - t);
    let (lo, hi) = layout.range_pa;
    let block = (pw / 160.0).max(3.0 * map.scale);
    let (cols, rows) = ((pw / block).ceil() as usize, (ph / block).ceil() as usize);
    let at = |row: usize, c: usize| {
        let (x0, y0) = (l + c as f64 * block, t + row as f64 * block);
        let (x1, y1) = ((x0 + block).min(r), (y0 + block).min(b));
        let (x, y) = layout.to_xy(0.5 * (x0 + x1), 0.5 * (y0 + y1))?;
        let p = interpolate(map, x, y).unwrap_or(lo);
        Some(Block {
            from: (x0 as i32, y0 as i32),
            to: (x1.ceil() as i32, y1.ceil() as i32),
            color: pressure_color((p - lo) / (hi - lo)),
        })
    };
    (0..rows)
        .flat_map(|row| (0..cols).filter_map(move |c| at(row, c)))
        .collect()
}

/// The heat map as one filled rectangle a block.
pub(super) fn heat_map<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    map: &PressureMap,
    layout: &PressureLayout,
) -> Result<(), ChartError> {
    for b in blocks(map, layout) {
        root.draw(&Rectangle::new([b.from, b.to], b.color.filled()))
            .map_err(backend_err)?;
    }
    Ok(())
}

/// The pixels [`heat_map`] paints (blocks in the same order, a later one over an
/// earlier one where they share a column or row), over the blocks' bounding box; a
/// pixel no block covers keeps `bg`, the colour the map was cleared with.
pub(super) fn heat_image(map: &PressureMap, layout: &PressureLayout, bg: RGBColor) -> HeatImage {
    let blocks = blocks(map, layout);
    let x0 = blocks.iter().map(|b| b.from.0).min().unwrap_or(0);
    let y0 = blocks.iter().map(|b| b.from.1).min().unwrap_or(0);
    let x1 = blocks.iter().map(|b| b.to.0).max().unwrap_or(x0).max(x0);
    let y1 = blocks.iter().map(|b| b.to.1).max().unwrap_or(y0).max(y0);
    let (w, h) = ((x1 - x0) as usize, (y1 - y0) as usize);
    let mut rgba = [bg.0, bg.1, bg.2, 255].repeat(w * h);
    for b in &blocks {
        let px = [b.color.0, b.color.1, b.color.2, 255];
        for y in (b.from.1 - y0) as usize..(b.to.1 - y0) as usize {
            let row = y * w;
            for x in (b.from.0 - x0) as usize..(b.to.0 - x0) as usize {
                rgba[4 * (row + x)..4 * (row + x + 1)].copy_from_slice(&px);
            }
        }
    }
    HeatImage {
        at: (x0, y0),
        size: (w as u32, h as u32),
        rgba,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use aeropad_model::film2d::solve_field;
    use aeropad_model::Params;

    /// Colour of backend pixel (x, y) after filling `blocks` in order, else `bg`.
    fn painted(blocks: &[Block], bg: RGBColor, x: i32, y: i32) -> RGBColor {
        let inside =
            |b: &&Block| (b.from.0..b.to.0).contains(&x) && (b.from.1..b.to.1).contains(&y);
        blocks.iter().rev().find(inside).map_or(bg, |b| b.color)
    }

    #[test]
    fn the_image_holds_the_pixels_the_blocks_paint() {
        let p = Params::default();
        let s = solve_field(&p, 0.45e6, 12e-6, 0.5e-3).expect("field");
        let bg = RGBColor(255, 255, 255);
        for (scale, pad_px) in [
            (1.0, (8.3, 22.0, 240.7, 138.2)),
            (2.0, (16.0, 44.5, 481.0, 276.5)),
        ] {
            let map = PressureMap {
                p_top_pa: Some(0.45e6),
                scale,
                ..PressureMap::from_field(&s, &p)
            };
            let layout = PressureLayout {
                pad_px,
                half_m: map.half(),
                range_pa: (map.pa_pa, 0.45e6),
            };
            let img = heat_image(&map, &layout, bg);
            let blocks = blocks(&map, &layout);
            assert_eq!(img.at, (pad_px.0 as i32, pad_px.1 as i32));
            let (w, h) = img.size;
            assert_eq!(img.rgba.len(), 4 * (w * h) as usize);
            for y in 0..h as i32 {
                for x in 0..w as i32 {
                    let i = 4 * (y as usize * w as usize + x as usize);
                    let c = painted(&blocks, bg, img.at.0 + x, img.at.1 + y);
                    assert_eq!(
                        img.rgba[i..i + 4],
                        [c.0, c.1, c.2, 255],
                        "({x}, {y}) at scale {scale}"
                    );
                }
            }
        }
    }
}
