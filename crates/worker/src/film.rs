//! The film model of a request: curves with the lumped or the 2-D film, the
//! lumped comparison curves next to a 2-D answer, and the 2-D field at an operating
//! point for the pressure map.

use crate::protocol::{
    ErrorKind, FieldRequest, FromWorker, LumpedCurves, MemberCurve, SolveRequest, WorkerError,
};
use aeropad_model::film2d::{
    curve_with_film, FieldSolution, Film, Film2d, Film2dError, DEFAULT_CELL,
};
use aeropad_model::params::Params;
use aeropad_model::steady::{CurveOptions, SteadyCurve};

/// The steady curve of `params` with `film`; errors name `member` (None: primary).
pub fn curve(
    params: &Params,
    opts: &CurveOptions,
    film: Film,
    member: Option<&str>,
) -> Result<SteadyCurve, WorkerError> {
    curve_with_film(params, opts, film).map_err(|e| WorkerError::from_film(&e, member))
}

/// With the 2-D film: the lumped curves of the primary configuration and the family
/// (a member that is the primary reuses its lumped curve). `None` with the lumped film.
pub fn lumped_comparison(
    req: &SolveRequest,
    params: &Params,
    family: &[MemberCurve],
) -> Result<Option<LumpedCurves>, WorkerError> {
    if req.film == Film::Lumped {
        return Ok(None);
    }
    let lumped_primary = curve(params, &req.options, Film::Lumped, None)?;
    let mut out = Vec::with_capacity(family.len());
    for (m, traced) in req.family.iter().zip(family) {
        let c = if traced.primary {
            lumped_primary.clone()
        } else {
            curve(&m.params, &req.options, Film::Lumped, Some(&m.label))?
        };
        out.push(MemberCurve {
            label: m.label.clone(),
            primary: traced.primary,
            curve: c,
        });
    }
    Ok(Some(LumpedCurves {
        primary: lumped_primary,
        family: out,
    }))
}

/// Most grid nodes of a field the worker solves for the page's map: about four times
/// the default pad's 121 × 61 (the solve grows with nodes × the grid's depth², and a
/// field must not hold up the next curve request for long).
pub const MAX_FIELD_NODES: usize = 30_000;

/// The answer to a [`FieldRequest`]: the 2-D field at its (P1, h) on the default grid,
/// timed with `clock` \[ms\].
pub fn field(req: &FieldRequest, clock: &dyn Fn() -> f64) -> FromWorker {
    let t0 = clock();
    let result = field_of(req);
    FromWorker::Field {
        id: req.id,
        result,
        ms: clock() - t0,
    }
}

fn field_of(req: &FieldRequest) -> Result<FieldSolution, WorkerError> {
    let err = |e: Film2dError| WorkerError::from_film(&e, None);
    let film = Film2d::new(&req.params, DEFAULT_CELL, false).map_err(err)?;
    let nodes = film.grid.nx * film.grid.ny;
    if nodes > MAX_FIELD_NODES {
        return Err(WorkerError {
            kind: ErrorKind::Solve,
            key: None,
            member: None,
            message: format!(
                "the pad needs {nodes} grid nodes of 0.25 mm, more than the page's map solves \
                 ({MAX_FIELD_NODES}); `aeropad field` solves it"
            ),
        });
    }
    // As `film2d::solve_field`, on the grid built above.
    let r = film.responses(req.h).map_err(err)?;
    film.solution(req.p1, &r).map_err(err)
}

#[cfg(test)]
mod tests {
    use crate::compute::handle;
    use crate::compute::Config;
    use crate::protocol::{FromWorker, SolveRequest, ToWorker};
    use aeropad_model::film2d::Film;
    use aeropad_model::params::Params;
    use aeropad_model::steady::CurveOptions;

    fn solve(film: Film, n: u32) -> FromWorker {
        let mut req = SolveRequest::new(
            1,
            Params {
                n,
                ..Params::default()
            },
        );
        req.film = film;
        req.passive = false;
        req.options = CurveOptions {
            min_points: 30,
            max_points: 60,
            ..CurveOptions::default()
        };
        handle(&ToWorker::Solve(req), Config::default(), &|| 0.0).expect("answer")
    }

    #[test]
    fn reynolds_answers_the_2d_curve_and_the_lumped_one() {
        let FromWorker::Done { curves: l, .. } = solve(Film::Lumped, 4) else {
            panic!("lumped failed")
        };
        let FromWorker::Done { curves: r, .. } = solve(Film::Reynolds, 4) else {
            panic!("reynolds failed")
        };
        assert!(l.lumped.is_none());
        let cmp = r.lumped.expect("lumped comparison");
        assert_eq!(cmp.primary, l.primary, "the comparison is the lumped curve");
        assert_ne!(r.primary, l.primary, "the 2-D curve differs");
        assert!(r
            .primary
            .points
            .iter()
            .all(|p| p.load.is_finite() && p.h > 0.0));
    }

    #[test]
    fn field_answers_the_2d_field_at_the_requested_point() {
        use crate::protocol::FieldRequest;
        let ask = |n: u32, h: f64| {
            let req = FieldRequest {
                id: 9,
                params: Params {
                    n,
                    ..Params::default()
                },
                p1: 0.45e6,
                h,
            };
            handle(&ToWorker::Field(req), Config::default(), &|| 0.0).expect("answer")
        };
        let FromWorker::Field { id, result, .. } = ask(4, 12e-6) else {
            panic!("a field answer")
        };
        let f = result.expect("field");
        assert_eq!(id, 9);
        assert_eq!((f.p1, f.h), (0.45e6, 12e-6));
        assert_eq!(f.p.len(), f.nodes.0 * f.nodes.1);
        assert!(f.load > 0.0 && f.flow > 0.0);
        // A thinner film at the same P1 carries more (the orifice drop is smaller).
        let FromWorker::Field { result: thin, .. } = ask(4, 8e-6) else {
            panic!("a field answer")
        };
        assert!(thin.expect("field").load > f.load);
        let FromWorker::Field { result: bad, .. } = ask(6, 12e-6) else {
            panic!("a field answer")
        };
        assert_eq!(bad.expect_err("n = 6").key.as_deref(), Some("n"));
        // A pad of 4 × the default area (A, B twice) is the largest the map solves.
        let big = |scale: f64| {
            let d = Params::default();
            let req = FieldRequest {
                id: 1,
                params: Params {
                    pad_a: d.pad_a * scale,
                    pad_b: d.pad_b * scale,
                    sup_a: d.sup_a * scale,
                    sup_b: d.sup_b * scale,
                    ..d
                },
                p1: 0.45e6,
                h: 12e-6,
            };
            super::field_of(&req)
        };
        assert!(big(2.0).is_ok());
        let e = big(2.2).expect_err("too many nodes");
        assert!(e.message.contains("aeropad field"), "{}", e.message);
    }

    #[test]
    fn reynolds_with_other_than_four_orifices_names_n() {
        let FromWorker::Failed { error, .. } = solve(Film::Reynolds, 6) else {
            panic!("n = 6 must fail with the 2-D film")
        };
        assert_eq!(error.key.as_deref(), Some("n"));
    }
}
