//! Text templates: fixed text with named model quantities, e.g.
//! `at {load_n:0} N the stiffness is {k_n_per_um:0} N/µm`. A template can only insert
//! numbers and words that [`Quantities`] holds, and fixed text; the result is plain
//! text (the page must insert it as text, never as HTML).
//!
//! Placeholders: `{name}` (a number to 3 significant digits, or a word),
//! `{name:N}` (N decimals, 0–6), `{name:sN}` (N significant digits, 1–6),
//! `{name:eN}` (scientific, N mantissa decimals: `2.59e5`); a `+` after the colon
//! (`{name:+0}`) always writes the sign. Negative numbers use the minus sign `−`.
//! `{{` and `}}` are literal braces.

use crate::quantities::{quantity_info, Kind, Quantities};
use thiserror::Error;

/// Most decimals or significant digits a placeholder may ask for.
pub const MAX_DIGITS: u8 = 6;

/// Why a template could not be parsed or rendered.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
pub enum TemplateError {
    /// A `{` without its `}` (or a lone `}`).
    #[error("unbalanced brace at byte {at}")]
    Unbalanced {
        /// Byte offset in the template.
        at: usize,
    },
    /// The name is not one of the quantities (see [`crate::QUANTITIES`]).
    #[error("`{name}` is not a model quantity")]
    UnknownQuantity {
        /// The name as written.
        name: String,
    },
    /// The format after `:` is not `N`, `sN` or `eN` with N in range.
    #[error("`{name}`: bad format `{spec}` (use N, sN or eN with N ≤ {MAX_DIGITS}, optionally +)")]
    BadFormat {
        /// The quantity.
        name: String,
        /// The format as written.
        spec: String,
    },
    /// A number format on a word quantity.
    #[error("`{name}` is a word: it takes no number format")]
    WordWithFormat {
        /// The quantity.
        name: String,
    },
    /// The quantity was not computed for this state (or its group was not asked for).
    #[error("`{name}` is missing at this state")]
    Missing {
        /// The quantity.
        name: String,
    },
    /// The quantity exists but has no value at this state (e.g. no critical mass in the scan).
    #[error("`{name}` is unavailable at this state: {reason}")]
    Unavailable {
        /// The quantity.
        name: String,
        /// Why (from the model).
        reason: String,
    },
}

/// How a number is written.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum NumberFormat {
    /// Fixed decimals.
    Decimals(u8),
    /// Significant digits.
    Significant(u8),
    /// Scientific notation with this many mantissa decimals (`2.59e5`).
    Scientific(u8),
}

/// One piece of a parsed template.
#[derive(Debug, Clone, PartialEq)]
pub enum Piece {
    /// Fixed text.
    Text(String),
    /// A quantity.
    Slot {
        /// Quantity name (one of [`crate::QUANTITIES`]).
        name: String,
        /// Number format (`None` for words and the default of numbers).
        format: Option<NumberFormat>,
        /// Always write the sign.
        plus: bool,
    },
}

/// A parsed template.
#[derive(Debug, Clone, PartialEq)]
pub struct Template {
    /// Text and slots in order.
    pub pieces: Vec<Piece>,
}

impl Template {
    /// Parse `text`, checking every name against the quantity table.
    pub fn parse(text: &str) -> Result<Self, TemplateError> {
        let mut pieces = Vec::new();
        let mut fixed = String::new();
        let mut rest = text.char_indices().peekable();
        while let Some((at, c)) = rest.next() {
            match c {
                '{' if rest.peek().map(|p| p.1) == Some('{') => {
                    rest.next();
                    fixed.push('{');
                }
                '}' if rest.peek().map(|p| p.1) == Some('}') => {
                    rest.next();
                    fixed.push('}');
                }
                '}' => return Err(TemplateError::Unbalanced { at }),
                '{' => {
                    let end = text[at..]
                        .find('}')
                        .map(|e| at + e)
                        .ok_or(TemplateError::Unbalanced { at })?;
                    let inner = &text[at + 1..end];
                    if inner.contains('{') {
                        return Err(TemplateError::Unbalanced { at });
                    }
                    if !fixed.is_empty() {
                        pieces.push(Piece::Text(std::mem::take(&mut fixed)));
                    }
                    pieces.push(parse_slot(inner)?);
                    while rest.peek().is_some_and(|p| p.0 <= end) {
                        rest.next();
                    }
                }
                c => fixed.push(c),
            }
        }
        if !fixed.is_empty() {
            pieces.push(Piece::Text(fixed));
        }
        Ok(Template { pieces })
    }

