//! The paper's procedure (figure 4, MODEL.md §5): explicit Euler at Δt = 1e-7 s, an
//! initial static solution at fixed gap, then force stepping. Slow on purpose: it is
//! the reference the fast P1 sweep is checked and timed against.

use crate::circuit::{Circuit, PadState};
use crate::error::SolveError;
use crate::linear::{partials_at_state, OperatingState};
use crate::ode::{rates, State};
use crate::params::Params;
use crate::steady::{classify_zones, make_point, CurvePoint, SteadyCurve, Zone};
use serde::{Deserialize, Serialize};

/// Settings of the paper's procedure.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct PaperOptions {
    /// Euler step \[s\].
    pub dt: f64,
    /// Gap of the initial static solution \[m\].
    pub h0: f64,
    /// Force step ΔF of eq 15 \[N\].
    pub delta_f: f64,
    /// Most force steps.
    pub max_steps: usize,
    /// Stop when the gap falls below this \[m\].
    pub h_min: f64,
    /// Relative change per step below which a quantity counts as settled (eq 14).
    pub tol: f64,
    /// Most Euler steps to settle one point.
    pub max_euler_per_point: u64,
}

impl Default for PaperOptions {
    fn default() -> Self {
        PaperOptions {
            dt: 1e-7,
            h0: 20e-6,
            delta_f: 10.0,
            max_steps: 200,
            h_min: 0.5e-6,
            tol: 1e-12,
            max_euler_per_point: 20_000_000,
        }
    }
}

/// What one run of the procedure cost.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct PaperStats {
    /// Euler steps of the initial static solution.
    pub initial_steps: u64,
    /// Euler steps of all force steps.
    pub stepping_steps: u64,
    /// Settled points.
    pub points: usize,
}

/// Trace the valve-fed characteristic by the paper's procedure.
pub fn solve_curve_paper(params: &Params, opts: &PaperOptions) -> Result<SteadyCurve, SolveError> {
    solve_curve_paper_with_stats(params, opts).map(|(c, _)| c)
}

/// Relative change of `new` against `old`, scaled by `new` (eq 14).
fn rel_change(new: f64, old: f64) -> f64 {
    if new == 0.0 {
        f64::INFINITY
    } else {
        ((new - old) / new).abs()
    }
}

/// As [`solve_curve_paper`], also returning the cost.
pub fn solve_curve_paper_with_stats(
    params: &Params,
    opts: &PaperOptions,
) -> Result<(SteadyCurve, PaperStats), SolveError> {
    let c = Circuit::new(params)?;
    let valid = opts.dt > 0.0
        && opts.dt.is_finite()
        && opts.h0 > 0.0
        && opts.delta_f > 0.0
        && opts.tol > 0.0;
    if !valid {
        return Err(SolveError::OutOfDomain {
            what: "paper options need dt, h0, delta_f and tol > 0",
        });
    }
    let mut stats = PaperStats::default();
    let (mut s, f0) = fill_volumes(&c, params, opts, &mut stats)?;

    // Part 2 (fig 4b): force stepping, F_ext,i = F0 + i ΔF (eq 15), full system (eq 11, 12, 16).
    let mut points = vec![settled_point(&c, &s)];
    for i in 1..=opts.max_steps {
        let f_ext = f0 + i as f64 * opts.delta_f;
        // No equilibrium carries more than eq 13 at P0 = Ps (P0 ≤ P2 ≤ P1 ≤ Ps in steady
        // state). Beyond it the pad only sinks, slowly, on its squeeze film.
        if f_ext >= c.load(params.ps) {
            break;
        }
        let (end, n) = settle_at_load(&c, params, opts, &mut s, f_ext)?;
        stats.stepping_steps += n;
        if end == StepEnd::Touchdown {
            // The pad cannot carry this load; the curve ends here.
            return Ok(finish(params, points, stats));
        }
        points.push(settled_point(&c, &s));
        if s.h < opts.h_min {
            break;
        }
    }
    Ok(finish(params, points, stats))
}

