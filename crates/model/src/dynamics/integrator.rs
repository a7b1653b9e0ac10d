//! Two adaptive integrators for small fixed-size systems, with per-component tolerances
//! and dense output: the explicit Dormand–Prince 5(4) (Hairer's PI step control, a
//! stiffness indicator) and the linearly implicit Rosenbrock 4(3) method with
//! Shampine's coefficients (the analytic Jacobian enters every step). Both call back
//! after each accepted step; the transient samples the dense output there and locates
//! events (touchdown) on it.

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

    /// State at time `t` in `[t0, t0 + dt]` (4th-order accurate).
    pub fn at(&self, t: f64) -> [f64; N] {
        let th = ((t - self.t0) / self.dt).clamp(0.0, 1.0);
        let th1 = 1.0 - th;
        let r = &self.r;
        std::array::from_fn(|i| {
            r[0][i] + th * (r[1][i] + th1 * (r[2][i] + th * (r[3][i] + th1 * r[4][i])))
        })
    }
}

// Dormand–Prince 5(4) coefficients (Hairer, Nørsett & Wanner, vol. I, table 5.2).
const C2: f64 = 1.0 / 5.0;
const C3: f64 = 3.0 / 10.0;
const C4: f64 = 4.0 / 5.0;
const C5: f64 = 8.0 / 9.0;
const A21: f64 = 1.0 / 5.0;
const A31: f64 = 3.0 / 40.0;
const A32: f64 = 9.0 / 40.0;
const A41: f64 = 44.0 / 45.0;
const A42: f64 = -56.0 / 15.0;
const A43: f64 = 32.0 / 9.0;
const A51: f64 = 19372.0 / 6561.0;
const A52: f64 = -25360.0 / 2187.0;
const A53: f64 = 64448.0 / 6561.0;
const A54: f64 = -212.0 / 729.0;
const A61: f64 = 9017.0 / 3168.0;
const A62: f64 = -355.0 / 33.0;
const A63: f64 = 46732.0 / 5247.0;
const A64: f64 = 49.0 / 176.0;
const A65: f64 = -5103.0 / 18656.0;
const A71: f64 = 35.0 / 384.0;
const A73: f64 = 500.0 / 1113.0;
const A74: f64 = 125.0 / 192.0;
const A75: f64 = -2187.0 / 6784.0;
const A76: f64 = 11.0 / 84.0;
const E1: f64 = 71.0 / 57600.0;
const E3: f64 = -71.0 / 16695.0;
const E4: f64 = 71.0 / 1920.0;
const E5: f64 = -17253.0 / 339200.0;
const E6: f64 = 22.0 / 525.0;
const E7: f64 = -1.0 / 40.0;
const D1: f64 = -12715105075.0 / 11282082432.0;
const D3: f64 = 87487479700.0 / 32700410799.0;
const D4: f64 = -10690763975.0 / 1880347072.0;
const D5: f64 = 701980252875.0 / 199316789632.0;
const D6: f64 = -1453857185.0 / 822651844.0;
const D7: f64 = 69997945.0 / 29380423.0;

// Step-size control (Hairer's DOPRI5 defaults).
const SAFE: f64 = 0.9;
const FAC_MIN: f64 = 0.2;
const FAC_MAX: f64 = 10.0;
const BETA: f64 = 0.04;
const EXPO1: f64 = 0.2 - BETA * 0.75;

fn comb<const N: usize>(y: &[f64; N], h: f64, terms: &[(f64, &[f64; N])]) -> [f64; N] {
    std::array::from_fn(|i| y[i] + h * terms.iter().map(|(c, k)| c * k[i]).sum::<f64>())
}

