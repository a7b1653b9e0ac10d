//! The design map's pure state (no DOM; tested natively): the pool of map workers and
//! their tasks, the cells as they arrive, the hover/cursor cell and the design inputs.
//! [`update`] drives it; the shell's `map::pool` runs the workers and
//! `shell::map` draws `#chart-map` and writes the map's panels.
//!
//! The map depends on every parameter except its own axes k_m and x_n: [`map_key`]
//! is the parameters with those two fixed, and a change of it cancels the running map
//! (its job number moves on, answers of older jobs are dropped) and starts again.

pub mod scene;
pub mod text;
pub mod update;

use crate::core::state::DesignLink;
use aeropad_charts::map::MapLayout;
use aeropad_model::design::{coarse_to_fine, Design, MapCell, MapSpec};
use aeropad_model::params::Params;
use aeropad_worker::mapjob::{MapJob, MapTask};
use aeropad_worker::protocol::FromWorker;
use std::collections::VecDeque;

/// Cells per side of the finished map.
pub const MAP_CELLS: usize = 48;
/// Most cells one pool task carries (a few ms of work, so a cancel takes effect fast).
pub const BATCH: usize = 32;
/// Rows of the threshold line (computed after the cells).
pub const THRESHOLD_ROWS: usize = 16;
/// Threshold rows per task.
pub const THRESHOLD_BATCH: usize = 2;
/// Most pool members.
pub const MAX_POOL: usize = 4;
/// Shortest interval between two map redraws while cells arrive \[ms\].
pub const DRAW_INTERVAL_MS: f64 = 100.0;
/// Default design tolerance \[µm\].
pub const DEFAULT_TOL_UM: f64 = 0.2;

/// Pool size for `navigator.hardwareConcurrency` (not finite or < 2: 2; capped at
/// [`MAX_POOL`]). The main model worker is apart from the pool.
pub fn pool_size(hardware_concurrency: f64) -> usize {
    if hardware_concurrency.is_finite() {
        (hardware_concurrency.floor().max(2.0) as usize).min(MAX_POOL)
    } else {
        2
    }
}

/// The parameters the map depends on: `p` with k_m and x_n at their defaults.
pub fn map_key(p: &Params) -> Params {
    let d = Params::default();
    Params {
        km: d.km,
        xn: d.xn,
        ..*p
    }
}

/// One event of the map, its pool or its design panel.
#[derive(Debug, Clone, PartialEq)]
pub enum MapMsg {
    /// The "show the map" switch.
    Show(bool),
    /// Pool member `member` (started as number `gen`) posted `msg`.
    Worker {
        /// Member index.
        member: usize,
        /// Its start number.
        gen: u32,
        /// The message.
        msg: Box<FromWorker>,
    },
    /// Pool member `member` (number `gen`) died (error event, unreadable message).
    Lost {
        /// Member index.
        member: usize,
        /// Its start number.
        gen: u32,
    },
    /// Pointer at backend pixel (x, y) of the map; `click`: pressed.
    Pointer {
        /// Backend pixel x.
        x: f64,
        /// Backend pixel y.
        y: f64,
        /// A click (else hover).
        click: bool,
    },
    /// The pointer left the map.
    Leave,
    /// A key on the focused map (`ArrowLeft`, …, `Enter`).
    Key(String),
    /// The throttled redraw is due.
    DrawDue,
    /// A design field's text: 0 = F_lo, 1 = F_hi, 2 = tolerance.
    DesignField(usize, String),
    /// The design button.
    DesignRun,
}

/// What the pool must do (applied by the shell's `map::pool`).
#[derive(Debug, Clone, PartialEq)]
pub enum PoolFx {
    /// Terminate member `member` (if running) and start it as number `gen`.
    Spawn {
        /// Member index.
        member: usize,
        /// Its new start number.
        gen: u32,
    },
    /// Post `job` to member `member`.
    Post {
        /// Member index.
        member: usize,
        /// The job (boxed: it carries the parameters, the spawn carries two numbers).
        job: Box<MapJob>,
    },
}

