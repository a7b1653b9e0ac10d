//! The page's shareable state and its URL form: every non-default parameter in the
//! query string (keys and display units of [`aeropad_model::params::KEYS`], through
//! [`aeropad_model::query`]) plus the active preset (`?preset=fig7`).
//!
//! A preset in a link is the starting point and the listed parameters override it, so
//! the hand-written `?preset=fig11` is the figure and a link the page wrote restores exactly.
//! A hostile link yields at most [`MAX_LISTED`] named problems plus a count of the rest.
//!
//! [`check_field`] is the rule of the number fields: exactly the key table's
//! `min..=max` (the same [`Key::check`] the URL codec and the CLI use).

use aeropad_model::params::{self, Key, ParamError, Params};
use aeropad_model::presets::{self, Preset};
use aeropad_model::query::{encode_query, format_number, parse_query, percent_decode, MAX_ERRORS};
use aeropad_worker::protocol::{same_configuration, FamilyMember};

/// Non-parameter query keys this page understands.
pub const EXTRA_KEYS: &[&str] = &["preset"];

/// Most link problems listed one by one (the rest are counted in [`Restored::unlisted`]).
pub const MAX_LISTED: usize = MAX_ERRORS;

/// Longest raw value the URL codec parses (`aeropad_model::query`'s private
/// `MAX_VALUE_LEN`; the test `tally_agrees_with_the_codec` keeps the two in step).
const CODEC_MAX_VALUE_LEN: usize = 256;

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
    /// One entry per problem, in query order (at most [`MAX_LISTED`]).
    pub problems: Vec<LinkProblem>,
    /// How many further problems the link has that are not in `problems`.
    pub unlisted: usize,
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
    /// Linear in the length of the query.
    pub fn from_query(query: &str) -> Restored {
        let (state, mut problems, codec_listed) = Self::restore(query);
        // The codec lists at most MAX_ERRORS problems; count the rest when it was cut.
        let codec_unlisted = if codec_listed >= MAX_ERRORS {
            count_entry_problems(query).saturating_sub(codec_listed)
        } else {
            0
        };
        let cut = problems.len().saturating_sub(MAX_LISTED);
        problems.truncate(MAX_LISTED);
        Restored {
            state,
            problems,
            unlisted: codec_unlisted + cut,
        }
    }

    /// The state, its problems, and how many of them came from the codec.
    fn restore(query: &str) -> (PageState, Vec<LinkProblem>, usize) {
        let q = parse_query(query, EXTRA_KEYS);
        let codec_listed = q.errors.len();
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
            let state = PageState {
                params: q.params,
                preset: None,
            };
            return (state, problems, codec_listed);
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
        let state = PageState {
            params: p,
            preset: Some(preset.name),
        };
        (state, problems, codec_listed)
    }
}

