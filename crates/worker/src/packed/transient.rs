//! Packed transport of a step response's samples (protocol version 10, issue 13): the
//! [`Sample`]s cross as one byte block, [`SAMPLE_FIELDS`] little-endian `f64` per sample
//! in declaration order, instead of ~600 JS objects of 10 properties each. Decoding those
//! objects was 40 of the 90 ms the page spent reading the worker's answers during a load
//! at 4× CPU (`scripts/profile-drag.mjs --phase load --throttle 4`). The outcome, the
//! integrator's statistics and the last state cross as they are; the Rust types are
//! unchanged (`#[serde(with = "crate::packed::transient")]` on the lab's field).

use super::block::{pack_rows, read_f64s, rows, Block, PackError};
pub use super::block::{SAMPLE_BYTES, SAMPLE_FIELDS};
use crate::error::WorkerError;
use aeropad_model::dynamics::{Outcome, Sample, Stats, Transient};
use aeropad_model::ode::State;
use serde::de::{self, Deserializer};
use serde::ser::Serializer;
use serde::{Deserialize, Serialize};

fn numbers(s: &Sample) -> [f64; SAMPLE_FIELDS] {
    [
        s.t, s.h, s.v, s.p1, s.p0, s.p2, s.x, s.flow, s.load, s.f_ext,
    ]
}

fn sample(v: [f64; SAMPLE_FIELDS]) -> Sample {
    let [t, h, v_, p1, p0, p2, x, flow, load, f_ext] = v;
    Sample {
        t,
        h,
        v: v_,
        p1,
        p0,
        p2,
        x,
        flow,
        load,
        f_ext,
    }
}

/// The samples as one byte block.
pub fn pack(samples: &[Sample]) -> Vec<u8> {
    pack_rows(samples, SAMPLE_BYTES, numbers)
}

/// The samples of a block made by [`pack`].
pub fn unpack(bytes: &[u8]) -> Result<Vec<Sample>, PackError> {
    let rows = rows(bytes, SAMPLE_BYTES, PackError::SampleLength)?;
    Ok(rows.map(|row| sample(read_f64s(row))).collect())
}

/// [`Transient`] on the wire: the samples packed, everything else as it is.
#[derive(Serialize, Deserialize)]
struct Wire {
    samples: Block,
    #[serde(with = "super::tags::OutcomeWire")]
    outcome: Outcome,
    stats: Stats,
    last: State,
}

impl Wire {
    fn of(t: &Transient) -> Self {
        Wire {
            samples: Block(pack(&t.samples)),
            outcome: t.outcome,
            stats: t.stats,
            last: t.last,
        }
    }

    fn into_transient<E: de::Error>(self) -> Result<Transient, E> {
        Ok(Transient {
            samples: unpack(&self.samples.0).map_err(E::custom)?,
            outcome: self.outcome,
            stats: self.stats,
            last: self.last,
        })
    }
}

/// Serialise the lab's transient (or why there is none) with its samples packed.
pub fn serialize<S: Serializer>(
    t: &Result<Transient, WorkerError>,
    s: S,
) -> Result<S::Ok, S::Error> {
    t.as_ref().map(Wire::of).map_err(Clone::clone).serialize(s)
}

/// Read a transient written by [`serialize`].
pub fn deserialize<'de, D: Deserializer<'de>>(
    d: D,
) -> Result<Result<Transient, WorkerError>, D::Error> {
    match Result::<Wire, WorkerError>::deserialize(d)? {
        Ok(w) => w.into_transient().map(Ok),
        Err(e) => Ok(Err(e)),
    }
}
