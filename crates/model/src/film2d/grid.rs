//! The film's grid: a uniform vertex-centred grid over the quarter pad (x ≥ 0, y ≥ 0,
//! zero flux on the symmetry lines) or the whole pad, with the groove lines and the
//! orifice centres on nodes, the pockets' nodes merged into one unknown each, and the
//! finite-volume edge conductances of ∇·(h³ ∇u) = 0 plus the groove's line conductance.

use super::Film2dError;
use crate::params::Params;

/// Most grid nodes a solve may allocate (a 0.02 mm cell on the default quarter pad).
pub const MAX_NODES: usize = 5_000_000;

/// What a node is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// On the pad's outer edge: p = Pa.
    Edge,
    /// Inside pocket `usize` (uniform pressure).
    Pocket(usize),
    /// A free unknown with this index in the sparse system.
    Free(usize),
}

/// One orifice pocket (the part of it inside the domain).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pocket {
    /// Node index of the orifice centre.
    pub centre: usize,
    /// 0: on a short side of the loop (x = ±a/2); 1: on a long side (y = ±b/2).
    pub group: usize,
    /// Fraction of the orifice's flow that enters this domain (½ on a symmetry line).
    pub weight: f64,
}

/// One finite-volume edge between two nodes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Edge {
    /// First node.
    pub a: usize,
    /// Second node.
    pub b: usize,
    /// Face width over node distance (1, or ½ along a symmetry line).
    pub land: f64,
    /// True when the edge runs along a groove line.
    pub groove: bool,
}

/// The discretised pad.
#[derive(Debug, Clone)]
pub struct Grid {
    /// Whole pad (true) or the quarter x ≥ 0, y ≥ 0 (false).
    pub full: bool,
    /// Cell size \[m\].
    pub cell: f64,
    /// Nodes along x.
    pub nx: usize,
    /// Nodes along y.
    pub ny: usize,
    /// Coordinates of node (0, 0) \[m\].
    pub origin: (f64, f64),
    /// Per node (index i·ny + j, y fastest).
    pub kind: Vec<Kind>,
    /// Number of free unknowns.
    pub n_free: usize,
    /// The pockets in this domain.
    pub pockets: Vec<Pocket>,
    /// The edges that carry flow (not edge–edge, not inside one pocket).
    pub edges: Vec<Edge>,
    /// Area weight of each node for ∬ · dA over the domain \[m²\].
    pub area: Vec<f64>,
    /// Area weight of each node for ∬ · dA inside the groove loop \[m²\].
    pub inner: Vec<f64>,
    /// Whole pad / this domain (4 for the quarter, 1 for the whole pad).
    pub mult: f64,
}

/// `len / cell` as an integer if it is one (to 1e-9 of a cell).
fn steps(len: f64, cell: f64) -> Option<i64> {
    let s = len / cell;
    let r = s.round();
    ((s - r).abs() <= 1e-9 * r.max(1.0) && r >= 1.0).then_some(r as i64)
}

/// Where the grid's lines fall, in cells from the pad's centre: the pad's half-sides,
/// the groove loop's half-sides, the centre's node, the node counts.
#[derive(Debug, Clone, Copy)]
struct Lattice {
    full: bool,
    cell: f64,
    /// Half-sides of the pad A/2, B/2 \[cells\].
    pad: (i64, i64),
    /// Half-sides of the groove loop a/2, b/2 \[cells\].
    groove: (i64, i64),
    /// Node of the pad's centre (0, 0 for the quarter).
    centre: (i64, i64),
    nx: usize,
    ny: usize,
}

/// ½ where `c` (a node or face on a boundary or symmetry line), else 1.
fn half_if(c: bool) -> f64 {
    if c {
        0.5
    } else {
        1.0
    }
}

