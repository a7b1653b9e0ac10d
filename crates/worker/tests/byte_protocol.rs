//! Since protocol version 12 every message crosses the worker boundary as one
//! byte array (postcard, `aeropad_worker::js::to_bytes`). Every kind of message the page
//! and the worker exchange round-trips through those bytes exactly, the model's
//! `kind`-tagged enums included (JSON-only forms would fail here), and bytes that are no
//! message are a typed error, not a panic.

use aeropad_model::design::DesignRequest;
use aeropad_model::design::MapSpec;
use aeropad_model::dynamics::{CriticalMass, Outcome};
use aeropad_model::params::Params;
use aeropad_model::presets::preset;
use aeropad_model::steady::{CurveNote, GapWindow};
use aeropad_worker::fitjob::FitRequest;
use aeropad_worker::js::{from_bytes, to_bytes, CodecError};
use aeropad_worker::lesson::LessonRequest;
use aeropad_worker::mapjob::{MapJob, MapTask};
use aeropad_worker::protocol::{
    FamilyMember, FieldRequest, FromWorker, LabRequest, SolveRequest, ToWorker, TuneTarget,
    PROTOCOL_VERSION,
};
use aeropad_worker::toljob::{TolAnswer, TolEvent, TolRequest, WireStudy};
use aeropad_worker::{handle, Config};

fn answer(msg: &ToWorker) -> FromWorker {
    handle(msg, Config::default(), &|| 0.0).expect("an answer")
}

/// `msg` after a trip through its bytes.
fn through_bytes<T>(msg: &T) -> T
where
    T: serde::Serialize + serde::de::DeserializeOwned,
{
    from_bytes(&to_bytes(msg).expect("encodes")).expect("decodes")
}

fn lab_request(id: u64) -> ToWorker {
    let mut req = SolveRequest::new(id, preset("fig11").expect("fig11").params);
    req.lab = Some(LabRequest {
        load_n: Some(120.0),
        ..LabRequest::default()
    });
    ToWorker::Solve(req)
}

/// Requests of every kind the page sends, each with its worker's answer.
fn conversation() -> Vec<(ToWorker, FromWorker)> {
    let fig10 = preset("fig10").expect("fig10");
    let mut family = SolveRequest::new(2, fig10.params);
    family.family = fig10.family.into_iter().map(FamilyMember::from).collect();
    family.tune = Some(TuneTarget::Km);
    let bad = SolveRequest::new(
        3,
        Params {
            xn: 1.0,
            ..Params::default()
        },
    );
    let requests = vec![
        ToWorker::Solve(SolveRequest::new(1, Params::default())),
        ToWorker::Solve(family),
        ToWorker::Solve(bad),
        lab_request(4),
        ToWorker::Field(FieldRequest {
            id: 5,
            params: Params::default(),
            p1: 0.4e6,
            h: 12e-6,
        }),
        ToWorker::Lesson(LessonRequest {
            id: 6,
            lesson: "overcompensation".into(),
            step: 2,
        }),
        ToWorker::Lesson(LessonRequest {
            id: 7,
            lesson: "no-such-lesson".into(),
            step: 1,
        }),
        map(MapTask::Cells {
            spec: MapSpec::new(4),
            cells: vec![(0, 0), (3, 2)],
        }),
        map(MapTask::Threshold {
            spec: MapSpec::new(4),
            rows: vec![0, 3],
        }),
        map(MapTask::Design(DesignRequest {
            load_min: 250.0,
            load_max: 150.0,
            tol: 0.2e-6,
        })),
        ToWorker::Fit(FitRequest {
            id: 10,
            params: Params::default(),
            data: b"load_n,h_um\n150,12.5\n200,12.0\n250,11.0\n".to_vec(),
            keys: vec!["km".into()],
            starts: 1,
        }),
        ToWorker::Tolerance(tolerance_request(11, 0.5e-6)),
        ToWorker::Tolerance(tolerance_request(12, -1.0)),
    ];
    requests
        .into_iter()
        .map(|r| {
            let a = answer(&r);
            (r, a)
        })
        .collect()
}

/// A small tolerance study (8 parts, no Sobol design) with spec `spec` \[m\].
fn tolerance_request(id: u64, spec: f64) -> TolRequest {
    let tolerances = ["km=5%", "xn=1"]
        .iter()
        .map(|t| aeropad_tolerance::Tolerance::parse(t).expect("a tolerance"))
        .collect();
    let mut study =
        aeropad_tolerance::Study::new(Params::default(), tolerances, (150.0, 250.0), spec);
    study.samples = 8;
    study.sobol = false;
    TolRequest {
        id,
        study: WireStudy::from_study(&study),
        robust: false,
    }
}

fn map(task: MapTask) -> ToWorker {
    ToWorker::Map(MapJob {
        job: 9,
        params: Params::default(),
        task,
    })
}

