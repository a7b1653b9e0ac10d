//! Answers one [`ToWorker`] message with the model: validates every configuration,
//! traces the primary curve, the family and the passive pad, and times each part; and
//! carries out the test-only [`Fault`]s when the worker was started to honour them.
//! Pure Rust (the clock is passed in), so native tests exercise exactly this code.

use crate::film;
use crate::protocol::{
    same_configuration, Curves, Fault, FromWorker, LabRequest, LabResult, MemberCurve, Predicted,
    SolveRequest, Timings, ToWorker, TuneTarget, Tuned, WorkerError, MAX_HANG_MS,
    TEST_FAULTS_WORKER_NAME,
};
use aeropad_model::dynamics::{
    dynamic_stiffness, simulate, stability_along, stability_at, DynStiffConfig, MassScan,
    TransientConfig,
};
use aeropad_model::ode::State;
use aeropad_model::params::Params;
use aeropad_model::steady::{point_on_curve, solve_passive, SteadyCurve, Tracer};
use aeropad_model::tune::{km_for_infinite_stiffness, xn_for_infinite_stiffness};

/// How this worker was started.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Config {
    /// Honour [`ToWorker::Fault`] (false: refuse it). Only for test harnesses.
    pub test_faults: bool,
}

impl Config {
    /// The configuration of a worker started under `name` (the worker's global `name`):
    /// faults are honoured only under [`TEST_FAULTS_WORKER_NAME`].
    pub fn from_worker_name(name: &str) -> Self {
        Config {
            test_faults: name == TEST_FAULTS_WORKER_NAME,
        }
    }
}

/// The panic message of [`Fault::Panic`] (tests filter the console for it).
pub const TEST_PANIC_MESSAGE: &str = "aeropad test fault: the page asked the worker to panic";

/// Answer `msg`; `None` means no answer is due (only after a test [`Fault::Hang`]).
/// `clock` returns a monotonic time in milliseconds (`performance.now()` in the worker,
/// any monotonic clock in native tests); only differences are used.
///
/// # Panics
/// On [`Fault::Panic`] when `config.test_faults` is set: that is its purpose.
pub fn handle(msg: &ToWorker, config: Config, clock: &dyn Fn() -> f64) -> Option<FromWorker> {
    match msg {
        ToWorker::Solve(req) => Some(match solve(req, clock) {
            Ok(curves) => FromWorker::Done { id: req.id, curves },
            Err(error) => FromWorker::Failed {
                id: Some(req.id),
                error,
            },
        }),
        ToWorker::Field(req) => Some(film::field(req, clock)),
        ToWorker::Lesson(req) => Some(match crate::lesson::run_lesson(req) {
            Ok(answer) => FromWorker::Lesson { id: req.id, answer },
            Err(error) => FromWorker::Failed {
                id: Some(req.id),
                error,
            },
        }),
        ToWorker::Map(job) => Some(FromWorker::Map(crate::mapjob::run(job, clock))),
        ToWorker::Fit(req) => Some(FromWorker::Fit(crate::fitjob::run(
            req,
            clock,
            &mut |a| crate::progress::post_progress(FromWorker::Fit(a)),
        ))),
        ToWorker::Tolerance(req) => Some(FromWorker::Tolerance(crate::toljob::run(
            req,
            clock,
            &mut |a| crate::progress::post_progress(FromWorker::Tolerance(a)),
        ))),
        ToWorker::Fault(_) if !config.test_faults => Some(FromWorker::Failed {
            id: None,
            error: WorkerError::protocol(format!(
                "test faults are refused: this worker was not started as `{TEST_FAULTS_WORKER_NAME}`"
            )),
        }),
        ToWorker::Fault(Fault::Panic) => panic!("{TEST_PANIC_MESSAGE}"),
        ToWorker::Fault(Fault::Hang { ms }) => {
            let ms = f64::from((*ms).min(MAX_HANG_MS));
            let t0 = clock();
            // Busy on purpose: a hung solver does not yield to the event loop either.
            while clock() - t0 < ms {
                std::hint::spin_loop();
            }
            None
        }
    }
}

