//! Gap spread over a load range, and the flat band, both exact on the piecewise-linear
//! curve.
//!
//! **Interpolation.** Between two successive points of a [`SteadyCurve`] (ordered by
//! P1) the characteristic is taken as the straight segment in the (F, h) plane. The
//! equilibria at a load F are all the segment points at that F, so an S-bend whose load
//! turns back gives several gaps at one load, and every one of them counts. A segment
//! with equal end loads contributes all its gaps at that load.

use crate::steady::SteadyCurve;
use serde::{Deserialize, Serialize};

/// The least and largest equilibrium gap over a load range \[m\].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct GapRange {
    /// Smallest gap \[m\].
    pub h_min: f64,
    /// Largest gap \[m\].
    pub h_max: f64,
}

impl GapRange {
    /// h_max − h_min \[m\].
    pub fn spread(&self) -> f64 {
        self.h_max - self.h_min
    }
}

/// The flat band of a curve: the widest load interval whose equilibrium gaps all lie in
/// a window of height δ. Where an S-bend's branch ends at a turning point, the interval
/// can be open at that end (the turning gap itself is outside the window); the band is
/// then its closure, and `gaps` are those of its interior.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct FlatBand {
    /// Lower end F₁ \[N\].
    pub load_lo: f64,
    /// Upper end F₂ \[N\].
    pub load_hi: f64,
    /// The gaps of the equilibria over \[F₁, F₂\] (spread ≤ δ) \[m\].
    pub gaps: GapRange,
}

impl FlatBand {
    /// Width F₂ − F₁ \[N\].
    pub fn width(&self) -> f64 {
        self.load_hi - self.load_lo
    }

    /// Middle of the gap range \[m\].
    pub fn h_mid(&self) -> f64 {
        0.5 * (self.gaps.h_min + self.gaps.h_max)
    }
}

/// Segment end points (F, h).
fn segments(curve: &SteadyCurve) -> impl Iterator<Item = ((f64, f64), (f64, f64))> + '_ {
    curve
        .points
        .windows(2)
        .map(|w| ((w[0].load, w[0].h), (w[1].load, w[1].h)))
}

/// The gap at load `f` on the segment a → b (`f` between their loads).
fn h_at(a: (f64, f64), b: (f64, f64), f: f64) -> f64 {
    if b.0 == a.0 {
        return a.1;
    }
    let t = ((f - a.0) / (b.0 - a.0)).clamp(0.0, 1.0);
    a.1 + t * (b.1 - a.1)
}

/// All equilibrium gaps at loads in \[`lo`, `hi`\] (every branch of an S-bend): `None`
/// if the curve does not carry every load of the range (or the range is empty or not
/// finite). Exact on the piecewise-linear curve.
pub fn gap_range(curve: &SteadyCurve, lo: f64, hi: f64) -> Option<GapRange> {
    let (fmin, fmax) = curve.load_span();
    if !(lo.is_finite() && hi.is_finite() && lo <= hi && lo >= fmin && hi <= fmax) {
        return None;
    }
    let mut r = GapRange {
        h_min: f64::INFINITY,
        h_max: f64::NEG_INFINITY,
    };
    for (a, b) in segments(curve) {
        let (sl, sh) = (a.0.min(b.0), a.0.max(b.0));
        let (cl, ch) = (sl.max(lo), sh.min(hi));
        if cl > ch {
            continue;
        }
        let (ha, hb) = if a.0 == b.0 {
            (a.1, b.1)
        } else {
            (h_at(a, b, cl), h_at(a, b, ch))
        };
        r.h_min = r.h_min.min(ha.min(hb));
        r.h_max = r.h_max.max(ha.max(hb));
    }
    r.h_min.is_finite().then_some(r)
}

/// The gap of the first equilibrium along the curve at load `f` (the largest-gap one on
/// an S-bend: the state reached by loading from zero), interpolated on the first segment
/// whose loads bracket `f`; `None` where the curve does not carry `f`.
pub fn first_gap_at(curve: &SteadyCurve, f: f64) -> Option<f64> {
    if !f.is_finite() {
        return None;
    }
    segments(curve)
        .find(|(a, b)| a.0.min(b.0) <= f && f <= a.0.max(b.0))
        .map(|(a, b)| h_at(a, b, f))
}

