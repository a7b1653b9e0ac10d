//! Measurements from a test rig: the CSV format, its parser and its errors.
//!
//! A file is a header line and one data row per operating point. `load_n` \[N\] and
//! `h_um` \[µm\] are required; `flow_nl_min` \[Nl/min\], `p1_mpa` \[MPa\] or `p1_pa`
//! \[Pa\] (as `aeropad curve` writes it) and `x_um` \[µm\] are optional. Each of them
//! may have an uncertainty column `<column>_sd` (one standard deviation, same unit).
//! The units are those of the key table and of the curve CSV, so an exported curve
//! reads back in. Lines starting with `#` are comments; blank lines are skipped; other
//! columns are ignored (and named in [`Measurements::warnings`]).

mod error;
mod measurements;
mod parse;

pub use error::DataError;
pub use measurements::{Measurements, Quantity, Series};
pub use parse::{parse_measurement_bytes, parse_measurements, MAX_BYTES};
