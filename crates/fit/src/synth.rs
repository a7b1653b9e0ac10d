//! Synthetic rig data made by the model itself: equilibria of a known parameter set,
//! spread along its load curve, to which a caller adds seeded noise. Used by the
//! example that writes `tests/data/`, the tests and the benchmark.

use crate::data::{Measurements, Quantity, Series};
use aeropad_model::params::{Params, AIR_CONSUMPTION};
use aeropad_model::{solve_curve, CurveOptions, CurvePoint, SolveError};

/// Which points of the curve a synthetic rig measures.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sampling {
    /// Number of points.
    pub count: usize,
    /// Smallest and largest gap measured \[m\].
    pub h_range: (f64, f64),
    /// Keep only statically stable points (stiffness > 0), as a load-controlled rig
    /// measures them: on a folded curve both outer branches, not the middle one.
    pub stable_only: bool,
}

/// Equilibria of `params` inside the gap range at `sampling.count` evenly spaced target
/// loads: for each target, on every stretch of eligible curve points (a branch) whose
/// loads span it, the unused point of nearest load. An unfolded curve gives one point
/// per target; a folded one also both stable branches where they share loads, as a
/// rig sweeping the load up and down measures them. Ordered by P1.
pub fn sample_curve(params: &Params, sampling: &Sampling) -> Result<Vec<CurvePoint>, SolveError> {
    let curve = solve_curve(params, &CurveOptions::default())?;
    let (lo, hi) = sampling.h_range;
    let eligible = |p: &CurvePoint| {
        p.h >= lo && p.h <= hi && !p.fold && (!sampling.stable_only || p.stiffness > 0.0)
    };
    // Branches: maximal runs of consecutive eligible points.
    let mut runs: Vec<Vec<CurvePoint>> = vec![Vec::new()];
    for p in &curve.points {
        if eligible(p) {
            runs.last_mut().expect("a run").push(*p);
        } else if !runs.last().expect("a run").is_empty() {
            runs.push(Vec::new());
        }
    }
    runs.retain(|r| r.len() >= 2);
    let all = runs.iter().flatten();
    let (f0, f1) = all.fold((f64::INFINITY, 0f64), |(a, b), p| {
        (a.min(p.load), b.max(p.load))
    });
    let n = sampling.count.max(2);
    let mut picked: Vec<CurvePoint> = Vec::new();
    for i in 0..n {
        let target = f0 + (f1 - f0) * i as f64 / (n - 1) as f64;
        for run in &runs {
            let (a, b) = run.iter().fold((f64::INFINITY, 0f64), |(a, b), p| {
                (a.min(p.load), b.max(p.load))
            });
            if target < a || target > b {
                continue;
            }
            let near = run
                .iter()
                .filter(|p| !picked.contains(p))
                .min_by(|p, q| (p.load - target).abs().total_cmp(&(q.load - target).abs()));
            if let Some(p) = near {
                picked.push(*p);
            }
        }
    }
    picked.sort_by(|a, b| a.p1.total_cmp(&b.p1));
    Ok(picked)
}

/// Measurements of `points` (exact loads): the gap, and the flow if `with_flow`, each
/// plus `noise(quantity)` (display units), with no `_sd` columns.
pub fn measurements(
    params: &Params,
    points: &[CurvePoint],
    with_flow: bool,
    mut noise: impl FnMut(Quantity) -> f64,
) -> Measurements {
    let mut gap = Vec::new();
    let mut flow = Vec::new();
    for p in points {
        gap.push(p.h * 1e6 + noise(Quantity::Gap));
        if with_flow {
            flow.push(AIR_CONSUMPTION.from_si(params, p.flow) + noise(Quantity::Flow));
        }
    }
    let mut series = vec![Series {
        quantity: Quantity::Gap,
        column: "h_um",
        unit: "µm",
        per_si: 1e6,
        values: gap,
        sd: None,
    }];
    if with_flow {
        series.push(Series {
            quantity: Quantity::Flow,
            column: "flow_nl_min",
            unit: "Nl/min",
            per_si: 1.0,
            values: flow,
            sd: None,
        });
    }
    Measurements {
        load: points.iter().map(|p| p.load).collect(),
        load_sd: None,
        series,
        ignored: Vec::new(),
    }
}

/// The measurement CSV of `data` (header, then one row per point), with `comment`
/// lines first (each written after `# `).
pub fn to_csv(data: &Measurements, comment: &[&str]) -> String {
    use aeropad_model::export::num;
    let mut out = String::new();
    for c in comment {
        out.push_str(&format!("# {c}\n"));
    }
    let mut header = vec!["load_n"];
    header.extend(data.series.iter().map(|s| s.column));
    out.push_str(&header.join(","));
    out.push('\n');
    for r in 0..data.len() {
        let mut row = vec![num(data.load[r])];
        row.extend(data.series.iter().map(|s| num(s.values[r])));
        out.push_str(&row.join(","));
        out.push('\n');
    }
    out
}

/// The parameters behind the project's synthetic rig data (`tests/data/rig_*.csv`):
/// the defaults with k_m = 2.6e5 N/m, x_n = −18 µm, x_bp = 11 µm. Its curve has no
/// fold (the valve is stiff enough for its preload).
pub fn rig_truth() -> Params {
    Params {
        km: 2.6e5,
        xn: -18e-6,
        xbp: 11e-6,
        ..Params::default()
    }
}

/// The parameters behind the folded-curve data set (`tests/data/rig_folded.csv`): the
/// defaults (k_m = 1.8e5 N/m, x_n = −20 µm, x_bp = 12 µm), whose curve folds into an S:
/// past point B the gap rises with the load (negative stiffness) up to a fold (infinite
/// stiffness), where it turns and falls again.
pub fn folded_truth() -> Params {
    Params::default()
}

/// Noise of the synthetic rig (one standard deviation): gap \[µm\].
pub const RIG_SD_H_UM: f64 = 0.1;
/// Noise of the synthetic rig: air consumption \[Nl/min\].
pub const RIG_SD_FLOW: f64 = 0.05;

/// The synthetic rig's sampling: 16 points with gaps 2–30 µm.
pub fn rig_sampling(stable_only: bool) -> Sampling {
    Sampling {
        count: 16,
        h_range: (2e-6, 30e-6),
        stable_only,
    }
}
