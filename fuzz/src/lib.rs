//! Property checks behind Aeropad's fuzz targets. Each module turns fuzz bytes into an
//! input, runs it and returns `Err(description)` on a property violation (a panic in the
//! code under test propagates as a panic). The replay tests of `crates/model` and
//! `crates/cli` include these same files with `#[path]`, so CI re-checks the kept corpus
//! in `fuzz/regressions/<target>/` with exactly these properties.

#![forbid(unsafe_code)]

pub mod cli_check;
pub mod params_check;
pub mod query_check;
pub mod reader;
pub mod replay;
