//! Aeropad's model worker. [`protocol`] is the one message type each way between the
//! page and the worker (plain serde types, shared with the page crate); [`compute`]
//! answers a request with the model; [`codec`] turns messages into bytes and back, and [`js`]
//! is the entry that decodes, answers and encodes.
//!
//! The worker has no binary of its own: the site's one wasm module is the page's
//! (`crates/web`), whose start function calls [`serve::run`] inside a worker. That only
//! wires `onmessage` to [`js::answer`] and installs a panic hook that reports
//! [`FromWorker::Panicked`] before the wasm traps.

#![warn(missing_docs)]

pub mod codec;
pub mod compute;
mod error;
pub mod film;
pub mod fitjob;
pub mod js;
pub mod lesson;
pub mod mapjob;
pub mod packed;
mod progress;
pub mod protocol;
#[cfg(target_arch = "wasm32")]
pub mod serve;
pub mod toljob;

pub use compute::{handle, Config};
pub use protocol::{
    Curves, ErrorKind, FamilyMember, Fault, FromWorker, MemberCurve, SolveRequest, Timings,
    ToWorker, WorkerError,
};
