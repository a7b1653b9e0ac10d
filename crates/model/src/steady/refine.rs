//! Refinement of a traced curve: trimming to the gap window, adaptive splitting by arc
//! length and turning angle, and exact location of the folds (MODEL.md §4).

use super::{CurveOptions, Node, Tracer, Zone};
use crate::error::SolveError;
use crate::roots::brent;

/// Most refinement passes. Each pass splits every segment that is too long or turns too
/// sharply, so 40 passes allow a 2^40 finer spacing than the initial grid: never the
/// limit in practice; the point budget (`max_points`) or convergence stops earlier.
pub(super) const REFINE_PASSES: usize = 40;
/// When no segment needs a split but the window still has fewer than `min_points`
/// points, the target arc-length spacing δ is divided by this factor and the pass
/// repeated (a geometric schedule: 1.3^k reaches any needed density in a few passes
/// without overshooting `min_points` by much).
pub(super) const SPACING_GROWTH: f64 = 1.3;
/// Turning angle \[°\] of the (h, F) direction (normalised coordinates) above which
/// both segments at a node are split: corners (B, folds, C) get resolved even when
/// their segments are already shorter than δ.
pub(super) const CORNER_DEG: f64 = 6.0;
/// Segments shorter than δ / 32 take no part in the turning test: their direction is
/// dominated by rounding, and they are already far finer than the curve needs.
pub(super) const CORNER_MIN_FRACTION: f64 = 32.0;
/// Smallest step in the sweep parameter u that is still split: below 1e-9, P1 of the
/// two halves differs by a few ulps only and the split would add no information.
pub(super) const MIN_DU: f64 = 1e-9;

impl Tracer {
    /// Keep the contiguous stretch that reaches just past the gap window at both ends.
    pub(super) fn trim(&self, nodes: &mut Vec<Node>, opts: &CurveOptions) {
        let top = 1.5 * opts.h_max;
        let bottom = 0.8 * opts.h_min;
        // Low-load end: drop leading nodes while the next one is still above `top`.
        let first = nodes.windows(2).take_while(|w| w[1].pt.h > top).count();
        nodes.drain(..first);
        // High-load end: drop trailing nodes while the previous one is already below `bottom`.
        let keep = nodes.len()
            - nodes
                .windows(2)
                .rev()
                .take_while(|w| w[0].pt.h < bottom)
                .count();
        nodes.truncate(keep);
    }

    pub(super) fn refine(
        &self,
        nodes: &mut Vec<Node>,
        opts: &CurveOptions,
    ) -> Result<(), SolveError> {
        let mut spacing_factor = 1.0;
        for _pass in 0..REFINE_PASSES {
            let coords = scaled_coords(nodes, opts);
            let seg_len = |i: usize| seg_length(&coords, i);
            let seg_in =
                |i: usize| in_window(opts, nodes[i].pt.h) || in_window(opts, nodes[i + 1].pt.h);
            let nseg = nodes.len().saturating_sub(1);
            let total: f64 = (0..nseg).filter(|&i| seg_in(i)).map(seg_len).sum();
            let count = nodes.iter().filter(|n| in_window(opts, n.pt.h)).count();
            let delta = total / (spacing_factor * opts.min_points as f64);
            let mut split = vec![false; nseg];
            for (i, s) in split.iter_mut().enumerate() {
                *s = seg_in(i) && seg_len(i) > delta;
            }
            mark_corners(&coords, seg_in, delta, &mut split);
            // Never split below a resolvable step in u.
            for (i, s) in split.iter_mut().enumerate() {
                if (nodes[i].u - nodes[i + 1].u).abs() < MIN_DU {
                    *s = false;
                }
            }
            let wanted = split.iter().filter(|s| **s).count();
            if wanted == 0 {
                if count >= opts.min_points {
                    return Ok(());
                }
                spacing_factor *= SPACING_GROWTH;
                continue;
            }
            let budget = opts.max_points.saturating_sub(nodes.len());
            if budget == 0 {
                return Ok(());
            }
            if wanted > budget {
                keep_longest(&mut split, budget, seg_len);
            }
            *nodes = self.split_marked(nodes, &split, wanted.min(budget))?;
        }
        Ok(())
    }

    /// `nodes` with a new node at the middle (in u) of every segment marked in `split`
    /// (`added` of them).
    fn split_marked(
        &self,
        nodes: &[Node],
        split: &[bool],
        added: usize,
    ) -> Result<Vec<Node>, SolveError> {
        let mut next = Vec::with_capacity(nodes.len() + added);
        for i in 0..nodes.len() {
            next.push(nodes[i]);
            if i < split.len() && split[i] {
                let (a, b) = (nodes[i], nodes[i + 1]);
                let u = 0.5 * (a.u + b.u);
                match self.node(u, (a.pt.h * b.pt.h).sqrt(), None) {
                    Ok(n) => next.push(n),
                    // Unresolvable in f64 (only at the extreme ends): leave the gap.
                    Err(SolveError::OutOfDomain { .. }) => {}
                    Err(e) => return Err(e),
                }
            }
        }
        Ok(next)
    }

