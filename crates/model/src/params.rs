//! Model parameters (MODEL.md §2): one SI struct with the paper's defaults, its
//! validation, and the single table of user-facing keys and display units that the
//! URL, the CLI and the UI all read.

use serde::{Deserialize, Serialize};
use thiserror::Error;

/// Every parameter of the valve-fed pad, in SI units (Pa, m, m³, N/m, kg, K).
///
/// Defaults are MODEL.md §2. Sign convention: `xn` < 0 is a membrane preloaded
/// against the nozzle; the gap `h` (not a parameter) is positive upward.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct Params {
    /// Supply pressure, absolute \[Pa\].
    pub ps: f64,
    /// Ambient pressure, absolute \[Pa\].
    pub pa: f64,
    /// Gas constant of air \[J/(kg K)\].
    pub gas_r: f64,
    /// Absolute temperature \[K\].
    pub temp: f64,
    /// Dynamic viscosity of air \[Pa s\].
    pub mu: f64,
    /// Temperature factor K_T of eq 3/6 \[-\].
    pub kt: f64,
    /// Critical pressure ratio b_c \[-\].
    pub bc: f64,
    /// Valve nozzle diameter d_n \[m\].
    pub dn: f64,
    /// Membrane diameter d_m \[m\].
    pub dm: f64,
    /// Membrane thickness s \[m\] (shown in the schematic; not used by the equations).
    pub s: f64,
    /// Membrane stiffness k_m \[N/m\].
    pub km: f64,
    /// Initial membrane–nozzle distance x_n \[m\]; negative = preloaded membrane.
    pub xn: f64,
    /// By-pass distance x_bp \[m\] (eq 2): the smallest opening the valve ever has.
    pub xbp: f64,
    /// Valve chamber volume V1 \[m³\].
    pub v1: f64,
    /// Pad length A \[m\].
    pub pad_a: f64,
    /// Pad depth B \[m\].
    pub pad_b: f64,
    /// Length a of the grooved supply rectangle \[m\] (a < A).
    pub sup_a: f64,
    /// Depth b of the grooved supply rectangle \[m\] (b < B).
    pub sup_b: f64,
    /// Number of pad orifices n \[-\].
    pub n: u32,
    /// Orifice diameter d_p \[m\].
    pub dp: f64,
    /// Groove width w_g \[m\] (triangular section).
    pub wg: f64,
    /// Groove depth h_g \[m\].
    pub hg: f64,
    /// Moving mass M \[kg\] (dynamics only).
    pub mass: f64,
    /// Contact height \[m\]: a transient stops (touchdown) when the gap reaches it.
    pub h_contact: f64,
}

impl Default for Params {
    fn default() -> Self {
        Params {
            ps: 0.525e6,
            pa: 101_325.0,
            gas_r: 287.0,
            temp: 293.0,
            mu: 1.81e-5,
            kt: 1.0360,
            bc: 0.528,
            dn: 0.5e-3,
            dm: 6e-3,
            s: 0.08e-3,
            km: 1.8e5,
            xn: -20e-6,
            xbp: 12e-6,
            v1: 1.2e-7,
            pad_a: 60e-3,
            pad_b: 30e-3,
            sup_a: 45e-3,
            sup_b: 20e-3,
            n: 4,
            dp: 1e-3,
            wg: 0.2e-3,
            hg: 0.06e-3,
            mass: 0.5,
            h_contact: 0.5e-6,
        }
    }
}

