//! The measurement CSV parser: size and text checks, header, rows.

use super::error::DataError;
use super::measurements::{Measurements, Quantity, Series};

/// Largest measurement file read: 10 MB (10 000 000 bytes). A rig file of a few
/// hundred points is a few tens of kB; anything bigger is refused before it is parsed.
pub const MAX_BYTES: u64 = 10_000_000;

/// A recognised column: (name, quantity or `None` for the load, unit, display per SI).
type ColumnDef = (&'static str, Option<Quantity>, &'static str, f64);

/// The columns the fit reads, in the units of the key table and the curve CSV.
const COLUMNS: [ColumnDef; 6] = [
    ("load_n", None, "N", 1.0),
    ("h_um", Some(Quantity::Gap), "µm", 1e6),
    ("flow_nl_min", Some(Quantity::Flow), "Nl/min", 1.0),
    ("p1_mpa", Some(Quantity::P1), "MPa", 1e-6),
    ("p1_pa", Some(Quantity::P1), "Pa", 1.0),
    ("x_um", Some(Quantity::X), "µm", 1e6),
];

/// Parse a measurement file given as bytes: refuses a file over [`MAX_BYTES`], one with
/// a NUL byte or invalid UTF-8 (a binary file), then [`parse_measurements`].
pub fn parse_measurement_bytes(bytes: &[u8]) -> Result<Measurements, DataError> {
    if bytes.len() as u64 > MAX_BYTES {
        return Err(DataError::TooLarge {
            bytes: bytes.len() as u64,
            limit: MAX_BYTES,
        });
    }
    if let Some(offset) = bytes.iter().position(|&b| b == 0) {
        return Err(DataError::Binary {
            why: "a NUL byte",
            offset,
        });
    }
    let text = std::str::from_utf8(bytes).map_err(|e| DataError::Binary {
        why: "invalid UTF-8",
        offset: e.valid_up_to(),
    })?;
    parse_measurements(text)
}

/// Where each used column of the header is: field index per recognised column.
#[derive(Debug)]
struct Layout {
    /// (field index, column def) of each value column, load first.
    values: Vec<(usize, ColumnDef)>,
    /// Field index of each value column's `_sd`, parallel to `values`.
    sds: Vec<Option<usize>>,
    /// Header names not used.
    ignored: Vec<String>,
    /// Number of fields of the header.
    width: usize,
}

/// Parse measurement CSV text (see the [module docs](super) for the format).
pub fn parse_measurements(text: &str) -> Result<Measurements, DataError> {
    if text.len() as u64 > MAX_BYTES {
        return Err(DataError::TooLarge {
            bytes: text.len() as u64,
            limit: MAX_BYTES,
        });
    }
    if let Some(offset) = text.bytes().position(|b| b == 0) {
        return Err(DataError::Binary {
            why: "a NUL byte",
            offset,
        });
    }
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let mut lines = text
        .lines()
        .enumerate()
        .map(|(i, l)| (i + 1, l.trim()))
        .filter(|(_, l)| !l.is_empty() && !l.starts_with('#'));
    let (_, header) = lines.next().ok_or(DataError::Empty)?;
    let layout = layout(&split_fields(header))?;
    let mut columns: Vec<Vec<f64>> = vec![Vec::new(); layout.values.len()];
    let mut sds: Vec<Vec<f64>> = vec![Vec::new(); layout.values.len()];
    for (row, (line, l)) in lines.enumerate() {
        let at = Cell { row: row + 1, line };
        let fields = split_fields(l);
        if fields.len() != layout.width {
            return Err(DataError::FieldCount {
                row: at.row,
                line,
                found: fields.len(),
                expected: layout.width,
            });
        }
        for (c, &(i, def)) in layout.values.iter().enumerate() {
            columns[c].push(at.value(&fields[i], def)?);
            if let Some(j) = layout.sds[c] {
                sds[c].push(at.sd(&fields[j], def.0)?);
            }
        }
    }
    if columns[0].is_empty() {
        return Err(DataError::NoRows);
    }
    Ok(assemble(layout, columns, sds))
}

/// The parsed columns as [`Measurements`] (load first in `layout.values`).
fn assemble(layout: Layout, columns: Vec<Vec<f64>>, sds: Vec<Vec<f64>>) -> Measurements {
    let mut load = Vec::new();
    let mut load_sd = None;
    let mut series = Vec::new();
    for (((_, def), values), (sd, has_sd)) in layout
        .values
        .iter()
        .zip(columns)
        .zip(sds.into_iter().zip(&layout.sds))
    {
        let sd = has_sd.map(|_| sd);
        match def.1 {
            None => {
                load = values;
                load_sd = sd;
            }
            Some(quantity) => series.push(Series {
                quantity,
                column: def.0,
                unit: def.2,
                per_si: def.3,
                values,
                sd,
            }),
        }
    }
    series.sort_by_key(|s| Quantity::ALL.iter().position(|&q| q == s.quantity));
    Measurements {
        load,
        load_sd,
        series,
        ignored: layout.ignored,
    }
}

