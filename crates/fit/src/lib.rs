//! Fitting the Aeropad model to measurements from a test rig, with uncertainties.
//!
//! Pure Rust (no web dependencies; it builds for `wasm32-unknown-unknown`, where the
//! page's worker runs it). The method, with its references, is in docs/MODEL.md
//! ("Fitting the model to measurements"); in short:
//!
//! - **Data** ([`data`]): a CSV of measured loads and gaps, optionally air
//!   consumption, valve pressure P1 and membrane position x, each optionally with its
//!   standard deviation; at most [`MAX_BYTES`] (10 MB).
//! - **Residuals**: for every row and measured column (measured − predicted)/σ, the
//!   model evaluated at the measured load on the branch of the load curve nearest the
//!   measured gap ([`predict`]). σ from the `_sd` columns, else estimated per column
//!   from the residuals: a first pass with σ = 1 % of the column's RMS, then σ² = the
//!   column's residual sum of squares / (n − p/S) at that optimum and one refit.
//! - **Bounds**: each key's allowed range in the key table, by a logistic map onto it
//!   (in ln θ for positive keys) so the optimiser moves freely ([`bounds`]).
//! - **Multi-start** ([`starts`]): the given values plus a seeded, shifted Halton
//!   sequence over the bounds (default 8 starts); deterministic for a seed.
//! - **Levenberg–Marquardt** by the `levenberg-marquardt` crate on `nalgebra`: MINPACK's
//!   trust-region algorithm (Moré 1978) with its variable scaling, which suits a
//!   residual vector of a few dozen entries and a few parameters; pure Rust and
//!   `no_std`-capable, so it builds for wasm32; nalgebra is also what the covariance
//!   needs. (argmin would serve too but brings a framework of solvers and observers
//!   the fit does not use.) Jacobian by forward differences in the unbounded
//!   coordinate, step [`lm::DZ`].
//! - **Uncertainty** ([`stats`]): covariance s²(JᵀJ)⁻¹, s² = SSR/(n − p), J by central
//!   differences at the optimum; 95 % intervals with Student's t, n − p degrees of
//!   freedom (`statrs`); identifiability: |correlation| > 0.99 or JᵀJ numerically
//!   singular.
//!
//! Use [`fit`] for a whole fit, or [`Fitter`] to run it start by start (progress,
//! cancellation between starts):
//!
//! ```no_run
//! use aeropad_fit::{parse_measurements, Fitter, FitSpec};
//! let data = parse_measurements("load_n,h_um\n100,12\n150,10\n200,8\n250,6\n300,5\n")?;
//! let spec = FitSpec::parse("km,xn,xbp")?;
//! let mut fitter = Fitter::new(&aeropad_model::Params::default(), &data, &spec)?;
//! for i in 0..fitter.start_count() {
//!     let outcome = fitter.step_start(i); // report progress here; stop early if asked
//!     let _ = outcome.ssr;
//! }
//! let report = fitter.finish()?;
//! println!("{}", serde_json::to_string(&report).unwrap());
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

#![warn(missing_docs)]

pub mod bounds;
pub mod data;
mod explain;
mod finish;
mod fitter;
pub mod lm;
pub mod predict;
mod problem;
pub mod report;
pub mod spec;
pub mod starts;
pub mod stats;
pub mod synth;

pub use data::{
    parse_measurement_bytes, parse_measurements, DataError, Measurements, Quantity, Series,
    MAX_BYTES,
};
pub use finish::SAME_MINIMUM;
pub use fitter::{fit, Fitter};
pub use report::{FitReport, Fitted, FittedValue, PerColumn, RowFit, StartOutcome};
pub use spec::{parse_keys, FitError, FitSpec, DEFAULT_SEED, DEFAULT_STARTS};
