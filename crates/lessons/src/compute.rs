//! Quantities from a step's state, computed with the model exactly as the page's worker
//! does (operating point on the traced curve, the lab's prediction on the same curve,
//! the transient from rest at the operating point, "Find infinite stiffness" just past
//! the threshold). Only the groups asked for are computed: tuning runs many curves.

use crate::error::StepError;
use crate::format::{StepState, Tune};
use crate::quantities::{Group, Quantities};
use aeropad_model::circuit::Circuit;
use aeropad_model::dynamics::{simulate, stability_at, MassScan, TransientConfig};
use aeropad_model::linear::partials_at_state;
use aeropad_model::ode::State;
use aeropad_model::params::Params;
use aeropad_model::roots::brent;
use aeropad_model::steady::{point_on_curve, CurveOptions, CurvePoint, Tracer};
use aeropad_model::tune::{km_for_infinite_stiffness, xn_for_infinite_stiffness};
use aeropad_model::SolveError;
use std::collections::BTreeSet;

/// How far past the threshold "Find infinite stiffness" sets k_m, relative (the page's
/// worker uses the same margin: exactly at the threshold the tracer may flag a fold).
pub const TUNE_MARGIN_REL: f64 = 1e-3;
/// See [`TUNE_MARGIN_REL`]: the margin for x_n \[m\].
pub const TUNE_MARGIN_XN_M: f64 = 0.02e-6;
/// Samples of the lab's run (as the page's lab request).
pub const RUN_SAMPLES: usize = 601;

/// A step's state made concrete: SI parameters (tuned if asked), load, step and run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Setup {
    /// Parameters after the preset, the overrides and the tuning.
    pub params: Params,
    /// Operating load \[N\] (`None`: the middle of the load span).
    pub load_n: Option<f64>,
    /// The lab's step \[N\].
    pub step_n: f64,
    /// The lab's run \[s\].
    pub run_s: f64,
    /// The parameter tuned and the threshold found (SI: N/m or m).
    pub tuned: Option<(Tune, f64)>,
}

fn model_err(e: impl std::fmt::Display) -> StepError {
    StepError::Model {
        what: e.to_string(),
    }
}

/// Resolve `state`: check it, build its parameters, and tune if it says so.
pub fn resolve(state: &StepState) -> Result<Setup, StepError> {
    state.check_numbers()?;
    let mut params = state.base_params()?;
    let tuned = match state.tune {
        None => None,
        Some(Tune::Km) => {
            let k = km_for_infinite_stiffness(&params).map_err(model_err)?;
            params.km = k * (1.0 + TUNE_MARGIN_REL);
            Some((Tune::Km, k))
        }
        Some(Tune::Xn) => {
            let x = xn_for_infinite_stiffness(&params).map_err(model_err)?;
            params.xn = x + TUNE_MARGIN_XN_M;
            Some((Tune::Xn, x))
        }
    };
    params.validate().map_err(StepError::Param)?;
    Ok(Setup {
        params,
        load_n: state.load_n,
        step_n: state.step(),
        run_s: state.run_s(),
        tuned,
    })
}

/// The quantities of `groups` at `setup`.
pub fn compute(setup: &Setup, groups: &BTreeSet<Group>) -> Result<Quantities, StepError> {
    let p = &setup.params;
    let mut q = Quantities::default();
    q.insert_params(p);
    let needs_curve = groups.iter().any(|g| {
        matches!(
            g,
            Group::Point | Group::Curve | Group::Stability | Group::Lab | Group::Passive
        )
    });
    if needs_curve {
        let tracer = Tracer::new(p).map_err(model_err)?;
        let curve = tracer.curve(&CurveOptions::default()).map_err(model_err)?;
        let (lo, hi) = curve.load_span();
        let load = setup.load_n.unwrap_or(0.5 * (lo + hi));
        let op = point_on_curve(&tracer, &curve, load).map_err(|e| match e {
            SolveError::LoadOutOfRange {
                load_n,
                min_n,
                max_n,
            } => StepError::LoadOutOfRange {
                load_n,
                min_n,
                max_n,
            },
            e => model_err(e),
        })?;
        q.insert_point(&op);
        if groups.contains(&Group::Curve) {
            q.insert_curve(&curve);
        }
        if groups.contains(&Group::Stability) {
            match stability_at(p, &op, &MassScan::default()) {
                Ok(s) => q.insert_stability(&s),
                Err(e) => unavailable(&mut q, Group::Stability, &e.to_string()),
            }
        }
        if groups.contains(&Group::Lab) {
            let target = op.load + setup.step_n;
            let prediction = point_on_curve(&tracer, &curve, target).ok();
            let cfg = TransientConfig {
                duration: setup.run_s,
                samples: RUN_SAMPLES,
                ..TransientConfig::default()
            };
            match simulate(p, &State::at_rest(&op), target, &cfg) {
                Ok(run) => q.insert_lab(&op, setup.step_n, prediction.as_ref(), &run, setup.run_s),
                Err(e) => unavailable(&mut q, Group::Lab, &e.to_string()),
            }
        }
        if groups.contains(&Group::Passive) {
            insert_passive(&mut q, p, op.load, op.load + setup.step_n);
        }
    }
    if groups.contains(&Group::TuneKm) {
        match setup.tuned {
            Some((Tune::Km, k)) => q.set("km_threshold_n_per_m", k),
            _ => match km_for_infinite_stiffness(p) {
                Ok(k) => q.set("km_threshold_n_per_m", k),
                Err(e) => q.set_unavailable("km_threshold_n_per_m", e.to_string()),
            },
        }
    }
    if groups.contains(&Group::TuneXn) {
        match setup.tuned {
            Some((Tune::Xn, x)) => q.set("xn_threshold_um", x * 1e6),
            _ => match xn_for_infinite_stiffness(p) {
                Ok(x) => q.set("xn_threshold_um", x * 1e6),
                Err(e) => q.set_unavailable("xn_threshold_um", e.to_string()),
            },
        }
    }
    Ok(q)
}

