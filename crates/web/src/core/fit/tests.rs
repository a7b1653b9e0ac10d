//! The Measurements panel without a browser: files parsed into the model, the fit
//! worker's conversation, the result applied to the parameters.

use crate::core::effects::{Effects, Render};
use crate::core::fit::{FitFx, FitMsg, DEFAULT_KEYS, STARTS};
use crate::core::model::Model;
use crate::core::msg::Msg;
use crate::core::update::tests::{from_worker, key_index, only_solve, started};
use crate::core::update::update;
use aeropad_model::params::KEYS;
use aeropad_worker::fitjob::{self, FitEvent, FitRequest};
use aeropad_worker::protocol::{FromWorker, ToWorker, PROTOCOL_VERSION};
use aeropad_worker::{handle, Config};

fn rig(name: &str) -> Vec<u8> {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../tests/data")
        .join(name);
    std::fs::read(path).expect("rig data")
}

fn load(m: &mut Model, name: &str, bytes: Vec<u8>) -> Effects {
    update(
        m,
        Msg::Fit(FitMsg::File {
            name: name.into(),
            bytes,
        }),
    )
}

/// A started page whose first curves have been drawn (nothing in flight).
fn idle_page() -> Model {
    let (mut m, req) = started();
    let clock = || 0.0;
    let answer = handle(&ToWorker::Solve(req), Config::default(), &clock).unwrap();
    from_worker(&mut m, answer);
    assert!(!m.busy(), "the first answer leaves the page idle");
    m
}

fn fit_worker(m: &mut Model, msg: FromWorker) -> Effects {
    let gen = m.fit.worker.gen;
    update(
        m,
        Msg::Fit(FitMsg::Worker {
            gen,
            msg: Box::new(msg),
        }),
    )
}

fn posted(fx: &Effects) -> Vec<FitRequest> {
    fx.fit
        .iter()
        .filter_map(|e| match e {
            FitFx::Post(r) => Some((**r).clone()),
            _ => None,
        })
        .collect()
}

fn ready() -> FromWorker {
    FromWorker::Ready {
        protocol: PROTOCOL_VERSION,
    }
}

/// Load the gap-and-flow rig data, run the fit, let the fit worker start: the request.
fn fit_requested(m: &mut Model) -> FitRequest {
    load(m, "rig.csv", rig("rig_gap_flow.csv"));
    let fx = update(m, Msg::Fit(FitMsg::Run));
    assert!(fx.fit.contains(&FitFx::Spawn { gen: 1 }), "{:?}", fx.fit);
    assert!(posted(&fx).is_empty(), "nothing is posted before Ready");
    let fx = fit_worker(m, ready());
    let reqs = posted(&fx);
    assert_eq!(reqs.len(), 1);
    reqs[0].clone()
}

#[test]
fn a_parsed_file_becomes_the_points_the_charts_draw() {
    let mut m = idle_page();
    let seq = m.render_seq;
    let fx = load(&mut m, "rig.csv", rig("rig_gap_flow.csv"));
    assert!(fx.draw.steady, "the charts are redrawn with the points");
    // A redraw the page counts (`data-render-seq`), so a test can wait for it.
    assert_eq!(m.render_seq, seq + 1);
    assert!(fx.fit.contains(&FitFx::Panel));
    let points = m.fit.points();
    assert_eq!(points.len(), 16, "one point a data row of the file");
    assert!(points
        .iter()
        .all(|p| p.flow_nl_min.is_some() && p.p1_mpa.is_none()));
    // The first data row of tests/data/rig_gap_flow.csv.
    assert_eq!(points[0].load_n, 8.63138921702666);
    assert_eq!(points[0].h_um, 29.800496830823988);
    crate::core::charts::dress::dress_scene(&mut m, 1.0);
    assert_eq!(m.scene.as_ref().unwrap().measured.len(), 16);
}

#[test]
fn a_bad_file_names_its_row_and_column_and_the_data_in_use_stay() {
    let mut m = idle_page();
    load(&mut m, "good.csv", rig("rig_gap_only.csv"));
    let fx = load(&mut m, "bad.csv", b"load_n,h_um\n10,20\n20,abc\n".to_vec());
    assert!(fx.fit.contains(&FitFx::Panel));
    assert!(
        !fx.draw.steady,
        "nothing to redraw: the points are unchanged"
    );
    let alert = m.fit.alert.clone().expect("an alert");
    assert!(
        alert.contains("row 2") && alert.contains("`h_um`"),
        "{alert}"
    );
    assert!(alert.starts_with("bad.csv: "), "{alert}");
    assert_eq!(m.fit.loaded.as_ref().unwrap().name, "good.csv");
    assert_eq!(m.fit.points().len(), 16);
    // A good file clears the alert.
    load(&mut m, "good.csv", rig("rig_gap_only.csv"));
    assert_eq!(m.fit.alert, None);
}

#[test]
fn a_file_too_large_is_refused_unread() {
    let mut m = idle_page();
    update(
        &mut m,
        Msg::Fit(FitMsg::FileTooLarge {
            name: "huge.csv".into(),
            size: 100_000_000,
        }),
    );
    let alert = m.fit.alert.clone().unwrap();
    assert!(
        alert.contains("100000000 bytes") && alert.contains("10 MB"),
        "{alert}"
    );
    assert!(m.fit.loaded.is_none());
}

