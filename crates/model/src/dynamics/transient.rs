//! Step-force response of the valve-fed pad (MODEL.md §6): start at the equilibrium
//! carrying a load, change the external load by a step at t = 0, integrate the
//! four-state system adaptively, resample uniformly, and stop at touchdown (or lift-off).

use super::eigen::solve;
use super::integrator::{
    integrate, integrate_rosenbrock, Control, Dense, Failure, Limits, Problem, Stats, Tolerances,
};
use super::jacobian::{from_array, jacobian, to_array, STATE_SCALE};
use super::{check, positive_finite, DynamicsError};
use crate::circuit::Circuit;
use crate::ode::{rates, State};
use crate::params::Params;
use crate::steady::{point_at_load, CurvePoint};
use serde::{Deserialize, Serialize};

/// The adaptive integrator of a transient run.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Method {
    /// Rosenbrock 4(3), linearly implicit with the analytic Jacobian (default).
    Rosenbrock,
    /// Dormand–Prince 5(4), explicit.
    DormandPrince,
}

/// Settings of a transient run. SI units.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct TransientConfig {
    /// Integrator.
    pub method: Method,
    /// Simulated time after the step \[s\].
    pub duration: f64,
    /// Number of uniformly spaced output samples, t = 0 and t = duration included
    /// (2 … 1 000 000).
    pub samples: usize,
    /// Relative tolerance of the local error \[-\].
    pub rtol: f64,
    /// Absolute tolerances per state \[Pa, Pa, m, m/s\].
    pub atol: State,
    /// Largest step \[s\] (0 = duration / 20).
    pub max_step: f64,
    /// Most integrator steps (accepted + rejected).
    pub max_steps: usize,
    /// The run counts as [`Outcome::Settled`] when, over the last tenth of the samples,
    /// the linearised distance to equilibrium J⁻¹ẏ stays below this fraction of h,
    /// P1 − Pa and P0 − Pa.
    pub settle_rel: f64,
    /// Gap \[m\] above which the pad counts as lifted off ([`Outcome::LiftOff`]): the
    /// lumped film model is for gaps of micrometres (the steady solver stops at 1 mm too).
    pub lift_off_gap: f64,
}

impl Default for TransientConfig {
    fn default() -> Self {
        TransientConfig {
            method: Method::Rosenbrock,
            duration: 0.3,
            samples: 601,
            rtol: 1e-6,
            atol: State {
                p1: 1e-6 * STATE_SCALE[0],
                p0: 1e-6 * STATE_SCALE[1],
                h: 1e-6 * STATE_SCALE[2],
                v: 1e-6 * STATE_SCALE[3],
            },
            max_step: 0.0,
            max_steps: 1_000_000,
            settle_rel: 1e-4,
            lift_off_gap: 1e-3,
        }
    }
}

impl TransientConfig {
    /// Check every field, naming the first bad one.
    pub fn validate(&self) -> Result<(), DynamicsError> {
        positive_finite("duration", self.duration)?;
        let samples_ok = (2..=1_000_000).contains(&self.samples);
        check(samples_ok, "samples", "must be in 2 … 1 000 000")?;
        let rtol_ok = self.rtol > 0.0 && self.rtol < 0.1;
        check(rtol_ok, "rtol", "must lie in (0, 0.1)")?;
        let a = self.atol;
        let atol_ok = [a.p1, a.p0, a.h, a.v]
            .iter()
            .all(|&v| v > 0.0 && v.is_finite());
        check(
            atol_ok,
            "atol",
            "every component must be positive and finite",
        )?;
        let max_step_ok = self.max_step >= 0.0 && self.max_step.is_finite();
        check(
            max_step_ok,
            "max_step",
            "must be ≥ 0 and finite (0 = automatic)",
        )?;
        check(self.max_steps > 0, "max_steps", "must be positive")?;
        positive_finite("settle_rel", self.settle_rel)?;
        positive_finite("lift_off_gap", self.lift_off_gap)?;
        Ok(())
    }
}

/// How a run ended.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Outcome {
    /// Ran the whole duration and ended at an equilibrium (see `settle_rel`).
    Settled,
    /// Ran the whole duration without settling (still moving, or oscillating).
    TimeUp,
    /// The gap reached the contact height `h_contact` at time `t` \[s\]; the run stops there.
    Touchdown {
        /// Time of contact \[s\].
        t: f64,
    },
    /// The gap exceeded `lift_off_gap` at time `t` \[s\] (the load was removed or
    /// reversed); the run stops there.
    LiftOff {
        /// Time the gap passed `lift_off_gap` \[s\].
        t: f64,
    },
}

