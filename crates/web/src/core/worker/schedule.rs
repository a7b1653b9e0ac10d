//! Request coalescing and supervision of the link between the page and the worker: at
//! most one request in flight and one pending (the newest replaces an older pending
//! one), nothing sent before the worker is ready, only the answer to the newest request
//! is drawn; deadlines for the worker's `Ready` and answers ([`Watchdog`]); and what to
//! do when the worker is lost (crashed, hung, never started): [`Scheduler::on_worker_lost`].
//!
//! Pure state machines (no DOM, time passed in as milliseconds), unit-tested natively.

use aeropad_model::film2d::Film;
use aeropad_worker::protocol::SolveRequest;

/// How long the worker may take to answer one request before it counts as hung \[ms\].
/// A default curve takes ~2 ms in the worker and a preset family ~10 ms.
pub const ANSWER_TIMEOUT_MS: f64 = 5_000.0;

/// How long a new worker may take to say `Ready` (fetch + compile its wasm) \[ms\].
pub const STARTUP_TIMEOUT_MS: f64 = 20_000.0;

/// Losses in a row (crash, hang, no `Ready`) without a `Ready` in between after which
/// the worker is not restarted any more.
pub const MAX_LOSSES_IN_A_ROW: u32 = 3;

/// How long the worker may take to answer `req` \[ms\]: `answer_ms`, and with the 2-D
/// film as much again for each curve it traces with it (the primary and every family
/// member; one 2-D curve takes 1.4–1.8 s in the worker on this machine, README
/// "Distributed film"), so a preset family with the 2-D film does not count as hung.
pub fn answer_budget_ms(req: &SolveRequest, answer_ms: f64) -> f64 {
    match req.film {
        Film::Lumped => answer_ms,
        Film::Reynolds => answer_ms * (2 + req.family.len()) as f64,
    }
}

/// What to do with an answer that just arrived.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Verdict {
    /// The answer belongs to the newest request: draw it (or show its error).
    Newest,
    /// A newer request exists: drop this answer.
    Stale,
}

/// What to do after the worker was lost ([`Scheduler::on_worker_lost`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Recovery {
    /// Start a new worker (false: [`MAX_LOSSES_IN_A_ROW`] reached, give up).
    pub restart: bool,
    /// Id of the request that will be posted once the new worker is ready.
    pub resend: Option<u64>,
    /// Id of the newest request when it is not resent because a worker was already
    /// lost on it after being resent once (so a request that kills the worker cannot loop).
    pub dropped: Option<u64>,
}

/// The coalescing scheduler. Ids start at 1 and strictly increase; a resent request
/// keeps its id.
#[derive(Debug, Default)]
pub struct Scheduler {
    ready: bool,
    last_id: u64,
    in_flight: Option<u64>,
    pending: Option<SolveRequest>,
    /// A copy of the newest request (for a resend after a loss).
    newest: Option<SolveRequest>,
    /// Id of the request last resent after a loss.
    resent: Option<u64>,
    losses_in_a_row: u32,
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

    /// Id of the request last resent after a loss of the worker, if any.
    pub fn resent(&self) -> Option<u64> {
        self.resent
    }

    /// Make a new request (built by `make` from its id). Returns it when it may be
    /// posted now; otherwise it replaces any pending request and waits.
    pub fn submit(&mut self, make: impl FnOnce(u64) -> SolveRequest) -> Option<SolveRequest> {
        self.last_id += 1;
        let req = make(self.last_id);
        self.newest = Some(req.clone());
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
        self.losses_in_a_row = 0;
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

    /// The worker is gone (panicked, hung, failed to start) and has been terminated:
    /// forget what was in flight, wait for a new `Ready`, and keep the newest request
    /// pending so the charts are redrawn — unless the worker was lost on that very
    /// request after it had already been resent once.
    pub fn on_worker_lost(&mut self) -> Recovery {
        self.ready = false;
        let lost_on = self.in_flight.take();
        self.losses_in_a_row += 1;
        let restart = self.losses_in_a_row < MAX_LOSSES_IN_A_ROW;
        let mut recovery = Recovery {
            restart,
            resend: None,
            dropped: None,
        };
        if let Some(p) = &self.pending {
            // A newer request than the one in flight waits anyway.
            recovery.resend = Some(p.id);
        } else if let Some(newest) = &self.newest {
            if lost_on == Some(newest.id) && self.resent == Some(newest.id) {
                recovery.dropped = Some(newest.id);
            } else {
                self.pending = Some(newest.clone());
                self.resent = Some(newest.id);
                recovery.resend = Some(newest.id);
            }
        }
        if !restart {
            recovery.resend = None;
        }
        recovery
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

/// What the worker is expected to do before a deadline.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Awaited {
    /// Say `Ready` (it was just started).
    Ready,
    /// Answer request `id`.
    Answer(u64),
}

/// The deadline of the worker link: a started worker must say `Ready` within the
/// startup timeout, a posted request must be answered within the answer timeout.
/// Times are milliseconds of one monotonic clock (`performance.now()`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Watchdog {
    /// Answer timeout \[ms\].
    pub answer_ms: f64,
    /// Startup timeout \[ms\].
    pub startup_ms: f64,
    deadline: Option<(f64, Awaited)>,
    budget_ms: f64,
}

impl Default for Watchdog {
    fn default() -> Self {
        Watchdog::new(ANSWER_TIMEOUT_MS, STARTUP_TIMEOUT_MS)
    }
}

impl Watchdog {
    /// A watchdog with these timeouts \[ms\], expecting nothing yet.
    pub fn new(answer_ms: f64, startup_ms: f64) -> Self {
        Watchdog {
            answer_ms,
            startup_ms,
            deadline: None,
            budget_ms: answer_ms,
        }
    }

