//! Helpers shared by the CLI's integration tests: run the binary, check the exit code
//! and the streams, parse its CSV.

// Each test binary uses its own subset of these helpers.
#![allow(dead_code)]

use std::process::{Command, Output};

pub fn run(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_aeropad"))
        .args(args)
        .output()
        .expect("the aeropad binary runs")
}

/// Run, expect exit 0 and no NaN on stdout; return (stdout, stderr).
pub fn ok_out(args: &[&str]) -> (String, String) {
    let out = run(args);
    let stdout = String::from_utf8(out.stdout).expect("utf-8 stdout");
    let stderr = String::from_utf8(out.stderr).expect("utf-8 stderr");
    assert_eq!(out.status.code(), Some(0), "{args:?}: stderr {stderr}");
    assert!(
        !stdout.to_ascii_lowercase().contains("nan"),
        "{args:?}: NaN in output"
    );
    (stdout, stderr)
}

/// As [`ok_out`], also expecting an empty stderr; return stdout.
pub fn ok(args: &[&str]) -> String {
    let (stdout, stderr) = ok_out(args);
    assert!(stderr.is_empty(), "{args:?}: stderr {stderr}");
    stdout
}

/// Run, expect exit 2, nothing on stdout and exactly one stderr line containing `needle`.
pub fn bad(args: &[&str], needle: &str) -> String {
    let out = run(args);
    let stderr = String::from_utf8(out.stderr).expect("utf-8 stderr");
    assert_eq!(out.status.code(), Some(2), "{args:?}: stderr {stderr}");
    assert!(out.stdout.is_empty(), "{args:?}: stdout not empty");
    let lines: Vec<&str> = stderr.lines().collect();
    assert_eq!(lines.len(), 1, "{args:?}: stderr not one line: {stderr}");
    assert!(
        lines[0].contains(needle),
        "{args:?}: `{needle}` not in `{}`",
        lines[0]
    );
    assert!(!stderr.contains("panicked"), "{args:?}: {stderr}");
    lines[0].to_string()
}

/// A parsed curve CSV: the header's columns and the rows' fields.
pub struct Csv {
    pub cols: Vec<String>,
    pub rows: Vec<Vec<String>>,
}

impl Csv {
    pub fn parse(text: &str) -> Csv {
        let mut lines = text.lines();
        let cols: Vec<String> = lines
            .next()
            .expect("header")
            .split(',')
            .map(String::from)
            .collect();
        let rows: Vec<Vec<String>> = lines
            .map(|l| l.split(',').map(String::from).collect())
            .collect();
        for r in &rows {
            assert_eq!(r.len(), cols.len(), "row {r:?}");
        }
        Csv { cols, rows }
    }

    pub fn col(&self, name: &str) -> usize {
        self.cols
            .iter()
            .position(|c| c == name)
            .unwrap_or_else(|| panic!("no column {name}"))
    }

    pub fn num(&self, name: &str) -> Vec<f64> {
        let i = self.col(name);
        self.rows
            .iter()
            .map(|r| {
                r[i].parse::<f64>()
                    .unwrap_or_else(|_| panic!("{name}: {}", r[i]))
            })
            .collect()
    }

    pub fn text(&self, name: &str) -> Vec<&str> {
        let i = self.col(name);
        self.rows.iter().map(|r| r[i].as_str()).collect()
    }
}
