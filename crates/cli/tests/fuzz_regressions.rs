//! Replays the kept fuzz inputs of the `cli` target (`fuzz/regressions/cli`) through the
//! very property checks the fuzz target runs (the files of `fuzz/src` are included with
//! `#[path]`), so plain `cargo test` covers every interesting or once-failing command
//! line without cargo-fuzz or a nightly toolchain.

#[path = "../../../fuzz/src/cli_check.rs"]
mod cli_check;
#[path = "../../../fuzz/src/reader.rs"]
mod reader;
// `assert_open_fixed` is for `open-*` inputs, of which the CLI target has none now.
#[allow(dead_code)]
#[path = "../../../fuzz/src/replay.rs"]
mod replay;

use std::path::PathBuf;

#[test]
fn kept_cli_inputs_hold() {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../fuzz/regressions/cli");
    replay::assert_kept_hold(&dir, cli_check::check_cli);
}
