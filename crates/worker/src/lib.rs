//! Aeropad's model worker. [`protocol`] is the one message type each way between the
//! page and the worker (plain serde types, shared with the page crate); [`compute`]
//! answers a request with the model; [`js`] moves messages across the JS boundary.
//!
//! The worker binary (`src/main.rs`) only wires `onmessage` to [`js::handle_js`] and
//! installs a panic hook that reports [`FromWorker::Panicked`] before the wasm traps.

#![warn(missing_docs)]

pub mod compute;
pub mod film;
pub mod js;
pub mod lesson;
pub mod mapjob;
pub mod packed;
pub mod protocol;

pub use compute::{handle, Config};
pub use protocol::{
    Curves, ErrorKind, FamilyMember, Fault, FromWorker, MemberCurve, SolveRequest, Timings,
    ToWorker, WorkerError,
};
