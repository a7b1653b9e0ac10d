//! One record per part for `--per-sample`: the varied keys (display units), the spread,
//! the least stiffness and pass/fail; and their CSV.

use crate::draw::{sample_at, Role};
use crate::evaluate::SampleResult;
use crate::study::Study;
use aeropad_model::export::num;
use aeropad_model::params;
use serde::Serialize;
use std::io::{self, Write};

/// One part (an A row or a file row), display units.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PartRecord {
    /// The part's number (0-based).
    pub part: usize,
    /// The varied keys' values, in the order of [`Study::varied_keys`] (display units).
    pub values: Vec<f64>,
    /// Gap spread over the range \[µm\]; `None` without an equilibrium everywhere.
    pub spread_um: Option<f64>,
    /// The least stiffness over the range \[N/µm\].
    pub min_stiffness_n_per_um: Option<f64>,
    /// Within spec.
    pub pass: bool,
}

/// The parts' records, in part order (results of other rows are skipped).
pub fn part_records(study: &Study, results: &[SampleResult]) -> Vec<PartRecord> {
    let keys: Vec<&'static params::Key> = study
        .varied_keys()
        .iter()
        .filter_map(|k| params::key(k))
        .collect();
    let mut parts: Vec<&SampleResult> = results.iter().filter(|r| r.role == Role::A).collect();
    parts.sort_by_key(|r| r.index);
    parts
        .into_iter()
        .map(|r| {
            let p = sample_at(study, r.index).params;
            PartRecord {
                part: r.part,
                values: keys.iter().map(|k| k.display(&p)).collect(),
                spread_um: r.spread.map(|s| s * 1e6),
                min_stiffness_n_per_um: r.min_stiffness.map(|k| k * 1e-6),
                pass: r.pass,
            }
        })
        .collect()
}

/// The CSV header: `part`, the varied keys, `spread_um`, `min_stiffness_n_per_um`, `pass`.
pub fn parts_csv_header(study: &Study) -> String {
    let mut cols = vec!["part"];
    cols.extend(study.varied_keys());
    cols.extend(["spread_um", "min_stiffness_n_per_um", "pass"]);
    cols.join(",")
}

/// Write the records as CSV (an empty field where there is no equilibrium).
pub fn write_parts_csv(study: &Study, records: &[PartRecord], w: &mut dyn Write) -> io::Result<()> {
    writeln!(w, "{}", parts_csv_header(study))?;
    let opt = |x: Option<f64>| x.map(num).unwrap_or_default();
    for r in records {
        let mut f = vec![r.part.to_string()];
        f.extend(r.values.iter().map(|&v| num(v)));
        f.push(opt(r.spread_um));
        f.push(opt(r.min_stiffness_n_per_um));
        f.push(r.pass.to_string());
        writeln!(w, "{}", f.join(","))?;
    }
    Ok(())
}
