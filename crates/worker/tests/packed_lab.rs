//! The lab's step response crosses the worker boundary with its samples packed
//! (one byte block of 10 `f64` a sample, protocol version 10). Native round trips
//! through serde_json, which sees the block as an array of bytes (the byte
//! protocol's own round trips: byte_protocol.rs).

use aeropad_model::dynamics::Transient;
use aeropad_model::presets::preset;
use aeropad_worker::packed::transient::{pack, unpack, SAMPLE_BYTES};
use aeropad_worker::packed::{lab, PackError};
use aeropad_worker::protocol::{FromWorker, LabRequest, SolveRequest, ToWorker, WorkerError};
use aeropad_worker::{handle, Config};
use serde::{Deserialize, Serialize};

/// The fig11 answer with its lab at 120 N (a step response of ~600 samples).
fn lab_answer() -> FromWorker {
    let mut req = SolveRequest::new(3, preset("fig11").expect("fig11").params);
    req.lab = Some(LabRequest {
        load_n: Some(120.0),
        ..LabRequest::default()
    });
    handle(&ToWorker::Solve(req), Config::default(), &|| 0.0).expect("an answer")
}

#[test]
fn a_lab_answer_round_trips_with_its_samples_packed_and_bit_exact() {
    let answer = lab_answer();
    let FromWorker::Done { curves, .. } = &answer else {
        panic!("expected Done, got {answer:?}");
    };
    let lab = curves.lab.as_ref().expect("the lab");
    let run = lab.transient.as_ref().expect("a step response");
    assert!(run.samples.len() > 100, "{} samples", run.samples.len());
    let json = serde_json::to_value(&answer).expect("serialises");
    let block = &json["Done"]["curves"]["lab"]["transient"]["Ok"]["samples"];
    let bytes = block.as_array().expect("the samples are one block");
    assert_eq!(bytes.len(), run.samples.len() * SAMPLE_BYTES);
    let back: FromWorker = serde_json::from_value(json).expect("deserialises");
    assert_eq!(back, answer);
}

/// A struct with the lab's field, to send a transient alone.
#[derive(Debug, PartialEq, Serialize, Deserialize)]
struct Field {
    #[serde(with = "aeropad_worker::packed::transient")]
    t: Result<Transient, WorkerError>,
}

#[test]
fn a_refused_step_response_crosses_as_its_error() {
    let f = Field {
        t: Err(WorkerError::protocol("no step response")),
    };
    let json = serde_json::to_value(&f).expect("serialises");
    assert!(json["t"]["Err"].is_object(), "{json}");
    let back: Field = serde_json::from_value(json).expect("deserialises");
    assert_eq!(back, f);
}

#[test]
fn malformed_sample_blocks_are_typed_errors() {
    let FromWorker::Done { curves, .. } = lab_answer() else {
        panic!("expected Done")
    };
    let run = curves.lab.expect("lab").transient.expect("run");
    let block = pack(&run.samples[..2]);
    assert_eq!(unpack(&block).expect("unpacks"), run.samples[..2].to_vec());
    assert_eq!(
        unpack(&block[..SAMPLE_BYTES + 3]),
        Err(PackError::SampleLength(SAMPLE_BYTES + 3))
    );
    let json = serde_json::json!({ "t": { "Ok": { "samples": [1, 2, 3], "outcome": "Settled",
        "stats": run.stats, "last": run.last } } });
    let err = serde_json::from_value::<Field>(json).expect_err("refused");
    assert!(err.to_string().contains("samples"), "{err}");
}

#[test]
fn the_labs_stability_flags_and_sweep_cross_as_blocks() {
    // Protocol 11: one byte a curve point, 5 f64 a frequency (`packed::lab`).
    let answer = lab_answer();
    let FromWorker::Done { curves, .. } = &answer else {
        panic!("expected Done, got {answer:?}");
    };
    let lab = curves.lab.as_ref().expect("the lab");
    let flags = lab.along.as_ref().expect("stability along the curve");
    assert_eq!(flags.len(), curves.primary.points.len());
    assert!(flags.contains(&true), "some point is stable");
    let sweep = lab.dynamic_stiffness.as_ref().expect("asked").as_ref();
    let sweep = sweep.expect("a sweep");
    assert!(
        sweep.points.len() > 20,
        "{} frequencies",
        sweep.points.len()
    );
    let json = serde_json::to_value(&answer).expect("serialises");
    let wire = &json["Done"]["curves"]["lab"];
    let bytes = |v: &serde_json::Value| v.as_array().expect("one block").len();
    assert_eq!(bytes(&wire["along"]["Ok"]), flags.len());
    let points = &wire["dynamic_stiffness"]["Ok"]["points"];
    assert_eq!(bytes(points), sweep.points.len() * lab::POINT_BYTES);
    let back: FromWorker = serde_json::from_value(json).expect("deserialises");
    assert_eq!(back, answer, "bit for bit");
}

#[test]
fn malformed_flag_and_sweep_blocks_are_typed_errors() {
    assert_eq!(lab::unpack_flags(&[0, 1, 1]), Ok(vec![false, true, true]));
    assert_eq!(
        lab::unpack_flags(&[0, 2]),
        Err(PackError::Flag { index: 1, code: 2 })
    );
    let FromWorker::Done { curves, .. } = lab_answer() else {
        panic!("expected Done")
    };
    let sweep = curves.lab.expect("lab").dynamic_stiffness.expect("asked");
    let points = sweep.expect("a sweep").points;
    let block = lab::pack_sweep(&points[..2]);
    assert_eq!(lab::unpack_sweep(&block), Ok(points[..2].to_vec()));
    assert_eq!(
        lab::unpack_sweep(&block[..lab::POINT_BYTES + 1]),
        Err(PackError::SweepLength(lab::POINT_BYTES + 1))
    );
}
