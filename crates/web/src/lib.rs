//! Aeropad's page (main thread, compiled to wasm by Trunk): parameter controls generated
//! from the model's key table, the shareable URL state, the link to the model worker and
//! the four canvas charts (aeropad-charts on plotters-canvas); and the teaching lab:
//! operating point with the eq-24 panel, step-force lab, stability view, schematic,
//! infinite-stiffness tuning and pinned comparisons.
//!
//! Pure logic lives in modules that are tested natively ([`state`], [`schedule`],
//! [`csv`], [`pick`], [`fmt`], [`lab`]); the DOM side is [`app`], [`ui`], [`dom`] and
//! [`test_hook`] (the end-to-end tests' entry point).

#![warn(missing_docs)]

pub mod app;
pub mod csv;
pub mod dom;
pub mod fmt;
pub mod lab;
pub mod pick;
pub mod schedule;
pub mod state;
pub mod test_hook;
pub mod ui;
