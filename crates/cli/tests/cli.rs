//! End-to-end tests of the `aeropad` binary: every subcommand on the defaults and on a
//! preset, output formats (exact header, order by P1, full precision checked against the
//! library), and every kind of bad input (exit 2, one stderr line naming the key).

use aeropad_model::export::CURVE_COLUMNS;
use aeropad_model::params::KEYS;
use aeropad_model::{
    partials, point_at_load, presets, solve_curve, solve_passive, CurveOptions, Params,
};
use serde_json::Value;
mod common;

use common::{bad, ok, ok_out, run, Csv};

const HEADER: &str =
    "p1_pa,p2_pa,p0_pa,h_um,x_um,load_n,flow_kg_s,flow_nl_min,stiffness_n_per_um,zone";

fn json(args: &[&str]) -> Value {
    serde_json::from_str(&ok(args)).expect("stdout is JSON")
}

/// Relative closeness for comparing with the library in this process: the CLI binary and
/// the test binary may inline (and so round) a few operations differently.
fn close(a: f64, b: f64) -> bool {
    a == b || (a - b).abs() <= 1e-11 * a.abs().max(b.abs())
}

/// Two CSV outputs with the same rows, text fields equal and numbers equal up to
/// rounding: 1e-7 relative, or 1e-9 of the column's largest magnitude (the denominator
/// D crosses zero at a fold, where cancellation magnifies last-bit differences).
fn assert_csv_close(a: &str, b: &str) {
    let (a, b) = (Csv::parse(a), Csv::parse(b));
    assert_eq!(a.cols, b.cols);
    assert_eq!(a.rows.len(), b.rows.len());
    let scale: Vec<f64> = (0..a.cols.len())
        .map(|j| {
            a.rows
                .iter()
                .filter_map(|r| r[j].parse::<f64>().ok())
                .filter(|v| v.is_finite())
                .fold(0.0, |m: f64, v| m.max(v.abs()))
        })
        .collect();
    for (i, (ra, rb)) in a.rows.iter().zip(&b.rows).enumerate() {
        for (j, (fa, fb)) in ra.iter().zip(rb).enumerate() {
            match (fa.parse::<f64>(), fb.parse::<f64>()) {
                (Ok(x), Ok(y)) if x.is_finite() && y.is_finite() => {
                    let tol = 1e-7 * x.abs().max(y.abs()) + 1e-9 * scale[j];
                    assert!((x - y).abs() <= tol, "row {i} {}: {fa} vs {fb}", a.cols[j]);
                }
                _ => assert_eq!(fa, fb, "row {i} {}", a.cols[j]),
            }
        }
    }
}

/// Shape checks every valve-fed or passive curve CSV must pass.
fn check_curve_csv(text: &str) -> Csv {
    assert!(
        text.starts_with(&format!("{HEADER},")),
        "header: {}",
        text.lines().next().unwrap_or("")
    );
    let csv = Csv::parse(text);
    assert!(csv.rows.len() >= 400, "{} rows", csv.rows.len());
    let p1 = csv.num("p1_pa");
    assert!(
        p1.windows(2).all(|w| w[0] <= w[1]),
        "rows not ordered by P1"
    );
    let fold = csv.text("fold");
    // Every numeric column is finite, except the stiffness parts at a fold.
    let text = [
        "zone",
        "fold",
        "mark",
        "stiffness_n_per_um",
        "k_valve_n_per_um",
    ];
    for name in CURVE_COLUMNS.iter().filter(|c| !text.contains(c)) {
        assert!(
            csv.num(name).iter().all(|v| v.is_finite()),
            "{name} not finite"
        );
    }
    for name in ["stiffness_n_per_um", "k_valve_n_per_um"] {
        for (v, f) in csv.num(name).iter().zip(&fold) {
            assert!(v.is_finite() || *f == "true", "{name} = {v} outside a fold");
        }
    }
    for z in csv.text("zone") {
        assert!(
            ["bypass", "regulation", "saturation", "passive"].contains(&z),
            "zone {z}"
        );
    }
    csv
}