/// A unit of pool work.
#[derive(Debug, Clone, PartialEq)]
pub enum Task {
    /// Map cells.
    Cells(Vec<(usize, usize)>),
    /// Threshold rows.
    Threshold(Vec<usize>),
    /// A design for (F_lo, F_hi) \[N\] and tolerance \[m\].
    Design(f64, f64, f64),
}

/// One pool member.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Member {
    /// Start number (events of older starts are ignored).
    pub gen: u32,
    /// It said Ready.
    pub ready: bool,
    /// What it computes now, with the job number.
    pub task: Option<(u64, Task)>,
}

/// The design inputs as typed (the URL keeps them as numbers).
#[derive(Debug, Clone, PartialEq)]
pub struct DesignInputs {
    /// F_lo \[N\] as typed.
    pub lo: String,
    /// F_hi \[N\] as typed.
    pub hi: String,
    /// Tolerance \[µm\] as typed.
    pub tol: String,
}

impl Default for DesignInputs {
    fn default() -> Self {
        DesignInputs::from(DesignLink::default())
    }
}

impl From<DesignLink> for DesignInputs {
    fn from(d: DesignLink) -> Self {
        let [lo, hi, tol] = d.query_pairs().map(|(_, v)| v);
        DesignInputs { lo, hi, tol }
    }
}

/// The map's state.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct MapModel {
    /// Pool size (set from `navigator.hardwareConcurrency` at start; 0 = 2).
    pub pool_size: usize,
    /// The members (empty until first needed).
    pub members: Vec<Member>,
    /// Starts so far (each start gets a new number).
    pub starts: u32,
    /// Members restarted after a loss.
    pub restarts: u32,
    /// Job numbers handed out so far.
    pub jobs: u64,
    /// The running (or finished) map's job number.
    pub map_job: u64,
    /// The design being computed: its job number.
    pub design_job: Option<u64>,
    /// The parameters the cells belong to ([`map_key`]).
    pub for_params: Option<Params>,
    /// The grid.
    pub spec: Option<MapSpec>,
    /// `n²` cells, row by row; `None` = not yet.
    pub cells: Vec<Option<MapCell>>,
    /// Threshold points (x_n, k_m) in row order.
    pub threshold: Vec<(f64, Option<f64>)>,
    /// Work not yet given to a member.
    pub queue: VecDeque<Task>,
    /// When the map was (re)started \[ms\].
    pub started_ms: f64,
    /// Time from start to the first drawn picture / to all cells \[ms\].
    pub first_ms: Option<f64>,
    /// See `first_ms`.
    pub done_ms: Option<f64>,
    /// Where the map was last drawn (from the DOM side), for picking.
    pub layout: Option<MapLayout>,
    /// The hovered cell.
    pub hover: Option<(usize, usize)>,
    /// The keyboard cursor cell.
    pub cursor: Option<(usize, usize)>,
    /// Redraw wanted (throttled).
    pub dirty: bool,
    /// A throttled redraw timer is armed.
    pub draw_timer: bool,
    /// When the map was last drawn \[ms\].
    pub drawn_at: f64,
    /// (k_m, x_n) of the last drawn crosshair.
    pub drawn_current: Option<(f64, f64)>,
    /// The design inputs.
    pub design: DesignInputs,
    /// The last design and its load range \[N\].
    pub result: Option<(Design, f64, f64)>,
    /// The last design problem: the field id and the message.
    pub design_error: Option<(String, String)>,
    /// Time of the last design, from the click to the answer \[ms\].
    pub design_ms: Option<f64>,
    /// When the design was asked for \[ms\].
    pub design_asked_ms: f64,
    /// The range and tolerance the running design was asked for (as the fields read
    /// when the button was pressed; typing meanwhile does not change them).
    pub design_asked: Option<DesignLink>,
}

