//! The page's shareable state and its URL form: every non-default parameter in the
//! query string (keys and display units of [`aeropad_model::params::KEYS`], through
//! [`aeropad_model::query`]) plus the active preset (`?preset=fig7`), the lab's
//! operating load and step (`load=120&step=-20`, N) and the pinned configurations
//! (`pin=<percent-encoded query of the pin>`, repeated, at most [`MAX_PINS`]), and the
//! design map's view (`map=1`, `dlo`, `dhi`, `dtol`: [`DesignLink`]) and the
//! Tolerances panel's half-widths and spec (`tol`, `tspec`: [`ToleranceLink`]).
//!
//! A preset in a link is the starting point and the listed parameters override it, so
//! the hand-written `?preset=fig11` is the figure and a link the page wrote restores exactly.
//! A hostile link yields at most [`MAX_LISTED`] named problems plus a count of the rest.
//!
//! [`check_field`] is the rule of the number fields: exactly the key table's
//! `min..=max` (the same [`Key::check`] the URL codec and the CLI use).

use crate::core::fmt::{sig, MAX_DIGITS};
use aeropad_model::film2d::Film;
use aeropad_model::params::{self, Key, ParamError, Params};
use aeropad_model::presets::{self, Preset};
use aeropad_model::query::{
    encode_query, format_number, parse_query, percent_decode, MAX_ERRORS, MAX_VALUE_LEN,
};
use aeropad_worker::protocol::{same_configuration, FamilyMember};

mod design;
pub mod problem;
pub mod tolerance;
pub use design::{DesignLink, DESIGN_KEYS};
pub use problem::{LinkProblem, MAX_FORCE_N};
pub use tolerance::{ToleranceLink, TOLERANCE_KEYS};

/// Non-parameter query keys this page understands.
pub const EXTRA_KEYS: &[&str] = &[
    "preset", "load", "step", "pin", "embed", "map", "dlo", "dhi", "dtol", "film", "tol", "tspec",
];

/// Most link problems listed one by one (the rest are counted in [`Restored::unlisted`]).
pub const MAX_LISTED: usize = MAX_ERRORS;

/// Most pinned configurations.
pub const MAX_PINS: usize = 5;

/// The lab's load step when neither the link nor the preset gives one \[N\].
pub const DEFAULT_STEP_N: f64 = -20.0;

/// Palette index of the pin in slot `i` (fixed per slot: a pin keeps its colour).
pub fn pin_color(slot: usize) -> usize {
    2 + slot
}

/// A pinned configuration, drawn with the current one for comparison.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pin {
    /// Its parameters, SI.
    pub params: Params,
    /// Its palette index ([`pin_color`] of the slot it was pinned in).
    pub color: usize,
}

impl Pin {
    /// What differs from the defaults, e.g. `k_m 250000, x_n −25` (`defaults` if nothing).
    pub fn label(&self) -> String {
        let diffs: Vec<String> = self
            .params
            .non_defaults()
            .into_iter()
            .map(|(k, v)| format!("{} {}", k.symbol, sig(v, MAX_DIGITS)))
            .collect();
        if diffs.is_empty() {
            "defaults".into()
        } else {
            diffs.join(", ")
        }
    }
}

/// What the page shows: the parameters of the controls, the preset whose family is
/// drawn, the lab's operating load and step, and the pins.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct PageState {
    /// Parameters of the primary curve, SI.
    pub params: Params,
    /// Name of the preset whose family is drawn with it (one of [`presets::NAMES`]).
    pub preset: Option<&'static str>,
    /// Operating load \[N\] (`None`: the middle of the curve's load span).
    pub load_n: Option<f64>,
    /// Load step of the lab \[N\] (`None`: the preset's, else [`DEFAULT_STEP_N`]).
    pub step_n: Option<f64>,
    /// Pinned configurations, in pinning order (at most [`MAX_PINS`]).
    pub pins: Vec<Pin>,
    /// The design map is shown (`map=1`).
    pub map: bool,
    /// The design's load range and tolerance (`dlo`, `dhi`, `dtol`), once chosen.
    pub design: Option<DesignLink>,
    /// The film model of the steady curves (URL `film`).
    pub film: Film,
    /// The Tolerances panel's half-widths and spec (`tol`, `tspec`).
    pub tolerance: ToleranceLink,
}

