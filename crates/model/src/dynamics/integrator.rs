//! Two adaptive integrators for small fixed-size systems, with per-component tolerances
//! and dense output: the explicit Dormand–Prince 5(4) (Hairer's PI step control, a
//! stiffness indicator) and the linearly implicit Rosenbrock 4(3) method with
//! Shampine's coefficients (the analytic Jacobian enters every step). One driver runs
//! both (step budget, end of the span, rejections, a callback after each accepted
//! step); each method supplies only its step with its error estimate, its dense output
//! and its step-size controller. The transient samples the dense output in the callback
//! and locates events (touchdown) on it.

// Index loops over the components mirror the method's formulas.
#![allow(clippy::needless_range_loop)]

use super::eigen::Lu;
use serde::{Deserialize, Serialize};

/// Per-component error tolerances: a component passes when its local error estimate
/// is below `atol[i] + rtol·|y[i]|` (RMS over components).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tolerances<const N: usize> {
    /// Relative tolerance \[-\].
    pub rtol: f64,
    /// Absolute tolerance per component, in that component's unit.
    pub atol: [f64; N],
}

impl<const N: usize> Tolerances<N> {
    /// Error scale of component `i` on a step from `a` to `b`:
    /// `atol[i] + rtol·max(|a[i]|, |b[i]|)`, in that component's unit.
    fn scale(&self, a: &[f64; N], b: &[f64; N], i: usize) -> f64 {
        self.atol[i] + self.rtol * a[i].abs().max(b[i].abs())
    }

    /// Σᵢ (v[i] / scale_i)² \[-\], with the scales of a step from `a` to `b`.
    fn scaled_sum_sq(&self, v: &[f64; N], a: &[f64; N], b: &[f64; N]) -> f64 {
        (0..N).map(|i| (v[i] / self.scale(a, b, i)).powi(2)).sum()
    }

    /// RMS of the scaled local error `e` of a step from `y` to `y1` \[-\]: the step is
    /// within tolerance when this is ≤ 1.
    fn error_norm(&self, e: &[f64; N], y: &[f64; N], y1: &[f64; N]) -> f64 {
        (self.scaled_sum_sq(e, y, y1) / N as f64).sqrt()
    }
}

/// Step limits.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Limits {
    /// Largest step \[s\].
    pub h_max: f64,
    /// Most steps (accepted + rejected) before giving up.
    pub max_steps: usize,
}

/// What the integrator did.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Stats {
    /// Accepted steps.
    pub accepted: u64,
    /// Rejected steps (error too large, or a stage left the model's domain).
    pub rejected: u64,
    /// Right-hand-side evaluations.
    pub rhs_evals: u64,
    /// Accepted steps whose size was at the explicit method's stability limit
    /// (Hairer's indicator: h·|λ| > 3.25 for the dominant eigenvalue seen by the step).
    pub stiff_steps: u64,
}

/// Why an integration stopped early.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Failure {
    /// The step size fell below 1e-14 of the time scale at time `t` \[s\].
    StepUnderflow {
        /// Time reached \[s\].
        t: f64,
    },
    /// The step budget ran out at time `t` \[s\].
    TooManySteps {
        /// Time reached \[s\].
        t: f64,
    },
    /// The right-hand side is not finite at the initial state.
    BadStart,
}

/// The callback's verdict after an accepted step.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Control {
    /// Go on.
    Continue,
    /// Stop here (the callback has what it needs, e.g. an event).
    Stop,
}

/// One accepted step with its continuous extension: Hairer's `contd5` for
/// Dormand–Prince (4th order), the cubic Hermite interpolant for Rosenbrock (3rd order;
/// it is `contd5` without its last term).
#[derive(Debug, Clone, Copy)]
pub struct Dense<const N: usize> {
    /// Start of the step \[s\].
    pub t0: f64,
    /// Step size \[s\].
    pub dt: f64,
    /// State at the end of the step.
    pub y1: [f64; N],
    r: [[f64; N]; 5],
}

impl<const N: usize> Dense<N> {
    /// End of the step \[s\].
    pub fn t1(&self) -> f64 {
        self.t0 + self.dt
    }

    /// State at time `t` in `[t0, t0 + dt]` (4th-order accurate for Dormand–Prince,
    /// 3rd-order for Rosenbrock).
    pub fn at(&self, t: f64) -> [f64; N] {
        let th = ((t - self.t0) / self.dt).clamp(0.0, 1.0);
        let th1 = 1.0 - th;
        let r = &self.r;
        std::array::from_fn(|i| {
            r[0][i] + th * (r[1][i] + th1 * (r[2][i] + th * (r[3][i] + th1 * r[4][i])))
        })
    }

