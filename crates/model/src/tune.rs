//! Tuning for quasi-static infinite stiffness: the membrane stiffness (for a given
//! x_n) or the preload x_n (for a given k_m) at which the S-bend of the load–gap
//! curve just vanishes, i.e. the two folds merge and min D along the curve is 0.

use crate::error::SolveError;
use crate::params::Params;

/// k_m \[N/m\] at which the S-bend just vanishes for the other parameters of `params`.
pub fn km_for_infinite_stiffness(params: &Params) -> Result<f64, SolveError> {
    let _ = params;
    Err(SolveError::NoTuning { what: "not implemented yet".into() })
}

/// x_n \[m\] at which the S-bend just vanishes for the other parameters of `params`.
pub fn xn_for_infinite_stiffness(params: &Params) -> Result<f64, SolveError> {
    let _ = params;
    Err(SolveError::NoTuning { what: "not implemented yet".into() })
}