impl Lattice {
    /// The lattice of `p` at `cell` \[m\], or why the cell does not fit.
    fn of(p: &Params, cell: f64, full: bool) -> Result<Lattice, Film2dError> {
        if p.n != 4 {
            return Err(Film2dError::Orifices { n: p.n });
        }
        let bad_cell = |why: &'static str| Film2dError::Cell {
            cell_mm: cell * 1e3,
            why,
        };
        if !(cell > 0.0 && cell.is_finite()) {
            return Err(bad_cell("it must be positive"));
        }
        let need = |len: f64| steps(len, cell).ok_or(bad_cell(NOT_ON_NODES));
        let pad = (need(p.pad_a / 2.0)?, need(p.pad_b / 2.0)?);
        let groove = (need(p.sup_a / 2.0)?, need(p.sup_b / 2.0)?);
        let centre = if full { pad } else { (0, 0) };
        let (nx, ny) = (
            (centre.0 + pad.0 + 1) as usize,
            (centre.1 + pad.1 + 1) as usize,
        );
        if nx.saturating_mul(ny) > MAX_NODES {
            return Err(bad_cell("it makes more than 5 million grid nodes"));
        }
        Ok(Lattice {
            full,
            cell,
            pad,
            groove,
            centre,
            nx,
            ny,
        })
    }

    /// Node index of the point (ci, cj) cells from the pad's centre.
    fn id(&self, ci: i64, cj: i64) -> usize {
        ((ci + self.centre.0) as usize) * self.ny + (cj + self.centre.1) as usize
    }

    /// Every node as (ci, cj) cells from the centre, in index order.
    fn nodes(&self) -> impl Iterator<Item = (i64, i64)> + '_ {
        (0..self.nx as i64).flat_map(move |i| {
            (0..self.ny as i64).map(move |j| (i - self.centre.0, j - self.centre.1))
        })
    }

    /// The orifice centres in this domain: (ci, cj, group).
    fn orifices(&self) -> Vec<(i64, i64, usize)> {
        let (ka, kb) = self.groove;
        if self.full {
            vec![(ka, 0, 0), (-ka, 0, 0), (0, kb, 1), (0, -kb, 1)]
        } else {
            vec![(ka, 0, 0), (0, kb, 1)]
        }
    }

    /// Area weights of node (ci, cj) over the domain and inside the groove loop \[m²\].
    fn areas(&self, ci: i64, cj: i64) -> (f64, f64) {
        let ((pa, pb), (ka, kb)) = (self.pad, self.groove);
        let on_sym_x = !self.full && ci == 0;
        let on_sym_y = !self.full && cj == 0;
        let wx = half_if(on_sym_x || ci.abs() == pa);
        let wy = half_if(on_sym_y || cj.abs() == pb);
        let cell = self.cell;
        let inner = if ci.abs() <= ka && cj.abs() <= kb {
            let ix = half_if(on_sym_x || ci.abs() == ka);
            let iy = half_if(on_sym_y || cj.abs() == kb);
            ix * iy * cell * cell
        } else {
            0.0
        };
        (wx * wy * cell * cell, inner)
    }

    /// What each node is (edge, pocket, free unknown) and how many are free, for
    /// orifices of diameter `dp` \[m\].
    fn kinds(&self, dp: f64) -> (Vec<Kind>, usize) {
        let centres = self.orifices();
        let r2 = (dp / 2.0 / self.cell).powi(2) * (1.0 + 1e-9);
        let mut kind = vec![Kind::Edge; self.nx * self.ny];
        let mut n_free = 0;
        for (ci, cj) in self.nodes() {
            if ci.abs() == self.pad.0 || cj.abs() == self.pad.1 {
                continue;
            }
            let pocket = centres.iter().position(|&(pi, pj, _)| {
                ((ci - pi).pow(2) + (cj - pj).pow(2)) as f64 <= r2.max(0.0)
            });
            kind[self.id(ci, cj)] = match pocket {
                Some(q) => Kind::Pocket(q),
                None => {
                    n_free += 1;
                    Kind::Free(n_free - 1)
                }
            };
        }
        (kind, n_free)
    }

    /// The edges that carry flow (not edge–edge, not inside one pocket).
    fn edges(&self, kind: &[Kind]) -> Vec<Edge> {
        let (ka, kb) = self.groove;
        let on_groove_h = |ci: i64, cj: i64| cj.abs() == kb && ci.abs() <= ka;
        let on_groove_v = |ci: i64, cj: i64| ci.abs() == ka && cj.abs() <= kb;
        let mut edges = Vec::with_capacity(2 * self.nx * self.ny);
        for (ci, cj) in self.nodes() {
            let a = self.id(ci, cj);
            if ci + self.centre.0 + 1 < self.nx as i64 {
                edges.push(Edge {
                    a,
                    b: self.id(ci + 1, cj),
                    land: half_if(!self.full && cj == 0),
                    groove: on_groove_h(ci, cj) && on_groove_h(ci + 1, cj),
                });
            }
            if cj + self.centre.1 + 1 < self.ny as i64 {
                edges.push(Edge {
                    a,
                    b: self.id(ci, cj + 1),
                    land: half_if(!self.full && ci == 0),
                    groove: on_groove_v(ci, cj) && on_groove_v(ci, cj + 1),
                });
            }
        }
        edges.retain(|e| match (kind[e.a], kind[e.b]) {
            (Kind::Edge, Kind::Edge) => false,
            (Kind::Pocket(x), Kind::Pocket(y)) => x != y,
            _ => true,
        });
        edges
    }
}

