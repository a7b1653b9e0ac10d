//! The URL query codec: `?km=250000&xn=-25` ⇄ [`Params`], with the keys and display
//! units of [`crate::params::KEYS`]. Parsing never fails as a whole: each bad entry
//! becomes a [`ParamError`] naming its key, and that key keeps its default.

pub use crate::params::format_number;
use crate::params::{self, ParamError, Params};

/// Longest value text considered; longer values are rejected without being parsed.
pub const MAX_VALUE_LEN: usize = 256;
/// The pairs of keys that `Params::validate`'s cross-field rules link.
const CROSS_RULES: [(&str, &str); 3] = [("ps", "pa"), ("sup_a", "pad_a"), ("sup_b", "pad_b")];
/// Longest decoded value of an extra entry (e.g. a pin's own query string).
pub const MAX_EXTRA_LEN: usize = 1024;
/// At most this many problems are reported (a hostile URL can hold thousands).
pub const MAX_ERRORS: usize = 20;

/// What a query string decoded to.
#[derive(Debug, Clone, PartialEq)]
pub struct Query {
    /// Parameters: defaults, overridden by every valid entry.
    pub params: Params,
    /// Recognised non-parameter entries (e.g. `preset`, `load`), in order, decoded.
    pub extras: Vec<(String, String)>,
    /// One entry per problem, each naming its key (at most [`MAX_ERRORS`]).
    pub errors: Vec<ParamError>,
    /// How many problems there were in all (`errors` keeps the first [`MAX_ERRORS`]).
    pub total_errors: usize,
}

/// Decode a query string (with or without the leading `?`).
///
/// `extra_keys` are non-parameter keys the caller understands; their decoded values
/// are returned in [`Query::extras`]. Any other unknown key is an error.
pub fn parse_query(query: &str, extra_keys: &[&str]) -> Query {
    let query = query.strip_prefix('?').unwrap_or(query);
    let mut state = Decoding::default();
    for pair in query.split('&').filter(|s| !s.is_empty()) {
        state.entry(pair, extra_keys);
    }
    state.reset_repeated();
    state.cross_rules();
    let mut params = state.params;
    if params.validate().is_err() {
        params = Params::default();
    }
    Query {
        params,
        extras: state.extras,
        errors: state.errors,
        total_errors: state.total_errors,
    }
}

/// A query string's entries as the codec reads them (with or without the leading `?`):
/// `(key, value)`, each percent-decoded, in order, empty entries skipped, a missing `=`
/// read as an empty value.
pub fn decoded_pairs(query: &str) -> Vec<(String, String)> {
    let query = query.strip_prefix('?').unwrap_or(query);
    query
        .split('&')
        .filter(|s| !s.is_empty())
        .map(|pair| {
            let (k, v) = pair.split_once('=').unwrap_or((pair, ""));
            (percent_decode(k), percent_decode(v))
        })
        .collect()
}

/// A query string being decoded: what it gave so far and what went wrong.
#[derive(Default)]
struct Decoding {
    params: Params,
    extras: Vec<(String, String)>,
    errors: Vec<ParamError>,
    total_errors: usize,
    /// Keys given (once or more).
    seen: Vec<&'static str>,
    /// Keys given more than once.
    repeated: Vec<&'static str>,
}

impl Decoding {
    /// Count a problem; keep the first [`MAX_ERRORS`].
    fn error(&mut self, e: ParamError) {
        self.total_errors += 1;
        if self.errors.len() < MAX_ERRORS {
            self.errors.push(e);
        }
    }

    /// One `key=value` entry: an extra, a parameter, or an error naming its key.
    fn entry(&mut self, pair: &str, extra_keys: &[&str]) {
        let (raw_key, raw_value) = pair.split_once('=').unwrap_or((pair, ""));
        let key = percent_decode(raw_key);
        if let Some(extra) = extra_keys.iter().find(|k| **k == key) {
            // The limit is on the decoded value, so that whatever is accepted also survives
            // re-encoding (which may triple it); the raw guard only bounds the work.
            if raw_value.len() <= 3 * MAX_EXTRA_LEN {
                let value = percent_decode(raw_value);
                if value.len() <= MAX_EXTRA_LEN {
                    self.extras.push(((*extra).to_string(), value));
                }
            }
            return;
        }
        let Some(k) = params::key(&key) else {
            self.error(ParamError::UnknownKey {
                key: key.chars().take(40).collect(),
                known: params::known_keys(),
            });
            return;
        };
        if self.seen.contains(&k.key) {
            if !self.repeated.contains(&k.key) {
                self.repeated.push(k.key);
                self.error(ParamError::Repeated { key: k.key });
            }
            return;
        }
        self.seen.push(k.key);
        let value = if raw_value.len() > MAX_VALUE_LEN {
            Err(ParamError::NotANumber {
                key: k.key,
                text: raw_value.chars().take(40).collect(),
            })
        } else {
            k.parse(&percent_decode(raw_value))
        };
        if let Err(e) = value.and_then(|v| self.params.set_display(k, v)) {
            self.error(e);
        }
    }