    /// The cubic Hermite interpolant of a step from its end points and end slopes (the
    /// last coefficient of `contd5` left zero).
    fn hermite<S>(s: &Accepted<'_, N, S>) -> Self {
        let (y, f0) = (s.start.y, s.start.f0);
        let mut r = [[0.0; N]; 5];
        for i in 0..N {
            let dy = s.y1[i] - y[i];
            let bspl = s.h * f0[i] - dy;
            r[0][i] = y[i];
            r[1][i] = dy;
            r[2][i] = bspl;
            r[3][i] = dy - s.h * s.f1[i] - bspl;
        }
        Dense {
            t0: s.start.t,
            dt: s.h,
            y1: s.y1,
            r,
        }
    }
}

/// One run of an integrator: from `(t0, y0)` to `t_end`, within `tol`, under `lim`.
#[derive(Debug, Clone, Copy)]
pub struct Problem<'a, const N: usize> {
    /// Start time \[s\].
    pub t0: f64,
    /// State at `t0`, each component in its own unit.
    pub y0: [f64; N],
    /// End time \[s\].
    pub t_end: f64,
    /// Error tolerances per component.
    pub tol: &'a Tolerances<N>,
    /// Largest step and step budget.
    pub lim: &'a Limits,
}

/// What a run returns: the statistics and the last accepted (time, state), or why it
/// stopped with the statistics so far.
pub type Outcome<const N: usize> = Result<(Stats, f64, [f64; N]), (Failure, Stats)>;

/// Integrate `y' = f(t, y)` over `problem` with Dormand–Prince 5(4). `f` returns
/// `None` where the state is outside the model's domain (the step is then rejected and
/// shrunk). `on_step` sees every accepted step and may stop the run.
pub fn integrate<const N: usize>(
    f: impl FnMut(f64, &[f64; N]) -> Option<[f64; N]>,
    problem: Problem<'_, N>,
    on_step: impl FnMut(&Dense<N>) -> Control,
) -> Outcome<N> {
    let scheme = DormandPrince { err_old: 1e-4 };
    drive(scheme, f, problem, on_step)
}

/// Integrate the autonomous system `y' = f(y)` with the Rosenbrock 4(3) method; `jac`
/// gives ∂f/∂y. Same conventions as [`integrate`]. `Stats::stiff_steps` is not
/// measured here (0); `rhs_evals` counts `f` only (one Jacobian per accepted step:
/// rejected steps retry with the Jacobian of their start point).
pub fn integrate_rosenbrock<const N: usize>(
    f: impl FnMut(f64, &[f64; N]) -> Option<[f64; N]>,
    jac: impl FnMut(&[f64; N]) -> [[f64; N]; N],
    problem: Problem<'_, N>,
    on_step: impl FnMut(&Dense<N>) -> Control,
) -> Outcome<N> {
    let scheme = Rosenbrock {
        jac,
        at_start: None,
    };
    drive(scheme, f, problem, on_step)
}

// ---------------------------------------------------------------------------------------
// The driver shared by both methods.

/// The right-hand side `f(t, y)`: `None` where `y` is outside the model's domain.
trait Rhs<const N: usize>: FnMut(f64, &[f64; N]) -> Option<[f64; N]> {}

impl<const N: usize, F: FnMut(f64, &[f64; N]) -> Option<[f64; N]>> Rhs<N> for F {}

/// What the driver and the method share during one integration.
struct Run<'a, F, const N: usize> {
    f: F,
    tol: &'a Tolerances<N>,
    /// `t_end − t0` \[s\].
    span: f64,
    /// Largest step, at most the span \[s\].
    h_max: f64,
    stats: Stats,
}

impl<F: Rhs<N>, const N: usize> Run<'_, F, N> {
    /// `f(t, y)`, counted; a non-finite value counts as outside the domain.
    fn eval(&mut self, t: f64, y: &[f64; N]) -> Option<[f64; N]> {
        self.stats.rhs_evals += 1;
        (self.f)(t, y).filter(|k| k.iter().all(|v| v.is_finite()))
    }
}

/// Where a step starts: time, state and slope.
#[derive(Clone, Copy)]
struct Start<'a, const N: usize> {
    t: f64,
    y: &'a [f64; N],
    /// `f(t, y)`.
    f0: &'a [f64; N],
}

/// An attempted step whose stages stayed in the domain.
struct Trial<const N: usize, S> {
    /// State at the end of the step.
    y1: [f64; N],
    /// Local error estimate per component, in that component's unit.
    err: [f64; N],
    /// `f(t + h, y1)` if the stages already evaluated it (first same as last); `None`
    /// lets the driver evaluate it once the step is within tolerance.
    f1: Option<[f64; N]>,
    /// What the method keeps for its controller and dense output.
    stages: S,
}

