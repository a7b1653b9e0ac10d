//! Stage (c): the report from the samples' results, in any order and from any split.

use crate::draw::{sample_at, Role};
use crate::error::StudyError;
use crate::evaluate::{band_loads, SampleResult};
use crate::report::{GapBand, NoEquilibrium, Report, Sensitivity, SpreadQuantiles};
use crate::stats::{quantile, sobol_indices, spearman, wilson, SobolIndices, Z95};
use crate::study::{Source, Study};
use aeropad_model::design::{range_curve, DESIGN_CURVE};
use aeropad_model::params;

const UM: f64 = 1e6;

/// The results by index (the first of duplicates), `None` where missing.
fn by_index<'a>(study: &Study, results: &'a [SampleResult]) -> Vec<Option<&'a SampleResult>> {
    let mut slots = vec![None; study.total_samples()];
    for r in results {
        if let Some(slot) = slots.get_mut(r.index) {
            slot.get_or_insert(r);
        }
    }
    slots
}

fn sorted(mut v: Vec<f64>) -> Vec<f64> {
    v.retain(|x| x.is_finite());
    v.sort_by(f64::total_cmp);
    v
}

fn um(x: Option<f64>) -> Option<f64> {
    x.map(|v| v * UM)
}

/// The 5/50/95 % band of the A rows' gaps at the band loads.
fn gap_band(study: &Study, parts: &[&SampleResult]) -> GapBand {
    let loads = band_loads(study);
    let mut band = GapBand {
        load_n: loads.clone(),
        h05_um: Vec::new(),
        h50_um: Vec::new(),
        h95_um: Vec::new(),
    };
    for j in 0..loads.len() {
        let h = sorted(
            parts
                .iter()
                .filter_map(|r| r.gaps.get(j).copied())
                .collect(),
        );
        band.h05_um.push(um(quantile(&h, 0.05)));
        band.h50_um.push(um(quantile(&h, 0.50)));
        band.h95_um.push(um(quantile(&h, 0.95)));
    }
    band
}

/// Sobol indices over the complete groups (all d + 2 rows with a spread).
fn sobol(study: &Study, slots: &[Option<&SampleResult>]) -> (Option<SobolIndices>, usize) {
    if !study.sobol_design() {
        return (None, 0);
    }
    let (d, stride) = (study.tolerances.len(), study.stride());
    let (mut fa, mut fb, mut fab) = (Vec::new(), Vec::new(), vec![Vec::new(); d]);
    for g in slots.chunks(stride) {
        let ys: Option<Vec<f64>> = g.iter().map(|r| r.and_then(|r| r.spread)).collect();
        if let Some(ys) = ys.filter(|y| y.len() == stride) {
            fa.push(ys[0] * UM);
            fb.push(ys[1] * UM);
            for (k, c) in fab.iter_mut().enumerate() {
                c.push(ys[2 + k] * UM);
            }
        }
    }
    let n = fa.len();
    (sobol_indices(&fa, &fb, &fab), n)
}

/// Spearman ρ of each varied key with the spread over the parts with a spread.
fn spearman_all(study: &Study, parts: &[&SampleResult]) -> Vec<Option<f64>> {
    let with: Vec<(&SampleResult, aeropad_model::Params)> = parts
        .iter()
        .filter(|r| r.spread.is_some())
        .map(|r| (*r, sample_at(study, r.index).params))
        .collect();
    let y: Vec<f64> = with.iter().filter_map(|(r, _)| r.spread).collect();
    study
        .varied_keys()
        .iter()
        .map(|key| {
            let k = params::key(key).unwrap_or_else(|| unreachable!("varied keys are table keys"));
            let x: Vec<f64> = with.iter().map(|(_, p)| (k.get)(p)).collect();
            spearman(&x, &y)
        })
        .collect()
}

/// The sensitivity rows, most influential first.
fn sensitivity(
    study: &Study,
    rho: Vec<Option<f64>>,
    sob: Option<SobolIndices>,
) -> Vec<Sensitivity> {
    let mut rows: Vec<Sensitivity> = study
        .varied_keys()
        .into_iter()
        .enumerate()
        .map(|(i, key)| {
            let k = params::key(key).unwrap_or_else(|| unreachable!("varied keys are table keys"));
            let half_width = match study.source {
                Source::Draw => Some(study.tolerances[i].half_width_display(&study.nominal)),
                Source::Given { .. } => None,
            };
            Sensitivity {
                key: k.key,
                unit: k.unit,
                half_width,
                spearman: rho[i],
                sobol_first: sob.as_ref().map(|s| s.first[i]),
                sobol_total: sob.as_ref().map(|s| s.total[i]),
            }
        })
        .collect();
    let score = |s: &Sensitivity| {
        (
            s.sobol_first.unwrap_or(f64::NEG_INFINITY),
            s.spearman.map_or(f64::NEG_INFINITY, f64::abs),
        )
    };
    rows.sort_by(|a, b| {
        let (sa, sb) = (score(a), score(b));
        sb.0.total_cmp(&sa.0).then(sb.1.total_cmp(&sa.1))
    });
    rows
}

/// What the sensitivity figures are.
pub const SENSITIVITY_METHOD: &str = "spearman: Spearman rank correlation of the key with the \
gap spread over the parts; sobol_first / sobol_total: first-order (Saltelli et al. 2010) and \
total (Jansen 1999) Sobol indices of the spread from the A/B/AB design";

/// Stage (c): the report from `results` (any order; a missing sample is left out, a
/// duplicate index counts once). Traces the nominal curve once for its spread.
pub fn summarise(study: &Study, results: &[SampleResult]) -> Result<Report, StudyError> {
    study.check()?;
    let slots = by_index(study, results);
    let parts: Vec<&SampleResult> = slots
        .iter()
        .flatten()
        .filter(|r| r.role == Role::A)
        .copied()
        .collect();
    let n = parts.len();
    let passed = parts.iter().filter(|r| r.pass).count();
    let no_eq = parts.iter().filter(|r| r.spread.is_none()).count();
    let spreads = sorted(parts.iter().filter_map(|r| r.spread).collect());
    let stiff = sorted(parts.iter().filter_map(|r| r.min_stiffness).collect());
    let (lo, hi) = wilson(passed, n, Z95);
    let share = |k: usize| if n == 0 { 0.0 } else { k as f64 / n as f64 };
    let nominal = range_curve(
        &study.nominal,
        study.load_min,
        study.load_max,
        &DESIGN_CURVE,
    )?;
    let (sob, sobol_parts) = sobol(study, &slots);
    let rho = spearman_all(study, &parts);
    Ok(Report {
        parts: n,
        evaluations: slots.iter().flatten().count(),
        seed: study.seed,
        dist: study.dist,
        load_min_n: study.load_min,
        load_max_n: study.load_max,
        spec_um: study.spec * UM,
        nominal_spread_um: um(nominal.spread()),
        passed,
        yield_share: share(passed),
        yield_ci95: [lo, hi],
        no_equilibrium: NoEquilibrium {
            count: no_eq,
            share: share(no_eq),
        },
        spread_um: SpreadQuantiles {
            count: spreads.len(),
            q05_um: um(quantile(&spreads, 0.05)),
            q50_um: um(quantile(&spreads, 0.50)),
            q95_um: um(quantile(&spreads, 0.95)),
        },
        min_stiffness_q05_n_per_um: quantile(&stiff, 0.05).map(|k| k * 1e-6),
        gap_band: gap_band(study, &parts),
        sensitivity: sensitivity(study, rho, sob),
        sensitivity_method: SENSITIVITY_METHOD,
        sobol_parts,
    })
}
