//! Design for a load range: the (k_m, x_n) within the slider ranges of [`crate::KEYS`]
//! that minimises the spread of all equilibrium gaps (every branch of an S-bend) at
//! loads in \[F_lo, F_hi\].
//!
//! Method: a [`GRID`] × [`GRID`] grid over (ln k_m, x_n), then a Nelder–Mead simplex
//! ([`super::simplex`]) from the best grid nodes of [`STARTS`] distinct basins, and once
//! more from the best point found (a restart frees a simplex collapsed on a kink). The
//! objective is [`spread_at`]; at most [`MAX_CURVES`] curves at [`DESIGN_CURVE`]
//! resolution. Why not the axis-wise (compass) search used before: the objective's
//! valley runs diagonally across the (ln k_m, x_n) axes and is narrow, so every step
//! along one axis leaves it; the compass search then halves its step until it stops,
//! short of the valley floor. The simplex turns along the valley.

use super::band::gap_range;
use super::map::MapSpec;
use super::objective::range_spread;
use super::simplex::nelder_mead;
use crate::circuit::Circuit;
use crate::error::SolveError;
use crate::params::Params;
use crate::steady::{point_on_curve, CurveOptions, Tracer};
use serde::{Deserialize, Serialize};
use std::collections::HashMap;
use thiserror::Error;

/// Curve resolution of the design search and of the reported result (as `tune`'s).
pub const DESIGN_CURVE: CurveOptions = CurveOptions {
    h_min: 0.5e-6,
    h_max: 40e-6,
    min_points: 150,
    max_points: 1200,
};

/// Grid nodes per axis of the first stage.
pub const GRID: usize = 13;
/// Starts of the local search: the best grid nodes at least two cells apart.
pub const STARTS: usize = 3;
/// The most curves one design traces.
pub const MAX_CURVES: usize = 400;
/// The simplex stops when each side is below this fraction of its axis.
const SIMPLEX_TOL: f64 = 2e-4;

/// What to design for. SI units.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct DesignRequest {
    /// Lower end of the load range F_lo \[N\].
    pub load_min: f64,
    /// Upper end F_hi \[N\].
    pub load_max: f64,
    /// Gap tolerance: the spread the design should meet \[m\] (default 0.2 µm).
    pub tol: f64,
}

impl Default for DesignRequest {
    fn default() -> Self {
        DesignRequest {
            load_min: 150.0,
            load_max: 250.0,
            tol: 0.2e-6,
        }
    }
}

/// The design found. SI units.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Design {
    /// Membrane stiffness \[N/m\].
    pub km: f64,
    /// Nozzle preload \[m\].
    pub xn: f64,
    /// Spread of all equilibrium gaps over the load range \[m\], recomputed from the
    /// curve traced at (km, xn) ([`spread_at`]).
    pub spread: f64,
    /// Gap at F_lo (the largest-gap equilibrium) \[m\].
    pub h_at_min: f64,
    /// Gap at F_hi \[m\].
    pub h_at_max: f64,
    /// Mean static stiffness over the range, the secant (F_hi − F_lo)/(h(F_lo) − h(F_hi))
    /// \[N/m\]: ±∞ if both gaps are equal, negative if the gap rises with the load.
    pub mean_stiffness: f64,
    /// Air consumption at F_lo \[kg/s\].
    pub flow_at_min: f64,
    /// Air consumption at F_hi \[kg/s\].
    pub flow_at_max: f64,
    /// spread ≤ tol.
    pub meets_tolerance: bool,
    /// Curves traced by the search.
    pub curves: usize,
}