/// A step within tolerance whose end point is in the domain: from `start` to
/// `(start.t + h, y1)` with slope `f1`.
struct Accepted<'a, const N: usize, S> {
    start: Start<'a, N>,
    h: f64,
    y1: [f64; N],
    f1: [f64; N],
    /// Scaled error, ≤ 1 ([`Tolerances::error_norm`]).
    err: f64,
    stages: S,
}

/// One adaptive method as the driver ([`drive`]) uses it.
trait Scheme<const N: usize> {
    /// Stage values an accepted step needs beyond its end points and end slopes.
    type Stages;

    /// First step size from the initial point, at most `run.h_max`.
    fn initial_step<F: Rhs<N>>(&mut self, run: &mut Run<'_, F, N>, start: Start<'_, N>) -> f64;

    /// Attempt a step of size `h` from `start`; `None` if a stage left the domain.
    fn attempt<F: Rhs<N>>(
        &mut self,
        run: &mut Run<'_, F, N>,
        start: Start<'_, N>,
        h: f64,
    ) -> Option<Trial<N, Self::Stages>>;

    /// Step size to retry with after a step of size `h` missed the tolerance (scaled
    /// error `err` > 1).
    fn shrink(&self, h: f64, err: f64) -> f64;

    /// Record an accepted step (the method's own statistics and state) and propose the
    /// size of the next one.
    fn accept<F: Rhs<N>>(
        &mut self,
        run: &mut Run<'_, F, N>,
        step: &Accepted<'_, N, Self::Stages>,
    ) -> f64;

    /// The continuous extension of an accepted step.
    fn dense(&self, step: &Accepted<'_, N, Self::Stages>) -> Dense<N>;
}

// Step-size control shared by both methods (Hairer's DOPRI5 defaults): safety factor,
// smallest factor after an accepted step, and the factor after a stage or the end point
// left the domain.
const SAFE: f64 = 0.9;
const FAC_MIN: f64 = 0.2;
const DOMAIN_SHRINK: f64 = 0.25;

/// What became of an attempted step.
enum Verdict<'a, const N: usize, S> {
    Accept(Accepted<'a, N, S>),
    /// Rejected: retry from the same point with this step size \[s\].
    Retry(f64),
}

/// Attempt a step of size `h` from `start` and judge it. It is rejected if a stage or
/// the end point leaves the domain (retried with a quarter of the step) or if its error
/// misses the tolerance (the method's controller shrinks it).
fn judge<'a, const N: usize, S: Scheme<N>, F: Rhs<N>>(
    scheme: &mut S,
    run: &mut Run<'_, F, N>,
    start: Start<'a, N>,
    h: f64,
) -> Verdict<'a, N, S::Stages> {
    let Some(trial) = scheme.attempt(run, start, h) else {
        return Verdict::Retry(h * DOMAIN_SHRINK);
    };
    let err = run.tol.error_norm(&trial.err, start.y, &trial.y1);
    if err <= 1.0 {
        // The end point must be inside the domain too: its slope starts the next step.
        match trial.f1.or_else(|| run.eval(start.t + h, &trial.y1)) {
            Some(f1) => Verdict::Accept(Accepted {
                start,
                h,
                y1: trial.y1,
                f1,
                err,
                stages: trial.stages,
            }),
            None => Verdict::Retry(h * DOMAIN_SHRINK),
        }
    } else {
        Verdict::Retry(scheme.shrink(h, err))
    }
}

/// The adaptive loop of [`integrate`] and [`integrate_rosenbrock`]: step budget and
/// underflow checks, the last step cut to end exactly at `t_end`, rejections, and
/// `on_step` after every accepted step. After a rejection the next step may not grow.
fn drive<const N: usize, S: Scheme<N>>(
    mut scheme: S,
    f: impl FnMut(f64, &[f64; N]) -> Option<[f64; N]>,
    problem: Problem<'_, N>,
    mut on_step: impl FnMut(&Dense<N>) -> Control,
) -> Outcome<N> {
    let Problem {
        t0,
        y0,
        t_end,
        tol,
        lim,
    } = problem;
    let span = t_end - t0;
    let mut run = Run {
        f,
        tol,
        span,
        h_max: lim.h_max.min(span).max(0.0),
        stats: Stats::default(),
    };
    let Some(mut f0) = run.eval(t0, &y0) else {
        return Err((Failure::BadStart, run.stats));
    };
    let start = Start {
        t: t0,
        y: &y0,
        f0: &f0,
    };
    let mut h = scheme.initial_step(&mut run, start);
    let (mut t, mut y) = (t0, y0);
    let mut last_rejected = false;
    while t < t_end {
        if run.stats.accepted + run.stats.rejected >= lim.max_steps as u64 {
            return Err((Failure::TooManySteps { t }, run.stats));
        }
        if h < 1e-14 * span.max(t.abs()) {
            return Err((Failure::StepUnderflow { t }, run.stats));
        }
        let last = t + h >= t_end;
        if last {
            h = t_end - t;
        }
        let start = Start { t, y: &y, f0: &f0 };
        match judge(&mut scheme, &mut run, start, h) {
            Verdict::Retry(h_retry) => {
                run.stats.rejected += 1;
                h = h_retry;
                last_rejected = true;
            }
            Verdict::Accept(step) => {
                run.stats.accepted += 1;
                let h_next = scheme.accept(&mut run, &step);
                let dense = scheme.dense(&step);
                (y, f0) = (step.y1, step.f1);
                t = if last { t_end } else { t + h };
                if on_step(&dense) == Control::Stop {
                    break;
                }
                let h_next = if last_rejected { h_next.min(h) } else { h_next };
                h = h_next.min(run.h_max);
                last_rejected = false;
            }
        }
    }
    Ok((run.stats, t, y))
}

