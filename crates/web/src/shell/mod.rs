//! The DOM shell: thin code that turns DOM events, worker messages and timers into
//! [`crate::core::msg::Msg`]s, and the core's effects into DOM writes, canvas drawings,
//! worker posts and timers. Its pieces send through a [`send::Sender`]; only [`app`]
//! knows the dispatcher behind it.

pub mod app;
pub mod charts;
pub mod classroom;
pub mod dom;
pub mod export;
pub mod film;
pub mod fit;
pub mod lab;
pub mod map;
pub mod send;
pub mod test_hook;
pub mod timing;
pub mod tolerance;
pub mod ui;
pub mod view;
pub mod wire;
pub mod worker;