#[test]
fn curve_defaults_match_the_library_at_full_precision() {
    let csv = check_curve_csv(&ok(&["curve"]));
    let lib = solve_curve(&Params::default(), &CurveOptions::default()).unwrap();
    assert_eq!(csv.rows.len(), lib.points.len());
    let (p1, h, load, k) = (
        csv.num("p1_pa"),
        csv.num("h_um"),
        csv.num("load_n"),
        csv.num("stiffness_n_per_um"),
    );
    for (i, p) in lib.points.iter().enumerate() {
        assert!(close(p1[i], p.p1), "row {i}: {} vs {}", p1[i], p.p1);
        assert!(close(h[i], p.h * 1e6), "row {i}");
        assert!(close(load[i], p.load), "row {i}");
        assert!(close(k[i], p.stiffness * 1e-6), "row {i}");
    }
    let zones = csv.text("zone");
    assert!(
        zones.contains(&"bypass") && zones.contains(&"regulation"),
        "zones {zones:?}"
    );
    let marks = csv.text("mark");
    assert_eq!(marks.iter().position(|m| m.contains('B')), lib.b);
    assert_eq!(marks.iter().position(|m| m.contains('C')), lib.c);
}

#[test]
fn curve_on_a_preset_has_folds_printed_as_inf() {
    let csv = check_curve_csv(&ok(&["curve", "--preset", "fig7"]));
    let lib = solve_curve(
        &presets::preset("fig7").unwrap().params,
        &CurveOptions::default(),
    )
    .unwrap();
    assert!(!lib.folds.is_empty(), "fig7 (x_n = −30 µm) has an S-bend");
    let fold = csv.text("fold");
    let k = csv.text("stiffness_n_per_um");
    for &i in &lib.folds {
        assert_eq!(fold[i], "true");
        assert!(k[i] == "inf" || k[i] == "-inf", "row {i}: {}", k[i]);
    }
    assert_eq!(
        fold.iter().filter(|f| **f == "true").count(),
        lib.folds.len()
    );
}

#[test]
fn preset_then_flags_override() {
    let by_preset = ok(&["curve", "--preset", "fig10", "--km", "2e5"]);
    let by_flags = ok(&["curve", "--xn", "-25", "--km", "200000"]);
    // Equal up to rounding: `--xn -25` is −25 × 1e-6, the preset's literal is −25e-6.
    assert_csv_close(&by_preset, &by_flags);
    // fig7's primary curve is the defaults with x_n = −30 µm.
    assert_csv_close(
        &ok(&["curve", "--preset", "fig7"]),
        &ok(&["curve", "--xn", "-30"]),
    );
}

#[test]
fn negative_values_work_both_ways() {
    let spaced = ok(&["curve", "--xn", "-30"]);
    let joined = ok(&["curve", "--xn=-30"]);
    assert_eq!(spaced, joined);
    assert_ne!(spaced, ok(&["curve"]));
    let a = ok(&["point", "--xn", "-30", "--load", "150"]);
    assert_eq!(a, ok(&["point", "--xn=-30", "--load=150"]));
    // Dashed spelling of underscore keys.
    assert_eq!(
        ok(&["point", "--sup_a", "40", "--load", "150"]),
        ok(&["point", "--sup-a", "40", "--load", "150"])
    );
}

#[test]
fn passive_curve() {
    let csv = check_curve_csv(&ok(&["curve", "--passive"]));
    let lib = solve_passive(&Params::default(), &CurveOptions::default()).unwrap();
    assert_eq!(csv.rows.len(), lib.points.len());
    assert!(csv.text("zone").iter().all(|z| *z == "passive"));
    assert!(csv.num("x_um").iter().all(|x| *x == 0.0));
    let load = csv.num("load_n");
    assert!(
        load.windows(2).all(|w| w[0] < w[1]),
        "passive load rises as the gap closes"
    );
    check_curve_csv(&ok(&["curve", "--passive", "--preset", "fig11"]));
}

