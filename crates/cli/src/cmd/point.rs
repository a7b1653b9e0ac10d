//! `aeropad point`: the equilibrium of the valve-fed pad at one external load, as JSON
//! with the same field names as the curve CSV.

use crate::args::{finite_f64, ParamFlags};
use crate::error::CliError;
use crate::output::{write_json, PointRecord};
use aeropad_model::params::Params;
use aeropad_model::{point_at_load, SolveError};
use clap::Args;
use std::io::Write;

/// Flags of `aeropad point`.
#[derive(Debug, Clone, Args)]
pub struct PointArgs {
    /// External load [N]; the equilibrium with the largest gap that carries it is printed.
    #[arg(long, value_name = "N", allow_negative_numbers = true, value_parser = finite_f64)]
    pub load: f64,
    /// Model parameters.
    #[command(flatten)]
    pub params: ParamFlags,
}

impl PointArgs {
    /// Solve and write the JSON record.
    pub fn run(&self, params: &Params, out: &mut dyn Write) -> Result<(), CliError> {
        let p = point_at_load(params, self.load).map_err(|e| match e {
            e @ SolveError::LoadOutOfRange { .. } => CliError::input("--load", e.to_string()),
            e => CliError::Solve(e),
        })?;
        write_json(out, &PointRecord::from_point(params, &p)?)
    }
}
