//! Classes of a traced characteristic in the design map.

use crate::error::SolveError;
use crate::steady::{SteadyCurve, Zone};
use serde::{Deserialize, Serialize};

/// What the valve does for one (k_m, x_n).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Class {
    /// The valve never regulates: it stays in by-pass, or saturates at once (`none`).
    #[serde(rename = "none")]
    Unregulated,
    /// A regulation zone with positive static stiffness throughout (`compensated`).
    #[serde(rename = "compensated")]
    Compensated,
    /// An S-bend: D of eq 24 changes sign, folds and negative stiffness exist
    /// (`overcompensated`).
    #[serde(rename = "overcompensated")]
    Overcompensated,
}

impl Class {
    /// All classes, in legend order.
    pub const ALL: [Class; 3] = [
        Class::Unregulated,
        Class::Compensated,
        Class::Overcompensated,
    ];

    /// The name used in CSV and JSON: `none`, `compensated`, `overcompensated`.
    pub fn as_str(self) -> &'static str {
        match self {
            Class::Unregulated => "none",
            Class::Compensated => "compensated",
            Class::Overcompensated => "overcompensated",
        }
    }
}

/// Why a cell is [`Class::Unregulated`].
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum NoneReason {
    /// The membrane never leaves x_bp on the traced curve (no point B).
    Bypass,
    /// Point B exists but the regulation zone is empty: C follows B at once.
    Saturates,
    /// The curve could not be resolved today ([`SolveError::Unresolved`]); the text
    /// says what was missing.
    Unresolved(String),
}

/// A class with the reason when it is `none`.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct Classified {
    /// The class.
    pub class: Class,
    /// Why it is `none` (`None` for the other classes).
    pub reason: Option<NoneReason>,
}

/// Classify a traced curve: `none` without a regulation zone (fewer than two points
/// from B on in [`Zone::Regulation`]), `overcompensated` if it has a fold or any point
/// past by-pass with D < 0 (the sign test of `tune::min_denominator`), else
/// `compensated`.
pub fn classify(curve: &SteadyCurve) -> Classified {
    let none = |reason| Classified {
        class: Class::Unregulated,
        reason: Some(reason),
    };
    if curve.b.is_none() && curve.points.iter().all(|p| p.zone == Zone::Bypass) {
        return none(NoneReason::Bypass);
    }
    let regulating = curve
        .points
        .iter()
        .filter(|p| p.zone == Zone::Regulation)
        .count();
    if regulating < 2 {
        return none(NoneReason::Saturates);
    }
    let bend = !curve.folds.is_empty()
        || curve
            .points
            .iter()
            .any(|p| p.zone != Zone::Bypass && p.denominator < 0.0);
    Classified {
        class: if bend {
            Class::Overcompensated
        } else {
            Class::Compensated
        },
        reason: None,
    }
}

/// Classify the outcome of a trace: a curve that could not be resolved is `none` with
/// that reason (one arm: when such curves resolve, it simply stops matching); any other
/// error is passed on.
pub fn classify_traced(traced: &Result<SteadyCurve, SolveError>) -> Result<Classified, SolveError> {
    match traced {
        Ok(curve) => Ok(classify(curve)),
        Err(SolveError::Unresolved { what }) => Ok(Classified {
            class: Class::Unregulated,
            reason: Some(NoneReason::Unresolved((*what).to_string())),
        }),
        Err(e) => Err(e.clone()),
    }
}