#[test]
fn the_fit_goes_to_a_worker_of_its_own_with_the_checked_keys() {
    let mut m = idle_page();
    let fx_before = m.worker_gen;
    let req = fit_requested(&mut m);
    assert_eq!(m.worker_gen, fx_before, "the model worker is left alone");
    assert_eq!(req.keys, DEFAULT_KEYS);
    assert_eq!(req.starts, STARTS);
    assert_eq!(req.params, m.state.params);
    assert_eq!(req.data, rig("rig_gap_flow.csv"));
}

#[test]
fn progress_shows_only_once_the_fit_has_run_a_while() {
    let mut m = idle_page();
    let req = fit_requested(&mut m);
    let progress = |done| {
        FromWorker::Fit(fitjob::FitAnswer {
            id: req.id,
            event: FitEvent::Progress {
                done,
                total: STARTS,
            },
        })
    };
    let fx = fit_worker(&mut m, progress(1));
    assert!(fx.fit.is_empty(), "no progress shown in the first 0.3 s");
    let fx = update(&mut m, Msg::Fit(FitMsg::SlowDue { id: req.id }));
    assert!(fx.fit.contains(&FitFx::Panel));
    let fx = fit_worker(&mut m, progress(2));
    assert!(fx.fit.contains(&FitFx::Panel));
    let running = m.fit.running.unwrap();
    assert!(running.slow);
    assert_eq!(
        super::text::progress_line(&running),
        "Fitting… 2 of 8 starts done"
    );
}

#[test]
fn the_result_applied_moves_the_parameters_and_asks_for_their_curves() {
    let mut m = idle_page();
    let mut req = fit_requested(&mut m);
    req.starts = 2; // the fit crate's own tests cover the search; two starts suffice here
    let answer = fitjob::run(&req, &|| 0.0, &mut |_| {});
    let fx = fit_worker(&mut m, FromWorker::Fit(answer));
    assert!(fx.fit.contains(&FitFx::Residuals));
    let result = m.fit.result.clone().expect("a result");
    assert!(m.fit.running.is_none());
    let fx = update(&mut m, Msg::Fit(FitMsg::Apply));
    assert!(fx.render.contains(&Render::Controls { typing: None }));
    let sent = only_solve(&fx);
    for v in &result.fitted {
        let k = &KEYS[key_index(&v.key)];
        let applied = k.display(&m.state.params);
        assert_eq!(applied, super::text::rounded(v.value, v.ci95), "{}", v.key);
        assert!(
            (applied - v.value).abs() <= 0.01 * v.value.abs(),
            "{}",
            v.key
        );
        assert_eq!(k.display(&sent.params), applied, "the curves follow");
    }
}

#[test]
fn cancel_terminates_the_fit_worker_and_the_next_fit_starts_another() {
    let mut m = idle_page();
    let req = fit_requested(&mut m);
    let fx = update(&mut m, Msg::Fit(FitMsg::Cancel));
    assert!(fx.fit.contains(&FitFx::Terminate));
    assert!(m.fit.running.is_none());
    // The terminated worker's late answer is ignored.
    let late = FromWorker::Fit(fitjob::FitAnswer {
        id: req.id,
        event: FitEvent::Failed("late".into()),
    });
    let old_gen = m.fit.worker.gen;
    let fx = update(
        &mut m,
        Msg::Fit(FitMsg::Worker {
            gen: old_gen,
            msg: Box::new(late),
        }),
    );
    assert!(m.fit.result.is_none() && fx.render.is_empty());
    let fx = update(&mut m, Msg::Fit(FitMsg::Run));
    assert!(fx.fit.contains(&FitFx::Spawn { gen: 2 }), "{:?}", fx.fit);
}

#[test]
fn a_fit_needs_data_and_at_least_one_checked_key() {
    let mut m = idle_page();
    let fx = update(&mut m, Msg::Fit(FitMsg::Run));
    assert!(!fx.fit.iter().any(|e| matches!(e, FitFx::Spawn { .. })));
    assert!(m
        .fit
        .failure
        .as_deref()
        .unwrap()
        .contains("measurement file"));
    load(&mut m, "rig.csv", rig("rig_gap_only.csv"));
    for k in DEFAULT_KEYS {
        update(
            &mut m,
            Msg::Fit(FitMsg::Key {
                key: key_index(k),
                on: false,
            }),
        );
    }
    assert!(m.fit.keys.is_empty());
    let fx = update(&mut m, Msg::Fit(FitMsg::Run));
    assert!(!fx.fit.iter().any(|e| matches!(e, FitFx::Spawn { .. })));
    update(
        &mut m,
        Msg::Fit(FitMsg::Key {
            key: key_index("xn"),
            on: true,
        }),
    );
    update(
        &mut m,
        Msg::Fit(FitMsg::Key {
            key: key_index("km"),
            on: true,
        }),
    );
    assert_eq!(
        m.fit.keys,
        vec![key_index("km"), key_index("xn")],
        "kept in key-table order"
    );
}

#[test]
fn a_lost_fit_worker_ends_the_fit_with_the_reason() {
    let mut m = idle_page();
    fit_requested(&mut m);
    let gen = m.fit.worker.gen;
    update(
        &mut m,
        Msg::Fit(FitMsg::Lost {
            gen,
            why: "an error".into(),
        }),
    );
    assert!(m.fit.running.is_none());
    assert!(m.fit.failure.as_deref().unwrap().contains("an error"));
    let fx = update(&mut m, Msg::Fit(FitMsg::Run));
    assert!(fx.fit.contains(&FitFx::Spawn { gen: gen + 1 }));
}