    /// A key given more than once keeps its default.
    fn reset_repeated(&mut self) {
        for key in std::mem::take(&mut self.repeated) {
            if let Some(k) = params::key(key) {
                (k.set)(&mut self.params, (k.get)(&Params::default()));
            }
        }
    }

    /// Cross-field rules: each links two keys. Put the ones the link gave back to their
    /// defaults, and name the first of them (the rule's own key may not have been given).
    fn cross_rules(&mut self) {
        for _ in 0..CROSS_RULES.len() + 1 {
            let Err(e) = self.params.validate() else {
                break;
            };
            let ParamError::Inconsistent { key, rule } = e else {
                // Per-key rules were checked entry by entry; this cannot happen, but never loop.
                self.params = Params::default();
                break;
            };
            let pair = CROSS_RULES
                .iter()
                .find(|(a, b)| *a == key || *b == key)
                .map_or([key, key], |(a, b)| [*a, *b]);
            let given: Vec<&'static str> = pair
                .iter()
                .copied()
                .filter(|k| self.seen.contains(k))
                .collect();
            self.error(ParamError::Inconsistent {
                key: given.first().copied().unwrap_or(key),
                rule,
            });
            for k in pair.iter().filter_map(|k| params::key(k)) {
                (k.set)(&mut self.params, (k.get)(&Params::default()));
            }
        }
    }
}

/// Encode every non-default parameter (display units, table order), then `extras`.
/// The result has no leading `?`; it is empty for the defaults.
pub fn encode_query(params: &Params, extras: &[(&str, String)]) -> String {
    let mut parts: Vec<String> = params
        .non_defaults()
        .into_iter()
        .map(|(k, v)| format!("{}={}", k.key, format_number(v)))
        .collect();
    parts.extend(
        extras
            .iter()
            .map(|(k, v)| format!("{}={}", percent_encode(k), percent_encode(v))),
    );
    parts.join("&")
}

/// Decode `%XX` escapes and `+` (space). Invalid escapes are kept literally; invalid
/// UTF-8 becomes U+FFFD. Never panics.
pub fn percent_decode(s: &str) -> String {
    let bytes = s.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        match bytes[i] {
            b'+' => out.push(b' '),
            b'%' if i + 2 < bytes.len() => match (hex(bytes[i + 1]), hex(bytes[i + 2])) {
                (Some(a), Some(b)) => {
                    out.push(a * 16 + b);
                    i += 2;
                }
                _ => out.push(b'%'),
            },
            b => out.push(b),
        }
        i += 1;
    }
    String::from_utf8_lossy(&out).into_owned()
}

fn hex(b: u8) -> Option<u8> {
    (b as char).to_digit(16).map(|d| d as u8)
}

