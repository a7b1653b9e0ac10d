//! `aeropad design`: the (k_m, x_n) within the slider ranges that minimises the spread of
//! all equilibrium gaps over a load range, as JSON. `--km` / `--xn`, if given, are
//! searched over and do not matter; every other `--KEY` sets the pad and valve.
//! With `--robust --tol … --spec-um X` it also maximises the yield of built parts
//! (ties by the 95 % spread quantile) and prints the nominal and robust designs side by side.

use crate::args::{finite_f64, ParamFlags};
use crate::cmd::tolerance::{study_error, TolFlags};
use crate::error::{finite, CliError};
use crate::output::{finite_or_null, write_json};
use aeropad_model::design::{design, spread_at, Design, DesignError, DesignRequest, DESIGN_CURVE};
use aeropad_model::params::{Params, AIR_CONSUMPTION};
use aeropad_tolerance::{robust_design, Candidate};
use clap::Args;
use serde::Serialize;
use std::io::Write;

/// Flags of `aeropad design`.
#[derive(Debug, Clone, Args)]
pub struct DesignArgs {
    /// Lower end of the load range F_lo [N].
    #[arg(long, value_name = "N", allow_negative_numbers = true, value_parser = finite_f64)]
    pub load_min: f64,
    /// Upper end of the load range F_hi [N].
    #[arg(long, value_name = "N", allow_negative_numbers = true, value_parser = finite_f64)]
    pub load_max: f64,
    /// Gap tolerance the spread should meet [µm].
    #[arg(long, value_name = "µm", default_value_t = 0.2, allow_negative_numbers = true, value_parser = finite_f64)]
    pub tol_um: f64,
    /// Also maximise the yield of built parts (needs --tol and --spec-um)
    #[arg(long)]
    pub robust: bool,
    /// Parts each candidate is judged on with --robust (the same parts for every candidate)
    #[arg(long, value_name = "N", default_value_t = 400)]
    pub samples: usize,
    /// Tolerances, distribution, seed and spec of --robust.
    #[command(flatten)]
    pub tols: TolFlags,
    /// Model parameters (k_m and x_n are the design's unknowns).
    #[command(flatten)]
    pub params: ParamFlags,
}

/// The JSON record of `aeropad design` (display units).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DesignRecord {
    /// Membrane stiffness [N/m].
    pub km_n_per_m: f64,
    /// Nozzle preload [µm].
    pub xn_um: f64,
    /// Spread of all equilibrium gaps over the range [µm].
    pub gap_spread_um: f64,
    /// Gap at F_lo [µm].
    pub h_at_min_um: f64,
    /// Gap at F_hi [µm].
    pub h_at_max_um: f64,
    /// Secant stiffness over the range [N/µm] (`null` if both gaps are equal).
    #[serde(serialize_with = "finite_or_null")]
    pub mean_stiffness_n_per_um: f64,
    /// Air consumption at F_lo [Nl/min].
    pub flow_nl_min_at_min: f64,
    /// Air consumption at F_hi [Nl/min].
    pub flow_nl_min_at_max: f64,
    /// Whether the spread is within `--tol-um`.
    pub meets_tolerance: bool,
    /// The range designed for [N].
    pub load_min_n: f64,
    /// [N].
    pub load_max_n: f64,
    /// The tolerance [µm].
    pub tol_um: f64,
    /// Curves traced by the search.
    pub curves: usize,
}

