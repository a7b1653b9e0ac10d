//! The design map's and the optimiser's part of the protocol (version 4): the page's
//! pool of map workers sends [`MapJob`]s (a batch of cells, a few rows of the threshold
//! line, or one design), each answered by one [`MapAnswer`] with the same `job`. Each
//! cell is independent ([`aeropad_model::design::MapSpec::cell`]), so any member can
//! take any batch; cancelling a map is the page ignoring answers of an old `job`.

use crate::error::WorkerError;
use aeropad_model::design::{design, Design, DesignRequest, MapCell, MapSpec};
use aeropad_model::params::Params;
use serde::{Deserialize, Serialize};

/// Most cells one batch may ask for.
pub const MAX_BATCH: usize = 4096;

/// What one pool member is asked to compute.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MapJob {
    /// Job number (the page's map generation); echoed in the answer.
    pub job: u64,
    /// The configuration; k_m and x_n are taken from the spec's cells.
    pub params: Params,
    /// What to compute.
    pub task: MapTask,
}

/// The work of a [`MapJob`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum MapTask {
    /// These cells (i, j) of `spec`.
    Cells {
        /// The grid.
        spec: MapSpec,
        /// Cell indices (k_m index, x_n index).
        cells: Vec<(usize, usize)>,
    },
    /// The threshold line at these rows of `spec` (tune's k_m per row's x_n).
    Threshold {
        /// The grid whose rows are used.
        spec: MapSpec,
        /// Row indices.
        rows: Vec<usize>,
    },
    /// The optimiser for a load range.
    Design(DesignRequest),
}

/// The answer to a [`MapJob`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum MapResult {
    /// Cells computed, with their indices.
    Cells(Vec<(usize, usize, MapCell)>),
    /// Threshold points (x_n \[m\], k_m \[N/m\] or none).
    Threshold(Vec<(f64, Option<f64>)>),
    /// The design found.
    Design(Design),
    /// The design request cannot be met: the input at fault and the message.
    DesignRefused {
        /// `load_min`, `load_max`, `tol` or a parameter key.
        field: String,
        /// One line for the user.
        message: String,
    },
    /// The job failed (a parameter or the solver).
    Failed(WorkerError),
}

/// The answer, carried by a [`crate::protocol::FromWorker::Map`] message.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MapAnswer {
    /// The job's number.
    pub job: u64,
    /// What came out.
    pub result: MapResult,
    /// Computing time inside the worker \[ms\].
    pub ms: f64,
}

/// Compute `job` (pure; `clock` in ms as in [`crate::compute::handle`]), answered as
/// [`crate::protocol::FromWorker::Map`] by the caller.
pub fn run(job: &MapJob, clock: &dyn Fn() -> f64) -> MapAnswer {
    let t0 = clock();
    let result = compute(job);
    MapAnswer {
        job: job.job,
        result,
        ms: clock() - t0,
    }
}

fn compute(job: &MapJob) -> MapResult {
    if let Err(e) = job.params.validate() {
        return MapResult::Failed(WorkerError::from_param(&e, None));
    }
    match &job.task {
        MapTask::Cells { spec, cells } => {
            if cells.len() > MAX_BATCH || cells.iter().any(|&(i, j)| i >= spec.n || j >= spec.n) {
                return MapResult::Failed(WorkerError::protocol(format!(
                    "a map batch holds at most {MAX_BATCH} cells inside its {0}×{0} grid",
                    spec.n
                )));
            }
            let mut out = Vec::with_capacity(cells.len());
            for &(i, j) in cells {
                match spec.cell(&job.params, i, j) {
                    Ok(c) => out.push((i, j, c)),
                    Err(e) => return MapResult::Failed(WorkerError::from_solve(&e, None)),
                }
            }
            MapResult::Cells(out)
        }
        MapTask::Threshold { spec, rows } => MapResult::Threshold(
            rows.iter()
                .filter(|&&j| j < spec.n)
                .map(|&j| {
                    let xn = spec.xn(j);
                    (xn, aeropad_model::design::threshold_km(&job.params, xn))
                })
                .collect(),
        ),
        MapTask::Design(req) => match design(&job.params, req) {
            Ok(d) => MapResult::Design(d),
            Err(e) => MapResult::DesignRefused {
                field: e.field().to_string(),
                message: e.to_string(),
            },
        },
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use aeropad_model::design::MapSpec;

    fn clock() -> f64 {
        0.0
    }

    #[test]
    fn cells_batch_matches_the_model_cell() {
        let spec = MapSpec::new(8);
        let params = Params::default();
        let job = MapJob {
            job: 7,
            params,
            task: MapTask::Cells {
                spec,
                cells: vec![(0, 0), (5, 3)],
            },
        };
        let a = run(&job, &clock);
        assert_eq!(a.job, 7);
        let MapResult::Cells(cells) = a.result else {
            panic!("not cells: {:?}", a.result);
        };
        assert_eq!(cells.len(), 2);
        assert_eq!(cells[1].2, spec.cell(&params, 5, 3).unwrap());
    }

    #[test]
    fn out_of_grid_batch_is_refused() {
        let job = MapJob {
            job: 1,
            params: Params::default(),
            task: MapTask::Cells {
                spec: MapSpec::new(4),
                cells: vec![(4, 0)],
            },
        };
        let a = run(&job, &clock);
        assert!(matches!(a.result, MapResult::Failed(_)));
    }

    #[test]
    fn bad_design_names_the_field() {
        let job = MapJob {
            job: 2,
            params: Params::default(),
            task: MapTask::Design(DesignRequest {
                load_min: 250.0,
                load_max: 150.0,
                tol: 0.2e-6,
            }),
        };
        let a = run(&job, &clock);
        assert!(
            matches!(&a.result, MapResult::DesignRefused { field, .. } if field == "load_min"),
            "{:?}",
            a.result
        );
    }
}