impl MapModel {
    /// Computed cells.
    pub fn done(&self) -> usize {
        self.cells.iter().flatten().count()
    }

    /// Progress in percent (0 … 100; 100 only when every cell is in).
    pub fn percent(&self) -> u32 {
        let total = self.cells.len();
        if total == 0 {
            return 0;
        }
        let done = self.done();
        if done == total {
            100
        } else {
            ((done * 100) / total).min(99) as u32
        }
    }

    /// A new job number.
    pub fn next_job(&mut self) -> u64 {
        self.jobs += 1;
        self.jobs
    }

    /// Forget the running map and queue a new one for `key` at `now_ms`.
    pub fn restart(&mut self, key: Params, now_ms: f64) {
        let spec = MapSpec::new(MAP_CELLS);
        self.map_job = self.next_job();
        self.for_params = Some(key);
        self.spec = Some(spec);
        self.cells = vec![None; spec.n * spec.n];
        self.threshold.clear();
        self.queue.retain(|t| matches!(t, Task::Design(..)));
        for level in coarse_to_fine(spec.n) {
            for chunk in level.chunks(BATCH) {
                self.queue.push_back(Task::Cells(chunk.to_vec()));
            }
        }
        let rows: Vec<usize> = (0..THRESHOLD_ROWS).collect();
        for chunk in rows.chunks(THRESHOLD_BATCH) {
            self.queue.push_back(Task::Threshold(chunk.to_vec()));
        }
        self.started_ms = now_ms;
        self.first_ms = None;
        self.done_ms = None;
        self.dirty = true;
    }

    /// Give queued work to idle ready members (jobs for `params`).
    pub fn dispatch(&mut self, params: &Params, out: &mut Vec<PoolFx>) {
        for member in 0..self.members.len() {
            if !self.members[member].ready || self.members[member].task.is_some() {
                continue;
            }
            let Some(task) = self.queue.pop_front() else {
                return;
            };
            let job_no = match task {
                Task::Design(..) => self.design_job.unwrap_or(0),
                _ => self.map_job,
            };
            let job = self.job(job_no, params, &task);
            self.members[member].task = Some((job_no, task));
            out.push(PoolFx::Post {
                member,
                job: Box::new(job),
            });
        }
    }

    fn job(&self, job: u64, params: &Params, task: &Task) -> MapJob {
        let spec = self.spec.unwrap_or_else(|| MapSpec::new(MAP_CELLS));
        let task = match task {
            Task::Cells(cells) => MapTask::Cells {
                spec,
                cells: cells.clone(),
            },
            Task::Threshold(rows) => MapTask::Threshold {
                spec: MapSpec {
                    n: THRESHOLD_ROWS,
                    ..spec
                },
                rows: rows.clone(),
            },
            &Task::Design(load_min, load_max, tol) => {
                MapTask::Design(aeropad_model::design::DesignRequest {
                    load_min,
                    load_max,
                    tol,
                })
            }
        };
        MapJob {
            job,
            params: *params,
            task,
        }
    }

    /// Start the pool if it is not running.
    pub fn ensure_pool(&mut self, out: &mut Vec<PoolFx>) {
        if !self.members.is_empty() {
            return;
        }
        let n = if self.pool_size == 0 {
            2
        } else {
            self.pool_size
        };
        for member in 0..n {
            self.members.push(Member::default());
            self.respawn(member, out);
        }
    }

    /// (Re)start member `member`: its task goes back to the front of the queue.
    pub fn respawn(&mut self, member: usize, out: &mut Vec<PoolFx>) {
        self.starts += 1;
        let m = &mut self.members[member];
        if let Some((job, task)) = m.task.take() {
            let current = job == self.map_job || Some(job) == self.design_job;
            if current {
                self.queue.push_front(task);
            }
        }
        m.gen = self.starts;
        m.ready = false;
        out.push(PoolFx::Spawn {
            member,
            gen: self.starts,
        });
    }
}