impl DesignRecord {
    /// The record of a design of `params` for `req` (tolerance as given, in µm), refusing
    /// NaN or infinite fields (but the secant).
    pub fn new(
        params: &Params,
        d: &Design,
        req: &DesignRequest,
        tol_um: f64,
    ) -> Result<DesignRecord, CliError> {
        let nl_min = |field, g| finite(field, AIR_CONSUMPTION.from_si(params, g));
        if d.mean_stiffness.is_nan() {
            return Err(CliError::NonFinite {
                field: "mean_stiffness_n_per_um",
            });
        }
        Ok(DesignRecord {
            km_n_per_m: finite("km_n_per_m", d.km)?,
            xn_um: finite("xn_um", d.xn * 1e6)?,
            gap_spread_um: finite("gap_spread_um", d.spread * 1e6)?,
            h_at_min_um: finite("h_at_min_um", d.h_at_min * 1e6)?,
            h_at_max_um: finite("h_at_max_um", d.h_at_max * 1e6)?,
            mean_stiffness_n_per_um: d.mean_stiffness * 1e-6,
            flow_nl_min_at_min: nl_min("flow_nl_min_at_min", d.flow_at_min)?,
            flow_nl_min_at_max: nl_min("flow_nl_min_at_max", d.flow_at_max)?,
            meets_tolerance: d.meets_tolerance,
            load_min_n: req.load_min,
            load_max_n: req.load_max,
            tol_um,
            curves: d.curves,
        })
    }
}

/// The JSON record of `aeropad design --robust`: the nominal optimum, and the nominal and
/// robust designs judged on the same parts.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RobustRecord {
    /// The nominal optimum (the record without `--robust`).
    pub design: DesignRecord,
    /// The nominal optimum on the parts.
    pub nominal: Candidate,
    /// The design of the largest yield on the parts.
    pub robust: Candidate,
    /// The gap spread of the robust design's own nominal point [µm] (`null` if some load
    /// of the range has no equilibrium there).
    pub robust_nominal_spread_um: Option<f64>,
    /// The spec [µm].
    pub spec_um: f64,
    /// Parts per candidate.
    pub samples: usize,
    /// Seed of the parts.
    pub seed: u64,
    /// Candidates judged.
    pub candidates: usize,
    /// Curves traced by the robust search.
    pub evaluations: usize,
}

/// The flag of a design input named by [`DesignError::field`].
fn flag_of(field: &str) -> Option<&'static str> {
    match field {
        "load_min" => Some("--load-min"),
        "load_max" => Some("--load-max"),
        "tol" => Some("--tol-um"),
        _ => None,
    }
}

impl DesignArgs {
    /// Design and write the JSON record.
    pub fn run(&self, params: &Params, out: &mut dyn Write) -> Result<(), CliError> {
        let req = DesignRequest {
            load_min: self.load_min,
            load_max: self.load_max,
            tol: self.tol_um * 1e-6,
        };
        let d = design(params, &req).map_err(|e| match (flag_of(e.field()), e) {
            (_, DesignError::Solve(s)) => CliError::Solve(s),
            (Some(flag), e) => CliError::input(flag, e.to_string()),
            (None, e) => CliError::input("--load-max", e.to_string()),
        })?;
        let record = DesignRecord::new(params, &d, &req, self.tol_um)?;
        if !self.robust {
            if !self.tols.tol.is_empty() || self.tols.spec_um.is_some() {
                return Err(CliError::input(
                    "--robust",
                    "--tol and --spec-um design for yield only with --robust",
                ));
            }
            return write_json(out, &record);
        }
        let at_optimum = Params {
            km: d.km,
            xn: d.xn,
            ..*params
        };
        let study = self
            .tols
            .study(&at_optimum, (req.load_min, req.load_max), self.samples)?;
        let r = robust_design(&study).map_err(study_error)?;
        let (km, xn) = (r.robust.km_n_per_m, r.robust.xn_um * 1e-6);
        let s = spread_at(params, km, xn, req.load_min, req.load_max, &DESIGN_CURVE);
        write_json(
            out,
            &RobustRecord {
                design: record,
                nominal: r.nominal,
                robust: r.robust,
                robust_nominal_spread_um: s.is_finite().then_some(s * 1e6),
                spec_um: study.spec * 1e6,
                samples: study.samples,
                seed: study.seed,
                candidates: r.candidates,
                evaluations: r.evaluations,
            },
        )
    }
}
