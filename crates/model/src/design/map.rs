//! The design map over the slider ranges of k_m (log) and x_n (linear): one pure
//! function per cell, a coarse-to-fine cell order, and tune's threshold line.
//!
//! A caller (the CLI, or the page's worker pool) builds a [`MapSpec`], asks
//! [`coarse_to_fine`] for the cell indices level by level, computes each cell with
//! [`MapSpec::cell`] (independent of every other cell, so any worker can take any
//! cell, and cancelling is simply not asking for the next one), and draws what it
//! has after each level.

use super::band::{flat_band, FlatBand};
use super::class::{classify_traced, Class, NoneReason};
use crate::error::SolveError;
use crate::params::{self, Params};
use crate::steady::{solve_curve, CurveOptions};
use crate::tune::km_for_infinite_stiffness;
use serde::{Deserialize, Serialize};

/// Curve resolution of a map cell: coarser than the display curve (≈ 0.2 ms a curve
/// natively), fine enough for the class and a band of a few tenths of a µm.
pub const MAP_CURVE: CurveOptions = CurveOptions {
    h_min: 0.5e-6,
    h_max: 40e-6,
    min_points: 60,
    max_points: 400,
};

/// Default window of the flat band: 0.2 µm total.
pub const DEFAULT_DELTA: f64 = 0.2e-6;

/// One cell of the map. SI units.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MapCell {
    /// Membrane stiffness at the cell centre \[N/m\].
    pub km: f64,
    /// Nozzle preload at the cell centre \[m\].
    pub xn: f64,
    /// The class.
    pub class: Class,
    /// Why the class is `none` (`None` otherwise).
    pub reason: Option<NoneReason>,
    /// The flat band for the map's δ, if the curve has one.
    pub band: Option<FlatBand>,
}

impl MapCell {
    /// Band width F₂ − F₁ \[N\] (0 without a band).
    pub fn band_width(&self) -> f64 {
        self.band.map_or(0.0, |b| b.width())
    }
}

/// The grid of a map: `n` × `n` cells over the slider ranges of [`crate::KEYS`]
/// (k_m log-spaced, x_n linear), cell (i, j) at k_m index i, x_n index j.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct MapSpec {
    /// Cells per side (≥ 1).
    pub n: usize,
    /// k_m range \[N/m\] (edges of the outer cells).
    pub km_range: (f64, f64),
    /// x_n range \[m\] (edges of the outer cells).
    pub xn_range: (f64, f64),
    /// Flat-band window δ \[m\].
    pub delta: f64,
    /// Curve resolution of each cell.
    pub curve: CurveOptions,
}

/// The slider range of a key in SI units.
fn slider_si(key: &str) -> (f64, f64) {
    let k = params::key(key).unwrap_or_else(|| unreachable!("key {key} is in KEYS"));
    (k.to_si(k.slider.0), k.to_si(k.slider.1))
}

impl MapSpec {
    /// `n` × `n` cells over the slider ranges of k_m and x_n, δ = [`DEFAULT_DELTA`],
    /// [`MAP_CURVE`] resolution.
    pub fn new(n: usize) -> MapSpec {
        MapSpec {
            n: n.max(1),
            km_range: slider_si("km"),
            xn_range: slider_si("xn"),
            delta: DEFAULT_DELTA,
            curve: MAP_CURVE,
        }
    }

    /// k_m at fraction `f` ∈ \[0, 1\] of the (log) axis \[N/m\].
    pub fn km_at(&self, f: f64) -> f64 {
        let (a, b) = self.km_range;
        (a.ln() + f * (b.ln() - a.ln())).exp()
    }

    /// x_n at fraction `f` ∈ \[0, 1\] of the axis \[m\].
    pub fn xn_at(&self, f: f64) -> f64 {
        let (a, b) = self.xn_range;
        a + f * (b - a)
    }

    /// k_m at the centre of column `i` \[N/m\].
    pub fn km(&self, i: usize) -> f64 {
        self.km_at((i as f64 + 0.5) / self.n as f64)
    }

