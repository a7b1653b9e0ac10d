//! `aeropad curve`: the steady load–gap characteristic as CSV (valve-fed by the fast
//! P1 sweep or the paper's procedure, or the passive pad), optionally for every member
//! of a preset's family. Its last column, `stable`, is each point's linear dynamic
//! stability at the moving mass `--mass`. A curve that is degenerate or lies outside
//! the paper's gap window gets its one-sentence note on stderr; the CSV of
//! ordinary curves is unchanged.

use crate::args::ParamFlags;
use crate::error::CliError;
use crate::output::{write_curve_csv, write_family_csv};
use aeropad_model::dynamics::stability_along;
use aeropad_model::film2d::{curve_with_film, Film};
use aeropad_model::paper::{solve_curve_paper, PaperOptions};
use aeropad_model::{solve_curve, solve_passive, CurveOptions, Params, SteadyCurve};
use clap::{Args, ValueEnum};
use std::io::Write;

/// Which solver traces the valve-fed characteristic.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Method {
    /// The adaptive P1 sweep (milliseconds).
    Fast,
    /// The paper's explicit-Euler force stepping (slow reference, seconds).
    Paper,
}

/// Flags of `aeropad curve`.
#[derive(Debug, Clone, Args)]
pub struct CurveArgs {
    /// Print the passive pad (orifices fed straight from Ps, no valve) instead.
    #[arg(long)]
    pub passive: bool,
    /// Solver of the valve-fed characteristic.
    #[arg(long, value_enum, default_value_t = Method::Fast)]
    pub method: Method,
    /// Print every curve of the preset's family, with a leading `member` column
    /// (explicit parameter flags apply to every member).
    #[arg(long, requires = "preset")]
    pub family: bool,
    /// Film model of the valve-fed curve: lumped (the paper's eq 9–10) or reynolds (2-D film).
    #[arg(long, value_name = "FILM", default_value = "lumped", value_parser = crate::cmd::field::parse_film)]
    pub film: aeropad_model::film2d::Film,
    /// Model parameters.
    #[command(flatten)]
    pub params: ParamFlags,
}

impl CurveArgs {
    /// Trace the curve(s) and write the CSV.
    pub fn run(&self, out: &mut dyn Write) -> Result<(), CliError> {
        if self.passive && self.method == Method::Paper {
            return Err(CliError::input("--method", "the paper's procedure traces the valve-fed pad only; drop --passive or use --method fast"));
        }
        if self.film == Film::Reynolds && (self.passive || self.method == Method::Paper) {
            return Err(CliError::input("--film", "the 2-D film traces the valve-fed curve by the fast sweep only; drop --passive and --method paper"));
        }
        if self.family {
            let curves = self
                .params
                .resolve_family()?
                .into_iter()
                .map(|(label, p)| {
                    let curve = self.trace(&p)?;
                    if let Some(note) = &curve.note {
                        eprintln!("note ({label}): {note}");
                    }
                    let stable = stable_flags(&p, &curve)?;
                    Ok((label, p, curve, stable))
                })
                .collect::<Result<Vec<_>, CliError>>()?;
            write_family_csv(out, &curves)
        } else {
            let params = self.params.resolve()?;
            let curve = self.trace(&params)?;
            if let Some(note) = &curve.note {
                eprintln!("note: {note}");
            }
            write_curve_csv(out, &params, &curve, &stable_flags(&params, &curve)?)
        }
    }

    /// The curve of one parameter set by the selected method.
    pub fn trace(&self, params: &Params) -> Result<SteadyCurve, CliError> {
        let curve = match (self.passive, self.method) {
            (true, _) => solve_passive(params, &CurveOptions::default())?,
            (false, Method::Fast) if self.film == Film::Reynolds => {
                curve_with_film(params, &CurveOptions::default(), self.film)
                    .map_err(crate::cmd::field::film_error)?
            }
            (false, Method::Fast) => solve_curve(params, &CurveOptions::default())?,
            (false, Method::Paper) => solve_curve_paper(params, &PaperOptions::default())?,
        };
        Ok(curve)
    }
}

/// The dynamic-stability flag of every point at the parameters' moving mass.
fn stable_flags(params: &Params, curve: &SteadyCurve) -> Result<Vec<bool>, CliError> {
    stability_along(params, curve).map_err(crate::cmd::step::cli_error)
}
