//! Quantities from a step's state, computed with the model exactly as the page's worker
//! does (operating point on the traced curve, the lab's prediction on the same curve,
//! the transient from rest at the operating point, "Find infinite stiffness" just past
//! the threshold). Only the groups asked for are computed: tuning runs many curves.

use crate::error::StepError;
use crate::format::{StepState, Tune};
use crate::quantities::{Group, Quantities};
use aeropad_model::circuit::Circuit;
use aeropad_model::dynamics::{simulate, stability_at, MassScan, TransientConfig};
use aeropad_model::linear::{partials_at_state, OperatingState};
use aeropad_model::ode::State;
use aeropad_model::params::{Params, AIR_CONSUMPTION};
use aeropad_model::presets;
use aeropad_model::query::{encode_query, format_number};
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
    /// The preset whose family is drawn.
    pub preset: Option<&'static str>,
}

impl Setup {
    /// The free app's query for this state (no leading `?`): the parameters that differ
    /// from the defaults, `preset`, `load` (if the step gives one) and `step`, as the
    /// page writes them. Leaving a lesson opens the free app with it.
    pub fn app_query(&self) -> String {
        let mut extras: Vec<(&str, String)> = Vec::new();
        if let Some(p) = self.preset {
            extras.push(("preset", p.to_string()));
        }
        if let Some(l) = self.load_n {
            extras.push(("load", format_number(l)));
        }
        extras.push(("step", format_number(self.step_n)));
        encode_query(&self.params, &extras)
    }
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
        preset: state
            .preset
            .as_deref()
            .and_then(|n| presets::NAMES.iter().copied().find(|p| *p == n)),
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
        q.insert_point(p, &op);
        if groups.contains(&Group::Curve) {
            q.insert_curve(p, &curve);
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
            q.set("passive_flow_nl_min", AIR_CONSUMPTION.from_si(p, pt.flow));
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
    let lin = partials_at_state(c, &OperatingState::passive(ps, s.p2, h, c.p.xbp));
    Ok(CurvePoint {
        p1: ps,
        p2: s.p2,
        p0: s.p0,
        h,
        x: 0.0,
        load: s.load,
        flow: s.g,
        stiffness: lin.k_passive,
        k_passive: lin.k_passive,
        k_valve: 0.0,
        denominator: 0.0,
        zone: aeropad_model::Zone::Passive,
        fold: false,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use aeropad_model::query::parse_query;

    #[test]
    fn find_infinite_stiffness_sets_km_just_past_the_threshold() {
        let state: StepState =
            serde_json::from_str(r#"{"preset":"fig10","params":{"km":150000},"tune":"km"}"#)
                .unwrap();
        let s = resolve(&state).unwrap();
        let Some((Tune::Km, k)) = s.tuned else {
            panic!("not tuned: {s:?}");
        };
        assert_eq!(s.params.km, k * (1.0 + TUNE_MARGIN_REL));
        // The threshold is where min D over the regulation zone is 0: just softer has
        // an S-bend (min D < 0), the tuned value none.
        let d = |km: f64| aeropad_model::tune::min_denominator(&Params { km, ..s.params }).unwrap();
        assert!(d(k * 0.99) < 0.0 && d(s.params.km) >= 0.0);
    }

    #[test]
    fn the_app_query_restores_the_same_parameters() {
        let state: StepState = serde_json::from_str(
            r#"{"preset":"fig11","params":{"mass":0.9},"load_n":120,"step_n":-20}"#,
        )
        .unwrap();
        let s = resolve(&state).unwrap();
        let q = s.app_query();
        let back = parse_query(&q, &["preset", "load", "step"]);
        assert!(back.errors.is_empty(), "{q}");
        assert_eq!(back.params, s.params, "{q}");
        let extras: Vec<(&str, &str)> = back
            .extras
            .iter()
            .map(|(k, v)| (k.as_str(), v.as_str()))
            .collect();
        assert_eq!(
            extras,
            [("preset", "fig11"), ("load", "120"), ("step", "-20")]
        );
    }

    #[test]
    fn the_passive_pad_carries_the_load_it_is_solved_for() {
        let c = Circuit::new(&Params::default()).unwrap();
        let p = passive_point(&c, 120.0).unwrap();
        assert!((p.load - 120.0).abs() < 1e-9 * 120.0, "{}", p.load);
        // Its stiffness is −dF/dh: compare with a central difference of the load.
        let f = |h: f64| c.pad_state(c.p.ps, h).unwrap().load;
        let dh = 1e-4 * p.h;
        let k = -(f(p.h + dh) - f(p.h - dh)) / (2.0 * dh);
        assert!(
            (k - p.stiffness).abs() < 1e-5 * k.abs(),
            "{k} vs {}",
            p.stiffness
        );
        assert!(passive_point(&c, 1e6).is_err());
    }
}