impl Grid {
    /// Build the grid of `p` with cell `cell` \[m\]; `full` for the whole pad.
    pub fn new(p: &Params, cell: f64, full: bool) -> Result<Self, Film2dError> {
        let lat = Lattice::of(p, cell, full)?;
        let (nx, ny) = (lat.nx, lat.ny);
        let (mut area, mut inner) = (vec![0.0; nx * ny], vec![0.0; nx * ny]);
        for (ci, cj) in lat.nodes() {
            let node = lat.id(ci, cj);
            (area[node], inner[node]) = lat.areas(ci, cj);
        }
        let (kind, n_free) = lat.kinds(p.dp);
        let weight = if full { 1.0 } else { 0.5 };
        let pockets = lat
            .orifices()
            .iter()
            .map(|&(pi, pj, group)| Pocket {
                centre: lat.id(pi, pj),
                group,
                weight,
            })
            .collect();
        let edges = lat.edges(&kind);
        let (cx, cy) = lat.centre;
        Ok(Grid {
            full,
            cell,
            nx,
            ny,
            origin: (-(cx as f64) * cell, -(cy as f64) * cell),
            kind,
            n_free,
            pockets,
            edges,
            area,
            inner,
            mult: if full { 1.0 } else { 4.0 },
        })
    }

    /// Coordinates of node `k` \[m\].
    pub fn xy(&self, k: usize) -> (f64, f64) {
        let (i, j) = (k / self.ny, k % self.ny);
        (
            self.origin.0 + i as f64 * self.cell,
            self.origin.1 + j as f64 * self.cell,
        )
    }
}

const NOT_ON_NODES: &str =
    "the pad's and the loop's half-lengths A/2, B/2, a/2, b/2 must be whole multiples of it";

/// Land and groove conductances at gap h: edge flow = (land·c_land + groove·c_groove)·Δu.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Conductance {
    /// h³ / (24 µ R T) \[kg s/m⁴ · m³ … = kg/(s Pa²)\] per unit face/length ratio.
    pub land: f64,
    /// K_g / cell: the groove's excess line conductance per edge \[kg/(s Pa²)\].
    pub groove: f64,
}

impl Conductance {
    /// At gap `h` \[m\] for cell `cell` \[m\] (docs/MODEL.md, distributed film: K_g of the triangular groove).
    pub fn at(p: &Params, h: f64, cell: f64) -> Self {
        let den = 24.0 * p.mu * p.gas_r * p.temp;
        let (hg, wg) = (p.hg, p.wg);
        let kg = (wg * ((h + hg).powi(4) - h.powi(4)) / (4.0 * hg) - wg * h.powi(3)) / den;
        Conductance {
            land: h.powi(3) / den,
            groove: kg / cell,
        }
    }

    /// Conductance of one edge.
    pub fn of(&self, e: &Edge) -> f64 {
        e.land * self.land + if e.groove { self.groove } else { 0.0 }
    }
}
