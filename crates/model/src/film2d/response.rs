//! One factorisation per gap: the film is linear in w = p² − Pa² for a fixed h, so the
//! field is a sum of the unit-injection responses of the pockets; only the two
//! distinct orifice flows (short-side and long-side pair) are nonlinear, and a
//! 2-unknown Newton finds them.

use super::band::Envelope;
use super::grid::{Conductance, Grid, Kind};
use crate::circuit::Circuit;
use crate::error::SolveError;

/// The film's linear response at one gap: for each orifice group g (0 short side,
/// 1 long side), the field w = p² − Pa² \[Pa²\] at every node per kg/s through each
/// orifice of that group.
#[derive(Debug, Clone, PartialEq)]
pub struct Responses {
    /// Gap \[m\].
    pub h: f64,
    /// Per group, per node \[Pa² s/kg\].
    pub cols: [Vec<f64>; 2],
}

impl Responses {
    /// Factor the film matrix at gap `h` and compute the responses.
    pub fn at(grid: &Grid, c: &Circuit, h: f64) -> Result<Self, SolveError> {
        let k = Conductance::at(&c.p, h, grid.cell);
        let nf = grid.n_free;
        let np = grid.pockets.len();
        let mut first: Vec<usize> = (0..nf).collect();
        for e in &grid.edges {
            if let (Kind::Free(x), Kind::Free(y)) = (grid.kind[e.a], grid.kind[e.b]) {
                let (lo, hi) = if x < y { (x, y) } else { (y, x) };
                first[hi] = first[hi].min(lo);
            }
        }
        let mut a11 = Envelope::new(first);
        let mut a12: Vec<Vec<f64>> = vec![vec![0.0; nf]; np];
        let mut a22 = vec![0.0; np];
        for e in &grid.edges {
            let g = k.of(e);
            match (grid.kind[e.a], grid.kind[e.b]) {
                (Kind::Free(x), Kind::Free(y)) => {
                    a11.add(x, x, g);
                    a11.add(y, y, g);
                    a11.add(x, y, -g);
                }
                (Kind::Free(x), Kind::Edge) | (Kind::Edge, Kind::Free(x)) => a11.add(x, x, g),
                (Kind::Free(x), Kind::Pocket(q)) | (Kind::Pocket(q), Kind::Free(x)) => {
                    a11.add(x, x, g);
                    a12[q][x] -= g;
                    a22[q] += g;
                }
                (Kind::Pocket(q), Kind::Edge) | (Kind::Edge, Kind::Pocket(q)) => a22[q] += g,
                // Grid::new keeps no edge–edge edge and no edge between two pockets.
                _ => {}
            }
        }
        let chol = a11.factor().map_err(|_| SolveError::NoConvergence {
            what: "film matrix factorisation (not positive definite)",
        })?;
        // Z = A11⁻¹ A12, S = A22 − A21 Z (the pockets' Schur complement).
        let z: Vec<Vec<f64>> = a12
            .iter()
            .map(|col| {
                let mut v = col.clone();
                chol.solve(&mut v);
                v
            })
            .collect();
        let mut s = vec![vec![0.0; np]; np];
        for p in 0..np {
            for q in 0..np {
                let dot: f64 = a12[p].iter().zip(&z[q]).map(|(a, b)| a * b).sum();
                s[p][q] = if p == q { a22[p] } else { 0.0 } - dot;
            }
        }
        let cols = [0, 1].map(|g| {
            // Injection: the group's weight into each of its pockets.
            let mut rhs: Vec<f64> = grid
                .pockets
                .iter()
                .map(|pk| if pk.group == g { pk.weight } else { 0.0 })
                .collect();
            solve_small(&mut s.clone(), &mut rhs);
            let mut field = vec![0.0; grid.kind.len()];
            for (node, kind) in grid.kind.iter().enumerate() {
                field[node] = match *kind {
                    Kind::Edge => 0.0,
                    Kind::Pocket(q) => rhs[q],
                    Kind::Free(x) => -(0..np).map(|q| z[q][x] * rhs[q]).sum::<f64>(),
                };
            }
            field
        });
        Ok(Responses { h, cols })
    }

    /// Pocket response matrix: w at the orifice of group `g` per kg/s through each
    /// orifice of group `k` \[Pa² s/kg\].
    pub fn pocket_matrix(&self, grid: &Grid) -> [[f64; 2]; 2] {
        let centre = |g: usize| {
            grid.pockets
                .iter()
                .find(|pk| pk.group == g)
                .map_or(0, |pk| pk.centre)
        };
        [0, 1].map(|g| [0, 1].map(|k| self.cols[k][centre(g)]))
    }
}

