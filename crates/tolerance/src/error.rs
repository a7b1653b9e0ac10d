//! Why a study cannot run: every error names the key, field or file cell at fault.

use aeropad_model::design::DesignError;
use aeropad_model::{ParamError, SolveError};
use thiserror::Error;

/// A bad study input, or a model failure at the nominal point.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum StudyError {
    /// A tolerance text that is not `KEY=VALUE` or `KEY=VALUE%`.
    #[error("tolerance `{text}`: expected KEY=HALF-WIDTH (e.g. `km=5%`, `xn=1`, `dn=±0.01`)")]
    Syntax {
        /// The text as given (truncated).
        text: String,
    },
    /// A key that is not in the parameter table.
    #[error("tolerance on unknown key `{key}` (known: {known})")]
    UnknownKey {
        /// The key as given.
        key: String,
        /// The keys of the table, comma-separated.
        known: String,
    },
    /// A half-width that is not a finite number.
    #[error("tolerance of `{key}`: `{text}` is not a number")]
    NotANumber {
        /// The key.
        key: &'static str,
        /// The text of the half-width.
        text: String,
    },
    /// A half-width ≤ 0.
    #[error("tolerance of `{key}` must be a positive half-width (got {value})")]
    NotPositive {
        /// The key.
        key: &'static str,
        /// The half-width as given (display units or %).
        value: f64,
    },
    /// nominal ± half-width leaves the key's allowed range.
    #[error(
        "tolerance of `{key}`: {lo} … {hi} {unit} leaves the allowed range {min} … {max} {unit}"
    )]
    TooLarge {
        /// The key.
        key: &'static str,
        /// nominal − half-width, display units.
        lo: f64,
        /// nominal + half-width, display units.
        hi: f64,
        /// Allowed minimum, display units.
        min: f64,
        /// Allowed maximum, display units.
        max: f64,
        /// Display unit.
        unit: &'static str,
    },
    /// A whole-number key (the orifice count) cannot vary continuously.
    #[error("`{key}` is a whole number and cannot take a tolerance")]
    WholeNumberKey {
        /// The key.
        key: &'static str,
    },
    /// The same key toleranced twice.
    #[error("tolerance of `{key}` is given more than once")]
    Repeated {
        /// The key.
        key: &'static str,
    },
    /// No tolerance and no given samples: nothing varies.
    #[error("no tolerance given: name at least one (e.g. `km=5%`)")]
    NoTolerance,
    /// A sample count outside 1 ..= [`crate::MAX_SAMPLES`].
    #[error("`samples` must be 1 … {max} (got {value})")]
    Samples {
        /// The count given.
        value: usize,
        /// The most allowed.
        max: usize,
    },
    /// A spec that is not a positive finite spread.
    #[error("`spec` must be a positive gap spread (got {value_um} µm)")]
    Spec {
        /// The spec given \[µm\].
        value_um: f64,
    },
    /// A bad load range (empty, negative, above capacity): names `load_min`/`load_max`.
    #[error(transparent)]
    Loads(#[from] DesignError),
    /// The nominal parameters are invalid.
    #[error(transparent)]
    Param(#[from] ParamError),
    /// The model failed at the nominal point.
    #[error(transparent)]
    Solve(#[from] SolveError),
    /// A sample index range outside the study's samples.
    #[error("sample range {start}..{end} is outside 0..{total}")]
    Range {
        /// First index asked for.
        start: usize,
        /// One past the last.
        end: usize,
        /// The study's sample count ([`crate::Study::total_samples`]).
        total: usize,
    },
    /// A samples file that cannot be read as parameter sets.
    #[error("samples file: {0}")]
    File(#[from] FileError),
}

impl StudyError {
    /// The input at fault: `tol`, `samples`, `spec`, `load_min`, `load_max`, a parameter
    /// key, `range`, `samples_file` or `model`.
    pub fn field(&self) -> &str {
        match self {
            StudyError::Syntax { .. }
            | StudyError::UnknownKey { .. }
            | StudyError::NotANumber { .. }
            | StudyError::NotPositive { .. }
            | StudyError::TooLarge { .. }
            | StudyError::WholeNumberKey { .. }
            | StudyError::Repeated { .. }
            | StudyError::NoTolerance => "tol",
            StudyError::Samples { .. } => "samples",
            StudyError::Spec { .. } => "spec",
            StudyError::Loads(e) => e.field(),
            StudyError::Param(p) => p.key(),
            StudyError::Solve(_) => "model",
            StudyError::Range { .. } => "range",
            StudyError::File(_) => "samples_file",
        }
    }
}

/// A samples file (CSV of parameter sets) that cannot be used.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum FileError {
    /// No header line.
    #[error("empty file (a header of parameter keys is expected)")]
    Empty,
    /// A header column that is not a parameter key.
    #[error("unknown column `{column}` (known: {known})")]
    UnknownColumn {
        /// The column name.
        column: String,
        /// The keys of the table.
        known: String,
    },
    /// A column named twice.
    #[error("column `{column}` appears twice")]
    RepeatedColumn {
        /// The column name.
        column: String,
    },
    /// A row with another number of fields than the header.
    #[error("data row {row}: {got} fields, the header has {want}")]
    Width {
        /// 1-based data row (the header is row 0).
        row: usize,
        /// Fields in the row.
        got: usize,
        /// Fields in the header.
        want: usize,
    },
    /// A bad value (not a number, out of range, or breaking a cross-key rule).
    #[error("data row {row}, column {column} (`{key}`): {why}")]
    Value {
        /// 1-based data row.
        row: usize,
        /// 1-based column.
        column: usize,
        /// The column's key.
        key: String,
        /// The parameter rule broken.
        why: String,
    },
    /// No data rows, or more than [`crate::MAX_SAMPLES`].
    #[error("{rows} data rows (1 … {max} expected)")]
    Rows {
        /// Data rows found.
        rows: usize,
        /// The most allowed.
        max: usize,
    },
}