/// A parameter that failed validation: which key, and the rule it broke.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum ParamError {
    /// The key is not in [`KEYS`].
    #[error("unknown parameter `{key}` (known: {known})")]
    UnknownKey {
        /// The key as given.
        key: String,
        /// Comma-separated list of the valid keys.
        known: String,
    },
    /// The text is not a plain decimal number.
    #[error("`{key}`: `{text}` is not a number")]
    NotANumber {
        /// The key.
        key: &'static str,
        /// The offending text (truncated).
        text: String,
    },
    /// NaN or infinite.
    #[error("`{key}` must be finite")]
    NotFinite {
        /// The key.
        key: &'static str,
    },
    /// Outside the documented range of the key (display units).
    #[error("`{key}` = {value} {unit} is outside the allowed range {min} … {max} {unit}")]
    OutOfRange {
        /// The key.
        key: &'static str,
        /// Value in display units.
        value: f64,
        /// Lower bound (inclusive), display units.
        min: f64,
        /// Upper bound (inclusive), display units.
        max: f64,
        /// Display unit.
        unit: &'static str,
    },
    /// A whole number was required.
    #[error("`{key}` must be a whole number, got {value}")]
    NotInteger {
        /// The key.
        key: &'static str,
        /// The value given.
        value: f64,
    },
    /// The same key was given more than once (the default is used).
    #[error("`{key}` is given more than once; using its default")]
    Repeated {
        /// The key.
        key: &'static str,
    },
    /// A rule linking two parameters is broken (e.g. a < A, Pa < Ps).
    #[error("`{key}`: {rule}")]
    Inconsistent {
        /// The key reported as offending.
        key: &'static str,
        /// The rule, in words.
        rule: &'static str,
    },
}

impl ParamError {
    /// The key this error is about (`None` only for an unknown key, which has no table entry).
    pub fn key(&self) -> &str {
        match self {
            ParamError::UnknownKey { key, .. } => key,
            ParamError::NotANumber { key, .. }
            | ParamError::NotFinite { key }
            | ParamError::OutOfRange { key, .. }
            | ParamError::NotInteger { key, .. }
            | ParamError::Repeated { key }
            | ParamError::Inconsistent { key, .. } => key,
        }
    }
}

/// Where a UI control for a key lives.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum Group {
    /// In plain view (the two the user named: k_m and x_n).
    Main,
    /// In the "advanced" panel.
    Advanced,
}

/// One row of the parameter table: key, units, allowed range and accessors.
///
/// Values at the edges are in `unit`; `scale` converts them to SI (`si = display × scale`).
#[derive(Clone, Copy)]
pub struct Key {
    /// URL / CLI key, e.g. `km` (`?km=250000`, `--km 250000`).
    pub key: &'static str,
    /// Symbol as in the paper, e.g. `k_m`.
    pub symbol: &'static str,
    /// Short human label.
    pub label: &'static str,
    /// Display unit, e.g. `µm`.
    pub unit: &'static str,
    /// SI value = display value × scale (see [`Key::to_si`] for the exact conversion).
    pub scale: f64,
    /// Allowed range in display units, inclusive (enforced by [`Params::validate`]).
    pub min: f64,
    /// Upper bound of the allowed range, display units.
    pub max: f64,
    /// Suggested slider range (display units); a sub-range of `min..=max`.
    pub slider: (f64, f64),
    /// Slider step in display units.
    pub step: f64,
    /// Whole numbers only.
    pub integer: bool,
    /// Which UI panel.
    pub group: Group,
    /// Read the SI value.
    pub get: fn(&Params) -> f64,
    /// Write the SI value.
    pub set: fn(&mut Params, f64),
}

impl std::fmt::Debug for Key {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Key")
            .field("key", &self.key)
            .field("unit", &self.unit)
            .field("min", &self.min)
            .field("max", &self.max)
            .finish()
    }
}

impl Key {
    /// The key's value in display units.
    pub fn display(&self, p: &Params) -> f64 {
        self.from_si((self.get)(p))
    }

    /// Display value → SI. Sub-unit scales divide by their exact reciprocal (1e6, not
    /// × 1e-6, which is inexact), so `--xn -30` is bit-identical to the literal `-30e-6`.
    pub fn to_si(&self, display: f64) -> f64 {
        if self.scale < 1.0 {
            display / (1.0 / self.scale).round()
        } else {
            display * self.scale
        }
    }

    /// SI → display value.
    pub fn from_si(&self, si: f64) -> f64 {
        if self.scale < 1.0 {
            si * (1.0 / self.scale).round()
        } else {
            si / self.scale
        }
    }

    /// The default value in display units.
    pub fn default_display(&self) -> f64 {
        self.display(&Params::default())
    }

