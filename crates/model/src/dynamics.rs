//! Dynamics of the valve-fed pad (MODEL.md §6) on the four-state system of
//! [`crate::ode`]: step-force transients with touchdown, linear stability and the
//! critical moving mass, a stable flag along the steady curve, and the dynamic stiffness.
//!
//! - [`transient`]: [`step_response`], [`simulate`] (adaptive: Rosenbrock 4(3) or
//!   Dormand–Prince 5(4)), [`simulate_euler`] (the paper's fixed-step baseline)
//! - [`stability`]: [`stability_at`], [`critical_mass`], [`stability_along`]
//! - [`stiffness`]: [`dynamic_stiffness`], [`film_stiffness`]
//! - [`mod@jacobian`], [`eigen`], [`integrator`]: the numerical building blocks

pub mod eigen;
mod error;
pub mod integrator;
pub mod jacobian;
pub mod stability;
pub mod stiffness;
pub mod transient;

pub use eigen::Complex;
pub use error::DynamicsError;
pub(crate) use error::{check, positive_finite, positive_range};
pub use integrator::Stats;
pub use jacobian::{jacobian, jacobian_numeric, passive_jacobian, Jacobian};
pub use stability::{
    critical_mass, eigenvalues_at, stability_along, stability_at, stability_at_load, CriticalMass,
    MassScan, Stability,
};
pub use stiffness::{
    dynamic_stiffness, dynamic_stiffness_at, film_stiffness, DynStiffConfig, DynStiffPoint,
    DynamicStiffness,
};
pub use transient::{
    simulate, simulate_euler, step_response, Method, Outcome, Sample, Transient, TransientConfig,
};
