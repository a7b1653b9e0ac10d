//! The Tolerances panel without a browser: boxes checked into the state and the URL,
//! the tolerance worker's conversation, progress, cancel and a refused input.

use crate::core::effects::Effects;
use crate::core::model::Model;
use crate::core::msg::Msg;
use crate::core::state::PageState;
use crate::core::tolerance::text::{describe_histogram, describe_sensitivity, result_lines};
use crate::core::tolerance::{InputError, TolFx, TolMsg, TolRun, SAMPLES};
use crate::core::update::tests::{from_worker, key_index, started};
use crate::core::update::update;
use aeropad_tolerance::StudyError;
use aeropad_worker::protocol::{FromWorker, ToWorker, PROTOCOL_VERSION};
use aeropad_worker::toljob::{self, TolAnswer, TolEvent, TolRequest};
use aeropad_worker::{handle, Config};

fn idle_page() -> Model {
    let (mut m, req) = started();
    let answer = handle(&ToWorker::Solve(req), Config::default(), &|| 0.0).unwrap();
    from_worker(&mut m, answer);
    m
}

fn send(m: &mut Model, msg: TolMsg) -> Effects {
    update(m, Msg::Tolerance(msg))
}

fn tol_worker(m: &mut Model, msg: FromWorker) -> Effects {
    let gen = m.tol.worker.gen;
    send(
        m,
        TolMsg::Worker {
            gen,
            msg: Box::new(msg),
        },
    )
}

fn posted(fx: &Effects) -> Vec<TolRequest> {
    fx.tol
        .iter()
        .filter_map(|e| match e {
            TolFx::Post(r) => Some((**r).clone()),
            _ => None,
        })
        .collect()
}

fn width(m: &mut Model, key: &str, text: &str) -> Effects {
    send(
        m,
        TolMsg::Width {
            key: key_index(key),
            text: text.into(),
        },
    )
}

/// Run, let the worker start: the posted request.
fn requested(m: &mut Model) -> TolRequest {
    let fx = send(m, TolMsg::Run);
    assert!(fx.tol.contains(&TolFx::Spawn { gen: 1 }), "{:?}", fx.tol);
    assert!(posted(&fx).is_empty(), "nothing is posted before Ready");
    let fx = tol_worker(
        m,
        FromWorker::Ready {
            protocol: PROTOCOL_VERSION,
        },
    );
    let reqs = posted(&fx);
    assert_eq!(reqs.len(), 1);
    reqs[0].clone()
}

/// The worker's answer to `req`, on a smaller study (the page's 2000 parts are the
/// benchmark's, not a unit test's).
fn small_answer(req: &TolRequest) -> TolAnswer {
    let mut small = req.clone();
    small.study.samples = 12;
    small.study.sobol = true;
    toljob::run(&small, &|| 0.0, &mut |_| {})
}

#[test]
fn the_page_studies_its_nominal_point_with_the_default_tolerances() {
    let mut m = idle_page();
    let req = requested(&mut m);
    let s = req.study.study().unwrap();
    assert_eq!(s.nominal, m.state.params);
    let keys: Vec<&str> = s.tolerances.iter().map(|t| t.key).collect();
    assert_eq!(keys, ["km", "xn", "dn"]);
    assert_eq!((s.load_min, s.load_max), (150.0, 250.0));
    assert_eq!(s.spec, 0.9e-6);
    assert_eq!(s.samples, SAMPLES);
    assert!(!req.robust);
    assert!(matches!(m.tol.run, TolRun::Running { done: 0, .. }));
}