/// Integrate `y' = f(t, y)` from `(t0, y0)` to `t_end`. `f` returns `None` where the
/// state is outside the model's domain (the step is then rejected and shrunk).
/// `on_step` sees every accepted step and may stop the run. Returns the statistics and
/// the last accepted (time, state).
pub fn integrate<const N: usize>(
    mut f: impl FnMut(f64, &[f64; N]) -> Option<[f64; N]>,
    t0: f64,
    y0: [f64; N],
    t_end: f64,
    tol: &Tolerances<N>,
    lim: &Limits,
    mut on_step: impl FnMut(&Dense<N>) -> Control,
) -> Result<(Stats, f64, [f64; N]), (Failure, Stats)> {
    let mut st = Stats::default();
    let mut eval = |t: f64, y: &[f64; N], st: &mut Stats| {
        st.rhs_evals += 1;
        f(t, y).filter(|k| k.iter().all(|v| v.is_finite()))
    };
    let Some(mut k1) = eval(t0, &y0, &mut st) else {
        return Err((Failure::BadStart, st));
    };
    let sk =
        |a: &[f64; N], b: &[f64; N], i: usize| tol.atol[i] + tol.rtol * a[i].abs().max(b[i].abs());
    let span = t_end - t0;
    let h_max = lim.h_max.min(span).max(0.0);
    // Initial step (Hairer's `hinit`).
    let mut h = {
        let (mut dnf, mut dny) = (0.0, 0.0);
        for i in 0..N {
            let s = sk(&y0, &y0, i);
            dnf += (k1[i] / s).powi(2);
            dny += (y0[i] / s).powi(2);
        }
        let mut h = if dnf <= 1e-10 || dny <= 1e-10 {
            1e-6
        } else {
            (dny / dnf).sqrt() * 0.01
        };
        h = h.min(h_max);
        let y1 = comb(&y0, h, &[(1.0, &k1)]);
        let der2 = match eval(t0 + h, &y1, &mut st) {
            Some(f1) => {
                (0..N)
                    .map(|i| ((f1[i] - k1[i]) / sk(&y0, &y0, i)).powi(2))
                    .sum::<f64>()
                    .sqrt()
                    / h
            }
            None => f64::INFINITY,
        };
        let der12 = der2.max(dnf.sqrt());
        let h1 = if der12 <= 1e-15 {
            (h * 1e-3).max(1e-6)
        } else {
            (0.01 / der12).powf(0.2)
        };
        (100.0 * h).min(h1).min(h_max)
    };
    let mut t = t0;
    let mut y = y0;
    let mut fac_old: f64 = 1e-4;
    let mut last_rejected = false;
    while t < t_end {
        if st.accepted + st.rejected >= lim.max_steps as u64 {
            return Err((Failure::TooManySteps { t }, st));
        }
        if h < 1e-14 * span.max(t.abs()) {
            return Err((Failure::StepUnderflow { t }, st));
        }
        let last = t + h >= t_end;
        if last {
            h = t_end - t;
        }
        // Stages; any stage outside the domain rejects the step.
        let stages = (|| {
            let k2 = eval(t + C2 * h, &comb(&y, h, &[(A21, &k1)]), &mut st)?;
            let k3 = eval(t + C3 * h, &comb(&y, h, &[(A31, &k1), (A32, &k2)]), &mut st)?;
            let k4 = eval(
                t + C4 * h,
                &comb(&y, h, &[(A41, &k1), (A42, &k2), (A43, &k3)]),
                &mut st,
            )?;
            let k5 = eval(
                t + C5 * h,
                &comb(&y, h, &[(A51, &k1), (A52, &k2), (A53, &k3), (A54, &k4)]),
                &mut st,
            )?;
            let y6 = comb(
                &y,
                h,
                &[(A61, &k1), (A62, &k2), (A63, &k3), (A64, &k4), (A65, &k5)],
            );
            let k6 = eval(t + h, &y6, &mut st)?;
            let y7 = comb(
                &y,
                h,
                &[(A71, &k1), (A73, &k3), (A74, &k4), (A75, &k5), (A76, &k6)],
            );
            let k7 = eval(t + h, &y7, &mut st)?;
            Some((k2, k3, k4, k5, k6, k7, y6, y7))
        })();
        let Some((_k2, k3, k4, k5, k6, k7, y6, y7)) = stages else {
            st.rejected += 1;
            h *= 0.25;
            last_rejected = true;
            continue;
        };
        let mut err = 0.0;
        for i in 0..N {
            let e =
                h * (E1 * k1[i] + E3 * k3[i] + E4 * k4[i] + E5 * k5[i] + E6 * k6[i] + E7 * k7[i]);
            err += (e / sk(&y, &y7, i)).powi(2);
        }
        err = (err / N as f64).sqrt();
        let fac11 = err.powf(EXPO1);
        if err <= 1.0 {
            // Accepted.
            let fac = (fac11 / fac_old.powf(BETA) / SAFE).clamp(1.0 / FAC_MAX, 1.0 / FAC_MIN);
            let mut h_new = h / fac;
            fac_old = err.max(1e-4);
            st.accepted += 1;
            // Stiffness indicator on the scaled components.
            let (mut num, mut den) = (0.0, 0.0);
            for i in 0..N {
                let s = sk(&y, &y7, i);
                num += ((k7[i] - k6[i]) / s).powi(2);
                den += ((y7[i] - y6[i]) / s).powi(2);
            }
            if den > 0.0 && h * (num / den).sqrt() > 3.25 {
                st.stiff_steps += 1;
            }
            let r: [[f64; N]; 5] = {
                let mut r = [[0.0; N]; 5];
                for i in 0..N {
                    let dy = y7[i] - y[i];
                    let bspl = h * k1[i] - dy;
                    r[0][i] = y[i];
                    r[1][i] = dy;
                    r[2][i] = bspl;
                    r[3][i] = dy - h * k7[i] - bspl;
                    r[4][i] = h
                        * (D1 * k1[i]
                            + D3 * k3[i]
                            + D4 * k4[i]
                            + D5 * k5[i]
                            + D6 * k6[i]
                            + D7 * k7[i]);
                }
                r
            };
            let dense = Dense {
                t0: t,
                dt: h,
                y1: y7,
                r,
            };
            t = if last { t_end } else { t + h };
            y = y7;
            k1 = k7;
            if on_step(&dense) == Control::Stop {
                break;
            }
            if last_rejected {
                h_new = h_new.min(h);
            }
            last_rejected = false;
            h = h_new.min(h_max);
        } else {
            st.rejected += 1;
            h /= (fac11 / SAFE).min(1.0 / FAC_MIN);
            last_rejected = true;
        }
    }
    Ok((st, t, y))
}

