//! The page's shareable state and its URL form: every non-default parameter in the
//! query string (keys and display units of [`aeropad_model::params::KEYS`], through
//! [`aeropad_model::query`]) plus the active preset (`?preset=fig7`).
//!
//! A preset in a link is the starting point and the listed parameters override it, so
//! the hand-written `?preset=fig11` is the figure and a link the page wrote restores exactly.

use aeropad_model::params::{self, Params};
use aeropad_model::presets::{self, Preset};
use aeropad_model::query::{encode_query, parse_query, percent_decode};
use aeropad_worker::protocol::{same_configuration, FamilyMember};

/// Non-parameter query keys this page understands.
pub const EXTRA_KEYS: &[&str] = &["preset"];

/// What the page shows: the parameters of the controls and the preset whose family is drawn.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct PageState {
    /// Parameters of the primary curve, SI.
    pub params: Params,
    /// Name of the preset whose family is drawn with it (one of [`presets::NAMES`]).
    pub preset: Option<&'static str>,
}

/// A problem found in a link: the key it is about and one line for the user.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct LinkProblem {
    /// The query key (a parameter key, `preset`, or the unknown key as written).
    pub key: String,
    /// The message, naming the key and saying what is used instead.
    pub message: String,
}

/// The state a query string restores, and what was wrong with it.
#[derive(Debug, Clone, PartialEq)]
pub struct Restored {
    /// The state to show (defaults where the link was wrong).
    pub state: PageState,
    /// One entry per problem, in query order.
    pub problems: Vec<LinkProblem>,
}

impl PageState {
    /// A preset's state.
    pub fn from_preset(p: &Preset) -> Self {
        PageState {
            params: p.params,
            preset: Some(p.name),
        }
    }

    /// The query string of this state (no leading `?`; empty for the defaults).
    pub fn to_query(&self) -> String {
        let extras: Vec<(&str, String)> = self
            .preset
            .map(|p| ("preset", p.to_string()))
            .into_iter()
            .collect();
        encode_query(&self.params, &extras)
    }

    /// The preset's family as worker requests (empty without a preset).
    pub fn family(&self) -> Vec<FamilyMember> {
        self.preset
            .and_then(presets::preset)
            .map(|p| {
                p.family
                    .into_iter()
                    .map(|m| FamilyMember {
                        label: m.label,
                        params: m.params,
                    })
                    .collect()
            })
            .unwrap_or_default()
    }

    /// Restore a state from a query string (with or without `?`). Never fails: every
    /// bad entry becomes a [`LinkProblem`] naming its key, and that key keeps its default.
    pub fn from_query(query: &str) -> Restored {
        let q = parse_query(query, EXTRA_KEYS);
        let mut problems: Vec<LinkProblem> = q
            .errors
            .iter()
            .map(|e| {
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
            })
            .collect();
        let mut preset = None;
        for (i, (_, name)) in q.extras.iter().filter(|(k, _)| k == "preset").enumerate() {
            if i > 0 {
                problems.push(LinkProblem {
                    key: "preset".into(),
                    message: "Link: `preset` is given more than once; using the first.".into(),
                });
                break;
            }
            match presets::preset(name) {
                Some(p) => preset = Some(p),
                None => problems.push(LinkProblem {
                    key: "preset".into(),
                    message: format!(
                        "Link: unknown preset `{}` (known: {}); ignored.",
                        name.chars().take(40).collect::<String>(),
                        presets::NAMES.join(", ")
                    ),
                }),
            }
        }
        let Some(preset) = preset else {
            return Restored {
                state: PageState {
                    params: q.params,
                    preset: None,
                },
                problems,
            };
        };
        // Start from the preset; copy every key the link gave validly.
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
        Restored {
            state: PageState {
                params: p,
                preset: Some(preset.name),
            },
            problems,
        }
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
mod tests {
    use super::*;

    #[test]
    fn defaults_have_an_empty_query() {
        assert_eq!(PageState::default().to_query(), "");
        let r = PageState::from_query("");
        assert_eq!(r.state, PageState::default());
        assert!(r.problems.is_empty());
    }

    #[test]
    fn every_preset_round_trips() {
        for name in presets::NAMES {
            let s = PageState::from_preset(&presets::preset(name).unwrap());
            let q = s.to_query();
            assert!(q.contains(&format!("preset={name}")), "{q}");
            let r = PageState::from_query(&format!("?{q}"));
            assert!(r.problems.is_empty(), "{name}: {:?}", r.problems);
            assert_eq!(r.state, s, "{name}: {q}");
        }
    }

    #[test]
    fn a_bare_preset_link_is_the_figure() {
        let r = PageState::from_query("preset=fig11");
        let fig = presets::preset("fig11").unwrap();
        assert_eq!(r.state.params, fig.params);
        assert_eq!(r.state.family().len(), fig.family.len());
    }

    #[test]
    fn link_parameters_override_the_preset() {
        let r = PageState::from_query("preset=fig7&km=250000&xn=bad");
        assert_eq!(r.state.params.km, 250_000.0);
        assert_eq!(
            r.state.params.xn,
            presets::preset("fig7").unwrap().params.xn,
            "bad xn keeps the preset's"
        );
        assert_eq!(r.problems.len(), 1);
        assert_eq!(r.problems[0].key, "xn");
    }

    #[test]
    fn bad_values_and_keys_are_named_and_use_defaults() {
        let r = PageState::from_query("?km=abc&bogus=1&xn=-25");
        assert_eq!(r.state.params.km, Params::default().km);
        assert!((r.state.params.xn + 25e-6).abs() < 1e-18);
        let keys: Vec<&str> = r.problems.iter().map(|p| p.key.as_str()).collect();
        assert_eq!(keys, ["km", "bogus"]);
        assert!(
            r.problems[0].message.contains("`km`"),
            "{}",
            r.problems[0].message
        );
        assert!(
            r.problems[0].message.contains("default 180000 N/m"),
            "{}",
            r.problems[0].message
        );
        assert!(r.problems[1].message.contains("bogus"));
        assert!(r.problems[1].message.ends_with("ignored."));
    }

    #[test]
    fn unknown_and_repeated_presets_are_named() {
        let r = PageState::from_query("preset=fig99");
        assert_eq!(r.state, PageState::default());
        assert_eq!(r.problems[0].key, "preset");
        assert!(r.problems[0].message.contains("fig99"));
        let r = PageState::from_query("preset=fig7&preset=fig10");
        assert_eq!(r.state.preset, Some("fig7"));
        assert_eq!(r.problems.len(), 1);
    }

    #[test]
    fn script_in_a_value_is_only_text() {
        let r = PageState::from_query("km=%3Cscript%3Ealert(1)%3C/script%3E");
        assert_eq!(r.state, PageState::default());
        assert_eq!(r.problems[0].key, "km");
    }
}