#[test]
fn family_prints_every_member() {
    let text = ok(&["curve", "--preset", "fig7", "--family"]);
    assert!(text.starts_with(&format!("member,{HEADER},")));
    let preset = presets::preset("fig7").unwrap();
    let mut lines = text.lines();
    lines.next();
    let rows: Vec<&str> = lines.collect();
    let mut expected = 0;
    for m in &preset.family {
        let n = solve_curve(&m.params, &CurveOptions::default())
            .unwrap()
            .points
            .len();
        let prefix = format!("{},", m.label);
        assert_eq!(
            rows.iter().filter(|r| r.starts_with(&prefix)).count(),
            n,
            "{}",
            m.label
        );
        expected += n;
    }
    assert_eq!(rows.len(), expected);
    // A member label with a comma is quoted.
    let text = ok(&["curve", "--preset", "fig11", "--family", "--passive"]);
    assert!(
        text.lines()
            .nth(1)
            .unwrap()
            .starts_with("\"k_m = 1.15e5 N/m, x_n = "),
        "{}",
        text.lines().nth(1).unwrap()
    );
}

fn check_point_fields(v: &Value) {
    for name in HEADER.split(',').chain([
        "k_passive_n_per_um",
        "k_valve_n_per_um",
        "denominator",
        "fold",
    ]) {
        assert!(v.get(name).is_some(), "field {name} missing in {v}");
    }
    assert!(v["fold"].is_boolean());
    assert_eq!(v["stiffness_n_per_um"].is_null(), v["fold"] == true);
}

#[test]
fn point_defaults_and_preset() {
    let v = json(&["point", "--load", "150"]);
    check_point_fields(&v);
    let lib = point_at_load(&Params::default(), 150.0).unwrap();
    assert!(close(v["load_n"].as_f64().unwrap(), lib.load));
    assert!(close(v["h_um"].as_f64().unwrap(), lib.h * 1e6));
    assert!(close(v["p1_pa"].as_f64().unwrap(), lib.p1));
    assert_eq!(v["zone"], lib.zone.as_str());
    assert!((lib.load - 150.0).abs() < 1e-6);
    let v = json(&["point", "--preset", "fig11", "--load", "100"]);
    check_point_fields(&v);
    assert!((v["load_n"].as_f64().unwrap() - 100.0).abs() < 1e-6);
}

#[test]
fn partials_match_the_worked_example() {
    let v = json(&[
        "partials", "--h-um", "12", "--p1-mpa", "0.45", "--x-um", "30",
    ]);
    let lib = partials(&Params::default(), 0.45e6, 12e-6, 30e-6).unwrap();
    let f = |k: &str| {
        v[k].as_f64()
            .unwrap_or_else(|| panic!("{k} missing in {v}"))
    };
    let pairs = [
        ("kpas_n_per_um", lib.k_passive * 1e-6),
        ("df_dp1", lib.df_dp1),
        ("dg_dh_per_um", lib.dg_dh * 1e-6),
        ("dg_dp1", lib.dg_dp1),
        ("dg1_dp1", lib.dg1_dp1),
        ("dg1_dx", lib.dg1_dx),
        ("denominator", lib.denominator),
        ("k_n_per_um", lib.k * 1e-6),
        ("kvalve_n_per_um", lib.k_valve * 1e-6),
        ("dx_dp1", lib.dx_dp1),
    ];
    for (k, want) in pairs {
        assert!(close(f(k), want), "{k} = {} vs library {want}", f(k));
    }
    // MODEL.md §4's worked example, in the same units: checks the unit conversions.
    let paper = [
        ("kpas_n_per_um", 15.8, 0.05),
        ("df_dp1", 6.61e-4, 0.05),
        ("dg_dh_per_um", 1.25e-5, 0.05),
        ("dg_dp1", 3.15e-10, 0.05),
        ("dg1_dp1", -2.42e-10, 0.05),
        ("dg1_dx", 1.466, 0.05),
        ("k_n_per_um", 41.1, 0.02),
    ];
    for (k, want, tol) in paper {
        assert!(
            (f(k) - want).abs() <= tol * want.abs(),
            "{k} = {} vs {want}",
            f(k)
        );
    }
    assert_eq!(v["regulating"], true);
    assert_eq!(v["fold"], false);
    assert!(f("denominator").is_finite());
    // On a preset too.
    let v = json(&[
        "partials", "--preset", "fig10", "--h-um", "8", "--p1-mpa", "0.4", "--x-um", "20",
    ]);
    assert!(v["k_n_per_um"].is_number() || v["fold"] == true);
}

