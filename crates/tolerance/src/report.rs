//! The report of a study, in display units (µm, N, N/µm) with the unit in every field
//! name, ready for JSON.

use crate::study::Dist;
use serde::Serialize;

/// Quantiles of the spread over the parts that have an equilibrium over the whole range.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SpreadQuantiles {
    /// Parts counted (with an equilibrium everywhere in the range).
    pub count: usize,
    /// 5 % quantile \[µm\].
    pub q05_um: Option<f64>,
    /// Median \[µm\].
    pub q50_um: Option<f64>,
    /// 95 % quantile \[µm\].
    pub q95_um: Option<f64>,
}

/// The 5 / 50 / 95 % band of the first-equilibrium gap at evenly spaced loads.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct GapBand {
    /// The loads \[N\], F_lo … F_hi.
    pub load_n: Vec<f64>,
    /// 5 % quantile of h at each load \[µm\].
    pub h05_um: Vec<Option<f64>>,
    /// Median of h \[µm\].
    pub h50_um: Vec<Option<f64>>,
    /// 95 % quantile of h \[µm\].
    pub h95_um: Vec<Option<f64>>,
}

/// Parts without an equilibrium somewhere in the range (counted as failing).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct NoEquilibrium {
    /// How many.
    pub count: usize,
    /// Their share of the parts.
    pub share: f64,
}

/// How much one varied key drives the spread.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Sensitivity {
    /// The key.
    pub key: &'static str,
    /// Its display unit.
    pub unit: &'static str,
    /// The half-width in display units (`None` for a samples file's column).
    pub half_width: Option<f64>,
    /// Spearman's rank correlation of the key with the spread over the parts.
    pub spearman: Option<f64>,
    /// First-order Sobol index of the spread (Saltelli 2010).
    pub sobol_first: Option<f64>,
    /// Total Sobol index of the spread (Jansen 1999).
    pub sobol_total: Option<f64>,
}

/// Everything a study found.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Report {
    /// Parts (Monte-Carlo population: the A rows, or the file's rows).
    pub parts: usize,
    /// Model evaluations (curves traced) in all.
    pub evaluations: usize,
    /// The seed of the streams.
    pub seed: u64,
    /// The distribution of the toleranced keys.
    pub dist: Dist,
    /// Lower end of the load range \[N\].
    pub load_min_n: f64,
    /// Upper end \[N\].
    pub load_max_n: f64,
    /// The spec: the largest allowed gap spread \[µm\].
    pub spec_um: f64,
    /// The nominal design's spread \[µm\] (`None` without an equilibrium everywhere).
    pub nominal_spread_um: Option<f64>,
    /// Parts within spec.
    pub passed: usize,
    /// Share of the parts within spec.
    #[serde(rename = "yield")]
    pub yield_share: f64,
    /// 95 % Wilson interval of the yield \[lo, hi\].
    pub yield_ci95: [f64; 2],
    /// Parts with no equilibrium somewhere in the range.
    pub no_equilibrium: NoEquilibrium,
    /// Quantiles of the spread.
    pub spread_um: SpreadQuantiles,
    /// The least stiffness over the range: the 5 % quantile over the parts \[N/µm\].
    pub min_stiffness_q05_n_per_um: Option<f64>,
    /// The gap band.
    pub gap_band: GapBand,
    /// The varied keys, most influential first (by first-order Sobol index where
    /// computed, else by |Spearman ρ|).
    pub sensitivity: Vec<Sensitivity>,
    /// The measures used, in words.
    pub sensitivity_method: &'static str,
    /// Parts whose d + 2 design rows all had a spread (the Sobol indices' N).
    pub sobol_parts: usize,
}
