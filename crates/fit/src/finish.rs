//! From the starts to the report: the best minimum, the noise estimate and refit,
//! the covariance at the optimum and the per-row predictions.

use crate::explain::explanation;
use crate::lm::{run, RunEnd};
use crate::predict::value_of;
use crate::problem::{Problem, PENALTY};
use crate::report::{FitReport, Fitted, FittedValue, PerColumn, RowFit, StartOutcome};
use crate::spec::{FitError, FitSpec};
use crate::stats::{t95, uncertainty};
use nalgebra::DMatrix;

/// Two starts end at the same minimum when their weighted SSRs agree to this (relative).
pub const SAME_MINIMUM: f64 = 1e-6;
/// Central-difference step for the covariance's Jacobian, relative to max(|θ|, 1e-3 ×
/// the key's range): small against the curvature, large against the model's rounding.
const COV_STEP: f64 = 1e-5;

/// The report of a fit whose starts ended at `ends` (`None`: not run), with each run
/// start's outcome (see `Fitter::finish`).
pub fn conclude(
    problem: Problem,
    spec: &FitSpec,
    ends: &[Option<RunEnd>],
    start_outcomes: Vec<StartOutcome>,
) -> Result<FitReport, FitError> {
    let ran: Vec<(usize, &RunEnd)> = ends
        .iter()
        .enumerate()
        .filter_map(|(i, e)| e.as_ref().map(|e| (i, e)))
        .collect();
    let penalty_ssr = 0.5 * PENALTY * PENALTY;
    let best = ran
        .iter()
        .filter(|(_, e)| e.ssr.is_finite() && e.ssr < penalty_ssr)
        .min_by(|a, b| a.1.ssr.total_cmp(&b.1.ssr))
        .map(|&(_, e)| e.clone());
    let Some(best) = best else {
        return Err(if ran.is_empty() {
            FitError::NoStartRun
        } else {
            FitError::NoMinimum {
                keys: spec.key_names().join(","),
            }
        });
    };
    let same = |e: &RunEnd| (e.ssr - best.ssr).abs() <= SAME_MINIMUM * best.ssr.max(1e-300);
    let at_best = ran.iter().filter(|(_, e)| e.converged && same(e)).count();
    let failed = ran.iter().filter(|(_, e)| !e.converged).count();
    let mut problem = problem;
    let estimated = estimate_noise(&mut problem, &best.z);
    let end = if estimated.is_empty() {
        best
    } else {
        let refit = run(&problem, &best.z);
        RunEnd {
            converged: refit.converged && best.converged,
            ..refit
        }
    };
    let mut report = assess(&problem, &end, estimated);
    report.starts = ran.len();
    report.starts_at_best = at_best;
    report.starts_failed = failed;
    report.starts_elsewhere = ran.len() - at_best - failed;
    report.start_outcomes = start_outcomes;
    Ok(report)
}

/// Replace the first-pass σ of every series without `_sd` by the RMS of its residuals
/// at `z` with n − p/S degrees of freedom per series (S series share the p parameters);
/// returns the columns estimated.
fn estimate_noise(problem: &mut Problem, z: &[f64]) -> Vec<&'static str> {
    let ev = problem.evaluate(&problem.theta_of(z));
    let Some(raw) = problem.raw_residuals(&ev) else {
        return Vec::new();
    };
    let (n, ns, p) = (
        problem.data.len(),
        problem.data.series.len(),
        problem.dims(),
    );
    let dof = n as f64 - p as f64 / ns as f64;
    let mut estimated = Vec::new();
    for s in 0..ns {
        if problem.data.series[s].sd.is_some() {
            continue;
        }
        let ss: f64 = (0..n).map(|r| raw[r * ns + s].powi(2)).sum();
        let floor = 1e-9 * problem.sigma[s][0] / 0.01;
        problem.sigma[s] = vec![(ss / dof).sqrt().max(floor); n];
        estimated.push(problem.data.series[s].column);
    }
    estimated
}

