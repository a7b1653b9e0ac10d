//! Stage (b): each sample's figures over the load range, from the same traced curve
//! and the same spread function as `aeropad design` ([`range_curve`]).

use crate::draw::{Role, SampleSet};
use crate::study::Study;
use aeropad_model::design::{first_gap_at, min_stiffness, range_curve, DESIGN_CURVE};
use serde::Serialize;

/// Loads at which the gap band is read: this many, evenly from F_lo to F_hi inclusive.
pub const BAND_LOADS: usize = 21;

/// The band loads of a study \[N\].
pub fn band_loads(study: &Study) -> Vec<f64> {
    let (lo, hi) = (study.load_min, study.load_max);
    (0..BAND_LOADS)
        .map(|i| lo + (hi - lo) * i as f64 / (BAND_LOADS - 1) as f64)
        .collect()
}

/// One sample's figures. SI units.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SampleResult {
    /// The sample's index (as drawn).
    pub index: usize,
    /// Its part (group).
    pub part: usize,
    /// Its row of the design.
    pub role: Role,
    /// Spread of all equilibrium gaps over the range \[m\]; `None` where some load of the
    /// range has no equilibrium on the traced curve (or the curve cannot be traced).
    pub spread: Option<f64>,
    /// The least static stiffness over the range's equilibria \[N/m\] (negative on the
    /// middle branch of an S-bend); `None` with `spread`.
    pub min_stiffness: Option<f64>,
    /// Spread within the spec (false without an equilibrium everywhere).
    pub pass: bool,
    /// The first-equilibrium gap at each band load \[m\] (A rows with a spread only;
    /// empty otherwise).
    pub gaps: Vec<f64>,
}

/// One sample evaluated.
pub fn evaluate_one(study: &Study, s: &SampleSet, loads: &[f64]) -> SampleResult {
    let traced = range_curve(&s.params, study.load_min, study.load_max, &DESIGN_CURVE).ok();
    let spread = traced.as_ref().and_then(|t| t.spread());
    let (min_k, gaps) = match (&traced, spread) {
        (Some(t), Some(_)) => {
            let k = min_stiffness(&t.curve, study.load_min, study.load_max);
            let gaps = if s.role == Role::A {
                loads
                    .iter()
                    .map(|&f| first_gap_at(&t.curve, f).unwrap_or(f64::NAN))
                    .collect()
            } else {
                Vec::new()
            };
            (k, gaps)
        }
        _ => (None, Vec::new()),
    };
    SampleResult {
        index: s.index,
        part: s.part,
        role: s.role,
        spread,
        min_stiffness: min_k,
        pass: spread.is_some_and(|x| x <= study.spec),
        gaps,
    }
}

/// Stage (b): every sample's figures, in the order given (serial: callers split the
/// samples over their own threads or workers; [`crate::run`] does with `parallel`).
pub fn evaluate(study: &Study, samples: &[SampleSet]) -> Vec<SampleResult> {
    let loads = band_loads(study);
    samples
        .iter()
        .map(|s| evaluate_one(study, s, &loads))
        .collect()
}
