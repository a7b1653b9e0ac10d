//! Design for yield: the (k_m, x_n) within the slider ranges that maximises the share of
//! parts within spec (ties broken by the 95 % spread quantile), every candidate judged on
//! the same parts (common random numbers: part g has the same uniforms at every
//! candidate, so two candidates differ by the design alone, not by the draw).
//!
//! Search: the candidate the study starts at (the nominal design) and the nodes of a
//! [`GRID`] × [`GRID`] grid over (ln k_m, x_n); then a Nelder–Mead simplex (the nominal
//! search's, [`aeropad_model::design::simplex`]) from the best of them, and a restart
//! from its result. The simplex minimises (parts failing) + q95 / (1 + q95), q95 the 95 %
//! spread quantile in µm: a step function of the design made to slope within each step,
//! ordering candidates exactly as "more parts within spec, then a smaller q95".

use crate::draw::{apply, group_uniforms};
use crate::error::StudyError;
use crate::evaluate::{band_loads, evaluate_one, SampleResult};
use crate::parallel::map_indices;
use crate::stats::{quantile, wilson, Z95};
use crate::study::{Source, Study};
use crate::SampleSet;
use aeropad_model::design::simplex::nelder_mead;
use aeropad_model::design::MapSpec;
use aeropad_model::Params;
use serde::{Deserialize, Serialize};

/// Grid nodes per axis of the first stage.
pub const GRID: usize = 4;
/// Candidates of the simplex and of its restart.
const SIMPLEX_BUDGET: [usize; 2] = [30, 15];

/// One design judged on the study's parts, display units.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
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
    /// The search's objective (smaller is better): parts failing + q95 / (1 + q95).
    fn score(&self) -> f64 {
        let q = self.spread_q95_um.map_or(1.0, |q| q / (1.0 + q));
        (self.parts - self.passed) as f64 + q
    }
}

/// The nominal and the robust design side by side.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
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
    let mut judged: Vec<([f64; 2], Candidate)> = Vec::new();
    let mut at = |x: [f64; 2]| -> f64 {
        let x = [x[0].clamp(0.0, 1.0), x[1].clamp(0.0, 1.0)];
        if let Some((_, c)) = judged.iter().find(|(y, _)| *y == x) {
            return c.score();
        }
        let c = judge(study, &u, spec.km_at(x[0]), spec.xn_at(x[1]));
        let f = c.score();
        judged.push((x, c));
        f
    };
    let nominal = judge(study, &u, study.nominal.km, study.nominal.xn);
    let (k0, k1) = spec.km_range;
    let (x0, x1) = spec.xn_range;
    let start = [
        ((study.nominal.km.ln() - k0.ln()) / (k1.ln() - k0.ln())).clamp(0.0, 1.0),
        ((study.nominal.xn - x0) / (x1 - x0)).clamp(0.0, 1.0),
    ];
    let mut best = (start, nominal.score());
    let last = (GRID - 1) as f64;
    for j in 0..GRID {
        for i in 0..GRID {
            let x = [i as f64 / last, j as f64 / last];
            let f = at(x);
            if f < best.1 {
                best = (x, f);
            }
        }
    }
    for (budget, size) in SIMPLEX_BUDGET.into_iter().zip([1.0 / 16.0, 1.0 / 64.0]) {
        let r = nelder_mead(&mut at, best.0, size, 1.0 / 1024.0, budget);
        if r.1 < best.1 {
            best = r;
        }
    }
    let robust = judged
        .iter()
        .filter(|(x, _)| *x == best.0)
        .map(|(_, c)| c.clone())
        .next()
        .unwrap_or_else(|| nominal.clone());
    let candidates = judged.len() + 1;
    Ok(RobustDesign {
        nominal,
        robust,
        candidates,
        evaluations: candidates * study.samples,
    })
}