// Rosenbrock 4(3), Shampine's parameters (Hairer & Wanner vol. II, table 7.1 "SHAMP";
// the form of Numerical Recipes' `stiff`): W = I/(γh) − J, stage increments g_i.
const R_GAM: f64 = 1.0 / 2.0;
const R_A21: f64 = 2.0;
const R_A31: f64 = 48.0 / 25.0;
const R_A32: f64 = 6.0 / 25.0;
const R_C21: f64 = -8.0;
const R_C31: f64 = 372.0 / 25.0;
const R_C32: f64 = 12.0 / 5.0;
const R_C41: f64 = -112.0 / 125.0;
const R_C42: f64 = -54.0 / 125.0;
const R_C43: f64 = -2.0 / 5.0;
const R_B1: f64 = 19.0 / 9.0;
const R_B2: f64 = 1.0 / 2.0;
const R_B3: f64 = 25.0 / 108.0;
const R_B4: f64 = 125.0 / 108.0;
const R_E1: f64 = 17.0 / 54.0;
const R_E2: f64 = 7.0 / 36.0;
const R_E4: f64 = 125.0 / 108.0;
const R_A2X: f64 = 1.0;
const R_A3X: f64 = 3.0 / 5.0;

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
    let g1 = lu.solve(f0);
    let y2: [f64; N] = std::array::from_fn(|i| y[i] + R_A21 * g1[i]);
    let f2 = f(t + R_A2X * h, &y2)?;
    let g2 = lu.solve(&std::array::from_fn(|i| f2[i] + R_C21 * g1[i] / h));
    let y3: [f64; N] = std::array::from_fn(|i| y[i] + R_A31 * g1[i] + R_A32 * g2[i]);
    let f3 = f(t + R_A3X * h, &y3)?;
    let g3 = lu.solve(&std::array::from_fn(|i| {
        f3[i] + (R_C31 * g1[i] + R_C32 * g2[i]) / h
    }));
    let g4 = lu.solve(&std::array::from_fn(|i| {
        f3[i] + (R_C41 * g1[i] + R_C42 * g2[i] + R_C43 * g3[i]) / h
    }));
    let y1 =
        std::array::from_fn(|i| y[i] + R_B1 * g1[i] + R_B2 * g2[i] + R_B3 * g3[i] + R_B4 * g4[i]);
    let err = std::array::from_fn(|i| R_E1 * g1[i] + R_E2 * g2[i] + R_E4 * g4[i]);
    Some((y1, err))
}