    /// A worker was started at `now`.
    pub fn started(&mut self, now: f64) {
        self.deadline = Some((now + self.startup_ms, Awaited::Ready));
    }

    /// Request `id` was posted at `now` (one request is in flight at a time).
    pub fn posted(&mut self, id: u64, now: f64) {
        self.posted_within(id, now, self.answer_ms);
    }

    /// Request `id` was posted at `now` and may take `ms` (see [`answer_budget_ms`]).
    pub fn posted_within(&mut self, id: u64, now: f64, ms: f64) {
        self.budget_ms = ms;
        self.deadline = Some((now + ms, Awaited::Answer(id)));
    }

    /// How long the request in flight may take \[ms\] (the last one posted).
    pub fn budget_ms(&self) -> f64 {
        self.budget_ms
    }

    /// The awaited `Ready` or answer arrived: nothing is awaited.
    pub fn satisfied(&mut self) {
        self.deadline = None;
    }

    /// The current deadline and what it is for.
    pub fn deadline(&self) -> Option<(f64, Awaited)> {
        self.deadline
    }

    /// What is overdue at `now`, if anything.
    pub fn overdue(&self, now: f64) -> Option<Awaited> {
        self.deadline
            .filter(|(at, _)| now >= *at)
            .map(|(_, what)| what)
    }
}

/// How long the curves must stand still before the lab and the pressure field are asked
/// for \[ms\]. The worker cannot be pre-empted: a lab or a field posted between
/// two moves of a drag (tens of ms) would hold back the next move's curves. Inputs of a
/// drag come every 16–35 ms, so a pause of this length ends the drag.
pub const SETTLE_MS: f64 = 150.0;

/// How long the curves must stand still before the pressure field is asked for \[ms\]:
/// longer than [`SETTLE_MS`], because one 2-D field takes 40–150 ms in the worker, and a
/// drag resumed after a short pause would wait behind it (the lab takes ~3 ms).
pub const FIELD_SETTLE_MS: f64 = 600.0;

/// Whether a burst of changes goes on (a drag): the time of the last change, and when
/// the earliest armed timer fires to say the pause is long enough. The page keeps one
/// for the curves (the lab and the field wait for it) and one for the address bar
/// (`Model::url_settle`). Pure; times in ms.
#[derive(Debug, Default, Clone, Copy, PartialEq)]
pub struct Settle {
    moved_at: Option<f64>,
    timer_at: Option<f64>,
}

impl Settle {
    /// A change at `now` (a move of a drag).
    pub fn moved(&mut self, now: f64) {
        self.moved_at = Some(now);
    }

    /// How long to wait from `now` until nothing has changed for `period` ms
    /// ([`SETTLE_MS`] for the lab, [`FIELD_SETTLE_MS`] for the field; `None`: it has not).
    pub fn wait_ms(&self, now: f64, period: f64) -> Option<f64> {
        let since = now - self.moved_at?;
        (since < period).then(|| (period - since).ceil().max(1.0))
    }

    /// Arm a timer for a wait of `wait` ms from `now` (`false`: one armed already fires
    /// as early or earlier, do not start another; a later one does not hold back an
    /// earlier wait, such as the lab's behind the field's).
    pub fn arm(&mut self, now: f64, wait: f64) -> bool {
        let at = now + wait;
        if self.timer_at.is_some_and(|t| t <= at) {
            return false;
        }
        self.timer_at = Some(at);
        true
    }

    /// Whether a timer is armed (something waits for the pause).
    pub fn armed(&self) -> bool {
        self.timer_at.is_some()
    }