/// The state a query string restores, and what was wrong with it.
#[derive(Debug, Clone, PartialEq)]
pub struct Restored {
    /// The state to show (defaults where the link was wrong).
    pub state: PageState,
    /// One entry per problem, in query order (at most [`MAX_LISTED`]).
    pub problems: Vec<LinkProblem>,
    /// How many further problems the link has that are not in `problems`.
    pub unlisted: usize,
}

impl PageState {
    /// A preset's family belongs to its exact parameters: forget the preset once the
    /// parameters no longer match it.
    pub fn clear_stale_preset(&mut self) {
        if self
            .preset
            .and_then(presets::preset)
            .is_some_and(|p| !same_configuration(&p.params, &self.params))
        {
            self.preset = None;
        }
    }

    /// A preset's state.
    pub fn from_preset(p: &Preset) -> Self {
        PageState {
            params: p.params,
            preset: Some(p.name),
            ..PageState::default()
        }
    }

    /// The step in force \[N\]: the state's, else the preset's, else [`DEFAULT_STEP_N`].
    pub fn step(&self) -> f64 {
        self.step_n
            .or_else(|| self.preset.and_then(presets::preset).and_then(|p| p.step_n))
            .unwrap_or(DEFAULT_STEP_N)
    }

    /// Pin the current parameters (false: [`MAX_PINS`] reached, or already pinned).
    /// The pin takes the lowest free colour slot.
    pub fn pin(&mut self) -> bool {
        if self.pins.len() >= MAX_PINS
            || self
                .pins
                .iter()
                .any(|p| same_configuration(&p.params, &self.params))
        {
            return false;
        }
        let slot = (0..MAX_PINS)
            .find(|i| self.pins.iter().all(|p| p.color != pin_color(*i)))
            .unwrap_or(0);
        self.pins.push(Pin {
            params: self.params,
            color: pin_color(slot),
        });
        true
    }

    /// The query string of this state (no leading `?`; empty for the defaults).
    pub fn to_query(&self) -> String {
        let mut extras: Vec<(&str, String)> = self
            .preset
            .map(|p| ("preset", p.to_string()))
            .into_iter()
            .collect();
        if let Some(l) = self.load_n {
            extras.push(("load", format_number(l)));
        }
        if let Some(s) = self.step_n {
            extras.push(("step", format_number(s)));
        }
        if self.film != Film::Lumped {
            extras.push(("film", self.film.as_str().to_string()));
        }
        // Each pin's own query, percent-encoded by encode_query as a value.
        for p in &self.pins {
            extras.push(("pin", encode_query(&p.params, &[])));
        }
        if self.map {
            extras.push(("map", "1".into()));
        }
        if let Some(d) = &self.design {
            extras.extend(d.query_pairs());
        }
        extras.extend(self.tolerance.query_pairs());
        encode_query(&self.params, &extras)
    }

    /// The pins as worker family members (labelled `pin: …`).
    pub fn pin_members(&self) -> Vec<FamilyMember> {
        self.pins
            .iter()
            .map(|p| FamilyMember {
                label: format!("pin: {}", p.label()),
                params: p.params,
            })
            .collect()
    }

    /// The preset's family as worker requests (empty without a preset).
    pub fn family(&self) -> Vec<FamilyMember> {
        self.preset
            .and_then(presets::preset)
            .map(|p| p.family.into_iter().map(FamilyMember::from).collect())
            .unwrap_or_default()
    }

    /// Restore a state from a query string (with or without `?`). Never fails: every
    /// bad entry becomes a [`LinkProblem`] naming its key, and that key keeps its default.
    /// Linear in the length of the query.
    pub fn from_query(query: &str) -> Restored {
        let (state, mut problems, codec_listed, codec_total) = Self::restore(query);
        // The codec lists at most MAX_ERRORS problems and counts them all.
        let codec_unlisted = codec_total.saturating_sub(codec_listed);
        let cut = problems.len().saturating_sub(MAX_LISTED);
        problems.truncate(MAX_LISTED);
        Restored {
            state,
            problems,
            unlisted: codec_unlisted + cut,
        }
    }