/// Integrate the autonomous system `y' = f(y)` with the Rosenbrock 4(3) method; `jac`
/// gives ∂f/∂y. Same conventions as [`integrate`]. `Stats::stiff_steps` is not
/// measured here (0); `rhs_evals` counts `f` only (one Jacobian per attempted step).
#[allow(clippy::too_many_arguments)]
pub fn integrate_rosenbrock<const N: usize>(
    mut f: impl FnMut(f64, &[f64; N]) -> Option<[f64; N]>,
    mut jac: impl FnMut(&[f64; N]) -> [[f64; N]; N],
    t0: f64,
    y0: [f64; N],
    t_end: f64,
    tol: &Tolerances<N>,
    lim: &Limits,
    mut on_step: impl FnMut(&Dense<N>) -> Control,
) -> Result<(Stats, f64, [f64; N]), (Failure, Stats)> {
    let mut st = Stats::default();
    let mut eval = |t: f64, y: &[f64; N], st: &mut Stats| {
        st.rhs_evals += 1;
        f(t, y).filter(|k| k.iter().all(|v| v.is_finite()))
    };
    let Some(mut f0) = eval(t0, &y0, &mut st) else {
        return Err((Failure::BadStart, st));
    };
    let sk =
        |a: &[f64; N], b: &[f64; N], i: usize| tol.atol[i] + tol.rtol * a[i].abs().max(b[i].abs());
    let span = t_end - t0;
    let h_max = lim.h_max.min(span).max(0.0);
    // Initial step: the first-order estimate h = 0.01·‖y‖/‖f‖ of `hinit`, capped.
    let mut h = {
        let (mut dnf, mut dny) = (0.0, 0.0);
        for i in 0..N {
            let s = sk(&y0, &y0, i);
            dnf += (f0[i] / s).powi(2);
            dny += (y0[i] / s).powi(2);
        }
        let h = if dnf <= 1e-10 || dny <= 1e-10 {
            1e-6
        } else {
            (dny / dnf).sqrt() * 0.01
        };
        h.min(h_max).min(1e-3 * span)
    };
    let mut t = t0;
    let mut y = y0;
    let mut last_rejected = false;
    let mut j = jac(&y);
    while t < t_end {
        if st.accepted + st.rejected >= lim.max_steps as u64 {
            return Err((Failure::TooManySteps { t }, st));
        }
        if h < 1e-14 * span.max(t.abs()) {
            return Err((Failure::StepUnderflow { t }, st));
        }
        let last = t + h >= t_end;
        if last {
            h = t_end - t;
        }
        let mut counted = |tt: f64, yy: &[f64; N]| eval(tt, yy, &mut st);
        let step = rosenbrock_step(&mut counted, t, &y, &f0, &j, h);
        let Some((y1, e)) = step.filter(|(y1, _)| y1.iter().all(|v| v.is_finite())) else {
            st.rejected += 1;
            h *= 0.25;
            last_rejected = true;
            continue;
        };
        let mut err = 0.0;
        for i in 0..N {
            err += (e[i] / sk(&y, &y1, i)).powi(2);
        }
        err = (err / N as f64).sqrt();
        // The end point must be inside the domain too: its f starts the next step.
        let f1 = if err <= 1.0 {
            eval(t + h, &y1, &mut st)
        } else {
            None
        };
        match f1 {
            Some(f1) => {
                st.accepted += 1;
                let mut r = [[0.0; N]; 5];
                for i in 0..N {
                    let dy = y1[i] - y[i];
                    let bspl = h * f0[i] - dy;
                    r[0][i] = y[i];
                    r[1][i] = dy;
                    r[2][i] = bspl;
                    r[3][i] = dy - h * f1[i] - bspl;
                }
                let dense = Dense {
                    t0: t,
                    dt: h,
                    y1,
                    r,
                };
                t = if last { t_end } else { t + h };
                y = y1;
                f0 = f1;
                if on_step(&dense) == Control::Stop {
                    break;
                }
                let mut fac = (SAFE * err.max(1e-10).powf(-0.25)).clamp(FAC_MIN, 5.0);
                if last_rejected {
                    fac = fac.min(1.0);
                }
                last_rejected = false;
                h = (h * fac).min(h_max);
                j = jac(&y);
            }
            None => {
                st.rejected += 1;
                h *= if err <= 1.0 {
                    0.25
                } else {
                    (SAFE * err.powf(-1.0 / 3.0)).clamp(0.1, 0.5)
                };
                last_rejected = true;
            }
        }
    }
    Ok((st, t, y))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn harmonic_oscillator_is_accurate_and_dense_output_interpolates() {
        // y'' = −ω² y, y(0) = 1: y = cos ωt.
        let w = 2.0 * std::f64::consts::PI * 50.0;
        let tol = Tolerances {
            rtol: 1e-9,
            atol: [1e-12, 1e-10],
        };
        let lim = Limits {
            h_max: 1.0,
            max_steps: 1_000_000,
        };
        let mut worst: f64 = 0.0;
        let (st, t, y) = integrate(
            |_, y: &[f64; 2]| Some([y[1], -w * w * y[0]]),
            0.0,
            [1.0, 0.0],
            0.1,
            &tol,
            &lim,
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
        let tol = Tolerances {
            rtol: 1e-8,
            atol: [1e-10],
        };
        let lim = Limits {
            h_max: 1.0,
            max_steps: 10_000,
        };
        let (_, t, y) = integrate(
            |_, y: &[f64; 1]| (y[0] >= 0.5).then_some([-1.0]),
            0.0,
            [1.0],
            10.0,
            &tol,
            &lim,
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
        let tol = Tolerances {
            rtol: 1e-6,
            atol: [1e-9],
        };
        let lim = Limits {
            h_max: 1.0,
            max_steps: 1_000_000,
        };
        let (st, _, y) = integrate(
            |t, y: &[f64; 1]| Some([-1e5 * (y[0] - t.cos())]),
            0.0,
            [0.0],
            0.01,
            &tol,
            &lim,
            |_| Control::Continue,
        )
        .expect("integrates");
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
        let tol = Tolerances {
            rtol: 1e-6,
            atol: [1e-9],
        };
        let lim = Limits {
            h_max: 1.0,
            max_steps: 1_000_000,
        };
        let (st, t, y) = integrate_rosenbrock(
            |t, y: &[f64; 1]| Some([-lam * (y[0] - t.cos())]),
            |_| [[-lam]],
            0.0,
            [1.0],
            0.01,
            &tol,
            &lim,
            |_| Control::Continue,
        )
        .expect("integrates");
        // Non-autonomous forcing is treated as frozen over a step (∂f/∂t ignored), which
        // costs order but not stability: the slow solution cos t is still followed.
        assert_eq!(t, 0.01);
        assert!((y[0] - 0.01f64.cos()).abs() < 1e-6, "{y:?}");
        let (dp, _, _) = integrate(
            |t, y: &[f64; 1]| Some([-lam * (y[0] - t.cos())]),
            0.0,
            [1.0],
            0.01,
            &tol,
            &lim,
            |_| Control::Continue,
        )
        .expect("integrates");
        assert!(
            st.accepted * 5 < dp.accepted,
            "Rosenbrock {st:?} vs Dormand–Prince {dp:?}"
        );
    }

    #[test]
    fn budget_and_bad_start_are_reported() {
        let tol = Tolerances {
            rtol: 1e-6,
            atol: [1e-9],
        };
        let lim = Limits {
            h_max: 1.0,
            max_steps: 5,
        };
        let r = integrate(
            |_, y: &[f64; 1]| Some([-1e5 * y[0]]),
            0.0,
            [1.0],
            1.0,
            &tol,
            &lim,
            |_| Control::Continue,
        );
        assert!(matches!(r, Err((Failure::TooManySteps { .. }, _))));
        let r = integrate(
            |_, _: &[f64; 1]| None,
            0.0,
            [1.0],
            1.0,
            &tol,
            &lim,
            |_| Control::Continue,
        );
        assert!(matches!(r, Err((Failure::BadStart, _))));
    }
}