fn solve(req: &SolveRequest, clock: &dyn Fn() -> f64) -> Result<Curves, WorkerError> {
    let t0 = clock();
    validate(req)?;
    let (params, tuned) = tuned_params(req);
    let tune_ms = clock() - t0;
    let primary = film::curve(&params, &req.options, req.film, None)?;
    let t1 = clock();
    let family = family_curves(req, &params, &primary)?;
    let t2 = clock();
    let passive = if req.passive {
        Some(
            solve_passive(&params, &req.options)
                .map_err(|e| WorkerError::from_solve(&e, Some("passive pad")))?,
        )
    } else {
        None
    };
    let lumped = film::lumped_comparison(req, &params, &family)?;
    let t3 = clock();
    // The dynamics stay lumped: with the 2-D film the lab runs on the lumped curve.
    let lab_curve = lumped.as_ref().map_or(&primary, |l| &l.primary);
    let lab = match &req.lab {
        Some(lab) => Some(run_lab(&params, lab_curve, lab)?),
        None => None,
    };
    let t4 = clock();
    Ok(Curves {
        primary,
        family,
        passive,
        lab,
        tuned,
        timings: Timings {
            total_ms: t4 - t0,
            primary_ms: t1 - t0 - tune_ms,
            family_ms: t2 - t1,
            passive_ms: t3 - t2,
            lab_ms: t4 - t3 + tune_ms,
        },
        lumped,
    })
}

/// The request's bounds and every configuration's parameters, checked before any
/// tracing, so that a bad member is reported first.
fn validate(req: &SolveRequest) -> Result<(), WorkerError> {
    req.check_bounds()?;
    req.params
        .validate()
        .map_err(|e| WorkerError::from_param(&e, None))?;
    for m in &req.family {
        m.params
            .validate()
            .map_err(|e| WorkerError::from_param(&e, Some(&m.label)))?;
    }
    Ok(())
}

/// The primary configuration's parameters after the requested tuning (if any), and
/// what the tuning did.
fn tuned_params(req: &SolveRequest) -> (Params, Option<Tuned>) {
    let Some(target) = req.tune else {
        return (req.params, None);
    };
    match tune(&req.params, target) {
        Ok((params, threshold)) => {
            let value = match target {
                TuneTarget::Km => params.km,
                TuneTarget::Xn => params.xn,
            };
            let set = Tuned::Set {
                target,
                value,
                threshold,
                params,
            };
            (params, Some(set))
        }
        Err(error) => (req.params, Some(Tuned::Failed { target, error })),
    }
}

/// The curve of every family member; a member that is the primary configuration
/// shares the primary's curve instead of tracing it again.
fn family_curves(
    req: &SolveRequest,
    params: &Params,
    primary: &SteadyCurve,
) -> Result<Vec<MemberCurve>, WorkerError> {
    let mut family = Vec::with_capacity(req.family.len());
    for m in &req.family {
        let is_primary = same_configuration(&m.params, params);
        let curve = if is_primary {
            primary.clone()
        } else {
            film::curve(&m.params, &req.options, req.film, Some(&m.label))?
        };
        family.push(MemberCurve {
            label: m.label.clone(),
            primary: is_primary,
            curve,
        });
    }
    Ok(family)
}

fn dyn_err(e: aeropad_model::DynamicsError) -> WorkerError {
    WorkerError::from_dynamics(&e)
}

/// How far past the tuning threshold the tuned value is put, relative (k_m) or in
/// metres (x_n), on the side without an S-bend: exactly at the threshold the curve has
/// one point of infinite stiffness that the tracer may flag as a fold.
pub const TUNE_MARGIN_REL: f64 = 1e-3;
/// See [`TUNE_MARGIN_REL`] \[m\].
pub const TUNE_MARGIN_XN_M: f64 = 0.02e-6;