    /// A timer fired at `now` (the earliest armed one, unless it is not due yet).
    pub fn fired(&mut self, now: f64) {
        if self.timer_at.is_some_and(|t| now >= t - 1.0) {
            self.timer_at = None;
        }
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
    fn a_lost_worker_gets_the_newest_request_again() {
        let mut s = Scheduler::new();
        s.on_ready();
        s.submit(req);
        s.on_answer(Some(1));
        // Lost while idle (e.g. a test panic): the drawn request is redone.
        let r = s.on_worker_lost();
        assert_eq!(
            r,
            Recovery {
                restart: true,
                resend: Some(1),
                dropped: None
            }
        );
        assert!(!s.is_ready());
        assert!(s.submit(req).is_none(), "waits for the new worker");
        assert_eq!(
            s.on_ready().map(|r| r.id),
            Some(2),
            "the newer one replaces it"
        );
    }

    #[test]
    fn a_pending_request_survives_the_loss_of_the_one_in_flight() {
        let mut s = Scheduler::new();
        s.on_ready();
        s.submit(req);
        s.submit(req);
        let r = s.on_worker_lost();
        assert_eq!(r.resend, Some(2));
        assert_eq!(
            s.resent(),
            None,
            "2 was never posted, so it is not a resend"
        );
        assert_eq!(s.on_ready().map(|r| r.id), Some(2));
    }

    #[test]
    fn a_request_that_kills_the_worker_twice_is_dropped() {
        let mut s = Scheduler::new();
        s.on_ready();
        assert_eq!(s.submit(req).map(|r| r.id), Some(1));
        // 1 kills the worker: resent once.
        assert_eq!(s.on_worker_lost().resend, Some(1));
        assert_eq!(s.on_ready().map(|r| r.id), Some(1));
        // It kills the new worker too: not resent again; the worker is still restarted.
        let r = s.on_worker_lost();
        assert_eq!(
            r,
            Recovery {
                restart: true,
                resend: None,
                dropped: Some(1)
            }
        );
        assert!(s.on_ready().is_none());
        // The next change is sent as usual.
        assert_eq!(s.submit(req).map(|r| r.id), Some(2));
    }

    #[test]
    fn losses_without_a_ready_in_between_give_up() {
        let mut s = Scheduler::new();
        s.submit(req);
        for _ in 1..MAX_LOSSES_IN_A_ROW {
            assert!(s.on_worker_lost().restart);
        }
        let r = s.on_worker_lost();
        assert!(!r.restart);
        assert_eq!(r.resend, None);
        // A Ready resets the count.
        let mut s = Scheduler::new();
        for _ in 0..10 {
            assert!(s.on_worker_lost().restart);
            s.on_ready();
        }
    }

    #[test]
    fn the_watchdog_fires_only_after_its_deadline() {
        let mut w = Watchdog::new(5_000.0, 20_000.0);
        assert_eq!(w.overdue(1e9), None, "nothing awaited");
        w.started(100.0);
        assert_eq!(w.overdue(20_099.0), None);
        assert_eq!(w.overdue(20_100.0), Some(Awaited::Ready));
        w.satisfied();
        w.posted(7, 1_000.0);
        assert_eq!(w.deadline(), Some((6_000.0, Awaited::Answer(7))));
        assert_eq!(w.overdue(5_999.9), None);
        assert_eq!(w.overdue(6_000.0), Some(Awaited::Answer(7)));
        // A later post moves the deadline.
        w.posted(8, 3_000.0);
        assert_eq!(w.overdue(6_000.0), None);
        w.satisfied();
        assert_eq!(w.overdue(1e9), None);
        assert_eq!(Watchdog::default().answer_ms, ANSWER_TIMEOUT_MS);
        // A 2-D film request with a family of three has five curves' worth of time.
        let mut r = req(9);
        assert_eq!(answer_budget_ms(&r, 5_000.0), 5_000.0);
        r.film = Film::Reynolds;
        r.family = vec![
            aeropad_worker::protocol::FamilyMember {
                label: "m".into(),
                params: Params::default(),
            };
            3
        ];
        assert_eq!(answer_budget_ms(&r, 5_000.0), 25_000.0);
        w.posted_within(9, 10_000.0, 25_000.0);
        assert_eq!(w.overdue(34_999.0), None);
        assert_eq!(w.overdue(35_000.0), Some(Awaited::Answer(9)));
        assert_eq!(w.budget_ms(), 25_000.0);
    }

    #[test]
    fn a_drag_settles_only_after_a_pause_of_settle_ms() {
        let mut s = Settle::default();
        assert_eq!(
            s.wait_ms(0.0, SETTLE_MS),
            None,
            "nothing moved yet: settled"
        );
        s.moved(1_000.0);
        assert_eq!(s.wait_ms(1_016.0, SETTLE_MS), Some(SETTLE_MS - 16.0));
        s.moved(1_016.0); // the drag goes on: the pause starts again
        assert_eq!(s.wait_ms(1_100.0, SETTLE_MS), Some(SETTLE_MS - 84.0));
        assert_eq!(s.wait_ms(1_016.0 + SETTLE_MS, SETTLE_MS), None);
        // The field waits longer than the lab.
        let field = s.wait_ms(1_016.0 + SETTLE_MS, FIELD_SETTLE_MS);
        assert_eq!(field, Some(FIELD_SETTLE_MS - SETTLE_MS));
        assert!(s.arm(2_000.0, 450.0), "the first wait arms a timer");
        assert!(
            !s.arm(2_010.0, 440.0),
            "a wait ending no earlier does not start another"
        );
        assert!(
            s.arm(2_010.0, 140.0),
            "an earlier one does (the lab's behind the field's)"
        );
        s.fired(2_100.0);
        assert!(s.armed(), "a timer that is not due yet leaves it armed");
        s.fired(2_150.0);
        assert!(!s.armed());
        assert!(s.arm(2_150.0, 10.0));
    }
}