    /// Check a display-unit value against this key's own rules (finite, range, integer).
    pub fn check(&self, value: f64) -> Result<(), ParamError> {
        if !value.is_finite() {
            return Err(ParamError::NotFinite { key: self.key });
        }
        if self.integer && value.fract() != 0.0 {
            return Err(ParamError::NotInteger {
                key: self.key,
                value,
            });
        }
        // Compare with a relative slack so that values printed from SI round-trip.
        let slack = 1e-9 * self.max.abs().max(self.min.abs()).max(1.0);
        if value < self.min - slack || value > self.max + slack {
            return Err(ParamError::OutOfRange {
                key: self.key,
                value,
                min: self.min,
                max: self.max,
                unit: self.unit,
            });
        }
        Ok(())
    }

    /// Parse display-unit text (plain decimal or exponent notation, no hex, no NaN/inf).
    pub fn parse(&self, text: &str) -> Result<f64, ParamError> {
        let t = text.trim();
        let plain = !t.is_empty()
            && t.len() <= 64
            && t.chars()
                .all(|c| c.is_ascii_digit() || matches!(c, '+' | '-' | '.' | 'e' | 'E'));
        let not_a_number = || ParamError::NotANumber {
            key: self.key,
            text: t.chars().take(40).collect(),
        };
        if !plain {
            return Err(not_a_number());
        }
        let v: f64 = t.parse().map_err(|_| not_a_number())?;
        if !v.is_finite() {
            return Err(ParamError::NotFinite { key: self.key });
        }
        // `-0` is a valid zero.
        Ok(if v == 0.0 { 0.0 } else { v })
    }
}

macro_rules! key {
    ($key:literal, $sym:literal, $label:literal, $unit:literal, $scale:expr,
     $min:expr, $max:expr, slider $slo:expr, $shi:expr, step $step:expr, $group:ident, $field:ident) => {
        Key {
            key: $key,
            symbol: $sym,
            label: $label,
            unit: $unit,
            scale: $scale,
            min: $min,
            max: $max,
            slider: ($slo, $shi),
            step: $step,
            integer: false,
            group: Group::$group,
            get: |p| p.$field,
            set: |p, v| p.$field = v,
        }
    };
}

