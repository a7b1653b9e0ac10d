//! `aeropad partials`: the linearised stiffness of eq 17–24 at one operating point
//! (h, P1, x), as JSON in the units of MODEL.md §4's worked example.

use crate::args::{finite_f64, ParamFlags};
use crate::error::{finite, not_nan, positive, CliError};
use crate::output::{finite_or_null, write_json};
use aeropad_model::params::Params;
use aeropad_model::partials;
use aeropad_model::query::format_number;
use clap::Args;
use serde::Serialize;
use std::io::Write;

/// Flags of `aeropad partials`.
#[derive(Debug, Clone, Args)]
pub struct PartialsArgs {
    /// Gap h [µm], > 0.
    #[arg(long = "h-um", value_name = "µm", allow_negative_numbers = true, value_parser = finite_f64)]
    pub h_um: f64,
    /// Valve chamber pressure P1 [MPa absolute], strictly between Pa and Ps.
    #[arg(long = "p1-mpa", value_name = "MPa", allow_negative_numbers = true, value_parser = finite_f64)]
    pub p1_mpa: f64,
    /// Membrane–nozzle distance x [µm], > 0 (regulating when x > x_bp).
    #[arg(long = "x-um", value_name = "µm", allow_negative_numbers = true, value_parser = finite_f64)]
    pub x_um: f64,
    /// Model parameters.
    #[command(flatten)]
    pub params: ParamFlags,
}

/// The linearisation in the worked example's units.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PartialsRecord {
    /// Passive stiffness −∂F/∂h \[N/µm\].
    pub kpas_n_per_um: f64,
    /// ∂F/∂P1 \[N/Pa\].
    pub df_dp1: f64,
    /// ∂G/∂h \[kg/(s·µm)\].
    pub dg_dh_per_um: f64,
    /// ∂G/∂P1 \[kg/(s·Pa)\].
    pub dg_dp1: f64,
    /// ∂G1/∂P1 \[kg/(s·Pa)\].
    pub dg1_dp1: f64,
    /// ∂G1/∂x \[kg/(s·m)\].
    pub dg1_dx: f64,
    /// D of eq 24 \[kg/(s·Pa)\].
    pub denominator: f64,
    /// k of eq 24 \[N/µm\]; null when D = 0 (infinite).
    #[serde(serialize_with = "finite_or_null")]
    pub k_n_per_um: f64,
    /// Valve contribution ∂F/∂P1 · ∂G/∂h / D \[N/µm\]; null when D = 0.
    #[serde(serialize_with = "finite_or_null")]
    pub kvalve_n_per_um: f64,
    /// dx/dP1 \[m/Pa\]: A_m/k_m while regulating, 0 in by-pass.
    pub dx_dp1: f64,
    /// Whether the membrane follows P1 (x > x_bp).
    pub regulating: bool,
    /// True when the stiffness is infinite (D = 0).
    pub fold: bool,
}

impl PartialsArgs {
    /// Check the operating point, linearise and write the JSON record.
    pub fn run(&self, params: &Params, out: &mut dyn Write) -> Result<(), CliError> {
        positive("--h-um", self.h_um, |v| {
            format!("the gap must be > 0 µm, got {v}")
        })?;
        positive("--x-um", self.x_um, |v| {
            format!("the membrane–nozzle distance must be > 0 µm, got {v}")
        })?;
        let p1 = self.p1_mpa * 1e6;
        if !(p1 > params.pa && p1 < params.ps) {
            return Err(CliError::input(
                "--p1-mpa",
                format!(
                    "P1 = {} MPa must lie strictly between Pa = {} MPa and Ps = {} MPa",
                    self.p1_mpa,
                    format_number(params.pa * 1e-6),
                    format_number(params.ps * 1e-6)
                ),
            ));
        }
        let x = self.x_um * 1e-6;
        let d = partials(params, p1, self.h_um * 1e-6, x)?;
        let k = not_nan("k_n_per_um", d.k)? * 1e-6;
        let record = PartialsRecord {
            kpas_n_per_um: finite("kpas_n_per_um", d.k_passive)? * 1e-6,
            df_dp1: finite("df_dp1", d.df_dp1)?,
            dg_dh_per_um: finite("dg_dh_per_um", d.dg_dh)? * 1e-6,
            dg_dp1: finite("dg_dp1", d.dg_dp1)?,
            dg1_dp1: finite("dg1_dp1", d.dg1_dp1)?,
            dg1_dx: finite("dg1_dx", d.dg1_dx)?,
            denominator: finite("denominator", d.denominator)?,
            k_n_per_um: k,
            kvalve_n_per_um: not_nan("kvalve_n_per_um", d.k_valve)? * 1e-6,
            dx_dp1: finite("dx_dp1", d.dx_dp1)?,
            regulating: x > params.xbp,
            fold: k.is_infinite(),
        };
        write_json(out, &record)
    }
}
