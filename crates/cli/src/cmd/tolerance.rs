//! `aeropad tolerance`: how many built parts hold the gap within spec over a load range,
//! as JSON — yield with its Wilson interval, spread quantiles, the gap band, the parts
//! without an equilibrium, and the sensitivity of each toleranced key. Parts are drawn
//! from `--tol KEY=HALF-WIDTH` around the nominal (`--preset`, `--KEY`), or read from
//! `--samples-file`; `--per-sample` writes one CSV row per part.

use crate::args::{finite_f64, ParamFlags};
use crate::error::CliError;
use crate::output::write_json;
use aeropad_model::params::Params;
use aeropad_tolerance::{
    parse_samples_csv, part_records, run, write_parts_csv, Dist, Source, Study, StudyError,
    Tolerance,
};
use clap::{Args, ValueEnum};
use std::io::Write;
use std::path::{Path, PathBuf};

/// How toleranced values are spread.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum DistArg {
    /// Uniform over nominal ± half-width.
    Uniform,
    /// Normal, half-width = 3σ (a value beyond the key's allowed range is clipped to it).
    Normal,
}

impl From<DistArg> for Dist {
    fn from(d: DistArg) -> Dist {
        match d {
            DistArg::Uniform => Dist::Uniform,
            DistArg::Normal => Dist::Normal,
        }
    }
}

/// The tolerance flags shared by `aeropad tolerance` and `aeropad design --robust`.
#[derive(Debug, Clone, Args)]
pub struct TolFlags {
    /// A toleranced key: KEY=HALF-WIDTH in the key's display unit, or KEY=P% of the nominal (`km=5%`, `xn=1`, `dn=±0.01`); repeat for several keys
    #[arg(long = "tol", value_name = "KEY=W", action = clap::ArgAction::Append, allow_hyphen_values = true)]
    pub tol: Vec<String>,
    /// Distribution of the toleranced values
    #[arg(long, value_enum, default_value_t = DistArg::Uniform)]
    pub dist: DistArg,
    /// Seed of the sample streams (the same seed gives the same parts on any number of threads)
    #[arg(long, value_name = "S", default_value_t = 1)]
    pub seed: u64,
    /// The largest allowed gap spread over the load range [µm]
    #[arg(long, value_name = "µm", allow_negative_numbers = true, value_parser = finite_f64)]
    pub spec_um: Option<f64>,
}

impl TolFlags {
    /// The parsed tolerances (the first bad one refused).
    pub fn tolerances(&self) -> Result<Vec<Tolerance>, CliError> {
        self.tol
            .iter()
            .map(|t| Tolerance::parse(t).map_err(study_error))
            .collect()
    }

    /// A study of `parts` parts around `nominal` over the load range.
    pub fn study(
        &self,
        nominal: &Params,
        load: (f64, f64),
        parts: usize,
    ) -> Result<Study, CliError> {
        let spec = self.spec_um.ok_or_else(|| {
            CliError::input(
                "--spec-um",
                "is required (the largest allowed gap spread, µm)",
            )
        })?;
        let mut s = Study::new(*nominal, self.tolerances()?, load, spec * 1e-6);
        s.dist = self.dist.into();
        s.seed = self.seed;
        s.samples = parts;
        Ok(s)
    }
}

/// The flag of a study input named by [`StudyError::field`].
fn flag_of(field: &str) -> &'static str {
    match field {
        "samples" => "--samples",
        "spec" => "--spec-um",
        "load_min" => "--load-min",
        "load_max" => "--load-max",
        "samples_file" => "--samples-file",
        _ => "--tol",
    }
}

/// A study error as the CLI's error naming the flag (a parameter or solver error as is).
pub fn study_error(e: StudyError) -> CliError {
    match e {
        StudyError::Param(p) => CliError::Param(p),
        StudyError::Solve(s) => CliError::Solve(s),
        StudyError::Loads(aeropad_model::design::DesignError::Solve(s)) => CliError::Solve(s),
        e => CliError::input(flag_of(e.field()), e.to_string()),
    }
}