/// The first-order estimate of Hairer's `hinit`: h = 0.01·‖y0‖/‖f0‖ in the scaled norm
/// (1e-6 when either norm is tiny), at most `run.h_max` \[s\].
fn first_order_step<F, const N: usize>(run: &Run<'_, F, N>, y0: &[f64; N], f0: &[f64; N]) -> f64 {
    let dnf = run.tol.scaled_sum_sq(f0, y0, y0);
    let dny = run.tol.scaled_sum_sq(y0, y0, y0);
    let h = if dnf <= 1e-10 || dny <= 1e-10 {
        1e-6
    } else {
        (dny / dnf).sqrt() * 0.01
    };
    h.min(run.h_max)
}

// ---------------------------------------------------------------------------------------
// Dormand–Prince 5(4).

// The tableau (Hairer, Nørsett & Wanner, vol. I, table 5.2), row by row as printed: the
// nodes c2 … c5 (stages 6 and 7 are at t + h); the rows a_i1 … a_i,i−1 of stages 2 … 7
// (row 7 is the 5th-order solution, first same as last); the error weights e_i = b_i − b̂_i
// and Hairer's dense-output weights d_i. k2's weight is 0 in row 7, e and d, so those
// rows list k1, k3, k4, k5, k6 (and k7).
const C: [f64; 4] = [1.0 / 5.0, 3.0 / 10.0, 4.0 / 5.0, 8.0 / 9.0];
const A2: [f64; 1] = [1.0 / 5.0];
const A3: [f64; 2] = [3.0 / 40.0, 9.0 / 40.0];
const A4: [f64; 3] = [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0];
#[rustfmt::skip]
const A5: [f64; 4] = [19372.0 / 6561.0, -25360.0 / 2187.0, 64448.0 / 6561.0, -212.0 / 729.0];
#[rustfmt::skip]
const A6: [f64; 5] = [9017.0 / 3168.0, -355.0 / 33.0, 46732.0 / 5247.0, 49.0 / 176.0, -5103.0 / 18656.0];
#[rustfmt::skip]
const A7: [f64; 5] = [35.0 / 384.0, 500.0 / 1113.0, 125.0 / 192.0, -2187.0 / 6784.0, 11.0 / 84.0];
#[rustfmt::skip]
const E: [f64; 6] = [71.0 / 57600.0, -71.0 / 16695.0, 71.0 / 1920.0, -17253.0 / 339200.0, 22.0 / 525.0, -1.0 / 40.0];
#[rustfmt::skip]
const D: [f64; 6] = [
    -12715105075.0 / 11282082432.0, 87487479700.0 / 32700410799.0, -10690763975.0 / 1880347072.0,
    701980252875.0 / 199316789632.0, -1453857185.0 / 822651844.0, 69997945.0 / 29380423.0,
];

// PI step-size control (Hairer's DOPRI5 defaults; SAFE and FAC_MIN with the driver's).
const FAC_MAX: f64 = 10.0;
const BETA: f64 = 0.04;
const EXPO1: f64 = 0.2 - BETA * 0.75;

/// `y + h·Σ c_j·k_j` over the weights `c` of the slopes `k`.
fn comb<const N: usize>(y: &[f64; N], h: f64, c: &[f64], k: &[&[f64; N]]) -> [f64; N] {
    std::array::from_fn(|i| y[i] + h * c.iter().zip(k).map(|(c, k)| c * k[i]).sum::<f64>())
}

/// `Σ w_j·k_j[i]`, summed left to right from the first term.
fn weighted<const N: usize>(w: &[f64], k: &[&[f64; N]], i: usize) -> f64 {
    w.iter()
        .zip(k)
        .map(|(w, k)| w * k[i])
        .reduce(|a, b| a + b)
        .unwrap_or(0.0)
}