/// A level of the gap that ends a run.
#[derive(Debug, Clone, Copy)]
enum GapEvent {
    Contact,
    LiftOff,
}

impl GapEvent {
    fn outcome(self, t: f64) -> Outcome {
        match self {
            GapEvent::Contact => Outcome::Touchdown { t },
            GapEvent::LiftOff => Outcome::LiftOff { t },
        }
    }
}

/// The gap event at the end of a step with gap `h1`, if any, with the level crossed.
fn gap_event(h1: f64, contact: f64, lift_off: f64) -> Option<(f64, GapEvent)> {
    if h1 <= contact {
        Some((contact, GapEvent::Contact))
    } else if h1 >= lift_off {
        Some((lift_off, GapEvent::LiftOff))
    } else {
        None
    }
}

/// One output sample. SI units.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Sample {
    /// Time since the step \[s\].
    pub t: f64,
    /// Gap \[m\].
    pub h: f64,
    /// Gap velocity \[m/s\] (positive = rising).
    pub v: f64,
    /// Valve chamber pressure \[Pa\].
    pub p1: f64,
    /// Mean groove pressure \[Pa\].
    pub p0: f64,
    /// Orifice outlet pressure \[Pa\].
    pub p2: f64,
    /// Membrane–nozzle distance \[m\].
    pub x: f64,
    /// Supply flow through the valve nozzle, G1 \[kg/s\].
    pub flow: f64,
    /// Air-film force F(P0) \[N\] (eq 13).
    pub load: f64,
    /// External load \[N\] (pressing down; constant after the step).
    pub f_ext: f64,
}

/// A transient run: uniformly spaced samples (the last one is the event on touchdown or
/// lift-off),
/// how it ended, and what the integrator did.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Transient {
    /// Samples at t = i·duration/(samples − 1), cut at touchdown or lift-off.
    pub samples: Vec<Sample>,
    /// How the run ended.
    pub outcome: Outcome,
    /// Integrator statistics.
    pub stats: Stats,
    /// State at the end of the run (at the event on touchdown or lift-off).
    pub last: State,
}

/// Response to a load step: the equilibrium carrying `load_n` \[N\] (the first, largest-gap
/// one, as [`point_at_load`]), then F_ext = `load_n + step_n` from t = 0.
/// Returns the starting equilibrium with the run.
pub fn step_response(
    params: &Params,
    load_n: f64,
    step_n: f64,
    cfg: &TransientConfig,
) -> Result<(CurvePoint, Transient), DynamicsError> {
    cfg.validate()?;
    if !step_n.is_finite() {
        return Err(DynamicsError::Config {
            field: "step",
            rule: "must be finite",
        });
    }
    let start = point_at_load(params, load_n)?;
    let run = simulate(params, &State::at_rest(&start), load_n + step_n, cfg)?;
    Ok((start, run))
}

fn sample(c: &Circuit, t: f64, s: &State, f_ext: f64) -> Sample {
    let r = rates(c, s, f_ext);
    Sample {
        t,
        h: s.h,
        v: s.v,
        p1: s.p1,
        p0: s.p0,
        p2: r.p2,
        x: r.x,
        flow: r.g1,
        load: r.load,
        f_ext,
    }
}

fn check_start(
    c: &Circuit,
    y0: &State,
    f_ext: f64,
    cfg: &TransientConfig,
) -> Result<(), DynamicsError> {
    let p = &c.p;
    if cfg.lift_off_gap <= p.h_contact {
        return Err(DynamicsError::Config {
            field: "lift_off_gap",
            rule: "must exceed the contact height hc",
        });
    }
    if !f_ext.is_finite() {
        return Err(DynamicsError::Config {
            field: "f_ext",
            rule: "must be finite",
        });
    }
    let ok = y0.p1 > p.pa
        && y0.p1 < p.ps
        && y0.p0 >= p.pa
        && y0.p0 < y0.p1
        && y0.h > 0.0
        && y0.v.is_finite();
    if !ok || !y0.h.is_finite() {
        return Err(DynamicsError::Config {
            field: "initial state",
            rule: "needs Pa < P1 < Ps, Pa ≤ P0 < P1, h > 0 and a finite velocity",
        });
    }
    Ok(())
}

