//! Aeropad's model core: a grooved aerostatic pad fed through a diaphragm valve
//! (Ghodsiyeh et al. 2019, specified in MODEL.md). Pure Rust, SI units inside, no
//! web dependencies: the CLI, the web worker and the tests all share it.
//!
//! - [`params`]: parameters, validation, the key table (URL / CLI / UI keys and units)
//! - [`query`]: the URL query codec
//! - [`circuit`], [`flow`]: the algebraic relations of the circuit
//! - [`steady`]: the load–gap characteristic by the P1 sweep; [`linear`]: eq 17–24
//! - [`paper`]: the paper's slow time-stepping procedure (reference for tests, benches)
//! - [`film2d`]: the distributed (2-D Reynolds) film and the steady curve with it
//! - [`tune`]: settings for quasi-static infinite stiffness; [`presets`]: the figures
//! - [`design`]: the k_m × x_n design map (classes, flat band) and design for a load range

#![warn(missing_docs)]

pub mod circuit;
pub mod design;
pub mod dynamics;
pub mod error;
pub mod export;
pub mod film2d;
pub mod flow;
pub mod linear;
pub mod ode;
pub mod paper;
pub mod params;
pub mod presets;
pub mod query;
pub mod roots;
pub mod sort;
pub mod steady;
pub mod tune;

pub use dynamics::DynamicsError;
pub use error::SolveError;
pub use linear::{partials, Partials};
pub use params::{ParamError, Params, KEYS};
pub use steady::{
    point_at_load, solve_curve, solve_passive, CurveOptions, CurvePoint, SteadyCurve, Zone,
};
