//! The worker protocol in a real browser worker (wasm-bindgen-test in headless
//! chromium): every message survives a round trip through its `Uint8Array` (protocol
//! version 12), a Solve request
//! is answered with curves, a bad parameter with a Failed naming the key, and test
//! faults are refused unless the worker was started for them.
//!
//! Run: `CHROMEDRIVER=/usr/bin/chromedriver cargo test --target wasm32-unknown-unknown -p aeropad-worker`.
#![cfg(target_arch = "wasm32")]

use aeropad_model::params::Params;
use aeropad_model::presets::preset;
use aeropad_model::steady::{CurveOptions, CurvePoint, SteadyCurve, Zone};
use aeropad_worker::compute::Config;
use aeropad_worker::js::{from_js, to_js};
use aeropad_worker::protocol::{
    Curves, ErrorKind, FamilyMember, Fault, FieldRequest, FromWorker, LabRequest, MemberCurve,
    Predicted, SolveRequest, Timings, ToWorker, TuneTarget, WorkerError, MAX_PANIC_MESSAGE,
    PROTOCOL_VERSION, TEST_FAULTS_WORKER_NAME,
};
use wasm_bindgen::JsValue;
use wasm_bindgen_test::*;

wasm_bindgen_test_configure!(run_in_dedicated_worker);

fn clock() -> f64 {
    js_sys::Date::now()
}

/// The worker's answer as a normal (fault-refusing) worker gives it.
fn handle_js(value: JsValue, clock: &dyn Fn() -> f64) -> JsValue {
    aeropad_worker::js::handle_js(value, Config::default(), clock).expect("an answer")
}

fn round_trip<T>(msg: &T) -> T
where
    T: serde::Serialize + serde::de::DeserializeOwned,
{
    from_js(to_js(msg).expect("serialises")).expect("deserialises")
}

mod common;

fn point(stiffness: f64, fold: bool) -> CurvePoint {
    common::point(stiffness, fold, Zone::Regulation)
}

