//! CSV export of the drawn curves: the rows of `aeropad_model::export` (the same columns
//! and number format as the CLI's `aeropad curve`) plus a last `series` column naming the
//! curve each row belongs to. Stiffness is `inf` / `-inf` at folds.

use aeropad_model::export::{csv_field, curve_row, CURVE_COLUMNS};
use aeropad_model::params::Params;
use aeropad_model::steady::SteadyCurve;

/// The header line (no trailing newline): the model's curve columns, then `series`.
pub fn header() -> String {
    format!("{},series", CURVE_COLUMNS.join(","))
}

/// The CSV of `series` (label, curve) of `params` in order: a header line, then one line
/// per point.
pub fn curves_csv<'a>(
    params: &Params,
    series: impl IntoIterator<Item = (&'a str, &'a SteadyCurve)>,
) -> String {
    let mut out = String::with_capacity(128 * 1024);
    out.push_str(&header());
    out.push('\n');
    for (label, curve) in series {
        let label = csv_field(label);
        for i in 0..curve.points.len() {
            out.push_str(&curve_row(params, curve, i).join(","));
            out.push(',');
            out.push_str(&label);
            out.push('\n');
        }
    }
    out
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
        let csv = curves_csv(
            &p,
            [
                ("k_m = 1.8e5 N/m, x_n = -20 µm", &valve),
                ("passive", &passive),
            ],
        );
        let lines: Vec<&str> = csv.lines().collect();
        assert_eq!(lines[0], header());
        assert_eq!(lines.len(), 1 + valve.points.len() + passive.points.len());
        let cols = header().split(',').count();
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
}
