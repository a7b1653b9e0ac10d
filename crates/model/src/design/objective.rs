//! The one objective of a load range: trace the curve of a parameter set and read the
//! spread of all its equilibrium gaps over \[F_lo, F_hi\] ([`super::band::gap_range`]).
//! The nominal search ([`super::optimise`]) minimises it; a tolerance study evaluates it
//! at every drawn part. Both call [`range_curve`], so they agree bit for bit.

use super::band::{gap_range, GapRange};
use crate::error::SolveError;
use crate::params::Params;
use crate::steady::{CurveOptions, SteadyCurve, Tracer};

/// A curve traced for a load range and what it says about the range.
#[derive(Debug, Clone, PartialEq)]
pub struct RangeCurve {
    /// The traced characteristic.
    pub curve: SteadyCurve,
    /// All equilibrium gaps at loads in the range; `None` if the curve does not carry
    /// every load of the range (no equilibrium somewhere in it).
    pub gaps: Option<GapRange>,
}

impl RangeCurve {
    /// The gap spread over the range \[m\]; `None` without an equilibrium everywhere.
    pub fn spread(&self) -> Option<f64> {
        self.gaps.map(|g| g.spread())
    }
}

/// Trace the curve of `params` at resolution `opts` and read its gaps over
/// \[`lo`, `hi`\] \[N\]. Errors are those of the tracer (parameters, solver).
pub fn range_curve(
    params: &Params,
    lo: f64,
    hi: f64,
    opts: &CurveOptions,
) -> Result<RangeCurve, SolveError> {
    let curve = Tracer::new(params)?.curve(opts)?;
    let gaps = gap_range(&curve, lo, hi);
    Ok(RangeCurve { curve, gaps })
}

/// The objective value of `params` over \[`lo`, `hi`\]: the spread \[m\], +∞ if the curve
/// cannot be traced or does not carry every load of the range.
pub fn range_spread(params: &Params, lo: f64, hi: f64, opts: &CurveOptions) -> f64 {
    range_curve(params, lo, hi, opts)
        .ok()
        .and_then(|r| r.spread())
        .unwrap_or(f64::INFINITY)
}
