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
use serde::de::{self, Deserializer, SeqAccess, Visitor};
use serde::ser::Serializer;
use serde::{Deserialize, Serialize};
use std::fmt;
use thiserror::Error;

pub mod lab;
pub mod tags;
pub mod transient;

/// Numbers per packed point: the 11 `f64` fields of [`CurvePoint`] in declaration order
/// ([`CurvePoint::numbers`]), then the zone (0 bypass, 1 regulation, 2 saturation,
/// 3 passive) and the fold flag (0/1).
pub const FIELDS: usize = CurvePoint::NUMBER_FIELDS.len() + 2;

/// Index of the zone code in a packed point (the fold flag follows it).
const ZONE: usize = FIELDS - 2;

/// Bytes per packed point.
pub const POINT_BYTES: usize = FIELDS * 8;

/// A byte block that is not a sequence of packed points.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum PackError {
    /// The length is not a multiple of [`POINT_BYTES`].
    #[error("packed points: {0} bytes is not a whole number of {POINT_BYTES}-byte points")]
    Length(usize),
    /// The length is not a multiple of [`transient::SAMPLE_BYTES`].
    #[error("packed samples: {0} bytes is not a whole number of {bytes}-byte samples", bytes = transient::SAMPLE_BYTES)]
    SampleLength(usize),
    /// The length is not a multiple of [`lab::POINT_BYTES`].
    #[error("packed sweep: {0} bytes is not a whole number of {bytes}-byte points", bytes = lab::POINT_BYTES)]
    SweepLength(usize),
    /// A stability flag that is neither 0 nor 1.
    #[error("packed flag {index}: code {code} is not 0 or 1")]
    Flag {
        /// Index of the point.
        index: usize,
        /// The byte found.
        code: u8,
    },
    /// A zone code outside 0 … 3.
    #[error("packed point {index}: zone code {code} is not 0 … 3")]
    Zone {
        /// Index of the point.
        index: usize,
        /// The code found.
        code: f64,
    },
}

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

/// `items` as one block: the row `numbers(item)` of each, every number as 8
/// little-endian bytes (`row_bytes` a row; [`rows`] and [`read_f64s`] read it back).
pub(crate) fn pack_rows<T, R: IntoIterator<Item = f64>>(
    items: &[T],
    row_bytes: usize,
    numbers: impl Fn(&T) -> R,
) -> Vec<u8> {
    let mut out = Vec::with_capacity(items.len() * row_bytes);
    for v in items.iter().flat_map(numbers) {
        out.extend_from_slice(&v.to_le_bytes());
    }
    out
}

/// The rows of `row_bytes` bytes of a block, or `length_error` of its length when it is
/// not a whole number of rows.
pub(crate) fn rows(
    bytes: &[u8],
    row_bytes: usize,
    length_error: fn(usize) -> PackError,
) -> Result<std::slice::ChunksExact<'_, u8>, PackError> {
    if bytes.len().is_multiple_of(row_bytes) {
        Ok(bytes.chunks_exact(row_bytes))
    } else {
        Err(length_error(bytes.len()))
    }
}

/// The `N` little-endian `f64`s of a row of `8 N` bytes (a `chunks_exact` row).
pub(crate) fn read_f64s<const N: usize>(row: &[u8]) -> [f64; N] {
    let mut v = [0.0; N];
    for (slot, b) in v.iter_mut().zip(row.chunks_exact(8)) {
        // chunks_exact(8) yields 8-byte slices, so the conversion cannot fail.
        *slot = f64::from_le_bytes(b.try_into().unwrap_or([0; 8]));
    }
    v
}

/// A byte block that serialises with `serialize_bytes` (a `Uint8Array` in JS).
pub(crate) struct Block(pub(crate) Vec<u8>);

impl Serialize for Block {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_bytes(&self.0)
    }
}

struct BlockVisitor;

impl<'de> Visitor<'de> for BlockVisitor {
    type Value = Block;

    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("a block of packed numbers (bytes)")
    }

    fn visit_bytes<E: de::Error>(self, v: &[u8]) -> Result<Block, E> {
        Ok(Block(v.to_vec()))
    }

    fn visit_byte_buf<E: de::Error>(self, v: Vec<u8>) -> Result<Block, E> {
        Ok(Block(v))
    }

    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Block, A::Error> {
        let mut v = Vec::with_capacity(seq.size_hint().unwrap_or(0));
        while let Some(b) = seq.next_element::<u8>()? {
            v.push(b);
        }
        Ok(Block(v))
    }
}

impl<'de> Deserialize<'de> for Block {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_byte_buf(BlockVisitor)
    }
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