#[wasm_bindgen_test]
fn every_message_round_trips() {
    let params = Params {
        km: 2.5e5,
        xn: -25e-6,
        ..Params::default()
    };
    let solve = ToWorker::Solve(SolveRequest {
        id: 9_007_199_254_740_991, // 2^53 − 1: the largest id a JS number holds exactly
        params,
        family: vec![FamilyMember {
            label: "x_n = -30 µm, \"quoted\"".into(),
            params: Params::default(),
        }],
        passive: false,
        options: CurveOptions {
            h_min: 1e-6,
            h_max: 30e-6,
            min_points: 50,
            max_points: 500,
        },
        lab: Some(LabRequest {
            load_n: Some(120.0),
            ..LabRequest::default()
        }),
        tune: Some(TuneTarget::Xn),
        film: aeropad_model::film2d::Film::Reynolds,
    });
    assert_eq!(round_trip(&solve), solve);

    let ready = FromWorker::Ready {
        protocol: PROTOCOL_VERSION,
    };
    assert_eq!(round_trip(&ready), ready);

    // ±∞ stiffness at folds must survive (JSON could not carry it).
    let curve = SteadyCurve {
        points: vec![
            point(-3.0e6, false),
            point(f64::INFINITY, true),
            point(f64::NEG_INFINITY, true),
        ],
        b: Some(0),
        c: None,
        folds: vec![1, 2],
        ..SteadyCurve::default()
    };
    let done = FromWorker::Done {
        id: 42,
        curves: Curves {
            primary: curve.clone(),
            family: vec![MemberCurve {
                label: "fig".into(),
                primary: true,
                curve: curve.clone(),
            }],
            passive: None,
            lab: None,
            tuned: None,
            timings: Timings {
                total_ms: 3.5,
                primary_ms: 2.0,
                family_ms: 0.25,
                passive_ms: 1.25,
                lab_ms: 0.0,
            },
            lumped: None,
        },
    };
    let back = round_trip(&done);
    assert_eq!(back, done);
    let FromWorker::Done { curves, .. } = back else {
        unreachable!()
    };
    assert_eq!(curves.primary.points[1].stiffness, f64::INFINITY);
    assert_eq!(curves.primary.points[2].stiffness, f64::NEG_INFINITY);

    let field = ToWorker::Field(FieldRequest {
        id: 3,
        params: Params::default(),
        p1: 0.45e6,
        h: 12e-6,
    });
    assert_eq!(round_trip(&field), field);
    let solved = aeropad_model::film2d::FieldSolution {
        p1: 0.45e6,
        h: 12e-6,
        cell: 0.25e-3,
        nodes: (2, 2),
        origin: (0.0, 0.0),
        p: vec![4.0e5, 3.0e5, 2.0e5, 1.0e5],
        flow: 2.5e-5,
        edge_outflow: 2.5e-5,
        g2_short: 6.0e-6,
        g2_long: 6.5e-6,
        load: 210.5,
        p2_short: 4.1e5,
        p2_long: 4.0e5,
        p0_mean: 3.5e5,
        l_2d: 0.8,
        l_paper: 0.75,
    };
    for result in [
        Ok(solved),
        Err(WorkerError {
            kind: ErrorKind::Param,
            key: Some("n".into()),
            member: None,
            message: "n = 6: the 2-D film places exactly 4 orifices".into(),
        }),
    ] {
        let answer = FromWorker::Field {
            id: 3,
            result,
            ms: 12.5,
        };
        assert_eq!(round_trip(&answer), answer);
    }

    for fault in [Fault::Panic, Fault::Hang { ms: 4_000_000_000 }] {
        let msg = ToWorker::Fault(fault);
        assert_eq!(round_trip(&msg), msg);
    }
    let panicked = FromWorker::panicked("panicked at src/x.rs:1:1:\n\"quoted\" ✗");
    assert_eq!(round_trip(&panicked), panicked);

    for id in [Some(5), None] {
        let failed = FromWorker::Failed {
            id,
            error: WorkerError {
                kind: ErrorKind::Param,
                key: Some("km".into()),
                member: Some("m".into()),
                message: "`km` = -1 N/m is outside the allowed range".into(),
            },
        };
        assert_eq!(round_trip(&failed), failed);
    }
}

#[wasm_bindgen_test]
fn the_fit_and_tolerance_messages_round_trip() {
    let fit = ToWorker::Fit(aeropad_worker::fitjob::FitRequest {
        id: 6,
        params: Params::default(),
        data: b"load_n,h_um\n150,12.5\n".to_vec(),
        keys: vec!["km".into()],
        starts: 2,
    });
    assert_eq!(round_trip(&fit), fit);
    let fitted = FromWorker::Fit(aeropad_worker::fitjob::FitAnswer {
        id: 6,
        event: aeropad_worker::fitjob::FitEvent::Progress { done: 1, total: 2 },
    });
    assert_eq!(round_trip(&fitted), fitted);
    let tolerances = ["km=5%", "xn=1"]
        .iter()
        .map(|t| aeropad_tolerance::Tolerance::parse(t).unwrap())
        .collect();
    let study = aeropad_tolerance::Study::new(Params::default(), tolerances, (150.0, 250.0), 5e-7);
    let tol = ToWorker::Tolerance(aeropad_worker::toljob::TolRequest {
        id: 7,
        study: aeropad_worker::toljob::WireStudy::from_study(&study),
        robust: true,
    });
    assert_eq!(round_trip(&tol), tol);
    let failed = FromWorker::Tolerance(aeropad_worker::toljob::TolAnswer {
        id: 7,
        event: aeropad_worker::toljob::TolEvent::Failed {
            field: "spec".into(),
            message: "`spec` must be a positive gap spread (got -1 µm)".into(),
        },
    });
    assert_eq!(round_trip(&failed), failed);
}

