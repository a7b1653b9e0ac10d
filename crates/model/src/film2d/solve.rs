//! The film at one operating point: the grid and circuit of a parameter set
//! ([`Film2d`]), the field, flows and load it gives at (P1, h) ([`FieldSolution`]), and
//! which film model the steady state uses ([`Film`]).

use super::error::Film2dError;
use super::grid::{Conductance, Grid, Kind};
use super::response::{orifice_flows, OrificeState, Responses};
use crate::circuit::Circuit;
use crate::error::SolveError;
use crate::params::Params;
use serde::{Deserialize, Serialize};

/// Default cell size of the film grid \[m\] (0.25 mm).
pub const DEFAULT_CELL: f64 = 0.25e-3;

/// Which film model the steady state uses.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Film {
    /// The paper's lumped film: eq 9 (1-D lands), eq 10 (L(h)), eq 13 (load).
    #[default]
    Lumped,
    /// The 2-D Reynolds film of this module.
    Reynolds,
}

impl Film {
    /// Lower-case name ("lumped", "reynolds") used in URLs, CLI flags and JSON.
    pub fn as_str(self) -> &'static str {
        match self {
            Film::Lumped => "lumped",
            Film::Reynolds => "reynolds",
        }
    }

    /// Parse "lumped" or "reynolds".
    pub fn parse(s: &str) -> Option<Self> {
        match s {
            "lumped" => Some(Film::Lumped),
            "reynolds" => Some(Film::Reynolds),
            _ => None,
        }
    }
}

/// The 2-D film at one operating point (P1, h). SI units; the whole pad.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FieldSolution {
    /// Feed pressure \[Pa\].
    pub p1: f64,
    /// Gap \[m\].
    pub h: f64,
    /// Cell size \[m\].
    pub cell: f64,
    /// Nodes along x and along y of the solved domain.
    pub nodes: (usize, usize),
    /// Coordinates of node (0, 0) \[m\] (0, 0 for the quarter pad x ≥ 0, y ≥ 0).
    pub origin: (f64, f64),
    /// Pressure at every node, index i·ny + j (y fastest) \[Pa\].
    pub p: Vec<f64>,
    /// Pad flow G_pad = Σ G2_j \[kg/s\].
    pub flow: f64,
    /// Outflow across the pad's edges \[kg/s\] (equal to `flow`).
    pub edge_outflow: f64,
    /// Flow through one orifice on a short side (x = ±a/2) \[kg/s\].
    pub g2_short: f64,
    /// Flow through one orifice on a long side (y = ±b/2) \[kg/s\].
    pub g2_long: f64,
    /// Load F = ∬ (p − Pa) dA over the pad \[N\].
    pub load: f64,
    /// Pocket pressure of the short-side orifices \[Pa\].
    pub p2_short: f64,
    /// Pocket pressure of the long-side orifices \[Pa\].
    pub p2_long: f64,
    /// Mean pressure inside the groove loop, P0,2d \[Pa\].
    pub p0_mean: f64,
    /// L_2d = (P0,2d − Pa)/(P2 − Pa), P2 the mean of the orifice pressures.
    pub l_2d: f64,
    /// The paper's L(h) = 1 − 0.14^(5/h\[µm\]) at this gap.
    pub l_paper: f64,
}

/// The pad's 2-D film: its grid and circuit, ready to solve at any (P1, h).
#[derive(Debug, Clone)]
pub struct Film2d {
    /// The grid.
    pub grid: Grid,
    /// The circuit (orifice law, L(h)).
    pub c: Circuit,
}

impl Film2d {
    /// Validate `params`, and build the quarter-pad grid (`full` = whole pad) at `cell` \[m\].
    pub fn new(params: &Params, cell: f64, full: bool) -> Result<Self, Film2dError> {
        let c = Circuit::new(params)?;
        Ok(Film2d {
            grid: Grid::new(params, cell, full)?,
            c,
        })
    }

    /// Factor at gap `h` \[m\]: the unit-injection responses.
    pub fn responses(&self, h: f64) -> Result<Responses, Film2dError> {
        if !(h > 0.0 && h.is_finite()) {
            return Err(Film2dError::Gap { h_um: h * 1e6 });
        }
        Ok(Responses::at(&self.grid, &self.c, h)?)
    }

