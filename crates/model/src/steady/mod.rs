//! Steady state by the P1 sweep of MODEL.md §4. For a fixed valve pressure P1 the
//! nozzle flow G1 is known, and one gap carries it; sweeping P1 traces the whole
//! load–gap characteristic, folds included. Adaptive in P1, with folds located exactly.

use crate::circuit::{Circuit, PadState};
use crate::error::SolveError;
use crate::linear::{partials_at_state, partials_with_valve, OperatingState, Partials};
use crate::params::Params;
use crate::roots::brent;
use serde::{Deserialize, Serialize};

mod gap;
mod point;
pub(crate) mod refine;
mod window;

use point::Node;
pub use point::{CurveOptions, CurvePoint, Zone};
use window::note_for;
pub use window::{CurveNote, GapWindow};

/// A traced characteristic, ordered by P1 (load mostly rising, gap mostly falling).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct SteadyCurve {
    /// The points, ordered by P1.
    pub points: Vec<CurvePoint>,
    /// Index of point B (the membrane leaves x_bp), if the curve has one.
    pub b: Option<usize>,
    /// Index of point C (maximum air consumption after B), if the curve has one.
    pub c: Option<usize>,
    /// Indices of the folds (infinite stiffness), in order.
    pub folds: Vec<usize>,
    /// The gap window the curve is resolved over (the requested one, or one chosen
    /// from the curve when the characteristic lies elsewhere: see [`CurveNote::WindowMoved`]).
    #[serde(default)]
    pub window: GapWindow,
    /// What is degenerate or unusual about this curve, as one physical sentence
    /// (`None` for an ordinary characteristic such as the presets').
    #[serde(default)]
    pub note: Option<CurveNote>,
}

/// P1 = Ps − (Ps − Pa) e^u: u → 0 is P1 → Pa (no load), u → −∞ is P1 → Ps (h → 0).
/// Near Ps the gap goes as (Ps − P1)^(1/6), so u is the parameter that spreads points.
const U_MIN: f64 = -30.0;
const U_MAX: f64 = -1e-3;
const H_CAP: f64 = 1e-3;
const H_FLOOR: f64 = 1e-9;
const INITIAL_NODES: usize = 48;

/// Traces curves of one parameter set.
#[derive(Debug, Clone, Copy)]
pub struct Tracer {
    /// The circuit.
    pub c: Circuit,
}

impl Tracer {
    /// Validate and build.
    pub fn new(params: &Params) -> Result<Self, SolveError> {
        Ok(Tracer {
            c: Circuit::new(params)?,
        })
    }

    /// P1 at sweep parameter u.
    pub fn p1_of_u(&self, u: f64) -> f64 {
        let p = &self.c.p;
        p.ps - (p.ps - p.pa) * u.exp()
    }

    /// Sweep parameter of a valve pressure.
    pub fn u_of_p1(&self, p1: f64) -> f64 {
        let p = &self.c.p;
        ((p.ps - p1) / (p.ps - p.pa)).ln()
    }

    /// The equilibrium at valve pressure `p1`. `regulating` overrides eq 2's test
    /// (used at B itself, where x = x_bp but the right-hand side is the regulation zone).
    pub fn point_at_p1(
        &self,
        p1: f64,
        h_guess: f64,
        regulating: Option<bool>,
    ) -> Result<CurvePoint, SolveError> {
        let c = &self.c;
        let (x, reg) = c.x_of_p1(p1);
        let reg = regulating.unwrap_or(reg);
        let f1 = c.g1(p1, x).checked()?;
        let s = self.gap_for_flow(p1, f1.g, h_guess)?;
        let at = OperatingState {
            p1,
            p2: s.p2,
            h: s.h,
            x,
            regulating: reg,
        };
        let lin = partials_with_valve(c, &at, &f1);
        if [lin.k, lin.denominator, lin.k_passive]
            .iter()
            .any(|v| v.is_nan())
        {
            return Err(SolveError::OutOfDomain {
                what: "linearisation not resolvable in double precision",
            });
        }
        let zone = if reg { Zone::Regulation } else { Zone::Bypass };
        Ok(make_point(&s, x, &lin, zone))
    }

