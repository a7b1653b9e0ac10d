//! [`Sender`]: how the DOM shell hands a [`Msg`] to the page. Listeners, worker links,
//! timers and panels hold one; only [`crate::shell::app`] knows what is behind it
//! (the dispatcher that runs `update` and applies its effects), so the shell's pieces
//! depend on this leaf, not on the page that owns them.

use crate::core::msg::Msg;
use std::rc::Rc;

/// Sends a message to the page: cheap to clone, one per page.
#[derive(Clone)]
pub struct Sender(Rc<dyn Fn(Msg)>);

impl Sender {
    /// A sender that hands every message to `f`.
    pub fn new(f: impl Fn(Msg) + 'static) -> Self {
        Sender(Rc::new(f))
    }

    /// Handle `msg` now, or right after the message being handled.
    pub fn send(&self, msg: Msg) {
        (self.0)(msg)
    }
}

impl std::fmt::Debug for Sender {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("Sender")
    }
}
