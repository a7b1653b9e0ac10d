//! `aeropad tolerance` and `aeropad design --robust` on the command line: the JSON
//! fields, the per-part CSV, and one-line refusals that leave no partial file.

mod common;

use common::{bad, ok, Csv};

const BASE: [&str; 9] = [
    "tolerance",
    "--load-min",
    "150",
    "--load-max",
    "250",
    "--spec-um",
    "0.6",
    "--samples",
    "40",
];

fn with<'a>(extra: &[&'a str]) -> Vec<&'a str> {
    let mut v: Vec<&str> = BASE.to_vec();
    v.extend_from_slice(extra);
    v
}

#[test]
fn tolerance_prints_yield_band_and_sensitivity() {
    let out = ok(&with(&[
        "--tol", "km=5%", "--tol", "xn=±1", "--tol", "dn=0.01",
    ]));
    let v: serde_json::Value = serde_json::from_str(&out).expect("JSON");
    let y = v["yield"].as_f64().unwrap();
    let ci = v["yield_ci95"].as_array().unwrap();
    assert!(
        ci[0].as_f64().unwrap() <= y && y <= ci[1].as_f64().unwrap(),
        "{out}"
    );
    assert_eq!(v["parts"], 40);
    assert_eq!(v["evaluations"], 200);
    assert!(v["gap_band"]["load_n"].as_array().unwrap().len() >= 20);
    assert!(v["nominal_spread_um"].as_f64().is_some());
    assert!(v["no_equilibrium"]["share"].as_f64().is_some());
    let keys: Vec<&str> = v["sensitivity"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| s["key"].as_str().unwrap())
        .collect();
    let mut sorted = keys.clone();
    sorted.sort();
    assert_eq!(sorted, ["dn", "km", "xn"]);
    // The same seed gives the same answer.
    assert_eq!(
        out,
        ok(&with(&[
            "--tol", "km=5%", "--tol", "xn=±1", "--tol", "dn=0.01"
        ]))
    );
}

#[test]
fn per_sample_csv_has_one_row_per_part() {
    let dir = std::env::temp_dir().join(format!("aeropad-tol-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("parts.csv");
    let p = path.to_str().unwrap();
    let out = ok(&with(&[
        "--tol",
        "km=5%",
        "--tol",
        "xn=1",
        "--per-sample",
        p,
        "--no-sobol",
    ]));
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let csv = Csv::parse(&std::fs::read_to_string(&path).unwrap());
    assert_eq!(csv.rows.len(), 40);
    let (spread, pass) = (csv.col("spread_um"), csv.col("pass"));
    csv.col("km");
    csv.col("min_stiffness_n_per_um");
    let passed = csv.rows.iter().filter(|r| r[pass] == "true").count();
    assert_eq!(passed as u64, v["passed"].as_u64().unwrap());
    for r in &csv.rows {
        let ok_spread = r[spread].parse::<f64>().is_ok_and(|s| s <= 0.6);
        assert_eq!(ok_spread, r[pass] == "true", "{r:?}");
    }
    // A bad run leaves the earlier file as it was and no temporary beside it.
    let before = std::fs::read_to_string(&path).unwrap();
    bad(&with(&["--tol", "km=-5%", "--per-sample", p]), "--tol");
    assert_eq!(std::fs::read_to_string(&path).unwrap(), before);
    assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 1);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn samples_file_rows_are_the_parts() {
    let dir = std::env::temp_dir().join(format!("aeropad-tolf-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let good = dir.join("good.csv");
    std::fs::write(&good, "km,xn\n220000,-13.7\n236297,-11.484\n180000,-20\n").unwrap();
    let out = ok(&with(&["--samples-file", good.to_str().unwrap()]));
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["parts"], 3);
    let badrow = dir.join("bad.csv");
    std::fs::write(&badrow, "km,xn\n220000,-13.7\n220000,oops\n").unwrap();
    let line = bad(
        &with(&["--samples-file", badrow.to_str().unwrap()]),
        "--samples-file",
    );
    assert!(
        line.contains("row 2") && line.contains("column 2"),
        "{line}"
    );
    bad(
        &with(&["--samples-file", good.to_str().unwrap(), "--tol", "km=5%"]),
        "--tol",
    );
    let unknown = dir.join("unknown.csv");
    std::fs::write(&unknown, "km,warp\n1,2\n").unwrap();
    let line = bad(
        &with(&["--samples-file", unknown.to_str().unwrap()]),
        "--samples-file",
    );
    assert!(line.contains("warp"), "{line}");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn tolerance_bad_inputs_are_one_line_naming_the_flag() {
    let cases: [(&[&str], &str); 9] = [
        (&["--tol", "warp=1"], "warp"),
        (&["--tol", "xn=-1"], "--tol"),
        (&["--tol", "xn=abc"], "--tol"),
        (&["--tol", "dn=5"], "--tol"),
        (&["--tol", "xn=1", "--samples", "0"], "--samples"),
        (&["--tol", "xn=1", "--samples", "1000001"], "--samples"),
        (&["--tol", "xn=1", "--spec-um", "0"], "--spec-um"),
        (&["--tol", "xn=1", "--load-min", "300"], "--load-min"),
        (&[], "--tol"),
    ];
    for (extra, needle) in cases {
        bad(&with(extra), needle);
    }
}

#[test]
fn robust_design_prints_nominal_and_robust_side_by_side() {
    let design = |extra: &str| format!("design --load-min 150 --load-max 250 {extra}");
    let out = ok(&words(&design(
        "--robust --tol km=5% --tol xn=1 --spec-um 0.6 --samples 24",
    )));
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let (n, r) = (&v["nominal"], &v["robust"]);
    assert!(
        r["passed"].as_u64().unwrap() >= n["passed"].as_u64().unwrap(),
        "{out}"
    );
    assert_eq!(n["km_n_per_m"], v["design"]["km_n_per_m"]);
    assert!(r["spread_q95_um"].as_f64().is_some());
    bad(&words(&design("--tol km=5%")), "--robust");
    bad(&words(&design("--robust --tol km=5%")), "--spec-um");
}

/// A command line written as one string, split at spaces (no argument here has one).
fn words(line: &str) -> Vec<&str> {
    line.split_whitespace().collect()
}