/// Why a design request cannot be met. [`DesignError::field`] names the input at fault:
/// `load_min`, `load_max` or `tol`.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum DesignError {
    /// An input is not a finite number.
    #[error("`{field}` must be a finite number")]
    NotFinite {
        /// `load_min`, `load_max` or `tol`.
        field: &'static str,
    },
    /// A negative lower load.
    #[error("`load_min` must be ≥ 0 N (got {load_min} N)")]
    NegativeLoad {
        /// F_lo \[N\].
        load_min: f64,
    },
    /// F_lo ≥ F_hi.
    #[error("`load_min` ({load_min} N) must be below `load_max` ({load_max} N)")]
    EmptyRange {
        /// F_lo \[N\].
        load_min: f64,
        /// F_hi \[N\].
        load_max: f64,
    },
    /// A tolerance that is not positive.
    #[error("`tol` must be > 0 (got {tol} m)")]
    BadTolerance {
        /// The tolerance \[m\].
        tol: f64,
    },
    /// F_hi above the largest load any setting carries, fc·(Ps − Pa).
    #[error(
        "`load_max` ({load_max} N) is above the largest load any setting carries ({capacity:.3} N)"
    )]
    AboveCapacity {
        /// F_hi \[N\].
        load_max: f64,
        /// fc·(Ps − Pa) \[N\].
        capacity: f64,
    },
    /// No setting in the ranges carries every load of the range on its traced curve.
    #[error("no setting of k_m and x_n carries `load_max` = {load_max} N on its traced curve")]
    NotCarried {
        /// F_hi \[N\].
        load_max: f64,
    },
    /// The model failed (parameters of the other keys, or a solver).
    #[error(transparent)]
    Solve(#[from] SolveError),
}

impl DesignError {
    /// The input at fault: `load_min`, `load_max`, `tol`, or the parameter key for
    /// [`DesignError::Solve`] with a parameter error (`model` for other solver errors).
    pub fn field(&self) -> &str {
        match self {
            DesignError::NotFinite { field } => field,
            DesignError::NegativeLoad { .. } | DesignError::EmptyRange { .. } => "load_min",
            DesignError::BadTolerance { .. } => "tol",
            DesignError::AboveCapacity { .. } | DesignError::NotCarried { .. } => "load_max",
            DesignError::Solve(SolveError::Param(p)) => p.key(),
            DesignError::Solve(_) => "model",
        }
    }
}

/// Check a request against the parameters (the typed errors of [`design`]).
pub fn check_request(params: &Params, req: &DesignRequest) -> Result<(), DesignError> {
    for (field, v) in [
        ("load_min", req.load_min),
        ("load_max", req.load_max),
        ("tol", req.tol),
    ] {
        if !v.is_finite() {
            return Err(DesignError::NotFinite { field });
        }
    }
    if req.load_min < 0.0 {
        return Err(DesignError::NegativeLoad {
            load_min: req.load_min,
        });
    }
    if req.load_min >= req.load_max {
        return Err(DesignError::EmptyRange {
            load_min: req.load_min,
            load_max: req.load_max,
        });
    }
    if req.tol <= 0.0 {
        return Err(DesignError::BadTolerance { tol: req.tol });
    }
    let c = Circuit::new(params)?;
    let capacity = c.fc * (params.ps - params.pa);
    if req.load_max > capacity {
        return Err(DesignError::AboveCapacity {
            load_max: req.load_max,
            capacity,
        });
    }
    Ok(())
}

/// Spread of all equilibrium gaps at loads in \[`lo`, `hi`\] \[m\] on the curve of
/// `params` with k_m = `km`, x_n = `xn`, traced at `curve` resolution; +∞ if that curve
/// cannot be traced or does not carry every load of the range.
pub fn spread_at(params: &Params, km: f64, xn: f64, lo: f64, hi: f64, curve: &CurveOptions) -> f64 {
    range_spread(&Params { km, xn, ..*params }, lo, hi, curve)
}

/// The objective over the unit square (u: ln k_m, v: x_n), with a cache.
struct Objective<'a> {
    params: &'a Params,
    spec: MapSpec,
    req: &'a DesignRequest,
    cache: HashMap<(u64, u64), f64>,
}