#[test]
fn progress_is_shown_and_the_result_draws_the_band_and_the_charts() {
    let mut m = idle_page();
    let req = requested(&mut m);
    let fx = tol_worker(
        &mut m,
        FromWorker::Tolerance(TolAnswer {
            id: req.id,
            event: TolEvent::Progress {
                done: 500,
                total: 10_000,
            },
        }),
    );
    assert!(fx.tol.contains(&TolFx::Panel));
    assert!(matches!(
        m.tol.run,
        TolRun::Running {
            done: 500,
            total: 10_000,
            ..
        }
    ));
    let answer = small_answer(&req);
    let fx = tol_worker(&mut m, FromWorker::Tolerance(answer));
    assert_eq!(m.tol.run, TolRun::Done);
    assert!(fx.tol.contains(&TolFx::Charts));
    assert!(fx.draw.steady, "the gap band goes on the load chart");
    let s = m.tol.result.as_ref().expect("a result");
    assert_eq!(s.parts, 12);
    assert!(result_lines(s)[0].starts_with("Yield: yield "));
    assert!(describe_histogram(s).contains("spec at 0.9 µm"));
    assert!(describe_sensitivity(s).contains("most influential first"));
    crate::core::charts::dress::dress_scene(&mut m, 1.0);
    let band = m.scene.as_ref().unwrap().gap_band.as_ref().expect("band");
    assert_eq!(band.load_n.len(), aeropad_tolerance::BAND_LOADS);
}

#[test]
fn cancel_terminates_the_worker_and_its_late_answers_are_ignored() {
    let mut m = idle_page();
    let req = requested(&mut m);
    let fx = send(&mut m, TolMsg::Cancel);
    assert!(fx.tol.contains(&TolFx::Terminate));
    assert_eq!(m.tol.run, TolRun::Cancelled);
    assert_eq!(m.tol.run.name(), "cancelled");
    // A message the old worker posted before it was terminated.
    let fx = send(
        &mut m,
        TolMsg::Worker {
            gen: 1,
            msg: Box::new(FromWorker::Tolerance(small_answer(&req))),
        },
    );
    assert_eq!(m.tol.run, TolRun::Cancelled);
    assert!(m.tol.result.is_none());
    assert!(fx.tol.is_empty());
    // The next run starts a new worker.
    let fx = send(&mut m, TolMsg::Run);
    assert!(fx.tol.contains(&TolFx::Spawn { gen: 2 }));
}

#[test]
fn a_bad_tolerance_is_refused_by_name_and_the_old_result_stays() {
    let mut m = idle_page();
    let req = requested(&mut m);
    tol_worker(&mut m, FromWorker::Tolerance(small_answer(&req)));
    let before = (m.state.clone(), m.tol.result.clone());
    for (text, want) in [
        ("-5%", "NotPositive"),
        ("abc", "NotANumber"),
        ("5000%", "TooLarge"),
    ] {
        let fx = width(&mut m, "km", text);
        assert!(fx.tol.contains(&TolFx::Panel));
        assert!(fx.write_url.is_none() && fx.timers.is_empty(), "{text}");
        let e = m.tol.error_of("km").expect("an error");
        let kind = match e {
            InputError::Tolerance(StudyError::NotPositive { .. }) => "NotPositive",
            InputError::Tolerance(StudyError::NotANumber { .. }) => "NotANumber",
            InputError::Tolerance(StudyError::TooLarge { .. }) => "TooLarge",
            other => panic!("{other:?}"),
        };
        assert_eq!(kind, want, "{text}");
        assert!(e.to_string().contains("`km`"), "{e}");
    }
    assert_eq!((m.state.clone(), m.tol.result.clone()), before);
    // While a box is refused, Run is refused too: nothing is posted, the result stays.
    let fx = send(&mut m, TolMsg::Run);
    assert!(posted(&fx).is_empty() && !fx.tol.contains(&TolFx::Spawn { gen: 2 }));
    assert_eq!(m.tol.run, TolRun::Done);
    // A good value clears the error.
    width(&mut m, "km", "2%");
    assert!(m.tol.errors.is_empty());
}