/// Outside this the equations stop describing a pad (h ≤ 0, pressures below a vacuum):
/// a stage that lands there is rejected and the step shrunk.
fn in_domain(y: &[f64; 4]) -> bool {
    y[0] > 0.0 && y[1] > 0.0 && y[2] > 0.0
}

/// The output of a run as it is produced: the uniform sample grid, the samples so far
/// (`samples[i]` is at grid time i·duration/(samples − 1)) and the event that stopped
/// the run, if any. Both integrators feed it step by step.
struct Recorder<'a> {
    c: &'a Circuit,
    f_ext: f64,
    cfg: &'a TransientConfig,
    samples: Vec<Sample>,
    /// Touchdown or lift-off: the outcome and the state there.
    stop: Option<(Outcome, State)>,
}

impl<'a> Recorder<'a> {
    /// Check the start and sample it; a start at or below the contact height, or at or
    /// above the lift-off gap, is already the event (at t = 0).
    fn start(
        c: &'a Circuit,
        y0: &State,
        f_ext: f64,
        cfg: &'a TransientConfig,
    ) -> Result<Self, DynamicsError> {
        check_start(c, y0, f_ext, cfg)?;
        let mut samples = Vec::with_capacity(cfg.samples);
        samples.push(sample(c, 0.0, y0, f_ext));
        let mut rec = Recorder {
            c,
            f_ext,
            cfg,
            samples,
            stop: None,
        };
        if let Some((_, event)) = rec.gap_event(y0.h) {
            rec.stop = Some((event.outcome(0.0), *y0));
        }
        Ok(rec)
    }

    /// Whether the run has stopped at an event.
    fn stopped(&self) -> bool {
        self.stop.is_some()
    }

    /// The gap event at the end of a step with gap `h1` \[m\], if any, with the level
    /// crossed \[m\].
    fn gap_event(&self, h1: f64) -> Option<(f64, GapEvent)> {
        gap_event(h1, self.c.p.h_contact, self.cfg.lift_off_gap)
    }

    /// Time of grid sample `i` \[s\] (the last one exactly at the duration).
    fn t_of(&self, i: usize) -> f64 {
        let (n, dur) = (self.cfg.samples, self.cfg.duration);
        if i + 1 == n {
            dur
        } else {
            dur * i as f64 / (n - 1) as f64
        }
    }

    /// Sample the grid times due while `due(t)` holds, the state taken from the step's
    /// interpolant `state_at`.
    fn sample_while(&mut self, due: impl Fn(f64) -> bool, state_at: impl Fn(f64) -> [f64; 4]) {
        while self.samples.len() < self.cfg.samples {
            let t = self.t_of(self.samples.len());
            if !due(t) {
                break;
            }
            let s = sample(self.c, t, &from_array(&state_at(t)), self.f_ext);
            self.samples.push(s);
        }
    }

    /// Sample the grid times up to `t1`, the end of a step, from its interpolant.
    fn step_to(&mut self, t1: f64, state_at: impl Fn(f64) -> [f64; 4]) {
        self.sample_while(|t| t <= t1, state_at);
    }

    /// End the run at the event `kind` at time `t` \[s\], where the gap crosses `level`
    /// \[m\] in a step with interpolant `state_at`: the grid samples before `t`, then
    /// the event itself with state `at` (its gap set to `level` exactly).
    fn stop_at(
        &mut self,
        t: f64,
        level: f64,
        kind: GapEvent,
        at: [f64; 4],
        state_at: impl Fn(f64) -> [f64; 4],
    ) {
        self.sample_while(|ti| ti < t, state_at);
        let mut at = from_array(&at);
        at.h = level;
        self.samples.push(sample(self.c, t, &at, self.f_ext));
        self.stop = Some((kind.outcome(t), at));
    }

    /// The finished run, `y_end` \[SI\] the state where the integration ended. Without
    /// an event, it is [`Outcome::Settled`] or [`Outcome::TimeUp`] by [`settled`].
    fn finish(self, stats: Stats, y_end: State) -> Transient {
        let (outcome, last) = self.stop.unwrap_or_else(|| {
            let at_rest = settled(self.c, &self.samples, self.f_ext, self.cfg.settle_rel);
            let outcome = if at_rest {
                Outcome::Settled
            } else {
                Outcome::TimeUp
            };
            (outcome, y_end)
        });
        Transient {
            samples: self.samples,
            outcome,
            stats,
            last,
        }
    }
}

