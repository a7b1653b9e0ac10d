//! Property checks of the URL query codec (`aeropad_model::query`) on arbitrary text:
//! no panic, bounded and correctly named errors, valid parameters, untouched keys keep
//! their defaults, and `parse_query(encode_query(p)) == p` to 12 significant digits.
//! Used by the `query` fuzz target and by `crates/model/tests/fuzz_regressions.rs`.

use aeropad_model::params::{self, ParamError, Params, KEYS};
use aeropad_model::query::{
    decoded_pairs, encode_query, parse_query, percent_decode, percent_encode, Query, MAX_ERRORS,
};

/// Non-parameter keys the page understands (passed through as extras).
pub const EXTRA_KEYS: &[&str] = &["preset", "load"];

/// Check every property on the query text made from `data` (invalid UTF-8 → U+FFFD).
pub fn check_query(data: &[u8]) -> Result<(), String> {
    let text = String::from_utf8_lossy(data);
    check_query_text(&text).map_err(|e| format!("query {:?}: {e}", clip(&text)))
}

fn check_query_text(text: &str) -> Result<(), String> {
    if percent_decode(&percent_encode(text)) != text {
        return Err("percent_decode(percent_encode(s)) != s".into());
    }
    let q = parse_query(text, EXTRA_KEYS);
    if q.errors.len() > MAX_ERRORS {
        return Err(format!("{} errors > MAX_ERRORS", q.errors.len()));
    }
    q.params
        .validate()
        .map_err(|e| format!("parse_query returned invalid parameters: {e}"))?;

    check_keys(text, &q)?;
    check_round_trip(&q)
}

/// Every key of the table: untouched keys keep their defaults, a value the key accepts
/// is stored unless an error names the key, a repeated key is reset to its default.
fn check_keys(text: &str, q: &Query) -> Result<(), String> {
    // The entries as the codec reads them: (decoded key, decoded value).
    let pairs = decoded_pairs(text);
    let count = |key: &str| pairs.iter().filter(|(k, _)| k == key).count();

    for (i, e) in q.errors.iter().enumerate() {
        check_error_names_key(e, &pairs)?;
        if matches!(e, ParamError::Inconsistent { .. }) && q.errors[..i].contains(e) {
            return Err(format!("cross-field rule reported more than once: {e:?}"));
        }
    }
    // A key is accounted for by an error naming it, or by a broken rule it takes part in.
    let named = |key: &str| {
        q.errors.iter().any(|e| match e {
            ParamError::Inconsistent { key: rule_key, .. } => {
                *rule_key == key || rule_partner(rule_key) == Some(key)
            }
            e => e.key() == key,
        })
    };
    let default = Params::default();
    for k in KEYS {
        let got = (k.get)(&q.params);
        match count(k.key) {
            // Not given: only a cross-field reset may touch it, and that resets to the default.
            0 if got != (k.get)(&default) => {
                return Err(format!("`{}` changed although not given", k.key));
            }
            1 => {
                let (_, value) = pairs
                    .iter()
                    .find(|(key, _)| key == k.key)
                    .expect("counted once");
                // A value this key accepts on its own survives unless an error names the key.
                if let Ok(v) = k.parse(value).and_then(|v| k.check(v).map(|()| v)) {
                    if !named(k.key) && q.errors.len() < MAX_ERRORS && got != k.to_si(v) {
                        return Err(format!(
                            "`{}={value}` accepted without error but stored {got} (SI), expected {}",
                            k.key,
                            k.to_si(v)
                        ));
                    }
                } else if !named(k.key) && q.errors.len() < MAX_ERRORS {
                    return Err(format!(
                        "`{}={value}` is invalid but no error names it",
                        k.key
                    ));
                }
            }
            n if n > 1 && got != (k.get)(&default) => {
                return Err(format!(
                    "`{}` given {n} times but not reset to its default",
                    k.key
                ));
            }
            _ => {}
        }
    }
    Ok(())
}

/// `parse_query(encode_query(p)) == p` to 12 significant digits, extras included, and
/// encoding again gives the same text.
fn check_round_trip(q: &Query) -> Result<(), String> {
    let extras: Vec<(&str, String)> = q
        .extras
        .iter()
        .map(|(k, v)| (k.as_str(), v.clone()))
        .collect();
    let encoded = encode_query(&q.params, &extras);
    let back = parse_query(&encoded, EXTRA_KEYS);
    if !back.errors.is_empty() {
        return Err(format!(
            "re-parsing {:?} gave errors {:?}",
            clip(&encoded),
            back.errors
        ));
    }
    for k in KEYS {
        let (a, b) = (k.display(&q.params), k.display(&back.params));
        if !same_12(a, b) {
            return Err(format!(
                "`{}` = {a} encoded as {:?} came back as {b}",
                k.key,
                clip(&encoded)
            ));
        }
    }
    if back.extras != q.extras {
        let show = |e: &[(String, String)]| -> Vec<String> {
            e.iter()
                .map(|(k, v)| format!("{k}={:?} ({} bytes)", clip(v), v.len()))
                .collect()
        };
        return Err(format!(
            "extras {:?} came back as {:?}",
            show(&q.extras),
            show(&back.extras)
        ));
    }
    let again = encode_query(&back.params, &extras);
    if again != encoded {
        return Err(format!(
            "encoding is not stable: {:?} then {:?}",
            clip(&encoded),
            clip(&again)
        ));
    }
    Ok(())
}

/// An error names a key of the table, or (unknown key) the key as given, truncated.
fn check_error_names_key(e: &ParamError, pairs: &[(String, String)]) -> Result<(), String> {
    let key = e.key();
    let given = pairs.iter().any(|(k, _)| k == key);
    match e {
        ParamError::UnknownKey { .. } => {
            let as_given = pairs
                .iter()
                .any(|(k, _)| k.chars().take(40).collect::<String>() == key);
            if params::key(key).is_some() || !as_given {
                return Err(format!(
                    "unknown-key error names `{key}`, not a given unknown key"
                ));
            }
        }
        ParamError::Inconsistent { .. } if params::key(key).is_none() => {
            return Err(format!(
                "cross-field error names `{key}`, not a key of KEYS"
            ));
        }
        ParamError::Inconsistent { .. } => {}
        _ if params::key(key).is_none() || !given => {
            return Err(format!(
                "error {e:?} names `{key}`, not a given key of KEYS"
            ));
        }
        _ => {}
    }
    if e.to_string().is_empty() {
        return Err(format!("error {e:?} has an empty message"));
    }
    Ok(())
}

/// The other key of the cross-field rule that `Params::validate` reports under `key`
/// (Pa < Ps, a < A, b < B).
fn rule_partner(key: &str) -> Option<&'static str> {
    match key {
        "ps" => Some("pa"),
        "sup_a" => Some("pad_a"),
        "sup_b" => Some("pad_b"),
        _ => None,
    }
}

/// Equal to 12 significant digits: the same when both are rounded to 12 digits
/// (what `format_number` keeps), or numerically equal (`-0 == 0`).
pub fn same_12(a: f64, b: f64) -> bool {
    a == b || format!("{a:.11e}") == format!("{b:.11e}")
}

/// The first 200 characters (failure messages stay readable for 100 kB inputs).
fn clip(s: &str) -> String {
    let mut c: String = s.chars().take(200).collect();
    if c.len() < s.len() {
        c.push('…');
    }
    c
}
