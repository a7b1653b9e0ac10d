//! The P1 sweep of the 2-D film curve: initial nodes in u = ln((Ps − P1)/(Ps − Pa)),
//! refinement by arc length and turning in normalised (h, F, G), folds located by
//! Brent on D, zones as the lumped curve's.

use super::curve::FilmCurve;
use super::Film2dError;
use crate::error::SolveError;
use crate::steady::{classify_zones, CurveOptions, CurvePoint, GapWindow, SteadyCurve, Zone};

const U_MIN: f64 = -30.0;
const U_MAX: f64 = -1e-3;
const INITIAL_NODES: usize = 40;

type Node = (f64, CurvePoint);

impl FilmCurve {
    fn node(&mut self, u: f64, guess: f64, reg: Option<bool>) -> Result<Node, SolveError> {
        let p1 = self.tracer.p1_of_u(u);
        Ok((u, self.point_at_p1(p1, guess, reg)?))
    }

    /// Trace the valve-fed characteristic with the 2-D film.
    pub fn curve(&mut self, opts: &CurveOptions) -> Result<SteadyCurve, Film2dError> {
        let c = self.tracer.c;
        let p1_b = c.p1_bypass_end();
        let u_b = (p1_b > c.p.pa && p1_b < c.p.ps)
            .then(|| self.tracer.u_of_p1(p1_b))
            .filter(|u| (U_MIN..=U_MAX).contains(u));
        let mut us: Vec<f64> = (0..INITIAL_NODES)
            .map(|i| U_MAX + (U_MIN - U_MAX) * i as f64 / (INITIAL_NODES - 1) as f64)
            .collect();
        us.extend(u_b);
        crate::sort::by_key_descending(&mut us, |&u| u);
        us.dedup();
        let mut nodes: Vec<Node> = Vec::new();
        let mut guess = 2.0 * opts.h_max;
        for u in us {
            let reg = (Some(u) == u_b).then_some(true);
            match self.node(u, guess, reg) {
                Ok(n) => {
                    guess = n.1.h;
                    nodes.push(n);
                }
                Err(SolveError::OutOfDomain { .. }) if nodes.is_empty() => continue,
                Err(SolveError::OutOfDomain { .. }) => break,
                Err(e) => return Err(e.into()),
            }
        }
        trim(&mut nodes, opts);
        self.refine(&mut nodes, opts)?;
        self.insert_folds(&mut nodes)?;
        trim(&mut nodes, opts);
        let mut points: Vec<CurvePoint> = nodes.into_iter().map(|n| n.1).collect();
        let (b, cc) = classify_zones(&mut points, u_b.map(|_| p1_b));
        let folds = (0..points.len()).filter(|&i| points[i].fold).collect();
        let curve = SteadyCurve {
            points,
            b,
            c: cc,
            folds,
            window: GapWindow::of(opts),
            note: None,
        };
        if curve.count_in_window(opts) < opts.min_points.min(opts.max_points / 2) {
            return Err(SolveError::Unresolved {
                what: "too few points in the gap window (2-D film)",
            }
            .into());
        }
        Ok(curve)
    }