/// How many entries of `query` the codec rejects on their own: unknown keys, bad or
/// out-of-range values, and each repeated key once (cross-field rules not included).
/// The same rules as [`parse_query`], without its cap of [`MAX_ERRORS`].
fn count_entry_problems(query: &str) -> usize {
    let query = query.strip_prefix('?').unwrap_or(query);
    let mut count = 0;
    let mut seen: Vec<&'static str> = Vec::new();
    let mut repeated: Vec<&'static str> = Vec::new();
    for pair in query.split('&').filter(|s| !s.is_empty()) {
        let (raw_key, raw_value) = pair.split_once('=').unwrap_or((pair, ""));
        let key = percent_decode(raw_key);
        if EXTRA_KEYS.contains(&key.as_str()) {
            continue;
        }
        let Some(k) = params::key(&key) else {
            count += 1;
            continue;
        };
        if seen.contains(&k.key) {
            if !repeated.contains(&k.key) {
                repeated.push(k.key);
                count += 1;
            }
            continue;
        }
        seen.push(k.key);
        let bad = raw_value.len() > CODEC_MAX_VALUE_LEN
            || k.parse(&percent_decode(raw_value))
                .and_then(|v| k.check(v))
                .is_err();
        if bad {
            count += 1;
        }
    }
    count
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
    fn fields_accept_exactly_the_allowed_range() {
        for k in params::KEYS {
            let ok = |v: f64| check_field(k, &format_number(v));
            assert_eq!(ok(k.min), Ok(k.min), "{}", k.key);
            assert_eq!(ok(k.max), Ok(k.max), "{}", k.key);
            for bad in [k.min - k.min.abs().max(1.0), k.max + k.max.abs().max(1.0)] {
                let msg = ok(bad).expect_err(k.key);
                assert!(msg.contains(&format!("`{}`", k.key)), "{msg}");
                assert!(
                    msg.contains(&format!(
                        "{} … {}",
                        format_number(k.min),
                        format_number(k.max)
                    )),
                    "{msg}"
                );
            }
        }
        let km = params::key("km").unwrap();
        assert_eq!(
            check_field(km, "5").unwrap_err(),
            "`km` = 5 N/m is outside the allowed range 10000 … 10000000 N/m."
        );
        for text in ["", "  ", "abc", "1e400", "NaN", "0x10", "Infinity", "1,5"] {
            let msg = check_field(km, text).unwrap_err();
            assert!(msg.starts_with("`km`"), "{text:?}: {msg}");
            assert!(msg.contains("10000 … 10000000 N/m"), "{text:?}: {msg}");
        }
        let n = params::key("n").unwrap();
        assert!(check_field(n, "2.5").unwrap_err().contains("whole number"));
        assert_eq!(check_field(n, "4"), Ok(4.0));
        assert_eq!(check_field(params::key("xn").unwrap(), "-0"), Ok(0.0));
    }

    #[test]
    fn tally_agrees_with_the_codec() {
        let long_ok = format!("{}250000", "%20".repeat(100));
        let cases = [
            "",
            "km=abc&bogus=1&xn=-25",
            "km=1e400&xn=NaN&ps=0x10&pa=Infinity&dn=&dm",
            "xn=1&xn=2&xn=3&km=1&km=2",
            "%=1&%zz=2&%E0%A4%A=3&km=%",
            "km=-0&xn=-0&preset=fig7&preset=nope",
            "<img src=x onerror=alert(1)>=1&km=<script>alert(1)</script>",
            // Decodes to a valid number, but the raw text is over the codec's length limit.
            &format!("km={long_ok}"),
            &format!("km={}", "9".repeat(300)),
        ];
        for q in cases {
            let codec = parse_query(q, EXTRA_KEYS);
            let cross = codec
                .errors
                .iter()
                .filter(|e| matches!(e, ParamError::Inconsistent { .. }))
                .count();
            assert!(codec.errors.len() < MAX_ERRORS, "{q}");
            assert_eq!(
                count_entry_problems(q) + cross,
                codec.errors.len(),
                "{q}: {:?}",
                codec.errors
            );
        }
    }

    #[test]
    fn a_hostile_link_lists_a_bounded_number_of_problems() {
        let many = (0..5_000)
            .map(|i| format!("k{i}=1"))
            .collect::<Vec<_>>()
            .join("&");
        let r = PageState::from_query(&many);
        assert_eq!(r.problems.len(), MAX_LISTED);
        assert_eq!(r.unlisted, 5_000 - MAX_LISTED);
        assert_eq!(r.state, PageState::default());
        // 100 kB of garbage, every kind at once: bounded and quick, defaults kept.
        let unit = "km=1e400&xn=NaN&%zz=%&xn=0x10&<b>=<i>&ps=&";
        let huge = unit.repeat(100_000 / unit.len() + 1);
        assert!(huge.len() > 100_000);
        let t0 = std::time::Instant::now();
        let r = PageState::from_query(&huge);
        assert!(t0.elapsed().as_secs_f64() < 1.0, "{:?}", t0.elapsed());
        assert!(r.problems.len() <= MAX_LISTED);
        assert!(r.unlisted > 2_000, "{}", r.unlisted);
        assert_eq!(r.state, PageState::default());
        // Small links list every problem.
        assert_eq!(PageState::from_query("a=1&b=2").unlisted, 0);
    }

    #[test]
    fn script_in_a_value_is_only_text() {
        let r = PageState::from_query("km=%3Cscript%3Ealert(1)%3C/script%3E");
        assert_eq!(r.state, PageState::default());
        assert_eq!(r.problems[0].key, "km");
    }
}