#[wasm_bindgen_test]
fn solve_request_yields_done_with_curves() {
    let req = ToWorker::Solve(SolveRequest::new(11, Params::default()));
    let answer: FromWorker = from_js(handle_js(to_js(&req).unwrap(), &clock)).expect("an answer");
    let FromWorker::Done { id, curves } = answer else {
        panic!("expected Done, got {answer:?}")
    };
    assert_eq!(id, 11);
    assert!(
        curves.primary.points.len() >= 400,
        "{} points",
        curves.primary.points.len()
    );
    assert!(curves.primary.b.is_some(), "default curve has a point B");
    assert!(curves
        .primary
        .points
        .iter()
        .all(|p| p.h > 0.0 && p.load.is_finite()));
    assert_eq!(curves.passive.as_ref().map(|c| c.points.len()), Some(400));
    assert!(curves.timings.total_ms >= 0.0);
}

#[wasm_bindgen_test]
fn family_preset_yields_every_member() {
    let p = preset("fig10").expect("fig10");
    let mut req = SolveRequest::new(12, p.params);
    req.family = p.family.iter().cloned().map(FamilyMember::from).collect();
    let answer: FromWorker =
        from_js(handle_js(to_js(&ToWorker::Solve(req)).unwrap(), &clock)).unwrap();
    let FromWorker::Done { curves, .. } = answer else {
        panic!("expected Done, got {answer:?}")
    };
    assert_eq!(curves.family.len(), 3);
    assert_eq!(curves.family.iter().filter(|m| m.primary).count(), 1);
}

#[wasm_bindgen_test]
fn bad_parameter_yields_failed_naming_the_key() {
    // 1 m: far outside ±200 µm.
    let params = Params {
        xn: 1.0,
        ..Params::default()
    };
    let req = ToWorker::Solve(SolveRequest::new(13, params));
    let answer: FromWorker = from_js(handle_js(to_js(&req).unwrap(), &clock)).unwrap();
    // The failure crosses to JavaScript and back whole: the native answer, field for field
    // (compute.rs's own tests check what the native answer says).
    let native = aeropad_worker::handle(&req, Config::default(), &clock).expect("an answer");
    assert!(
        matches!(&answer, FromWorker::Failed { id: Some(13), error } if error.key.as_deref() == Some("xn")),
        "{answer:?}"
    );
    assert_eq!(answer, native);
}

#[wasm_bindgen_test]
fn garbage_message_yields_failed_without_id() {
    for garbage in [
        JsValue::from_str("hello"),
        JsValue::NULL,
        js_sys::Object::new().into(),
        js_sys::Uint8Array::from(&[200u8, 1, 2][..]).into(),
        js_sys::Uint8Array::new_with_length(0).into(),
    ] {
        let answer: FromWorker = from_js(handle_js(garbage, &clock)).unwrap();
        let FromWorker::Failed { id, error } = answer else {
            panic!("expected Failed, got {answer:?}")
        };
        assert_eq!(id, None);
        assert_eq!(error.kind, ErrorKind::Protocol);
    }
}

#[wasm_bindgen_test]
fn test_faults_are_refused_by_a_normal_worker() {
    for fault in [Fault::Panic, Fault::Hang { ms: 60_000 }] {
        let answer: FromWorker =
            from_js(handle_js(to_js(&ToWorker::Fault(fault)).unwrap(), &clock)).unwrap();
        let FromWorker::Failed { id, error } = answer else {
            panic!("expected Failed, got {answer:?}")
        };
        assert_eq!(id, None);
        assert_eq!(error.kind, ErrorKind::Protocol);
        assert!(
            error.message.contains(TEST_FAULTS_WORKER_NAME),
            "{}",
            error.message
        );
    }
}

