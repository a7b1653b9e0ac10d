//! The `aeropad` command line: subcommands over the Aeropad model (curve CSV, point and
//! partials JSON, tuning; dynamics: step CSV, stability JSON, dynstiff CSV), with the
//! model parameters as `--KEY VALUE` flags generated from the model's key table. Every
//! bad input exits with code 2 and one stderr line.
//!
//! To add a subcommand: a module in [`cmd`] with an `Args` struct (flatten
//! [`args::ParamFlags`]) and a `run(&self, &Params, &mut dyn Write)` (the parameters
//! resolved from those flags), one [`Command`] variant, and its arm in [`Command::run`].

pub mod args;
pub mod cmd;
pub mod error;
pub mod output;

pub use error::CliError;
pub use output::{write_curve_csv, write_family_csv};

use clap::{Parser, Subcommand};
use std::ffi::OsString;
use std::io::{self, BufWriter, Write};
use std::process::ExitCode;

/// `aeropad`: the steady characteristic of a grooved air pad fed through a diaphragm valve.
#[derive(Debug, Parser)]
#[command(
    name = "aeropad",
    version,
    about = "Steady characteristic of a grooved air pad fed through a diaphragm valve (Ghodsiyeh et al. 2019)",
    arg_required_else_help = true
)]
pub struct Cli {
    /// The subcommand.
    #[command(subcommand)]
    pub command: Command,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Load–gap characteristic as CSV, one row per point ordered by P1
    Curve(cmd::curve::CurveArgs),
    /// Equilibrium at one external load, as JSON
    Point(cmd::point::PointArgs),
    /// Linearised stiffness (eq 17–24) at (h, P1, x), as JSON
    Partials(cmd::partials::PartialsArgs),
    /// k_m for a given x_n (--xn), or x_n for a given k_m (--km), at which the S-bend just vanishes
    Tune(cmd::tune::TuneArgs),
    /// The (k_m, x_n) minimising the gap spread over a load range, as JSON
    Design(cmd::design::DesignArgs),
    /// The k_m × x_n design map (class and flat band per cell), as CSV
    Map(cmd::map::MapArgs),
    /// Monte-Carlo tolerance study over a load range: yield, spread quantiles, gap band, sensitivity, as JSON
    Tolerance(cmd::tolerance::ToleranceArgs),
    /// The parameter table: keys, units, defaults and allowed ranges (Markdown)
    Keys(cmd::keys::KeysArgs),
    /// Response to a step of the external load (adaptive integration), as CSV over time
    Step(cmd::step::StepArgs),
    /// Linear stability and critical moving mass of the equilibrium at one load, as JSON
    Stability(cmd::stability::StabilityArgs),
    /// Dynamic stiffness K(jω) = −ΔF/Δh at one load, as CSV over frequency
    Dynstiff(cmd::dynstiff::DynstiffArgs),
    /// The 2-D Reynolds film at one (P1, h): load, flow, orifice pressures, L, as JSON (--grid: the field as CSV)
    Field(cmd::field::FieldArgs),
    /// Fit model parameters to measured loads and gaps (CSV), as JSON with 95 % intervals
    Fit(cmd::fit::FitArgs),
}

impl Command {
    /// Run the subcommand, writing its output to `out`. A subcommand on one parameter
    /// set gets it resolved from its flags here, before it checks its own flags;
    /// `curve` (a preset's family, or its flag rules first) and `keys` resolve none.
    pub fn run(&self, out: &mut dyn Write) -> Result<(), CliError> {
        match self {
            Command::Curve(a) => a.run(out),
            Command::Keys(a) => a.run(out),
            Command::Point(a) => a.run(&a.params.resolve()?, out),
            Command::Partials(a) => a.run(&a.params.resolve()?, out),
            Command::Tune(a) => a.run(&a.params.resolve()?, out),
            Command::Design(a) => a.run(&a.params.resolve()?, out),
            Command::Map(a) => a.run(&a.params.resolve()?, out),
            Command::Tolerance(a) => a.run(&a.params.resolve()?, out),
            Command::Step(a) => a.run(&a.params.resolve()?, out),
            Command::Stability(a) => a.run(&a.params.resolve()?, out),
            Command::Dynstiff(a) => a.run(&a.params.resolve()?, out),
            Command::Field(a) => a.run(&a.params.resolve()?, out),
            Command::Fit(a) => a.run(&a.params.resolve()?, out),
        }
    }
}