/// The one table of parameter keys, display units and allowed ranges.
///
/// Order is the order of the UI's controls. Keys are the URL query keys and the
/// CLI flags (`--km 250000`, `?km=250000`).
pub const KEYS: &[Key] = &[
    key!("km", "k_m", "membrane stiffness", "N/m", 1.0, 1e4, 1e7, slider 5e4, 6e5, step 1e3, Main, km),
    key!("xn", "x_n", "nozzle preload (initial membrane–nozzle distance)", "µm", 1e-6, -200.0, 200.0, slider -40.0, 10.0, step 0.5, Main, xn),
    key!("xbp", "x_bp", "by-pass distance", "µm", 1e-6, 0.5, 100.0, slider 1.0, 30.0, step 0.5, Advanced, xbp),
    key!("ps", "P_s", "supply pressure (absolute)", "MPa", 1e6, 0.15, 1.5, slider 0.2, 1.0, step 0.005, Advanced, ps),
    key!("pa", "P_a", "ambient pressure", "kPa", 1e3, 50.0, 120.0, slider 80.0, 110.0, step 0.025, Advanced, pa),
    key!("v1", "V_1", "valve chamber volume", "mm³", 1e-9, 1.0, 1e5, slider 10.0, 1000.0, step 1.0, Advanced, v1),
    key!("dn", "d_n", "valve nozzle diameter", "mm", 1e-3, 0.05, 3.0, slider 0.1, 1.5, step 0.01, Advanced, dn),
    key!("dm", "d_m", "membrane diameter", "mm", 1e-3, 1.0, 50.0, slider 2.0, 20.0, step 0.1, Advanced, dm),
    key!("s", "s", "membrane thickness (display only)", "mm", 1e-3, 0.01, 2.0, slider 0.02, 0.5, step 0.01, Advanced, s),
    key!("dp", "d_p", "orifice diameter", "mm", 1e-3, 0.05, 5.0, slider 0.1, 2.0, step 0.01, Advanced, dp),
    key!("pad_a", "A", "pad length", "mm", 1e-3, 5.0, 500.0, slider 20.0, 200.0, step 1.0, Advanced, pad_a),
    key!("pad_b", "B", "pad depth", "mm", 1e-3, 5.0, 500.0, slider 10.0, 200.0, step 1.0, Advanced, pad_b),
    key!("sup_a", "a", "grooved rectangle length (a < A)", "mm", 1e-3, 1.0, 499.0, slider 5.0, 190.0, step 0.5, Advanced, sup_a),
    key!("sup_b", "b", "grooved rectangle depth (b < B)", "mm", 1e-3, 1.0, 499.0, slider 5.0, 190.0, step 0.5, Advanced, sup_b),
    Key {
        key: "n",
        symbol: "n",
        label: "number of orifices",
        unit: "",
        scale: 1.0,
        min: 1.0,
        max: 16.0,
        slider: (1.0, 16.0),
        step: 1.0,
        integer: true,
        group: Group::Advanced,
        get: |p| f64::from(p.n),
        // Out-of-range counts saturate into u32 and are then refused by `validate`.
        set: |p, v| p.n = v.round().clamp(0.0, f64::from(u32::MAX)) as u32,
    },
    key!("wg", "w_g", "groove width", "mm", 1e-3, 0.01, 2.0, slider 0.05, 1.0, step 0.01, Advanced, wg),
    key!("hg", "h_g", "groove depth", "mm", 1e-3, 0.001, 1.0, slider 0.01, 0.3, step 0.005, Advanced, hg),
    key!("temp", "T", "temperature", "K", 1.0, 200.0, 400.0, slider 250.0, 350.0, step 1.0, Advanced, temp),
    key!("mu", "µ", "air viscosity", "µPa·s", 1e-6, 5.0, 50.0, slider 10.0, 30.0, step 0.01, Advanced, mu),
    key!("r", "R", "gas constant", "J/(kg·K)", 1.0, 100.0, 1000.0, slider 200.0, 400.0, step 1.0, Advanced, gas_r),
    key!("kt", "K_T", "temperature factor of eq 3/6", "", 1.0, 0.5, 1.5, slider 0.9, 1.1, step 0.0005, Advanced, kt),
    key!("bc", "b_c", "critical pressure ratio", "", 1.0, 0.1, 0.9, slider 0.3, 0.7, step 0.001, Advanced, bc),
    key!("mass", "M", "moving mass", "kg", 1.0, 0.01, 100.0, slider 0.05, 20.0, step 0.01, Advanced, mass),
    key!("hc", "h_c", "contact height (touchdown)", "µm", 1e-6, 0.05, 5.0, slider 0.1, 2.0, step 0.05, Advanced, h_contact),
];

/// The table row for `key`, if any.
pub fn key(key: &str) -> Option<&'static Key> {
    KEYS.iter().find(|k| k.key == key)
}

/// A quantity the model reports (an output, not a parameter): its name at the edges and
/// its display unit, with the one conversion from SI. The output side of [`KEYS`]: model
/// structs hold SI only; the CLI, the lessons, the page and the charts convert here.
#[derive(Debug, Clone, Copy)]
pub struct OutputKey {
    /// CSV column / JSON field / lesson quantity name, e.g. `flow_nl_min`.
    pub key: &'static str,
    /// Symbol, e.g. `Q`.
    pub symbol: &'static str,
    /// Short human label.
    pub label: &'static str,
    /// Display unit, e.g. `Nl/min`.
    pub unit: &'static str,
    /// SI value → display value for a gas of constant `gas_r` \[J/(kg K)\].
    convert: fn(gas_r: f64, si: f64) -> f64,
}

impl OutputKey {
    /// SI → display value for the gas of `params`.
    pub fn from_si(&self, params: &Params, si: f64) -> f64 {
        self.from_si_gas(params.gas_r, si)
    }

