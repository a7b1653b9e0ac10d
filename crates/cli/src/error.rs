//! Errors of the command-line front end and their exit codes: every bad input (a
//! parameter, a subcommand flag, a load the curve cannot carry) is exit code 2 with one
//! line on stderr naming the key or flag.

use aeropad_model::{ParamError, SolveError};
use std::io;
use thiserror::Error;

/// Exit code of every bad-input error (and of clap's usage errors).
pub const EXIT_BAD_INPUT: u8 = 2;
/// Exit code when the output cannot be written (other than a closed pipe).
pub const EXIT_IO: u8 = 1;

/// Why a subcommand failed.
#[derive(Debug, Error)]
pub enum CliError {
    /// A model parameter is invalid (names the key and the rule).
    #[error(transparent)]
    Param(#[from] ParamError),
    /// The model could not produce a result for valid parameters.
    #[error(transparent)]
    Solve(#[from] SolveError),
    /// A subcommand's own flag is invalid or the flags do not fit together.
    #[error("`{flag}`: {rule}")]
    Input {
        /// The flag, e.g. `--p1-mpa`.
        flag: &'static str,
        /// The rule, in words.
        rule: String,
    },
    /// The model returned a non-finite number where the output needs a finite one;
    /// refused rather than printed as NaN.
    #[error("the model returned a non-finite `{field}`; nothing printed")]
    NonFinite {
        /// Output field name.
        field: &'static str,
    },
    /// Writing the output failed.
    #[error("cannot write the output: {0}")]
    Io(#[from] io::Error),
}

impl CliError {
    /// [`CliError::Input`]: `flag` breaks `rule`.
    pub fn input(flag: &'static str, rule: impl Into<String>) -> CliError {
        CliError::Input {
            flag,
            rule: rule.into(),
        }
    }

    /// The process exit code: 2 for bad input and model errors, 1 for a write failure,
    /// 0 for a closed pipe (`aeropad curve | head` is not an error).
    pub fn exit_code(&self) -> u8 {
        match self {
            CliError::Io(e) if e.kind() == io::ErrorKind::BrokenPipe => 0,
            CliError::Io(_) => EXIT_IO,
            _ => EXIT_BAD_INPUT,
        }
    }

    /// The message as one line (no embedded newlines), without the `error: ` prefix.
    pub fn one_line(&self) -> String {
        self.to_string()
            .split_whitespace()
            .collect::<Vec<_>>()
            .join(" ")
    }
}

/// Check that the value of the subcommand flag `flag` is > 0; else the input error
/// with `rule(value)`.
pub fn positive(
    flag: &'static str,
    value: f64,
    rule: impl FnOnce(f64) -> String,
) -> Result<(), CliError> {
    if value > 0.0 {
        Ok(())
    } else {
        Err(CliError::input(flag, rule(value)))
    }
}

/// Check that an output value is finite.
pub fn finite(field: &'static str, v: f64) -> Result<f64, CliError> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(CliError::NonFinite { field })
    }
}

/// Check that an output value is not NaN (±∞ is allowed: stiffness at a fold).
pub fn not_nan(field: &'static str, v: f64) -> Result<f64, CliError> {
    if v.is_nan() {
        Err(CliError::NonFinite { field })
    } else {
        Ok(v)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exit_codes() {
        let e = CliError::input("--load", "x");
        assert_eq!(e.exit_code(), 2);
        let e = CliError::Io(io::Error::from(io::ErrorKind::BrokenPipe));
        assert_eq!(e.exit_code(), 0);
        let e = CliError::Io(io::Error::from(io::ErrorKind::PermissionDenied));
        assert_eq!(e.exit_code(), 1);
    }

    #[test]
    fn one_line_joins_lines() {
        let e = CliError::input("--x", "a\nb");
        assert_eq!(e.one_line(), "`--x`: a b");
    }

    #[test]
    fn nan_is_refused_infinity_only_where_allowed() {
        assert!(finite("h_um", f64::NAN).is_err());
        assert!(finite("h_um", f64::INFINITY).is_err());
        assert!(not_nan("stiffness", f64::INFINITY).is_ok());
        assert!(not_nan("stiffness", f64::NAN).is_err());
    }
}
