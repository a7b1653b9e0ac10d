//! The curve of `aeropad.curve`: the CLI's own tracer at its resolution, or the same
//! solvers at a resolution the caller picks; written by the CLI's CSV writer.

use aeropad_cli::cmd::curve::{CurveArgs, Method};
use aeropad_cli::cmd::field::film_error;
use aeropad_cli::cmd::step::cli_error;
use aeropad_cli::{write_curve_csv, CliError};
use aeropad_model::dynamics::stability_along;
use aeropad_model::film2d::{curve_with_film, Film};
use aeropad_model::{solve_curve, solve_passive, CurveOptions, Params, SteadyCurve};
use std::io::Write;

/// Fewest and most points a caller may ask for (the CLI traces 400 in the window).
pub const POINTS: (usize, usize) = (10, 100_000);

/// The curve `args` selects, at the CLI's resolution (`n` None) or with at least `n`
/// points in the gap window (the fast sweep only).
pub fn trace(args: &CurveArgs, p: &Params, n: Option<usize>) -> Result<SteadyCurve, CliError> {
    let Some(n) = n else {
        return args.trace(p);
    };
    if !(POINTS.0..=POINTS.1).contains(&n) {
        let rule = format!("must be {} … {} points (got {n})", POINTS.0, POINTS.1);
        return Err(CliError::input("n", rule));
    }
    if args.method == Method::Paper {
        return Err(CliError::input("n", "sets the fast sweep's resolution; the paper's procedure steps the load itself: drop n or use method='fast'"));
    }
    let defaults = CurveOptions::default();
    let opts = CurveOptions {
        min_points: n,
        max_points: defaults.max_points.max(8 * n),
        ..defaults
    };
    Ok(match (args.passive, args.film) {
        (true, _) => solve_passive(p, &opts)?,
        (false, Film::Reynolds) => curve_with_film(p, &opts, args.film).map_err(film_error)?,
        (false, Film::Lumped) => solve_curve(p, &opts)?,
    })
}

/// The CLI's curve CSV of `curve` (with each point's dynamic-stability flag).
pub fn write_csv(out: &mut dyn Write, p: &Params, curve: &SteadyCurve) -> Result<(), CliError> {
    let stable = stability_along(p, curve).map_err(cli_error)?;
    write_curve_csv(out, p, curve, &stable)
}
