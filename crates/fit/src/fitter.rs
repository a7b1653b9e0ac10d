//! The multi-start fit, start by start: [`Fitter::new`], [`Fitter::step_start`] for each
//! start (a front end can report progress and stop between starts), [`Fitter::finish`].

use crate::bounds::Bound;
use crate::data::Measurements;
use crate::finish::conclude;
use crate::lm::{run, RunEnd};
use crate::problem::Problem;
use crate::report::{FitReport, StartOutcome};
use crate::spec::{FitError, FitSpec, MAX_STARTS};
use crate::starts::halton_fractions;
use aeropad_model::Params;

/// A fit in progress.
#[derive(Debug, Clone)]
pub struct Fitter {
    pub(crate) problem: Problem,
    pub(crate) spec: FitSpec,
    /// Start points in display units, one per start.
    starts: Vec<Vec<f64>>,
    /// Each start's end, once run.
    pub(crate) ends: Vec<Option<RunEnd>>,
}

impl Fitter {
    /// Check the request and prepare the starts: the first is the given parameters'
    /// values of the fitted keys (clamped into range), the others a seeded Halton
    /// sequence over the keys' slider ranges, mapped as the bounds are
    /// ([`crate::starts`]); the search itself is bounded by the allowed ranges.
    pub fn new(params: &Params, data: &Measurements, spec: &FitSpec) -> Result<Fitter, FitError> {
        params.validate()?;
        let p = spec.keys.len();
        if p == 0 {
            return Err(FitError::EmptyKey);
        }
        if spec.starts == 0 || spec.starts > MAX_STARTS {
            return Err(FitError::Starts {
                starts: spec.starts,
            });
        }
        if data.len() < p + 2 {
            return Err(FitError::TooFewPoints {
                points: data.len(),
                params: p,
                needed: p + 2,
            });
        }
        let bounds: Vec<Bound> = spec.keys.iter().map(|&k| Bound::of(k)).collect();
        let given: Vec<f64> = bounds
            .iter()
            .map(|b| b.key.display(params).clamp(b.key.min, b.key.max))
            .collect();
        let mut starts = vec![given];
        for f in halton_fractions(spec.starts - 1, p, spec.seed) {
            let at = |(b, &t): (&Bound, &f64)| {
                let (lo, hi) = b.slider_fractions();
                b.at_fraction(lo + (hi - lo) * t)
            };
            starts.push(bounds.iter().zip(&f).map(at).collect());
        }
        Ok(Fitter {
            problem: Problem::new(*params, bounds, data.clone()),
            spec: spec.clone(),
            ends: vec![None; starts.len()],
            starts,
        })
    }

    /// Number of starts.
    pub fn start_count(&self) -> usize {
        self.starts.len()
    }

    /// Start values (display units) of start `i`.
    pub fn start(&self, i: usize) -> &[f64] {
        &self.starts[i]
    }

    /// Run start `i` (again, if it already ran) and return how it ended.
    /// Panics if `i` ≥ [`Fitter::start_count`].
    pub fn step_start(&mut self, i: usize) -> StartOutcome {
        let z0: Vec<f64> = self
            .problem
            .bounds
            .iter()
            .zip(&self.starts[i])
            .map(|(b, &t)| b.z(t))
            .collect();
        let end = run(&self.problem, &z0);
        self.ends[i] = Some(end);
        self.outcome(i).expect("just run")
    }

    /// How start `i` ended, if it has run.
    pub fn outcome(&self, i: usize) -> Option<StartOutcome> {
        let end = self.ends.get(i)?.as_ref()?;
        Some(StartOutcome {
            index: i,
            start: self.starts[i].clone(),
            end: self.problem.theta_of(&end.z),
            ssr: end.ssr,
            converged: end.converged,
            evaluations: end.evaluations,
        })
    }

    /// The report from the starts run so far (every start, for a complete fit): the
    /// best start refined once with noise estimated from its residuals, then the
    /// covariance there.
    pub fn finish(self) -> Result<FitReport, FitError> {
        let outcomes = (0..self.ends.len())
            .filter_map(|i| self.outcome(i))
            .collect();
        conclude(self.problem, &self.spec, &self.ends, outcomes)
    }
}

/// Fit `spec.keys` of `params` to `data`: every start, then [`Fitter::finish`].
pub fn fit(params: &Params, data: &Measurements, spec: &FitSpec) -> Result<FitReport, FitError> {
    let mut f = Fitter::new(params, data, spec)?;
    for i in 0..f.start_count() {
        f.step_start(i);
    }
    f.finish()
}