/// Percent-encode everything but unreserved characters (RFC 3986).
pub fn percent_encode(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for b in s.bytes() {
        if b.is_ascii_alphanumeric() || matches!(b, b'-' | b'_' | b'.' | b'~' | b',') {
            out.push(b as char);
        } else {
            out.push_str(&format!("%{b:02X}"));
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::params::KEYS;

    #[test]
    fn defaults_encode_to_nothing() {
        assert_eq!(encode_query(&Params::default(), &[]), "");
        let q = parse_query("", &[]);
        assert_eq!(q.params, Params::default());
        assert!(q.errors.is_empty());
    }

    #[test]
    fn example_from_the_issue() {
        let q = parse_query("?km=250000&xn=-25", &[]);
        assert!(q.errors.is_empty(), "{:?}", q.errors);
        assert_eq!(q.params.km, 250000.0);
        assert!((q.params.xn + 25e-6).abs() < 1e-18);
        assert_eq!(encode_query(&q.params, &[]), "km=250000&xn=-25");
    }

    #[test]
    fn every_key_round_trips() {
        for k in KEYS {
            // A value inside the range that is not the default.
            let v = if k.integer {
                2.0
            } else {
                k.slider.0 + 0.37 * (k.slider.1 - k.slider.0)
            };
            let mut p = Params::default();
            p.set_display(k, v).unwrap();
            if p.validate().is_err() {
                continue;
            }
            let s = encode_query(&p, &[]);
            let q = parse_query(&s, &[]);
            assert!(q.errors.is_empty(), "{}: {:?}", k.key, q.errors);
            assert!(
                format_number(k.display(&q.params)) == format_number(k.display(&p)),
                "{}: {s}",
                k.key
            );
        }
    }

    #[test]
    fn each_kind_of_bad_input_is_named() {
        let cases = [
            ("km=abc", "km"),
            ("km=1e400", "km"),
            ("km=NaN", "km"),
            ("km=0x10", "km"),
            ("km=", "km"),
            ("km=-1", "km"),
            ("n=2.5", "n"),
            ("zz=1", "zz"),
            ("xn=1&xn=2", "xn"),
            ("sup_a=61", "sup_a"),
            ("pad_a=20", "pad_a"),
            ("pad_b=5", "pad_b"),
            ("xn=%3Cscript%3E", "xn"),
            ("xn=%ZZ", "xn"),
        ];
        for (q, key) in cases {
            let r = parse_query(q, &[]);
            assert_eq!(r.errors.len(), 1, "{q}: {:?}", r.errors);
            assert_eq!(r.errors[0].key(), key, "{q}");
            assert_eq!(r.params, Params::default(), "{q}: default kept");
        }
    }

    /// Found by fuzzing: a cross-field rule broken by the *other* key of the pair
    /// reset everything to defaults and reported the rule 20 times.
    #[test]
    fn cross_rule_names_the_given_key_and_keeps_the_rest() {
        let r = parse_query("km=250000&pad_a=20", &[]);
        assert_eq!(r.errors.len(), 1, "{:?}", r.errors);
        assert_eq!(r.errors[0].key(), "pad_a");
        assert_eq!(r.params.km, 250000.0);
        assert_eq!(r.params.pad_a, Params::default().pad_a);
    }

    /// Found by fuzzing: encoding must be a fixed point after one round trip.
    #[test]
    fn encoding_is_stable_near_the_default() {
        for q in ["km=180000.0000004", "xn=-20.00000000004"] {
            let once = encode_query(&parse_query(q, &[]).params, &[]);
            let twice = encode_query(&parse_query(&once, &[]).params, &[]);
            assert_eq!(once, twice, "{q}");
        }
    }

    /// Found by fuzzing: an accepted extra survives re-encoding.
    #[test]
    fn accepted_extras_survive_reencoding() {
        let q = format!("load={}", "+".repeat(1000));
        let r = parse_query(&q, &["load"]);
        let again = parse_query(
            &encode_query(&r.params, &[("load", r.extras[0].1.clone())]),
            &["load"],
        );
        assert_eq!(again.extras, r.extras);
        let too_long = format!("load={}", "+".repeat(MAX_EXTRA_LEN + 1));
        assert!(parse_query(&too_long, &["load"]).extras.is_empty());
    }

    #[test]
    fn good_entries_survive_bad_neighbours() {
        let r = parse_query("km=abc&xn=-25&bogus=1", &[]);
        assert_eq!(r.errors.len(), 2);
        assert!((r.params.xn + 25e-6).abs() < 1e-18);
        assert_eq!(r.params.km, Params::default().km);
    }

    #[test]
    fn extras_are_passed_through() {
        let r = parse_query("preset=fig7&load=120", &["preset", "load"]);
        assert!(r.errors.is_empty());
        assert_eq!(
            r.extras,
            vec![
                ("preset".into(), "fig7".into()),
                ("load".into(), "120".into())
            ]
        );
        let s = encode_query(&Params::default(), &[("preset", "fig 7".into())]);
        assert_eq!(s, "preset=fig%207");
    }

    #[test]
    fn hostile_long_query_is_bounded() {
        let long = "x".repeat(100_000);
        let r = parse_query(&format!("km={long}&{long}=1&xn=%%%"), &[]);
        assert!(r.errors.len() <= MAX_ERRORS);
        assert_eq!(r.params, Params::default());
        let many = "zz=1&".repeat(20_000);
        let q = parse_query(&many, &[]);
        assert_eq!(q.errors.len(), MAX_ERRORS);
        assert_eq!(q.total_errors, 20_000);
    }

    #[test]
    fn format_number_trims_float_noise() {
        assert_eq!(format_number(-25e-6 / 1e-6), "-25");
        assert_eq!(format_number(0.1 + 0.2), "0.3");
        assert_eq!(format_number(-0.0), "0");
        assert_eq!(format_number(250000.0), "250000");
    }
}
