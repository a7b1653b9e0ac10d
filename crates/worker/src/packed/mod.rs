//! Packed transport of traced curves across the worker boundary (protocol version 7,
//! issue 13; 13 numbers a point since version 8). A curve's points cross as ONE byte
//! block, [`FIELDS`] little-endian `f64` per point, row after row: through protocol 11
//! (JS objects made by serde-wasm-bindgen) a single `Uint8Array` instead of ~570 JS
//! objects of 13 properties each. Since version 12 the whole message is bytes
//! ([`crate::js`]) and a block is a run inside them, read back in one pass. Raw `f64`
//! bits keep ±∞ (folds) and NaN exactly.
//!
//! Only the encoding changes: the protocol types keep [`SteadyCurve`] (used through
//! `#[serde(with = "crate::packed::curve")]` and [`opt_curve`]), so page and worker code
//! stay as they were. A non-wasm serialiser (serde_json in the native tests) sees the block
//! as an array of bytes and reads it back the same way. The lab's step response packs
//! its samples the same way ([`transient`], protocol version 10), and its stability
//! flags and dynamic-stiffness sweep ([`lab`], protocol version 11). The model's
//! `kind`-tagged enums cross in serde's plain enum form ([`tags`], protocol version 12).

use aeropad_model::steady::{CurvePoint, GapWindow, SteadyCurve, Zone};
use block::{pack_rows, read_f64s, rows, Block};
use serde::de::{self, Deserializer};
use serde::ser::Serializer;
use serde::{Deserialize, Serialize};

mod block;
pub mod lab;
pub mod tags;
pub mod transient;

pub use block::{PackError, FIELDS, POINT_BYTES};

/// Index of the zone code in a packed point (the fold flag follows it).
const ZONE: usize = FIELDS - 2;

fn zone_code(z: Zone) -> f64 {
    match z {
        Zone::Bypass => 0.0,
        Zone::Regulation => 1.0,
        Zone::Saturation => 2.0,
        Zone::Passive => 3.0,
    }
}

fn zone_of(code: f64) -> Option<Zone> {
    [
        Zone::Bypass,
        Zone::Regulation,
        Zone::Saturation,
        Zone::Passive,
    ]
    .into_iter()
    .find(|&z| zone_code(z) == code)
}

/// The points as one byte block ([`FIELDS`] little-endian `f64` per point).
pub fn pack(points: &[CurvePoint]) -> Vec<u8> {
    pack_rows(points, POINT_BYTES, |p| {
        let tail = [zone_code(p.zone), if p.fold { 1.0 } else { 0.0 }];
        p.numbers().into_iter().chain(tail)
    })
}

/// The points of a block made by [`pack`].
pub fn unpack(bytes: &[u8]) -> Result<Vec<CurvePoint>, PackError> {
    let mut points = Vec::with_capacity(bytes.len() / POINT_BYTES);
    for (index, chunk) in rows(bytes, POINT_BYTES, PackError::Length)?.enumerate() {
        let v: [f64; FIELDS] = read_f64s(chunk);
        let code = v[ZONE];
        let zone = zone_of(code).ok_or(PackError::Zone { index, code })?;
        let mut numbers = [0.0; CurvePoint::NUMBER_FIELDS.len()];
        numbers.copy_from_slice(&v[..ZONE]);
        points.push(CurvePoint::from_numbers(numbers, zone, v[ZONE + 1] != 0.0));
    }
    Ok(points)
}

/// [`SteadyCurve`] on the wire: the points packed, everything else as it is.
#[derive(Serialize, Deserialize)]
struct Wire {
    points: Block,
    b: Option<usize>,
    c: Option<usize>,
    folds: Vec<usize>,
    window: GapWindow,
    note: Option<tags::Note>,
}

impl Wire {
    fn of(curve: &SteadyCurve) -> Self {
        Wire {
            points: Block(pack(&curve.points)),
            b: curve.b,
            c: curve.c,
            folds: curve.folds.clone(),
            window: curve.window,
            note: curve.note.map(tags::Note),
        }
    }

    fn into_curve<E: de::Error>(self) -> Result<SteadyCurve, E> {
        Ok(SteadyCurve {
            points: unpack(&self.points.0).map_err(E::custom)?,
            b: self.b,
            c: self.c,
            folds: self.folds,
            window: self.window,
            note: self.note.map(|n| n.0),
        })
    }
}

/// `#[serde(with = "crate::packed::curve")]` for a [`SteadyCurve`] field.
pub mod curve {
    use super::*;

    /// Serialise a curve with its points packed.
    pub fn serialize<S: Serializer>(c: &SteadyCurve, s: S) -> Result<S::Ok, S::Error> {
        Wire::of(c).serialize(s)
    }

    /// Read a curve written by [`serialize`].
    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<SteadyCurve, D::Error> {
        Wire::deserialize(d)?.into_curve()
    }
}

/// `#[serde(with = "crate::packed::opt_curve")]` for an `Option<SteadyCurve>` field.
pub mod opt_curve {
    use super::*;

    /// Serialise an optional curve with its points packed.
    pub fn serialize<S: Serializer>(c: &Option<SteadyCurve>, s: S) -> Result<S::Ok, S::Error> {
        c.as_ref().map(Wire::of).serialize(s)
    }

    /// Read an optional curve written by [`serialize`].
    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Option<SteadyCurve>, D::Error> {
        Option::<Wire>::deserialize(d)?
            .map(Wire::into_curve)
            .transpose()
    }
}
