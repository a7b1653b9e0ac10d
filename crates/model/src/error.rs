//! Typed errors of the solvers. Parameter errors name their key; solver errors say
//! which step failed, so the edges (CLI, page) can turn them into one clear line.

use crate::params::ParamError;
use thiserror::Error;

/// Why a computation could not produce a result.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum SolveError {
    /// A parameter is invalid.
    #[error(transparent)]
    Param(#[from] ParamError),
    /// An input is outside where the equations apply.
    #[error("outside the model's domain: {what}")]
    OutOfDomain {
        /// What was violated.
        what: &'static str,
    },
    /// A root find or iteration did not converge.
    #[error("solver did not converge: {what}")]
    NoConvergence {
        /// Which step.
        what: &'static str,
    },
    /// No equilibrium carries the requested load.
    #[error("no equilibrium carries {load_n} N (the curve spans {min_n:.3} … {max_n:.3} N)")]
    LoadOutOfRange {
        /// Requested load \[N\].
        load_n: f64,
        /// Smallest load on the curve \[N\].
        min_n: f64,
        /// Largest load on the curve \[N\].
        max_n: f64,
    },
    /// The curve has fewer points than needed in the gap window.
    #[error("the steady curve could not be resolved: {what}")]
    Unresolved {
        /// What was missing.
        what: &'static str,
    },
    /// The paper's time-stepping procedure did not settle.
    #[error(
        "the paper's procedure did not settle at load {load_n:.3} N within {steps} Euler steps"
    )]
    NotSettled {
        /// External load being settled \[N\].
        load_n: f64,
        /// Steps taken.
        steps: u64,
    },
    /// Tuning found no setting in the searched range.
    #[error("tuning: {what}")]
    NoTuning {
        /// Why.
        what: String,
    },
}