/// The first time in the step where the gap crosses `level` \[m\], by bisection on the
/// dense output (the gap at the end of the step is past `level`).
fn first_crossing(d: &Dense<4>, level: f64) -> f64 {
    let side = |t: f64| (d.at(t)[2] - level).signum();
    let before = side(d.t0);
    let (mut a, mut b) = (d.t0, d.t1());
    for _ in 0..200 {
        let m = 0.5 * (a + b);
        if side(m) == before {
            a = m;
        } else {
            b = m;
        }
        if b - a <= 1e-15 * b.max(1e-12) {
            break;
        }
    }
    b
}

/// Integrate from state `y0` under constant external load `f_ext` \[N\] with the adaptive
/// method of `cfg` (Rosenbrock 4(3) by default).
///
/// Why hand-written integrators, not a crate: `ode_solvers` (the maintained Dopri5) pulls
/// in `nalgebra` + `simba`, takes one scalar atol (the states span Pa to µm) and has no
/// event location; the stiff `diffsol` defaults to `nalgebra` + `faer` backends, far more
/// than a 4-state problem needs in the wasm bundle. Why Rosenbrock by default: the system
/// is mildly stiff. Measured on `fig11` (M = 0.5 kg, 120 N → 100 N, 0.3 s, rtol 1e-6,
/// native release): eigenvalues −97.7 ± 3724i, −417 and −2.6e4 1/s; Dormand–Prince needs
/// 2926 steps (18 056 rhs evaluations), 1670 of them at its stability limit
/// h ≈ 1.16e-4 s = 3/2.6e4 once the ringing has died out; Rosenbrock needs 3068 steps
/// (9785 rhs evaluations + one analytic Jacobian a step) and, after settling, steps of
/// the 0.015 s cap. Medians (criterion, `benches/dynamics.rs`, two runs): Rosenbrock
/// 4.7–5.1 ms, Dormand–Prince 5.7–6.2 ms, the paper's explicit Euler at 1e-7 s
/// 0.94–0.97 s (≈ 190× slower). Rosenbrock's lead grows with the simulated time after
/// settling and wherever the film mode is stiffer: removing all 120 N on `fig11`
/// (lift-off at 1 mm after 11.6 ms) takes it 218 steps, Dormand–Prince 40 550.
pub fn simulate(
    params: &Params,
    y0: &State,
    f_ext: f64,
    cfg: &TransientConfig,
) -> Result<Transient, DynamicsError> {
    cfg.validate()?;
    let c = Circuit::new(params)?;
    let mut rec = Recorder::start(&c, y0, f_ext, cfg)?;
    if rec.stopped() {
        return Ok(rec.finish(Stats::default(), *y0));
    }
    let tol = Tolerances {
        rtol: cfg.rtol,
        atol: to_array(&cfg.atol),
    };
    let lim = Limits {
        h_max: if cfg.max_step > 0.0 {
            cfg.max_step
        } else {
            cfg.duration / 20.0
        },
        max_steps: cfg.max_steps,
    };
    let rhs = |_t: f64, y: &[f64; 4]| {
        if !in_domain(y) {
            return None;
        }
        let r = rates(&c, &from_array(y), f_ext);
        Some([r.dp1, r.dp0, r.dh, r.dv])
    };
    let on_step = |d: &Dense<4>| match rec.gap_event(d.y1[2]) {
        // Touchdown or lift-off: the gap crossed a level inside this step.
        Some((level, kind)) => {
            let t = first_crossing(d, level);
            rec.stop_at(t, level, kind, d.at(t), |t| d.at(t));
            Control::Stop
        }
        None => {
            rec.step_to(d.t1(), |t| d.at(t));
            Control::Continue
        }
    };
    let problem = Problem {
        t0: 0.0,
        y0: to_array(y0),
        t_end: cfg.duration,
        tol: &tol,
        lim: &lim,
    };
    let result = match cfg.method {
        Method::Rosenbrock => {
            let jac = |y: &[f64; 4]| jacobian(&c, &from_array(y));
            integrate_rosenbrock(rhs, jac, problem, on_step)
        }
        Method::DormandPrince => integrate(rhs, problem, on_step),
    };
    match result {
        Ok((stats, _, y_end)) => Ok(rec.finish(stats, from_array(&y_end))),
        Err((Failure::StepUnderflow { t }, _)) => Err(DynamicsError::StepUnderflow { t }),
        Err((Failure::TooManySteps { t }, _)) => Err(DynamicsError::TooManySteps {
            max_steps: cfg.max_steps,
            t,
        }),
        Err((Failure::BadStart, _)) => Err(DynamicsError::Config {
            field: "initial state",
            rule: "rates are not finite there",
        }),
    }
}

