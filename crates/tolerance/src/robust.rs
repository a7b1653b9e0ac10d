//! Design for yield: the (k_m, x_n) within the slider ranges that maximises the share of
//! parts within spec (ties broken by the 95 % spread quantile), every candidate judged on
//! the same parts (common random numbers: part g has the same uniforms at every
//! candidate, so two candidates differ by the design alone, not by the draw).
//!
//! Search: the candidate the study starts at (the nominal design), the nodes of a
//! [`GRID`] × [`GRID`] grid over (ln k_m, x_n), then a compass search from the best
//! of them, halving the step from 1/16 to 1/256 of each axis. Yield is a step function
//! of the design; the 95 % quantile orders the candidates within a step.

use crate::draw::{apply, group_uniforms};
use crate::error::StudyError;
use crate::evaluate::{band_loads, evaluate_one, SampleResult};
use crate::stats::{quantile, wilson, Z95};
use crate::study::{Source, Study};
use crate::{map_indices, SampleSet};
use aeropad_model::design::MapSpec;
use aeropad_model::Params;
use serde::Serialize;
use std::cmp::Ordering;

/// Grid nodes per axis of the first stage.
pub const GRID: usize = 5;
const STEP0: f64 = 1.0 / 16.0;
const STEP_MIN: f64 = 1.0 / 256.0;

/// One design judged on the study's parts, display units.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Candidate {
    /// Membrane stiffness \[N/m\].
    pub km_n_per_m: f64,
    /// Nozzle preload \[µm\].
    pub xn_um: f64,
    /// Parts within spec.
    pub passed: usize,
    /// Parts.
    pub parts: usize,
    /// Share within spec.
    #[serde(rename = "yield")]
    pub yield_share: f64,
    /// 95 % Wilson interval of the yield.
    pub yield_ci95: [f64; 2],
    /// Parts without an equilibrium somewhere in the range.
    pub no_equilibrium: usize,
    /// Median spread \[µm\] (over the parts with a spread).
    pub spread_q50_um: Option<f64>,
    /// 95 % spread quantile \[µm\].
    pub spread_q95_um: Option<f64>,
}

impl Candidate {
    /// Better: more parts within spec, then a smaller 95 % quantile.
    fn cmp_better(&self, other: &Candidate) -> Ordering {
        let q = |c: &Candidate| c.spread_q95_um.unwrap_or(f64::INFINITY);
        self.passed
            .cmp(&other.passed)
            .then_with(|| q(other).total_cmp(&q(self)))
    }
}

/// The nominal and the robust design side by side.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RobustDesign {
    /// The study's starting design (the nominal optimum) on the parts.
    pub nominal: Candidate,
    /// The design of the largest yield found.
    pub robust: Candidate,
    /// Candidates judged.
    pub candidates: usize,
    /// Curves traced in all.
    pub evaluations: usize,
}

/// The parts' uniforms, drawn once (common random numbers).
fn part_uniforms(study: &Study) -> Vec<Vec<f64>> {
    let d = study.tolerances.len();
    (0..study.samples)
        .map(|g| group_uniforms(study.seed, g, d)[..d].to_vec())
        .collect()
}

/// Judge the design (km, xn) on the parts.
fn judge(study: &Study, u: &[Vec<f64>], km: f64, xn: f64) -> Candidate {
    let nominal = Params {
        km,
        xn,
        ..study.nominal
    };
    let loads = band_loads(study);
    let results: Vec<SampleResult> = map_indices(u.len(), |g| {
        let s = SampleSet {
            index: g,
            part: g,
            role: crate::Role::B,
            params: apply(study, &nominal, &u[g]),
        };
        evaluate_one(study, &s, &loads)
    });
    let n = results.len();
    let passed = results.iter().filter(|r| r.pass).count();
    let mut spreads: Vec<f64> = results.iter().filter_map(|r| r.spread).collect();
    spreads.sort_by(f64::total_cmp);
    let (lo, hi) = wilson(passed, n, Z95);
    Candidate {
        km_n_per_m: km,
        xn_um: xn * 1e6,
        passed,
        parts: n,
        yield_share: passed as f64 / n as f64,
        yield_ci95: [lo, hi],
        no_equilibrium: n - spreads.len(),
        spread_q50_um: quantile(&spreads, 0.5).map(|s| s * 1e6),
        spread_q95_um: quantile(&spreads, 0.95).map(|s| s * 1e6),
    }
}

/// The robust design for a drawn study whose nominal k_m, x_n is the starting design.
/// Relative tolerances (`km=5%`) move with the candidate; absolute ones do not.
pub fn robust_design(study: &Study) -> Result<RobustDesign, StudyError> {
    study.check()?;
    if !matches!(study.source, Source::Draw) {
        return Err(StudyError::NoTolerance);
    }
    let u = part_uniforms(study);
    let spec = MapSpec::new(1);
    let mut judged = 0usize;
    let mut at = |a: f64, b: f64| {
        judged += 1;
        let (a, b) = (a.clamp(0.0, 1.0), b.clamp(0.0, 1.0));
        (a, b, judge(study, &u, spec.km_at(a), spec.xn_at(b)))
    };
    let nominal = judge(study, &u, study.nominal.km, study.nominal.xn);
    let to_unit = |km: f64, xn: f64| {
        let (k0, k1) = spec.km_range;
        let (x0, x1) = spec.xn_range;
        (
            ((km.ln() - k0.ln()) / (k1.ln() - k0.ln())).clamp(0.0, 1.0),
            ((xn - x0) / (x1 - x0)).clamp(0.0, 1.0),
        )
    };
    let (u0, v0) = to_unit(study.nominal.km, study.nominal.xn);
    let mut best = (u0, v0, nominal.clone());
    let last = (GRID - 1) as f64;
    for j in 0..GRID {
        for i in 0..GRID {
            let c = at(i as f64 / last, j as f64 / last);
            if c.2.cmp_better(&best.2) == Ordering::Greater {
                best = c;
            }
        }
    }
    let mut step = STEP0;
    while step >= STEP_MIN {
        let (bu, bv) = (best.0, best.1);
        let trial = [
            (bu + step, bv),
            (bu - step, bv),
            (bu, bv + step),
            (bu, bv - step),
        ];
        let mut moved = false;
        for (a, b) in trial {
            let c = at(a, b);
            if c.2.cmp_better(&best.2) == Ordering::Greater {
                best = c;
                moved = true;
            }
        }
        if !moved {
            step *= 0.5;
        }
    }
    let candidates = judged + 1;
    Ok(RobustDesign {
        nominal,
        robust: best.2,
        candidates,
        evaluations: candidates * study.samples,
    })
}