/// A clap error as one line: the lines before `Usage:` joined (a list after a line
/// ending in `:` is appended, tips go in parentheses).
pub fn clap_error_line(err: &clap::Error) -> String {
    let text = err.to_string();
    let parts: Vec<&str> = text
        .lines()
        .map(str::trim)
        .take_while(|l| !l.starts_with("Usage:") && !l.starts_with("For more information"))
        .filter(|l| !l.is_empty())
        .map(|l| {
            l.strip_prefix('[')
                .and_then(|l| l.strip_suffix(']'))
                .unwrap_or(l)
        })
        .collect();
    match parts.split_first() {
        None => "error: invalid command line".to_string(),
        Some((head, [])) => head.to_string(),
        Some((head, rest)) if head.ends_with(':') => format!("{head} {}", rest.join(", ")),
        Some((head, rest)) => format!("{head} ({})", rest.join("; ")),
    }
}

/// Parse `argv`, run, print; returns the process exit code (0 ok, 2 bad input).
pub fn main_with_args<I, T>(argv: I) -> ExitCode
where
    I: IntoIterator<Item = T>,
    T: Into<OsString> + Clone,
{
    let cli = match Cli::try_parse_from(argv) {
        Ok(cli) => cli,
        Err(e) if !e.use_stderr() => {
            // --help, --version: the full text on stdout (a closed pipe is not an error).
            let _ = write!(io::stdout(), "{e}");
            return ExitCode::SUCCESS;
        }
        Err(e) if e.kind() == clap::error::ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand => {
            let _ = write!(io::stderr(), "{e}");
            return ExitCode::from(error::EXIT_BAD_INPUT);
        }
        Err(e) => {
            let _ = writeln!(io::stderr(), "{}", clap_error_line(&e));
            return ExitCode::from(error::EXIT_BAD_INPUT);
        }
    };
    let stdout = io::stdout();
    let mut out = BufWriter::new(stdout.lock());
    let result = cli.command.run(&mut out).and_then(|()| Ok(out.flush()?));
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            let code = e.exit_code();
            if code != 0 {
                let _ = writeln!(io::stderr(), "error: {}", e.one_line());
            }
            ExitCode::from(code)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::CommandFactory;

    #[test]
    fn command_is_well_formed() {
        Cli::command().debug_assert();
    }

    #[test]
    fn clap_errors_become_one_line_naming_the_flag() {
        let e = Cli::try_parse_from(["aeropad", "point"]).unwrap_err();
        let line = clap_error_line(&e);
        assert!(line.contains("--load") && !line.contains('\n'), "{line}");
        let e = Cli::try_parse_from(["aeropad", "curve", "--bogus", "1"]).unwrap_err();
        let line = clap_error_line(&e);
        assert!(line.contains("--bogus") && !line.contains('\n'), "{line}");
    }

    #[test]
    fn negative_values_both_ways() {
        for argv in [
            ["aeropad", "curve", "--xn", "-30"],
            ["aeropad", "curve", "--xn=-30", ""],
        ] {
            let argv: Vec<&str> = argv.into_iter().filter(|a| !a.is_empty()).collect();
            let Command::Curve(a) = Cli::try_parse_from(argv).unwrap().command else {
                panic!("not curve")
            };
            assert_eq!(a.params.values.len(), 1);
            assert_eq!(a.params.values[0].1, "-30");
        }
    }
}
