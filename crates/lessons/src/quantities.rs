//! The named model quantities a lesson's text may insert: a plain serde map (numbers in
//! the display unit its name ends with, plus a few words from the model's own enums),
//! filled from model results. [`crate::compute`] runs the model for a step's state; the
//! page's worker, which already has these results, can fill the same map with the
//! `insert_*` methods.

use aeropad_model::dynamics::{CriticalMass, Outcome, Stability, Transient};
use aeropad_model::params::{Params, AIR_CONSUMPTION, KEYS};
use aeropad_model::steady::{CurvePoint, SteadyCurve, Zone};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// Whether a quantity is a number or a word.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Kind {
    /// A finite number in the unit of [`Quantity::unit`].
    Number,
    /// One of a few fixed words (e.g. the zone's name).
    Word,
}

/// What has to be computed to know a quantity (each group is one piece of model work).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Group {
    /// The parameters themselves (`p_<key>`, display units of the key table).
    Params,
    /// The operating point on the valve-fed curve.
    Point,
    /// The whole valve-fed curve: zones B and C, folds, maximum load.
    Curve,
    /// Eigenvalues and critical mass at the operating point.
    Stability,
    /// The step-force lab: static prediction and the transient.
    Lab,
    /// The passive pad (orifices fed from Ps) at the same load.
    Passive,
    /// The k_m at which the S-bend vanishes, for the state's x_n.
    TuneKm,
    /// The x_n at which the S-bend vanishes, for the state's k_m.
    TuneXn,
}

/// One row of the quantity table.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct Quantity {
    /// Name used in templates, e.g. `k_n_per_um`.
    pub name: &'static str,
    /// Unit (empty for counts and words).
    pub unit: &'static str,
    /// Number or word.
    pub kind: Kind,
    /// What must be computed for it.
    pub group: Group,
    /// What it is.
    pub doc: &'static str,
}

macro_rules! q {
    ($name:literal, $unit:literal, $kind:ident, $group:ident, $doc:literal) => {
        Quantity {
            name: $name,
            unit: $unit,
            kind: Kind::$kind,
            group: Group::$group,
            doc: $doc,
        }
    };
}

