//! Answers one [`ToWorker`] message with the model: validates every configuration,
//! traces the primary curve, the family and the passive pad, and times each part; and
//! carries out the test-only [`Fault`]s when the worker was started to honour them.
//! Pure Rust (the clock is passed in), so native tests exercise exactly this code.

use crate::protocol::{
    same_configuration, Curves, Fault, FromWorker, MemberCurve, SolveRequest, Timings, ToWorker,
    WorkerError, MAX_HANG_MS, TEST_FAULTS_WORKER_NAME,
};
use aeropad_model::steady::{solve_curve, solve_passive};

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
    req.check_bounds()?;
    // Validate everything first, so a bad member is reported before any tracing.
    req.params
        .validate()
        .map_err(|e| WorkerError::from_param(&e, None))?;
    for m in &req.family {
        m.params
            .validate()
            .map_err(|e| WorkerError::from_param(&e, Some(&m.label)))?;
    }
    let primary =
        solve_curve(&req.params, &req.options).map_err(|e| WorkerError::from_solve(&e, None))?;
    let t1 = clock();
    let mut family = Vec::with_capacity(req.family.len());
    for m in &req.family {
        let is_primary = same_configuration(&m.params, &req.params);
        let curve = if is_primary {
            primary.clone()
        } else {
            solve_curve(&m.params, &req.options)
                .map_err(|e| WorkerError::from_solve(&e, Some(&m.label)))?
        };
        family.push(MemberCurve {
            label: m.label.clone(),
            primary: is_primary,
            curve,
        });
    }
    let t2 = clock();
    let passive = if req.passive {
        Some(
            solve_passive(&req.params, &req.options)
                .map_err(|e| WorkerError::from_solve(&e, Some("passive pad")))?,
        )
    } else {
        None
    };
    let t3 = clock();
    Ok(Curves {
        primary,
        family,
        passive,
        timings: Timings {
            total_ms: t3 - t0,
            primary_ms: t1 - t0,
            family_ms: t2 - t1,
            passive_ms: t3 - t2,
        },
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::protocol::{ErrorKind, FamilyMember};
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
        // The ticking clock advances 1 ms a call: four calls, three intervals.
        assert_eq!(curves.timings.total_ms, 3.0);
    }

    #[test]
    fn family_member_equal_to_primary_is_a_copy() {
        let p = preset("fig7").expect("fig7 exists");
        let mut req = SolveRequest::new(1, p.params);
        req.family = p
            .family
            .iter()
            .map(|m| FamilyMember {
                label: m.label.clone(),
                params: m.params,
            })
            .collect();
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
}