#[test]
fn tune_both_ways() {
    let v = json(&["tune", "--xn", "-25"]);
    assert_eq!(v.as_object().map(|o| o.len()), Some(1), "{v}");
    let km = v["km_n_per_m"].as_f64().expect("km_n_per_m");
    assert!(km.is_finite() && km > 0.0);
    // fig10: the S-bend vanishes near k_m = 3e5 N/m at x_n = −25 µm.
    assert!((2e5..4e5).contains(&km), "km = {km}");
    // k_m → x_n → k_m comes back (x_n → k_m is not one-to-one: several preloads can
    // share a threshold stiffness, and `tune --km` returns the least preload).
    let v = json(&["tune", "--km", "3e5"]);
    assert_eq!(v.as_object().map(|o| o.len()), Some(1), "{v}");
    let xn = v["xn_um"].as_f64().expect("xn_um");
    assert!(
        xn.is_finite() && (-200.0..=200.0).contains(&xn),
        "xn = {xn}"
    );
    let v = json(&["tune", &format!("--xn={xn}")]);
    let back = v["km_n_per_m"].as_f64().expect("km_n_per_m");
    assert!(
        (back - 3e5).abs() < 1e-4 * 3e5,
        "round trip gives k_m = {back}"
    );
    // With a preset and other flags.
    let v = json(&["tune", "--preset", "fig7", "--xn=-30"]);
    assert!(v["km_n_per_m"].as_f64().is_some_and(|k| k > 0.0));
}

#[test]
fn curve_by_the_papers_procedure() {
    let text = ok(&["curve", "--preset", "fig7", "--method", "paper"]);
    assert!(text.starts_with(&format!("{HEADER},")));
    let csv = Csv::parse(&text);
    assert!(!csv.rows.is_empty());
    let p1 = csv.num("p1_pa");
    assert!(
        p1.windows(2).all(|w| w[0] <= w[1]),
        "rows not ordered by P1"
    );
}

#[test]
fn help_lists_every_key_with_unit_range_and_default() {
    for sub in ["curve", "point", "partials", "tune"] {
        let help = ok(&[sub, "-h"]);
        for k in KEYS {
            assert!(
                help.contains(&format!("--{} ", k.key)),
                "{sub}: --{} missing",
                k.key
            );
        }
        assert!(help.contains("--preset"), "{sub}");
    }
    let help = ok(&["curve", "-h"]);
    let xn = help.lines().find(|l| l.contains("--xn ")).unwrap();
    assert!(
        xn.contains("µm")
            && xn.contains("-200")
            && xn.contains("200")
            && xn.contains("default -20"),
        "{xn}"
    );
}

