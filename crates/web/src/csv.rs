//! CSV export of the drawn curves: the columns and number format of the CLI's curve CSV
//! (`aeropad curve --csv`: SI pressures, µm, N, kg/s, Nl/min, N/µm, zone, eq 24 parts,
//! fold, B/C mark) plus a last `series` column naming the curve each row belongs to.
//! Numbers are printed at full precision; stiffness is `inf` / `-inf` at folds.

use aeropad_model::steady::SteadyCurve;

/// The header line (no trailing newline).
pub const HEADER: &str =
    "p1_pa,p2_pa,p0_pa,h_um,x_um,load_n,flow_kg_s,flow_nl_min,stiffness_n_per_um,zone,\
k_passive_n_per_um,k_valve_n_per_um,denominator,fold,mark,series";

/// The CSV of `series` (label, curve) in order: a header line, then one line per point.
pub fn curves_csv<'a>(series: impl IntoIterator<Item = (&'a str, &'a SteadyCurve)>) -> String {
    let mut out = String::with_capacity(128 * 1024);
    out.push_str(HEADER);
    out.push('\n');
    for (label, curve) in series {
        let label = quote(label);
        for (i, p) in curve.points.iter().enumerate() {
            let row = [
                p.p1,
                p.p2,
                p.p0,
                p.h * 1e6,
                p.x * 1e6,
                p.load,
                p.flow,
                p.flow_nl_min,
                p.stiffness * 1e-6,
            ];
            for v in row {
                out.push_str(&num(v));
                out.push(',');
            }
            out.push_str(p.zone.as_str());
            for v in [p.k_passive * 1e-6, p.k_valve * 1e-6, p.denominator] {
                out.push(',');
                out.push_str(&num(v));
            }
            let fold = p.fold || p.stiffness.is_infinite();
            out.push_str(if fold { ",true," } else { ",false," });
            out.push_str(match (curve.b == Some(i), curve.c == Some(i)) {
                (true, true) => "B+C",
                (true, false) => "B",
                (false, true) => "C",
                (false, false) => "",
            });
            out.push(',');
            out.push_str(&label);
            out.push('\n');
        }
    }
    out
}

/// A number at full precision, as the CLI prints it: the shortest text that parses back
/// to the same f64, plain for 1e-4 ≤ |v| < 1e16, exponent otherwise; `inf`/`-inf`; `nan`.
pub fn num(v: f64) -> String {
    let a = v.abs();
    if v.is_nan() {
        "nan".to_string()
    } else if v.is_infinite() {
        if v > 0.0 { "inf" } else { "-inf" }.to_string()
    } else if v == 0.0 {
        "0".to_string()
    } else if (1e-4..1e16).contains(&a) {
        format!("{v}")
    } else {
        format!("{v:e}")
    }
}

/// RFC 4180 quoting: only when the field holds a comma, a quote or a line break.
fn quote(field: &str) -> String {
    if field.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", field.replace('"', "\"\""))
    } else {
        field.to_string()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use aeropad_model::params::Params;
    use aeropad_model::steady::{solve_curve, solve_passive, CurveOptions};

    #[test]
    fn columns_units_marks_and_series() {
        let p = Params::default();
        let o = CurveOptions::default();
        let valve = solve_curve(&p, &o).unwrap();
        let passive = solve_passive(&p, &o).unwrap();
        let csv = curves_csv([
            ("k_m = 1.8e5 N/m, x_n = -20 µm", &valve),
            ("passive", &passive),
        ]);
        let lines: Vec<&str> = csv.lines().collect();
        assert_eq!(lines[0], HEADER);
        assert_eq!(lines.len(), 1 + valve.points.len() + passive.points.len());
        let cols = HEADER.split(',').count();
        let first: Vec<&str> = lines[1].splitn(cols, ',').collect();
        let pt = valve.points[0];
        assert_eq!(first[0].parse::<f64>().unwrap(), pt.p1, "full precision");
        assert_eq!(first[3].parse::<f64>().unwrap(), pt.h * 1e6);
        assert_eq!(first[8].parse::<f64>().unwrap(), pt.stiffness * 1e-6);
        assert_eq!(first[9], pt.zone.as_str());
        assert_eq!(first[15], "\"k_m = 1.8e5 N/m, x_n = -20 µm\"");
        let last: Vec<&str> = lines.last().unwrap().split(',').collect();
        assert_eq!(
            (last[9], last[13], last[14], last[15]),
            ("passive", "false", "", "passive")
        );
        // B and C are marked once each on the valve curve.
        let b = valve.b.expect("default curve has B");
        assert!(lines[1 + b].contains(",B,") || lines[1 + b].contains(",B+C,"));
        let marks = lines[1..=valve.points.len()]
            .iter()
            .filter(|l| l.contains(",B,") || l.contains(",C,") || l.contains(",B+C,"))
            .count();
        assert_eq!(
            marks,
            usize::from(valve.b.is_some()) + usize::from(valve.c.is_some() && valve.c != valve.b)
        );
        // Folds print as ±inf with fold = true.
        for &f in &valve.folds {
            let l = lines[1 + f];
            assert!(l.contains(",true,"), "{l}");
            let k: Vec<&str> = l.split(',').collect();
            assert!(k[8].ends_with("inf"), "{l}");
        }
    }

    #[test]
    fn numbers_are_exact_and_quotes_doubled() {
        for v in [1.0 / 3.0, 3.15e-10, 450_000.1, 1e300, -2.5e-7, -25.0] {
            assert_eq!(num(v).parse::<f64>().unwrap(), v);
        }
        assert_eq!(num(f64::NEG_INFINITY), "-inf");
        assert_eq!(num(-0.0), "0");
        assert_eq!(quote("a\"b"), "\"a\"\"b\"");
        assert_eq!(quote("a,\"b\""), "\"a,\"\"b\"\"\"");
        assert_eq!(quote("plain"), "plain");
    }
}
