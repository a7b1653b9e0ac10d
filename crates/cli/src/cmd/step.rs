//! `aeropad step`: the response of the valve-fed pad to a step of the external load,
//! from the equilibrium at `--load`, as CSV sampled uniformly in time. Touchdown (or
//! lift-off) ends the table with the event row and a note on stderr; exit code 0.

use crate::args::{finite_f64, ParamFlags};
use crate::error::{finite, CliError};
use crate::output::num;
use aeropad_model::dynamics::{
    step_response, DynamicsError, Method, Outcome, Sample, TransientConfig,
};
use aeropad_model::params::{Params, AIR_CONSUMPTION};
use aeropad_model::SolveError;
use clap::{Args, ValueEnum};
use std::io::Write;

/// The CSV columns, in order.
pub const STEP_HEADER: &[&str] = &[
    "t_s",
    "h_um",
    "p1_pa",
    "p0_pa",
    "x_um",
    "flow_nl_min",
    "p2_pa",
    "load_n",
    "f_ext_n",
    "flow_kg_s",
    "v_mm_s",
];

/// The adaptive integrator.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Integrator {
    /// Rosenbrock 4(3), linearly implicit (the system is mildly stiff).
    Rosenbrock,
    /// Dormand–Prince 5(4), explicit.
    DormandPrince,
}

/// Flags of `aeropad step`.
#[derive(Debug, Clone, Args)]
pub struct StepArgs {
    /// External load before the step [N]; the run starts at rest at the equilibrium with
    /// the largest gap that carries it.
    #[arg(long, value_name = "N", allow_negative_numbers = true, value_parser = finite_f64)]
    pub load: f64,
    /// Load step at t = 0 [N] (negative = load removed); afterwards F_ext = load + step.
    #[arg(long, value_name = "N", allow_negative_numbers = true, value_parser = finite_f64)]
    pub step: f64,
    /// Simulated time after the step [s].
    #[arg(long, value_name = "S", default_value_t = 0.3, allow_negative_numbers = true, value_parser = finite_f64)]
    pub duration: f64,
    /// Number of output rows, uniformly spaced from 0 to the duration (both included).
    #[arg(long, value_name = "N", default_value_t = 601)]
    pub samples: usize,
    /// Adaptive integrator.
    #[arg(long, value_enum, default_value_t = Integrator::Rosenbrock)]
    pub integrator: Integrator,
    /// Model parameters (the moving mass is `--mass`, the contact height `--hc`).
    #[command(flatten)]
    pub params: ParamFlags,
}

/// A dynamics error as a CLI error: bad settings name their flag (`field` → `--field`),
/// a load no equilibrium carries names `--load`.
pub fn cli_error(e: DynamicsError) -> CliError {
    match e {
        DynamicsError::Solve(SolveError::Param(p)) => CliError::Param(p),
        DynamicsError::Solve(e @ SolveError::LoadOutOfRange { .. }) => {
            CliError::input("--load", e.to_string())
        }
        DynamicsError::Solve(e) => CliError::Solve(e),
        DynamicsError::Config { field, rule } => CliError::input(flag_of(field), rule.to_string()),
        e @ DynamicsError::TooManySteps { .. } => CliError::input("--duration", e.to_string()),
        DynamicsError::StepUnderflow { .. } | DynamicsError::Diverged { .. } => {
            CliError::Solve(SolveError::NoConvergence {
                what: "transient integration (step size underflow)",
            })
        }
        DynamicsError::Eigen => CliError::Solve(SolveError::NoConvergence {
            what: "eigenvalues of the Jacobian",
        }),
    }
}

fn flag_of(field: &str) -> &'static str {
    match field {
        "duration" => "--duration",
        "samples" => "--samples",
        "step" => "--step",
        "f_min_hz" => "--f-min-hz",
        "f_max_hz" => "--f-max-hz",
        "points_per_decade" => "--points-per-decade",
        _ => "--load",
    }
}

fn row(params: &Params, s: &Sample) -> Result<String, CliError> {
    let fields = [
        finite("t_s", s.t)?,
        finite("h_um", s.h)? * 1e6,
        finite("p1_pa", s.p1)?,
        finite("p0_pa", s.p0)?,
        finite("x_um", s.x)? * 1e6,
        finite("flow_nl_min", AIR_CONSUMPTION.from_si(params, s.flow))?,
        finite("p2_pa", s.p2)?,
        finite("load_n", s.load)?,
        finite("f_ext_n", s.f_ext)?,
        finite("flow_kg_s", s.flow)?,
        finite("v_mm_s", s.v)? * 1e3,
    ];
    Ok(fields.map(num).join(","))
}

impl StepArgs {
    /// Simulate and write the CSV; a note on stderr when the run ends early or unsettled.
    pub fn run(&self, params: &Params, out: &mut dyn Write) -> Result<(), CliError> {
        let cfg = TransientConfig {
            method: match self.integrator {
                Integrator::Rosenbrock => Method::Rosenbrock,
                Integrator::DormandPrince => Method::DormandPrince,
            },
            duration: self.duration,
            samples: self.samples,
            ..TransientConfig::default()
        };
        let (_, run) = step_response(params, self.load, self.step, &cfg).map_err(cli_error)?;
        let rows = run
            .samples
            .iter()
            .map(|s| row(params, s))
            .collect::<Result<Vec<_>, _>>()?;
        writeln!(out, "{}", STEP_HEADER.join(","))?;
        for r in &rows {
            writeln!(out, "{r}")?;
        }
        let note = match run.outcome {
            Outcome::Settled => None,
            Outcome::TimeUp => Some(format!(
                "note: not settled after {} s (still moving, or oscillating)",
                num(self.duration)
            )),
            Outcome::Touchdown { t } => Some(format!(
                "note: touchdown at t = {} s (gap reached hc = {} µm); the last row is the contact",
                num(t),
                num(params.h_contact * 1e6)
            )),
            Outcome::LiftOff { t } => Some(format!(
                "note: lift-off at t = {} s (gap passed {} µm); the last row is that instant",
                num(t),
                num(cfg.lift_off_gap * 1e6)
            )),
        };
        if let Some(n) = note {
            eprintln!("{n}");
        }
        Ok(())
    }
}
