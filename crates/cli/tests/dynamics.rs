//! End-to-end tests of the dynamics subcommands of the `aeropad` binary (`step`,
//! `stability`, `dynstiff`) and of the `stable` column of `curve`: formats, agreement
//! with the library, touchdown, and bad input (exit 2, one stderr line naming the key).

use aeropad_model::dynamics::{film_stiffness, step_response, TransientConfig};
use aeropad_model::{point_at_load, presets, Params};
use serde_json::Value;
mod common;

use common::{bad, ok_out as ok, Csv};

const STEP_HEADER: &str = "t_s,h_um,p1_pa,p0_pa,x_um,flow_nl_min";

fn fig11() -> Params {
    presets::preset("fig11").expect("fig11").params
}

#[test]
fn step_prints_the_transient_and_settles_at_the_static_gap() {
    let (out, err) = ok(&[
        "step",
        "--preset",
        "fig11",
        "--mass",
        "0.5",
        "--load",
        "120",
        "--step",
        "-20",
        "--duration",
        "0.3",
    ]);
    assert!(
        out.starts_with(&format!("{STEP_HEADER},")),
        "{}",
        out.lines().next().unwrap_or("")
    );
    let csv = Csv::parse(&out);
    for name in ["p2_pa", "load_n"] {
        assert!(csv.cols.iter().any(|c| c == name), "{name}");
    }
    assert!(
        err.is_empty(),
        "a settled run prints nothing on stderr: {err}"
    );
    assert_eq!(csv.rows.len(), TransientConfig::default().samples);
    let t = csv.num("t_s");
    let h = csv.num("h_um");
    assert_eq!((t[0], *t.last().unwrap()), (0.0, 0.3));
    // Lifts first, settles lower, at the static gap for 100 N.
    let start = point_at_load(&fig11(), 120.0).expect("start").h * 1e6;
    let target = point_at_load(&fig11(), 100.0).expect("target").h * 1e6;
    assert!((h[0] - start).abs() < 1e-9 * start);
    assert!(h.iter().cloned().fold(0.0, f64::max) > start + 1.0);
    assert!(
        (h.last().unwrap() - target).abs() < 1e-3 * target,
        "{} vs {target}",
        h.last().unwrap()
    );
    // The same numbers as the library.
    let (_, lib) = step_response(&fig11(), 120.0, -20.0, &TransientConfig::default()).expect("lib");
    for (i, s) in lib.samples.iter().enumerate().step_by(50) {
        assert!(
            (h[i] - s.h * 1e6).abs() < 1e-7 * h[i],
            "row {i}: {} vs {}",
            h[i],
            s.h * 1e6
        );
    }
    let f_ext = csv.num("f_ext_n");
    assert!(f_ext.iter().all(|f| *f == 100.0));
}

/// `aeropad step` from 120 N at fig11 with a 600 N step (the pad lands within 1 ms),
/// plus `extra` flags: (stdout, stderr).
fn touchdown(extra: &[&str]) -> (String, String) {
    let args = [
        "step", "--preset", "fig11", "--load", "120", "--step", "600",
    ];
    let duration = ["--duration", "0.001"];
    ok(&[&args[..], &duration, extra].concat())
}

#[test]
fn step_touchdown_ends_with_the_contact_row_and_says_so() {
    let (out, err) = touchdown(&["--samples", "101"]);
    let csv = Csv::parse(&out);
    let t = csv.num("t_s");
    let h = csv.num("h_um");
    assert_eq!(
        *h.last().unwrap(),
        0.5,
        "the last row is the contact (hc = 0.5 µm)"
    );
    assert!(h[..h.len() - 1].iter().all(|v| *v > 0.5));
    assert!(csv.rows.len() < 101 && csv.rows.len() > 5);
    let tc = *t.last().unwrap();
    assert!(
        err.contains("touchdown") && err.lines().count() == 1,
        "{err}"
    );
    assert!(
        err.contains(&tc.to_string()),
        "stderr names the contact time {tc}: {err}"
    );
    // A contact height given as a flag is the one used.
    let (out, err) = touchdown(&["--hc", "2"]);
    let csv = Csv::parse(&out);
    assert_eq!(*csv.num("h_um").last().unwrap(), 2.0);
    assert!(err.contains("touchdown"));
}

/// `aeropad stability` with `flags`, as JSON.
fn stability(flags: &[&str]) -> Value {
    let (out, _) = ok(&[&["stability"][..], flags].concat());
    serde_json::from_str(&out).expect("JSON")
}