/// Part 1 (fig 4a): gap held at h0, volumes filled from ambient until F and G1 settle.
/// The settled state and its load F0.
fn fill_volumes(
    c: &Circuit,
    params: &Params,
    opts: &PaperOptions,
    stats: &mut PaperStats,
) -> Result<(State, f64), SolveError> {
    let dt = opts.dt;
    let mut s = State {
        p1: params.pa,
        p0: params.pa,
        h: opts.h0,
        v: 0.0,
    };
    let mut prev = rates(c, &s, 0.0);
    loop {
        s.p1 += dt * prev.dp1;
        s.p0 += dt * prev.dp0;
        stats.initial_steps += 1;
        let r = rates(c, &s, 0.0);
        let settled =
            rel_change(r.load, prev.load) < opts.tol && rel_change(r.g1, prev.g1) < opts.tol;
        prev = r;
        if settled {
            return Ok((s, prev.load));
        }
        if stats.initial_steps >= opts.max_euler_per_point {
            return Err(SolveError::NotSettled {
                load_n: r.load,
                steps: stats.initial_steps,
            });
        }
    }
}

/// How one force step of part 2 ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum StepEnd {
    /// F and G1 settled with the load on F_ext.
    Settled,
    /// The gap reached h_contact.
    Touchdown,
}

/// Euler steps of the full system under `f_ext` from `s` until the load settles on
/// `f_ext` (or touchdown); how it ended and the steps taken.
fn settle_at_load(
    c: &Circuit,
    params: &Params,
    opts: &PaperOptions,
    s: &mut State,
    f_ext: f64,
) -> Result<(StepEnd, u64), SolveError> {
    let dt = opts.dt;
    let mut prev = rates(c, s, f_ext);
    let mut n = 0u64;
    loop {
        s.p1 += dt * prev.dp1;
        s.p0 += dt * prev.dp0;
        s.h += dt * prev.dh;
        s.v += dt * prev.dv;
        n += 1;
        if s.h <= params.h_contact {
            return Ok((StepEnd::Touchdown, n));
        }
        let r = rates(c, s, f_ext);
        let settled = rel_change(r.load, prev.load) < opts.tol
            && rel_change(r.g1, prev.g1) < opts.tol
            && ((r.load - f_ext) / f_ext).abs() < 1e-8;
        prev = r;
        if settled {
            return Ok((StepEnd::Settled, n));
        }
        if n >= opts.max_euler_per_point {
            return Err(SolveError::NotSettled {
                load_n: f_ext,
                steps: n,
            });
        }
    }
}

fn settled_point(c: &Circuit, s: &State) -> CurvePoint {
    let r = rates(c, s, 0.0);
    let (x, regulating) = c.x_of_p1(s.p1);
    let at = OperatingState {
        p1: s.p1,
        p2: r.p2,
        h: s.h,
        x,
        regulating,
    };
    let lin = partials_at_state(c, &at);
    let zone = if regulating {
        Zone::Regulation
    } else {
        Zone::Bypass
    };
    let state = PadState {
        p1: s.p1,
        p2: r.p2,
        p0: s.p0,
        h: s.h,
        g: r.g1,
        load: c.load(s.p0),
    };
    make_point(&state, x, &lin, zone)
}

fn finish(
    params: &Params,
    mut points: Vec<CurvePoint>,
    mut stats: PaperStats,
) -> (SteadyCurve, PaperStats) {
    let c = Circuit::from_valid(params);
    let p1_b = c.p1_bypass_end();
    let (b, cc) = classify_zones(
        &mut points,
        (p1_b > params.pa && p1_b < params.ps).then_some(p1_b),
    );
    stats.points = points.len();
    (
        SteadyCurve {
            points,
            b,
            c: cc,
            ..SteadyCurve::default()
        },
        stats,
    )
}
