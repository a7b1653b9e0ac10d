//! The one number format of everything shown to people: the charts' descriptions and
//! tables, and in the page the value boxes, the operating-point readout, tooltips,
//! design and fit results, the design map's readouts, status lines. Links and CSV
//! files keep full precision (`aeropad_model::query::format_number`); this is only for
//! reading.

/// The most significant digits the page shows: the model's inputs are known to about
/// 1 %, so digits beyond the fourth only say how the float happened to come out.
pub const MAX_DIGITS: usize = 4;

/// `v` rounded to `digits` significant digits (1 to [`MAX_DIGITS`]; more are shown as
/// [`MAX_DIGITS`]), in one style:
///
/// - plain decimal notation for 0.001 ≤ |v| < 10⁷, after rounding: `11.48`, `236300`,
///   `0.01235`; zeros after the decimal point that carry no digit are dropped (`3`,
///   `2.5`, not `3.000`), so the text never claims more digits than it has;
/// - outside that span, e-notation with the exponent in ASCII, as a calculator and a
///   number field take it: `1.25e-5`, `2.5e7`;
/// - a negative number with the true minus sign `−` (U+2212), never `-0`;
/// - `0` for zero, `∞`/`−∞` for the infinite stiffness of a fold, `—` for no value (NaN).
///
/// A number field of the page shows the same digits with the ASCII hyphen.
pub fn sig(v: f64, digits: usize) -> String {
    if v.is_nan() {
        return "—".into();
    }
    if v.is_infinite() {
        return if v > 0.0 { "∞" } else { "−∞" }.into();
    }
    let digits = digits.clamp(1, MAX_DIGITS);
    // Round first: 999.96 to 4 digits is 1000 (not 1000.0), 9.9996e6 is 1e7.
    let r: f64 = format!("{:.*e}", digits - 1, v.abs())
        .parse()
        .unwrap_or(v.abs());
    if r == 0.0 {
        return "0".into();
    }
    let mag = r.log10().floor() as i32;
    let body = if (-3..7).contains(&mag) {
        let decimals = (digits as i32 - 1 - mag).max(0) as usize;
        trim_zeros(format!("{r:.decimals$}"))
    } else {
        let s = format!("{:.*e}", digits - 1, r);
        match s.split_once('e') {
            Some((mantissa, exp)) => format!("{}e{exp}", trim_zeros(mantissa.to_string())),
            None => s,
        }
    };
    if v < 0.0 {
        format!("−{body}")
    } else {
        body
    }
}

/// `s` (a plain decimal) without the zeros after its decimal point that end it.
fn trim_zeros(s: String) -> String {
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rounds_to_the_asked_significant_digits() {
        assert_eq!(sig(11.52349, 4), "11.52");
        assert_eq!(sig(212.46, 4), "212.5");
        assert_eq!(sig(212.46, 3), "212");
        assert_eq!(sig(0.012_345_6, 4), "0.01235");
        assert_eq!(sig(1.0049, 3), "1");
        assert_eq!(sig(2.5, 4), "2.5");
    }

    #[test]
    fn rounding_up_to_the_next_power_of_ten_adds_no_digit() {
        assert_eq!(sig(999.96, 4), "1000");
        assert_eq!(sig(9.9996, 4), "10");
        assert_eq!(sig(0.099_996, 4), "0.1");
        assert_eq!(sig(9_999_600.0, 4), "1e7");
    }

    #[test]
    fn large_values_keep_their_magnitude_with_four_digits() {
        // The stiffness a design search returns, as the value box showed it before.
        assert_eq!(sig(236_297.040, 4), "236300");
        assert_eq!(sig(180_000.0, 4), "180000");
        assert_eq!(sig(1_234_567.0, 4), "1235000");
        assert_eq!(sig(12_345_678.0, 4), "1.235e7");
        assert_eq!(sig(-3.0e9, 3), "−3e9");
    }

    #[test]
    fn small_values_switch_to_e_notation_below_a_thousandth() {
        assert_eq!(sig(0.001, 4), "0.001");
        assert_eq!(sig(0.000_999_94, 4), "9.999e-4");
        assert_eq!(sig(0.000_012_5, 3), "1.25e-5");
        assert_eq!(sig(-0.000_012_5, 3), "−1.25e-5");
        assert_eq!(sig(5e-300, 4), "5e-300");
    }

    #[test]
    fn negatives_carry_the_true_minus_sign() {
        // The preload a design search returns.
        assert_eq!(sig(-11.484375, 4), "−11.48");
        assert_eq!(sig(-11.484375, 3), "−11.5");
        assert_eq!(sig(-3.25, 3), "−3.25");
        assert!(!sig(-0.5, 4).contains('-'));
    }

    #[test]
    fn zero_and_values_that_round_to_nothing_have_no_sign() {
        assert_eq!(sig(0.0, 3), "0");
        assert_eq!(sig(-0.0, 3), "0");
    }

    #[test]
    fn infinities_and_nan_have_their_own_signs() {
        assert_eq!(sig(f64::INFINITY, 3), "∞");
        assert_eq!(sig(f64::NEG_INFINITY, 3), "−∞");
        assert_eq!(sig(f64::NAN, 3), "—");
    }

    #[test]
    fn never_more_than_four_significant_digits() {
        assert_eq!(sig(123_456.789, 6), "123500");
        assert_eq!(sig(1.234_567, 9), "1.235");
        assert_eq!(sig(1.5, 0), "2");
        for i in 0..880 {
            let v = (i as f64 * 0.7919).exp() * if i % 2 == 0 { 1.0 } else { -1.0 } * 1e-9;
            let s = sig(v, 9);
            let mantissa = s.split('e').next().unwrap_or("");
            let digits: String = mantissa.chars().filter(char::is_ascii_digit).collect();
            let digits = digits.trim_start_matches('0');
            let digits = if mantissa.contains('.') {
                digits
            } else {
                digits.trim_end_matches('0')
            };
            assert!(digits.len() <= MAX_DIGITS, "{v} → {s}");
        }
    }
}
