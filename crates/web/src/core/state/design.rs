//! The design map's part of the shareable state: whether the map is shown
//! (`map=1`) and the design's load range and tolerance (`dlo`, `dhi` in N, `dtol` in
//! µm). A link with them shows the map and marks the load range on the load chart, as
//! the page that wrote it did; each bad entry is a named [`LinkProblem`].

use super::problem::{LinkProblem, MAX_FORCE_N};
use aeropad_model::query::format_number;

/// The query keys of this module.
pub const DESIGN_KEYS: &[&str] = &["map", "dlo", "dhi", "dtol"];

/// Largest design tolerance a link may give \[µm\] (the gap window is tens of µm).
pub const MAX_TOL_UM: f64 = 100.0;

/// A design load range and tolerance, display units (as the fields show them).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DesignLink {
    /// F_lo \[N\].
    pub lo_n: f64,
    /// F_hi \[N\].
    pub hi_n: f64,
    /// Tolerance on the gap spread \[µm\].
    pub tol_um: f64,
}

impl Default for DesignLink {
    /// The design panel's first values: 150–250 N, 0.2 µm.
    fn default() -> Self {
        DesignLink {
            lo_n: 150.0,
            hi_n: 250.0,
            tol_um: 0.2,
        }
    }
}

impl DesignLink {
    /// The load range to mark on the load chart \[N\] (`None` unless F_lo < F_hi).
    pub fn load_range(&self) -> Option<(f64, f64)> {
        (self.lo_n < self.hi_n).then_some((self.lo_n, self.hi_n))
    }

    /// Its query pairs, in key order.
    pub fn query_pairs(&self) -> [(&'static str, String); 3] {
        [
            ("dlo", format_number(self.lo_n)),
            ("dhi", format_number(self.hi_n)),
            ("dtol", format_number(self.tol_um)),
        ]
    }
}

/// What a link says about the map: shown, the design (if any key of it is given, the
/// others at their defaults) and the problems.
pub(super) fn restore_design(
    extras: &[(String, String)],
) -> (bool, Option<DesignLink>, Vec<LinkProblem>) {
    let mut problems = Vec::new();
    let mut shown = false;
    let mut design: Option<DesignLink> = None;
    let mut seen: Vec<&str> = Vec::new();
    for (k, v) in extras {
        let Some(&key) = DESIGN_KEYS.iter().find(|d| **d == k.as_str()) else {
            continue;
        };
        if seen.contains(&key) {
            problems.push(LinkProblem::repeated(key));
            continue;
        }
        seen.push(key);
        match (key, parse(key, v)) {
            ("map", Ok(on)) => shown = on != 0.0,
            (_, Ok(value)) => {
                let d = design.get_or_insert_with(DesignLink::default);
                match key {
                    "dlo" => d.lo_n = value,
                    "dhi" => d.hi_n = value,
                    _ => d.tol_um = value,
                }
            }
            (_, Err(p)) => problems.push(p),
        }
    }
    (shown, design, problems)
}

/// One value: `map` 0 or 1; `dlo`, `dhi` a force (|F| ≤ [`MAX_FORCE_N`]); `dtol` in
/// (0, [`MAX_TOL_UM`]] µm.
fn parse(key: &str, text: &str) -> Result<f64, LinkProblem> {
    let v = text.trim().parse::<f64>().ok().filter(|v| v.is_finite());
    let ok = match (key, v) {
        ("map", Some(v)) => v == 0.0 || v == 1.0,
        ("dtol", Some(v)) => v > 0.0 && v <= MAX_TOL_UM,
        (_, Some(v)) => v.abs() <= MAX_FORCE_N,
        (_, None) => false,
    };
    let wanted = match key {
        "map" => "0 or 1".to_string(),
        "dtol" => format!("a tolerance in (0, {}] µm", format_number(MAX_TOL_UM)),
        _ => format!("a force in −{0} … {0} N", format_number(MAX_FORCE_N)),
    };
    match (ok, v) {
        (true, Some(v)) => Ok(v),
        _ => Err(LinkProblem {
            key: key.into(),
            message: format!(
                "Link: `{key}` = `{}` is not {wanted}; ignored.",
                text.chars().take(40).collect::<String>()
            ),
        }),
    }
}