    /// The orifice flows at feed pressure `p1` with the film's responses `r`.
    pub fn orifices(&self, p1: f64, r: &Responses) -> Result<OrificeState, SolveError> {
        if !(p1 > self.c.p.pa) || !p1.is_finite() {
            return Err(SolveError::OutOfDomain {
                what: "the 2-D film needs P1 > Pa",
            });
        }
        orifice_flows(&self.c, p1, r.h, &r.pocket_matrix(&self.grid))
    }

    /// Pad flow Σ G2_j of an orifice state \[kg/s\] (two orifices per group).
    pub fn pad_flow(s: &OrificeState) -> f64 {
        2.0 * (s.g2[0] + s.g2[1])
    }

    /// Load ∬ (p − Pa) dA of the field of state `s` over the whole pad \[N\].
    pub fn load(&self, r: &Responses, s: &OrificeState) -> f64 {
        let pa = self.c.p.pa;
        let g = &self.grid;
        let sum: f64 = (0..g.kind.len())
            .filter(|&k| g.area[k] > 0.0)
            .map(|k| {
                let w = s.g2[0] * r.cols[0][k] + s.g2[1] * r.cols[1][k];
                g.area[k] * w / ((pa * pa + w).sqrt() + pa)
            })
            .sum();
        g.mult * sum
    }

    /// Mean pressure inside the groove loop \[Pa\].
    pub fn p0_mean(&self, r: &Responses, s: &OrificeState) -> f64 {
        let pa = self.c.p.pa;
        let g = &self.grid;
        let (mut num, mut den) = (0.0, 0.0);
        for k in (0..g.kind.len()).filter(|&k| g.inner[k] > 0.0) {
            let w = s.g2[0] * r.cols[0][k] + s.g2[1] * r.cols[1][k];
            num += g.inner[k] * w / ((pa * pa + w).sqrt() + pa);
            den += g.inner[k];
        }
        pa + num / den
    }

    /// Everything at (P1, h) from the responses at h.
    pub fn solution(&self, p1: f64, r: &Responses) -> Result<FieldSolution, Film2dError> {
        let s = self.orifices(p1, r)?;
        let pa = self.c.p.pa;
        let g = &self.grid;
        let p: Vec<f64> = (0..g.kind.len())
            .map(|k| (pa * pa + s.g2[0] * r.cols[0][k] + s.g2[1] * r.cols[1][k]).sqrt())
            .collect();
        let cond = Conductance::at(&self.c.p, r.h, g.cell);
        let outflow: f64 = g
            .edges
            .iter()
            .map(|e| match (g.kind[e.a], g.kind[e.b]) {
                (Kind::Edge, Kind::Edge) => 0.0,
                (Kind::Edge, _) => cond.of(e) * (p[e.b] * p[e.b] - pa * pa),
                (_, Kind::Edge) => cond.of(e) * (p[e.a] * p[e.a] - pa * pa),
                _ => 0.0,
            })
            .sum();
        let p0 = self.p0_mean(r, &s);
        let p2 = 0.5 * (s.p2[0] + s.p2[1]);
        Ok(FieldSolution {
            p1,
            h: r.h,
            cell: g.cell,
            nodes: (g.nx, g.ny),
            origin: g.origin,
            p,
            flow: Self::pad_flow(&s),
            edge_outflow: g.mult * outflow,
            g2_short: s.g2[0],
            g2_long: s.g2[1],
            load: self.load(r, &s),
            p2_short: s.p2[0],
            p2_long: s.p2[1],
            p0_mean: p0,
            l_2d: (p0 - pa) / (p2 - pa),
            l_paper: self.c.l_of_h(r.h),
        })
    }
}

/// The 2-D film of `params` at feed pressure `p1` \[Pa\] and gap `h` \[m\], on the
/// quarter pad with cell `cell` \[m\] ([`DEFAULT_CELL`] is 0.25 mm).
pub fn solve_field(
    params: &Params,
    p1: f64,
    h: f64,
    cell: f64,
) -> Result<FieldSolution, Film2dError> {
    if !(h > 0.0 && h.is_finite()) {
        return Err(Film2dError::Gap { h_um: h * 1e6 });
    }
    let film = Film2d::new(params, cell, false)?;
    let r = film.responses(h)?;
    film.solution(p1, &r)
}

impl FieldSolution {
    /// Coordinates of node `k` \[m\].
    pub fn xy(&self, k: usize) -> (f64, f64) {
        let ny = self.nodes.1;
        (
            self.origin.0 + (k / ny) as f64 * self.cell,
            self.origin.1 + (k % ny) as f64 * self.cell,
        )
    }
}
