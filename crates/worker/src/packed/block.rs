//! What every packed layout shares: the byte [`Block`] that serialises as bytes, writing
//! and reading rows of little-endian `f64`, the row sizes of the three layouts (curve
//! points, step-response samples, dynamic-stiffness points) and the [`PackError`] that
//! names them. The layouts' files use it; it uses none of them.

use aeropad_model::steady::CurvePoint;
use serde::de::{self, Deserializer, SeqAccess, Visitor};
use serde::ser::Serializer;
use serde::{Deserialize, Serialize};
use std::fmt;
use thiserror::Error;

/// Numbers per packed point: the 11 `f64` fields of [`CurvePoint`] in declaration order
/// ([`CurvePoint::numbers`]), then the zone (0 bypass, 1 regulation, 2 saturation,
/// 3 passive) and the fold flag (0/1).
pub const FIELDS: usize = CurvePoint::NUMBER_FIELDS.len() + 2;

/// Bytes per packed point.
pub const POINT_BYTES: usize = FIELDS * 8;

/// Numbers per packed sample: the fields of `Sample` in declaration order (see
/// [`super::transient`]).
pub const SAMPLE_FIELDS: usize = 10;

/// Bytes per packed sample.
pub const SAMPLE_BYTES: usize = SAMPLE_FIELDS * 8;

/// Numbers per packed sweep point: frequency, K's real and imaginary parts, |K|, arg K
/// (see [`super::lab`]).
pub const LAB_POINT_FIELDS: usize = 5;

/// Bytes per packed sweep point.
pub const LAB_POINT_BYTES: usize = LAB_POINT_FIELDS * 8;

/// A byte block that is not a sequence of packed points.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum PackError {
    /// The length is not a multiple of [`POINT_BYTES`].
    #[error("packed points: {0} bytes is not a whole number of {POINT_BYTES}-byte points")]
    Length(usize),
    /// The length is not a multiple of [`SAMPLE_BYTES`] (a step response).
    #[error("packed samples: {0} bytes is not a whole number of {bytes}-byte samples", bytes = SAMPLE_BYTES)]
    SampleLength(usize),
    /// The length is not a multiple of [`LAB_POINT_BYTES`] (a dynamic-stiffness sweep).
    #[error("packed sweep: {0} bytes is not a whole number of {bytes}-byte points", bytes = LAB_POINT_BYTES)]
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