/// The header's layout: which field holds which column; errors for a missing required
/// column, a repeated one, or P1 in both units.
fn layout(header: &[String]) -> Result<Layout, DataError> {
    let names: Vec<String> = header.iter().map(|h| h.to_ascii_lowercase()).collect();
    for (i, n) in names.iter().enumerate() {
        if names[..i].contains(n) && !n.is_empty() {
            return Err(DataError::DuplicateColumn {
                column: n.clone(),
                detail: "",
            });
        }
    }
    let find = |name: &str| names.iter().position(|n| n == name);
    if find("p1_mpa").is_some() && find("p1_pa").is_some() {
        return Err(DataError::DuplicateColumn {
            column: "p1".into(),
            detail: ": both `p1_mpa` and `p1_pa`; keep one",
        });
    }
    for required in ["load_n", "h_um"] {
        if find(required).is_none() {
            return Err(DataError::MissingColumn { column: required });
        }
    }
    let mut used = vec![false; names.len()];
    let mut values = Vec::new();
    let mut sds = Vec::new();
    for def in COLUMNS {
        let Some(i) = find(def.0) else { continue };
        used[i] = true;
        let sd = find(&format!("{}_sd", def.0));
        if let Some(j) = sd {
            used[j] = true;
        }
        values.push((i, def));
        sds.push(sd);
    }
    let ignored = header
        .iter()
        .zip(&used)
        .filter(|(_, &u)| !u)
        .map(|(h, _)| {
            if h.is_empty() {
                "(unnamed)".into()
            } else {
                h.clone()
            }
        })
        .collect();
    Ok(Layout {
        values,
        sds,
        ignored,
        width: header.len(),
    })
}

/// The position of a field being read (for errors).
#[derive(Debug, Clone, Copy)]
struct Cell {
    row: usize,
    line: usize,
}

impl Cell {
    fn number(&self, text: &str, column: &str) -> Result<f64, DataError> {
        let plain = !text.is_empty()
            && text.len() <= 64
            && text
                .chars()
                .all(|c| c.is_ascii_digit() || matches!(c, '+' | '-' | '.' | 'e' | 'E'));
        match text.parse::<f64>() {
            Ok(v) if plain && v.is_finite() => Ok(if v == 0.0 { 0.0 } else { v }),
            _ => Err(DataError::NotANumber {
                row: self.row,
                line: self.line,
                column: column.to_string(),
                text: text.chars().take(40).collect(),
            }),
        }
    }

    fn out_of_range(&self, column: &str, value: f64, rule: &'static str) -> DataError {
        DataError::OutOfRange {
            row: self.row,
            line: self.line,
            column: column.to_string(),
            value,
            rule,
        }
    }

    /// A measured value, with the sign rules of its column.
    fn value(&self, text: &str, def: ColumnDef) -> Result<f64, DataError> {
        let v = self.number(text, def.0)?;
        match def.1 {
            None if v < 0.0 => Err(self.out_of_range(def.0, v, "is negative: a load must be ≥ 0")),
            Some(Quantity::Gap) if v <= 0.0 => {
                Err(self.out_of_range(def.0, v, "is not positive: a gap must be > 0"))
            }
            Some(q) if q.non_negative() && v < 0.0 => {
                Err(self.out_of_range(def.0, v, "is negative: an absolute pressure must be ≥ 0"))
            }
            _ => Ok(v),
        }
    }

    /// A standard deviation: finite and > 0.
    fn sd(&self, text: &str, column: &str) -> Result<f64, DataError> {
        let name = format!("{column}_sd");
        let v = self.number(text, &name)?;
        if v > 0.0 {
            Ok(v)
        } else {
            Err(self.out_of_range(&name, v, "is not positive: an uncertainty must be > 0"))
        }
    }
}

/// Split one CSV line into trimmed fields (RFC 4180 quotes: `"a,b"`, `""` inside).
fn split_fields(line: &str) -> Vec<String> {
    let mut fields = Vec::new();
    let mut field = String::new();
    let mut quoted = false;
    let mut chars = line.chars().peekable();
    while let Some(c) = chars.next() {
        match (c, quoted) {
            ('"', true) if chars.peek() == Some(&'"') => {
                field.push('"');
                chars.next();
            }
            ('"', _) => quoted = !quoted,
            (',', false) => fields.push(std::mem::take(&mut field).trim().to_string()),
            (c, _) => field.push(c),
        }
    }
    fields.push(field.trim().to_string());
    fields
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quoted_fields_keep_their_commas() {
        assert_eq!(
            split_fields(r#"a, "b,c" ,"say ""x""""#),
            ["a", "b,c", r#"say "x""#]
        );
        assert_eq!(split_fields("1,,2"), ["1", "", "2"]);
    }
}