/// Dormand–Prince 5(4) with Hairer's PI step-size control and stiffness indicator.
struct DormandPrince {
    /// Scaled error of the last accepted step, at least 1e-4: the PI controller's memory.
    err_old: f64,
}

/// Stages of a Dormand–Prince step besides k1 = f0 and k7 = f1 (first same as last;
/// k2 enters neither the error estimate nor the dense output).
struct DpStages<const N: usize> {
    k3: [f64; N],
    k4: [f64; N],
    k5: [f64; N],
    k6: [f64; N],
    /// State of the sixth stage, at `t + h` (k6 = f(y6)): with y1 and k7 it gives the
    /// stiffness indicator.
    y6: [f64; N],
}

impl<const N: usize> Scheme<N> for DormandPrince {
    type Stages = DpStages<N>;

    /// Hairer's `hinit`: the first-order estimate, refined with a second-derivative
    /// estimate from one explicit Euler step.
    fn initial_step<F: Rhs<N>>(&mut self, run: &mut Run<'_, F, N>, start: Start<'_, N>) -> f64 {
        let Start { t: t0, y: y0, f0 } = start;
        let h = first_order_step(run, y0, f0);
        let y1 = comb(y0, h, &[1.0], &[f0]);
        let der2 = match run.eval(t0 + h, &y1) {
            Some(f1) => {
                let df: [f64; N] = std::array::from_fn(|i| f1[i] - f0[i]);
                run.tol.scaled_sum_sq(&df, y0, y0).sqrt() / h
            }
            None => f64::INFINITY,
        };
        let der12 = der2.max(run.tol.scaled_sum_sq(f0, y0, y0).sqrt());
        let h1 = if der12 <= 1e-15 {
            (h * 1e-3).max(1e-6)
        } else {
            (0.01 / der12).powf(0.2)
        };
        (100.0 * h).min(h1).min(run.h_max)
    }

    fn attempt<F: Rhs<N>>(
        &mut self,
        run: &mut Run<'_, F, N>,
        start: Start<'_, N>,
        h: f64,
    ) -> Option<Trial<N, DpStages<N>>> {
        let Start { t, y, f0: k1 } = start;
        let k2 = run.eval(t + C[0] * h, &comb(y, h, &A2, &[k1]))?;
        let k3 = run.eval(t + C[1] * h, &comb(y, h, &A3, &[k1, &k2]))?;
        let k4 = run.eval(t + C[2] * h, &comb(y, h, &A4, &[k1, &k2, &k3]))?;
        let k5 = run.eval(t + C[3] * h, &comb(y, h, &A5, &[k1, &k2, &k3, &k4]))?;
        let y6 = comb(y, h, &A6, &[k1, &k2, &k3, &k4, &k5]);
        let k6 = run.eval(t + h, &y6)?;
        let y7 = comb(y, h, &A7, &[k1, &k3, &k4, &k5, &k6]);
        let k7 = run.eval(t + h, &y7)?;
        let ks = [k1, &k3, &k4, &k5, &k6, &k7];
        let err = std::array::from_fn(|i| h * weighted(&E, &ks, i));
        Some(Trial {
            y1: y7,
            err,
            f1: Some(k7),
            stages: DpStages { k3, k4, k5, k6, y6 },
        })
    }

    fn shrink(&self, h: f64, err: f64) -> f64 {
        h / (err.powf(EXPO1) / SAFE).min(1.0 / FAC_MIN)
    }

    /// Counts the step as stiff when h·‖k7 − k6‖/‖y1 − y6‖ (an estimate of h·|λ| for
    /// the dominant eigenvalue) exceeds 3.25, near the method's stability boundary;
    /// then PI control.
    fn accept<F: Rhs<N>>(
        &mut self,
        run: &mut Run<'_, F, N>,
        s: &Accepted<'_, N, DpStages<N>>,
    ) -> f64 {
        let st = &s.stages;
        let dk: [f64; N] = std::array::from_fn(|i| s.f1[i] - st.k6[i]);
        let dy: [f64; N] = std::array::from_fn(|i| s.y1[i] - st.y6[i]);
        let num = run.tol.scaled_sum_sq(&dk, s.start.y, &s.y1);
        let den = run.tol.scaled_sum_sq(&dy, s.start.y, &s.y1);
        if den > 0.0 && s.h * (num / den).sqrt() > 3.25 {
            run.stats.stiff_steps += 1;
        }
        let fac = (s.err.powf(EXPO1) / self.err_old.powf(BETA) / SAFE)
            .clamp(1.0 / FAC_MAX, 1.0 / FAC_MIN);
        self.err_old = s.err.max(1e-4);
        s.h / fac
    }