#[wasm_bindgen_test]
fn a_test_hang_blocks_for_its_time_and_answers_nothing() {
    let on = Config::from_worker_name(TEST_FAULTS_WORKER_NAME);
    let msg = to_js(&ToWorker::Fault(Fault::Hang { ms: 30 })).unwrap();
    let t0 = js_sys::Date::now();
    assert!(aeropad_worker::js::handle_js(msg, on, &clock).is_none());
    let took = js_sys::Date::now() - t0;
    assert!((30.0..5_000.0).contains(&took), "hang took {took} ms");
    // The worker still answers afterwards.
    let req = to_js(&ToWorker::Solve(SolveRequest::new(14, Params::default()))).unwrap();
    let answer: FromWorker =
        from_js(aeropad_worker::js::handle_js(req, on, &clock).expect("a Solve is answered"))
            .unwrap();
    assert!(
        matches!(answer, FromWorker::Done { id: 14, .. }),
        "{answer:?}"
    );
}

#[wasm_bindgen_test]
fn a_long_panic_message_is_cut() {
    let FromWorker::Panicked { message } = FromWorker::panicked(&"é".repeat(2 * MAX_PANIC_MESSAGE))
    else {
        unreachable!()
    };
    assert_eq!(message.chars().count(), MAX_PANIC_MESSAGE);
    assert!(message.ends_with('…'));
    let FromWorker::Panicked { message } = FromWorker::panicked("short") else {
        unreachable!()
    };
    assert_eq!(message, "short");
}

#[wasm_bindgen_test]
fn a_lab_request_survives_the_js_boundary() {
    let p = preset("fig11").expect("fig11");
    let mut req = SolveRequest::new(15, p.params);
    req.lab = Some(LabRequest {
        load_n: Some(120.0),
        ..LabRequest::default()
    });
    let answer: FromWorker =
        from_js(handle_js(to_js(&ToWorker::Solve(req)).unwrap(), &clock)).unwrap();
    let FromWorker::Done { curves, .. } = answer else {
        panic!("expected Done, got {answer:?}")
    };
    // The whole answer, lab included (Result fields, the transient), round-trips exactly.
    let done = FromWorker::Done {
        id: 15,
        curves: curves.clone(),
    };
    assert_eq!(round_trip(&done), done);
    let lab = curves.lab.expect("lab requested");
    assert!((lab.operating.load - 120.0).abs() < 1e-6 * 120.0);
    let run = lab.transient.expect("a step response");
    assert!(run.samples.len() > 100);
    let Predicted::Steady(next) = lab.prediction else {
        panic!("100 N is carried on fig11")
    };
    assert!((next.load - 100.0).abs() < 1e-3);
    let along = lab.along.expect("stability flags");
    assert_eq!(along.len(), curves.primary.points.len());
}

#[wasm_bindgen_test]
fn an_answer_crosses_as_one_transferred_byte_array() {
    use js_sys::Uint8Array;
    use wasm_bindgen::JsCast;
    let request = lab_request(16);
    let encoded = handle_js(to_js(&request).unwrap(), &clock);
    let bytes: Uint8Array = encoded.clone().dyn_into().expect("one byte array");
    // The same bytes as the native encoding of the native answer.
    let native = aeropad_worker::handle(&request, Config::default(), &|| 0.0).expect("answer");
    let FromWorker::Done { curves, .. } = from_js::<FromWorker>(encoded.clone()).unwrap() else {
        panic!("expected Done")
    };
    let FromWorker::Done {
        curves: mut want,
        id,
    } = native
    else {
        panic!("expected Done")
    };
    want.timings = curves.timings; // the clocks differ
    let want = aeropad_worker::js::to_bytes(&FromWorker::Done { id, curves: want }).unwrap();
    assert_eq!(bytes.to_vec(), want);
    // Its buffer is moved, not copied: the transfer list holds it and nothing else.
    let list = aeropad_worker::js::transferables(&encoded);
    assert_eq!(list.length(), 1);
    assert_eq!(list.get(0), JsValue::from(bytes.buffer()));
    assert_eq!(
        aeropad_worker::js::transferables(&JsValue::NULL).length(),
        0
    );
}

fn lab_request(id: u64) -> ToWorker {
    let p = preset("fig11").expect("fig11");
    let mut req = SolveRequest::new(id, p.params);
    req.passive = false;
    req.lab = Some(LabRequest {
        load_n: Some(120.0),
        ..LabRequest::default()
    });
    ToWorker::Solve(req)
}
