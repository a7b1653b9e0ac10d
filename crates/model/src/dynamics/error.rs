//! Why a dynamics computation fails, and the rule checks every dynamics config's
//! `validate` shares. Kept apart from the module's front file so that the transient,
//! stability and stiffness files depend on it without depending on each other.

use crate::error::SolveError;
use thiserror::Error;

/// The one rule check of every dynamics config's `validate`: `Ok` when `ok`, else the
/// [`DynamicsError::Config`] naming `field` with `rule`.
pub(crate) fn check(
    ok: bool,
    field: &'static str,
    rule: &'static str,
) -> Result<(), DynamicsError> {
    if ok {
        Ok(())
    } else {
        Err(DynamicsError::Config { field, rule })
    }
}

/// A positive, finite setting, or the config error naming `field`.
pub(crate) fn positive_finite(field: &'static str, v: f64) -> Result<(), DynamicsError> {
    check(
        v > 0.0 && v.is_finite(),
        field,
        "must be positive and finite",
    )
}

/// A range `lo` < `hi` of positive, finite settings, or the config error naming the
/// first bad field (`hi_rule` says what `hi` must be).
pub(crate) fn positive_range(
    (lo_field, lo): (&'static str, f64),
    (hi_field, hi): (&'static str, f64),
    hi_rule: &'static str,
) -> Result<(), DynamicsError> {
    positive_finite(lo_field, lo)?;
    check(hi > lo && hi.is_finite(), hi_field, hi_rule)
}

/// Why a dynamics computation could not produce a result. (Touchdown is not an error:
/// it is [`Outcome::Touchdown`](crate::dynamics::Outcome::Touchdown).)
#[derive(Debug, Clone, PartialEq, Error)]
pub enum DynamicsError {
    /// Bad parameters, or no equilibrium carries the requested load.
    #[error(transparent)]
    Solve(#[from] SolveError),
    /// A setting of the run is invalid.
    #[error("`{field}` {rule}")]
    Config {
        /// The setting (or argument) at fault.
        field: &'static str,
        /// The rule it broke.
        rule: &'static str,
    },
    /// The adaptive step size fell to rounding level.
    #[error("transient: the step size underflowed at t = {t} s")]
    StepUnderflow {
        /// Time reached \[s\].
        t: f64,
    },
    /// The step budget ran out.
    #[error("transient: more than {max_steps} steps needed (stopped at t = {t} s)")]
    TooManySteps {
        /// The budget.
        max_steps: usize,
        /// Time reached \[s\].
        t: f64,
    },
    /// A fixed-step run left the model's domain (non-finite or non-positive pressures).
    #[error("transient: the fixed-step run diverged at t = {t} s (step too large)")]
    Diverged {
        /// Time reached \[s\].
        t: f64,
    },
    /// The eigenvalue iteration did not converge (or the Jacobian is not finite).
    #[error("stability: the eigenvalue iteration did not converge")]
    Eigen,
}

impl DynamicsError {
    /// The parameter key or setting this error is about, if any.
    pub fn field(&self) -> Option<&str> {
        match self {
            DynamicsError::Solve(SolveError::Param(e)) => Some(e.key()),
            DynamicsError::Config { field, .. } => Some(field),
            _ => None,
        }
    }
}