    fn node(&self, u: f64, h_guess: f64, regulating: Option<bool>) -> Result<Node, SolveError> {
        Ok(Node {
            u,
            pt: self.point_at_p1(self.p1_of_u(u), h_guess, regulating)?,
        })
    }

    /// Trace the valve-fed characteristic. Every valid parameter set gives a curve
    /// (issue 12): over the window of `opts` where the characteristic passes through it,
    /// otherwise over a window chosen from the curve; degenerate curves carry a
    /// [`CurveNote`] saying which zone the valve stays in and why.
    pub fn curve(&self, opts: &CurveOptions) -> Result<SteadyCurve, SolveError> {
        let p1_b = self.c.p1_bypass_end();
        let u_b = if p1_b > self.c.p.pa && p1_b < self.c.p.ps {
            Some(self.u_of_p1(p1_b)).filter(|u| (U_MIN..=U_MAX).contains(u))
        } else {
            None
        };
        let runs = self.initial_runs(u_b)?;
        let requested = GapWindow::of(opts);
        let Some(pick) = pick_run(&runs, &requested) else {
            return Ok(SteadyCurve {
                window: requested,
                note: Some(CurveNote::PadNeverLifts),
                ..SteadyCurve::default()
            });
        };
        let dropped_bypass = runs[..pick]
            .iter()
            .flatten()
            .any(|n| n.pt.zone == Zone::Bypass);
        let run = &runs[pick];
        let mut curve = self.resolve(run.clone(), opts, u_b.map(|_| p1_b))?;
        let mut moved = None;
        if curve.count_in_window(opts) < opts.min_points.min(opts.max_points / 2) {
            // The characteristic lies elsewhere: resolve it over its own gap range.
            if let Some(window) = GapWindow::around(run) {
                let o = CurveOptions {
                    h_min: window.h_min,
                    h_max: window.h_max,
                    ..*opts
                };
                curve = self.resolve(run.clone(), &o, u_b.map(|_| p1_b))?;
                curve.window = window;
                moved = Some((window, requested));
            }
        }
        let zones = (
            curve.points.first().map(|p| p.zone),
            curve.points.last().map(|p| p.zone),
        );
        curve.note = note_for(&self.c.p, p1_b, zones, dropped_bypass, moved);
        Ok(curve)
    }

    /// The initial grid from low load (u ≈ 0) to high load (u = U_MIN), split into the
    /// contiguous runs of nodes that resolve: nodes whose gap is above H_CAP (almost no
    /// load), below H_FLOOR or past the resolution of f64 separate the runs.
    fn initial_runs(&self, u_b: Option<f64>) -> Result<Vec<Vec<Node>>, SolveError> {
        let mut us: Vec<f64> = (0..INITIAL_NODES)
            .map(|i| U_MAX + (U_MIN - U_MAX) * i as f64 / (INITIAL_NODES - 1) as f64)
            .collect();
        if let Some(ub) = u_b {
            us.push(ub);
        }
        crate::sort::by_key_descending(&mut us, |&u| u);
        us.dedup();
        let mut runs: Vec<Vec<Node>> = vec![Vec::with_capacity(INITIAL_NODES + 1)];
        let mut guess = 1e-4;
        for u in us {
            let reg = (Some(u) == u_b).then_some(true);
            match self.node(u, guess, reg) {
                Ok(n) => {
                    guess = n.pt.h;
                    runs.last_mut().expect("one run at least").push(n);
                }
                Err(SolveError::OutOfDomain { .. }) => {
                    if runs.last().is_some_and(|r| !r.is_empty()) {
                        runs.push(Vec::new());
                    }
                }
                Err(e) => return Err(e),
            }
        }
        runs.retain(|r| !r.is_empty());
        Ok(runs)
    }

