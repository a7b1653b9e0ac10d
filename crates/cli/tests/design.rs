//! The design tools on the command line: `aeropad design` JSON and `aeropad map` CSV.

mod common;

use common::{bad, ok, Csv};

#[test]
fn design_prints_the_json_fields() {
    let out = ok(&["design", "--load-min", "150", "--load-max", "250"]);
    let v: serde_json::Value = serde_json::from_str(&out).expect("JSON");
    for field in [
        "km_n_per_m",
        "xn_um",
        "gap_spread_um",
        "h_at_min_um",
        "h_at_max_um",
        "mean_stiffness_n_per_um",
        "flow_nl_min_at_min",
        "flow_nl_min_at_max",
        "meets_tolerance",
    ] {
        assert!(v.get(field).is_some(), "{field} missing: {out}");
    }
    let km = v["km_n_per_m"].as_f64().unwrap();
    let xn = v["xn_um"].as_f64().unwrap();
    assert!(
        (5e4..=6e5).contains(&km) && (-40.0..=10.0).contains(&xn),
        "{out}"
    );
    let spread = v["gap_spread_um"].as_f64().unwrap();
    let (h0, h1) = (
        v["h_at_min_um"].as_f64().unwrap(),
        v["h_at_max_um"].as_f64().unwrap(),
    );
    // Both end gaps are among the equilibria the spread covers.
    assert!(spread >= (h0 - h1).abs() - 1e-6, "{out}");
    assert_eq!(v["meets_tolerance"].as_bool().unwrap(), spread <= 0.2);
}

#[test]
fn design_tolerance_decides_meets_tolerance() {
    let tight = ok(&[
        "design",
        "--load-min",
        "150",
        "--load-max",
        "250",
        "--tol-um",
        "1e-6",
    ]);
    let v: serde_json::Value = serde_json::from_str(&tight).unwrap();
    assert!(!v["meets_tolerance"].as_bool().unwrap(), "{tight}");
}

#[test]
fn design_impossible_inputs_name_the_flag() {
    // (--load-min, --load-max, further arguments, the flag the line must name)
    let cases: [(&str, &str, &[&str], &str); 6] = [
        ("250", "150", &[], "--load-min"),
        ("100", "100000", &[], "--load-max"),
        ("-5", "100", &[], "--load-min"),
        ("abc", "100", &[], "--load-min"),
        ("10", "100", &["--tol-um", "0"], "--tol-um"),
        ("10", "100", &["--ps", "9"], "ps"),
    ];
    for (lo, hi, extra, flag) in cases {
        let mut args = vec!["design", "--load-min", lo, "--load-max", hi];
        args.extend_from_slice(extra);
        bad(&args, flag);
    }
    bad(&["design", "--load-max", "100"], "--load-min");
}

#[test]
fn map_csv_has_the_columns_and_one_row_per_cell() {
    // The columns the README promises, in its words.
    const DOCUMENTED: &str = "km_n_per_m,xn_um,class,band_n,band_lo_n,band_hi_n,band_h_um";
    assert!(include_str!("../../../README.md").contains(DOCUMENTED));
    let out = ok(&["map", "--cells", "6"]);
    let csv = Csv::parse(&out);
    for c in DOCUMENTED.split(',') {
        csv.col(c);
    }
    assert_eq!(csv.rows.len(), 36);
    let class = csv.col("class");
    let kinds: std::collections::BTreeSet<&str> =
        csv.rows.iter().map(|r| r[class].as_str()).collect();
    assert!(
        kinds
            .iter()
            .all(|k| ["none", "compensated", "overcompensated"].contains(k)),
        "{kinds:?}"
    );
    // The default slider ranges hold all three classes.
    assert_eq!(kinds.len(), 3, "{kinds:?}");
    // A band's width is its ends' difference.
    let (w, lo, hi) = (
        csv.col("band_n"),
        csv.col("band_lo_n"),
        csv.col("band_hi_n"),
    );
    for r in &csv.rows {
        if !r[lo].is_empty() {
            let d: f64 = r[hi].parse::<f64>().unwrap() - r[lo].parse::<f64>().unwrap();
            assert!(
                (d - r[w].parse::<f64>().unwrap()).abs() < 1e-9 * d.max(1.0),
                "{r:?}"
            );
        }
    }
}

#[test]
fn map_flags_are_checked() {
    bad(&["map", "--cells", "0"], "--cells");
    bad(&["map", "--cells", "4", "--tol-um", "-1"], "--tol-um");
}
