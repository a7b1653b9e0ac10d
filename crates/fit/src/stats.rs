//! Uncertainty of the fitted values: covariance s²(JᵀJ)⁻¹, correlations, Student-t
//! intervals, and the identifiability test.
//!
//! J is the Jacobian of the weighted residuals in the display values θ at the optimum
//! (central differences). JᵀJ is tested on its column-scaled form (each column of J
//! divided by its norm, so units do not matter): it is numerically singular when its
//! smallest eigenvalue is below [`SINGULAR`] × its largest. Then the covariance is not
//! defined; the correlations are taken from the pseudo-inverse, and the near-null
//! eigenvectors name the parameters that move together without changing the fit.

use nalgebra::{DMatrix, SymmetricEigen};
use statrs::distribution::{ContinuousCDF, StudentsT};

/// Smallest eigenvalue ratio of the scaled JᵀJ still taken as regular. The Jacobian is
/// accurate to ~1e-9 relative (central differences of a model solved to f64
/// resolution), so its normal matrix to ~1e-9 × its largest eigenvalue; below 1e-10 the
/// smallest eigenvalue is noise.
pub const SINGULAR: f64 = 1e-10;
/// A pair correlating beyond this in magnitude is confounded.
pub const CONFOUNDED: f64 = 0.99;
/// Component of a near-null eigenvector above which its parameter takes part in it.
const NULL_SHARE: f64 = 0.2;

/// The covariance analysis of one optimum.
#[derive(Debug, Clone)]
pub struct Uncertainty {
    /// Covariance of θ (display units²), `None` if JᵀJ is singular.
    pub covariance: Option<DMatrix<f64>>,
    /// Correlation matrix (from the pseudo-inverse if singular); `None` entries where a
    /// parameter has no variance at all.
    pub correlation: Vec<Vec<Option<f64>>>,
    /// Whether JᵀJ is numerically singular.
    pub singular: bool,
    /// Pairs (i, j), i < j, with |corr| > [`CONFOUNDED`] or sharing a null direction.
    pub confounded: Vec<(usize, usize)>,
    /// Parameters that alone span a null direction (no effect on the fit at all).
    pub inert: Vec<usize>,
}

/// The two-sided 95 % Student-t factor t(0.975, dof); `None` for dof = 0.
pub fn t95(dof: usize) -> Option<f64> {
    let t = StudentsT::new(0.0, 1.0, dof as f64).ok()?;
    Some(t.inverse_cdf(0.975))
}

/// The analysis of weighted Jacobian `j` (m × p) with residual variance `s2`.
pub fn uncertainty(j: &DMatrix<f64>, s2: f64) -> Uncertainty {
    let p = j.ncols();
    let norms: Vec<f64> = (0..p).map(|k| j.column(k).norm()).collect();
    let scaled = DMatrix::from_fn(j.nrows(), p, |i, k| {
        if norms[k] > 0.0 {
            j[(i, k)] / norms[k]
        } else {
            0.0
        }
    });
    let eig = SymmetricEigen::new(scaled.transpose() * &scaled);
    let top = eig.eigenvalues.iter().copied().fold(0.0, f64::max);
    let null: Vec<usize> = (0..p)
        .filter(|&k| !(eig.eigenvalues[k] > SINGULAR * top))
        .collect();
    let singular = !null.is_empty() || norms.iter().any(|&n| !(n > 0.0));
    // (JᵀJ)⁻¹ = D⁻¹ (Sᵀ S)⁺ D⁻¹, with the null directions dropped from the inverse.
    let mut inv_scaled = DMatrix::zeros(p, p);
    for k in (0..p).filter(|k| !null.contains(k)) {
        let v = eig.eigenvectors.column(k);
        inv_scaled += (v * v.transpose()) / eig.eigenvalues[k];
    }
    let cov = DMatrix::from_fn(p, p, |a, b| s2 * inv_scaled[(a, b)] / (norms[a] * norms[b]));
    let correlation = correlations(&inv_scaled);
    let mut confounded = Vec::new();
    for a in 0..p {
        for b in a + 1..p {
            let high = correlation[a][b].is_some_and(|c| c.abs() > CONFOUNDED);
            let shared = null.iter().any(|&k| {
                let v = eig.eigenvectors.column(k);
                v[a].abs() > NULL_SHARE && v[b].abs() > NULL_SHARE
            });
            if high || shared {
                confounded.push((a, b));
            }
        }
    }
    let inert = (0..p)
        .filter(|&a| {
            !(norms[a] > 0.0)
                || null
                    .iter()
                    .any(|&k| eig.eigenvectors.column(k)[a].abs() > 1.0 - NULL_SHARE)
        })
        .collect();
    Uncertainty {
        covariance: (!singular).then_some(cov),
        correlation,
        singular,
        confounded,
        inert,
    }
}

/// Correlations of a (pseudo-)covariance; `None` where a variance is not positive.
fn correlations(c: &DMatrix<f64>) -> Vec<Vec<Option<f64>>> {
    let p = c.nrows();
    (0..p)
        .map(|a| {
            (0..p)
                .map(|b| {
                    let d = (c[(a, a)] * c[(b, b)]).sqrt();
                    (d > 0.0 && d.is_finite()).then(|| (c[(a, b)] / d).clamp(-1.0, 1.0))
                })
                .collect()
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn t_quantiles_match_the_tables() {
        // Standard tables: t(0.975; 1) = 12.706, t(0.975; 10) = 2.228, large dof → 1.960.
        assert!((t95(1).unwrap() - 12.7062).abs() < 1e-3);
        assert!((t95(10).unwrap() - 2.2281).abs() < 1e-3);
        assert!((t95(100_000).unwrap() - 1.95997).abs() < 1e-3);
        assert_eq!(t95(0), None);
    }

    #[test]
    fn straight_line_covariance_is_the_textbook_one() {
        // y = a + b x at x = 0, 1, 2, 3 with unit weights: (JᵀJ)⁻¹ = [[7, -3], [-3, 2]] / 10.
        let j = DMatrix::from_row_slice(4, 2, &[1., 0., 1., 1., 1., 2., 1., 3.]);
        let u = uncertainty(&j, 1.0);
        let c = u.covariance.unwrap();
        assert!((c[(0, 0)] - 0.7).abs() < 1e-12 && (c[(0, 1)] + 0.3).abs() < 1e-12);
        assert!((c[(1, 1)] - 0.2).abs() < 1e-12);
        let r = u.correlation[0][1].unwrap();
        assert!((r + 0.3 / (0.7f64 * 0.2).sqrt()).abs() < 1e-12);
        assert!(!u.singular && u.confounded.is_empty());
    }

    #[test]
    fn proportional_columns_are_singular_and_confounded() {
        // The second parameter acts as −2 × the first (like ln d_m against ln k_m).
        let j = DMatrix::from_row_slice(
            4,
            3,
            &[1., -2., 0.5, 2., -4., 0.1, 3., -6., -0.3, 4., -8., 0.9],
        );
        let u = uncertainty(&j, 1.0);
        assert!(u.singular && u.covariance.is_none());
        assert_eq!(u.confounded, vec![(0, 1)]);
        assert!(u.inert.is_empty());
        // A parameter with no effect at all is inert.
        let j = DMatrix::from_row_slice(3, 2, &[1., 0., 2., 0., 3., 0.]);
        assert_eq!(uncertainty(&j, 1.0).inert, vec![1]);
    }
}
