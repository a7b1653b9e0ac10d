//! Numbers as the page shows them: [`sig`], the one format of everything people read
//! (from `aeropad_charts`, so the charts' descriptions and the page agree), and
//! [`field_text`] for a number field.

pub use aeropad_charts::number::{sig, MAX_DIGITS};

/// The text a number field shows for `v` (display units): [`sig`] to [`MAX_DIGITS`]
/// digits with the ASCII hyphen for a negative, so that `<input type="number">` holds
/// it and the field's parser (`Key::parse`) reads it back as typed.
pub fn field_text(v: f64) -> String {
    sig(v, MAX_DIGITS).replace('−', "-")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn field_text_is_what_the_field_parser_reads_back() {
        use aeropad_model::params::KEYS;
        assert_eq!(field_text(-11.484375), "-11.48");
        assert_eq!(field_text(236_297.04), "236300");
        assert_eq!(field_text(-0.000_012_5), "-1.25e-5");
        let key = &KEYS[0];
        for v in [-11.484375, 236_297.04, -1.25e-5, 0.0, 3.0] {
            let back = key.parse(&field_text(v)).expect("parses");
            assert!((back - v).abs() <= 5e-4 * v.abs(), "{v} → {back}");
        }
    }
}
