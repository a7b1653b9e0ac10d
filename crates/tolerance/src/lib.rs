//! Tolerance analysis of the valve-fed pad: built parts are never nominal. For a nominal
//! parameter set, a half-width per toleranced key, a load range and a spec on the gap
//! spread, how many parts hold the gap within spec (yield, with its Wilson interval),
//! how the gap spreads (quantiles, a 5–95 % band over the range), and which tolerance
//! matters (Spearman ρ; first-order and total Sobol indices).
//!
//! Three stages, so any pool (threads, the page's workers, a cluster) can split the
//! work and get the same answer:
//! 1. [`draw`]`(study, range)`: the samples with indices in `range`, each a pure
//!    function of (seed, its part): see [`draw`](mod@draw) for the A/B/AB layout.
//! 2. [`evaluate`]`(study, &samples)`: each sample's spread (the function `aeropad
//!    design` minimises, [`aeropad_model::design::range_curve`]), least stiffness, pass,
//!    gaps at the band loads.
//! 3. [`summarise`]`(study, &results)`: the [`Report`], from results in any order.
//!
//! [`run`] is the three in one (over all cores with the `parallel` feature).
//! [`robust_design`] maximises the yield over k_m and x_n.

pub mod draw;
pub mod error;
pub mod evaluate;
pub mod normal;
mod parallel;
pub mod records;
pub mod report;
pub mod robust;
pub mod samples_file;
pub mod stats;
pub mod study;
pub mod summarise;

pub use draw::{draw, sample_at, Role, SampleSet};
pub use error::{FileError, StudyError};
pub use evaluate::{band_loads, evaluate, evaluate_one, SampleResult, BAND_LOADS};
use parallel::map_indices;
pub use records::{part_records, parts_csv_header, write_parts_csv, PartRecord};
pub use report::{GapBand, NoEquilibrium, Report, Sensitivity, SpreadQuantiles};
pub use robust::{robust_design, Candidate, RobustDesign};
pub use samples_file::parse_samples_csv;
pub use study::{check_tolerance, Dist, Source, Study, Tolerance, Width, MAX_SAMPLES};
pub use summarise::{summarise, SENSITIVITY_METHOD};

/// A whole study: the report and every sample's result (in index order).
#[derive(Debug, Clone, PartialEq)]
pub struct Run {
    /// The report.
    pub report: Report,
    /// Each sample's result, index order.
    pub results: Vec<SampleResult>,
}

/// Draw, evaluate and summarise the whole study (samples drawn one by one inside the
/// evaluation, so no parameter sets are kept).
pub fn run(study: &Study) -> Result<Run, StudyError> {
    study.check()?;
    let loads = band_loads(study);
    let results = map_indices(study.total_samples(), |i| {
        evaluate_one(study, &sample_at(study, i), &loads)
    });
    let report = summarise(study, &results)?;
    Ok(Run { report, results })
}
