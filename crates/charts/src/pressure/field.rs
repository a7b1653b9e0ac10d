//! The field the pressure map draws ([`PressureMap`]: the quarter pad's nodes in Pa and
//! the geometry), its checks, the pure hover helper [`pressure_at`], and where the pad
//! was drawn ([`PressureLayout`]).

use crate::ChartError;
use aeropad_model::film2d::FieldSolution;
use aeropad_model::Params;

/// The field on the quarter pad x ≥ 0, y ≥ 0 (node (0, 0) at the pad's centre).
#[derive(Debug, Clone, PartialEq)]
pub struct PressureMap {
    /// Nodes along x (0 … A/2).
    pub nx: usize,
    /// Nodes along y (0 … B/2).
    pub ny: usize,
    /// Node spacing \[m\].
    pub cell_m: f64,
    /// Pressure per node, index i·ny + j (y fastest) \[Pa\].
    pub p_pa: Vec<f64>,
    /// Ambient pressure (bottom of the colour bar) \[Pa\].
    pub pa_pa: f64,
    /// Top of the colour bar \[Pa\] (e.g. P1 or Ps); `None`: the field's maximum.
    pub p_top_pa: Option<f64>,
    /// Groove loop a × b \[m\].
    pub loop_m: (f64, f64),
    /// Orifice (pocket) diameter \[m\].
    pub orifice_d_m: f64,
    /// Backend pixels per CSS pixel.
    pub scale: f64,
    /// Dark theme.
    pub dark: bool,
}

/// Where the pad was drawn: its rectangle in backend pixels.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PressureLayout {
    /// Left, top, right, bottom of the pad \[px\].
    pub pad_px: (f64, f64, f64, f64),
    /// Pad half-lengths A/2, B/2 \[m\].
    pub half_m: (f64, f64),
    /// Colour bar range \[Pa\].
    pub range_pa: (f64, f64),
}

impl PressureLayout {
    /// Pad coordinates (x, y) \[m\] under the pixel (px, py), or `None` off the pad.
    pub fn to_xy(&self, px: f64, py: f64) -> Option<(f64, f64)> {
        let (l, t, r, b) = self.pad_px;
        if !(px >= l && px <= r && py >= t && py <= b) {
            return None;
        }
        let x = -self.half_m.0 + (px - l) / (r - l) * 2.0 * self.half_m.0;
        let y = self.half_m.1 - (py - t) / (b - t) * 2.0 * self.half_m.1;
        Some((x, y))
    }
}

impl PressureMap {
    /// The map of a 2-D film solution `sol` of the pad `params`: the quarter field, the
    /// colour bar from Pa to the solution's P1, light, at scale 1.
    pub fn from_field(sol: &FieldSolution, params: &Params) -> PressureMap {
        PressureMap {
            nx: sol.nodes.0,
            ny: sol.nodes.1,
            cell_m: sol.cell,
            p_pa: sol.p.clone(),
            pa_pa: params.pa,
            p_top_pa: Some(sol.p1),
            loop_m: (params.sup_a, params.sup_b),
            orifice_d_m: params.dp,
            scale: 1.0,
            dark: false,
        }
    }

    /// Pad half-lengths A/2, B/2 \[m\].
    pub fn half(&self) -> (f64, f64) {
        (
            (self.nx - 1) as f64 * self.cell_m,
            (self.ny - 1) as f64 * self.cell_m,
        )
    }

    /// [`ChartError::GridShape`] unless the grid has at least 2 × 2 nodes and a value
    /// for each, [`ChartError::BadScale`] for a scale outside (0, 16], or
    /// [`ChartError::BadValue`] naming the first input that is not finite and positive.
    pub(super) fn validate(&self) -> Result<(), ChartError> {
        if self.nx < 2 || self.ny < 2 || self.p_pa.len() != self.nx * self.ny {
            return Err(ChartError::GridShape {
                len: self.p_pa.len(),
                nx: self.nx,
                ny: self.ny,
            });
        }
        if !(self.scale.is_finite() && self.scale > 0.0 && self.scale <= 16.0) {
            return Err(ChartError::BadScale(self.scale));
        }
        let pos = |v: f64| v.is_finite() && v > 0.0;
        let first_bad = |v: &[f64]| v.iter().copied().find(|&v| !pos(v));
        for (field, bad) in [
            ("cell_m", first_bad(&[self.cell_m])),
            ("pa_pa", first_bad(&[self.pa_pa])),
            ("p_pa", first_bad(&self.p_pa)),
            ("p_top_pa", self.p_top_pa.and_then(|v| first_bad(&[v]))),
        ] {
            if let Some(value) = bad {
                return Err(ChartError::BadValue {
                    field,
                    value,
                    rule: "must be finite and positive",
                });
            }
        }
        Ok(())
    }
}

/// Pressure at pad point (x, y) \[m\] by bilinear interpolation (mirrored quarter);
/// `None` off the pad or for a malformed map.
pub fn pressure_at(map: &PressureMap, x: f64, y: f64) -> Option<f64> {
    map.validate().ok()?;
    interpolate(map, x, y)
}

/// [`pressure_at`] for a map already validated: the heat map calls it once a block, so
/// it must not walk the whole field again each time (issue 13: a 160-block-wide map
/// validated per block cost ~200 ms a paint).
pub(super) fn interpolate(map: &PressureMap, x: f64, y: f64) -> Option<f64> {
    let (ax, ay) = (x.abs() / map.cell_m, y.abs() / map.cell_m);
    let (mx, my) = ((map.nx - 1) as f64, (map.ny - 1) as f64);
    if !(ax <= mx * (1.0 + 1e-12) && ay <= my * (1.0 + 1e-12)) {
        return None;
    }
    let (ax, ay) = (ax.min(mx), ay.min(my));
    let (i, j) = (
        (ax.floor() as usize).min(map.nx - 2),
        (ay.floor() as usize).min(map.ny - 2),
    );
    let (fx, fy) = (ax - i as f64, ay - j as f64);
    let v = |i: usize, j: usize| map.p_pa[i * map.ny + j];
    Some(
        (1.0 - fx) * (1.0 - fy) * v(i, j)
            + fx * (1.0 - fy) * v(i + 1, j)
            + (1.0 - fx) * fy * v(i, j + 1)
            + fx * fy * v(i + 1, j + 1),
    )
}
