//! Presets that reproduce the paper's figures (MODEL.md §7), by name. A preset is a
//! primary parameter set plus the family of curves its figure draws.

use crate::params::Params;
use serde::Serialize;

/// One curve of a preset's family.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Member {
    /// Legend label, e.g. `x_n = −30 µm`.
    pub label: String,
    /// The parameters of this curve.
    pub params: Params,
}

/// A named configuration from the paper.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Preset {
    /// Name (`fig7`, `fig10`, `fig11`).
    pub name: &'static str,
    /// What it shows.
    pub description: &'static str,
    /// The primary configuration (what `--preset` selects, what the sliders show).
    pub params: Params,
    /// The family drawn together (includes the primary one).
    pub family: Vec<Member>,
    /// Step force of the figure's step test \[N\] (negative = load removed), if any.
    pub step_n: Option<f64>,
}

/// Names of all presets.
pub const NAMES: &[&str] = &["fig7", "fig10", "fig11"];

/// The preset called `name`.
pub fn preset(name: &str) -> Option<Preset> {
    let base = Params::default();
    match name {
        "fig7" => {
            let with = |xn_um: f64| Params {
                km: 1.8e5,
                xn: xn_um / 1e6,
                ..base
            };
            Some(Preset {
                name: "fig7",
                description: "k_m 1.8e5 N/m, x_n 0 / −10 / −20 / −30 µm: regulation appears as x_n goes negative; negative stiffness at −20 and −30 µm",
                params: with(-30.0),
                family: [0.0, -10.0, -20.0, -30.0]
                    .iter()
                    .map(|&x| Member { label: format!("x_n = {x} µm").replace('-', "−"), params: with(x) })
                    .collect(),
                step_n: None,
            })
        }
        "fig10" => {
            let with = |km: f64| Params {
                km,
                xn: -25e-6,
                ..base
            };
            Some(Preset {
                name: "fig10",
                description: "x_n −25 µm, k_m 1.5e5 / 2.5e5 / 3e5 N/m: tuning k_m removes the S-bend, quasi-static infinite stiffness near 3e5 N/m",
                params: with(3e5),
                family: [1.5e5, 2.5e5, 3e5]
                    .iter()
                    .map(|&k| Member { label: format!("k_m = {:.2e} N/m", k), params: with(k) })
                    .collect(),
                step_n: None,
            })
        }
        "fig11" => {
            let p = Params {
                km: 1.15e5,
                xn: -17.5e-6,
                ..base
            };
            Some(Preset {
                name: "fig11",
                description: "k_m 1.15e5 N/m, x_n −17.5 µm: wide regulation zone with negative stiffness, yet a stable response to a −20 N step",
                params: p,
                family: vec![Member { label: "k_m = 1.15e5 N/m, x_n = −17.5 µm".into(), params: p }],
                step_n: Some(-20.0),
            })
        }
        _ => None,
    }
}
