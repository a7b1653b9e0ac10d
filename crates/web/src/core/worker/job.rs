//! The bookkeeping of a worker of its own for one long job (a fit, a tolerance study):
//! which worker runs (its start number), whether it has said `Ready`, and what to do
//! with a request. The shell's `shell::worker::job` starts and terminates it.

/// A job's worker as the page knows it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct JobWorker {
    /// Start number of the running worker (events of older ones are ignored).
    pub gen: u32,
    /// A worker was started and has not been lost or terminated.
    pub alive: bool,
    /// It said `Ready` in this page's protocol.
    pub ready: bool,
}

/// What to do with a request for a job's worker.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Dispatch {
    /// The worker is ready: post it now.
    Post,
    /// No worker is alive: start one as number `gen` and keep the request until `Ready`.
    Spawn {
        /// The new worker's start number.
        gen: u32,
    },
    /// A worker is starting: keep the request until `Ready`.
    Wait,
}

impl JobWorker {
    /// A request is to go out: post it, or keep it, starting a worker if none is alive.
    pub fn dispatch(&mut self) -> Dispatch {
        if self.alive && self.ready {
            return Dispatch::Post;
        }
        if self.alive {
            return Dispatch::Wait;
        }
        self.gen += 1;
        self.alive = true;
        self.ready = false;
        Dispatch::Spawn { gen: self.gen }
    }

    /// The worker is terminated or lost: the next request starts a new one.
    pub fn stop(&mut self) {
        self.alive = false;
        self.ready = false;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_request_starts_a_worker_waits_for_ready_and_then_is_posted() {
        let mut w = JobWorker::default();
        assert_eq!(w.dispatch(), Dispatch::Spawn { gen: 1 });
        assert_eq!(w.dispatch(), Dispatch::Wait);
        w.ready = true;
        assert_eq!(w.dispatch(), Dispatch::Post);
        w.stop();
        assert_eq!(w.dispatch(), Dispatch::Spawn { gen: 2 });
    }
}
