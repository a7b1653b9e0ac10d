//! Linear stability of an equilibrium (MODEL.md §6): eigenvalues of the Jacobian of the
//! four-state system (three states for the passive pad, P1 ≡ Ps), the stable flag along
//! a steady curve, and the critical moving mass where the least-damped pair crosses the
//! imaginary axis. The equilibrium does not depend on M; only the Jacobian's
//! ∂(dv/dt)/∂P0 = (∂F/∂P0)/M does, so the scan over M re-uses one Jacobian.

use super::eigen::{eigenvalues, Complex};
use super::jacobian::{jacobian, passive_jacobian, Jacobian};
use super::{check, positive_range, DynamicsError};
use crate::circuit::Circuit;
use crate::ode::State;
use crate::params::Params;
use crate::steady::{point_at_load, CurvePoint, SteadyCurve, Zone};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// The mass range and resolution of the critical-mass search.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct MassScan {
    /// Smallest mass \[kg\].
    pub lo_kg: f64,
    /// Largest mass \[kg\].
    pub hi_kg: f64,
    /// Log-spaced masses tried before bisecting (the first change of stability is refined).
    pub points: usize,
    /// Relative width at which the bisection stops \[-\].
    pub rel_tol: f64,
}

impl Default for MassScan {
    fn default() -> Self {
        MassScan {
            lo_kg: 0.01,
            hi_kg: 100.0,
            points: 81,
            rel_tol: 1e-6,
        }
    }
}

impl MassScan {
    /// Check every field, naming the first bad one.
    pub fn validate(&self) -> Result<(), DynamicsError> {
        positive_range(
            ("lo_kg", self.lo_kg),
            ("hi_kg", self.hi_kg),
            "must be finite and above lo_kg",
        )?;
        check(self.points >= 2, "points", "must be at least 2")?;
        check(
            self.rel_tol > 0.0 && self.rel_tol < 1.0,
            "rel_tol",
            "must lie in (0, 1)",
        )?;
        Ok(())
    }
}

/// Where stability changes with the moving mass.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum CriticalMass {
    /// The least-damped pair crosses the imaginary axis at `mass_kg`: the first change of
    /// stability from the light end of the scan.
    Crossing {
        /// Critical mass \[kg\].
        mass_kg: f64,
        /// Frequency of the crossing pair, |Im λ|/2π \[Hz\].
        frequency_hz: f64,
        /// True if lighter masses are the stable ones (the usual case).
        stable_below: bool,
    },
    /// Every mass in the scan is stable.
    StableForAll {
        /// Scan range \[kg\].
        lo_kg: f64,
        /// Scan range \[kg\].
        hi_kg: f64,
    },
    /// Every mass in the scan is unstable.
    UnstableForAll {
        /// Scan range \[kg\].
        lo_kg: f64,
        /// Scan range \[kg\].
        hi_kg: f64,
    },
}

impl CriticalMass {
    /// The critical mass \[kg\], if stability changes inside the scan.
    pub fn mass_kg(&self) -> Option<f64> {
        match self {
            CriticalMass::Crossing { mass_kg, .. } => Some(*mass_kg),
            _ => None,
        }
    }

    /// One sentence for people, e.g. "stable for all masses in [0.01, 100] kg".
    pub fn note(&self) -> String {
        match *self {
            CriticalMass::Crossing { mass_kg, frequency_hz, stable_below } => format!(
                "{} above {mass_kg:.4} kg (a pair crosses the imaginary axis at {frequency_hz:.1} Hz)",
                if stable_below { "unstable" } else { "stable" }
            ),
            CriticalMass::StableForAll { lo_kg, hi_kg } => format!("stable for all masses in [{lo_kg}, {hi_kg}] kg"),
            CriticalMass::UnstableForAll { lo_kg, hi_kg } => format!("unstable for all masses in [{lo_kg}, {hi_kg}] kg"),
        }
    }
}

/// Linear stability of one equilibrium at the parameters' mass.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Stability {
    /// Eigenvalues \[1/s\], least damped first (4 for the valve-fed pad, 3 for the passive one).
    pub eigenvalues: Vec<Complex>,
    /// All real parts negative.
    pub stable: bool,
    /// The mass used \[kg\].
    pub mass_kg: f64,
    /// Where stability changes with the mass.
    pub critical_mass: CriticalMass,
}

/// The linearisation of one equilibrium, with the mass as a free parameter.
#[derive(Debug, Clone, Copy)]
struct Linear {
    system: System,
    /// The film's load area fc \[m²\]: ∂F/∂P0, the numerator of the mass's entry.
    fc: f64,
}

/// The Jacobian of the four-state system, or of the three-state passive pad.
#[derive(Debug, Clone, Copy)]
enum System {
    Valve(Jacobian),
    Passive([[f64; 3]; 3]),
}

impl Linear {
    fn at(c: &Circuit, p: &CurvePoint) -> Self {
        let s = State::at_rest(p);
        let system = if p.zone == Zone::Passive {
            System::Passive(passive_jacobian(c, &s))
        } else {
            System::Valve(jacobian(c, &s))
        };
        Linear { system, fc: c.fc }
    }