    /// Names of the quantities used, in order (with repeats).
    pub fn names(&self) -> impl Iterator<Item = &str> {
        self.pieces.iter().filter_map(|p| match p {
            Piece::Slot { name, .. } => Some(name.as_str()),
            Piece::Text(_) => None,
        })
    }

    /// Render with `q`: fixed text and the quantities' values, as plain text.
    pub fn render(&self, q: &Quantities) -> Result<String, TemplateError> {
        let mut out = String::new();
        for p in &self.pieces {
            match p {
                Piece::Text(t) => out.push_str(t),
                Piece::Slot { name, format, plus } => {
                    if let Some(w) = q.words.get(name) {
                        out.push_str(w);
                    } else if let Some(&v) = q.numbers.get(name) {
                        out.push_str(&format_number(v, format.unwrap_or(DEFAULT), *plus));
                    } else if let Some(reason) = q.unavailable.get(name) {
                        return Err(TemplateError::Unavailable {
                            name: name.clone(),
                            reason: reason.clone(),
                        });
                    } else {
                        return Err(TemplateError::Missing { name: name.clone() });
                    }
                }
            }
        }
        Ok(out)
    }
}

/// The format of `{name}` for a number.
pub const DEFAULT: NumberFormat = NumberFormat::Significant(3);

fn parse_slot(inner: &str) -> Result<Piece, TemplateError> {
    let (name, spec) = match inner.split_once(':') {
        Some((n, s)) => (n.trim(), Some(s.trim())),
        None => (inner.trim(), None),
    };
    let info = quantity_info(name).ok_or_else(|| TemplateError::UnknownQuantity {
        name: name.chars().take(40).collect(),
    })?;
    let Some(spec) = spec else {
        return Ok(Piece::Slot {
            name: name.into(),
            format: None,
            plus: false,
        });
    };
    if info.kind == Kind::Word {
        return Err(TemplateError::WordWithFormat { name: name.into() });
    }
    let bad = || TemplateError::BadFormat {
        name: name.into(),
        spec: spec.chars().take(20).collect(),
    };
    let (plus, body) = match spec.strip_prefix('+') {
        Some(b) => (true, b),
        None => (false, spec),
    };
    let (ctor, digits): (fn(u8) -> NumberFormat, &str) = match body.as_bytes().first() {
        Some(b's') => (NumberFormat::Significant, &body[1..]),
        Some(b'e') => (NumberFormat::Scientific, &body[1..]),
        _ => (NumberFormat::Decimals, body),
    };
    let n: u8 = digits.parse().map_err(|_| bad())?;
    let min = u8::from(matches!(ctor(0), NumberFormat::Significant(_)));
    if n < min || n > MAX_DIGITS || digits.len() != 1 {
        return Err(bad());
    }
    Ok(Piece::Slot {
        name: name.into(),
        format: Some(ctor(n)),
        plus,
    })
}

/// Write `v` in format `f`, with `−` for negatives (a value that rounds to zero is `0`),
/// and `+` for positives when `plus`.
pub fn format_number(v: f64, f: NumberFormat, plus: bool) -> String {
    let body = match f {
        NumberFormat::Decimals(d) => format!("{:.*}", usize::from(d), v.abs()),
        NumberFormat::Significant(s) => {
            // Round to s digits first: 999.6 to 3 digits is 1000, with no decimals.
            let r: f64 = format!("{:.*e}", usize::from(s) - 1, v.abs())
                .parse()
                .unwrap_or(v.abs());
            let e = if r == 0.0 {
                0
            } else {
                r.log10().floor() as i32
            };
            format!("{:.*}", (i32::from(s) - 1 - e).max(0) as usize, r)
        }
        NumberFormat::Scientific(d) => {
            let t = format!("{:.*e}", usize::from(d), v.abs());
            t.replace("e-", "e−")
        }
    };
    let zero = body
        .replace('−', "-")
        .parse::<f64>()
        .is_ok_and(|x| x == 0.0);
    let sign = if zero {
        ""
    } else if v < 0.0 {
        "−"
    } else if plus {
        "+"
    } else {
        ""
    };
    format!("{sign}{body}")
}

