//! The page core: the page's whole state and logic as plain data, with no DOM
//! (no `web-sys`, `js-sys` or `wasm-bindgen`), tested natively.
//!
//! [`msg::Msg`] is everything that can happen, [`model::Model`] the state,
//! [`update::update`] the one function that changes it, and [`effects::Effects`] what
//! the shell must do afterwards. Each feature keeps its state and its messages' logic
//! in its own room.

pub mod charts;
pub mod classroom;
pub mod controls;
pub mod csv;
pub mod effects;
pub mod film;
pub mod fit;
pub mod fmt;
#[cfg(test)]
pub(crate) mod golden;
pub mod lab;
pub mod lessons;
pub mod map;
pub mod memo;
pub mod model;
pub mod msg;
pub mod state;
pub mod tolerance;
pub mod update;
pub mod worker;
