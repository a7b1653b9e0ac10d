//! `aeropad dynstiff`: the dynamic stiffness K(jω) = −ΔF/Δh of the equilibrium at one
//! external load, the gap forced harmonically, as CSV over log-spaced frequencies.

use crate::args::{finite_f64, ParamFlags};
use crate::cmd::step::cli_error;
use crate::error::{finite, CliError};
use crate::output::num;
use aeropad_model::dynamics::{dynamic_stiffness, DynStiffConfig};
use aeropad_model::params::Params;
use aeropad_model::point_at_load;
use clap::Args;
use std::io::Write;

/// The CSV columns, in order.
pub const DYNSTIFF_HEADER: &[&str] = &[
    "freq_hz",
    "mag_n_per_um",
    "phase_deg",
    "re_n_per_um",
    "im_n_per_um",
];

/// Flags of `aeropad dynstiff`.
#[derive(Debug, Clone, Args)]
pub struct DynstiffArgs {
    /// External load [N]; the equilibrium with the largest gap that carries it is linearised.
    #[arg(long, value_name = "N", allow_negative_numbers = true, value_parser = finite_f64)]
    pub load: f64,
    /// Lowest frequency [Hz].
    #[arg(long = "f-min-hz", value_name = "HZ", default_value_t = 1.0, allow_negative_numbers = true, value_parser = finite_f64)]
    pub f_min_hz: f64,
    /// Highest frequency [Hz].
    #[arg(long = "f-max-hz", value_name = "HZ", default_value_t = 1e5, allow_negative_numbers = true, value_parser = finite_f64)]
    pub f_max_hz: f64,
    /// Log-spaced points per decade (both ends included).
    #[arg(long = "points-per-decade", value_name = "N", default_value_t = 20)]
    pub points_per_decade: usize,
    /// Model parameters.
    #[command(flatten)]
    pub params: ParamFlags,
}

impl DynstiffArgs {
    /// Linearise, sweep and write the CSV.
    pub fn run(&self, params: &Params, out: &mut dyn Write) -> Result<(), CliError> {
        let cfg = DynStiffConfig {
            f_min_hz: self.f_min_hz,
            f_max_hz: self.f_max_hz,
            points_per_decade: self.points_per_decade,
        };
        cfg.validate().map_err(cli_error)?;
        let point = point_at_load(params, self.load).map_err(|e| cli_error(e.into()))?;
        let d = dynamic_stiffness(params, &point, &cfg).map_err(cli_error)?;
        let rows = d
            .points
            .iter()
            .map(|q| {
                Ok([
                    finite("freq_hz", q.freq_hz)?,
                    finite("mag_n_per_um", q.mag)? * 1e-6,
                    finite("phase_deg", q.phase_deg)?,
                    finite("re_n_per_um", q.k.re)? * 1e-6,
                    finite("im_n_per_um", q.k.im)? * 1e-6,
                ]
                .map(num)
                .join(","))
            })
            .collect::<Result<Vec<_>, CliError>>()?;
        writeln!(out, "{}", DYNSTIFF_HEADER.join(","))?;
        for r in &rows {
            writeln!(out, "{r}")?;
        }
        Ok(())
    }
}