/// The least static stiffness k = −dF/dh over the equilibria at loads in \[`lo`, `hi`\]
/// \[N/m\]: the nodes inside the range and the ends interpolated on every segment that
/// crosses them; a fold node (±∞) is skipped, so a middle branch shows as negative.
/// `None` if no node or segment lies in the range.
pub fn min_stiffness(curve: &SteadyCurve, lo: f64, hi: f64) -> Option<f64> {
    let mut least = f64::INFINITY;
    let mut seen = false;
    let mut take = |k: f64| {
        seen = true;
        if k.is_finite() {
            least = least.min(k);
        }
    };
    for w in curve.points.windows(2) {
        let (a, b) = (&w[0], &w[1]);
        if (lo..=hi).contains(&a.load) {
            take(a.stiffness);
        }
        for edge in [lo, hi] {
            let (fl, fh) = (a.load.min(b.load), a.load.max(b.load));
            if fl < edge && edge < fh && a.stiffness.is_finite() && b.stiffness.is_finite() {
                let t = (edge - a.load) / (b.load - a.load);
                take(a.stiffness + t * (b.stiffness - a.stiffness));
            }
        }
    }
    if let Some(last) = curve.points.last() {
        if (lo..=hi).contains(&last.load) {
            take(last.stiffness);
        }
    }
    (seen && least.is_finite()).then_some(least)
}

/// The t ∈ \[0, 1\] interval of the segment a → b whose gap lies in \[w0, w1\], if any.
fn in_window(a: (f64, f64), b: (f64, f64), w0: f64, w1: f64) -> Option<(f64, f64)> {
    let dh = b.1 - a.1;
    if dh == 0.0 {
        return (a.1 >= w0 && a.1 <= w1).then_some((0.0, 1.0));
    }
    let (t0, t1) = ((w0 - a.1) / dh, (w1 - a.1) / dh);
    let (t0, t1) = (t0.min(t1).max(0.0), t0.max(t1).min(1.0));
    (t0 <= t1).then_some((t0, t1))
}

/// For a curve whose load never decreases along it: the stretch of loads around node
/// `k` (inside the window \[w0, w1\]) over which the curve stays in the window, walking
/// out from `k` to the first crossings of the window's edges.
fn run_through(curve: &SteadyCurve, k: usize, w0: f64, w1: f64) -> (f64, f64) {
    let pts = &curve.points;
    let inside = |i: usize| pts[i].h >= w0 && pts[i].h <= w1;
    let fh = |i: usize| (pts[i].load, pts[i].h);
    let edge = |a: (f64, f64), b: (f64, f64)| {
        // a inside, b outside: the load where the segment leaves the window.
        let w = if b.1 > w1 { w1 } else { w0 };
        if b.1 == a.1 {
            a.0
        } else {
            a.0 + (w - a.1) / (b.1 - a.1) * (b.0 - a.0)
        }
    };
    let mut lo = k;
    while lo > 0 && inside(lo - 1) {
        lo -= 1;
    }
    let left = if lo > 0 {
        edge(fh(lo), fh(lo - 1))
    } else {
        pts[0].load
    };
    let mut hi = k;
    while hi + 1 < pts.len() && inside(hi + 1) {
        hi += 1;
    }
    let right = if hi + 1 < pts.len() {
        edge(fh(hi), fh(hi + 1))
    } else {
        pts[hi].load
    };
    (left, right)
}

/// The same for any curve: the loads of every segment part outside the window are
/// excluded; the widest stretch of the curve's load span left over.
fn widest_general(curve: &SteadyCurve, w0: f64, w1: f64) -> Option<(f64, f64)> {
    let mut bad: Vec<(f64, f64)> = Vec::new();
    for (a, b) in segments(curve) {
        let f = |t: f64| a.0 + t * (b.0 - a.0);
        let proj = |t0: f64, t1: f64| (f(t0).min(f(t1)), f(t0).max(f(t1)));
        match in_window(a, b, w0, w1) {
            None => bad.push(proj(0.0, 1.0)),
            Some((t0, t1)) => {
                if t0 > 0.0 {
                    bad.push(proj(0.0, t0));
                }
                if t1 < 1.0 {
                    bad.push(proj(t1, 1.0));
                }
            }
        }
    }
    crate::sort::by_key(&mut bad, |x| x.0);
    let (fmin, fmax) = curve.load_span();
    let mut best: Option<(f64, f64)> = None;
    let mut keep = |r: (f64, f64)| {
        if r.1 > r.0 && best.is_none_or(|b| r.1 - r.0 > b.1 - b.0) {
            best = Some(r);
        }
    };
    // Sweep the excluded stretches in order; what lies between them is allowed.
    let mut cursor = fmin;
    for (bl, bh) in bad {
        keep((cursor, bl));
        cursor = cursor.max(bh);
    }
    keep((cursor, fmax));
    best
}