/// Every quantity a template may use, besides `p_<key>` for each key of
/// [`aeropad_model::params::KEYS`] (its value in the key's display unit).
#[rustfmt::skip]
pub const QUANTITIES: &[Quantity] = &[
    q!("load_n", "N", Number, Point, "operating load: the step's, else the middle of the curve's load span"),
    q!("h_um", "µm", Number, Point, "gap at the operating point"),
    q!("k_n_per_um", "N/µm", Number, Point, "static stiffness k = −dF/dh (negative: the pad rises when loaded)"),
    q!("k_passive_n_per_um", "N/µm", Number, Point, "the pad's share of k (eq 24: −∂F/∂h)"),
    q!("k_valve_n_per_um", "N/µm", Number, Point, "the valve's share of k (eq 24)"),
    q!("d_kg_per_s_pa", "kg/(s·Pa)", Number, Point, "denominator D of eq 24 (negative: on the S-bend's middle branch)"),
    q!("flow_nl_min", "Nl/min", Number, Point, "air consumption at the operating point"),
    q!("p1_mpa", "MPa", Number, Point, "valve chamber pressure P1 (absolute)"),
    q!("x_um", "µm", Number, Point, "membrane–nozzle distance x"),
    q!("zone", "", Word, Point, "zone of the operating point: bypass, regulation or saturation"),
    q!("max_load_n", "N", Number, Curve, "largest load on the valve-fed curve"),
    q!("b_h_um", "µm", Number, Curve, "gap at point B (the membrane leaves x_bp: regulation begins)"),
    q!("b_load_n", "N", Number, Curve, "load at point B"),
    q!("c_h_um", "µm", Number, Curve, "gap at point C (the air consumption peaks: saturation begins)"),
    q!("c_load_n", "N", Number, Curve, "load at point C"),
    q!("c_flow_nl_min", "Nl/min", Number, Curve, "air consumption at point C (its maximum after B)"),
    q!("regulation_um", "µm", Number, Curve, "width of the regulation zone in gap, h_B − h_C"),
    q!("regulation_n", "N", Number, Curve, "width of the regulation zone in load, F_C − F_B"),
    q!("folds", "", Number, Curve, "number of folds (points of infinite stiffness) on the curve"),
    q!("fold1_h_um", "µm", Number, Curve, "gap at the first fold (largest gap)"),
    q!("fold1_load_n", "N", Number, Curve, "load at the first fold"),
    q!("fold2_h_um", "µm", Number, Curve, "gap at the second fold"),
    q!("fold2_load_n", "N", Number, Curve, "load at the second fold"),
    q!("k_min_n_per_um", "N/µm", Number, Curve, "least stiffness in the regulation zone (folds excluded)"),
    q!("k_max_n_per_um", "N/µm", Number, Curve, "largest stiffness in the regulation zone (folds excluded)"),
    q!("k_max_load_n", "N", Number, Curve, "load where the regulation zone is stiffest (folds excluded)"),
    q!("stable", "", Word, Stability, "dynamics at the operating point and the step's mass: stable or unstable"),
    q!("mass_kg", "kg", Number, Stability, "moving mass used"),
    q!("critical_mass_kg", "kg", Number, Stability, "mass at which stability changes (scan 0.01–100 kg)"),
    q!("critical_hz", "Hz", Number, Stability, "frequency of the pair that crosses at the critical mass"),
    q!("damping_per_s", "1/s", Number, Stability, "decay rate −Re λ of the least-damped eigenvalue (negative: grows)"),
    q!("growth_per_s", "1/s", Number, Stability, "growth rate Re λ of the least-damped eigenvalue (positive: unstable)"),
    q!("osc_hz", "Hz", Number, Stability, "frequency |Im λ|/2π of the least-damped eigenvalue"),
    q!("step_n", "N", Number, Lab, "the lab's load step ΔF (negative: load removed)"),
    q!("target_load_n", "N", Number, Lab, "load after the step, F + ΔF"),
    q!("h_after_um", "µm", Number, Lab, "static prediction: the gap that carries F + ΔF"),
    q!("dh_um", "µm", Number, Lab, "static change of gap h_after − h (positive: the pad ends higher)"),
    q!("h_peak_um", "µm", Number, Lab, "largest gap during the transient"),
    q!("h_low_um", "µm", Number, Lab, "smallest gap during the transient"),
    q!("h_end_um", "µm", Number, Lab, "gap at the end of the run"),
    q!("run_ms", "ms", Number, Lab, "duration of the lab's run"),
    q!("outcome", "", Word, Lab, "how the run ended: settled, still moving, touchdown or lift-off"),
    q!("passive_h_um", "µm", Number, Passive, "gap of the passive pad (no valve) carrying the same load"),
    q!("passive_k_n_per_um", "N/µm", Number, Passive, "stiffness of the passive pad at that load"),
    q!("passive_flow_nl_min", "Nl/min", Number, Passive, "air consumption of the passive pad at that load"),
    q!("passive_h_after_um", "µm", Number, Passive, "gap of the passive pad carrying F + ΔF"),
    q!("passive_dh_um", "µm", Number, Passive, "change of the passive pad's gap for the step"),
    q!("km_threshold_n_per_m", "N/m", Number, TuneKm, "k_m at which the S-bend vanishes for this x_n"),
    q!("xn_threshold_um", "µm", Number, TuneXn, "x_n at which the S-bend vanishes for this k_m"),
];

/// Prefix of the parameter quantities (`p_km`, `p_xn`, …).
pub const PARAM_PREFIX: &str = "p_";

/// The table row of the quantity `name`, if it is one (for `p_<key>` a row made from
/// the key table, whose `name` is the key).
pub fn quantity_info(name: &str) -> Option<Quantity> {
    if let Some(q) = QUANTITIES.iter().find(|q| q.name == name) {
        return Some(*q);
    }
    let key = name.strip_prefix(PARAM_PREFIX)?;
    KEYS.iter().find(|k| k.key == key).map(|k| Quantity {
        name: k.key,
        unit: k.unit,
        kind: Kind::Number,
        group: Group::Params,
        doc: k.label,
    })
}

/// The named numbers and words at one state. Numbers are finite; a quantity the model
/// could not give at this state is in `unavailable` with the reason.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Quantities {
    /// Finite numbers by name, in the unit the name says.
    pub numbers: BTreeMap<String, f64>,
    /// Words by name (zone, stable, outcome).
    pub words: BTreeMap<String, String>,
    /// Quantities without a value here, with the reason.
    pub unavailable: BTreeMap<String, String>,
}

const UM: f64 = 1e6;
const N_PER_UM: f64 = 1e-6;

impl Quantities {
    /// Set number `name` (a non-finite value becomes unavailable).
    pub fn set(&mut self, name: &str, v: f64) {
        if v.is_finite() {
            self.numbers.insert(name.into(), v);
            self.unavailable.remove(name);
        } else {
            self.numbers.remove(name);
            self.unavailable.insert(name.into(), "not finite".into());
        }
    }