    /// The state, its problems, how many of them came from the codec (listed) and how
    /// many problems the codec found in all.
    fn restore(query: &str) -> (PageState, Vec<LinkProblem>, usize, usize) {
        let q = parse_query(query, EXTRA_KEYS);
        let codec_listed = q.errors.len();
        let codec_total = q.total_errors;
        let (load_n, step_n, pins, lab_problems) = restore_lab(&q.extras);
        let mut problems: Vec<LinkProblem> = q.errors.iter().map(codec_problem).collect();
        let preset = restore_preset(&q.extras, &mut problems);
        problems.extend(lab_problems);
        let (map, design, design_problems) = design::restore_design(&q.extras);
        problems.extend(design_problems);
        let film = crate::core::film::choice::restore_film(&q.extras, &mut problems);
        let (tolerance, tolerance_problems) = tolerance::restore_tolerance(&q.extras);
        problems.extend(tolerance_problems);
        let (params, preset) = match preset {
            Some(preset) => (
                preset_params(query, &q, &preset, &mut problems),
                Some(preset.name),
            ),
            None => (q.params, None),
        };
        let state = PageState {
            params,
            preset,
            load_n,
            step_n,
            pins,
            map,
            design,
            film,
            tolerance,
        };
        (state, problems, codec_listed, codec_total)
    }
}

/// The link's preset: the first `preset` entry, if it names one (a repeated or unknown
/// one is a problem).
fn restore_preset(extras: &[(String, String)], problems: &mut Vec<LinkProblem>) -> Option<Preset> {
    let mut names = extras.iter().filter(|(k, _)| k == "preset").map(|(_, v)| v);
    let name = names.next()?;
    let preset = presets::preset(name);
    if preset.is_none() {
        let known = presets::NAMES.join(", ");
        problems.push(LinkProblem::unknown(
            "preset", "preset", name, &known, "ignored",
        ));
    }
    if names.next().is_some() {
        problems.push(LinkProblem::repeated("preset"));
    }
    preset
}

/// The parameters of a link that names `preset`: the preset's, with every key the link
/// gave validly copied over (a combination that does not validate keeps the preset).
fn preset_params(
    query: &str,
    q: &aeropad_model::query::Query,
    preset: &Preset,
    problems: &mut Vec<LinkProblem>,
) -> Params {
    let bad: Vec<&str> = q.errors.iter().map(|e| e.key()).collect();
    let mut p = preset.params;
    for k in explicit_keys(query) {
        if !bad.contains(&k.key) {
            (k.set)(&mut p, (k.get)(&q.params));
        }
    }
    if same_configuration(&p, &preset.params) {
        // The link names the preset's own values: use them bit for bit.
        p = preset.params;
    } else if let Err(e) = p.validate() {
        problems.push(LinkProblem {
            key: e.key().to_string(),
            message: format!("Link: {e}; using the preset {} as it is.", preset.name),
        });
        p = preset.params;
    }
    p
}

/// A problem the query codec found, with what the page does instead.
fn codec_problem(e: &ParamError) -> LinkProblem {
    let fallback = match params::key(e.key()) {
        Some(k) => format!(
            "using the default {}{}",
            aeropad_model::query::format_number(k.default_display()),
            unit_suffix(k.unit)
        ),
        None => "ignored".to_string(),
    };
    LinkProblem {
        key: e.key().to_string(),
        message: format!("Link: {e}; {fallback}."),
    }
}

