//! The model's three `kind`-tagged enums on the wire. In JSON
//! (the CLI, the lessons, the model's exports) [`CurveNote`], [`Outcome`] and
//! [`CriticalMass`] are internally tagged, `{"kind": "touchdown", "t": …}`. Reading
//! that form needs a self-describing format (serde's `deserialize_any`), which postcard
//! is not. So the protocol carries them in serde's plain enum form: the variant's
//! index, then its fields.
//!
//! The mirrors are serde "remote" derives: serde matches every variant and field of
//! the model's type, so a variant added there fails to compile here until it is
//! mirrored.

use crate::error::WorkerError;
use aeropad_model::dynamics::{Complex, CriticalMass, Outcome, Stability};
use aeropad_model::steady::{CurveNote, GapWindow};
use serde::{Deserialize, Deserializer, Serialize, Serializer};

/// [`CurveNote`] in the plain enum form.
#[derive(Serialize, Deserialize)]
#[serde(remote = "CurveNote")]
pub(crate) enum NoteWire {
    ValveNeverRegulates {
        p1_b: f64,
        ps: f64,
    },
    BypassOffCurve {
        p1_b: f64,
        pa: f64,
    },
    WindowMoved {
        window: GapWindow,
        requested: GapWindow,
    },
    PadNeverLifts,
}

/// [`Outcome`] in the plain enum form.
#[derive(Serialize, Deserialize)]
#[serde(remote = "Outcome")]
pub(crate) enum OutcomeWire {
    Settled,
    TimeUp,
    Touchdown { t: f64 },
    LiftOff { t: f64 },
}

/// [`CriticalMass`] in the plain enum form.
#[derive(Serialize, Deserialize)]
#[serde(remote = "CriticalMass")]
enum CriticalWire {
    Crossing {
        mass_kg: f64,
        frequency_hz: f64,
        stable_below: bool,
    },
    StableForAll {
        lo_kg: f64,
        hi_kg: f64,
    },
    UnstableForAll {
        lo_kg: f64,
        hi_kg: f64,
    },
}

/// [`Stability`], whose critical mass crosses as a [`CriticalWire`].
#[derive(Serialize, Deserialize)]
#[serde(remote = "Stability")]
struct StabilityWire {
    eigenvalues: Vec<Complex>,
    stable: bool,
    mass_kg: f64,
    #[serde(with = "CriticalWire")]
    critical_mass: CriticalMass,
}

/// A curve's note, for `Option<CurveNote>` (serde's `with` takes no `Option`).
#[derive(Serialize, Deserialize)]
pub(crate) struct Note(#[serde(with = "NoteWire")] pub(crate) CurveNote);

/// A stability, for `Result<Stability, WorkerError>`.
#[derive(Serialize, Deserialize)]
struct Stable(#[serde(with = "StabilityWire")] Stability);

/// `#[serde(with = "crate::packed::tags::stability")]` for the lab's stability.
pub mod stability {
    use super::*;

    /// Serialise the lab's stability (or why there is none).
    pub fn serialize<S: Serializer>(
        r: &Result<Stability, WorkerError>,
        s: S,
    ) -> Result<S::Ok, S::Error> {
        r.clone().map(Stable).serialize(s)
    }

    /// Read a stability written by [`serialize`].
    pub fn deserialize<'de, D: Deserializer<'de>>(
        d: D,
    ) -> Result<Result<Stability, WorkerError>, D::Error> {
        Ok(Result::<Stable, WorkerError>::deserialize(d)?.map(|s| s.0))
    }
}
