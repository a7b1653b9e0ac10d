//! The Tolerances panel's part of the shareable state: the half-width of each
//! toleranced key (`tol=km:5%25`, repeated; `tol=none` for no tolerance at all) and the
//! spec on the gap spread (`tspec`, µm). Written only where they differ from the
//! panel's defaults; a tolerance is the CLI's `--tol KEY=HALF-WIDTH` with `:` for `=`,
//! read by the same parser (`aeropad_tolerance::Tolerance::parse`, keys and display
//! units of the key table). Each bad entry is a named [`LinkProblem`] and keeps the
//! default.

use super::problem::LinkProblem;
use aeropad_model::params::{self, KEYS};
use aeropad_model::query::format_number;
use aeropad_tolerance::{Tolerance, Width};

/// The query keys of this module.
pub const TOLERANCE_KEYS: &[&str] = &["tol", "tspec"];

/// The tolerances the panel opens with (the CLI's example: `km=5%`, `xn=1`, `dn=0.01`).
pub const DEFAULT_TOLERANCES: [&str; 3] = ["km=5%", "xn=1", "dn=0.01"];

/// The spec the panel opens with \[µm\].
pub const DEFAULT_SPEC_UM: f64 = 0.9;

/// Largest spec the page takes \[µm\] (the gap window is tens of µm).
pub const MAX_SPEC_UM: f64 = 100.0;

/// The value of `tol` that says: no key is toleranced.
const NONE: &str = "none";

/// The tolerances and the spec, as the panel shows them.
#[derive(Debug, Clone, PartialEq)]
pub struct ToleranceLink {
    /// The toleranced keys, in key-table order (distinct).
    pub tolerances: Vec<Tolerance>,
    /// The spec: the largest allowed gap spread over the load range \[µm\].
    pub spec_um: f64,
}

impl Default for ToleranceLink {
    fn default() -> Self {
        ToleranceLink {
            tolerances: DEFAULT_TOLERANCES
                .iter()
                .filter_map(|t| Tolerance::parse(t).ok())
                .collect(),
            spec_um: DEFAULT_SPEC_UM,
        }
    }
}

/// The half-width of `t` as its box shows it: `5%`, or the display-unit number.
pub fn width_text(t: &Tolerance) -> String {
    match t.width {
        Width::Relative(f) => format!("{}%", format_number(f * 100.0)),
        Width::Absolute(w) => {
            let k = t.table();
            format_number((k.from_si(w) - k.from_si(0.0)).abs())
        }
    }
}

impl ToleranceLink {
    /// The tolerance of key `key`, if it is toleranced.
    pub fn of(&self, key: &str) -> Option<&Tolerance> {
        self.tolerances.iter().find(|t| t.key == key)
    }

    /// Set (or with `None` drop) the tolerance of `key`, keeping key-table order.
    pub fn set(&mut self, key: &'static str, t: Option<Tolerance>) {
        self.tolerances.retain(|o| o.key != key);
        if let Some(t) = t {
            self.tolerances.push(t);
        }
        let rank = |t: &Tolerance| KEYS.iter().position(|k| k.key == t.key);
        self.tolerances.sort_by_key(rank);
    }

    /// Its query pairs (none for the defaults).
    pub fn query_pairs(&self) -> Vec<(&'static str, String)> {
        let mut pairs = Vec::new();
        let default = ToleranceLink::default();
        if self.tolerances != default.tolerances {
            if self.tolerances.is_empty() {
                pairs.push(("tol", NONE.to_string()));
            }
            for t in &self.tolerances {
                pairs.push(("tol", format!("{}:{}", t.key, width_text(t))));
            }
        }
        if self.spec_um != default.spec_um {
            pairs.push(("tspec", format_number(self.spec_um)));
        }
        pairs
    }
}

/// The spec as typed into its box \[µm\]: a number in (0, [`MAX_SPEC_UM`]].
pub fn parse_spec(text: &str) -> Result<f64, SpecError> {
    let t = text.trim();
    let v: f64 = t.parse().map_err(|_| SpecError::NotANumber {
        text: t.chars().take(40).collect(),
    })?;
    if !v.is_finite() {
        return Err(SpecError::NotANumber {
            text: t.chars().take(40).collect(),
        });
    }
    if v <= 0.0 {
        return Err(SpecError::NotPositive { value_um: v });
    }
    if v > MAX_SPEC_UM {
        return Err(SpecError::TooLarge { value_um: v });
    }
    Ok(v)
}

/// Why a spec is refused (the field is `spec`).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SpecError {
    /// Not a number.
    #[error("spec: `{text}` is not a number of µm")]
    NotANumber {
        /// The text (truncated).
        text: String,
    },
    /// ≤ 0.
    #[error("spec must be a positive gap spread (got {value_um} µm)")]
    NotPositive {
        /// The value \[µm\].
        value_um: f64,
    },
    /// Above [`MAX_SPEC_UM`].
    #[error("spec must be at most {MAX_SPEC_UM} µm (got {value_um} µm)")]
    TooLarge {
        /// The value \[µm\].
        value_um: f64,
    },
}

