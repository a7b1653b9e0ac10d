//! `aeropad fit`: fit model parameters to measurements from a test rig (a CSV of loads
//! and gaps, optionally flow, P1 and x), as JSON (fitted values with standard errors and
//! 95 % intervals, correlations, identifiability) or as CSV (the data with the fitted
//! model's prediction and residual per row). The fixed parameters come from `--preset`
//! and the `--KEY VALUE` flags, as in every subcommand; ignored columns and parameters
//! the data cannot tell apart are one `warning:` line each on stderr.

use crate::args::ParamFlags;
use crate::error::CliError;
use crate::output::write_json;
use aeropad_fit::{
    fit, parse_measurement_bytes, DataError, FitError, FitReport, FitSpec, Measurements,
    DEFAULT_SEED, DEFAULT_STARTS, MAX_BYTES,
};
use aeropad_model::export::{csv_field, num};
use aeropad_model::params::Params;
use clap::{Args, ValueEnum};
use std::io::{Read, Write};
use std::path::PathBuf;

/// Output format of `aeropad fit`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum FitFormat {
    /// The fit report.
    Json,
    /// The data rows with prediction and residual per measured column.
    Csv,
}

/// Flags of `aeropad fit`.
#[derive(Debug, Clone, Args)]
pub struct FitArgs {
    /// Measurement CSV: header with `load_n`, `h_um` (required), `flow_nl_min`,
    /// `p1_mpa` or `p1_pa`, `x_um`, and `<column>_sd`; `#` comments; at most 10 MB.
    #[arg(long, value_name = "FILE")]
    pub data: PathBuf,
    /// Parameters to fit, comma-separated keys of the parameter table.
    #[arg(long, value_name = "KEYS", default_value = "km,xn,xbp")]
    pub fit: String,
    /// Starts of the multi-start search (the given values, then a seeded Halton sequence).
    #[arg(long, value_name = "N", default_value_t = DEFAULT_STARTS)]
    pub starts: usize,
    /// Seed of the start points.
    #[arg(long, value_name = "S", default_value_t = DEFAULT_SEED)]
    pub seed: u64,
    /// Output: the JSON report, or the data with prediction and residual per row.
    #[arg(long, value_enum, default_value_t = FitFormat::Json)]
    pub format: FitFormat,
    /// Model parameters: the start of the fitted ones and the value of all others.
    #[command(flatten)]
    pub params: ParamFlags,
}

/// A data-file error as a CLI error on `--data`.
fn data_error(e: DataError) -> CliError {
    CliError::input("--data", e.to_string())
}

/// A fit error as a CLI error on the flag it is about.
fn fit_error(e: FitError) -> CliError {
    match e {
        FitError::Param(p) => CliError::Param(p),
        FitError::Solve(s) => CliError::Solve(s),
        e @ FitError::TooFewPoints { .. } => CliError::input("--data", e.to_string()),
        e @ FitError::Starts { .. } => CliError::input("--starts", e.to_string()),
        e => CliError::input("--fit", e.to_string()),
    }
}

/// Read the measurement file: its size is checked before it is read.
pub fn read_measurements(path: &std::path::Path) -> Result<Measurements, CliError> {
    let cannot = |e: std::io::Error| {
        CliError::input("--data", format!("cannot read `{}`: {e}", path.display()))
    };
    let file = std::fs::File::open(path).map_err(cannot)?;
    let size = file.metadata().map_err(cannot)?.len();
    if size > MAX_BYTES {
        return Err(data_error(DataError::TooLarge {
            bytes: size,
            limit: MAX_BYTES,
        }));
    }
    let mut bytes = Vec::new();
    file.take(MAX_BYTES + 1)
        .read_to_end(&mut bytes)
        .map_err(cannot)?;
    parse_measurement_bytes(&bytes).map_err(data_error)
}

impl FitArgs {
    /// Read, fit, and write the report; warnings on stderr.
    pub fn run(&self, params: &Params, out: &mut dyn Write) -> Result<(), CliError> {
        let spec = FitSpec::parse(&self.fit)
            .map_err(fit_error)?
            .with_starts(self.starts)
            .with_seed(self.seed);
        let data = read_measurements(&self.data)?;
        let report = fit(params, &data, &spec).map_err(fit_error)?;
        for w in data.warnings() {
            eprintln!("warning: {w}");
        }
        if let Some(why) = &report.explanation {
            eprintln!("warning: {why}");
        }
        match self.format {
            FitFormat::Json => write_json(out, &report),
            FitFormat::Csv => write_rows_csv(out, &data, &report),
        }
    }
}

/// The data with, per measured column, the prediction (`<column>_fit`) and the
/// residual measured − predicted (`<column>_residual`); `on_curve` is false where the
/// fitted curve does not carry the row's load.
pub fn write_rows_csv(
    out: &mut dyn Write,
    data: &Measurements,
    report: &FitReport,
) -> Result<(), CliError> {
    let mut header = vec!["row".to_string(), "load_n".to_string()];
    for s in &data.series {
        header.push(s.column.to_string());
        header.push(format!("{}_fit", s.column));
        header.push(format!("{}_residual", s.column));
    }
    header.extend(["on_curve".to_string(), "branches".to_string()]);
    let header: Vec<String> = header.iter().map(|h| csv_field(h)).collect();
    writeln!(out, "{}", header.join(","))?;
    for (r, row) in report.rows.iter().enumerate() {
        let mut fields = vec![row.row.to_string(), num(row.load_n)];
        for (k, s) in data.series.iter().enumerate() {
            fields.extend([
                num(s.values[r]),
                num(row.predicted[k]),
                num(row.residual[k]),
            ]);
        }
        fields.extend([row.on_curve.to_string(), row.branches.to_string()]);
        writeln!(out, "{}", fields.join(","))?;
    }
    Ok(())
}
