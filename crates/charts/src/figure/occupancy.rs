//! A coarse grid of the pixels covered by data, to put labels and notes where they
//! hide the least.

use crate::pen::{DrawResult, Pen};
use plotters::prelude::DrawingBackend;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use plotters::style::{FontStyle, RGBAColor};

/// Cost of a label box that leaves the plot area.
pub(crate) const OUT_OF_AREA: usize = 10_000;

/// Coarse grid of the pixels covered by data (lines, markers), to place labels where
/// they hide the least. Boxes leaving the bounds count as fully covered.
#[derive(Clone)]
pub(crate) struct Occupancy {
    cell: f64,
    cols: usize,
    rows: usize,
    bits: Vec<bool>,
    /// Labels must stay inside this rectangle (x0, y0, x1, y1): the plot area.
    bounds: (f64, f64, f64, f64),
}

impl Occupancy {
    pub(crate) fn new(w: u32, h: u32, cell: f64, bounds: (f64, f64, f64, f64)) -> Self {
        let cell = cell.max(1.0);
        let cols = (w as f64 / cell).ceil().max(1.0) as usize;
        let rows = (h as f64 / cell).ceil().max(1.0) as usize;
        Occupancy {
            cell,
            cols,
            rows,
            bits: vec![false; cols * rows],
            bounds,
        }
    }

    pub(crate) fn cell_of(&self, x: f64, y: f64) -> Option<(usize, usize)> {
        let (c, r) = ((x / self.cell).floor(), (y / self.cell).floor());
        (c >= 0.0 && r >= 0.0 && (c as usize) < self.cols && (r as usize) < self.rows)
            .then_some((c as usize, r as usize))
    }

    pub(crate) fn mark_box(&mut self, (x0, y0, x1, y1): (f64, f64, f64, f64)) {
        let clampc =
            |v: f64, n: usize| ((v / self.cell).floor().max(0.0) as usize).min(n.saturating_sub(1));
        let (c0, c1) = (clampc(x0, self.cols), clampc(x1, self.cols));
        let (r0, r1) = (clampc(y0, self.rows), clampc(y1, self.rows));
        for r in r0..=r1 {
            for c in c0..=c1 {
                self.bits[r * self.cols + c] = true;
            }
        }
    }

    pub(crate) fn mark_polyline(&mut self, pts: &[(f64, f64)], half_width: f64) {
        let step = self.cell * 0.5;
        for w in pts.windows(2) {
            let (a, b) = (w[0], w[1]);
            let len = ((b.0 - a.0).powi(2) + (b.1 - a.1).powi(2)).sqrt();
            let n = ((len / step).ceil() as usize).clamp(1, 100_000);
            for k in 0..=n {
                let f = k as f64 / n as f64;
                let (x, y) = (a.0 + f * (b.0 - a.0), a.1 + f * (b.1 - a.1));
                if half_width > self.cell {
                    self.mark_box((
                        x - half_width,
                        y - half_width,
                        x + half_width,
                        y + half_width,
                    ));
                } else if let Some((c, r)) = self.cell_of(x, y) {
                    self.bits[r * self.cols + c] = true;
                }
            }
        }
        if let [p] = pts {
            if let Some((c, r)) = self.cell_of(p.0, p.1) {
                self.bits[r * self.cols + c] = true;
            }
        }
    }

    /// Covered cells under the box (x, y, w, h); boxes leaving the area cost extra.
    pub(crate) fn cost(&self, x: f64, y: f64, w: f64, h: f64) -> usize {
        let (bx0, by0, bx1, by1) = self.bounds;
        let out_of_area = x < bx0 || y < by0 || x + w > bx1 || y + h > by1;
        let clampc =
            |v: f64, n: usize| ((v / self.cell).floor().max(0.0) as usize).min(n.saturating_sub(1));
        let (c0, c1) = (clampc(x, self.cols), clampc(x + w, self.cols));
        let (r0, r1) = (clampc(y, self.rows), clampc(y + h, self.rows));
        let mut n = 0;
        for r in r0..=r1 {
            for c in c0..=c1 {
                n += self.bits[r * self.cols + c] as usize;
            }
        }
        n + if out_of_area { OUT_OF_AREA } else { 0 }
    }

    /// The candidate top-left corner whose box covers the least data (first on ties).
    pub(crate) fn best(&self, candidates: &[(f64, f64)], w: f64, h: f64) -> (f64, f64) {
        candidates
            .iter()
            .copied()
            .min_by_key(|&(x, y)| self.cost(x, y, w, h))
            .unwrap_or((0.0, 0.0))
    }
}

/// Writes `label` (`tw` × `th` backend px) left-aligned at the freest of `candidates`,
/// in `look` (font size in backend px, weight, colour).
pub(crate) fn label_at_best<DB: DrawingBackend>(
    pen: &Pen<'_, DB>,
    occupied: &Occupancy,
    candidates: &[(f64, f64)],
    label: &str,
    (tw, th): (f64, f64),
    (font, weight, color): (f64, FontStyle, RGBAColor),
) -> DrawResult<()> {
    let (bx, by) = occupied.best(candidates, tw, th);
    pen.text(
        label,
        (bx, by + th / 2.0),
        font,
        weight,
        color,
        Pos::new(HPos::Left, VPos::Center),
        false,
    )
}