#[test]
fn stability_reports_eigenvalues_and_the_critical_mass() {
    let at_mass = |kg| stability(&["--preset", "fig11", "--load", "120", "--mass", kg]);
    let v = at_mass("0.5");
    let eig = v["eigenvalues"].as_array().expect("eigenvalues");
    assert_eq!(eig.len(), 4);
    for z in eig {
        let z = z.as_array().expect("[re, im]");
        assert_eq!(z.len(), 2);
        assert!(z[0].as_f64().expect("re") < 0.0);
    }
    assert_eq!(v["stable"], true);
    let m = v["critical_mass_kg"].as_f64().expect("a critical mass");
    assert!(m > 0.5 && m < 5.0, "{m}");
    assert!(v["critical_mass_note"]
        .as_str()
        .expect("note")
        .contains("unstable above"));
    // Heavier than the critical mass: unstable, same critical mass.
    let heavy = at_mass("5");
    assert_eq!(heavy["stable"], false);
    assert_eq!(heavy["critical_mass_kg"], v["critical_mass_kg"]);
    // No crossing in [0.01, 100] kg: null with a note, either way.
    for (load, word) in [("20", "stable for all"), ("200", "unstable for all")] {
        let v = stability(&["--v1", "1", "--load", load]);
        assert!(v["critical_mass_kg"].is_null(), "{v}");
        assert!(
            v["critical_mass_note"]
                .as_str()
                .expect("note")
                .contains(word),
            "{v}"
        );
        assert_eq!(v["stable"], word.starts_with("stable"));
    }
}

#[test]
fn dynstiff_spans_1_hz_to_100_khz_between_the_static_and_film_stiffness() {
    let (out, err) = ok(&["dynstiff", "--preset", "fig11", "--load", "250"]);
    assert!(err.is_empty());
    assert!(
        out.starts_with("freq_hz,mag_n_per_um,phase_deg"),
        "{}",
        out.lines().next().unwrap_or("")
    );
    let csv = Csv::parse(&out);
    let f = csv.num("freq_hz");
    let mag = csv.num("mag_n_per_um");
    let phase = csv.num("phase_deg");
    assert_eq!(csv.rows.len(), 101);
    assert_eq!((f[0], f[100]), (1.0, 1e5));
    assert!(f.windows(2).all(|w| w[1] > w[0]));
    assert!(phase.iter().all(|p| *p > -180.0 && *p <= 180.0));
    let point = point_at_load(&fig11(), 250.0).expect("point");
    let k_static = point.stiffness * 1e-6;
    let k_film = film_stiffness(&fig11(), &point).expect("film") * 1e-6;
    assert!(
        (mag[0] - k_static).abs() < 0.05 * k_static,
        "1 Hz: {} vs static {k_static}",
        mag[0]
    );
    assert!(
        (mag[100] - k_film).abs() < 0.02 * k_film,
        "100 kHz: {} vs film {k_film}",
        mag[100]
    );
    let (out, _) = ok(&[
        "dynstiff",
        "--load",
        "150",
        "--f-min-hz",
        "10",
        "--f-max-hz",
        "1000",
        "--points-per-decade",
        "5",
    ]);
    assert_eq!(out.lines().count(), 1 + 11);
}

#[test]
fn curve_has_a_stable_column_for_the_current_mass() {
    let flags = |args: &[&str]| -> Vec<String> {
        let (out, _) = ok(args);
        let csv = Csv::parse(&out);
        assert_eq!(csv.cols.last().map(String::as_str), Some("stable"));
        csv.rows
            .into_iter()
            .map(|r| r.last().cloned().unwrap_or_default())
            .collect()
    };
    let at = |mass: &str| flags(&["curve", "--preset", "fig11", "--mass", mass]);
    let mid = at("0.5");
    assert!(mid.iter().all(|s| s == "true" || s == "false"));
    assert!(mid.iter().any(|s| s == "true") && mid.iter().any(|s| s == "false"));
    assert!(at("0.1").iter().all(|s| s == "true"));
    assert!(flags(&["curve", "--passive", "--mass", "50"])
        .iter()
        .all(|s| s == "true"));
    let (out, _) = ok(&["curve", "--preset", "fig7", "--family"]);
    let csv = Csv::parse(&out);
    assert_eq!(csv.cols.last().map(String::as_str), Some("stable"));
    assert!(csv
        .rows
        .iter()
        .all(|r| r.last().is_some_and(|s| s == "true" || s == "false")));
}

#[test]
fn bad_dynamics_input_exits_2_naming_the_key() {
    bad(
        &["step", "--load", "120", "--step", "-20", "--samples", "1"],
        "--samples",
    );
    bad(
        &["step", "--load", "120", "--step", "-20", "--duration", "-1"],
        "--duration",
    );
    bad(
        &["step", "--load", "120", "--step", "-20", "--mass", "-1"],
        "mass",
    );
    bad(&["step", "--load", "5000", "--step", "-20"], "--load");
    bad(&["step", "--load", "120", "--step", "nan"], "--step");
    bad(&["step", "--load", "120"], "--step");
    bad(&["stability", "--load", "120", "--mass", "1000"], "mass");
    bad(&["stability", "--load", "-5"], "--load");
    bad(
        &["dynstiff", "--load", "120", "--points-per-decade", "0"],
        "--points-per-decade",
    );
    bad(
        &[
            "dynstiff",
            "--load",
            "120",
            "--f-min-hz",
            "10",
            "--f-max-hz",
            "1",
        ],
        "--f-max-hz",
    );
    bad(&["dynstiff", "--load", "120", "--xn", "abc"], "xn");
}