/// The flat band of `curve` for a gap window of height `delta` \[m\]: the widest load
/// interval \[F₁, F₂\] over which every equilibrium gap (every branch of an S-bend)
/// lies within one window of height δ. `None` for δ ≤ 0, a non-finite δ or a curve
/// with fewer than two points.
///
/// The window is slid over candidate positions. Between two candidates the good
/// intervals keep their segments and their ends move linearly with the window (or stay
/// at a turning vertex), and the width is linear or concave in the position, so its
/// maximum is at a candidate: where the window's top or bottom passes through a node's
/// gap, and, where the load turns back (several gaps at one load), where it passes
/// through another branch's gap at a node's load, or where two branches at one load are
/// exactly δ apart. Exact on the piecewise-linear curve (branches that cross each other
/// in the (F, h) plane would add kinks not covered; the model's curves do not cross).
pub fn flat_band(curve: &SteadyCurve, delta: f64) -> Option<FlatBand> {
    if !(delta.is_finite() && delta > 0.0) || curve.points.len() < 2 {
        return None;
    }
    let monotone = curve.points.windows(2).all(|w| w[1].load >= w[0].load);
    // Nodes exactly on the window's edge must count as inside.
    let slack = 1e-12 * delta;
    let mut best: Option<(f64, f64)> = None;
    let mut keep = |r: (f64, f64)| {
        if best.is_none_or(|b| r.1 - r.0 > b.1 - b.0) {
            best = Some(r);
        }
    };
    if monotone {
        // The node that puts the window at a candidate lies in the closure of the run
        // that changes there: walking out from it finds that run.
        for (k, p) in curve.points.iter().enumerate() {
            for w0 in [p.h, p.h - delta] {
                keep(run_through(curve, k, w0 - slack, w0 + delta + slack));
            }
        }
    } else {
        let mut levels: Vec<f64> = curve
            .points
            .iter()
            .flat_map(|p| [p.h, p.h - delta])
            .collect();
        levels.extend(branch_levels(curve, delta));
        for w0 in levels {
            if let Some(r) = widest_general(curve, w0 - slack, w0 + delta + slack) {
                keep(r);
            }
        }
    }
    let (load_lo, load_hi) = best?;
    // Where a branch ends at a turning point the good interval is open there (the
    // turning gap itself is outside the window): read the gaps just inside the ends.
    let eps = 1e-9 * (load_hi - load_lo);
    let gaps = gap_range(curve, load_lo + eps, load_hi - eps)?;
    Some(FlatBand {
        load_lo,
        load_hi,
        gaps,
    })
}

/// Extra window positions (bottom edge) where the load turns back: for every two
/// segments whose load ranges overlap, the other's gap at each end load of one (top or
/// bottom of the window there), and the loads where the two are exactly δ apart.
fn branch_levels(curve: &SteadyCurve, delta: f64) -> Vec<f64> {
    let segs: Vec<((f64, f64), (f64, f64))> = segments(curve).collect();
    let range = |s: &((f64, f64), (f64, f64))| (s.0 .0.min(s.1 .0), s.0 .0.max(s.1 .0));
    let mut out = Vec::new();
    for (i, a) in segs.iter().enumerate() {
        let (al, ah) = range(a);
        for b in &segs[i + 1..] {
            let (bl, bh) = range(b);
            let (ol, oh) = (al.max(bl), ah.min(bh));
            if !(oh > ol) {
                continue;
            }
            for f in [a.0 .0, a.1 .0, b.0 .0, b.1 .0] {
                if (ol..=oh).contains(&f) {
                    for h in [h_at(a.0, a.1, f), h_at(b.0, b.1, f)] {
                        out.extend([h, h - delta]);
                    }
                }
            }
            // d(F) = h_a − h_b is linear on the overlap: where is it ±δ?
            let (d0, d1) = (
                h_at(a.0, a.1, ol) - h_at(b.0, b.1, ol),
                h_at(a.0, a.1, oh) - h_at(b.0, b.1, oh),
            );
            for target in [delta, -delta] {
                if d1 != d0 {
                    let t = (target - d0) / (d1 - d0);
                    if (0.0..=1.0).contains(&t) {
                        let f = ol + t * (oh - ol);
                        out.push(h_at(a.0, a.1, f).min(h_at(b.0, b.1, f)));
                    }
                }
            }
        }
    }
    out
}
