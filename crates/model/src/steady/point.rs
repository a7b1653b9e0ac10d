//! What a traced characteristic is made of: its points and their zones, the options that
//! set its resolution, and the sweep's node (a point with its sweep parameter). Kept
//! apart from the tracer so that the window and refinement files use them without
//! depending on the tracer that uses those files.

use serde::{Deserialize, Serialize};

/// Which part of the characteristic a point belongs to (MODEL.md §4).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Zone {
    /// A→B: membrane pinned at x_bp, the valve is a fixed resistance.
    Bypass,
    /// B→C: the membrane has left x_bp; the valve opens as the load grows.
    Regulation,
    /// C→D: past the air-consumption peak, towards small gaps.
    Saturation,
    /// The pad fed straight from Ps (no valve).
    Passive,
}

impl Zone {
    /// Lower-case name used in CSV and JSON.
    pub fn as_str(self) -> &'static str {
        match self {
            Zone::Bypass => "bypass",
            Zone::Regulation => "regulation",
            Zone::Saturation => "saturation",
            Zone::Passive => "passive",
        }
    }
}

/// One equilibrium on the characteristic. SI units.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct CurvePoint {
    /// Valve chamber pressure \[Pa\] (= Ps for the passive pad).
    pub p1: f64,
    /// Orifice outlet pressure \[Pa\].
    pub p2: f64,
    /// Mean groove pressure \[Pa\].
    pub p0: f64,
    /// Gap \[m\].
    pub h: f64,
    /// Membrane–nozzle distance \[m\] (0 for the passive pad, which has no valve).
    pub x: f64,
    /// Load capacity \[N\].
    pub load: f64,
    /// Air consumption G1 = n G2 = G3 \[kg/s\] (shown in Nl/min through
    /// [`crate::params::AIR_CONSUMPTION`]).
    pub flow: f64,
    /// Static stiffness k = −dF/dh along the curve \[N/m\]; ±∞ exactly at a fold.
    pub stiffness: f64,
    /// Passive contribution −∂F/∂h \[N/m\].
    pub k_passive: f64,
    /// Valve contribution of eq 24 \[N/m\] (±∞ at a fold).
    pub k_valve: f64,
    /// Denominator D of eq 24 \[kg/(s Pa)\]; changes sign at a fold.
    pub denominator: f64,
    /// Zone.
    pub zone: Zone,
    /// True where D = 0: the gap turns back (infinite stiffness).
    pub fold: bool,
}

/// Resolution of a traced curve.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct CurveOptions {
    /// Lower end of the gap window that must be resolved \[m\].
    pub h_min: f64,
    /// Upper end of the gap window \[m\].
    pub h_max: f64,
    /// Least number of points with h in the window.
    pub min_points: usize,
    /// Most points in all (refinement stops there).
    pub max_points: usize,
}

impl Default for CurveOptions {
    fn default() -> Self {
        CurveOptions {
            h_min: 0.5e-6,
            h_max: 40e-6,
            min_points: 400,
            max_points: 3000,
        }
    }
}

/// One node of the P1 sweep: the sweep parameter u (see the tracer) and its point.
#[derive(Debug, Clone, Copy)]
pub(super) struct Node {
    pub(super) u: f64,
    pub(super) pt: CurvePoint,
}