    /// Refine one run over the window of `opts` into a classified curve.
    fn resolve(
        &self,
        mut nodes: Vec<Node>,
        opts: &CurveOptions,
        p1_b: Option<f64>,
    ) -> Result<SteadyCurve, SolveError> {
        nodes.reserve(opts.max_points + 16);
        self.trim(&mut nodes, opts);
        self.refine(&mut nodes, opts)?;
        self.insert_folds(&mut nodes)?;
        self.trim(&mut nodes, opts);
        let mut points: Vec<CurvePoint> = nodes.into_iter().map(|n| n.pt).collect();
        // A run that ends before B is the valve's by-pass zone alone: no B on it.
        let p1_b = p1_b.filter(|&pb| points.last().is_some_and(|p| p.p1 >= pb));
        let (b, c) = classify_zones(&mut points, p1_b);
        let folds = points
            .iter()
            .enumerate()
            .filter(|(_, p)| p.fold)
            .map(|(i, _)| i)
            .collect();
        Ok(SteadyCurve {
            points,
            b,
            c,
            folds,
            window: GapWindow::of(opts),
            note: None,
        })
    }
}

/// The run the curve is made of: the one with the most nodes in `window`, then the
/// most nodes; the earliest (lowest P1) among equals. `None` when there is no run.
fn pick_run(runs: &[Vec<Node>], window: &GapWindow) -> Option<usize> {
    let score = |r: &Vec<Node>| {
        let inside = r.iter().filter(|n| window.contains(n.pt.h)).count();
        (inside, r.len())
    };
    let mut best: Option<(usize, (usize, usize))> = None;
    for (i, r) in runs.iter().enumerate() {
        let s = score(r);
        if best.is_none_or(|(_, b)| s > b) {
            best = Some((i, s));
        }
    }
    best.map(|(i, _)| i)
}

/// Set the zones of points ordered by P1 and return the indices of B and C.
/// `p1_b` is the valve pressure at which the membrane leaves x_bp (None: it never
/// does within (Pa, Ps)). Points must carry Bypass/Regulation from eq 2 already.
pub(crate) fn classify_zones(
    points: &mut [CurvePoint],
    p1_b: Option<f64>,
) -> (Option<usize>, Option<usize>) {
    let b = p1_b.and_then(|pb| points.iter().position(|p| p.p1 >= pb));
    let regulates_from = match b {
        Some(i) => Some(i),
        None if points.first().is_some_and(|p| p.zone == Zone::Regulation) => Some(0),
        None => None,
    };
    let c = regulates_from.and_then(|start| {
        (start..points.len()).max_by(|&i, &j| points[i].flow.total_cmp(&points[j].flow))
    });
    if let Some(start) = regulates_from {
        for p in &mut points[start..] {
            p.zone = Zone::Regulation;
        }
    }
    if let Some(ci) = c {
        for p in &mut points[ci + 1..] {
            p.zone = Zone::Saturation;
        }
    }
    (b, c)
}

/// The curve point of a solved pad state with membrane position `x`, its linearisation
/// and zone (not a fold; the caller marks folds).
pub(crate) fn make_point(s: &PadState, x: f64, lin: &Partials, zone: Zone) -> CurvePoint {
    CurvePoint {
        p1: s.p1,
        p2: s.p2,
        p0: s.p0,
        h: s.h,
        x,
        load: s.load,
        flow: s.g,
        stiffness: lin.k,
        k_passive: lin.k_passive,
        k_valve: lin.k_valve,
        denominator: lin.denominator,
        zone,
        fold: false,
    }
}

/// The mass balance G1 = n·G2 = G3 of a reported point, each flow evaluated forward
/// from the point's own state (not from the solver's internals).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Balance {
    /// Nozzle flow G1(P1, x) \[kg/s\].
    pub g1: f64,
    /// Orifice flow n·G2(P1, P2, h) \[kg/s\].
    pub ng2: f64,
    /// Film outflow G3(P0, h) \[kg/s\].
    pub g3: f64,
    /// Largest relative deviation of n·G2 and G3 from G1.
    pub error: f64,
    /// Relative change of G2 that rounding the stored P2 alone causes, |∂ln G2/∂ln P2|·ε:
    /// at sub-µm gaps P2/P1 → 1 and this exceeds 1e-9, so `error` cannot be smaller.
    pub conditioning: f64,
}