    /// x_n at the centre of row `j` \[m\].
    pub fn xn(&self, j: usize) -> f64 {
        self.xn_at((j as f64 + 0.5) / self.n as f64)
    }

    /// Cell (i, j) for the other parameters of `params` (see [`cell`]).
    pub fn cell(&self, params: &Params, i: usize, j: usize) -> Result<MapCell, SolveError> {
        cell(params, self.km(i), self.xn(j), self.delta, &self.curve)
    }

    /// The threshold line: for each row's x_n, tune's k_m ([`threshold_km`]), as
    /// (x_n \[m\], k_m \[N/m\]) — the input of the map chart's line. About 50 tuning
    /// curves per row: compute it apart from the cells (e.g. after the first levels).
    pub fn threshold(&self, params: &Params) -> Vec<(f64, Option<f64>)> {
        (0..self.n)
            .map(|j| (self.xn(j), threshold_km(params, self.xn(j))))
            .collect()
    }

    /// Every cell, row by row (x_n outer, k_m inner), computed in coarse-to-fine order;
    /// `keep_going(done, total)` is asked before each cell and stops the map (returning
    /// `None`) when false.
    pub fn compute(
        &self,
        params: &Params,
        mut keep_going: impl FnMut(usize, usize) -> bool,
    ) -> Result<Option<Vec<MapCell>>, SolveError> {
        let total = self.n * self.n;
        let mut cells: Vec<Option<MapCell>> = vec![None; total];
        let mut done = 0;
        for level in coarse_to_fine(self.n) {
            for (i, j) in level {
                if !keep_going(done, total) {
                    return Ok(None);
                }
                cells[j * self.n + i] = Some(self.cell(params, i, j)?);
                done += 1;
            }
        }
        Ok(Some(cells.into_iter().flatten().collect()))
    }
}

/// One map cell: the curve of `params` with k_m = `km` \[N/m\] and x_n = `xn` \[m\],
/// traced at resolution `curve`, classified, with its flat band for window `delta`
/// \[m\]. A curve that cannot be resolved is a `none` cell with that reason; parameter
/// errors and other solver failures are returned.
pub fn cell(
    params: &Params,
    km: f64,
    xn: f64,
    delta: f64,
    curve: &CurveOptions,
) -> Result<MapCell, SolveError> {
    let p = Params { km, xn, ..*params };
    let traced = solve_curve(&p, curve);
    let classified = classify_traced(&traced)?;
    let band = traced.ok().and_then(|c| flat_band(&c, delta));
    Ok(MapCell {
        km,
        xn,
        class: classified.class,
        reason: classified.reason,
        band,
    })
}

/// The cells of an `n` × `n` map level by level, coarse to fine: level 0 holds the
/// cells whose indices are multiples of the largest power of two below `n` (stride
/// s), each next level halves the stride and holds only cells not yet given. Every
/// cell appears exactly once; a picture after level k has a computed cell in every
/// s_k × s_k block (the parent (i − i mod s, j − j mod s) can stand in for the others).
pub fn coarse_to_fine(n: usize) -> Vec<Vec<(usize, usize)>> {
    let mut stride = 1usize;
    while stride * 2 < n {
        stride *= 2;
    }
    let mut levels = Vec::new();
    let mut first = true;
    loop {
        let mut level = Vec::new();
        for j in (0..n).step_by(stride) {
            for i in (0..n).step_by(stride) {
                let coarser = !first && i % (2 * stride) == 0 && j % (2 * stride) == 0;
                if !coarser {
                    level.push((i, j));
                }
            }
        }
        levels.push(level);
        first = false;
        if stride == 1 {
            break;
        }
        stride /= 2;
    }
    levels
}

/// The threshold line at one x_n \[m\]: tune's k_m at which the S-bend just vanishes
/// (the compensated / overcompensated boundary) \[N/m\], or `None` where tuning finds
/// none in the key's allowed range.
pub fn threshold_km(params: &Params, xn: f64) -> Option<f64> {
    km_for_infinite_stiffness(&Params { xn, ..*params }).ok()
}