/// Whether the run ended at an equilibrium. For the linearised system the displacement
/// from equilibrium is exactly J⁻¹ẏ; its P1, P0 and h components are compared with
/// `rel`·(P1 − Pa, P0 − Pa, h) at every sample of the last tenth of the run (at least two
/// samples), so that an oscillation caught passing through equilibrium does not count.
fn settled(c: &Circuit, samples: &[Sample], f_ext: f64, rel: f64) -> bool {
    let pa = c.p.pa;
    let tail = (samples.len() / 10).max(2).min(samples.len());
    samples[samples.len() - tail..].iter().all(|q| {
        let s = State {
            p1: q.p1,
            p0: q.p0,
            h: q.h,
            v: q.v,
        };
        let r = rates(c, &s, f_ext);
        let Some(d) = solve(&jacobian(c, &s), &[r.dp1, r.dp0, r.dh, r.dv]) else {
            return false;
        };
        d[0].abs() <= rel * (s.p1 - pa)
            && d[1].abs() <= rel * (s.p0 - pa)
            && d[2].abs() <= rel * s.h
    })
}

/// The fixed-step explicit Euler baseline (the paper's integrator, MODEL.md §5) with
/// the same output as [`simulate`]: samples are linearly interpolated between steps,
/// touchdown (and lift-off) is located on the same line. `dt` \[s\] is the step (the
/// paper uses 1e-7 s).
pub fn simulate_euler(
    params: &Params,
    y0: &State,
    f_ext: f64,
    dt: f64,
    cfg: &TransientConfig,
) -> Result<Transient, DynamicsError> {
    cfg.validate()?;
    if !(dt > 0.0 && dt.is_finite() && dt <= cfg.duration) {
        return Err(DynamicsError::Config {
            field: "dt",
            rule: "must be positive and at most the duration",
        });
    }
    let c = Circuit::new(params)?;
    let mut rec = Recorder::start(&c, y0, f_ext, cfg)?;
    if rec.stopped() {
        return Ok(rec.finish(Stats::default(), *y0));
    }
    let dur = cfg.duration;
    let steps = (dur / dt).ceil() as u64;
    let mut y = to_array(y0);
    let mut stats = Stats::default();
    let lerp = |a: &[f64; 4], b: &[f64; 4], w: f64| -> [f64; 4] {
        std::array::from_fn(|i| a[i] + w * (b[i] - a[i]))
    };
    for k in 0..steps {
        let t0 = k as f64 * dt;
        let t1 = ((k + 1) as f64 * dt).min(dur);
        let r = rates(&c, &from_array(&y), f_ext);
        stats.rhs_evals += 1;
        stats.accepted += 1;
        let d = [r.dp1, r.dp0, r.dh, r.dv];
        let y1: [f64; 4] = std::array::from_fn(|i| y[i] + (t1 - t0) * d[i]);
        // Below the contact height is touchdown (next branch); anything else outside the
        // domain is the fixed step failing.
        if !y1.iter().all(|v| v.is_finite()) || (!in_domain(&y1) && y1[2] > c.p.h_contact) {
            return Err(DynamicsError::Diverged { t: t0 });
        }
        let line = |t: f64| lerp(&y, &y1, (t - t0) / (t1 - t0));
        if let Some((level, kind)) = rec.gap_event(y1[2]) {
            let w = (y[2] - level) / (y[2] - y1[2]);
            let tc = t0 + w * (t1 - t0);
            rec.stop_at(tc, level, kind, lerp(&y, &y1, w), line);
            break;
        }
        rec.step_to(t1, line);
        y = y1;
    }
    Ok(rec.finish(stats, from_array(&y)))
}
