//! Number formatting for the readout and the status line: a fixed number of
//! significant digits, a real minus sign, and ∞ for the infinite stiffness of a fold.

/// `v` with `digits` significant digits (plain notation between 1e-4 and 1e7).
pub fn sig(v: f64, digits: usize) -> String {
    if v.is_nan() {
        return "—".into();
    }
    if v.is_infinite() {
        return if v > 0.0 {
            "∞".into()
        } else {
            "−∞".into()
        };
    }
    if v == 0.0 {
        return "0".into();
    }
    let digits = digits.max(1);
    let mag = v.abs().log10().floor() as i32;
    let s = if !(-4..7).contains(&mag) {
        format!("{:.*e}", digits - 1, v)
    } else {
        let decimals = (digits as i32 - 1 - mag).max(0) as usize;
        format!("{v:.decimals$}")
    };
    match s.strip_prefix('-') {
        Some(rest) => format!("−{rest}"),
        None => s,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn significant_digits() {
        assert_eq!(sig(11.52349, 4), "11.52");
        assert_eq!(sig(212.46, 4), "212.5");
        assert_eq!(sig(-3.25, 3), "−3.25");
        assert_eq!(sig(180000.0, 4), "180000");
        assert_eq!(sig(0.000_012_5, 3), "1.25e-5");
        assert_eq!(sig(f64::INFINITY, 3), "∞");
        assert_eq!(sig(f64::NEG_INFINITY, 3), "−∞");
        assert_eq!(sig(0.0, 3), "0");
        assert_eq!(sig(-0.000_012_5, 3), "−1.25e-5");
    }
}
