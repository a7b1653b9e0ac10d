//! The lesson format (one JSON file per lesson in `lessons/`, documented for teachers in
//! `lessons/README.md`): a lesson is a name, a title, a summary and 4–8 steps; a step
//! sets the whole state of the app, names the element to highlight and says two or
//! three sentences whose numbers come from the model. The types are in
//! [`crate::schema`] (a missing `Option` field is `None`); the app reads lessons, never
//! writes them (their `Serialize` serves the build script).

use crate::error::StepError;
pub use crate::schema::{Expect, Lesson, Panel, Play, Question, Step, StepState, Tune};
use crate::template::Template;
use aeropad_model::params::{self, Params};
use aeropad_model::presets;

/// Fewest steps a lesson has.
pub const MIN_STEPS: usize = 4;
/// Most steps a lesson has.
pub const MAX_STEPS: usize = 8;
/// Longest lesson name.
pub const MAX_NAME_LEN: usize = 40;
/// The lab's run when a step gives none \[ms\] (the page's default run).
pub const DEFAULT_RUN_MS: f64 = 60.0;
/// The lab's step when neither the step nor its preset gives one \[N\] (as the page).
pub const DEFAULT_STEP_N: f64 = -20.0;

impl StepState {
    /// The parameters before tuning: preset (or defaults), then the overrides, each
    /// checked by its key ([`params::Key::check`]), then the cross-field rules.
    pub fn base_params(&self) -> Result<Params, StepError> {
        let mut p = match &self.preset {
            Some(name) => {
                presets::preset(name)
                    .ok_or_else(|| StepError::UnknownPreset {
                        preset: name.clone(),
                        known: presets::NAMES.join(", "),
                    })?
                    .params
            }
            None => Params::default(),
        };
        for (key, &value) in &self.params {
            let k = params::key(key).ok_or_else(|| StepError::UnknownKey {
                key: key.clone(),
                known: params::known_keys(),
            })?;
            p.set_display(k, value).map_err(StepError::Param)?;
        }
        p.validate().map_err(StepError::Param)?;
        Ok(p)
    }

    /// The lab's step in force \[N\]: the state's, else the preset's, else −20 N.
    pub fn step(&self) -> f64 {
        self.step_n
            .or_else(|| {
                self.preset
                    .as_deref()
                    .and_then(presets::preset)
                    .and_then(|p| p.step_n)
            })
            .unwrap_or(DEFAULT_STEP_N)
    }

    /// The lab's run \[s\].
    pub fn run_s(&self) -> f64 {
        self.run_ms.unwrap_or(DEFAULT_RUN_MS) * 1e-3
    }

    /// Check the numbers that are not parameters (finite, a run of 1 ms … 1 s).
    pub fn check_numbers(&self) -> Result<(), StepError> {
        let finite = |field: &'static str, v: Option<f64>| match v {
            Some(v) if !v.is_finite() => Err(StepError::Field {
                field,
                rule: "must be finite",
            }),
            _ => Ok(()),
        };
        finite("load_n", self.load_n)?;
        finite("step_n", self.step_n)?;
        finite("run_ms", self.run_ms)?;
        if let Some(r) = self.run_ms {
            if !(1.0..=1000.0).contains(&r) {
                return Err(StepError::Field {
                    field: "run_ms",
                    rule: "must lie in 1 … 1000 ms",
                });
            }
        }
        Ok(())
    }
}

/// Whether `name` is a valid lesson name (1–40 of `a-z`, `0-9`, `-`, not starting with `-`).
pub fn valid_name(name: &str) -> bool {
    !name.is_empty()
        && name.len() <= MAX_NAME_LEN
        && !name.starts_with('-')
        && name
            .bytes()
            .all(|b| b.is_ascii_lowercase() || b.is_ascii_digit() || b == b'-')
}

/// Whether `id` can be an element id the page looks up (letters, digits, `-`, `_`;
/// starting with a letter): a plain `getElementById` argument, no selector syntax.
pub fn valid_target(id: &str) -> bool {
    id.bytes().next().is_some_and(|b| b.is_ascii_alphabetic())
        && id.len() <= 64
        && id
            .bytes()
            .all(|b| b.is_ascii_alphanumeric() || b == b'-' || b == b'_')
}

/// The templates of a step, parsed: (field name, template).
pub fn step_templates(step: &Step) -> Result<Vec<(&'static str, Template)>, StepError> {
    let parse = |field: &'static str, text: &str| {
        Template::parse(text)
            .map(|t| (field, t))
            .map_err(|source| StepError::Template { field, source })
    };
    let mut out = vec![parse("text", &step.text)?];
    if let Some(q) = &step.question {
        out.push(parse("question.ask", &q.ask)?);
        out.push(parse("question.answer", &q.answer)?);
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_and_targets() {
        assert!(valid_name("why-a-valve"));
        for bad in ["", "-x", "Why", "a b", "x/y", &"a".repeat(41)] {
            assert!(!valid_name(bad), "{bad}");
        }
        assert!(valid_target("chart-load") && valid_target("find-infinite"));
        for bad in ["", "1x", "#km", "a b", "x\"y", "a.b"] {
            assert!(!valid_target(bad), "{bad}");
        }
    }

    #[test]
    fn state_overrides_the_preset_by_key_in_display_units() {
        let s: StepState =
            serde_json::from_str(r#"{"preset":"fig10","params":{"km":150000,"mass":0.8}}"#)
                .unwrap();
        let p = s.base_params().unwrap();
        assert_eq!((p.km, p.xn, p.mass), (150_000.0, -25e-6, 0.8));
        // fig11's own step, else −20 N.
        let s: StepState = serde_json::from_str(r#"{"preset":"fig11"}"#).unwrap();
        assert_eq!(s.step(), -20.0);
        assert_eq!(StepState::default().run_s(), 0.06);
    }

    #[test]
    fn bad_states_name_the_key() {
        let bad = |json: &str| {
            serde_json::from_str::<StepState>(json)
                .unwrap()
                .base_params()
                .unwrap_err()
        };
        assert!(matches!(bad(r#"{"params":{"km":-5}}"#),
            StepError::Param(e) if e.key() == "km"));
        assert!(matches!(bad(r#"{"params":{"kmm":5}}"#),
            StepError::UnknownKey { key, .. } if key == "kmm"));
        assert!(matches!(bad(r#"{"preset":"fig99"}"#),
            StepError::UnknownPreset { preset, .. } if preset == "fig99"));
        assert!(matches!(bad(r#"{"params":{"sup_a":70}}"#),
            StepError::Param(e) if e.key() == "sup_a"));
        // A typo in a field name is refused, not ignored.
        assert!(serde_json::from_str::<StepState>(r#"{"laod_n":3}"#).is_err());
        let s = StepState {
            run_ms: Some(5000.0),
            ..StepState::default()
        };
        assert!(matches!(
            s.check_numbers(),
            Err(StepError::Field {
                field: "run_ms",
                ..
            })
        ));
    }
}
