//! The model worker from the page's side: [`link`] (spawn, post, terminate; its
//! events become messages) and [`rehearsal`] (the page's code run once in the worker
//! so that the page finds it compiled).

pub mod link;
pub mod rehearsal;
