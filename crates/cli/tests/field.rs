//! `aeropad field` (the 2-D film at one point) and `aeropad curve --film reynolds`.

mod common;
use aeropad_model::film2d::{solve_field, DEFAULT_CELL};
use aeropad_model::Params;
use common::{bad, ok, Csv};

/// The paper's worked example (§2.2.3): h = 12 µm, P1 = 0.45 MPa.
const AT: [&str; 5] = ["field", "--h-um", "12", "--p1-mpa", "0.45"];

/// `aeropad field` at [`AT`] with `extra` flags: its stdout.
fn field(extra: &[&str]) -> String {
    ok(&[&AT[..], extra].concat())
}

fn json(extra: &[&str]) -> serde_json::Value {
    serde_json::from_str(&field(extra)).expect("json")
}

#[test]
fn field_json_has_every_column_and_matches_the_model() {
    let v = json(&[]);
    let s = solve_field(&Params::default(), 0.45e6, 12e-6, DEFAULT_CELL).expect("model");
    for (k, want) in [
        ("load_n", s.load),
        ("flow_kg_s", s.flow),
        ("p2_short_pa", s.p2_short),
        ("p2_long_pa", s.p2_long),
        ("p0_mean_pa", s.p0_mean),
        ("l_factor_2d", s.l_2d),
        ("l_factor_paper", s.l_paper),
    ] {
        let got = v[k].as_f64().unwrap_or_else(|| panic!("{k} missing"));
        assert!(
            (got - want).abs() <= 1e-12 * want.abs(),
            "{k}: {got} vs {want}"
        );
    }
    let nl = v["flow_nl_min"].as_f64().expect("flow_nl_min");
    let rho_anr = 1e5 / (287.0 * 293.15);
    assert!((nl - s.flow / rho_anr * 6e4).abs() < 1e-9 * nl);
    // 120 × 60 cells on the quarter pad at 0.25 mm.
    assert_eq!(v["cells"].as_u64(), Some(7200));
    let coarse = json(&["--cell-mm", "0.5"]);
    assert_eq!(coarse["cells"].as_u64(), Some(1800));
}

#[test]
fn field_takes_model_keys() {
    let deep = json(&["--hg", "1", "--wg", "2"]);
    let l = deep["l_factor_2d"].as_f64().expect("L");
    assert!(
        l > 0.999,
        "a deep groove keeps the loop at one pressure: {l}"
    );
}

#[test]
fn field_grid_is_the_whole_pad_as_csv() {
    let text = field(&["--cell-mm", "0.5", "--grid"]);
    let csv = Csv::parse(&text);
    assert_eq!(csv.cols, ["x_mm", "y_mm", "p_pa"]);
    assert_eq!(csv.rows.len(), 121 * 61);
    let num = |r: &Vec<String>, i: usize| r[i].parse::<f64>().expect("number");
    let pa = Params::default().pa;
    let mut pmax: f64 = 0.0;
    for r in &csv.rows {
        let (x, y, p) = (num(r, 0), num(r, 1), num(r, 2));
        assert!(x.abs() <= 30.0 + 1e-9 && y.abs() <= 15.0 + 1e-9);
        if (x.abs() - 30.0).abs() < 1e-9 || (y.abs() - 15.0).abs() < 1e-9 {
            assert_eq!(p, pa, "edge at ({x}, {y})");
        }
        assert!(p >= pa && p < 0.45e6);
        pmax = pmax.max(p);
    }
    // Mirror symmetry: (x, y) and (−x, −y) carry the same pressure.
    let first = &csv.rows[0];
    let last = csv.rows.last().expect("rows");
    assert_eq!(num(first, 0), -num(last, 0));
    assert_eq!(first[2], last[2]);
    assert!(pmax > 0.4e6, "pockets near P1: {pmax}");
}

#[test]
fn field_bad_inputs_exit_2_naming_the_flag() {
    // (the arguments after [`AT`], the flag the line must name)
    let on_default_point: [(&[&str], &str); 4] = [
        (&["--cell-mm", "0.3"], "--cell-mm"),
        (&["--cell-mm", "0"], "--cell-mm"),
        (&["--n", "6"], "--n"),
        (&["--sup-a", "70"], "sup_a"),
    ];
    for (extra, flag) in on_default_point {
        bad(&[&AT[..], extra].concat(), flag);
    }
    bad(&["field", "--h-um", "0", "--p1-mpa", "0.45"], "--h-um");
    bad(&["field", "--h-um", "-3", "--p1-mpa", "0.45"], "--h-um");
    bad(&["field", "--h-um", "12", "--p1-mpa", "0.05"], "--p1-mpa");
    bad(&["field", "--p1-mpa", "0.45"], "--h-um");
}

#[test]
fn curve_film_reynolds_has_the_lumped_columns() {
    let lumped = Csv::parse(&ok(&["curve"]));
    let two = Csv::parse(&ok(&["curve", "--film", "reynolds"]));
    assert_eq!(two.cols, lumped.cols);
    assert!(two.rows.len() >= 400, "{} rows", two.rows.len());
    let explicit = Csv::parse(&ok(&["curve", "--film", "lumped"]));
    assert_eq!(explicit.rows, lumped.rows);
    // Both films carry a load somewhere on the curve (the comparison at equal gaps is
    // crates/model/tests/film2d.rs).
    let li = lumped.col("load_n");
    let max = |c: &Csv| {
        c.rows
            .iter()
            .map(|r| r[li].parse::<f64>().expect("load"))
            .fold(0.0, f64::max)
    };
    assert!(max(&two) > 0.0 && max(&lumped) > 0.0);
    bad(&["curve", "--film", "fem"], "--film");
    bad(&["curve", "--film", "reynolds", "--passive"], "--film");
}
