//! Answers one [`ToWorker`] message with the model: validates every configuration,
//! traces the primary curve, the family and the passive pad, and times each part.
//! Pure Rust (the clock is passed in), so native tests exercise exactly this code.

use crate::protocol::{
    same_configuration, Curves, FromWorker, MemberCurve, SolveRequest, Timings, ToWorker,
    WorkerError,
};
use aeropad_model::steady::{solve_curve, solve_passive};

/// Answer `msg`. `clock` returns a monotonic time in milliseconds (`performance.now()`
/// in the worker, any monotonic clock in native tests); only differences are used.
pub fn handle(msg: &ToWorker, clock: &dyn Fn() -> f64) -> FromWorker {
    match msg {
        ToWorker::Solve(req) => match solve(req, clock) {
            Ok(curves) => FromWorker::Done { id: req.id, curves },
            Err(error) => FromWorker::Failed {
                id: Some(req.id),
                error,
            },
        },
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
        let FromWorker::Done { id, curves } = handle(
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
        let FromWorker::Done { curves, .. } = handle(&ToWorker::Solve(req), &ticking_clock())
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
        let FromWorker::Failed { id, error } = handle(&ToWorker::Solve(req), &ticking_clock())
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
        let FromWorker::Failed { error, .. } = handle(&ToWorker::Solve(req), &ticking_clock())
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
            handle(&ToWorker::Solve(req.clone()), &ticking_clock())
        else {
            panic!("expected Failed")
        };
        assert_eq!(error.kind, ErrorKind::Protocol);
        req.options = Default::default();
        req.options.h_max = 0.0;
        assert!(matches!(
            handle(&ToWorker::Solve(req), &ticking_clock()),
            FromWorker::Failed { .. }
        ));
    }
}
