//! Variance-based sensitivity by the Saltelli design: for N rows of two independent
//! sample matrices A and B and, for each input i, AB_i (A with column i from B), the
//! first-order index by Saltelli et al. (2010, Table 2 (b)),
//! S_i = (1/N) Σ f(B)_j (f(AB_i)_j − f(A)_j) / V, and the total index by Jansen (1999,
//! Table 2 (f) there), S_Ti = (1/2N) Σ (f(A)_j − f(AB_i)_j)² / V, V the variance of
//! f over all A and B rows. f(B) is centred on the mean of f over A and B first: the
//! estimator's expectation is unchanged (E[f(AB_i) − f(A)] = 0) but its variance no
//! longer grows with the square of f's mean (a gap spread of 0.4 ± 0.05 µm would
//! otherwise be mostly mean).
//!
//! Saltelli, Annoni, Azzini, Campolongo, Ratto, Tarantola: "Variance based sensitivity
//! analysis of model output. Design and estimator for the total sensitivity index",
//! Computer Physics Communications 181 (2010) 259–270.

use serde::Serialize;

/// First-order and total Sobol indices of each input.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SobolIndices {
    /// S_i per input.
    pub first: Vec<f64>,
    /// S_Ti per input.
    pub total: Vec<f64>,
}

/// The indices from f(A) (`fa`), f(B) (`fb`) and f(AB_i) (`fab[i]`), all of length N;
/// `None` if N < 2, lengths differ or f does not vary.
pub fn sobol_indices(fa: &[f64], fb: &[f64], fab: &[Vec<f64>]) -> Option<SobolIndices> {
    let n = fa.len();
    if n < 2 || fb.len() != n || fab.iter().any(|c| c.len() != n) {
        return None;
    }
    let all = fa.iter().chain(fb);
    let mean = all.clone().sum::<f64>() / (2 * n) as f64;
    let var = all.map(|y| (y - mean) * (y - mean)).sum::<f64>() / (2 * n - 1) as f64;
    if !(var > 0.0) {
        return None;
    }
    let nf = n as f64;
    let first = fab
        .iter()
        .map(|c| (0..n).map(|j| (fb[j] - mean) * (c[j] - fa[j])).sum::<f64>() / nf / var)
        .collect();
    let total = fab
        .iter()
        .map(|c| (0..n).map(|j| (fa[j] - c[j]).powi(2)).sum::<f64>() / (2.0 * nf) / var)
        .collect();
    Some(SobolIndices { first, total })
}