    /// Mark `name` as having no value here, and why.
    pub fn set_unavailable(&mut self, name: &str, reason: impl Into<String>) {
        self.numbers.remove(name);
        self.unavailable.insert(name.into(), reason.into());
    }

    fn word(&mut self, name: &str, w: &str) {
        self.words.insert(name.into(), w.into());
    }

    /// `p_<key>` for every key, in display units.
    pub fn insert_params(&mut self, p: &Params) {
        for k in KEYS {
            self.set(&format!("{PARAM_PREFIX}{}", k.key), k.display(p));
        }
    }

    /// The operating point's quantities ([`Group::Point`]) on the curve of `params`.
    pub fn insert_point(&mut self, params: &Params, p: &CurvePoint) {
        self.set("load_n", p.load);
        self.set("h_um", p.h * UM);
        self.set("k_n_per_um", p.stiffness * N_PER_UM);
        self.set("k_passive_n_per_um", p.k_passive * N_PER_UM);
        self.set("k_valve_n_per_um", p.k_valve * N_PER_UM);
        self.set("d_kg_per_s_pa", p.denominator);
        self.set("flow_nl_min", AIR_CONSUMPTION.from_si(params, p.flow));
        self.set("p1_mpa", p.p1 * 1e-6);
        self.set("x_um", p.x * UM);
        self.word("zone", p.zone.as_str());
    }

    /// The quantities ([`Group::Curve`]) of the curve `c` of `params`.
    pub fn insert_curve(&mut self, params: &Params, c: &SteadyCurve) {
        let pts = &c.points;
        self.set("max_load_n", c.load_span().1);
        let b = c.b.and_then(|i| pts.get(i));
        let cc = c.c.and_then(|i| pts.get(i));
        for (tag, p) in [("b", b), ("c", cc)] {
            match p {
                Some(p) => {
                    self.set(&format!("{tag}_h_um"), p.h * UM);
                    self.set(&format!("{tag}_load_n"), p.load);
                }
                None => {
                    let why = format!("the curve has no point {}", tag.to_uppercase());
                    self.set_unavailable(&format!("{tag}_h_um"), why.clone());
                    self.set_unavailable(&format!("{tag}_load_n"), why);
                }
            }
        }
        match (b, cc) {
            (Some(b), Some(c)) => {
                self.set("c_flow_nl_min", AIR_CONSUMPTION.from_si(params, c.flow));
                self.set("regulation_um", (b.h - c.h) * UM);
                self.set("regulation_n", c.load - b.load);
            }
            _ => {
                for n in ["c_flow_nl_min", "regulation_um", "regulation_n"] {
                    self.set_unavailable(n, "the curve has no regulation zone B–C");
                }
            }
        }
        self.set("folds", c.folds.len() as f64);
        for (i, tag) in ["fold1", "fold2"].iter().enumerate() {
            match c.folds.get(i).and_then(|&j| pts.get(j)) {
                Some(p) => {
                    self.set(&format!("{tag}_h_um"), p.h * UM);
                    self.set(&format!("{tag}_load_n"), p.load);
                }
                None => {
                    let why = format!("the curve has {} fold(s)", c.folds.len());
                    self.set_unavailable(&format!("{tag}_h_um"), why.clone());
                    self.set_unavailable(&format!("{tag}_load_n"), why);
                }
            }
        }
        let reg = pts
            .iter()
            .filter(|p| p.zone == Zone::Regulation && !p.fold && p.stiffness.is_finite());
        let lo = reg
            .clone()
            .min_by(|a, b| a.stiffness.total_cmp(&b.stiffness));
        let hi = reg.max_by(|a, b| a.stiffness.total_cmp(&b.stiffness));
        if let (Some(lo), Some(hi)) = (lo, hi) {
            self.set("k_min_n_per_um", lo.stiffness * N_PER_UM);
            self.set("k_max_n_per_um", hi.stiffness * N_PER_UM);
            self.set("k_max_load_n", hi.load);
        } else {
            for n in ["k_min_n_per_um", "k_max_n_per_um", "k_max_load_n"] {
                self.set_unavailable(n, "the curve has no regulation zone");
            }
        }
    }

