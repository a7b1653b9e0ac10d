//! Replay of the kept fuzz inputs in `fuzz/regressions/<target>/` through a target's
//! property check, for plain `cargo test` (CI) without cargo-fuzz. Files named `open-*`
//! are known, still-open failures: they are replayed by an ignored test that passes
//! once they are fixed (then drop the `open-` prefix so the main replay keeps them).

use std::path::Path;

/// A target's property check: `Err(description)` on a violation.
pub type Check = fn(&[u8]) -> Result<(), String>;

/// The files of `dir` whose name does (`open`) or does not start with `open-`, by name.
fn inputs(dir: &Path, open: bool) -> Vec<(String, Vec<u8>)> {
    let entries = std::fs::read_dir(dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display()));
    let mut files: Vec<(String, Vec<u8>)> = entries
        .map(|e| {
            e.unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
                .path()
        })
        .filter(|p| p.is_file())
        .filter_map(|p| {
            let name = p.file_name()?.to_string_lossy().into_owned();
            (name.starts_with("open-") == open && !name.starts_with('.')).then(|| {
                let bytes = std::fs::read(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()));
                (name, bytes)
            })
        })
        .collect();
    files.sort();
    files
}

/// Run `check` on each input; one line per failure (violation or panic), naming the file.
fn failures(files: &[(String, Vec<u8>)], check: Check) -> Vec<String> {
    files
        .iter()
        .filter_map(
            |(name, bytes)| match std::panic::catch_unwind(|| check(bytes)) {
                Ok(Ok(())) => None,
                Ok(Err(violation)) => Some(format!("{name}: {violation}")),
                Err(panic) => {
                    let msg = panic
                        .downcast_ref::<String>()
                        .map(String::as_str)
                        .or_else(|| panic.downcast_ref::<&str>().copied())
                        .unwrap_or("(non-text panic payload)");
                    Some(format!("{name}: panicked: {msg}"))
                }
            },
        )
        .collect()
}

/// Run `check` on each input and fail naming every failure: "N of M `inputs` `fail`".
fn assert_none_fail(files: &[(String, Vec<u8>)], check: Check, inputs: &str, fail: &str) {
    let bad = failures(files, check);
    assert!(
        bad.is_empty(),
        "{} of {} {inputs} {fail}:\n{}",
        bad.len(),
        files.len(),
        bad.join("\n")
    );
}

/// Every kept input of `dir` (not `open-*`) satisfies `check`; there is at least one.
pub fn assert_kept_hold(dir: &Path, check: Check) {
    let files = inputs(dir, false);
    assert!(!files.is_empty(), "no kept inputs in {}", dir.display());
    let inputs = format!("kept inputs in {}", dir.display());
    assert_none_fail(&files, check, &inputs, "fail");
}

/// Every input of `dir` named `prefix*` (an `open-…` prefix: one known bug) satisfies
/// `check`; fails while the bug is open.
pub fn assert_open_fixed(dir: &Path, prefix: &str, check: Check) {
    assert!(
        prefix.starts_with("open-"),
        "`{prefix}` is not an open-* prefix"
    );
    let mut files = inputs(dir, true);
    files.retain(|(name, _)| name.starts_with(prefix));
    assert!(
        !files.is_empty(),
        "no {prefix}* inputs in {}",
        dir.display()
    );
    let inputs = format!("open inputs in {}", dir.display());
    assert_none_fail(&files, check, &inputs, "still fail");
}
