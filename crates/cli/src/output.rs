//! Output formats of the CLI: a curve point in display units (one record shared by the
//! CSV rows and the JSON of `point`), the curve CSV writer others can reuse, and number
//! formatting at full precision. Infinite stiffness (a fold) is `inf`/`-inf` in CSV and
//! `null` (with `"fold": true`) in JSON; NaN is never printed.

use crate::error::{finite, not_nan, CliError};
pub use aeropad_model::export::num;
use aeropad_model::export::{csv_field, curve_row, CURVE_COLUMNS};
use aeropad_model::params::AIR_CONSUMPTION;
use aeropad_model::{CurvePoint, Params, SteadyCurve};
use serde::{Serialize, Serializer};
use std::io::Write;

/// The CSV columns, in order: the model's [`CURVE_COLUMNS`] (the first ten are a
/// stable contract that scripts rely on; the JSON of `aeropad point` uses the same names), then `stable`.
pub fn csv_header() -> String {
    let mut cols = CURVE_COLUMNS.to_vec();
    cols.push("stable");
    cols.join(",")
}

/// One equilibrium in display units (Pa, µm, N, kg/s, Nl/min, N/µm).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PointRecord {
    /// Valve chamber pressure P1 \[Pa\].
    pub p1_pa: f64,
    /// Orifice outlet pressure P2 \[Pa\].
    pub p2_pa: f64,
    /// Mean groove pressure P0 \[Pa\].
    pub p0_pa: f64,
    /// Gap h \[µm\].
    pub h_um: f64,
    /// Membrane–nozzle distance x \[µm\] (0 for the passive pad).
    pub x_um: f64,
    /// Load capacity F \[N\].
    pub load_n: f64,
    /// Air consumption \[kg/s\].
    pub flow_kg_s: f64,
    /// Air consumption \[Nl/min ANR\].
    pub flow_nl_min: f64,
    /// Static stiffness k = −dF/dh \[N/µm\]; ±∞ at a fold (JSON: null).
    #[serde(serialize_with = "finite_or_null")]
    pub stiffness_n_per_um: f64,
    /// `bypass`, `regulation`, `saturation` or `passive`.
    pub zone: &'static str,
    /// Passive contribution −∂F/∂h \[N/µm\].
    pub k_passive_n_per_um: f64,
    /// Valve contribution of eq 24 \[N/µm\]; ±∞ at a fold (JSON: null).
    #[serde(serialize_with = "finite_or_null")]
    pub k_valve_n_per_um: f64,
    /// Denominator D of eq 24 \[kg/(s·Pa)\]; 0 at a fold.
    pub denominator: f64,
    /// True where the stiffness is infinite (the gap turns back).
    pub fold: bool,
}

impl PointRecord {
    /// Convert a model point (SI) of `params` to display units, refusing NaN anywhere and
    /// infinities anywhere but the stiffness and its valve contribution.
    pub fn from_point(params: &Params, p: &CurvePoint) -> Result<Self, CliError> {
        let stiffness = not_nan("stiffness_n_per_um", p.stiffness)? * 1e-6;
        let k_valve = not_nan("k_valve_n_per_um", p.k_valve)? * 1e-6;
        Ok(PointRecord {
            p1_pa: finite("p1_pa", p.p1)?,
            p2_pa: finite("p2_pa", p.p2)?,
            p0_pa: finite("p0_pa", p.p0)?,
            h_um: finite("h_um", p.h)? * 1e6,
            x_um: finite("x_um", p.x)? * 1e6,
            load_n: finite("load_n", p.load)?,
            flow_kg_s: finite("flow_kg_s", p.flow)?,
            flow_nl_min: finite("flow_nl_min", AIR_CONSUMPTION.from_si(params, p.flow))?,
            stiffness_n_per_um: stiffness,
            zone: p.zone.as_str(),
            k_passive_n_per_um: finite("k_passive_n_per_um", p.k_passive)? * 1e-6,
            k_valve_n_per_um: k_valve,
            denominator: finite("denominator", p.denominator)?,
            fold: p.fold || stiffness.is_infinite(),
        })
    }
}

/// Serialize ±∞ as JSON `null` (JSON has no infinity; the record's `fold` says why).
pub fn finite_or_null<S: Serializer>(v: &f64, s: S) -> Result<S::Ok, S::Error> {
    if v.is_finite() {
        s.serialize_f64(*v)
    } else {
        s.serialize_none()
    }
}

/// The rows of a curve: each point's [`CURVE_COLUMNS`] fields followed by its `stable`
/// field (`true`/`false` from `stable[i]`, empty where the slice has no flag). Every point
/// is checked for NaN (via [`PointRecord::from_point`]) before anything is written.
fn rows(params: &Params, curve: &SteadyCurve, stable: &[bool]) -> Result<Vec<String>, CliError> {
    (0..curve.points.len())
        .map(|i| {
            PointRecord::from_point(params, &curve.points[i])?;
            let st = match stable.get(i) {
                Some(true) => "true",
                Some(false) => "false",
                None => "",
            };
            Ok(format!("{},{st}", curve_row(params, curve, i).join(",")))
        })
        .collect()
}

/// Write `curve` (traced with `params`) as CSV: the [`csv_header`] line, then one row per point in the
/// curve's order (by P1). `mark` is `B`/`C` at the points B and C, else empty;
/// `stable` is the dynamic-stability flag of each point (`stable[i]`, see
/// `aeropad_model::dynamics::stability_along`). Nothing is written if any point holds a NaN.
pub fn write_curve_csv(
    w: &mut dyn Write,
    params: &Params,
    curve: &SteadyCurve,
    stable: &[bool],
) -> Result<(), CliError> {
    let rows = rows(params, curve, stable)?;
    writeln!(w, "{}", csv_header())?;
    for row in &rows {
        writeln!(w, "{row}")?;
    }
    Ok(())
}