/// Resolve `state` and compute the quantities of `groups` there.
pub fn quantities(state: &StepState, groups: &BTreeSet<Group>) -> Result<Quantities, StepError> {
    compute(&resolve(state)?, groups)
}

/// Mark every quantity of `group` unavailable, with `why`.
fn unavailable(q: &mut Quantities, group: Group, why: &str) {
    for x in crate::QUANTITIES.iter().filter(|x| x.group == group) {
        q.set_unavailable(x.name, why);
    }
}

/// The passive pad (orifices fed straight from Ps) carrying `load` \[N\]: gap, stiffness,
/// flow; and its gap at `target` \[N\].
fn insert_passive(q: &mut Quantities, p: &Params, load: f64, target: f64) {
    let c = match Circuit::new(p) {
        Ok(c) => c,
        Err(e) => return unavailable(q, Group::Passive, &e.to_string()),
    };
    match passive_point(&c, load) {
        Ok(pt) => {
            q.set("passive_h_um", pt.h * 1e6);
            q.set("passive_k_n_per_um", pt.k_passive * 1e-6);
            q.set("passive_flow_nl_min", pt.flow_nl_min);
            match passive_point(&c, target) {
                Ok(after) => {
                    q.set("passive_h_after_um", after.h * 1e6);
                    q.set("passive_dh_um", (after.h - pt.h) * 1e6);
                }
                Err(e) => {
                    q.set_unavailable("passive_h_after_um", e.to_string());
                    q.set_unavailable("passive_dh_um", e.to_string());
                }
            }
        }
        Err(e) => unavailable(q, Group::Passive, &e.to_string()),
    }
}

/// Gap range searched for the passive pad's equilibrium \[m\].
const PASSIVE_H: (f64, f64) = (1e-8, 1e-3);

/// The passive pad's equilibrium at `load` \[N\]: its load falls strictly with the gap,
/// so one root in ln h.
pub fn passive_point(c: &Circuit, load: f64) -> Result<CurvePoint, SolveError> {
    let ps = c.p.ps;
    let f = |lnh: f64| {
        c.pad_state(ps, lnh.exp())
            .map(|s| s.load - load)
            .unwrap_or(f64::NAN)
    };
    let (a, b) = (PASSIVE_H.0.ln(), PASSIVE_H.1.ln());
    let (fa, fb) = (f(a), f(b));
    if !(fa >= 0.0 && fb <= 0.0) {
        return Err(SolveError::LoadOutOfRange {
            load_n: load,
            min_n: fb + load,
            max_n: fa + load,
        });
    }
    let lnh = brent(f, a, b, 1e-14).map_err(|_| SolveError::NoConvergence {
        what: "passive pad at load",
    })?;
    let h = lnh.exp();
    let s = c.pad_state(ps, h)?;
    let lin = partials_at_state(c, ps, s.p2, h, c.p.xbp, false);
    Ok(CurvePoint {
        p1: ps,
        p2: s.p2,
        p0: s.p0,
        h,
        x: 0.0,
        load: s.load,
        flow: s.g,
        flow_nl_min: c.nl_min(s.g),
        stiffness: lin.k_passive,
        k_passive: lin.k_passive,
        k_valve: 0.0,
        denominator: 0.0,
        zone: aeropad_model::Zone::Passive,
        fold: false,
    })
}
