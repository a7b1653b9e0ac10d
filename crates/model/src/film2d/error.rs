//! Why the 2-D film cannot be solved: the one error of the film's grid, solve and curve.

use crate::error::SolveError;
use thiserror::Error;

/// Why the 2-D film cannot be solved. Each variant names its input.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum Film2dError {
    /// The cell size does not fit the geometry (grooves and orifices off the nodes).
    #[error("cell_mm = {cell_mm} mm: {why}")]
    Cell {
        /// The cell size \[mm\].
        cell_mm: f64,
        /// The rule it breaks.
        why: &'static str,
    },
    /// The 2-D film places exactly the paper's four orifices.
    #[error("n = {n}: the 2-D film places exactly 4 orifices (midpoints of the loop's sides)")]
    Orifices {
        /// The requested number of orifices.
        n: u32,
    },
    /// The gap must be positive and finite.
    #[error("h = {h_um} µm: the gap must be positive")]
    Gap {
        /// The gap \[µm\].
        h_um: f64,
    },
    /// A parameter or solver error of the model.
    #[error(transparent)]
    Solve(#[from] SolveError),
}

impl Film2dError {
    /// The input the error is about: "cell_mm", "n", "h", or the parameter key.
    pub fn field(&self) -> &str {
        match self {
            Film2dError::Cell { .. } => "cell_mm",
            Film2dError::Orifices { .. } => "n",
            Film2dError::Gap { .. } => "h",
            Film2dError::Solve(SolveError::Param(p)) => p.key(),
            Film2dError::Solve(_) => "solve",
        }
    }
}