/// A force extra (`load`, `step`) of a link: a finite number with |v| ≤ [`MAX_FORCE_N`].
fn force_extra(key: &str, text: &str) -> Result<f64, LinkProblem> {
    let shown: String = text.chars().take(40).collect();
    match text.trim().parse::<f64>() {
        Ok(v) if v.is_finite() && v.abs() <= MAX_FORCE_N && !text.trim().is_empty() => Ok(v),
        _ => Err(LinkProblem {
            key: key.to_string(),
            message: format!(
                "Link: `{key}` = `{shown}` is not a force in −{} … {} N; ignored.",
                format_number(MAX_FORCE_N),
                format_number(MAX_FORCE_N)
            ),
        }),
    }
}

type LabExtras = (Option<f64>, Option<f64>, Vec<Pin>, Vec<LinkProblem>);

/// The lab's extras of a link: operating load, step and pins, each bad one a named problem.
fn restore_lab(extras: &[(String, String)]) -> LabExtras {
    let mut problems = Vec::new();
    let mut load_n = None;
    let mut step_n = None;
    let mut state = PageState::default();
    let mut pin_no = 0usize;
    for (k, v) in extras {
        match k.as_str() {
            "load" | "step" => {
                let slot = if k == "load" {
                    &mut load_n
                } else {
                    &mut step_n
                };
                if slot.is_some() {
                    problems.push(LinkProblem::repeated(k));
                    continue;
                }
                match force_extra(k, v) {
                    Ok(f) => *slot = Some(f),
                    Err(p) => problems.push(p),
                }
            }
            "pin" => {
                pin_no += 1;
                if state.pins.len() >= MAX_PINS {
                    if state.pins.len() == MAX_PINS && pin_no == MAX_PINS + 1 {
                        problems.push(LinkProblem {
                            key: "pin".into(),
                            message: format!(
                                "Link: more than {MAX_PINS} pins; only the first {MAX_PINS} are kept."
                            ),
                        });
                    }
                    continue;
                }
                if v.len() > 16 * MAX_VALUE_LEN {
                    continue;
                }
                let q = parse_query(v, &[]);
                if let Some(e) = q.errors.first() {
                    let more = q.total_errors.saturating_sub(1);
                    let more = if more > 0 {
                        format!(" (and {more} more)")
                    } else {
                        String::new()
                    };
                    problems.push(LinkProblem {
                        key: "pin".into(),
                        message: format!("Link: pin {pin_no}: {e}{more}; this pin is ignored."),
                    });
                    continue;
                }
                state.params = q.params;
                state.pin();
            }
            // The other extras (preset, embed, the map's, film) are read elsewhere.
            _ => continue,
        }
    }
    (load_n, step_n, state.pins, problems)
}

/// The rule of a number field: `text` must be a plain number inside the key's allowed
/// range `min..=max` (display units, [`Key::check`]). `Err` is the message to show at
/// the field: it names the key and always the allowed range.
pub fn check_field(key: &Key, text: &str) -> Result<f64, String> {
    let range = format!(
        "{} … {}{}",
        format_number(key.min),
        format_number(key.max),
        unit_suffix(key.unit)
    );
    if text.trim().is_empty() {
        return Err(format!("`{}`: enter a number in {range}.", key.key));
    }
    match key.parse(text).and_then(|v| key.check(v).map(|()| v)) {
        Ok(v) => Ok(v),
        // This message already states the range.
        Err(e @ ParamError::OutOfRange { .. }) => Err(format!("{e}.")),
        Err(e) => Err(format!("{e}; allowed: {range}.")),
    }
}

/// The table keys a query string mentions, in order, without repeats.
fn explicit_keys(query: &str) -> Vec<&'static params::Key> {
    let mut out: Vec<&'static params::Key> = Vec::new();
    for pair in query.strip_prefix('?').unwrap_or(query).split('&') {
        let raw = pair.split_once('=').map_or(pair, |(k, _)| k);
        if let Some(k) = params::key(&percent_decode(raw)) {
            if !out.iter().any(|o| o.key == k.key) {
                out.push(k);
            }
        }
    }
    out
}

/// `" N/m"`, or nothing for a unitless key.
pub fn unit_suffix(unit: &str) -> String {
    if unit.is_empty() {
        String::new()
    } else {
        format!(" {unit}")
    }
}

#[cfg(test)]
mod tests;
