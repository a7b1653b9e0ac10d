//! The statistics of a study, each generic over plain numbers so it can be checked on
//! cases with known answers: the Wilson interval of a proportion, sample quantiles,
//! Spearman's rank correlation and the Saltelli estimators of Sobol indices.

pub mod quantile;
pub mod rank;
pub mod sobol;
pub mod wilson;

pub use quantile::quantile;
pub use rank::spearman;
pub use sobol::{sobol_indices, SobolIndices};
pub use wilson::{wilson, Z95};