/// `params` with `target` set just past the value at which the S-bend vanishes
/// (quasi-static infinite stiffness), on the side without an S-bend; with that value.
fn tune(params: &Params, target: TuneTarget) -> Result<(Params, f64), WorkerError> {
    let mut p = *params;
    let err = |e: aeropad_model::SolveError| WorkerError::from_solve(&e, None);
    let threshold = match target {
        TuneTarget::Km => {
            let k = km_for_infinite_stiffness(params).map_err(err)?;
            // Stiffer membranes have no S-bend.
            p.km = k * (1.0 + TUNE_MARGIN_REL);
            k
        }
        TuneTarget::Xn => {
            let x = xn_for_infinite_stiffness(params).map_err(err)?;
            // More open nozzles (larger x_n) have no S-bend.
            p.xn = x + TUNE_MARGIN_XN_M;
            x
        }
    };
    p.validate()
        .map_err(|e| WorkerError::from_param(&e, None))?;
    Ok((p, threshold))
}

/// The lab at the operating load of `req` on `curve` (the primary curve of `params`).
/// Fails only when no operating point can be found; each dynamics part carries its own
/// error otherwise.
fn run_lab(
    params: &Params,
    curve: &SteadyCurve,
    req: &LabRequest,
) -> Result<LabResult, WorkerError> {
    let load_span = curve.load_span();
    let (lo, hi) = load_span;
    if !(lo.is_finite() && hi.is_finite()) {
        return Err(WorkerError::protocol(
            "the primary curve has no finite load",
        ));
    }
    let load_n = req.load_n.unwrap_or(0.5 * (lo + hi)).clamp(lo, hi);
    let tracer = Tracer::new(params).map_err(|e| WorkerError::from_solve(&e, None))?;
    let operating =
        point_on_curve(&tracer, curve, load_n).map_err(|e| WorkerError::from_solve(&e, None))?;
    let scan = MassScan::default();
    let stability = stability_at(params, &operating, &scan).map_err(dyn_err);
    let along = stability_along(params, curve).map_err(dyn_err);
    let target = load_n + req.step_n;
    let prediction = match point_on_curve(&tracer, curve, target) {
        Ok(p) => Predicted::Steady(p),
        Err(_) => Predicted::NoEquilibrium,
    };
    let cfg = TransientConfig {
        duration: req.duration_s,
        samples: req.samples,
        ..TransientConfig::default()
    };
    let transient = simulate(params, &State::at_rest(&operating), target, &cfg).map_err(dyn_err);
    let dynamic_stiffness = req.dynamic_stiffness.then(|| {
        dynamic_stiffness(params, &operating, &DynStiffConfig::default()).map_err(dyn_err)
    });
    Ok(LabResult {
        load_n,
        load_span,
        step_n: req.step_n,
        mass_kg: params.mass,
        operating,
        stability,
        along,
        transient,
        prediction,
        dynamic_stiffness,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::protocol::{ErrorKind, FamilyMember, LabRequest, Predicted, TuneTarget, Tuned};
    use aeropad_model::params::Params;
    use aeropad_model::presets::preset;
    use std::cell::Cell;

    /// The answer of a worker that refuses faults (every Solve has one).
    fn answer(msg: &ToWorker, clock: &dyn Fn() -> f64) -> FromWorker {
        handle(msg, Config::default(), clock).expect("a Solve is always answered")
    }

    fn ticking_clock() -> impl Fn() -> f64 {
        let t = Cell::new(0.0);
        move || {
            t.set(t.get() + 1.0);
            t.get()
        }
    }

    #[test]
    fn solve_yields_primary_and_passive() {
        let clock = ticking_clock();
        let FromWorker::Done { id, curves } = answer(
            &ToWorker::Solve(SolveRequest::new(7, Params::default())),
            &clock,
        ) else {
            panic!("expected Done")
        };
        assert_eq!(id, 7);
        assert!(curves.primary.points.len() > 100);
        let passive = curves.passive.as_ref().expect("passive requested");
        assert!(passive.points.iter().all(|p| p.zone.as_str() == "passive"));
        assert_eq!(
            curves.point_count(),
            curves.primary.points.len() + passive.points.len()
        );
        // The ticking clock advances 1 ms a call: six calls (start, after tuning, primary,
        // family, passive, lab), five intervals.
        assert_eq!(curves.timings.total_ms, 5.0);
        assert!(curves.lab.is_none() && curves.tuned.is_none());
    }

    #[test]
    fn family_member_equal_to_primary_is_a_copy() {
        let p = preset("fig7").expect("fig7 exists");
        let mut req = SolveRequest::new(1, p.params);
        req.family = p.family.iter().cloned().map(FamilyMember::from).collect();
        req.passive = false;
        let FromWorker::Done { curves, .. } = answer(&ToWorker::Solve(req), &ticking_clock())
        else {
            panic!("expected Done")
        };
        assert_eq!(curves.family.len(), 4);
        assert_eq!(curves.family.iter().filter(|m| m.primary).count(), 1);
        let copy = curves
            .family
            .iter()
            .find(|m| m.primary)
            .expect("one primary member");
        assert_eq!(copy.curve, curves.primary);
        // Different x_n: different curves.
        assert_ne!(
            curves.family[0].curve.points[10].h,
            curves.family[3].curve.points[10].h
        );
        assert!(curves.passive.is_none());
    }

    #[test]
    fn bad_parameter_names_the_key() {
        let mut req = SolveRequest::new(3, Params::default());
        req.params.km = -5.0;
        let FromWorker::Failed { id, error } = answer(&ToWorker::Solve(req), &ticking_clock())
        else {
            panic!("expected Failed")
        };
        assert_eq!(id, Some(3));
        assert_eq!(error.kind, ErrorKind::Param);
        assert_eq!(error.key.as_deref(), Some("km"));
        assert!(error.message.contains("km"), "{}", error.message);
    }

    #[test]
    fn bad_family_member_is_named() {
        let mut req = SolveRequest::new(4, Params::default());
        let mut bad = Params::default();
        bad.sup_a = bad.pad_a;
        req.family.push(FamilyMember {
            label: "wide".into(),
            params: bad,
        });
        let FromWorker::Failed { error, .. } = answer(&ToWorker::Solve(req), &ticking_clock())
        else {
            panic!("expected Failed")
        };
        assert_eq!(error.key.as_deref(), Some("sup_a"));
        assert_eq!(error.member.as_deref(), Some("wide"));
        assert!(error.message.starts_with("wide: "), "{}", error.message);
    }

    #[test]
    fn oversized_requests_are_refused() {
        let mut req = SolveRequest::new(5, Params::default());
        req.options.max_points = 1_000_000;
        let FromWorker::Failed { error, .. } =
            answer(&ToWorker::Solve(req.clone()), &ticking_clock())
        else {
            panic!("expected Failed")
        };
        assert_eq!(error.kind, ErrorKind::Protocol);
        req.options = Default::default();
        req.options.h_max = 0.0;
        assert!(matches!(
            answer(&ToWorker::Solve(req), &ticking_clock()),
            FromWorker::Failed { .. }
        ));
    }

    #[test]
    fn faults_are_refused_unless_the_worker_was_named_for_them() {
        assert!(!Config::from_worker_name("aeropad-model").test_faults);
        assert!(!Config::from_worker_name("").test_faults);
        assert!(Config::from_worker_name(TEST_FAULTS_WORKER_NAME).test_faults);
        for fault in [Fault::Panic, Fault::Hang { ms: 1_000_000 }] {
            let Some(FromWorker::Failed { id, error }) =
                handle(&ToWorker::Fault(fault), Config::default(), &ticking_clock())
            else {
                panic!("expected a refusal of {fault:?}")
            };
            assert_eq!(id, None);
            assert_eq!(error.kind, ErrorKind::Protocol);
            assert!(error.message.contains("refused"), "{}", error.message);
        }
    }

    #[test]
    fn a_test_hang_lasts_its_time_and_answers_nothing() {
        let calls = Cell::new(0u32);
        let t = Cell::new(0.0);
        let clock = || {
            calls.set(calls.get() + 1);
            t.set(t.get() + 10.0);
            t.get()
        };
        let on = Config { test_faults: true };
        assert_eq!(
            handle(&ToWorker::Fault(Fault::Hang { ms: 100 }), on, &clock),
            None
        );
        // Start at 10 ms, then 20, …, 110: the first reading ≥ 100 ms after the start.
        assert_eq!(calls.get(), 11);
        // An absurd duration is capped at MAX_HANG_MS.
        calls.set(0);
        handle(&ToWorker::Fault(Fault::Hang { ms: u32::MAX }), on, &clock);
        assert_eq!(calls.get(), MAX_HANG_MS / 10 + 1);
    }

    #[test]
    #[should_panic(expected = "the page asked the worker to panic")]
    fn a_test_panic_panics() {
        let on = Config { test_faults: true };
        handle(&ToWorker::Fault(Fault::Panic), on, &ticking_clock());
    }

    fn lab_answer(params: Params, lab: LabRequest, tune: Option<TuneTarget>) -> Curves {
        let mut req = SolveRequest::new(9, params);
        req.lab = Some(lab);
        req.tune = tune;
        match answer(&ToWorker::Solve(req), &ticking_clock()) {
            FromWorker::Done { curves, .. } => curves,
            other => panic!("expected Done, got {other:?}"),
        }
    }

    #[test]
    fn the_lab_steps_from_the_operating_point_to_the_prediction() {
        let fig = preset("fig11").expect("fig11");
        let curves = lab_answer(
            fig.params,
            LabRequest {
                load_n: Some(120.0),
                ..LabRequest::default()
            },
            None,
        );
        let lab = curves.lab.expect("lab requested");
        assert_eq!(lab.load_n, 120.0);
        assert!((lab.operating.load - 120.0).abs() < 1e-6 * 120.0);
        assert!(
            lab.operating.stiffness < 0.0,
            "fig11 at 120 N overcompensates"
        );
        let Predicted::Steady(next) = lab.prediction else {
            panic!("100 N is carried")
        };
        let run = lab.transient.expect("a run");
        let last = run.samples.last().expect("samples");
        assert!(
            (last.h - next.h).abs() < 0.01 * next.h,
            "end {} vs prediction {}",
            last.h,
            next.h
        );
        // Overcompensation: less load, smaller gap.
        assert!(next.h < lab.operating.h);
        let along = lab.along.expect("flags");
        assert_eq!(along.len(), curves.primary.points.len());
        assert!(lab.stability.expect("stability").stable);
        assert!(lab.dynamic_stiffness.expect("requested").is_ok());
    }

    #[test]
    fn the_lab_clamps_the_load_and_defaults_to_mid_span() {
        let curves = lab_answer(
            Params::default(),
            LabRequest {
                load_n: Some(1e9),
                dynamic_stiffness: false,
                ..LabRequest::default()
            },
            None,
        );
        let lab = curves.lab.expect("lab");
        assert_eq!(lab.load_n, lab.load_span.1);
        assert!(lab.dynamic_stiffness.is_none());
        // The largest load plus a negative step is carried; a step beyond it is not.
        let curves = lab_answer(
            Params::default(),
            LabRequest {
                load_n: None,
                step_n: 1e6,
                ..LabRequest::default()
            },
            None,
        );
        let lab = curves.lab.expect("lab");
        let (lo, hi) = lab.load_span;
        assert!((lab.load_n - 0.5 * (lo + hi)).abs() < 1e-9 * hi);
        assert_eq!(lab.prediction, Predicted::NoEquilibrium);
    }

    #[test]
    fn tuning_removes_the_s_bend() {
        let fig = preset("fig10").expect("fig10");
        let mut p = fig.params;
        p.km = 1.5e5;
        let before = lab_answer(p, LabRequest::default(), None);
        assert!(!before.primary.folds.is_empty(), "k_m 1.5e5 has an S-bend");
        for target in [TuneTarget::Km, TuneTarget::Xn] {
            let after = lab_answer(p, LabRequest::default(), Some(target));
            let Some(Tuned::Set {
                params,
                value,
                threshold,
                ..
            }) = after.tuned
            else {
                panic!("{target:?}: {:?}", after.tuned)
            };
            assert!(value > threshold, "{target:?}: {value} ≤ {threshold}");
            assert!((value - threshold).abs() <= 1e-3 * threshold.abs().max(1e-4));
            assert_ne!(params, p);
            assert!(
                after.primary.folds.is_empty(),
                "{target:?} = {value}: folds {:?}",
                after.primary.folds
            );
        }
    }
}
