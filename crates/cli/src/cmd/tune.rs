//! `aeropad tune`: the setting at which the S-bend of the load–gap curve just vanishes
//! (quasi-static infinite stiffness): k_m for a given x_n (`--xn`), or x_n for a given
//! k_m (`--km`). The given one also sets that parameter.

use crate::args::ParamFlags;
use crate::error::CliError;
use crate::output::write_json;
use aeropad_model::params::Params;
use aeropad_model::tune::{km_for_infinite_stiffness, xn_for_infinite_stiffness};
use clap::{ArgGroup, Args};
use serde::Serialize;
use std::io::Write;

/// Flags of `aeropad tune`: exactly one of `--xn` / `--km` (the tuning target) is required.
#[derive(Debug, Clone, Args)]
#[command(group(ArgGroup::new("target").args(["xn", "km"]).required(true).multiple(false)))]
pub struct TuneArgs {
    /// Model parameters (`--xn` or `--km` is the tuning target).
    #[command(flatten)]
    pub params: ParamFlags,
}

/// Result of `tune --xn`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct KmRecord {
    /// Membrane stiffness for infinite stiffness \[N/m\].
    pub km_n_per_m: f64,
}

/// Result of `tune --km`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct XnRecord {
    /// Nozzle preload for infinite stiffness \[µm\].
    pub xn_um: f64,
}

impl TuneArgs {
    /// Tune and write the JSON record.
    pub fn run(&self, params: &Params, out: &mut dyn Write) -> Result<(), CliError> {
        if self.params.has("xn") {
            let km = km_for_infinite_stiffness(params)?;
            if !(km.is_finite() && km > 0.0) {
                return Err(CliError::NonFinite {
                    field: "km_n_per_m",
                });
            }
            write_json(out, &KmRecord { km_n_per_m: km })
        } else if self.params.has("km") {
            let xn = xn_for_infinite_stiffness(params)?;
            if !xn.is_finite() {
                return Err(CliError::NonFinite { field: "xn_um" });
            }
            write_json(out, &XnRecord { xn_um: xn * 1e6 })
        } else {
            Err(CliError::input("--xn", "give exactly one of --xn or --km"))
        }
    }
}