impl CurvePoint {
    /// Names of the `f64` fields, in declaration order: the order of [`CurvePoint::numbers`].
    pub const NUMBER_FIELDS: [&'static str; 11] = [
        "p1",
        "p2",
        "p0",
        "h",
        "x",
        "load",
        "flow",
        "stiffness",
        "k_passive",
        "k_valve",
        "denominator",
    ];

    /// The `f64` fields in declaration order ([`CurvePoint::NUMBER_FIELDS`]).
    pub fn numbers(&self) -> [f64; 11] {
        [
            self.p1,
            self.p2,
            self.p0,
            self.h,
            self.x,
            self.load,
            self.flow,
            self.stiffness,
            self.k_passive,
            self.k_valve,
            self.denominator,
        ]
    }

    /// The point with [`CurvePoint::numbers`] `v`, its zone and fold flag.
    pub fn from_numbers(v: [f64; 11], zone: Zone, fold: bool) -> CurvePoint {
        let [p1, p2, p0, h, x, load, flow, stiffness, k_passive, k_valve, denominator] = v;
        CurvePoint {
            p1,
            p2,
            p0,
            h,
            x,
            load,
            flow,
            stiffness,
            k_passive,
            k_valve,
            denominator,
            zone,
            fold,
        }
    }

    /// Forward mass balance of this point (valve-fed points; `c` built from the same parameters).
    pub fn balance(&self, c: &Circuit) -> Balance {
        let g1 = c.g1(self.p1, self.x).g;
        let f2 = c.g2(self.p1, self.p2, self.h);
        let ng2 = c.n * f2.g;
        let g3 = c.g3(self.p0, self.h);
        let rel = |v: f64| ((v - g1) / g1).abs();
        Balance {
            g1,
            ng2,
            g3,
            error: rel(ng2).max(rel(g3)),
            conditioning: (f2.dphi / f2.phi * self.p2 / self.p1).abs() * f64::EPSILON,
        }
    }

    /// The first of [`CurvePoint::numbers`] that is not finite where it must be: every
    /// number but the stiffness and the valve's share, which are ±∞ at a flagged fold.
    pub fn non_finite(&self) -> Option<(&'static str, f64)> {
        let may_be_infinite = |name| self.fold && (name == "stiffness" || name == "k_valve");
        Self::NUMBER_FIELDS
            .into_iter()
            .zip(self.numbers())
            .find(|&(name, v)| v.is_nan() || (v.is_infinite() && !may_be_infinite(name)))
    }

    /// Every value finite, except the stiffness (and the valve's share) exactly at a
    /// flagged fold (±∞).
    pub fn is_finite_except_fold(&self) -> bool {
        self.non_finite().is_none()
    }
}

impl SteadyCurve {
    /// Number of points with h inside the options' window.
    pub fn count_in_window(&self, opts: &CurveOptions) -> usize {
        self.points
            .iter()
            .filter(|p| p.h >= opts.h_min && p.h <= opts.h_max)
            .count()
    }

    /// Smallest and largest load on the curve \[N\].
    pub fn load_span(&self) -> (f64, f64) {
        self.points
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| {
                (lo.min(p.load), hi.max(p.load))
            })
    }
}

/// Trace the valve-fed characteristic of `params`.
pub fn solve_curve(params: &Params, opts: &CurveOptions) -> Result<SteadyCurve, SolveError> {
    Tracer::new(params)?.curve(opts)
}

