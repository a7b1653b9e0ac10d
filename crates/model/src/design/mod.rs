//! The design space of the valve: the k_m × x_n plane.
//!
//! - [`class`]: what a traced curve does — no regulation (`none`), regulation with
//!   positive stiffness throughout (`compensated`), or an S-bend (`overcompensated`).
//! - [`band`]: the exact gap spread over a load range and the *flat band* (the widest
//!   load interval whose equilibrium gaps all fit in a window δ) on the piecewise-linear
//!   curve.
//! - [`map`]: the map over the slider ranges of k_m (log) and x_n (linear) from
//!   [`crate::KEYS`]: one pure function per cell ([`map::cell`]), a coarse-to-fine cell
//!   order ([`map::coarse_to_fine`]) so a caller (a worker pool) can draw a first picture
//!   early and cancel between cells, and tune's threshold line ([`map::threshold_km`]).
//! - [`optimise`]: the (k_m, x_n) minimising the spread of all equilibrium gaps over a
//!   load range ([`optimise::design`]).
//!
//! Everything is plain data in SI units (N, m, N/m, kg/s) and pure functions of it.

pub mod band;
pub mod class;
pub mod map;
pub mod objective;
pub mod optimise;
pub mod simplex;

pub use band::{first_gap_at, flat_band, gap_range, min_stiffness, FlatBand, GapRange};
pub use class::{classify, classify_traced, Class, Classified, NoneReason};
pub use map::{cell, coarse_to_fine, threshold_km, MapCell, MapSpec};
pub use objective::{range_curve, range_spread, RangeCurve};
pub use optimise::{
    check_request, design, spread_at, Design, DesignError, DesignRequest, DESIGN_CURVE,
};

#[cfg(test)]
mod reference_tests;
