//! `aeropad fit` on the command line: the JSON report on the synthetic rig data, the CSV
//! of predictions, the identifiability warning, and one line naming row and column (or
//! key) for each bad input.

mod common;

use common::{bad, ok_out, run, Csv};
use std::path::PathBuf;

fn data(name: &str) -> String {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../tests/data")
        .join(name)
        .to_string_lossy()
        .into_owned()
}

/// A temporary file with `bytes`, removed when dropped.
struct Temp(PathBuf);

impl Temp {
    fn new(name: &str, bytes: &[u8]) -> Temp {
        let p = std::env::temp_dir().join(format!("aeropad-fit-{}-{name}", std::process::id()));
        std::fs::write(&p, bytes).unwrap();
        Temp(p)
    }

    fn path(&self) -> &str {
        self.0.to_str().unwrap()
    }
}

impl Drop for Temp {
    fn drop(&mut self) {
        let _ = std::fs::remove_file(&self.0);
    }
}

#[test]
fn fit_prints_the_report_fields_in_display_units() {
    let (out, _) = ok_out(&[
        "fit",
        "--data",
        &data("rig_gap_flow.csv"),
        "--fit",
        "km,xn,xbp",
    ]);
    let v: serde_json::Value = serde_json::from_str(&out).expect("JSON");
    for field in [
        "fitted",
        "correlation",
        "identifiable",
        "confounded",
        "residual_rms",
        "points",
        "starts",
        "converged",
    ] {
        assert!(v.get(field).is_some(), "{field} missing: {out}");
    }
    let km = &v["fitted"]["km"];
    assert_eq!(km["unit"], "N/m");
    assert_eq!(v["fitted"]["xn"]["unit"], "µm");
    let (value, lo, hi) = (
        km["value"].as_f64().unwrap(),
        km["ci95"][0].as_f64().unwrap(),
        km["ci95"][1].as_f64().unwrap(),
    );
    assert!(lo < value && value < hi, "{km}");
    // Display units: k_m in N/m near the rig's 2.6e5, x_n in µm near −18.
    assert!((1e5..1e6).contains(&value), "{km}");
    let xn = v["fitted"]["xn"]["value"].as_f64().unwrap();
    assert!((-40.0..0.0).contains(&xn), "{xn}");
    assert_eq!(v["points"], 16);
    assert_eq!(v["starts"], 8);
    assert!(v["residual_rms"]["h_um"].as_f64().unwrap() > 0.0);
    assert!(v["residual_rms"]["flow_nl_min"].as_f64().unwrap() > 0.0);
    assert_eq!(v["correlation"].as_array().unwrap().len(), 3);
}

#[test]
fn fit_csv_writes_prediction_and_residual_per_row() {
    let (out, _) = ok_out(&[
        "fit",
        "--data",
        &data("rig_gap_flow.csv"),
        "--fit",
        "km,xn",
        "--starts",
        "2",
        "--format",
        "csv",
    ]);
    let csv = Csv::parse(&out);
    assert_eq!(csv.rows.len(), 16);
    let (h, fit, res) = (
        csv.col("h_um"),
        csv.col("h_um_fit"),
        csv.col("h_um_residual"),
    );
    for r in &csv.rows {
        let v = |i: usize| r[i].parse::<f64>().unwrap();
        assert!((v(h) - v(fit) - v(res)).abs() < 1e-9, "{r:?}");
    }
    assert!(csv.cols.contains(&"flow_nl_min_residual".to_string()));
}

#[test]
fn confounded_membrane_parameters_are_explained_on_stderr() {
    let (out, err) = ok_out(&[
        "fit",
        "--data",
        &data("rig_gap_flow.csv"),
        "--fit",
        "km,dm",
        "--starts",
        "2",
    ]);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["identifiable"], false);
    assert_eq!(v["confounded"][0][0], "km");
    assert_eq!(v["confounded"][0][1], "dm");
    let lines: Vec<&str> = err.lines().collect();
    assert_eq!(lines.len(), 1, "{err}");
    assert!(
        lines[0].contains("A_m/k_m") && lines[0].contains("fix one"),
        "{err}"
    );
}

#[test]
fn bad_data_names_row_and_column() {
    let t = Temp::new("nan.csv", b"load_n,h_um\n100,12\n150,abc\n");
    bad(&["fit", "--data", t.path()], "row 2");
    bad(&["fit", "--data", t.path()], "`h_um`");
    let t = Temp::new("neg.csv", b"load_n,h_um\n100,12\n-150,10\n");
    bad(
        &["fit", "--data", t.path()],
        "row 2 (line 3), column `load_n`",
    );
    let t = Temp::new("neg_h.csv", b"load_n,h_um\n100,-12\n");
    bad(
        &["fit", "--data", t.path()],
        "row 1 (line 2), column `h_um`",
    );
    let t = Temp::new("missing.csv", b"load_n,flow_nl_min\n100,3\n");
    bad(&["fit", "--data", t.path()], "no `h_um` column");
    let t = Temp::new("few.csv", b"load_n,h_um\n100,12\n150,10\n200,8\n250,7\n");
    bad(&["fit", "--data", t.path()], "at least 5 rows");
}

#[test]
fn empty_binary_and_huge_files_are_refused_with_a_message() {
    let t = Temp::new("empty.csv", b"");
    bad(&["fit", "--data", t.path()], "empty");
    let t = Temp::new("binary.csv", &[0x7f, b'E', b'L', b'F', 0, 1, 2, 3]);
    bad(&["fit", "--data", t.path()], "not text");
    // 100 MB (sparse): refused from its size before it is read.
    let t = Temp::new("huge.csv", b"");
    std::fs::OpenOptions::new()
        .write(true)
        .open(&t.0)
        .unwrap()
        .set_len(100_000_000)
        .unwrap();
    let started = std::time::Instant::now();
    bad(&["fit", "--data", t.path()], "10 MB");
    assert!(started.elapsed().as_secs() < 5);
    bad(&["fit", "--data", "/nonexistent/rig.csv"], "cannot read");
}

#[test]
fn an_unknown_key_to_fit_is_named() {
    bad(
        &[
            "fit",
            "--data",
            &data("rig_gap_only.csv"),
            "--fit",
            "km,bogus",
        ],
        "`--fit`: unknown parameter `bogus`",
    );
    bad(
        &["fit", "--data", &data("rig_gap_only.csv"), "--starts", "0"],
        "--starts",
    );
}

#[test]
fn an_exported_curve_reads_back_and_fits_to_its_own_parameters() {
    let curve = run(&["curve", "--km", "250000", "--xn", "-15"]);
    assert_eq!(curve.status.code(), Some(0));
    let text = String::from_utf8(curve.stdout).unwrap();
    // Every 25th row of the curve (the whole curve would fit, only slower).
    let mut lines = text.lines();
    let mut thin = vec![lines.next().unwrap().to_string()];
    thin.extend(lines.step_by(25).map(String::from));
    let t = Temp::new("curve.csv", (thin.join("\n") + "\n").as_bytes());
    let (out, err) = ok_out(&["fit", "--data", t.path(), "--fit", "km,xn", "--starts", "2"]);
    assert!(
        err.contains("ignored columns") && err.contains("p2_pa"),
        "{err}"
    );
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let km = v["fitted"]["km"]["value"].as_f64().unwrap();
    let xn = v["fitted"]["xn"]["value"].as_f64().unwrap();
    assert!((km / 250000.0 - 1.0).abs() < 1e-3, "{out}");
    assert!((xn + 15.0).abs() < 1e-2, "{out}");
}
