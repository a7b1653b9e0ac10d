//! Aeropad's page (main thread, compiled to wasm by Trunk).
//! PLACEHOLDER
#![warn(missing_docs)]

pub mod app;
pub mod csv;
pub mod dom;
pub mod draw;
pub mod draw_lab;
pub mod effects;
pub mod export;
pub mod fmt;
pub mod lab;
pub mod link;
pub mod model;
pub mod msg;
pub mod pick;
pub mod schedule;
pub mod state;
pub mod test_hook;
pub mod timing;
pub mod ui;
pub mod update;
pub mod view;
pub mod wire;