/// Flags of `aeropad tolerance`.
#[derive(Debug, Clone, Args)]
pub struct ToleranceArgs {
    /// Lower end of the load range F_lo [N].
    #[arg(long, value_name = "N", allow_negative_numbers = true, value_parser = finite_f64)]
    pub load_min: f64,
    /// Upper end of the load range F_hi [N].
    #[arg(long, value_name = "N", allow_negative_numbers = true, value_parser = finite_f64)]
    pub load_max: f64,
    /// Parts to draw (1 … 1000000)
    #[arg(long, value_name = "N", default_value_t = 2000)]
    pub samples: usize,
    /// Skip the Saltelli design (N instead of N·(d + 2) curves; Spearman ranking only)
    #[arg(long)]
    pub no_sobol: bool,
    /// Use the parameter sets of this CSV (header: parameter keys, display units) instead of drawing parts
    #[arg(long, value_name = "FILE")]
    pub samples_file: Option<PathBuf>,
    /// Write one CSV row per part (its keys, spread_um, min_stiffness_n_per_um, pass) to this file
    #[arg(long, value_name = "OUT.csv")]
    pub per_sample: Option<PathBuf>,
    /// Tolerances, distribution, seed and spec.
    #[command(flatten)]
    pub tol: TolFlags,
    /// Model parameters: the nominal point.
    #[command(flatten)]
    pub params: ParamFlags,
}

/// Write `text` to `path` through a temporary file in the same folder, renamed at the end.
fn write_atomically(path: &Path, text: &[u8]) -> Result<(), CliError> {
    let name = path.file_name().map(|n| n.to_string_lossy().into_owned());
    let name = name.ok_or_else(|| CliError::input("--per-sample", "is not a file path"))?;
    let tmp = path.with_file_name(format!(".{name}.{}.tmp", std::process::id()));
    let written = std::fs::write(&tmp, text).and_then(|()| std::fs::rename(&tmp, path));
    if written.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    written.map_err(|e| {
        CliError::input(
            "--per-sample",
            format!("cannot write {}: {e}", path.display()),
        )
    })
}

/// Refuse an output path whose folder does not exist, before any work.
fn check_out_dir(path: &Path) -> Result<(), CliError> {
    let dir = path
        .parent()
        .filter(|d| !d.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    if dir.is_dir() {
        Ok(())
    } else {
        Err(CliError::input(
            "--per-sample",
            format!("folder {} does not exist", dir.display()),
        ))
    }
}

impl ToleranceArgs {
    /// The study of these flags around `params`.
    fn study(&self, params: &Params) -> Result<Study, CliError> {
        let mut s = if self.samples_file.is_some() && self.tol.tol.is_empty() {
            let spec = self.tol.spec_um.ok_or_else(|| {
                CliError::input(
                    "--spec-um",
                    "is required (the largest allowed gap spread, µm)",
                )
            })?;
            Study::new(
                *params,
                Vec::new(),
                (self.load_min, self.load_max),
                spec * 1e-6,
            )
        } else {
            self.tol
                .study(params, (self.load_min, self.load_max), self.samples)?
        };
        s.sobol = !self.no_sobol;
        if let Some(path) = &self.samples_file {
            let text = std::fs::read_to_string(path).map_err(|e| {
                CliError::input(
                    "--samples-file",
                    format!("cannot read {}: {e}", path.display()),
                )
            })?;
            let source: Source =
                parse_samples_csv(params, &text).map_err(|e| study_error(StudyError::File(e)))?;
            s.source = source;
        }
        s.check().map_err(study_error)?;
        Ok(s)
    }

    /// Run the study, write `--per-sample` (whole or not at all), then the JSON report.
    pub fn run(&self, params: &Params, out: &mut dyn Write) -> Result<(), CliError> {
        let study = self.study(params)?;
        if let Some(path) = &self.per_sample {
            check_out_dir(path)?;
        }
        let done = run(&study).map_err(study_error)?;
        if let Some(path) = &self.per_sample {
            let mut csv = Vec::new();
            write_parts_csv(&study, &part_records(&study, &done.results), &mut csv)?;
            write_atomically(path, &csv)?;
        }
        write_json(out, &done.report)
    }
}
