//! Request coalescing between the page and the worker: at most one request in flight
//! and one pending (the newest replaces an older pending one), nothing sent before the
//! worker is ready, and only the answer to the newest request is drawn.
//!
//! Pure state machine (no DOM), so its rules are unit-tested natively.

use aeropad_worker::protocol::SolveRequest;

/// What to do with an answer that just arrived.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Verdict {
    /// The answer belongs to the newest request: draw it (or show its error).
    Newest,
    /// A newer request exists: drop this answer.
    Stale,
}

/// The coalescing scheduler. Ids start at 1 and strictly increase.
#[derive(Debug, Default)]
pub struct Scheduler {
    ready: bool,
    last_id: u64,
    in_flight: Option<u64>,
    pending: Option<SolveRequest>,
}

impl Scheduler {
    /// A scheduler waiting for the worker's `Ready`.
    pub fn new() -> Self {
        Self::default()
    }

    /// Whether the worker has announced itself.
    pub fn is_ready(&self) -> bool {
        self.ready
    }

    /// Id of the newest request made so far (0: none).
    pub fn newest_id(&self) -> u64 {
        self.last_id
    }

    /// Id of the request the worker is working on, if any.
    pub fn in_flight(&self) -> Option<u64> {
        self.in_flight
    }

    /// Whether a request waits to be sent.
    pub fn has_pending(&self) -> bool {
        self.pending.is_some()
    }

    /// Make a new request (built by `make` from its id). Returns it when it may be
    /// posted now; otherwise it replaces any pending request and waits.
    pub fn submit(&mut self, make: impl FnOnce(u64) -> SolveRequest) -> Option<SolveRequest> {
        self.last_id += 1;
        let req = make(self.last_id);
        if self.ready && self.in_flight.is_none() {
            self.in_flight = Some(req.id);
            Some(req)
        } else {
            self.pending = Some(req);
            None
        }
    }

    /// The worker said `Ready`: returns the pending request to post, if any.
    pub fn on_ready(&mut self) -> Option<SolveRequest> {
        self.ready = true;
        self.take_pending()
    }

    /// An answer (`Done` or `Failed`) for `id` arrived (`None`: the worker could not read
    /// the request, which can only be the one in flight). Returns whether to use it and
    /// the next request to post.
    pub fn on_answer(&mut self, id: Option<u64>) -> (Verdict, Option<SolveRequest>) {
        let id = id.or(self.in_flight);
        if id == self.in_flight {
            self.in_flight = None;
        }
        let verdict = if id == Some(self.last_id) {
            Verdict::Newest
        } else {
            Verdict::Stale
        };
        let next = if self.in_flight.is_none() {
            self.take_pending()
        } else {
            None
        };
        (verdict, next)
    }

    /// The worker is gone (crashed or restarted): forget what was in flight and wait for
    /// a new `Ready`. The newest request is kept pending when `resend` is given.
    pub fn on_restart(&mut self, resend: Option<SolveRequest>) {
        self.ready = false;
        self.in_flight = None;
        if let Some(req) = resend {
            self.last_id = self.last_id.max(req.id);
            self.pending = Some(req);
        }
    }

    fn take_pending(&mut self) -> Option<SolveRequest> {
        if !self.ready {
            return None;
        }
        let req = self.pending.take()?;
        self.in_flight = Some(req.id);
        Some(req)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use aeropad_model::params::Params;

    fn req(id: u64) -> SolveRequest {
        SolveRequest::new(id, Params::default())
    }

    #[test]
    fn nothing_is_sent_before_ready() {
        let mut s = Scheduler::new();
        assert!(s.submit(req).is_none());
        assert!(s.submit(req).is_none());
        let first = s.on_ready().expect("pending sent on ready");
        assert_eq!(first.id, 2, "only the newest of the early requests is sent");
        assert_eq!(s.in_flight(), Some(2));
        assert!(!s.has_pending());
    }

    #[test]
    fn a_drag_keeps_one_in_flight_and_one_pending() {
        let mut s = Scheduler::new();
        assert!(s.on_ready().is_none());
        assert_eq!(s.submit(req).map(|r| r.id), Some(1));
        for _ in 0..50 {
            assert!(s.submit(req).is_none(), "never two in flight");
            assert!(s.has_pending());
        }
        // Answer to 1 arrives: stale (51 is newest); 51 is sent next, 2..50 never are.
        let (v, next) = s.on_answer(Some(1));
        assert_eq!(v, Verdict::Stale);
        assert_eq!(next.map(|r| r.id), Some(51));
        let (v, next) = s.on_answer(Some(51));
        assert_eq!(v, Verdict::Newest);
        assert!(next.is_none());
        assert_eq!(s.in_flight(), None);
    }

    #[test]
    fn an_unreadable_answer_closes_the_request_in_flight() {
        let mut s = Scheduler::new();
        s.on_ready();
        s.submit(req);
        let (v, next) = s.on_answer(None);
        assert_eq!(v, Verdict::Newest);
        assert!(next.is_none());
        assert_eq!(s.in_flight(), None);
        assert_eq!(s.submit(req).map(|r| r.id), Some(2));
    }

    #[test]
    fn restart_resends_the_newest() {
        let mut s = Scheduler::new();
        s.on_ready();
        s.submit(req);
        s.on_restart(Some(req(1)));
        assert!(!s.is_ready());
        assert!(s.submit(req).is_none(), "waits for the new worker");
        assert_eq!(s.on_ready().map(|r| r.id), Some(2));
    }
}