    /// Stability at the operating point ([`Group::Stability`]).
    pub fn insert_stability(&mut self, s: &Stability) {
        self.word("stable", if s.stable { "stable" } else { "unstable" });
        self.set("mass_kg", s.mass_kg);
        match s.critical_mass {
            CriticalMass::Crossing {
                mass_kg,
                frequency_hz,
                ..
            } => {
                self.set("critical_mass_kg", mass_kg);
                self.set("critical_hz", frequency_hz);
            }
            other => {
                self.set_unavailable("critical_mass_kg", other.note());
                self.set_unavailable("critical_hz", other.note());
            }
        }
        match s.eigenvalues.first() {
            Some(w) => {
                self.set("damping_per_s", -w.re);
                self.set("growth_per_s", w.re);
                self.set("osc_hz", w.im.abs() / (2.0 * std::f64::consts::PI));
            }
            None => {
                self.set_unavailable("damping_per_s", "no eigenvalues");
                self.set_unavailable("growth_per_s", "no eigenvalues");
                self.set_unavailable("osc_hz", "no eigenvalues");
            }
        }
    }

    /// The lab ([`Group::Lab`]): the operating point `op`, the step, the static
    /// prediction for F + ΔF (`None`: no equilibrium carries it) and the run.
    pub fn insert_lab(
        &mut self,
        op: &CurvePoint,
        step_n: f64,
        prediction: Option<&CurvePoint>,
        run: &Transient,
        run_s: f64,
    ) {
        let target = op.load + step_n;
        self.set("step_n", step_n);
        self.set("target_load_n", target);
        self.set("run_ms", run_s * 1e3);
        match prediction {
            Some(p) => {
                self.set("h_after_um", p.h * UM);
                self.set("dh_um", (p.h - op.h) * UM);
            }
            None => {
                let why = format!("no equilibrium carries {target:.1} N");
                self.set_unavailable("h_after_um", why.clone());
                self.set_unavailable("dh_um", why);
            }
        }
        let gaps = run.samples.iter().map(|s| s.h * UM);
        let (lo, hi) = gaps.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), h| {
            (lo.min(h), hi.max(h))
        });
        self.set("h_peak_um", hi);
        self.set("h_low_um", lo);
        match run.samples.last() {
            Some(s) => self.set("h_end_um", s.h * UM),
            None => self.set_unavailable("h_end_um", "the run has no samples"),
        }
        let outcome = match run.outcome {
            Outcome::Settled => "settled",
            Outcome::TimeUp => "still moving",
            Outcome::Touchdown { .. } => "touchdown",
            Outcome::LiftOff { .. } => "lift-off",
        };
        self.word("outcome", outcome);
    }

    /// Render-ready check: the value of number `name`, if any.
    pub fn number(&self, name: &str) -> Option<f64> {
        self.numbers.get(name).copied()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_are_unique_and_say_their_unit() {
        // A name given twice would find its first row, not the second.
        for q in QUANTITIES {
            assert_eq!(quantity_info(q.name), Some(*q), "{}", q.name);
        }
        let suffix = [
            ("N", "_n"),
            ("µm", "_um"),
            ("N/µm", "_n_per_um"),
            ("Nl/min", "_nl_min"),
            ("MPa", "_mpa"),
            ("kg", "_kg"),
            ("Hz", "_hz"),
            ("1/s", "_per_s"),
            ("ms", "_ms"),
            ("N/m", "_n_per_m"),
            ("kg/(s·Pa)", "_kg_per_s_pa"),
        ];
        for q in QUANTITIES {
            if let Some((_, s)) = suffix.iter().find(|(u, _)| *u == q.unit) {
                assert!(q.name.ends_with(s), "{} should end with {s}", q.name);
            } else {
                assert!(
                    q.unit.is_empty(),
                    "{}: unit {} has no suffix rule",
                    q.name,
                    q.unit
                );
            }
        }
    }

    #[test]
    fn parameter_quantities_come_from_the_key_table() {
        let q = quantity_info("p_km").unwrap();
        assert_eq!((q.unit, q.group), ("N/m", Group::Params));
        assert!(quantity_info("p_bogus").is_none());
        let mut qs = Quantities::default();
        qs.insert_params(&aeropad_model::Params::default());
        assert_eq!(qs.number("p_xn"), Some(-20.0));
        assert_eq!(qs.numbers.len(), KEYS.len());
    }

    #[test]
    fn non_finite_numbers_are_unavailable_not_stored() {
        let mut qs = Quantities::default();
        qs.set("k_n_per_um", f64::INFINITY);
        assert!(qs.numbers.is_empty());
        assert_eq!(qs.unavailable["k_n_per_um"], "not finite");
        qs.set("k_n_per_um", 3.0);
        assert!(qs.unavailable.is_empty());
        // Plain serde: the page gets the same map from its worker.
        let json = serde_json::to_string(&qs).unwrap();
        assert_eq!(serde_json::from_str::<Quantities>(&json).unwrap(), qs);
    }
}