#[test]
fn every_request_and_answer_round_trips_through_its_bytes() {
    let talk = conversation();
    let kinds: Vec<&str> = talk.iter().map(|(_, a)| kind(a)).collect();
    for want in [
        "Done",
        "Failed",
        "Field",
        "Lesson",
        "Map",
        "Fit",
        "Tolerance",
    ] {
        assert!(kinds.contains(&want), "no {want} answer among {kinds:?}");
    }
    for (request, reply) in &talk {
        assert_eq!(&through_bytes(request), request);
        assert_eq!(&through_bytes(reply), reply, "answer to {request:?}");
    }
    let ready = FromWorker::Ready {
        protocol: PROTOCOL_VERSION,
    };
    assert_eq!(through_bytes(&ready), ready);
    let panicked = FromWorker::panicked("panicked at src/x.rs:1:1:\n\"quoted\" ✗");
    assert_eq!(through_bytes(&panicked), panicked);
    let progress = FromWorker::Tolerance(TolAnswer {
        id: 11,
        event: TolEvent::Progress { done: 1, total: 8 },
    });
    assert_eq!(through_bytes(&progress), progress);
}

#[test]
fn a_tolerance_study_is_answered_with_its_summary_and_a_bad_one_names_the_field() {
    let talk = conversation();
    let answer = |id: u64| {
        talk.iter()
            .find_map(|(_, a)| match a {
                FromWorker::Tolerance(t) if t.id == id => Some(t.event.clone()),
                _ => None,
            })
            .expect("an answer")
    };
    let TolEvent::Done(s) = answer(11) else {
        panic!("expected the summary");
    };
    assert_eq!(s.parts, 8);
    assert!((0.0..=1.0).contains(&s.yield_share));
    assert!(s.yield_ci95[0] <= s.yield_share && s.yield_share <= s.yield_ci95[1]);
    assert!(matches!(answer(12), TolEvent::Failed { field, .. } if field == "spec"));
}

fn kind(a: &FromWorker) -> &'static str {
    match a {
        FromWorker::Ready { .. } => "Ready",
        FromWorker::Done { .. } => "Done",
        FromWorker::Field { .. } => "Field",
        FromWorker::Failed { .. } => "Failed",
        FromWorker::Lesson { .. } => "Lesson",
        FromWorker::Map(_) => "Map",
        FromWorker::Fit(_) => "Fit",
        FromWorker::Panicked { .. } => "Panicked",
        FromWorker::Tolerance(_) => "Tolerance",
    }
}

#[test]
fn every_variant_of_the_kind_tagged_enums_crosses_the_bytes() {
    let FromWorker::Done { id, mut curves } = answer(&lab_request(8)) else {
        panic!("expected Done");
    };
    let window = GapWindow {
        h_min: 1e-6,
        h_max: 30e-6,
    };
    let notes = [
        CurveNote::ValveNeverRegulates {
            p1_b: 6e5,
            ps: 5.25e5,
        },
        CurveNote::BypassOffCurve {
            p1_b: 1.2e5,
            pa: 1.01325e5,
        },
        CurveNote::WindowMoved {
            window,
            requested: GapWindow {
                h_min: 0.5e-6,
                h_max: 40e-6,
            },
        },
        CurveNote::PadNeverLifts,
    ];
    let outcomes = [
        Outcome::Settled,
        Outcome::TimeUp,
        Outcome::Touchdown { t: 0.0125 },
        Outcome::LiftOff { t: 0.03 },
    ];
    let critical = [
        CriticalMass::Crossing {
            mass_kg: 2.5,
            frequency_hz: 180.0,
            stable_below: true,
        },
        CriticalMass::StableForAll {
            lo_kg: 0.01,
            hi_kg: 100.0,
        },
        CriticalMass::UnstableForAll {
            lo_kg: 0.01,
            hi_kg: 100.0,
        },
    ];
    for k in 0..4 {
        curves.primary.note = Some(notes[k]);
        let lab = curves.lab.as_mut().expect("the lab");
        lab.transient.as_mut().expect("a run").outcome = outcomes[k];
        lab.stability.as_mut().expect("stability").critical_mass = critical[k % 3];
        let done = FromWorker::Done {
            id,
            curves: curves.clone(),
        };
        assert_eq!(through_bytes(&done), done, "variant set {k}");
    }
}

#[test]
fn bytes_that_are_no_message_are_a_typed_error() {
    let good = to_bytes(&answer(&lab_request(10))).expect("encodes");
    let cut = &good[..good.len() / 2];
    assert!(matches!(
        from_bytes::<FromWorker>(cut),
        Err(CodecError::Postcard(_))
    ));
    let mut longer = good.clone();
    longer.push(0);
    assert!(
        from_bytes::<FromWorker>(&longer).is_err(),
        "a byte left over"
    );
    assert!(from_bytes::<FromWorker>(&[]).is_err());
    assert!(
        from_bytes::<FromWorker>(&[200, 7, 7]).is_err(),
        "no variant 200"
    );
    let e = from_bytes::<ToWorker>(&[]).expect_err("empty");
    assert!(e.to_string().starts_with("protocol message: "), "{e}");
}

#[test]
fn ready_reads_the_same_in_every_protocol_version() {
    // Ready is variant 0 with one varint: a page of another version still reads it and
    // can name both versions (update/worker.rs) instead of failing to decode.
    let ready = FromWorker::Ready { protocol: 12 };
    assert_eq!(to_bytes(&ready).expect("encodes"), [0, 12]);
    let other: FromWorker = from_bytes(&[0, 99]).expect("another version's Ready");
    assert_eq!(other, FromWorker::Ready { protocol: 99 });
}
