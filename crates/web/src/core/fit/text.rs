//! The Measurements panel's words: the loaded file, the progress, each fitted value ±
//! its 95 % half-width rounded as people read them, the confounding warning.
//!
//! Rounding: the half-width to 2 significant digits; the value to 4 significant digits
//! when the half-width is under 1 % of it, else to 3 (the digits beyond are noise).
//! "Apply" sets the value as shown ([`rounded`]), so the sliders and the URL read what
//! the result says.

use crate::core::fit::{Loaded, Running};
use crate::core::fmt::sig;
use aeropad_model::params;
use aeropad_worker::fitjob::{FitSummary, FitValue};

/// Significant digits of a fitted value with 95 % interval `ci95`.
fn value_digits(value: f64, ci95: Option<[f64; 2]>) -> usize {
    match ci95 {
        Some([lo, hi]) if (hi - lo) / 2.0 < 0.01 * value.abs() => 4,
        Some(_) => 3,
        None => 4,
    }
}

/// `v` rounded to `digits` significant digits.
fn round_sig(v: f64, digits: usize) -> f64 {
    if v == 0.0 || !v.is_finite() {
        return v;
    }
    let mag = v.abs().log10().floor() as i32;
    let scale = 10f64.powi(digits as i32 - 1 - mag);
    (v * scale).round() / scale
}

/// A fitted value as the result shows it (and "Apply" sets it).
pub fn rounded(value: f64, ci95: Option<[f64; 2]>) -> f64 {
    round_sig(value, value_digits(value, ci95))
}

/// `k_m = 261200 ± 2400 N/m` (the 95 % half-width; `± ?` when it is not defined).
pub fn value_line(v: &FitValue) -> String {
    let symbol = params::key(&v.key).map_or(v.key.as_str(), |k| k.symbol);
    let digits = value_digits(v.value, v.ci95);
    let shown = sig(round_sig(v.value, digits), digits);
    let half = match v.ci95 {
        Some([lo, hi]) => sig(round_sig((hi - lo) / 2.0, 2), 2),
        None => "?".into(),
    };
    let unit = if v.unit.is_empty() {
        String::new()
    } else {
        format!(" {}", v.unit)
    };
    format!("{symbol} = {shown} ± {half}{unit}")
}

/// One line on how the fit went: points, starts, residuals, time.
pub fn summary_line(s: &FitSummary) -> String {
    let rms: Vec<String> = s
        .columns
        .iter()
        .zip(&s.residual_rms)
        .map(|(c, r)| format!("{c} {}", sig(*r, 2)))
        .collect();
    let converged = if s.converged {
        ""
    } else {
        "; the best start did not converge"
    };
    format!(
        "±: 95 % intervals. {} points, {} starts ({} at the best minimum{converged}); residual RMS {}; {} s in the fit worker.",
        s.points,
        s.starts,
        s.starts_at_best,
        rms.join(", "),
        sig(s.ms / 1000.0, 2)
    )
}

/// The warning where parameters are confounded (the fit crate's explanation).
pub fn warning(s: &FitSummary) -> Option<String> {
    if s.identifiable {
        return None;
    }
    let why = s
        .explanation
        .clone()
        .unwrap_or_else(|| "the fitted parameters cannot be told apart by this data".into());
    Some(format!("Warning: {why}."))
}

/// The running fit's progress.
pub fn progress_line(r: &Running) -> String {
    if r.total == 0 || r.done == 0 {
        "Fitting… (the fit worker is starting)".into()
    } else {
        format!("Fitting… {} of {} starts done", r.done, r.total)
    }
}

/// The loaded file: its name, points and measured columns, and the parser's warnings.
pub fn file_line(l: &Loaded) -> String {
    let columns: Vec<&str> = l.data.series.iter().map(|s| s.column).collect();
    let mut line = format!(
        "{}: {} points, load_n against {}.",
        l.name,
        l.data.len(),
        columns.join(", ")
    );
    for w in l.data.warnings() {
        line.push_str(&format!(" Note: {w}."));
    }
    line
}

#[cfg(test)]
mod tests {
    use super::*;

    fn value(key: &str, v: f64, half: f64) -> FitValue {
        FitValue {
            key: key.into(),
            value: v,
            std_error: Some(half / 2.0),
            ci95: Some([v - half, v + half]),
            unit: params::key(key).map_or("", |k| k.unit).into(),
        }
    }

    #[test]
    fn a_tight_value_keeps_four_digits_a_loose_one_three() {
        assert_eq!(
            value_line(&value("km", 261_234.5, 1_234.0)),
            "k_m = 261200 ± 1200 N/m"
        );
        assert_eq!(
            value_line(&value("xn", -18.0349, 0.11)),
            "x_n = −18.03 ± 0.11 µm"
        );
        assert_eq!(
            value_line(&value("xbp", 11.2345, 1.9)),
            "x_bp = 11.2 ± 1.9 µm"
        );
    }

    #[test]
    fn apply_sets_the_value_as_shown() {
        assert_eq!(rounded(261_234.5, Some([260_000.0, 262_468.0])), 261_200.0);
        assert!((rounded(-18.0349, Some([-19.0, -17.0])) - (-18.0)).abs() < 1e-12);
        assert!((rounded(-18.0349, Some([-18.04, -18.03])) - (-18.03)).abs() < 1e-12);
        assert_eq!(rounded(0.0, None), 0.0);
    }

    #[test]
    fn an_undefined_interval_is_shown_as_unknown() {
        let v = FitValue {
            ci95: None,
            std_error: None,
            ..value("km", 200_000.0, 1.0)
        };
        assert_eq!(value_line(&v), "k_m = 200000 ± ? N/m");
    }
}