/// Write several labelled curves (label, parameters, curve, stable flags) as one CSV with a leading
/// `member` column (the label), curve after curve. Nothing is written if any point holds
/// a NaN.
pub fn write_family_csv(
    w: &mut dyn Write,
    curves: &[(String, Params, SteadyCurve, Vec<bool>)],
) -> Result<(), CliError> {
    let all = curves
        .iter()
        .map(|(label, p, c, stable)| Ok((csv_field(label), rows(p, c, stable)?)))
        .collect::<Result<Vec<_>, CliError>>()?;
    writeln!(w, "member,{}", csv_header())?;
    for (label, rows) in &all {
        for row in rows {
            writeln!(w, "{label},{row}")?;
        }
    }
    Ok(())
}

/// Write `value` as pretty JSON followed by a newline.
pub fn write_json<T: Serialize>(w: &mut dyn Write, value: &T) -> Result<(), CliError> {
    serde_json::to_writer_pretty(&mut *w, value).map_err(std::io::Error::from)?;
    writeln!(w)?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use aeropad_model::Zone;

    fn point() -> CurvePoint {
        CurvePoint {
            p1: 4.5e5,
            p2: 3.9e5,
            p0: 3.0e5,
            h: 12e-6,
            x: 30e-6,
            load: 150.0,
            flow: 1.2e-4,
            stiffness: 4.1e7,
            k_passive: 1.58e7,
            k_valve: 2.52e7,
            denominator: 5.6e-10,
            zone: Zone::Regulation,
            fold: false,
        }
    }

    #[test]
    fn numbers_round_trip_and_never_say_nan() {
        for v in [
            1.0 / 3.0,
            -20e-6 / 1e-6,
            3.15e-10,
            1.466,
            450_000.1,
            1e300,
            -2.5e-7,
        ] {
            let t = num(v);
            assert_eq!(t.parse::<f64>().unwrap(), v, "{t}");
        }
        assert_eq!(num(f64::INFINITY), "inf");
        assert_eq!(num(f64::NEG_INFINITY), "-inf");
        assert_eq!(num(-0.0), "0");
        assert_eq!("inf".parse::<f64>().unwrap(), f64::INFINITY);
    }

    #[test]
    fn fold_is_null_in_json_and_inf_in_csv() {
        let mut p = point();
        p.stiffness = f64::INFINITY;
        p.k_valve = f64::INFINITY;
        p.denominator = 0.0;
        p.fold = true;
        let r = PointRecord::from_point(&Params::default(), &p).unwrap();
        let j = serde_json::to_value(&r).unwrap();
        assert!(j["stiffness_n_per_um"].is_null());
        assert!(j["k_valve_n_per_um"].is_null());
        assert_eq!(j["fold"], true);
        let curve = SteadyCurve {
            points: vec![p],
            b: None,
            c: None,
            folds: vec![0],
            ..SteadyCurve::default()
        };
        let f = curve_row(&Params::default(), &curve, 0);
        assert_eq!(f[8], "inf");
        assert_eq!(f[13], "true");
    }

    #[test]
    fn units_and_field_names() {
        let r = PointRecord::from_point(&Params::default(), &point()).unwrap();
        let j = serde_json::to_value(&r).unwrap();
        let keys: Vec<&str> = j.as_object().unwrap().keys().map(String::as_str).collect();
        // All curve columns but `mark` (curve-only).
        for name in &CURVE_COLUMNS[..CURVE_COLUMNS.len() - 1] {
            assert!(keys.contains(name), "{name}");
        }
        assert_eq!(j["h_um"], 12e-6 * 1e6);
        let q = AIR_CONSUMPTION.from_si(&Params::default(), 1.2e-4);
        assert_eq!(j["flow_nl_min"], q);
        assert!(
            (q - 6.06).abs() < 0.01,
            "1.2e-4 kg/s of air is 6.06 Nl/min, got {q}"
        );
        assert_eq!(j["stiffness_n_per_um"], 4.1e7 * 1e-6);
        assert_eq!(j["zone"], "regulation");
    }

    #[test]
    fn nan_is_refused_and_nothing_written() {
        let mut p = point();
        p.h = f64::NAN;
        assert!(matches!(
            PointRecord::from_point(&Params::default(), &p),
            Err(CliError::NonFinite { field: "h_um" })
        ));
        let mut p = point();
        p.stiffness = f64::NAN;
        let curve = SteadyCurve {
            points: vec![point(), p],
            b: None,
            c: None,
            folds: vec![],
            ..SteadyCurve::default()
        };
        let mut out = Vec::new();
        assert!(write_curve_csv(&mut out, &Params::default(), &curve, &[true, true]).is_err());
        assert!(out.is_empty());
    }

    #[test]
    fn csv_marks_and_quotes() {
        let curve = SteadyCurve {
            points: vec![point(), point()],
            b: Some(0),
            c: Some(1),
            folds: vec![],
            ..SteadyCurve::default()
        };
        let mut out = Vec::new();
        write_family_csv(
            &mut out,
            &[(
                "k_m = 1e5, x_n = 0".into(),
                Params::default(),
                curve,
                vec![true, false],
            )],
        )
        .unwrap();
        let text = String::from_utf8(out).unwrap();
        let lines: Vec<&str> = text.lines().collect();
        assert_eq!(lines.len(), 3);
        assert!(lines[0].starts_with("member,p1_pa,"));
        assert!(lines[1].starts_with("\"k_m = 1e5, x_n = 0\",450000,"));
        assert!(lines[1].ends_with(",false,B,true"));
        assert!(lines[2].ends_with(",false,C,false"));
    }
}