    /// Hairer's `contd5`: the Hermite interpolant plus the term that makes it 4th order.
    fn dense(&self, s: &Accepted<'_, N, DpStages<N>>) -> Dense<N> {
        let mut dense = Dense::hermite(s);
        let st = &s.stages;
        let ks = [s.start.f0, &st.k3, &st.k4, &st.k5, &st.k6, &s.f1];
        for i in 0..N {
            dense.r[4][i] = s.h * weighted(&D, &ks, i);
        }
        dense
    }
}

// ---------------------------------------------------------------------------------------
// Rosenbrock 4(3).

// Shampine's parameters (Hairer & Wanner vol. II, table 7.1 "SHAMP"; the form of
// Numerical Recipes' `stiff`): W = I/(γh) − J, stage increments g_i. Row by row: γ; the
// stage times (×h) of the f evaluations at y2 and y3; the rows a_i1 … of y2, y3 and
// c_i1 … of the right-hand sides of g2, g3, g4 (over g1, g2, g3); the weights b of y1
// and e of the error (over g1, g2 and g4: g3's is 0).
const R_GAM: f64 = 1.0 / 2.0;
const R_T: [f64; 2] = [1.0, 3.0 / 5.0];
const R_A: ([f64; 1], [f64; 2]) = ([2.0], [48.0 / 25.0, 6.0 / 25.0]);
#[rustfmt::skip]
const R_C: ([f64; 1], [f64; 2], [f64; 3]) =
    ([-8.0], [372.0 / 25.0, 12.0 / 5.0], [-112.0 / 125.0, -54.0 / 125.0, -2.0 / 5.0]);
const R_B: [f64; 4] = [19.0 / 9.0, 1.0 / 2.0, 25.0 / 108.0, 125.0 / 108.0];
const R_E: [f64; 3] = [17.0 / 54.0, 7.0 / 36.0, 125.0 / 108.0];

/// One Rosenbrock step of an autonomous system from `y` (with `f0 = f(y)`, `jac = J(y)`):
/// returns (y_new, error estimate), or `None` if a stage leaves the domain or W is singular.
pub fn rosenbrock_step<const N: usize>(
    f: &mut impl FnMut(f64, &[f64; N]) -> Option<[f64; N]>,
    t: f64,
    y: &[f64; N],
    f0: &[f64; N],
    jac: &[[f64; N]; N],
    h: f64,
) -> Option<([f64; N], [f64; N])> {
    let w: [[f64; N]; N] = std::array::from_fn(|i| {
        std::array::from_fn(|j| {
            if i == j {
                1.0 / (R_GAM * h) - jac[i][j]
            } else {
                -jac[i][j]
            }
        })
    });
    let lu = Lu::new(&w)?;
    // y + a_1 g_1 + a_2 g_2 + …, and f + (Σ c_j g_j)/h, added left to right as written.
    let state = |a: &[f64], g: &[&[f64; N]]| -> [f64; N] {
        std::array::from_fn(|i| a.iter().zip(g).fold(y[i], |acc, (a, g)| acc + a * g[i]))
    };
    let rhs = |fs: &[f64; N], c: &[f64], g: &[&[f64; N]]| -> [f64; N] {
        std::array::from_fn(|i| fs[i] + weighted(c, g, i) / h)
    };
    let g1 = lu.solve(f0);
    let f2 = f(t + R_T[0] * h, &state(&R_A.0, &[&g1]))?;
    let g2 = lu.solve(&rhs(&f2, &R_C.0, &[&g1]));
    let f3 = f(t + R_T[1] * h, &state(&R_A.1, &[&g1, &g2]))?;
    let g3 = lu.solve(&rhs(&f3, &R_C.1, &[&g1, &g2]));
    let g4 = lu.solve(&rhs(&f3, &R_C.2, &[&g1, &g2, &g3]));
    let y1 = state(&R_B, &[&g1, &g2, &g3, &g4]);
    let err = std::array::from_fn(|i| weighted(&R_E, &[&g1, &g2, &g4], i));
    Some((y1, err))
}

/// Rosenbrock 4(3) with the Jacobian `jac` of each step's start point.
struct Rosenbrock<J, const N: usize> {
    jac: J,
    /// ∂f/∂y at the current start point, once computed; cleared when a step is accepted
    /// (rejected steps retry with it).
    at_start: Option<[[f64; N]; N]>,
}

impl<J: FnMut(&[f64; N]) -> [[f64; N]; N], const N: usize> Scheme<N> for Rosenbrock<J, N> {
    type Stages = ();

    /// The first-order estimate of `hinit`, at most a thousandth of the span.
    fn initial_step<F: Rhs<N>>(&mut self, run: &mut Run<'_, F, N>, start: Start<'_, N>) -> f64 {
        first_order_step(run, start.y, start.f0).min(1e-3 * run.span)
    }