    fn refine(&mut self, nodes: &mut Vec<Node>, opts: &CurveOptions) -> Result<(), SolveError> {
        let in_window = |h: f64| h >= opts.h_min && h <= opts.h_max;
        let mut spacing = 1.0;
        for _pass in 0..40 {
            let (mut fs, mut gs) = (1.0f64, 1e-12f64);
            for n in nodes.iter().filter(|n| in_window(n.1.h)) {
                fs = fs.max(n.1.load);
                gs = gs.max(n.1.flow);
            }
            let xy: Vec<[f64; 3]> = nodes
                .iter()
                .map(|n| [n.1.h / opts.h_max, n.1.load / fs, n.1.flow / gs])
                .collect();
            let len = |i: usize| {
                (0..3)
                    .map(|k| (xy[i][k] - xy[i + 1][k]).powi(2))
                    .sum::<f64>()
                    .sqrt()
            };
            let nseg = nodes.len().saturating_sub(1);
            let seg_in = |i: usize| in_window(nodes[i].1.h) || in_window(nodes[i + 1].1.h);
            let total: f64 = (0..nseg).filter(|&i| seg_in(i)).map(len).sum();
            let count = nodes.iter().filter(|n| in_window(n.1.h)).count();
            let delta = total / (spacing * opts.min_points as f64);
            let mut split: Vec<bool> = (0..nseg).map(|i| seg_in(i) && len(i) > delta).collect();
            for j in 1..nseg {
                let d1 = [xy[j][0] - xy[j - 1][0], xy[j][1] - xy[j - 1][1]];
                let d2 = [xy[j + 1][0] - xy[j][0], xy[j + 1][1] - xy[j][1]];
                let (l1, l2) = (d1[0].hypot(d1[1]), d2[0].hypot(d2[1]));
                if !seg_in(j) || l1 * l2 == 0.0 || l1.min(l2) < delta / 32.0 {
                    continue;
                }
                if (d1[0] * d2[0] + d1[1] * d2[1]) / (l1 * l2) < 6f64.to_radians().cos() {
                    split[j - 1] = true;
                    split[j] = true;
                }
            }
            for (i, s) in split.iter_mut().enumerate() {
                *s &= (nodes[i].0 - nodes[i + 1].0).abs() >= 1e-9;
            }
            let wanted = split.iter().filter(|s| **s).count();
            if wanted == 0 {
                if count >= opts.min_points {
                    return Ok(());
                }
                spacing *= 1.3;
                continue;
            }
            let budget = opts.max_points.saturating_sub(nodes.len());
            if budget == 0 {
                return Ok(());
            }
            if wanted > budget {
                crate::steady::refine::keep_longest(&mut split, budget, len);
            }
            let mut next = Vec::with_capacity(nodes.len() + wanted);
            for i in 0..nodes.len() {
                next.push(nodes[i]);
                if i < nseg && split[i] {
                    let (a, b) = (nodes[i], nodes[i + 1]);
                    match self.node(0.5 * (a.0 + b.0), (a.1.h * b.1.h).sqrt(), None) {
                        Ok(n) => next.push(n),
                        Err(SolveError::OutOfDomain { .. }) => {}
                        Err(e) => return Err(e),
                    }
                }
            }
            *nodes = next;
        }
        Ok(())
    }

    fn insert_folds(&mut self, nodes: &mut Vec<Node>) -> Result<(), SolveError> {
        let mut out = Vec::with_capacity(nodes.len() + 4);
        for i in 0..nodes.len() {
            out.push(nodes[i]);
            let Some(&b) = nodes.get(i + 1) else { break };
            let a = nodes[i];
            let regulating = a.1.zone == Zone::Regulation && b.1.zone == Zone::Regulation;
            if !regulating || a.1.denominator.signum() == b.1.denominator.signum() {
                continue;
            }
            let guess = (a.1.h * b.1.h).sqrt();
            let d_at = |u: f64| {
                self.node(u, guess, Some(true))
                    .map_or(f64::NAN, |n| n.1.denominator)
            };
            let Ok(u) = crate::roots::brent(d_at, a.0, b.0, 1e-13) else {
                continue;
            };
            let mut n = self.node(u, guess, Some(true))?;
            n.1.stiffness = f64::INFINITY;
            n.1.k_valve = f64::INFINITY;
            n.1.fold = true;
            out.push(n);
        }
        out.dedup_by(|later, earlier| {
            let same = later.1.p1 == earlier.1.p1;
            if same && later.1.fold {
                *earlier = *later;
            }
            same
        });
        *nodes = out;
        Ok(())
    }
}

/// Keep the contiguous stretch that reaches just past the gap window at both ends.
fn trim(nodes: &mut Vec<Node>, opts: &CurveOptions) {
    let (top, bottom) = (1.5 * opts.h_max, 0.8 * opts.h_min);
    let first = nodes.windows(2).take_while(|w| w[1].1.h > top).count();
    nodes.drain(..first);
    let tail = nodes
        .windows(2)
        .rev()
        .take_while(|w| w[0].1.h < bottom)
        .count();
    nodes.truncate(nodes.len() - tail);
}
