//! The workers from the page's side: [`link`] (the model worker: spawn, post,
//! terminate; its events become messages), [`job`] (a worker of its own for a fit or a
//! tolerance study) and [`rehearsal`] (the page's code run once in the worker so that
//! the page finds it compiled).

pub mod job;
pub mod link;
pub mod rehearsal;