    /// Locate each sign change of D inside the regulation zone and insert the fold there.
    pub(super) fn insert_folds(&self, nodes: &mut Vec<Node>) -> Result<(), SolveError> {
        let mut out = Vec::with_capacity(nodes.len() + 4);
        for i in 0..nodes.len() {
            out.push(nodes[i]);
            let Some(b) = nodes.get(i + 1) else { break };
            let a = nodes[i];
            let both_regulating = a.pt.zone == Zone::Regulation && b.pt.zone == Zone::Regulation;
            if !both_regulating || a.pt.denominator.signum() == b.pt.denominator.signum() {
                continue;
            }
            let guess = (a.pt.h * b.pt.h).sqrt();
            let d_at = |u: f64| {
                self.node(u, guess, Some(true))
                    .map(|n| n.pt.denominator)
                    .unwrap_or(f64::NAN)
            };
            let Ok(u) = brent(d_at, a.u, b.u, 1e-13) else {
                continue;
            };
            let mut n = self.node(u, guess, Some(true))?;
            n.pt.stiffness = f64::INFINITY;
            n.pt.k_valve = f64::INFINITY;
            n.pt.fold = true;
            out.push(n);
        }
        // A fold found exactly on a node replaces that node.
        out.dedup_by(|later, earlier| {
            let same = later.pt.p1 == earlier.pt.p1;
            if same && later.pt.fold {
                *earlier = *later;
            }
            same
        });
        *nodes = out;
        Ok(())
    }
}

/// Whether gap `h` lies in the window of `opts`.
fn in_window(opts: &CurveOptions, h: f64) -> bool {
    h >= opts.h_min && h <= opts.h_max
}

/// The nodes in normalised (h, F, G) coordinates: h over the window's top, load and
/// flow over their largest values inside the window.
fn scaled_coords(nodes: &[Node], opts: &CurveOptions) -> Vec<[f64; 3]> {
    let mut f_scale: f64 = 1.0;
    let mut g_scale: f64 = 1e-12;
    for n in nodes.iter().filter(|n| in_window(opts, n.pt.h)) {
        f_scale = f_scale.max(n.pt.load);
        g_scale = g_scale.max(n.pt.flow);
    }
    let h_scale = opts.h_max;
    nodes
        .iter()
        .map(|n| [n.pt.h / h_scale, n.pt.load / f_scale, n.pt.flow / g_scale])
        .collect()
}

/// Length of segment `i` (nodes i, i + 1) in normalised coordinates.
fn seg_length(coords: &[[f64; 3]], i: usize) -> f64 {
    let (a, b) = (coords[i], coords[i + 1]);
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
}

/// Corners: mark both segments at a node where the (h, F) direction turns by more
/// than [`CORNER_DEG`] (segments shorter than δ / [`CORNER_MIN_FRACTION`] excepted).
fn mark_corners(
    coords: &[[f64; 3]],
    seg_in: impl Fn(usize) -> bool,
    delta: f64,
    split: &mut [bool],
) {
    for j in 1..split.len() {
        if !seg_in(j) {
            continue;
        }
        let d1 = [
            coords[j][0] - coords[j - 1][0],
            coords[j][1] - coords[j - 1][1],
        ];
        let d2 = [
            coords[j + 1][0] - coords[j][0],
            coords[j + 1][1] - coords[j][1],
        ];
        let (l1, l2) = (d1[0].hypot(d1[1]), d2[0].hypot(d2[1]));
        if l1 * l2 == 0.0 || l1.min(l2) < delta / CORNER_MIN_FRACTION {
            continue;
        }
        let cos = (d1[0] * d2[0] + d1[1] * d2[1]) / (l1 * l2);
        if cos < CORNER_DEG.to_radians().cos() {
            split[j - 1] = true;
            split[j] = true;
        }
    }
}

/// Of the segments marked in `split`, keep the `budget` longest by `len` (ties in index
/// order); shared by the lumped and the 2-D film sweeps.
pub(crate) fn keep_longest(split: &mut [bool], budget: usize, len: impl Fn(usize) -> f64) {
    let mut order: Vec<usize> = (0..split.len()).filter(|&i| split[i]).collect();
    crate::sort::by_key_descending(&mut order, |&i| len(i));
    for &i in &order[budget..] {
        split[i] = false;
    }
}
