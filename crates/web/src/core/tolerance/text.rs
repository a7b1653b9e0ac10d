//! The Tolerances panel's words: the progress line, the result's lines (yield with its
//! Wilson interval, spread quantiles, the design for yield), the histogram's note and
//! the text descriptions of the two charts and the gap band for screen readers.

use crate::core::tolerance::TolRun;
use aeropad_model::params;
use aeropad_model::query::format_number;
use aeropad_worker::toljob::{TolSensitivity, TolSummary};

/// `0.8715` → `87.2 %`.
pub fn percent(share: f64) -> String {
    format!("{:.1} %", 100.0 * share)
}

fn um(v: Option<f64>) -> String {
    v.map_or_else(|| "—".into(), |v| format!("{v:.3} µm"))
}

/// The progress line of a running study.
pub fn progress_line(run: &TolRun) -> Option<String> {
    match run {
        TolRun::Running {
            done,
            total,
            robust,
            ..
        } => {
            let what = if *robust {
                "Study and design for yield"
            } else {
                "Study"
            };
            Some(format!("{what}: {done} of {total} samples evaluated …"))
        }
        TolRun::Idle | TolRun::Done | TolRun::Failed(_) | TolRun::Cancelled => None,
    }
}

/// The yield and its interval: `yield 87.2 % (95 % CI 85.6–88.6 %)`.
pub fn yield_line(s: &TolSummary) -> String {
    format!(
        "yield {} (95 % Wilson interval {:.1}–{:.1} %): {} of {} parts within {} µm",
        percent(s.yield_share),
        100.0 * s.yield_ci95[0],
        100.0 * s.yield_ci95[1],
        s.passed,
        s.parts,
        format_number(s.spec_um)
    )
}

/// The result's lines, for the panel.
pub fn result_lines(s: &TolSummary) -> Vec<String> {
    let mut lines = vec![
        format!("Yield: {}", yield_line(s)),
        format!(
            "Gap spread over {}–{} N: 5 % {}, median {}, 95 % {} (nominal {})",
            format_number(s.load_n.0),
            format_number(s.load_n.1),
            um(s.spread_q_um[0]),
            um(s.spread_q_um[1]),
            um(s.spread_q_um[2]),
            um(s.nominal_spread_um)
        ),
    ];
    if s.no_equilibrium > 0 {
        lines.push(format!(
            "{} parts have no equilibrium somewhere in the range (counted as failing).",
            s.no_equilibrium
        ));
    }
    if let Some(r) = &s.robust {
        lines.push(format!(
            "Design for yield (judged on {} parts): k_m {} N/m, x_n {} µm → yield {} (nominal design k_m {} N/m, x_n {} µm: {}).",
            r.robust.parts,
            format_number(r.robust.km_n_per_m.round()),
            format_number((r.robust.xn_um * 1000.0).round() / 1000.0),
            percent(r.robust.yield_share),
            format_number(r.nominal.km_n_per_m.round()),
            format_number((r.nominal.xn_um * 1000.0).round() / 1000.0),
            percent(r.nominal.yield_share)
        ));
    }
    lines.push(format!(
        "{} parts, {} model evaluations, seed {}, {:.0} ms in the tolerance worker.",
        s.parts, s.evaluations, s.seed, s.ms
    ));
    lines
}

/// The symbol of key `key` (`x_n`), or the key.
pub fn symbol(key: &str) -> &str {
    params::key(key).map_or(key, |k| k.symbol)
}

/// The bar value of a sensitivity row: the first-order Sobol index, else |ρ|.
pub fn bar_value(s: &TolSensitivity) -> Option<f64> {
    s.sobol_first.or(s.spearman.map(f64::abs))
}

/// What the bars show.
pub fn bar_measure(s: &TolSummary) -> &'static str {
    if s.sensitivity.iter().any(|r| r.sobol_first.is_some()) {
        "first-order Sobol index of the spread"
    } else {
        "|Spearman ρ| with the spread"
    }
}

/// The histogram's description for screen readers.
pub fn describe_histogram(s: &TolSummary) -> String {
    format!(
        "Histogram of the gap spread of {} parts over {}–{} N, with the spec at {} µm: \
         5 % of the parts below {}, half below {}, 95 % below {}. {}.",
        s.spreads_um.len(),
        format_number(s.load_n.0),
        format_number(s.load_n.1),
        format_number(s.spec_um),
        um(s.spread_q_um[0]),
        um(s.spread_q_um[1]),
        um(s.spread_q_um[2]),
        yield_line(s)
    )
}

/// The sensitivity bars' description for screen readers.
pub fn describe_sensitivity(s: &TolSummary) -> String {
    let rows: Vec<String> = s
        .sensitivity
        .iter()
        .map(|r| {
            let v = bar_value(r).map_or_else(|| "—".into(), |v| format!("{v:.2}"));
            let rho = r
                .spearman
                .map_or_else(String::new, |x| format!(", Spearman ρ {x:.2}"));
            format!("{} {v}{rho}", symbol(&r.key))
        })
        .collect();
    format!(
        "Sensitivity of the gap spread to each tolerance ({}), most influential first: {}.",
        bar_measure(s),
        rows.join("; ")
    )
}

/// The gap band's description (added to the load chart's).
pub fn describe_band(s: &TolSummary) -> String {
    let width = |i: usize| -> Option<f64> {
        Some(s.band_h_um[2].get(i).copied()?? - s.band_h_um[0].get(i).copied()??)
    };
    let widest = (0..s.band_load_n.len())
        .filter_map(|i| Some((s.band_load_n[i], width(i)?)))
        .fold(None::<(f64, f64)>, |a, (f, w)| match a {
            Some((_, aw)) if aw >= w => a,
            _ => Some((f, w)),
        });
    match widest {
        Some((f, w)) => format!(
            "The dashed outline on the load chart is the 5–95 % band of the built parts' gap \
             over {}–{} N; it is widest, {w:.2} µm, at {} N.",
            format_number(s.load_n.0),
            format_number(s.load_n.1),
            format_number(f.round())
        ),
        None => "The built parts' gap band could not be computed over the range.".into(),
    }
}
