//! Stage (a): the parts. Sample `i` is a pure function of (study, i), so any chunk of
//! indices can be drawn alone — on another thread, worker or machine — and the
//! result does not depend on how the indices are split.
//!
//! **Layout.** With the Saltelli design on ([`Study::sobol_design`]), d toleranced keys
//! and N parts, there are N·(d + 2) samples in groups of d + 2: sample
//! `i = g·(d + 2) + r` is row g of matrix A (r = 0), of B (r = 1), or of AB_k
//! (r = 2 + k: A's row with column k taken from B) — Saltelli et al. (2010). Group g
//! draws its 2d uniforms from one ChaCha8 stream: key = the study's seed, stream = g
//! (A from the first d, B from the next d). Without the design there is one row per
//! part (the A rows, identical to those with it).

use crate::error::StudyError;
use crate::normal::std_normal_quantile;
use crate::study::{Dist, Source, Study};
use aeropad_model::Params;
use rand_chacha::ChaCha8Rng;
use rand_core::{RngCore, SeedableRng};
use serde::Serialize;
use std::ops::Range;

/// Which row of the sampling design a sample is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Role {
    /// Row of A: a part of the Monte-Carlo population (yield, quantiles, band).
    A,
    /// Row of B (Sobol only).
    B,
    /// Row of AB_k: A with the k-th toleranced key from B (Sobol only).
    Ab(usize),
}

/// One drawn (or given) parameter set.
#[derive(Debug, Clone, PartialEq)]
pub struct SampleSet {
    /// Index in `0..study.total_samples()`.
    pub index: usize,
    /// The part (group) it belongs to: `index / study.stride()`.
    pub part: usize,
    /// Its row of the design.
    pub role: Role,
    /// The full parameter set.
    pub params: Params,
}

/// A uniform in the open interval (0, 1) from 53 random bits.
fn open_unit(bits: u64) -> f64 {
    ((bits >> 11) as f64 + 0.5) * (1.0 / (1u64 << 53) as f64)
}

/// The 2d uniforms of group `g` (A's d, then B's d).
pub(crate) fn group_uniforms(seed: u64, g: usize, d: usize) -> Vec<f64> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    rng.set_stream(g as u64);
    (0..2 * d).map(|_| open_unit(rng.next_u64())).collect()
}

/// The value of a toleranced key for uniform `u` around `nominal` (SI), clipped to the
/// key's allowed range.
pub(crate) fn value_at(study_dist: Dist, t: &crate::Tolerance, nominal: f64, u: f64) -> f64 {
    let w = t.half_width_si(nominal);
    let x = match study_dist {
        Dist::Uniform => nominal + w * (2.0 * u - 1.0),
        Dist::Normal => nominal + w / 3.0 * std_normal_quantile(u),
    };
    let k = t.table();
    let (a, b) = (k.to_si(k.min), k.to_si(k.max));
    x.clamp(a.min(b), a.max(b))
}

/// The parameter set of `nominal` with the toleranced keys at uniforms `u` (one per key).
pub(crate) fn apply(study: &Study, nominal: &Params, u: &[f64]) -> Params {
    let mut p = *nominal;
    for (t, &ui) in study.tolerances.iter().zip(u) {
        let k = t.table();
        (k.set)(&mut p, value_at(study.dist, t, (k.get)(nominal), ui));
    }
    p
}

/// Sample `i` of a drawn study.
fn drawn(study: &Study, i: usize) -> SampleSet {
    let (d, stride) = (study.tolerances.len(), study.stride());
    let (g, r) = (i / stride, i % stride);
    let u = group_uniforms(study.seed, g, d);
    let (a, b) = u.split_at(d);
    let mut row = a.to_vec();
    let role = match r {
        0 => Role::A,
        1 => {
            row = b.to_vec();
            Role::B
        }
        _ => {
            row[r - 2] = b[r - 2];
            Role::Ab(r - 2)
        }
    };
    SampleSet {
        index: i,
        part: g,
        role,
        params: apply(study, &study.nominal, &row),
    }
}

/// Sample `i` (in `0..study.total_samples()`, unchecked) of a checked study.
pub fn sample_at(study: &Study, i: usize) -> SampleSet {
    match &study.source {
        Source::Draw => drawn(study, i),
        Source::Given { sets, .. } => SampleSet {
            index: i,
            part: i,
            role: Role::A,
            params: sets[i],
        },
    }
}

/// Stage (a): the samples with indices in `range` (a sub-range of
/// `0..study.total_samples()`), each drawn from its own stream (module doc), or the
/// given sets of a samples file.
pub fn draw(study: &Study, range: Range<usize>) -> Result<Vec<SampleSet>, StudyError> {
    study.check()?;
    let total = study.total_samples();
    if range.start > range.end || range.end > total {
        return Err(StudyError::Range {
            start: range.start,
            end: range.end,
            total,
        });
    }
    Ok(range.map(|i| sample_at(study, i)).collect())
}
