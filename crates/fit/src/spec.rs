//! What to fit: the parameter keys, the number of starts and the seed; and why a fit
//! cannot run.

use aeropad_model::params::{self, known_keys, Key, ParamError};
use aeropad_model::SolveError;
use thiserror::Error;

/// Default number of starts of the multi-start search.
pub const DEFAULT_STARTS: usize = 8;
/// Default seed of the start points.
pub const DEFAULT_SEED: u64 = 1;
/// Most starts accepted (each is a full Levenberg–Marquardt run).
pub const MAX_STARTS: usize = 1000;

/// The fit's request: which keys of [`aeropad_model::KEYS`] are free, how many starts
/// and from which seed. Every other parameter keeps the value it has in the `Params`
/// given to [`crate::fit`].
#[derive(Debug, Clone)]
pub struct FitSpec {
    /// The free parameters, in the order given (the order of the report's correlation).
    pub keys: Vec<&'static Key>,
    /// Number of starts (≥ 1; the default 8).
    pub starts: usize,
    /// Seed of the start points (the same seed gives the same starts and result).
    pub seed: u64,
}

impl FitSpec {
    /// A spec from a comma-separated key list (`km,xn,xbp`), with the default starts
    /// and seed.
    pub fn parse(list: &str) -> Result<FitSpec, FitError> {
        Ok(FitSpec {
            keys: parse_keys(list)?,
            starts: DEFAULT_STARTS,
            seed: DEFAULT_SEED,
        })
    }

    /// Same spec, `starts` starts.
    pub fn with_starts(self, starts: usize) -> FitSpec {
        FitSpec { starts, ..self }
    }

    /// Same spec, seed `seed`.
    pub fn with_seed(self, seed: u64) -> FitSpec {
        FitSpec { seed, ..self }
    }

    /// The free keys' names.
    pub fn key_names(&self) -> Vec<&'static str> {
        self.keys.iter().map(|k| k.key).collect()
    }
}

/// Parse a comma-separated list of parameter keys: each must be in the key table, be
/// continuous (not the orifice count `n`) and appear once.
pub fn parse_keys(list: &str) -> Result<Vec<&'static Key>, FitError> {
    let mut keys: Vec<&'static Key> = Vec::new();
    for name in list.split(',').map(str::trim) {
        if name.is_empty() {
            return Err(FitError::EmptyKey);
        }
        let k = params::key(name).ok_or_else(|| FitError::UnknownKey {
            key: name.chars().take(40).collect(),
            known: known_keys(),
        })?;
        if k.integer {
            return Err(FitError::NotContinuous { key: k.key });
        }
        if keys.iter().any(|q| q.key == k.key) {
            return Err(FitError::RepeatedKey { key: k.key });
        }
        keys.push(k);
    }
    Ok(keys)
}

/// Why a fit could not run or produced no result.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum FitError {
    /// A key of the fit list is not in the key table.
    #[error("unknown parameter `{key}` to fit (known: {known})")]
    UnknownKey {
        /// The key as given.
        key: String,
        /// The known keys.
        known: String,
    },
    /// An empty entry in the key list (`km,,xn`).
    #[error("an empty parameter name in the list of parameters to fit")]
    EmptyKey,
    /// A key given twice.
    #[error("`{key}` is named twice in the list of parameters to fit")]
    RepeatedKey {
        /// The key.
        key: &'static str,
    },
    /// A whole-number parameter (the orifice count) cannot be fitted continuously.
    #[error("`{key}` is a whole number and cannot be fitted; set it instead")]
    NotContinuous {
        /// The key.
        key: &'static str,
    },
    /// Fewer data rows than fitted parameters + 2.
    #[error("{points} data rows for {params} fitted parameters: at least {needed} rows are needed (parameters + 2)")]
    TooFewPoints {
        /// Rows in the data.
        points: usize,
        /// Fitted parameters.
        params: usize,
        /// Rows needed.
        needed: usize,
    },
    /// Zero starts, or more than [`MAX_STARTS`].
    #[error("{starts} starts; between 1 and {MAX_STARTS} are allowed")]
    Starts {
        /// The number given.
        starts: usize,
    },
    /// The fixed parameters are invalid.
    #[error(transparent)]
    Param(#[from] ParamError),
    /// The model cannot trace a curve at the given parameters.
    #[error(transparent)]
    Solve(#[from] SolveError),
    /// No start reached a finite minimum (the model could not carry the loads anywhere
    /// in the bounds).
    #[error("no start of the fit reached a minimum: the model does not carry the measured loads for any tried {keys}")]
    NoMinimum {
        /// The fitted keys, comma-separated.
        keys: String,
    },
    /// [`crate::Fitter::finish`] before any start ran.
    #[error("no start has been run yet")]
    NoStartRun,
}