    /// Eigenvalues with moving mass `m` \[kg\]: only ∂(dv/dt)/∂P0 = (∂F/∂P0)/M changes.
    fn eigen(&self, m: f64) -> Result<Vec<Complex>, DynamicsError> {
        let w = match self.system {
            System::Valve(mut j) => {
                j[3][1] = self.fc / m;
                eigenvalues(&j).map(|w| w.to_vec())
            }
            System::Passive(mut j) => {
                j[2][0] = self.fc / m;
                eigenvalues(&j).map(|w| w.to_vec())
            }
        };
        w.map_err(|_| DynamicsError::Eigen)
    }

    /// The first change of stability over the masses of `scan` (see [`CriticalMass`]).
    fn critical_mass(&self, scan: &MassScan) -> Result<CriticalMass, DynamicsError> {
        let (llo, lhi) = (scan.lo_kg.ln(), scan.hi_kg.ln());
        let mass = |i: usize| {
            if i + 1 == scan.points {
                scan.hi_kg
            } else {
                (llo + (lhi - llo) * i as f64 / (scan.points - 1) as f64).exp()
            }
        };
        let stable_at = |m: f64| self.eigen(m).map(|w| is_stable(&w));
        let first = stable_at(scan.lo_kg)?;
        for i in 1..scan.points {
            if stable_at(mass(i))? == first {
                continue;
            }
            // Bisect in ln M between the last mass like the first and this one.
            let (mut a, mut b) = (mass(i - 1).ln(), mass(i).ln());
            while b - a > scan.rel_tol {
                let m = 0.5 * (a + b);
                if stable_at(m.exp())? == first {
                    a = m;
                } else {
                    b = m;
                }
            }
            let mass_kg = (0.5 * (a + b)).exp();
            let w = self.eigen(mass_kg)?;
            return Ok(CriticalMass::Crossing {
                mass_kg,
                frequency_hz: w[0].im.abs() / (2.0 * PI),
                stable_below: first,
            });
        }
        let (lo_kg, hi_kg) = (scan.lo_kg, scan.hi_kg);
        Ok(if first {
            CriticalMass::StableForAll { lo_kg, hi_kg }
        } else {
            CriticalMass::UnstableForAll { lo_kg, hi_kg }
        })
    }
}

fn is_stable(w: &[Complex]) -> bool {
    w.iter().all(|z| z.re < 0.0)
}

/// Eigenvalues \[1/s\] of the equilibrium `point` of `params` at the parameters' mass, least
/// damped first. A point of the passive curve (zone `Passive`) uses the 3-state system.
pub fn eigenvalues_at(params: &Params, point: &CurvePoint) -> Result<Vec<Complex>, DynamicsError> {
    let c = Circuit::new(params)?;
    Linear::at(&c, point).eigen(params.mass)
}

/// The critical mass of the equilibrium `point` (see [`CriticalMass`]).
pub fn critical_mass(
    params: &Params,
    point: &CurvePoint,
    scan: &MassScan,
) -> Result<CriticalMass, DynamicsError> {
    linearised(params, point, scan)?.critical_mass(scan)
}

/// The linearisation at `point`, once `scan` is valid.
fn linearised(
    params: &Params,
    point: &CurvePoint,
    scan: &MassScan,
) -> Result<Linear, DynamicsError> {
    scan.validate()?;
    let c = Circuit::new(params)?;
    Ok(Linear::at(&c, point))
}

/// Eigenvalues, stable flag and critical mass of the equilibrium `point`.
pub fn stability_at(
    params: &Params,
    point: &CurvePoint,
    scan: &MassScan,
) -> Result<Stability, DynamicsError> {
    let lin = linearised(params, point, scan)?;
    let w = lin.eigen(params.mass)?;
    Ok(Stability {
        stable: is_stable(&w),
        eigenvalues: w,
        mass_kg: params.mass,
        critical_mass: lin.critical_mass(scan)?,
    })
}

/// As [`stability_at`] for the equilibrium carrying `load_n` \[N\] (see [`point_at_load`]);
/// returns that equilibrium too.
pub fn stability_at_load(
    params: &Params,
    load_n: f64,
    scan: &MassScan,
) -> Result<(CurvePoint, Stability), DynamicsError> {
    let p = point_at_load(params, load_n)?;
    Ok((p, stability_at(params, &p, scan)?))
}

/// Dynamic stability (all real parts < 0) of every point of `curve` at the parameters'
/// mass. `curve` must have been traced with `params` (valve curve or passive curve).
pub fn stability_along(params: &Params, curve: &SteadyCurve) -> Result<Vec<bool>, DynamicsError> {
    let c = Circuit::new(params)?;
    curve
        .points
        .iter()
        .map(|p| Linear::at(&c, p).eigen(params.mass).map(|w| is_stable(&w)))
        .collect()
}
