//! The bounds of a fitted key and the map between its bounded display value θ and the
//! unbounded coordinate z the optimiser moves in.
//!
//! θ = lo + (hi − lo)·σ(z) with the logistic σ(z) = 1/(1 + e^−z) for a key whose range
//! includes zero or negatives (x_n); for a positive key (k_m, x_bp, d_m, …) the same in
//! ln θ: ln θ = ln lo + (ln hi − ln lo)·σ(z), so that a range over three decades is
//! searched evenly per decade. `lo`, `hi` are the key table's allowed range.

use aeropad_model::params::Key;

/// One fitted key with its range and map.
#[derive(Debug, Clone, Copy)]
pub struct Bound {
    /// The key.
    pub key: &'static Key,
    /// Map in ln θ (positive range) or in θ.
    log: bool,
    /// Lower end of the mapped coordinate (θ or ln θ).
    lo: f64,
    /// Upper end of the mapped coordinate.
    hi: f64,
}

/// Logistic σ(z), clamped away from exactly 0 and 1.
fn logistic(z: f64) -> f64 {
    (1.0 / (1.0 + (-z).exp())).clamp(1e-15, 1.0 - 1e-15)
}

impl Bound {
    /// The bound of `key` from its allowed range.
    pub fn of(key: &'static Key) -> Bound {
        let log = key.min > 0.0;
        let (lo, hi) = if log {
            (key.min.ln(), key.max.ln())
        } else {
            (key.min, key.max)
        };
        Bound { key, log, lo, hi }
    }

    /// Fraction of the mapped range at the ends of the key's slider range (the
    /// plausible designs, where the starts are spread).
    pub fn slider_fractions(&self) -> (f64, f64) {
        let (a, b) = self.key.slider;
        (self.fraction(a), self.fraction(b))
    }

    /// Whether the map is in ln θ.
    pub fn is_log(&self) -> bool {
        self.log
    }

    /// Display value at fraction `t` ∈ (0, 1) of the mapped range.
    pub fn at_fraction(&self, t: f64) -> f64 {
        let m = self.lo + (self.hi - self.lo) * t;
        if self.log {
            m.exp()
        } else {
            m
        }
    }

    /// Fraction of the mapped range of display value `theta` (clamped into (0, 1)).
    pub fn fraction(&self, theta: f64) -> f64 {
        let m = if self.log {
            theta.max(1e-300).ln()
        } else {
            theta
        };
        ((m - self.lo) / (self.hi - self.lo)).clamp(1e-12, 1.0 - 1e-12)
    }

    /// Display value of unbounded coordinate `z`, inside \[min, max\].
    pub fn theta(&self, z: f64) -> f64 {
        self.at_fraction(logistic(z))
            .clamp(self.key.min, self.key.max)
    }

    /// Unbounded coordinate of display value `theta`.
    pub fn z(&self, theta: f64) -> f64 {
        let t = self.fraction(theta);
        (t / (1.0 - t)).ln()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use aeropad_model::params::key;

    #[test]
    fn maps_round_trip_and_stay_inside_the_range() {
        for name in ["km", "xn", "xbp", "dm"] {
            let b = Bound::of(key(name).unwrap());
            for theta in [
                b.key.min + 1e-3 * (b.key.max - b.key.min),
                b.key.default_display(),
            ] {
                let back = b.theta(b.z(theta));
                assert!(
                    (back - theta).abs() <= 1e-9 * theta.abs().max(1.0),
                    "{name} {theta} {back}"
                );
            }
            for z in [-800.0, -30.0, 0.0, 30.0, 800.0] {
                let t = b.theta(z);
                assert!(t >= b.key.min && t <= b.key.max, "{name} {z} {t}");
            }
        }
    }

    #[test]
    fn positive_keys_map_in_log_and_signed_keys_linearly() {
        let km = Bound::of(key("km").unwrap());
        assert!(km.is_log());
        // The middle of 1e4 … 1e7 in ln is the geometric mean.
        assert!((km.theta(0.0) / (1e4f64 * 1e7).sqrt() - 1.0).abs() < 1e-12);
        let xn = Bound::of(key("xn").unwrap());
        assert!(!xn.is_log());
        assert!(xn.theta(0.0).abs() < 1e-9);
    }
}