/// One `tol` value of a link: `KEY:HALF-WIDTH`.
fn parse_entry(text: &str) -> Result<Tolerance, LinkProblem> {
    let problem = |why: String| LinkProblem {
        key: "tol".into(),
        message: format!(
            "Link: `tol` = `{}`: {why}; ignored.",
            text.chars().take(40).collect::<String>()
        ),
    };
    let (key, width) = text
        .split_once(':')
        .ok_or_else(|| problem("expected KEY:HALF-WIDTH (e.g. `km:5%`)".into()))?;
    Tolerance::parse(&format!("{key}={width}")).map_err(|e| problem(e.to_string()))
}

/// What a link says about the tolerances (the defaults where it says nothing or
/// something wrong) and its problems.
pub(super) fn restore_tolerance(extras: &[(String, String)]) -> (ToleranceLink, Vec<LinkProblem>) {
    let mut problems = Vec::new();
    let mut link = ToleranceLink::default();
    let mut given: Option<Vec<Tolerance>> = None;
    let mut spec_seen = false;
    for (k, v) in extras {
        match k.as_str() {
            "tol" if v == NONE => {
                given.get_or_insert_with(Vec::new);
            }
            "tol" => match parse_entry(v) {
                Ok(t) => {
                    let list = given.get_or_insert_with(Vec::new);
                    if list.iter().any(|o| o.key == t.key) {
                        problems.push(LinkProblem::repeated(&format!("tol={}", t.key)));
                    } else {
                        list.push(t);
                    }
                }
                Err(p) => problems.push(p),
            },
            "tspec" if spec_seen => problems.push(LinkProblem::repeated("tspec")),
            "tspec" => {
                spec_seen = true;
                match parse_spec(v) {
                    Ok(s) => link.spec_um = s,
                    Err(e) => problems.push(LinkProblem {
                        key: "tspec".into(),
                        message: format!(
                            "Link: `tspec`: {e}; using {} µm.",
                            format_number(DEFAULT_SPEC_UM)
                        ),
                    }),
                }
            }
            // The other extras are read elsewhere.
            _ => continue,
        }
    }
    if let Some(list) = given {
        link.tolerances = Vec::new();
        for t in list {
            if params::key(t.key).is_some() {
                link.set(t.key, Some(t));
            }
        }
    }
    (link, problems)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn extras(q: &[(&str, &str)]) -> Vec<(String, String)> {
        q.iter()
            .map(|(k, v)| (k.to_string(), v.to_string()))
            .collect()
    }

    #[test]
    fn the_defaults_write_nothing_and_a_change_writes_every_tolerance() {
        assert!(ToleranceLink::default().query_pairs().is_empty());
        let mut l = ToleranceLink::default();
        l.set("km", Tolerance::parse("km=2%").ok());
        l.spec_um = 0.3;
        let pairs = l.query_pairs();
        assert_eq!(
            pairs,
            vec![
                ("tol", "km:2%".to_string()),
                ("tol", "xn:1".to_string()),
                ("tol", "dn:0.01".to_string()),
                ("tspec", "0.3".to_string()),
            ]
        );
        let back: Vec<(String, String)> = pairs
            .iter()
            .map(|(k, v)| (k.to_string(), v.clone()))
            .collect();
        let (restored, problems) = restore_tolerance(&back);
        assert!(problems.is_empty(), "{problems:?}");
        assert_eq!(restored, l);
    }

    #[test]
    fn no_tolerance_round_trips_as_none() {
        let l = ToleranceLink {
            tolerances: vec![],
            spec_um: DEFAULT_SPEC_UM,
        };
        assert_eq!(l.query_pairs(), vec![("tol", "none".to_string())]);
        let (back, problems) = restore_tolerance(&extras(&[("tol", "none")]));
        assert!(problems.is_empty());
        assert_eq!(back, l);
    }

    #[test]
    fn bad_link_entries_are_named_problems_and_keep_the_defaults() {
        let (l, problems) = restore_tolerance(&extras(&[
            ("tol", "km:-5%"),
            ("tol", "nope:1"),
            ("tol", "xn"),
            ("tspec", "0"),
            ("tspec", "1"),
        ]));
        assert_eq!(l, ToleranceLink::default());
        let keys: Vec<&str> = problems.iter().map(|p| p.key.as_str()).collect();
        assert_eq!(keys, ["tol", "tol", "tol", "tspec", "tspec"]);
        assert!(
            problems[0].message.contains("km"),
            "{}",
            problems[0].message
        );
        assert!(problems[1].message.contains("nope"));
    }

    #[test]
    fn a_spec_must_be_a_positive_number_up_to_the_limit() {
        assert_eq!(parse_spec(" 0.25 "), Ok(0.25));
        assert!(matches!(parse_spec("x"), Err(SpecError::NotANumber { .. })));
        assert!(matches!(
            parse_spec("NaN"),
            Err(SpecError::NotANumber { .. })
        ));
        assert!(matches!(
            parse_spec("-1"),
            Err(SpecError::NotPositive { .. })
        ));
        assert!(matches!(
            parse_spec("0"),
            Err(SpecError::NotPositive { .. })
        ));
        assert!(matches!(
            parse_spec("1000"),
            Err(SpecError::TooLarge { .. })
        ));
    }
}