/// The report at run end `end` (start counts left at zero for the caller).
fn assess(problem: &Problem, end: &RunEnd, estimated: Vec<&'static str>) -> FitReport {
    let theta = problem.theta_of(&end.z);
    let ev = problem.evaluate(&theta);
    let weighted = problem.weighted(&ev);
    let (m, p) = (problem.len(), problem.dims());
    let ssr = weighted.norm_squared();
    let dof = m.saturating_sub(p);
    let s2 = if dof > 0 { ssr / dof as f64 } else { f64::NAN };
    let unc = uncertainty(&jacobian(problem, &theta), s2);
    let t = t95(dof);
    let fitted = Fitted(
        problem
            .bounds
            .iter()
            .enumerate()
            .map(|(k, b)| {
                let se = unc.covariance.as_ref().map(|c| c[(k, k)].sqrt());
                let ci95 = se
                    .zip(t)
                    .map(|(se, t)| [theta[k] - t * se, theta[k] + t * se]);
                FittedValue {
                    key: b.key.key,
                    value: theta[k],
                    std_error: se,
                    ci95,
                    unit: b.key.unit,
                }
            })
            .collect(),
    );
    let keys: Vec<&'static str> = problem.bounds.iter().map(|b| b.key.key).collect();
    let (rows, residual_rms) = row_fits(problem, &ev);
    FitReport {
        explanation: explanation(&keys, &unc),
        confounded: unc
            .confounded
            .iter()
            .map(|&(a, b)| [keys[a], keys[b]])
            .collect(),
        identifiable: !unc.singular && unc.confounded.is_empty(),
        correlation: unc.correlation.clone(),
        fitted,
        residual_rms,
        noise: noise_used(problem),
        noise_estimated: estimated,
        points: problem.data.len(),
        residuals: m,
        ssr,
        s2,
        starts: 0,
        starts_at_best: 0,
        starts_elsewhere: 0,
        starts_failed: 0,
        converged: end.converged,
        start_outcomes: Vec::new(),
        rows,
        params: ev.params,
    }
}

/// The σ used per column: the estimate, or the RMS of the given `_sd`.
fn noise_used(problem: &Problem) -> PerColumn {
    PerColumn(
        problem
            .data
            .series
            .iter()
            .zip(&problem.sigma)
            .map(|(s, sig)| (s.column, rms(sig)))
            .collect(),
    )
}

fn rms(v: &[f64]) -> f64 {
    (v.iter().map(|x| x * x).sum::<f64>() / v.len().max(1) as f64).sqrt()
}

/// Per-row predictions and the residual RMS per column.
fn row_fits(problem: &Problem, ev: &crate::problem::Evaluation) -> (Vec<RowFit>, PerColumn) {
    let data = &problem.data;
    let Some(preds) = &ev.rows else {
        return (Vec::new(), PerColumn::default());
    };
    let rows: Vec<RowFit> = preds
        .iter()
        .enumerate()
        .map(|(r, pred)| {
            let predicted: Vec<f64> = data
                .series
                .iter()
                .map(|s| value_of(s, &ev.params, &pred.point))
                .collect();
            let residual = data
                .series
                .iter()
                .zip(&predicted)
                .map(|(s, q)| s.values[r] - q)
                .collect();
            RowFit {
                row: r + 1,
                load_n: data.load[r],
                on_curve: pred.on_curve,
                branches: pred.branches,
                predicted,
                residual,
            }
        })
        .collect();
    let per_col = data
        .series
        .iter()
        .enumerate()
        .map(|(s, ser)| {
            let res: Vec<f64> = rows.iter().map(|r| r.residual[s]).collect();
            (ser.column, rms(&res))
        })
        .collect();
    (rows, PerColumn(per_col))
}

/// Jacobian of the weighted residuals in display values θ, by central differences
/// (one-sided at a bound).
fn jacobian(problem: &Problem, theta: &[f64]) -> DMatrix<f64> {
    let mut j = DMatrix::zeros(problem.len(), problem.dims());
    for (k, b) in problem.bounds.iter().enumerate() {
        let scale = theta[k].abs().max(1e-3 * (b.key.max - b.key.min));
        let step = COV_STEP * scale;
        let hi = (theta[k] + step).min(b.key.max);
        let lo = (theta[k] - step).max(b.key.min);
        let at = |v: f64| {
            let mut t = theta.to_vec();
            t[k] = v;
            problem.weighted_at(&t)
        };
        let col = (at(hi) - at(lo)) / (hi - lo);
        j.set_column(k, &col);
    }
    j
}
