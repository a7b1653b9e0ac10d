//! Replays the kept fuzz inputs of the model's targets (`fuzz/regressions/query`,
//! `fuzz/regressions/params`) through the very property checks the fuzz targets run
//! (the files of `fuzz/src` are included with `#[path]`), so plain `cargo test` covers
//! every interesting or once-failing input without cargo-fuzz or a nightly toolchain.

// The reader also serves the CLI target, which uses more of it.
#[allow(dead_code)]
#[path = "../../../fuzz/src/reader.rs"]
mod reader;

#[path = "../../../fuzz/src/params_check.rs"]
mod params_check;
#[path = "../../../fuzz/src/query_check.rs"]
mod query_check;
#[path = "../../../fuzz/src/replay.rs"]
// `assert_open_fixed` is for findings still open (none now).
#[allow(dead_code)]
mod replay;

use std::path::PathBuf;

fn regressions(target: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../fuzz/regressions")
        .join(target)
}

#[test]
fn kept_query_inputs_hold() {
    replay::assert_kept_hold(&regressions("query"), query_check::check_query);
}

#[test]
fn kept_params_inputs_hold() {
    replay::assert_kept_hold(&regressions("params"), params_check::check_params);
}
