//! The paper's procedure (figure 4, MODEL.md §5): explicit Euler at Δt = 1e-7 s, an
//! initial static solution at fixed gap, then force stepping. Slow on purpose: it is
//! the reference the fast P1 sweep is checked and timed against.

use crate::error::SolveError;
use crate::params::Params;
use crate::steady::SteadyCurve;
use serde::{Deserialize, Serialize};

/// Settings of the paper's procedure.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct PaperOptions {
    /// Euler step \[s\].
    pub dt: f64,
    /// Gap of the initial static solution \[m\].
    pub h0: f64,
    /// Force step ΔF of eq 15 \[N\].
    pub delta_f: f64,
    /// Most force steps.
    pub max_steps: usize,
    /// Stop when the gap falls below this \[m\].
    pub h_min: f64,
    /// Relative change per step below which a quantity counts as settled (eq 14).
    pub tol: f64,
    /// Most Euler steps to settle one point.
    pub max_euler_per_point: u64,
}

impl Default for PaperOptions {
    fn default() -> Self {
        PaperOptions {
            dt: 1e-7,
            h0: 40e-6,
            delta_f: 10.0,
            max_steps: 200,
            h_min: 0.5e-6,
            tol: 1e-12,
            max_euler_per_point: 20_000_000,
        }
    }
}

/// Trace the valve-fed characteristic by the paper's procedure.
pub fn solve_curve_paper(params: &Params, opts: &PaperOptions) -> Result<SteadyCurve, SolveError> {
    let _ = (params, opts);
    Err(SolveError::Unresolved { what: "paper procedure not implemented yet" })
}