impl Objective<'_> {
    fn at(&mut self, u: f64, v: f64) -> f64 {
        let (u, v) = (u.clamp(0.0, 1.0), v.clamp(0.0, 1.0));
        let key = (u.to_bits(), v.to_bits());
        if let Some(&f) = self.cache.get(&key) {
            return f;
        }
        let (km, xn) = (self.spec.km_at(u), self.spec.xn_at(v));
        let f = spread_at(
            self.params,
            km,
            xn,
            self.req.load_min,
            self.req.load_max,
            &DESIGN_CURVE,
        );
        self.cache.insert(key, f);
        f
    }

    /// Nelder–Mead from (u, v) within `budget` further curves.
    fn simplex(&mut self, u: f64, v: f64, size: f64, budget: usize) -> (f64, f64, f64) {
        let ([a, b], f) = nelder_mead(
            &mut |p| self.at(p[0], p[1]),
            [u, v],
            size,
            SIMPLEX_TOL,
            budget,
        );
        (a, b, f)
    }
}

/// The best grid nodes at least two cells apart (Chebyshev), best first, finite only.
fn starts(nodes: &[(usize, usize, f64)]) -> Vec<(usize, usize, f64)> {
    let mut picked: Vec<(usize, usize, f64)> = Vec::new();
    for &(i, j, f) in nodes {
        if picked.len() == STARTS || !f.is_finite() {
            break;
        }
        if picked
            .iter()
            .all(|&(a, b, _)| i.abs_diff(a).max(j.abs_diff(b)) >= 2)
        {
            picked.push((i, j, f));
        }
    }
    picked
}

/// The (k_m, x_n) within the slider ranges minimising the spread of all equilibrium
/// gaps at loads in \[F_lo, F_hi\] (see the module doc for the method). The reported
/// spread, gaps and flows are recomputed from the curve traced at the result.
pub fn design(params: &Params, req: &DesignRequest) -> Result<Design, DesignError> {
    check_request(params, req)?;
    let mut obj = Objective {
        params,
        spec: MapSpec::new(1),
        req,
        cache: HashMap::new(),
    };
    let last = (GRID - 1) as f64;
    let mut nodes: Vec<(usize, usize, f64)> = Vec::with_capacity(GRID * GRID);
    for j in 0..GRID {
        for i in 0..GRID {
            nodes.push((i, j, obj.at(i as f64 / last, j as f64 / last)));
        }
    }
    crate::sort::by_key(&mut nodes, |a| a.2);
    let starts = starts(&nodes);
    let share = (MAX_CURVES - GRID * GRID) / (starts.len() + 1).max(1);
    let mut best = (0.0, 0.0, f64::INFINITY);
    for &(i, j, _) in &starts {
        let r = obj.simplex(i as f64 / last, j as f64 / last, 1.0 / last, share);
        if r.2 < best.2 {
            best = r;
        }
    }
    if best.2.is_finite() {
        let r = obj.simplex(best.0, best.1, 0.25 / last, share);
        if r.2 < best.2 {
            best = r;
        }
    }
    if !best.2.is_finite() {
        return Err(DesignError::NotCarried {
            load_max: req.load_max,
        });
    }
    let curves = obj.cache.len();
    let (km, xn) = (obj.spec.km_at(best.0), obj.spec.xn_at(best.1));
    report(params, req, km, xn, curves)
}

/// Trace the curve at (km, xn) and read the design's figures off it.
fn report(
    params: &Params,
    req: &DesignRequest,
    km: f64,
    xn: f64,
    curves: usize,
) -> Result<Design, DesignError> {
    let p = Params { km, xn, ..*params };
    let tracer = Tracer::new(&p)?;
    let curve = tracer.curve(&DESIGN_CURVE)?;
    let gaps = gap_range(&curve, req.load_min, req.load_max).ok_or(DesignError::NotCarried {
        load_max: req.load_max,
    })?;
    let lo = point_on_curve(&tracer, &curve, req.load_min)?;
    let hi = point_on_curve(&tracer, &curve, req.load_max)?;
    let spread = gaps.spread();
    Ok(Design {
        km,
        xn,
        spread,
        h_at_min: lo.h,
        h_at_max: hi.h,
        mean_stiffness: (req.load_max - req.load_min) / (lo.h - hi.h),
        flow_at_min: lo.flow,
        flow_at_max: hi.flow,
        meets_tolerance: spread <= req.tol,
        curves,
    })
}
