//! What the design map shows ([`MapScene`]: the grid, the cells computed so far, the
//! threshold line, the current point and the optimum) and where it was drawn
//! ([`MapLayout`], the pure pixel ↔ cell arithmetic for hover and click).

use crate::axis::PixelRect;
use aeropad_model::design::{MapCell, MapSpec};

/// Legend text of the threshold line.
pub const LEGEND_THRESHOLD: &str = "threshold (tune: S-bend just vanishes)";
/// Legend text of the crosshair.
pub const LEGEND_CURRENT: &str = "current k_m, x_n";
/// Legend text of the optimum marker.
pub const LEGEND_OPTIMUM: &str = "design optimum";
/// Title of the map (and caption of its table).
pub const MAP_CAPTION: &str = "Design map: k_m × x_n";
/// Label of the colour bar.
pub const COLORBAR_LABEL: &str = "flat band [N]";
/// Label of the k_m axis (and the k_m column of the map's table).
pub const KM_AXIS_LABEL: &str = "membrane stiffness k_m [N/m]";
/// Label of the x_n axis (and the x_n column of the map's table).
pub const XN_AXIS_LABEL: &str = "nozzle preload x_n [µm]";

/// Everything the map shows. SI units, as the model's map types.
#[derive(Debug, Clone, PartialEq)]
pub struct MapScene {
    /// The grid (cells per side, axis ranges).
    pub spec: MapSpec,
    /// `spec.n²` entries, row by row (x_n outer, k_m inner); `None` = not computed yet.
    pub cells: Vec<Option<MapCell>>,
    /// Threshold line: (x_n \[m\], k_m \[N/m\]) per column where tune found one
    /// (`None` breaks the line).
    pub threshold: Vec<(f64, Option<f64>)>,
    /// Current (k_m \[N/m\], x_n \[m\]): the crosshair.
    pub current: Option<(f64, f64)>,
    /// Design optimum (k_m \[N/m\], x_n \[m\]).
    pub optimum: Option<(f64, f64)>,
    /// Dark theme.
    pub dark: bool,
    /// Backend pixels per CSS pixel. Default 1, range (0, 16].
    pub scale: f64,
    /// Draw the title. Default true.
    pub title: bool,
}

impl MapScene {
    /// An empty map over `spec` (no cells yet).
    pub fn new(spec: MapSpec) -> MapScene {
        MapScene {
            spec,
            cells: vec![None; spec.n * spec.n],
            threshold: Vec::new(),
            current: None,
            optimum: None,
            dark: false,
            scale: 1.0,
            title: true,
        }
    }

    /// The cell drawn at (i, j): its own if computed, else its nearest computed coarser
    /// parent (i − i mod s, j − j mod s) for s = 2, 4, 8, …
    pub fn shown(&self, i: usize, j: usize) -> Option<&MapCell> {
        let n = self.spec.n;
        let mut s = 1;
        while s < 2 * n {
            let (pi, pj) = (i - i % s, j - j % s);
            if let Some(Some(c)) = self.cells.get(pj * n + pi) {
                return Some(c);
            }
            s *= 2;
        }
        None
    }

    /// Largest band width among the computed cells \[N\] (the colour bar's top).
    pub fn max_band(&self) -> f64 {
        self.cells
            .iter()
            .flatten()
            .map(MapCell::band_width)
            .fold(0.0, f64::max)
    }

    /// Computed cells.
    pub fn done(&self) -> usize {
        self.cells.iter().flatten().count()
    }
}

/// Where the map was drawn: the plot rectangle and the grid, for [`MapLayout::pick`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MapLayout {
    /// Plot area \[backend px\].
    pub plot: PixelRect,
    /// The grid.
    pub spec: MapSpec,
}

impl MapLayout {
    /// The cell (i, j) under backend pixel (px, py), `None` outside the plot area.
    /// Pure: the same arithmetic as the drawing (x: ln k_m, y: x_n upwards).
    pub fn pick(&self, px: f64, py: f64) -> Option<(usize, usize)> {
        let p = self.plot;
        let (w, h) = (p.width() as f64, p.height() as f64);
        let fx = (px - p.left as f64) / w;
        let fy = (p.bottom as f64 - py) / h;
        if !(0.0..=1.0).contains(&fx) || !(0.0..=1.0).contains(&fy) {
            return None;
        }
        let n = self.spec.n;
        let idx = |f: f64| ((f * n as f64).floor() as usize).min(n - 1);
        Some((idx(fx), idx(fy)))
    }

    /// Backend pixel of (k_m \[N/m\], x_n \[m\]) (may lie outside the plot).
    pub fn to_px(&self, km: f64, xn: f64) -> (f64, f64) {
        let p = self.plot;
        let (a, b) = self.spec.km_range;
        let fx = (km.ln() - a.ln()) / (b.ln() - a.ln());
        let (c, d) = self.spec.xn_range;
        let fy = (xn - c) / (d - c);
        (
            p.left as f64 + fx * p.width() as f64,
            p.bottom as f64 - fy * p.height() as f64,
        )
    }

    /// The pixel rectangle of cell (i, j): (left, top, right, bottom), on whole pixels,
    /// so neighbouring cells share their edges exactly.
    pub fn cell_rect(&self, i: usize, j: usize) -> (f64, f64, f64, f64) {
        let p = self.plot;
        let n = self.spec.n as f64;
        let x = |k: usize| (p.left as f64 + k as f64 * p.width() as f64 / n).round();
        let y = |k: usize| (p.bottom as f64 - k as f64 * p.height() as f64 / n).round();
        (x(i), y(j + 1), x(i + 1), y(j))
    }
}
