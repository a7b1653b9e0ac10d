//! `aeropad map`: the k_m × x_n design map as CSV, one row per cell (x_n outer, k_m
//! inner), over the slider ranges of k_m (log) and x_n (linear); `--km` / `--xn` do not
//! matter, every other `--KEY` sets the pad and valve.

use crate::args::{finite_f64, ParamFlags};
use crate::error::{positive, CliError};
use aeropad_model::design::{MapCell, MapSpec, NoneReason};
use aeropad_model::export::{csv_field, num};
use aeropad_model::params::Params;
use clap::Args;
use std::io::Write;

/// The CSV columns of `aeropad map`.
pub const MAP_COLUMNS: [&str; 10] = [
    "i",
    "j",
    "km_n_per_m",
    "xn_um",
    "class",
    "band_n",
    "band_lo_n",
    "band_hi_n",
    "band_h_um",
    "reason",
];

/// Flags of `aeropad map`.
#[derive(Debug, Clone, Args)]
pub struct MapArgs {
    /// Cells per side (the map has N × N cells).
    #[arg(long, value_name = "N", default_value_t = 48, value_parser = clap::value_parser!(u32).range(1..=256))]
    pub cells: u32,
    /// Gap window δ of the flat band [µm].
    #[arg(long, value_name = "µm", default_value_t = 0.2, allow_negative_numbers = true, value_parser = finite_f64)]
    pub tol_um: f64,
    /// Model parameters (k_m and x_n are the map's axes).
    #[command(flatten)]
    pub params: ParamFlags,
}

/// One CSV row of a cell at column `i`, row `j`. A cell without a band has
/// `band_n` = 0 and empty band ends and gap.
pub fn map_row(i: usize, j: usize, c: &MapCell) -> String {
    let (w, lo, hi, h) = match c.band {
        Some(b) => (
            num(b.width()),
            num(b.load_lo),
            num(b.load_hi),
            num(b.h_mid() * 1e6),
        ),
        None => ("0".into(), String::new(), String::new(), String::new()),
    };
    let reason = match &c.reason {
        None => String::new(),
        Some(NoneReason::Bypass) => "bypass".into(),
        Some(NoneReason::Saturates) => "saturates".into(),
        Some(NoneReason::Unresolved(what)) => csv_field(&format!("unresolved: {what}")),
    };
    [
        i.to_string(),
        j.to_string(),
        num(c.km),
        num(c.xn * 1e6),
        c.class.as_str().to_string(),
        w,
        lo,
        hi,
        h,
        reason,
    ]
    .join(",")
}

impl MapArgs {
    /// Compute every cell, then write the CSV.
    pub fn run(&self, params: &Params, out: &mut dyn Write) -> Result<(), CliError> {
        positive("--tol-um", self.tol_um, |v| {
            format!("must be > 0 µm (got {v})")
        })?;
        let spec = MapSpec {
            delta: self.tol_um * 1e-6,
            ..MapSpec::new(self.cells as usize)
        };
        let cells = spec
            .compute(params, |_, _| true)?
            .unwrap_or_else(|| unreachable!("the map is never stopped here"));
        let n = spec.n;
        writeln!(out, "{}", MAP_COLUMNS.join(","))?;
        for (k, c) in cells.iter().enumerate() {
            writeln!(out, "{}", map_row(k % n, k / n, c))?;
        }
        Ok(())
    }
}
