//! Packed transport of the rest of the lab's large parts (protocol version 11, issue 13):
//! the stability flag of every point of the primary curve crosses as one byte a point
//! ([`along`]), and the dynamic-stiffness sweep as one byte block of [`POINT_FIELDS`]
//! little-endian `f64` a frequency ([`dynstiff`]), instead of ~570 JS booleans and ~100
//! JS objects of 4 properties (one of them an object). With the curves and the step
//! response packed, those two were ~1 300 of the ~1 350 JS values of the page's first
//! answer, each read through serde-wasm-bindgen (protocol 11). The Rust types are unchanged
//! (`#[serde(with = …)]` on the lab's fields).

use super::block::{pack_rows, read_f64s, rows, Block, PackError};
pub use super::block::{LAB_POINT_BYTES as POINT_BYTES, LAB_POINT_FIELDS as POINT_FIELDS};
use crate::error::WorkerError;
use aeropad_model::dynamics::{Complex, DynStiffPoint, DynamicStiffness};
use serde::de::{self, Deserializer};
use serde::ser::Serializer;
use serde::{Deserialize, Serialize};

/// The flags as one byte each (0 or 1).
pub fn pack_flags(flags: &[bool]) -> Vec<u8> {
    flags.iter().map(|&f| u8::from(f)).collect()
}

/// The flags of a block made by [`pack_flags`].
pub fn unpack_flags(bytes: &[u8]) -> Result<Vec<bool>, PackError> {
    let flag = |(index, &b): (usize, &u8)| match b {
        0 => Ok(false),
        1 => Ok(true),
        code => Err(PackError::Flag { index, code }),
    };
    bytes.iter().enumerate().map(flag).collect()
}

/// The sweep's points as one byte block.
pub fn pack_sweep(points: &[DynStiffPoint]) -> Vec<u8> {
    pack_rows(points, POINT_BYTES, |p| {
        [p.freq_hz, p.k.re, p.k.im, p.mag, p.phase_deg]
    })
}

/// The sweep's points of a block made by [`pack_sweep`].
pub fn unpack_sweep(bytes: &[u8]) -> Result<Vec<DynStiffPoint>, PackError> {
    let point = |row: &[u8]| {
        let [freq_hz, re, im, mag, phase_deg] = read_f64s(row);
        DynStiffPoint {
            freq_hz,
            k: Complex { re, im },
            mag,
            phase_deg,
        }
    };
    Ok(rows(bytes, POINT_BYTES, PackError::SweepLength)?
        .map(point)
        .collect())
}

/// `#[serde(with = "crate::packed::lab::along")]` for the lab's stability flags.
pub mod along {
    use super::*;

    /// Serialise the flags (or why there are none) as one byte a point.
    pub fn serialize<S: Serializer>(
        flags: &Result<Vec<bool>, WorkerError>,
        s: S,
    ) -> Result<S::Ok, S::Error> {
        let wire = flags.as_ref().map(|f| Block(pack_flags(f)));
        wire.map_err(Clone::clone).serialize(s)
    }

    /// Read flags written by [`serialize`].
    pub fn deserialize<'de, D: Deserializer<'de>>(
        d: D,
    ) -> Result<Result<Vec<bool>, WorkerError>, D::Error> {
        match Result::<Block, WorkerError>::deserialize(d)? {
            Ok(block) => unpack_flags(&block.0).map(Ok).map_err(de::Error::custom),
            Err(e) => Ok(Err(e)),
        }
    }
}

/// [`DynamicStiffness`] on the wire: the sweep packed, the two limits as they are.
#[derive(Serialize, Deserialize)]
struct Wire {
    points: Block,
    k_static: f64,
    k_film: f64,
}

impl Wire {
    fn of(d: &DynamicStiffness) -> Self {
        Wire {
            points: Block(pack_sweep(&d.points)),
            k_static: d.k_static,
            k_film: d.k_film,
        }
    }

    fn into_sweep<E: de::Error>(self) -> Result<DynamicStiffness, E> {
        Ok(DynamicStiffness {
            points: unpack_sweep(&self.points.0).map_err(E::custom)?,
            k_static: self.k_static,
            k_film: self.k_film,
        })
    }
}

/// `#[serde(with = "crate::packed::lab::dynstiff")]` for the lab's dynamic stiffness.
pub mod dynstiff {
    use super::*;

    type Field = Option<Result<DynamicStiffness, WorkerError>>;

    /// Serialise the sweep (if requested; or why there is none) with its points packed.
    pub fn serialize<S: Serializer>(sweep: &Field, s: S) -> Result<S::Ok, S::Error> {
        let wire = sweep.as_ref().map(|r| r.as_ref().map(Wire::of));
        wire.map(|r| r.map_err(Clone::clone)).serialize(s)
    }

    /// Read a sweep written by [`serialize`].
    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Field, D::Error> {
        match Option::<Result<Wire, WorkerError>>::deserialize(d)? {
            None => Ok(None),
            Some(Err(e)) => Ok(Some(Err(e))),
            Some(Ok(w)) => w.into_sweep().map(|s| Some(Ok(s))),
        }
    }
}