#[test]
fn a_spec_that_is_not_positive_is_refused_by_name() {
    let mut m = idle_page();
    for text in ["0", "-1", "x", ""] {
        send(&mut m, TolMsg::Spec(text.into()));
        let e = m.tol.error_of("spec").expect("an error");
        assert!(e.to_string().starts_with("spec"), "{e}");
    }
    assert_eq!(m.state.tolerance.spec_um, 0.9);
    send(&mut m, TolMsg::Spec("0.3".into()));
    assert_eq!(m.state.tolerance.spec_um, 0.3);
    assert!(m.tol.errors.is_empty());
}

#[test]
fn tolerances_and_spec_go_into_the_url_and_back() {
    let mut m = idle_page();
    m.now_ms = 10_000.0;
    let fx = width(&mut m, "xn", "2");
    let url = fx.write_url.expect("the URL is written");
    assert!(url.contains("tol=xn%3A2"), "{url}");
    width(&mut m, "dn", "");
    send(&mut m, TolMsg::Spec("0.25".into()));
    let q = m.state.to_query();
    let back = PageState::from_query(&q);
    assert!(back.problems.is_empty(), "{:?}", back.problems);
    assert_eq!(back.state.tolerance, m.state.tolerance);
    let keys: Vec<&str> = back
        .state
        .tolerance
        .tolerances
        .iter()
        .map(|t| t.key)
        .collect();
    assert_eq!(keys, ["km", "xn"]);
    assert_eq!(back.state.tolerance.spec_um, 0.25);
}

#[test]
fn design_for_yield_asks_for_the_robust_design() {
    let mut m = idle_page();
    send(&mut m, TolMsg::Design);
    let fx = tol_worker(
        &mut m,
        FromWorker::Ready {
            protocol: PROTOCOL_VERSION,
        },
    );
    let reqs = posted(&fx);
    assert_eq!(reqs.len(), 1);
    assert!(reqs[0].robust);
}

#[test]
fn a_worker_of_another_protocol_ends_the_run_with_the_reason() {
    let mut m = idle_page();
    send(&mut m, TolMsg::Run);
    tol_worker(&mut m, FromWorker::Ready { protocol: 1 });
    let TolRun::Failed(why) = &m.tol.run else {
        panic!("{:?}", m.tol.run);
    };
    assert!(why.contains("protocol 1"), "{why}");
}

#[test]
fn exports_wait_for_a_result_and_the_band_csv_has_a_row_a_band_load() {
    use crate::core::tolerance::scene::{band_csv, sensitivity_scene, TolChart};
    let mut m = idle_page();
    assert!(
        send(&mut m, TolMsg::ExportCsv).tol.is_empty(),
        "no result yet"
    );
    let req = requested(&mut m);
    tol_worker(&mut m, FromWorker::Tolerance(small_answer(&req)));
    assert_eq!(send(&mut m, TolMsg::ExportCsv).tol, vec![TolFx::Csv]);
    let svg = TolMsg::ExportSvg(TolChart::Histogram);
    assert_eq!(send(&mut m, svg).tol, vec![TolFx::Svg(TolChart::Histogram)]);
    let s = m.tol.result.as_ref().unwrap();
    let csv = band_csv(s);
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(lines[0], "load_n,h05_um,h50_um,h95_um");
    assert_eq!(lines.len(), 1 + aeropad_tolerance::BAND_LOADS);
    assert!(lines[1].starts_with("150,"), "{}", lines[1]);
    let bars = sensitivity_scene(s, false, 1.0);
    assert_eq!(bars.rows.len(), 3);
    assert!(bars.rows.iter().any(|(k, _)| k == "k_m"));
}

#[test]
fn a_theme_change_redraws_the_result_charts() {
    use crate::core::msg::ChartMsg;
    let mut m = idle_page();
    let fx = update(&mut m, Msg::Chart(ChartMsg::Theme(true)));
    assert!(
        !fx.tol.contains(&TolFx::Charts),
        "no result, nothing to redraw"
    );
    let req = requested(&mut m);
    tol_worker(&mut m, FromWorker::Tolerance(small_answer(&req)));
    let fx = update(&mut m, Msg::Chart(ChartMsg::Theme(false)));
    assert!(fx.tol.contains(&TolFx::Charts));
}
