//! One module per subcommand. Each has a clap `Args` struct (flattening
//! [`crate::args::ParamFlags`] for the model parameters) with a `run` method that
//! computes everything first and writes only when all of it succeeded.

pub mod curve;
pub mod design;
pub mod dynstiff;
pub mod field;
pub mod fit;
pub mod keys;
pub mod map;
pub mod partials;
pub mod point;
pub mod stability;
pub mod step;
pub mod tolerance;
pub mod tune;