    /// SI → display value for a gas of constant `gas_r` \[J/(kg K)\] (where only the gas
    /// is known, e.g. a chart scene).
    pub fn from_si_gas(&self, gas_r: f64, si: f64) -> f64 {
        (self.convert)(gas_r, si)
    }
}

/// Air consumption Q: a mass flow \[kg/s\] shown in normal litres per minute (ANR:
/// 20 °C, 100 kPa), which depend on the gas through its density ρ_ANR = 100 kPa/(R·293.15 K).
pub const AIR_CONSUMPTION: OutputKey = OutputKey {
    key: "flow_nl_min",
    symbol: "Q",
    label: "air consumption (ANR: 20 °C, 100 kPa)",
    unit: "Nl/min",
    convert: |gas_r, g| g / rho_anr(gas_r) * 1e3 * 60.0,
};

/// Air density at ANR (20 °C, 100 kPa) \[kg/m³\] for gas constant `r`. Defined here,
/// beside the key that converts flows with it, so that the circuit depends on the
/// parameters and never the other way round (re-exported as `circuit::rho_anr`).
pub fn rho_anr(r: f64) -> f64 {
    1e5 / (r * 293.15)
}

/// Shortest text of `v` rounded to 12 significant digits (so 25.000000000000004 → "25").
/// The one number format of links and default comparisons (re-exported as
/// `query::format_number`, where links are written).
pub fn format_number(v: f64) -> String {
    let rounded: f64 = format!("{v:.11e}").parse().unwrap_or(v);
    let rounded = if rounded == 0.0 { 0.0 } else { rounded };
    format!("{rounded}")
}

/// Comma-separated list of all keys (for error messages).
pub fn known_keys() -> String {
    KEYS.iter().map(|k| k.key).collect::<Vec<_>>().join(", ")
}

impl Params {
    /// Check every field against its key's range and the cross-field rules of MODEL.md §2.
    /// The first violation is returned.
    pub fn validate(&self) -> Result<(), ParamError> {
        for k in KEYS {
            k.check(k.display(self))?;
        }
        if self.pa >= self.ps {
            return Err(ParamError::Inconsistent {
                key: "ps",
                rule: "supply pressure must be above ambient (Pa < Ps)",
            });
        }
        if self.sup_a >= self.pad_a {
            return Err(ParamError::Inconsistent {
                key: "sup_a",
                rule: "grooved rectangle must be shorter than the pad (a < A)",
            });
        }
        if self.sup_b >= self.pad_b {
            return Err(ParamError::Inconsistent {
                key: "sup_b",
                rule: "grooved rectangle must be shallower than the pad (b < B)",
            });
        }
        Ok(())
    }

    /// Set `key` from display-unit text, checking that key's own rules
    /// (cross-field rules are left to [`Params::validate`]).
    pub fn set_text(&mut self, key: &str, text: &str) -> Result<(), ParamError> {
        let k = self::key(key).ok_or_else(|| ParamError::UnknownKey {
            key: key.chars().take(40).collect(),
            known: known_keys(),
        })?;
        let v = k.parse(text)?;
        self.set_display(k, v)
    }

    /// Set a key from a display-unit value, checking that key's own rules.
    pub fn set_display(&mut self, k: &Key, value: f64) -> Result<(), ParamError> {
        k.check(value)?;
        (k.set)(self, k.to_si(value));
        Ok(())
    }

    /// Membrane area A_m = π d_m² / 4 \[m²\].
    pub fn membrane_area(&self) -> f64 {
        std::f64::consts::PI * self.dm * self.dm / 4.0
    }

