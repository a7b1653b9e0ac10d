//! `aeropad stability`: linear stability of the equilibrium at one external load, as
//! JSON: the Jacobian's eigenvalues at the current moving mass, the stable flag, and the
//! critical mass where the least-damped pair crosses the imaginary axis.

use crate::args::{finite_f64, ParamFlags};
use crate::cmd::step::cli_error;
use crate::error::{finite, CliError};
use crate::output::write_json;
use aeropad_model::dynamics::{stability_at_load, CriticalMass, MassScan};
use aeropad_model::params::Params;
use clap::Args;
use serde::Serialize;
use std::io::Write;

/// Flags of `aeropad stability`.
#[derive(Debug, Clone, Args)]
pub struct StabilityArgs {
    /// External load [N]; the equilibrium with the largest gap that carries it is analysed.
    #[arg(long, value_name = "N", allow_negative_numbers = true, value_parser = finite_f64)]
    pub load: f64,
    /// Model parameters (the moving mass is `--mass`).
    #[command(flatten)]
    pub params: ParamFlags,
}

/// The JSON record.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StabilityRecord {
    /// External load \[N\].
    pub load_n: f64,
    /// Gap of the equilibrium \[µm\].
    pub h_um: f64,
    /// Zone of the equilibrium on the curve.
    pub zone: &'static str,
    /// Moving mass used \[kg\].
    pub mass_kg: f64,
    /// Eigenvalues `[re, im]` \[1/s\], least damped first.
    pub eigenvalues: Vec<[f64; 2]>,
    /// Every real part negative.
    pub stable: bool,
    /// Where stability changes with the mass \[kg\]; null if it does not in the scanned range.
    pub critical_mass_kg: Option<f64>,
    /// Frequency of the pair crossing the axis at the critical mass \[Hz\]; null without one.
    pub critical_frequency_hz: Option<f64>,
    /// The critical mass in words (e.g. "stable for all masses in [0.01, 100] kg").
    pub critical_mass_note: String,
}

impl StabilityArgs {
    /// Analyse and write the JSON record.
    pub fn run(&self, params: &Params, out: &mut dyn Write) -> Result<(), CliError> {
        let (p, st) =
            stability_at_load(params, self.load, &MassScan::default()).map_err(cli_error)?;
        let eigenvalues = st
            .eigenvalues
            .iter()
            .map(|z| Ok([finite("eigenvalues", z.re)?, finite("eigenvalues", z.im)?]))
            .collect::<Result<Vec<_>, CliError>>()?;
        let critical_frequency_hz = match st.critical_mass {
            CriticalMass::Crossing { frequency_hz, .. } => Some(frequency_hz),
            _ => None,
        };
        let record = StabilityRecord {
            load_n: finite("load_n", p.load)?,
            h_um: finite("h_um", p.h)? * 1e6,
            zone: p.zone.as_str(),
            mass_kg: st.mass_kg,
            eigenvalues,
            stable: st.stable,
            critical_mass_kg: st.critical_mass.mass_kg(),
            critical_frequency_hz,
            critical_mass_note: st.critical_mass.note(),
        };
        write_json(out, &record)
    }
}
