//! Curves cross the worker boundary packed (one byte block of `f64` per curve,
//! protocol version 7; 13 numbers a point since version 8). Native round trips through serde_json, which sees the block as an
//! array of bytes (the byte protocol's own round trips: byte_protocol.rs).

use aeropad_model::params::Params;
use aeropad_model::steady::{CurvePoint, Zone};
use aeropad_worker::packed::{pack, unpack, PackError, FIELDS, POINT_BYTES};
use aeropad_worker::protocol::{FromWorker, SolveRequest, ToWorker};
use aeropad_worker::{handle, Config};

mod common;

fn answer_to(req: SolveRequest) -> FromWorker {
    handle(&ToWorker::Solve(req), Config::default(), &|| 0.0).expect("an answer")
}

fn fold_point(stiffness: f64) -> CurvePoint {
    common::point(stiffness, true, Zone::Saturation)
}

#[test]
fn traced_answer_round_trips_packed_and_bit_exact() {
    let answer = answer_to(SolveRequest::new(7, Params::default()));
    let FromWorker::Done { curves, .. } = &answer else {
        panic!("expected Done, got {answer:?}");
    };
    let n = curves.primary.points.len();
    assert!(n > 100, "a real curve: {n} points");
    let json = serde_json::to_value(&answer).expect("serialises");
    let points = &json["Done"]["curves"]["primary"]["points"];
    let bytes = points.as_array().expect("the points are one block");
    assert_eq!(bytes.len(), n * POINT_BYTES, "one packed row per point");
    assert!(json["Done"]["curves"]["passive"]["points"].is_array());
    let back: FromWorker = serde_json::from_value(json).expect("deserialises");
    assert_eq!(back, answer);
}

#[test]
fn infinite_stiffness_and_every_zone_survive_packing() {
    let mut pts: Vec<CurvePoint> = [f64::INFINITY, f64::NEG_INFINITY, -3.5e6, 0.0]
        .into_iter()
        .map(fold_point)
        .collect();
    for (p, z) in pts
        .iter_mut()
        .zip([Zone::Bypass, Zone::Regulation, Zone::Passive])
    {
        p.zone = z;
        p.fold = false;
    }
    let back = unpack(&pack(&pts)).expect("unpacks");
    assert_eq!(back, pts);
    assert_eq!(back[0].stiffness, f64::INFINITY);
    assert_eq!(back[1].stiffness, f64::NEG_INFINITY);
    assert_eq!(back[3].zone, Zone::Saturation);
    assert!(back[3].fold && !back[0].fold);
}

#[test]
fn malformed_blocks_are_typed_errors() {
    let good = pack(&[fold_point(1.0)]);
    assert_eq!(
        unpack(&good[..POINT_BYTES - 1]),
        Err(PackError::Length(POINT_BYTES - 1))
    );
    let mut bad_zone = good.clone();
    let zone = FIELDS - 2; // the zone code follows the point's numbers
    bad_zone[zone * 8..(zone + 1) * 8].copy_from_slice(&7.0f64.to_le_bytes());
    assert!(matches!(
        unpack(&bad_zone),
        Err(PackError::Zone { index: 0, code }) if code == 7.0
    ));
    let json = serde_json::json!({
        "Done": { "id": 1, "curves": { "primary": { "points": [1, 2, 3], "b": null, "c": null,
        "folds": [], "window": null, "note": null } } }
    });
    let err = serde_json::from_value::<FromWorker>(json).expect_err("refused");
    assert!(!err.to_string().is_empty());
}