    /// Keys whose value differs from the default as written in a link (12 significant
    /// digits, [`format_number`]), with display values. Comparing the text
    /// keeps encoding stable: a value that prints like the default is the default.
    pub fn non_defaults(&self) -> Vec<(&'static Key, f64)> {
        let d = Params::default();
        KEYS.iter()
            .filter(|k| format_number(k.display(self)) != format_number(k.display(&d)))
            .map(|k| (k, k.display(self)))
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_valid_and_inside_every_range() {
        Params::default().validate().unwrap();
        for k in KEYS {
            let d = k.default_display();
            assert!(k.min <= d && d <= k.max, "{} default {d} outside", k.key);
            assert!(
                k.min <= k.slider.0 && k.slider.1 <= k.max,
                "{} slider",
                k.key
            );
        }
    }

    #[test]
    fn keys_are_unique() {
        let mut names: Vec<_> = KEYS.iter().map(|k| k.key).collect();
        names.sort_unstable();
        names.dedup();
        assert_eq!(names.len(), KEYS.len());
    }

    #[test]
    fn set_text_converts_units() {
        let mut p = Params::default();
        p.set_text("xn", "-30").unwrap();
        assert!((p.xn + 30e-6).abs() < 1e-18);
        p.set_text("ps", "0.6").unwrap();
        assert!((p.ps - 6e5).abs() < 1e-9);
        p.set_text("v1", "120").unwrap();
        assert!((p.v1 - 1.2e-7).abs() < 1e-20);
    }

    #[test]
    fn rejections_name_the_key() {
        let mut p = Params::default();
        let e = p.set_text("km", "abc").unwrap_err();
        assert_eq!(e.key(), "km");
        let e = p.set_text("km", "0x10").unwrap_err();
        assert!(matches!(e, ParamError::NotANumber { key: "km", .. }));
        let e = p.set_text("km", "1e400").unwrap_err();
        assert!(matches!(e, ParamError::NotFinite { key: "km" }));
        let e = p.set_text("km", "NaN").unwrap_err();
        assert_eq!(e.key(), "km");
        let e = p.set_text("km", "-5").unwrap_err();
        assert!(matches!(e, ParamError::OutOfRange { key: "km", .. }));
        let e = p.set_text("n", "2.5").unwrap_err();
        assert!(matches!(e, ParamError::NotInteger { key: "n", .. }));
        let e = p.set_text("bogus", "1").unwrap_err();
        assert!(matches!(e, ParamError::UnknownKey { .. }));
        assert!(e.to_string().contains("bogus"));
    }

    #[test]
    fn cross_field_rules() {
        let p = Params {
            sup_a: 70e-3,
            ..Params::default()
        };
        assert_eq!(p.validate().unwrap_err().key(), "sup_a");
        let p = Params {
            sup_b: 30e-3,
            ..Params::default()
        };
        assert_eq!(p.validate().unwrap_err().key(), "sup_b");
        let p = Params {
            pa: 100e3,
            ps: 0.16e6,
            ..Params::default()
        };
        p.validate().unwrap();
        let p = Params {
            pa: 120e3,
            ps: 0.15e6,
            ..Params::default()
        };
        p.validate().unwrap();
        let p = Params {
            pa: 120e3,
            ps: 0.1e6,
            ..Params::default()
        };
        assert!(p.validate().is_err());
    }

    #[test]
    fn air_consumption_is_normal_litres_per_minute_of_the_gas() {
        // 1 g/s of air (R = 287) at ANR, ρ = 1.1885 kg/m³: 50.48 Nl/min.
        let p = Params::default();
        let q = AIR_CONSUMPTION.from_si(&p, 1e-3);
        assert!(
            (q - 1e-3 / (1e5 / (287.0 * 293.15)) * 6e4).abs() < 1e-12,
            "{q}"
        );
        assert!((q - 50.48).abs() < 0.01, "{q}");
        // A lighter gas (larger R) is less dense at ANR: more litres for the same mass.
        let light = Params {
            gas_r: 2.0 * p.gas_r,
            ..p
        };
        assert_eq!(AIR_CONSUMPTION.from_si(&light, 1e-3), 2.0 * q);
        assert_eq!(AIR_CONSUMPTION.from_si_gas(p.gas_r, 1e-3), q);
        assert_eq!(AIR_CONSUMPTION.unit, "Nl/min");
    }

    #[test]
    fn negative_zero_is_zero() {
        let mut p = Params::default();
        p.set_text("xn", "-0").unwrap();
        assert_eq!(p.xn.to_bits(), 0.0f64.to_bits());
    }
}
