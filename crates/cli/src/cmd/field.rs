//! `aeropad field`: the 2-D Reynolds film at one operating point (P1, h), as JSON
//! (load, flow, orifice pressures, mean loop pressure, L both ways), or with `--grid`
//! the pressure field over the whole pad as CSV `x_mm,y_mm,p_pa`.

use crate::args::{finite_f64, ParamFlags};
use crate::error::CliError;
use crate::output::write_json;
use aeropad_model::film2d::{solve_field, FieldSolution, Film, Film2dError};
use aeropad_model::params::{Params, AIR_CONSUMPTION};
use clap::Args;
use serde::Serialize;
use std::io::Write;

/// Flags of `aeropad field`.
#[derive(Debug, Clone, Args)]
pub struct FieldArgs {
    /// Gap h [µm].
    #[arg(long = "h-um", value_name = "H", allow_negative_numbers = true, value_parser = finite_f64)]
    pub h_um: f64,
    /// Feed (valve chamber) pressure P1, absolute [MPa].
    #[arg(long = "p1-mpa", value_name = "P", allow_negative_numbers = true, value_parser = finite_f64)]
    pub p1_mpa: f64,
    /// Grid cell [mm]; A/2, B/2, a/2 and b/2 must be whole multiples of it.
    #[arg(long = "cell-mm", value_name = "D", default_value_t = 0.25, allow_negative_numbers = true, value_parser = finite_f64)]
    pub cell_mm: f64,
    /// Write the pressure field as CSV `x_mm,y_mm,p_pa` (whole pad) instead of the JSON.
    #[arg(long)]
    pub grid: bool,
    /// Model parameters.
    #[command(flatten)]
    pub params: ParamFlags,
}

/// The JSON record of `aeropad field` (SI or the unit in the name).
#[derive(Debug, Clone, Serialize)]
pub struct FieldRecord {
    /// Load F = ∬ (p − Pa) dA \[N\].
    pub load_n: f64,
    /// Pad flow Σ G2_j \[kg/s\].
    pub flow_kg_s: f64,
    /// Pad flow \[Nl/min ANR\].
    pub flow_nl_min: f64,
    /// Pocket pressure of the orifices on the loop's short sides \[Pa\].
    pub p2_short_pa: f64,
    /// Pocket pressure of the orifices on the loop's long sides \[Pa\].
    pub p2_long_pa: f64,
    /// Mean pressure inside the groove loop \[Pa\].
    pub p0_mean_pa: f64,
    /// L_2d = (P0,2d − Pa)/(P2 − Pa).
    pub l_factor_2d: f64,
    /// The paper's L(h).
    pub l_factor_paper: f64,
    /// Grid cells of the solved quarter pad.
    pub cells: usize,
}

/// A 2-D film error as a CLI error naming the flag.
pub fn film_error(e: Film2dError) -> CliError {
    let flag = match e.field() {
        "cell_mm" => "--cell-mm",
        "n" => "--n",
        "h" => "--h-um",
        _ => {
            return match e {
                Film2dError::Solve(s) => CliError::Solve(s),
                other => CliError::input("--film", other.to_string()),
            }
        }
    };
    CliError::input(flag, e.to_string())
}

/// `lumped` or `reynolds` (the value parser of `--film`).
pub fn parse_film(text: &str) -> Result<Film, String> {
    Film::parse(text).ok_or_else(|| format!("`{text}` is not a film model: use lumped or reynolds"))
}

impl FieldArgs {
    /// Solve and write JSON or the CSV grid.
    pub fn run(&self, params: &Params, out: &mut dyn Write) -> Result<(), CliError> {
        let p1 = self.p1_mpa * 1e6;
        if !(p1 > params.pa) {
            return Err(CliError::input(
                "--p1-mpa",
                format!(
                    "P1 must exceed the ambient pressure Pa = {} MPa",
                    params.pa * 1e-6
                ),
            ));
        }
        let s =
            solve_field(params, p1, self.h_um * 1e-6, self.cell_mm * 1e-3).map_err(film_error)?;
        if self.grid {
            return write_grid(out, &s);
        }
        let rec = FieldRecord {
            load_n: crate::error::finite("load_n", s.load)?,
            flow_kg_s: crate::error::finite("flow_kg_s", s.flow)?,
            flow_nl_min: AIR_CONSUMPTION.from_si(params, s.flow),
            p2_short_pa: s.p2_short,
            p2_long_pa: s.p2_long,
            p0_mean_pa: s.p0_mean,
            l_factor_2d: crate::error::finite("l_factor_2d", s.l_2d)?,
            l_factor_paper: s.l_paper,
            cells: (s.nodes.0 - 1) * (s.nodes.1 - 1),
        };
        write_json(out, &rec)
    }
}

/// The field over the whole pad (the quarter mirrored), x fastest within rows of y.
fn write_grid(out: &mut dyn Write, s: &FieldSolution) -> Result<(), CliError> {
    writeln!(out, "x_mm,y_mm,p_pa")?;
    let (nx, ny) = (s.nodes.0 as i64, s.nodes.1 as i64);
    let quarter = s.origin == (0.0, 0.0);
    let (ilo, jlo) = if quarter {
        (-(nx - 1), -(ny - 1))
    } else {
        (0, 0)
    };
    for j in jlo..ny {
        for i in ilo..nx {
            let k = (i.unsigned_abs() as usize) * s.nodes.1 + j.unsigned_abs() as usize;
            let x = if quarter {
                i as f64 * s.cell
            } else {
                s.xy(k).0
            };
            let y = if quarter {
                j as f64 * s.cell
            } else {
                s.xy(k).1
            };
            writeln!(out, "{},{},{}", x * 1e3, y * 1e3, s.p[k])?;
        }
    }
    Ok(())
}
