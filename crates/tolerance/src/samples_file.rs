//! A samples file: CSV whose header names keys of the parameter table (display units)
//! and whose rows are parameter sets, each applied over the nominal parameters.

use crate::error::FileError;
use crate::study::{Source, MAX_SAMPLES};
use aeropad_model::params::{self, Key, Params, KEYS};

fn known() -> String {
    KEYS.iter().map(|k| k.key).collect::<Vec<_>>().join(", ")
}

/// The header's keys, refusing unknown and repeated columns.
fn header(line: &str) -> Result<Vec<&'static Key>, FileError> {
    let mut keys: Vec<&'static Key> = Vec::new();
    for name in line.split(',').map(str::trim) {
        let k = params::key(name).ok_or_else(|| FileError::UnknownColumn {
            column: name.chars().take(40).collect(),
            known: known(),
        })?;
        if keys.iter().any(|o| o.key == k.key) {
            return Err(FileError::RepeatedColumn {
                column: k.key.to_string(),
            });
        }
        keys.push(k);
    }
    Ok(keys)
}

/// One data row (1-based `row`) over `nominal`.
fn data_row(
    nominal: &Params,
    keys: &[&'static Key],
    line: &str,
    row: usize,
) -> Result<Params, FileError> {
    let fields: Vec<&str> = line.split(',').collect();
    if fields.len() != keys.len() {
        return Err(FileError::Width {
            row,
            got: fields.len(),
            want: keys.len(),
        });
    }
    let mut p = *nominal;
    for (c, (k, text)) in keys.iter().zip(&fields).enumerate() {
        let bad = |why: String| FileError::Value {
            row,
            column: c + 1,
            key: k.key.to_string(),
            why,
        };
        let v = k.parse(text).map_err(|e| bad(e.to_string()))?;
        p.set_display(k, v).map_err(|e| bad(e.to_string()))?;
    }
    p.validate().map_err(|e| {
        let column = keys
            .iter()
            .position(|k| k.key == e.key())
            .map_or(1, |i| i + 1);
        FileError::Value {
            row,
            column,
            key: e.key().to_string(),
            why: e.to_string(),
        }
    })?;
    Ok(p)
}

/// Parse a samples file into a [`Source::Given`] over `nominal`. Blank lines are
/// skipped; rows are numbered from 1 after the header.
pub fn parse_samples_csv(nominal: &Params, text: &str) -> Result<Source, FileError> {
    let mut lines = text.lines().filter(|l| !l.trim().is_empty());
    let keys = header(lines.next().ok_or(FileError::Empty)?)?;
    let mut sets = Vec::new();
    for (i, line) in lines.enumerate() {
        if sets.len() == MAX_SAMPLES {
            return Err(FileError::Rows {
                rows: MAX_SAMPLES + 1,
                max: MAX_SAMPLES,
            });
        }
        sets.push(data_row(nominal, &keys, line, i + 1)?);
    }
    if sets.is_empty() {
        return Err(FileError::Rows {
            rows: 0,
            max: MAX_SAMPLES,
        });
    }
    Ok(Source::Given {
        keys: keys.iter().map(|k| k.key).collect(),
        sets,
    })
}