/// The passive pad (orifices fed straight from Ps), log-spaced in h over the window
/// widened as the valve curve's trim (0.8 h_min … 1.5 h_max), `opts.min_points` points.
pub fn solve_passive(params: &Params, opts: &CurveOptions) -> Result<SteadyCurve, SolveError> {
    let c = Circuit::new(params)?;
    let n = opts.min_points.max(2);
    let (lo, hi) = ((0.8 * opts.h_min).ln(), (1.5 * opts.h_max).ln());
    let mut points = Vec::with_capacity(n);
    for i in 0..n {
        // From large gap to small gap: the same direction as the valve curve (load rising).
        let h = (hi + (lo - hi) * i as f64 / (n - 1) as f64).exp();
        let s = c.pad_state(params.ps, h)?;
        let lin = partials_at_state(&c, &OperatingState::passive(params.ps, s.p2, h, params.xbp));
        let mut pt = make_point(&s, 0.0, &lin, Zone::Passive);
        // No valve: the stiffness is the pad's own.
        pt.stiffness = lin.k_passive;
        pt.k_valve = 0.0;
        pt.denominator = 0.0;
        points.push(pt);
    }
    Ok(SteadyCurve {
        points,
        window: GapWindow::of(opts),
        ..SteadyCurve::default()
    })
}

/// The equilibrium of the valve-fed pad at external load `load` \[N\]: the first
/// (largest-gap) point of the curve that carries it, refined exactly in P1.
pub fn point_at_load(params: &Params, load: f64) -> Result<CurvePoint, SolveError> {
    let tracer = Tracer::new(params)?;
    let curve = tracer.curve(&CurveOptions::default())?;
    point_on_curve(&tracer, &curve, load)
}

/// As [`point_at_load`], on an already traced curve of the same parameters.
pub fn point_on_curve(
    tracer: &Tracer,
    curve: &SteadyCurve,
    load: f64,
) -> Result<CurvePoint, SolveError> {
    let (min_n, max_n) = curve.load_span();
    let out_of_range = SolveError::LoadOutOfRange {
        load_n: load,
        min_n,
        max_n,
    };
    if !load.is_finite() {
        return Err(out_of_range);
    }
    let pts = &curve.points;
    let Some(i) = (0..pts.len().saturating_sub(1))
        .find(|&i| (pts[i].load - load) * (pts[i + 1].load - load) <= 0.0)
    else {
        return Err(out_of_range);
    };
    let (a, b) = (pts[i], pts[i + 1]);
    if a.load == load {
        return Ok(a);
    }
    if b.load == load {
        return Ok(b);
    }
    let (ua, ub) = (tracer.u_of_p1(a.p1), tracer.u_of_p1(b.p1));
    let guess = (a.h * b.h).sqrt();
    let reg = (a.zone != Zone::Bypass && b.zone != Zone::Bypass).then_some(true);
    let f = |u: f64| {
        tracer
            .point_at_p1(tracer.p1_of_u(u), guess, reg)
            .map(|p| p.load - load)
            .unwrap_or(f64::NAN)
    };
    let u = brent(f, ua, ub, 1e-14).map_err(|_| SolveError::NoConvergence {
        what: "point at load",
    })?;
    let mut p = tracer.point_at_p1(tracer.p1_of_u(u), guess, reg)?;
    // Zone from the curve's classification (C is known only along the whole curve).
    p.zone = if b.zone == Zone::Saturation && a.zone == Zone::Saturation {
        Zone::Saturation
    } else {
        a.zone
    };
    Ok(p)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_round_trip_and_only_a_fold_may_be_infinite() {
        let p = solve_curve(&Params::default(), &CurveOptions::default()).unwrap();
        let fold = p.points[p.folds[0]];
        assert!(fold.stiffness.is_infinite());
        assert_eq!(
            CurvePoint::from_numbers(fold.numbers(), fold.zone, fold.fold),
            fold
        );
        assert_eq!(fold.non_finite(), None);
        let unflagged = CurvePoint {
            fold: false,
            ..fold
        };
        assert_eq!(
            unflagged.non_finite().map(|(name, _)| name),
            Some("stiffness")
        );
        let nan = CurvePoint {
            k_valve: f64::NAN,
            ..fold
        };
        assert_eq!(nan.non_finite().map(|(name, _)| name), Some("k_valve"));
        let bad_load = CurvePoint {
            load: f64::INFINITY,
            ..fold
        };
        assert_eq!(bad_load.non_finite(), Some(("load", f64::INFINITY)));
        assert!(!bad_load.is_finite_except_fold());
    }
}
