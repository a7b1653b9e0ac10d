//! The page's shareable state and its URL form: every non-default parameter in the
//! query string (keys and display units of [`aeropad_model::params::KEYS`], through
//! [`aeropad_model::query`]) plus the active preset (`?preset=fig7`), the lab's
//! operating load and step (`load=120&step=-20`, N) and the pinned configurations
//! (`pin=<percent-encoded query of the pin>`, repeated, at most [`MAX_PINS`]).
//!
//! A preset in a link is the starting point and the listed parameters override it, so
//! the hand-written `?preset=fig11` is the figure and a link the page wrote restores exactly.
//! A hostile link yields at most [`MAX_LISTED`] named problems plus a count of the rest.
//!
//! [`check_field`] is the rule of the number fields: exactly the key table's
//! `min..=max` (the same [`Key::check`] the URL codec and the CLI use).

use aeropad_model::params::{self, Key, ParamError, Params};
use aeropad_model::presets::{self, Preset};
use aeropad_model::query::{
    encode_query, format_number, parse_query, percent_decode, MAX_ERRORS, MAX_VALUE_LEN,
};
use aeropad_worker::protocol::{same_configuration, FamilyMember};

/// Non-parameter query keys this page understands.
pub const EXTRA_KEYS: &[&str] = &["preset", "load", "step", "pin"];

/// Most link problems listed one by one (the rest are counted in [`Restored::unlisted`]).
pub const MAX_LISTED: usize = MAX_ERRORS;

/// Most pinned configurations.
pub const MAX_PINS: usize = 5;

/// The lab's load step when neither the link nor the preset gives one \[N\].
pub const DEFAULT_STEP_N: f64 = -20.0;

/// Largest |load| or |step| a link may give \[N\] (the pad carries a few hundred N).
pub const MAX_FORCE_N: f64 = 1e5;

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
            .map(|(k, v)| format!("{} {}", k.symbol, format_number(v).replace('-', "−")))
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
        // Each pin's own query, percent-encoded by encode_query as a value.
        for p in &self.pins {
            extras.push(("pin", encode_query(&p.params, &[])));
        }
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
        problems.extend(lab_problems);
        let Some(preset) = preset else {
            let state = PageState {
                params: q.params,
                preset: None,
                load_n,
                step_n,
                pins,
            };
            return (state, problems, codec_listed, codec_total);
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
            load_n,
            step_n,
            pins,
        };
        (state, problems, codec_listed, codec_total)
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
                    problems.push(LinkProblem {
                        key: k.clone(),
                        message: format!("Link: `{k}` is given more than once; using the first."),
                    });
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
            _ => {}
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
    fn unlisted_problems_are_the_codec_total_beyond_the_list() {
        // 30 unknown keys and 3 repeated xn: 33 problems, 20 listed.
        let mut q: Vec<String> = (0..30).map(|i| format!("u{i}=1")).collect();
        q.extend(["xn=1", "xn=2", "xn=3"].map(String::from));
        let q = q.join("&");
        let codec = parse_query(&q, EXTRA_KEYS);
        assert_eq!(codec.total_errors, 31, "{:?}", codec.errors.len());
        let r = PageState::from_query(&q);
        assert_eq!(r.problems.len(), MAX_LISTED);
        assert_eq!(r.problems.len() + r.unlisted, codec.total_errors);
        // Over-long values count as problems like any other bad value.
        let r = PageState::from_query(&format!("km={}", "9".repeat(MAX_VALUE_LEN + 1)));
        assert_eq!((r.problems.len(), r.unlisted), (1, 0));
    }

    #[test]
    fn lab_extras_and_pins_round_trip() {
        let mut s = PageState::from_preset(&presets::preset("fig11").unwrap());
        s.load_n = Some(120.0);
        s.step_n = Some(-20.0);
        assert!(s.pin());
        assert!(!s.pin(), "the same configuration is pinned once");
        s.params.km = 250_000.0;
        s.params.xn = -25e-6;
        s.preset = None;
        assert!(s.pin());
        let q = s.to_query();
        assert!(q.contains("load=120&step=-20&pin="), "{q}");
        let r = PageState::from_query(&q);
        assert!(r.problems.is_empty(), "{:?}", r.problems);
        assert_eq!(r.state, s);
        assert_eq!(r.state.pins[1].label(), "k_m 250000, x_n −25");
        assert_eq!(r.state.pins[0].color, pin_color(0));
        assert_eq!(r.state.pins[1].color, pin_color(1));
        assert_eq!(r.state.step(), -20.0);
        assert_eq!(PageState::default().step(), DEFAULT_STEP_N);
    }

    #[test]
    fn bad_pins_and_forces_are_named_and_ignored() {
        let r = PageState::from_query("load=abc&step=1e400&pin=km%3Dbad&pin=xn%3D-25&load=5");
        let keys: Vec<&str> = r.problems.iter().map(|p| p.key.as_str()).collect();
        // The second `load` is taken: the first was not a force.
        assert_eq!(keys, ["load", "step", "pin"], "{:?}", r.problems);
        assert!(
            r.problems[2].message.contains("pin 1"),
            "{}",
            r.problems[2].message
        );
        assert!(
            r.problems[2].message.contains("`km`"),
            "{}",
            r.problems[2].message
        );
        assert_eq!(r.state.pins.len(), 1);
        assert_eq!(r.state.load_n, Some(5.0));
        assert_eq!(r.state.step_n, None);
        let r = PageState::from_query("load=1&load=2");
        assert_eq!((r.state.load_n, r.problems.len()), (Some(1.0), 1));
        // At most MAX_PINS pins, one problem for the rest.
        let many: Vec<String> = (1..=8).map(|i| format!("pin=xn%3D-{i}")).collect();
        let r = PageState::from_query(&many.join("&"));
        assert_eq!(r.state.pins.len(), MAX_PINS);
        assert_eq!(r.problems.len(), 1, "{:?}", r.problems);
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
