//! The result of a fit: fitted values with standard errors and 95 % intervals in the
//! key table's display units, correlations, identifiability, residuals per column,
//! how the starts ended, and the model's prediction per data row.

use aeropad_model::Params;
use serde::ser::{SerializeMap, Serializer};
use serde::Serialize;

/// One fitted parameter (display units of its key).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FittedValue {
    /// The key (`km`).
    #[serde(skip)]
    pub key: &'static str,
    /// Best-fit value.
    pub value: f64,
    /// Standard error from s²(JᵀJ)⁻¹ (`null` when JᵀJ is numerically singular).
    pub std_error: Option<f64>,
    /// 95 % interval value ± t(0.975, n − p)·std_error (`null` with the standard error).
    pub ci95: Option<[f64; 2]>,
    /// Display unit (`N/m`, `µm`, …).
    pub unit: &'static str,
}

/// The fitted values in fit order, serialised as a JSON object keyed by parameter.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Fitted(pub Vec<FittedValue>);

impl Serialize for Fitted {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut m = s.serialize_map(Some(self.0.len()))?;
        for v in &self.0 {
            m.serialize_entry(v.key, v)?;
        }
        m.end()
    }
}

impl Fitted {
    /// The entry of `key`, if fitted.
    pub fn get(&self, key: &str) -> Option<&FittedValue> {
        self.0.iter().find(|v| v.key == key)
    }
}

/// Column name → value, in the data's column order, serialised as a JSON object.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct PerColumn(pub Vec<(&'static str, f64)>);

impl Serialize for PerColumn {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut m = s.serialize_map(Some(self.0.len()))?;
        for (k, v) in &self.0 {
            m.serialize_entry(k, v)?;
        }
        m.end()
    }
}

impl PerColumn {
    /// The value of `column`, if present.
    pub fn get(&self, column: &str) -> Option<f64> {
        self.0.iter().find(|(k, _)| *k == column).map(|&(_, v)| v)
    }
}

/// How one start of the multi-start search ended.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StartOutcome {
    /// Start index (0-based).
    pub index: usize,
    /// Start values of the fitted keys (display units).
    pub start: Vec<f64>,
    /// End values (display units).
    pub end: Vec<f64>,
    /// Weighted sum of squared residuals at the end (with the first-pass weights).
    pub ssr: f64,
    /// Whether Levenberg–Marquardt stopped on a convergence test (not on its
    /// evaluation limit or a failed model evaluation).
    pub converged: bool,
    /// Residual evaluations spent (a Jacobian counts as p + 1).
    pub evaluations: usize,
}

/// The model's prediction at one data row, in the data's column units.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RowFit {
    /// Data row, 1-based.
    pub row: usize,
    /// Measured load \[N\].
    pub load_n: f64,
    /// Whether the fitted curve carries this load (else the nearest end of the curve
    /// was used).
    pub on_curve: bool,
    /// Number of equilibria (branches) of the fitted curve at this load.
    pub branches: usize,
    /// Predicted value per measured column (same order as the data's series).
    pub predicted: Vec<f64>,
    /// Measured − predicted, per measured column.
    pub residual: Vec<f64>,
}

/// The full result of [`crate::fit`] / [`crate::Fitter::finish`]. Its JSON is the
/// CLI's output (fields without `skip`).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FitReport {
    /// Fitted values (display units), keyed by parameter in fit order.
    pub fitted: Fitted,
    /// Correlation matrix of the fitted parameters (fit order; `null` entries where
    /// the covariance is not defined).
    pub correlation: Vec<Vec<Option<f64>>>,
    /// False when a pair correlates beyond 0.99 in magnitude or JᵀJ is numerically singular.
    pub identifiable: bool,
    /// Pairs of parameters this data cannot tell apart.
    pub confounded: Vec<[&'static str; 2]>,
    /// One sentence on which parameters cannot be told apart and why (`null` if identifiable).
    pub explanation: Option<String>,
    /// RMS of measured − predicted per column (its unit).
    pub residual_rms: PerColumn,
    /// Standard deviation used for each column (from `_sd` columns as their RMS, or
    /// estimated from the residuals).
    pub noise: PerColumn,
    /// Columns whose noise was estimated from the residuals (no `_sd` column).
    pub noise_estimated: Vec<&'static str>,
    /// Data rows.
    pub points: usize,
    /// Residuals n (rows × measured columns); degrees of freedom n − p.
    pub residuals: usize,
    /// Weighted sum of squared residuals at the optimum (final weights).
    pub ssr: f64,
    /// s² = SSR / (n − p).
    pub s2: f64,
    /// Starts run.
    pub starts: usize,
    /// Starts that ended at the best minimum (weighted SSR within 1e-6 relative).
    pub starts_at_best: usize,
    /// Starts that converged elsewhere (another local minimum).
    pub starts_elsewhere: usize,
    /// Starts that did not converge (evaluation limit, or no curve carrying the loads).
    pub starts_failed: usize,
    /// Whether the best start converged (and so the reported minimum is one).
    pub converged: bool,
    /// Each start's outcome.
    #[serde(skip)]
    pub start_outcomes: Vec<StartOutcome>,
    /// Prediction and residual per data row.
    #[serde(skip)]
    pub rows: Vec<RowFit>,
    /// The parameters with the fitted values set (SI): for "apply" in a front end.
    #[serde(skip)]
    pub params: Params,
}
