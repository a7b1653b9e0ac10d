//! Why a measurement file was refused. Rows are 1-based and count data rows after the
//! header (comments and blank lines are not rows); `line` is the line in the file.

use thiserror::Error;

/// A measurement file that cannot be used, naming the row and column where it can.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum DataError {
    /// Larger than [`super::MAX_BYTES`].
    #[error("the measurement file has {bytes} bytes; at most {limit} bytes (10 MB) are read")]
    TooLarge {
        /// Size of the file.
        bytes: u64,
        /// The limit.
        limit: u64,
    },
    /// No header (nothing but comments and blank lines).
    #[error("the measurement file is empty: a header line and data rows are needed")]
    Empty,
    /// A NUL byte or invalid UTF-8: not a text CSV.
    #[error("the measurement file is not text ({why} at byte {offset}): a CSV file is needed")]
    Binary {
        /// What was found.
        why: &'static str,
        /// Byte offset of the first offending byte.
        offset: usize,
    },
    /// A header without a required column.
    #[error("the header has no `{column}` column (required: load_n, h_um)")]
    MissingColumn {
        /// The missing column.
        column: &'static str,
    },
    /// A column named twice, or P1 given both in Pa and in MPa.
    #[error("column `{column}` is given twice{detail}")]
    DuplicateColumn {
        /// The column.
        column: String,
        /// Extra explanation (empty or starting with `: `).
        detail: &'static str,
    },
    /// A header but no data row.
    #[error("the measurement file has a header but no data rows")]
    NoRows,
    /// A row with more or fewer fields than the header.
    #[error("row {row} (line {line}): {found} fields, the header has {expected}")]
    FieldCount {
        /// Data row, 1-based.
        row: usize,
        /// File line, 1-based.
        line: usize,
        /// Fields found.
        found: usize,
        /// Columns of the header.
        expected: usize,
    },
    /// A field of a used column that is not a finite decimal number.
    #[error("row {row} (line {line}), column `{column}`: `{text}` is not a number")]
    NotANumber {
        /// Data row, 1-based.
        row: usize,
        /// File line, 1-based.
        line: usize,
        /// Column name.
        column: String,
        /// The field (truncated).
        text: String,
    },
    /// A gap ≤ 0, a negative load or pressure, or an uncertainty ≤ 0.
    #[error("row {row} (line {line}), column `{column}`: {value} {rule}")]
    OutOfRange {
        /// Data row, 1-based.
        row: usize,
        /// File line, 1-based.
        line: usize,
        /// Column name.
        column: String,
        /// The value.
        value: f64,
        /// The rule, e.g. `is negative: a load must be ≥ 0`.
        rule: &'static str,
    },
}

impl DataError {
    /// The 1-based data row the error is about, if it is about one.
    pub fn row(&self) -> Option<usize> {
        match self {
            DataError::FieldCount { row, .. }
            | DataError::NotANumber { row, .. }
            | DataError::OutOfRange { row, .. } => Some(*row),
            _ => None,
        }
    }

    /// The column the error is about, if any.
    pub fn column(&self) -> Option<&str> {
        match self {
            DataError::MissingColumn { column } => Some(column),
            DataError::DuplicateColumn { column, .. }
            | DataError::NotANumber { column, .. }
            | DataError::OutOfRange { column, .. } => Some(column),
            _ => None,
        }
    }
}