/// Number of sentences in rendered text: `.`, `!` or `?` followed by a space or the end.
pub fn sentence_count(text: &str) -> usize {
    let chars: Vec<char> = text.trim_end().chars().collect();
    (0..chars.len())
        .filter(|&i| {
            matches!(chars[i], '.' | '!' | '?')
                && chars.get(i + 1).is_none_or(|c| c.is_whitespace())
        })
        .count()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn q(pairs: &[(&str, f64)]) -> Quantities {
        let mut q = Quantities::default();
        for (k, v) in pairs {
            q.numbers.insert((*k).into(), *v);
        }
        q
    }

    #[test]
    fn renders_numbers_with_units_of_the_name_and_the_minus_sign() {
        let t = Template::parse("k = {k_n_per_um:0} N/µm, pad {k_passive_n_per_um:+0}").unwrap();
        let s = t
            .render(&q(&[("k_n_per_um", -96.6), ("k_passive_n_per_um", 6.2)]))
            .unwrap();
        assert_eq!(s, "k = −97 N/µm, pad +6");
    }

    #[test]
    fn formats() {
        use NumberFormat::*;
        assert_eq!(format_number(16.149, Decimals(2), false), "16.15");
        assert_eq!(format_number(-0.004, Decimals(2), false), "0.00");
        assert_eq!(format_number(259_123.0, Scientific(2), false), "2.59e5");
        assert_eq!(format_number(-3.2e-4, Scientific(1), false), "−3.2e−4");
        assert_eq!(format_number(0.7234, Significant(2), false), "0.72");
        assert_eq!(format_number(999.6, Significant(3), false), "1000");
        assert_eq!(format_number(12.34, Significant(3), false), "12.3");
        assert_eq!(format_number(0.0, Significant(3), true), "0.00");
        assert_eq!(format_number(5.0, Decimals(0), true), "+5");
    }

    #[test]
    fn braces_escape_and_errors_name_the_problem() {
        let t = Template::parse("{{literal}} {h_um:1}").unwrap();
        assert_eq!(t.render(&q(&[("h_um", 8.04)])).unwrap(), "{literal} 8.0");
        assert_eq!(
            Template::parse("at {load_n").unwrap_err(),
            TemplateError::Unbalanced { at: 3 }
        );
        assert_eq!(
            Template::parse("a } b").unwrap_err(),
            TemplateError::Unbalanced { at: 2 }
        );
        assert!(matches!(
            Template::parse("{bogus:1}").unwrap_err(),
            TemplateError::UnknownQuantity { name } if name == "bogus"
        ));
        for spec in ["x", "7", "s0", "e", "12", "+"] {
            assert!(
                matches!(
                    Template::parse(&format!("{{h_um:{spec}}}")).unwrap_err(),
                    TemplateError::BadFormat { .. }
                ),
                "{spec}"
            );
        }
        assert!(matches!(
            Template::parse("{zone:1}").unwrap_err(),
            TemplateError::WordWithFormat { .. }
        ));
    }

    #[test]
    fn missing_and_unavailable_are_told_apart() {
        let t = Template::parse("{critical_mass_kg:2} kg").unwrap();
        assert_eq!(
            t.render(&Quantities::default()).unwrap_err(),
            TemplateError::Missing {
                name: "critical_mass_kg".into()
            }
        );
        let mut qs = Quantities::default();
        qs.unavailable
            .insert("critical_mass_kg".into(), "stable for all".into());
        assert!(matches!(
            t.render(&qs).unwrap_err(),
            TemplateError::Unavailable { .. }
        ));
    }

    #[test]
    fn counts_sentences_not_decimal_points() {
        assert_eq!(sentence_count("It rises 0.5 µm. Then it settles lower!"), 2);
        assert_eq!(sentence_count("Why? Because D < 0."), 2);
        assert_eq!(sentence_count("no end"), 0);
    }

    proptest::proptest! {
        /// A teacher's typo never panics the parser: it is a template or a typed error.
        #[test]
        fn any_text_parses_or_is_refused(t in "[{}a-z_:0-9+ µ−.]{0,40}") {
            if let Ok(tpl) = Template::parse(&t) {
                let fixed: String = tpl.pieces.iter().filter_map(|p| match p {
                    Piece::Text(s) => Some(s.as_str()),
                    Piece::Slot { .. } => None,
                }).collect();
                proptest::prop_assert!(fixed.len() <= t.len());
            }
        }

        /// Whatever the value, the output is a plain number: digits, one point, a sign.
        #[test]
        fn numbers_are_plain_text(v in -1e7f64..1e7, d in 0u8..=6) {
            let s = format_number(v, NumberFormat::Decimals(d), false);
            let back: f64 = s.replace('−', "-").parse().unwrap();
            proptest::prop_assert!((back - v).abs() <= 0.5 * 10f64.powi(-i32::from(d)) * 1.000001 + 1e-9 * v.abs());
            let s = format_number(v, NumberFormat::Significant(d.max(1)), false);
            let back: f64 = s.replace('−', "-").parse().unwrap();
            proptest::prop_assert!((back - v).abs() <= 0.5e-0 * v.abs() * 10f64.powi(1 - i32::from(d.max(1))) + 1e-12);
        }
    }
}
