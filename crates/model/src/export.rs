//! Curve export in display units, shared by the CLI's CSV and the page's CSV download:
//! the column names, the full-precision number format and one row per point. Infinite
//! stiffness (a fold) is written `inf`/`-inf`.

use crate::params::{Params, AIR_CONSUMPTION};
use crate::steady::SteadyCurve;

/// The curve columns, in order (SI pressures, µm, N, kg/s, Nl/min, N/µm, eq 24 parts).
/// The first ten are the CLI's contract (scripts read them by position); front ends append their own columns.
pub const CURVE_COLUMNS: [&str; 15] = [
    "p1_pa",
    "p2_pa",
    "p0_pa",
    "h_um",
    "x_um",
    "load_n",
    "flow_kg_s",
    AIR_CONSUMPTION.key,
    "stiffness_n_per_um",
    "zone",
    "k_passive_n_per_um",
    "k_valve_n_per_um",
    "denominator",
    "fold",
    "mark",
];

/// A number at full precision: the shortest text that parses back to the same f64,
/// plain for 1e-4 ≤ |v| < 1e16, exponent notation otherwise; `inf`/`-inf`; `nan`.
pub fn num(v: f64) -> String {
    if v.is_nan() {
        "nan".to_string()
    } else if v.is_infinite() {
        if v > 0.0 { "inf" } else { "-inf" }.to_string()
    } else if v == 0.0 {
        "0".to_string()
    } else if (1e-4..1e16).contains(&v.abs()) {
        format!("{v}")
    } else {
        format!("{v:e}")
    }
}

/// Quote a CSV field only if it holds a comma, a quote or a line break (RFC 4180).
pub fn csv_field(text: &str) -> String {
    if text.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", text.replace('"', "\"\""))
    } else {
        text.to_string()
    }
}

/// `B`, `C`, `B+C` or empty: the curve's named points at index `i`.
pub fn mark(curve: &SteadyCurve, i: usize) -> &'static str {
    match (curve.b == Some(i), curve.c == Some(i)) {
        (true, true) => "B+C",
        (true, false) => "B",
        (false, true) => "C",
        (false, false) => "",
    }
}

/// The [`CURVE_COLUMNS`] fields of point `i` of `curve`, traced with `params` (whose gas
/// sets the Nl/min of the air consumption); panics if `i` is out of range.
pub fn curve_row(params: &Params, curve: &SteadyCurve, i: usize) -> [String; 15] {
    let p = &curve.points[i];
    [
        num(p.p1),
        num(p.p2),
        num(p.p0),
        num(p.h * 1e6),
        num(p.x * 1e6),
        num(p.load),
        num(p.flow),
        num(AIR_CONSUMPTION.from_si(params, p.flow)),
        num(p.stiffness * 1e-6),
        p.zone.as_str().to_string(),
        num(p.k_passive * 1e-6),
        num(p.k_valve * 1e-6),
        num(p.denominator),
        (p.fold || p.stiffness.is_infinite()).to_string(),
        mark(curve, i).to_string(),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::steady::{solve_curve, CurveOptions};
    use crate::Params;

    #[test]
    fn numbers_round_trip_and_name_infinity() {
        for v in [0.1 + 0.2, 1e-7, 123456.789, -2.5e20, 5e-324] {
            assert_eq!(num(v).parse::<f64>().unwrap(), v);
        }
        assert_eq!(num(f64::INFINITY), "inf");
        assert_eq!(num(f64::NEG_INFINITY), "-inf");
        assert_eq!(num(-0.0), "0");
    }

    #[test]
    fn rows_carry_units_marks_and_folds() {
        let p = Params::default();
        let c = solve_curve(&p, &CurveOptions::default()).unwrap();
        let b = c.b.unwrap();
        let row = curve_row(&p, &c, b);
        assert_eq!(row[14], "B");
        assert_eq!(row[3].parse::<f64>().unwrap(), c.points[b].h * 1e6);
        let q = AIR_CONSUMPTION.from_si(&p, c.points[b].flow);
        assert_eq!(row[7].parse::<f64>().unwrap(), q);
        let f = c.folds[0];
        assert_eq!(curve_row(&p, &c, f)[8], "inf");
        assert_eq!(curve_row(&p, &c, f)[13], "true");
        assert_eq!(csv_field("a,b"), "\"a,b\"");
        assert_eq!(csv_field("say \"x\""), "\"say \"\"x\"\"\"");
    }
}