    fn attempt<F: Rhs<N>>(
        &mut self,
        run: &mut Run<'_, F, N>,
        start: Start<'_, N>,
        h: f64,
    ) -> Option<Trial<N, ()>> {
        let Start { t, y, f0 } = start;
        let jac = &mut self.jac;
        let j = self.at_start.get_or_insert_with(|| jac(y));
        let mut f = |t: f64, y: &[f64; N]| run.eval(t, y);
        let (y1, err) = rosenbrock_step(&mut f, t, y, f0, j, h)?;
        // The stages evaluate f at y2 and y3 only: a non-finite y1 is rejected here.
        y1.iter().all(|v| v.is_finite()).then_some(Trial {
            y1,
            err,
            f1: None,
            stages: (),
        })
    }

    /// SAFE·err^(−1/3) within 0.1–0.5: more cautious than the −1/4 the estimate's
    /// O(h⁴) suggests.
    fn shrink(&self, h: f64, err: f64) -> f64 {
        h * (SAFE * err.powf(-1.0 / 3.0)).clamp(0.1, 0.5)
    }

    /// Step-size factor SAFE·err^(−1/4) within 0.2–5 (the embedded third-order solution
    /// has a local error O(h⁴)); the start point moves, so the next attempt computes a
    /// new Jacobian.
    fn accept<F: Rhs<N>>(&mut self, _run: &mut Run<'_, F, N>, s: &Accepted<'_, N, ()>) -> f64 {
        self.at_start = None;
        s.h * (SAFE * s.err.max(1e-10).powf(-0.25)).clamp(FAC_MIN, 5.0)
    }