#[test]
fn bad_parameters_exit_2_naming_the_key() {
    bad(&["curve", "--bogus", "1"], "bogus");
    bad(&["curve", "--km", "abc"], "km");
    bad(&["curve", "--km", "NaN"], "km");
    bad(&["curve", "--km=1e400"], "km");
    bad(&["curve", "--km", "-inf"], "km");
    bad(&["curve", "--xn", "300"], "xn");
    bad(&["curve", "--xn=-300"], "xn");
    bad(&["curve", "--n", "2.5"], "`n`");
    bad(&["curve", "--sup_a", "70"], "sup_a");
    bad(&["curve", "--sup_b", "30"], "sup_b");
    bad(&["curve", "--pad_b", "15"], "sup_b");
    bad(
        &["point", "--load", "100", "--xn", "1", "--xn", "2"],
        "--xn",
    );
    bad(&["curve", "--xn"], "--xn");
    bad(&["curve", "--xn", "--km"], "xn");
    bad(&["point", "--km", "0x10", "--load", "100"], "km");
    bad(
        &[
            "partials", "--sup_a", "70", "--h-um", "12", "--p1-mpa", "0.45", "--x-um", "30",
        ],
        "sup_a",
    );
    bad(&["tune", "--xn", "-25", "--mass", "0"], "mass");
    let line = bad(&["curve", "--xn", "300"], "xn");
    assert!(line.contains("200"), "the rule is stated: {line}");
}

#[test]
fn bad_subcommand_flags_exit_2_naming_the_flag() {
    bad(&["frobnicate"], "frobnicate");
    bad(&["curve", "--preset", "fig9"], "--preset");
    bad(&["curve", "--method", "slow"], "--method");
    bad(&["curve", "--passive", "--method", "paper"], "--method");
    bad(&["curve", "--family"], "--preset");
    bad(&["point"], "--load");
    bad(&["point", "--load", "NaN"], "--load");
    bad(&["point", "--load", "1e400"], "--load");
    bad(&["point", "--load", "abc"], "--load");
    bad(&["point", "--load", "1e6"], "--load");
    bad(&["point", "--load", "-5"], "--load");
    bad(&["partials", "--p1-mpa", "0.45", "--x-um", "30"], "--h-um");
    // One bad value of h, P1 (above Ps, below Pa) or x names its own flag.
    for (h, p1, x, flag) in [
        ("-1", "0.45", "30", "--h-um"),
        ("12", "0.6", "30", "--p1-mpa"),
        ("12", "0.05", "30", "--p1-mpa"),
        ("12", "0.45", "0", "--x-um"),
        ("inf", "0.45", "30", "--h-um"),
    ] {
        bad(
            &["partials", "--h-um", h, "--p1-mpa", p1, "--x-um", x],
            flag,
        );
    }
    bad(&["tune"], "--xn");
    let line = bad(&["tune", "--xn", "-25", "--km", "3e5"], "--xn");
    assert!(line.contains("--km"), "{line}");
}

#[test]
fn bare_invocation_prints_help_and_exits_2() {
    let out = run(&[]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("Usage: aeropad"));
}

#[test]
fn help_and_version_exit_0() {
    assert!(ok(&["--help"]).contains("curve"));
    assert!(ok(&["--version"]).contains("aeropad"));
}

/// `aeropad keys` prints the one parameter table: a row per key with unit and range.
#[test]
fn keys_prints_every_key_with_unit_default_and_range() {
    let text = ok(&["keys"]);
    for k in KEYS {
        let row = text
            .lines()
            .find(|l| l.starts_with(&format!("| `{}` |", k.key)))
            .unwrap_or_else(|| panic!("no row for {}", k.key));
        assert!(row.contains(&format!(
            "| {} … {} |",
            aeropad_model::query::format_number(k.min),
            aeropad_model::query::format_number(k.max)
        )));
        assert!(row.contains(&aeropad_model::query::format_number(k.default_display())));
    }
    assert_eq!(text.lines().count(), KEYS.len() + 2);
}

/// A degenerate curve still prints its CSV, with the model's sentence on
/// stderr; an ordinary curve (the default) prints nothing there.
#[test]
fn curve_note_goes_to_stderr() {
    let (csv, err) = ok_out(&["curve", "--xn", "-200"]);
    assert!(
        csv.starts_with(HEADER),
        "{}",
        csv.lines().next().unwrap_or("")
    );
    assert!(csv.lines().count() > 400);
    assert!(csv.lines().skip(1).all(|l| l.contains(",bypass,")));
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(
        err.starts_with("note: the valve stays in by-pass") && err.contains("fixed restrictor"),
        "{err}"
    );
    ok(&["curve"]);
}