/// Gaussian elimination with partial pivoting of a small dense system, in place.
fn solve_small(a: &mut [Vec<f64>], b: &mut [f64]) {
    let n = b.len();
    for col in 0..n {
        let piv = (col..n)
            .max_by(|&i, &j| a[i][col].abs().total_cmp(&a[j][col].abs()))
            .unwrap_or(col);
        a.swap(col, piv);
        b.swap(col, piv);
        for row in col + 1..n {
            let f = a[row][col] / a[col][col];
            let pivot_row = a[col].clone();
            for (v, pv) in a[row][col..].iter_mut().zip(&pivot_row[col..]) {
                *v -= f * pv;
            }
            b[row] -= f * b[col];
        }
    }
    for col in (0..n).rev() {
        let s: f64 = (col + 1..n).map(|k| a[col][k] * b[k]).sum();
        b[col] = (b[col] - s) / a[col][col];
    }
}

/// The orifice flows that balance the film at (P1, h) with pocket matrix `r`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OrificeState {
    /// Flow through one orifice of each group \[kg/s\].
    pub g2: [f64; 2],
    /// Pocket (orifice outlet) pressure of each group \[Pa\].
    pub p2: [f64; 2],
}

/// Solve G_g = G2(P1, p_g(G), h), p_g = √(Pa² + Σ_k r\[g\]\[k\] G_k), for the two group flows:
/// a bisection-safe start along G_0 = G_1, then Newton with backtracking.
pub fn orifice_flows(
    c: &Circuit,
    p1: f64,
    h: f64,
    r: &[[f64; 2]; 2],
) -> Result<OrificeState, SolveError> {
    let pa = c.p.pa;
    let area = c.orifice_area(h);
    let pressures =
        |g: [f64; 2]| [0, 1].map(|i| (pa * pa + r[i][0] * g[0] + r[i][1] * g[1]).sqrt());
    let resid = |g: [f64; 2]| {
        let p = pressures(g);
        let f = [0, 1].map(|i| c.iso.flow(p1, p[i], area, c.re_orifice));
        ([0, 1].map(|i| g[i] - f[i].g), f, p)
    };
    let gmax = c.iso.flow(p1, pa, area, c.re_orifice).g;
    if !(gmax > 0.0) {
        return Err(SolveError::OutOfDomain {
            what: "orifice flow needs P1 > Pa",
        });
    }
    let t = crate::roots::brent(
        |t: f64| {
            let (f, _, _) = resid([t, t]);
            f[0] + f[1]
        },
        0.0,
        gmax,
        0.0,
    )
    .map_err(|_| SolveError::NoConvergence {
        what: "orifice flows (start)",
    })?;
    let mut g = [t, t];
    let (mut f, mut fl, mut p) = resid(g);
    let norm = |f: &[f64; 2]| f[0].abs().max(f[1].abs());
    for _ in 0..60 {
        if norm(&f) <= 1e-15 * gmax {
            break;
        }
        // J = I − diag(dG2/dp_g) · dp_g/dG_k, dp_g/dG_k = r[g][k] / (2 p_g).
        let d = [0, 1].map(|i| {
            let fi = fl[i];
            if fi.dphi.is_finite() {
                fi.m * c.iso.kc * area * fi.dphi
            } else {
                0.0
            }
        });
        let j = [0, 1]
            .map(|i| [0, 1].map(|k| f64::from(u8::from(i == k)) - d[i] * r[i][k] / (2.0 * p[i])));
        let det = j[0][0] * j[1][1] - j[0][1] * j[1][0];
        let step = [
            (j[1][1] * f[0] - j[0][1] * f[1]) / det,
            (j[0][0] * f[1] - j[1][0] * f[0]) / det,
        ];
        let mut lambda = 1.0;
        let mut improved = false;
        for _ in 0..30 {
            let trial = [0, 1].map(|i| (g[i] - lambda * step[i]).clamp(0.0, gmax));
            let (ft, flt, pt) = resid(trial);
            if norm(&ft) < norm(&f) {
                (g, f, fl, p) = (trial, ft, flt, pt);
                improved = true;
                break;
            }
            lambda *= 0.5;
        }
        if !improved {
            break;
        }
    }
    if !(norm(&f) <= 1e-11 * gmax) || !p.iter().all(|v| v.is_finite()) {
        return Err(SolveError::NoConvergence {
            what: "orifice flows (2-D film Newton)",
        });
    }
    Ok(OrificeState { g2: g, p2: p })
}