    /// The cubic Hermite interpolant (3rd-order accurate).
    fn dense(&self, s: &Accepted<'_, N, ()>) -> Dense<N> {
        Dense::hermite(s)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Tolerances and limits of a test run (h_max 1 s).
    fn settings<const N: usize>(
        rtol: f64,
        atol: [f64; N],
        max_steps: usize,
    ) -> (Tolerances<N>, Limits) {
        let lim = Limits {
            h_max: 1.0,
            max_steps,
        };
        (Tolerances { rtol, atol }, lim)
    }

    /// The run from t = 0, y(0) = `y0` to `t_end`.
    fn from_zero<'a, const N: usize>(
        y0: [f64; N],
        t_end: f64,
        tol: &'a Tolerances<N>,
        lim: &'a Limits,
    ) -> Problem<'a, N> {
        Problem {
            t0: 0.0,
            y0,
            t_end,
            tol,
            lim,
        }
    }

    /// Dormand–Prince on a scalar problem from y(0) = `y0` to `t_end`, no callback.
    fn dp_scalar(
        f: impl FnMut(f64, &[f64; 1]) -> Option<[f64; 1]>,
        y0: f64,
        t_end: f64,
        tol: &Tolerances<1>,
        lim: &Limits,
    ) -> Outcome<1> {
        integrate(f, from_zero([y0], t_end, tol, lim), |_| Control::Continue)
    }

    #[test]
    fn harmonic_oscillator_is_accurate_and_dense_output_interpolates() {
        // y'' = −ω² y, y(0) = 1: y = cos ωt.
        let w = 2.0 * std::f64::consts::PI * 50.0;
        let (tol, lim) = settings(1e-9, [1e-12, 1e-10], 1_000_000);
        let mut worst: f64 = 0.0;
        let (st, t, y) = integrate(
            |_, y: &[f64; 2]| Some([y[1], -w * w * y[0]]),
            from_zero([1.0, 0.0], 0.1, &tol, &lim),
            |d| {
                for j in 0..=4 {
                    let tt = d.t0 + d.dt * j as f64 / 4.0;
                    worst = worst.max((d.at(tt)[0] - (w * tt).cos()).abs());
                }
                Control::Continue
            },
        )
        .expect("integrates");
        assert_eq!(t, 0.1);
        assert!((y[0] - (w * 0.1).cos()).abs() < 1e-7, "{y:?}");
        assert!(worst < 1e-6, "dense output error {worst}");
        assert!(
            st.accepted > 50 && st.rhs_evals < 20 * st.accepted,
            "{st:?}"
        );
    }

    #[test]
    fn domain_violations_are_rejected_not_fatal() {
        // y' = −1 from 1: the rhs refuses y < 0.5, the callback stops at 0.6.
        let (tol, lim) = settings(1e-8, [1e-10], 10_000);
        let (_, t, y) = integrate(
            |_, y: &[f64; 1]| (y[0] >= 0.5).then_some([-1.0]),
            from_zero([1.0], 10.0, &tol, &lim),
            |d| {
                if d.y1[0] <= 0.6 {
                    Control::Stop
                } else {
                    Control::Continue
                }
            },
        )
        .expect("integrates");
        assert!(
            y[0] <= 0.6 && y[0] >= 0.5 && (t - (1.0 - y[0])).abs() < 1e-12,
            "{t} {y:?}"
        );
    }

    #[test]
    fn stiff_decay_is_flagged() {
        // y' = −1e5 (y − cos t): the step stays at the stability limit.
        let (tol, lim) = settings(1e-6, [1e-9], 1_000_000);
        let stiff = |t: f64, y: &[f64; 1]| Some([-1e5 * (y[0] - t.cos())]);
        let (st, _, y) = dp_scalar(stiff, 0.0, 0.01, &tol, &lim).expect("integrates");
        assert!((y[0] - 0.01f64.cos()).abs() < 1e-5);
        assert!(st.stiff_steps > st.accepted / 2, "{st:?}");
    }

    /// Fixed-step error of the Rosenbrock step on a nonlinear, non-stiff problem
    /// (y1' = y2, y2' = −sin y1, a pendulum): halving h must cut the error by 2⁴ = 16 for
    /// the solution and by about 2⁴ for the embedded difference (its leading term is
    /// the order-3 solution's local error, O(h⁴) per step).
    #[test]
    fn rosenbrock_has_order_four_with_a_third_order_estimate() {
        let mut f = |_: f64, y: &[f64; 2]| Some([y[1], -y[0].sin()]);
        let jac = |y: &[f64; 2]| [[0.0, 1.0], [-y[0].cos(), 0.0]];
        type Rhs<'a> = dyn FnMut(f64, &[f64; 2]) -> Option<[f64; 2]> + 'a;
        let run = |n: usize, f: &mut Rhs| {
            let h = 1.0 / n as f64;
            let mut y = [1.0, 0.0];
            let mut max_est: f64 = 0.0;
            for k in 0..n {
                let f0 = f(0.0, &y).expect("finite");
                let mut g = |t: f64, z: &[f64; 2]| f(t, z);
                let (y1, e) =
                    rosenbrock_step(&mut g, k as f64 * h, &y, &f0, &jac(&y), h).expect("step");
                max_est = max_est.max(e[0].abs().max(e[1].abs()));
                y = y1;
            }
            (y, max_est)
        };
        // Reference by a very fine run.
        let (yr, _) = run(4096, &mut f);
        let mut errs = Vec::new();
        let mut ests = Vec::new();
        for n in [16, 32, 64] {
            let (y, est) = run(n, &mut f);
            errs.push((y[0] - yr[0]).abs().max((y[1] - yr[1]).abs()));
            ests.push(est);
        }
        for w in errs.windows(2) {
            let ratio = w[0] / w[1];
            assert!(
                ratio > 13.0 && ratio < 20.0,
                "global error ratio {ratio} ({errs:?})"
            );
        }
        for w in ests.windows(2) {
            let ratio = w[0] / w[1];
            assert!(
                ratio > 12.0 && ratio < 20.0,
                "estimate ratio {ratio} ({ests:?})"
            );
        }
    }

    #[test]
    fn rosenbrock_takes_large_steps_on_a_stiff_decay() {
        let lam = 1e5;
        let (tol, lim) = settings(1e-6, [1e-9], 1_000_000);
        let (st, t, y) = integrate_rosenbrock(
            |t, y: &[f64; 1]| Some([-lam * (y[0] - t.cos())]),
            |_| [[-lam]],
            from_zero([1.0], 0.01, &tol, &lim),
            |_| Control::Continue,
        )
        .expect("integrates");
        // Non-autonomous forcing is treated as frozen over a step (∂f/∂t ignored), which
        // costs order but not stability: the slow solution cos t is still followed.
        assert_eq!(t, 0.01);
        assert!((y[0] - 0.01f64.cos()).abs() < 1e-6, "{y:?}");
        let stiff = |t: f64, y: &[f64; 1]| Some([-lam * (y[0] - t.cos())]);
        let (dp, _, _) = dp_scalar(stiff, 1.0, 0.01, &tol, &lim).expect("integrates");
        assert!(
            st.accepted * 5 < dp.accepted,
            "Rosenbrock {st:?} vs Dormand–Prince {dp:?}"
        );
    }

    #[test]
    fn budget_and_bad_start_are_reported() {
        let (tol, lim) = settings(1e-6, [1e-9], 5);
        let r = dp_scalar(|_, y: &[f64; 1]| Some([-1e5 * y[0]]), 1.0, 1.0, &tol, &lim);
        assert!(matches!(r, Err((Failure::TooManySteps { .. }, _))));
        let r = dp_scalar(|_, _: &[f64; 1]| None, 1.0, 1.0, &tol, &lim);
        assert!(matches!(r, Err((Failure::BadStart, _))));
    }
}
