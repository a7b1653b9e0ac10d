//! Dynamic stiffness K(jω) = −ΔF/Δh of the pad linearised about an equilibrium, with
//! the gap forced harmonically (Δh e^{jωt}, Δv = jω Δh): the pressure states (P1, P0;
//! P0 alone for the passive pad) respond through their linear equations, and
//! K = −(∂F/∂P0)·ΔP0/Δh. The moving mass does not enter (h is imposed).
//!
//! Limits: ω → 0 gives the static stiffness of the curve (eq 24); ω → ∞ freezes the
//! orifice and film flows and leaves the gas trapped in V2 = A B h + V_g, compressed
//! isothermally by the squeeze term: P0 dV2 + V2 dP0 = 0 ⇒ ΔP0 = −P0 A B Δh / V2, so
//! K∞ = (∂F/∂P0)·P0·A·B/V2 (see [`film_stiffness`]).

use super::eigen::{solve, Complex};
use super::jacobian::jacobian;
use super::{check, positive_range, DynamicsError};
use crate::circuit::Circuit;
use crate::ode::State;
use crate::params::Params;
use crate::steady::{CurvePoint, Zone};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Frequency grid of a dynamic-stiffness sweep.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct DynStiffConfig {
    /// Lowest frequency \[Hz\].
    pub f_min_hz: f64,
    /// Highest frequency \[Hz\].
    pub f_max_hz: f64,
    /// Log-spaced points per decade (both ends included).
    pub points_per_decade: usize,
}

impl Default for DynStiffConfig {
    fn default() -> Self {
        DynStiffConfig {
            f_min_hz: 1.0,
            f_max_hz: 1e5,
            points_per_decade: 20,
        }
    }
}

impl DynStiffConfig {
    /// Check every field, naming the first bad one.
    pub fn validate(&self) -> Result<(), DynamicsError> {
        positive_range(
            ("f_min_hz", self.f_min_hz),
            ("f_max_hz", self.f_max_hz),
            "must be finite and above f_min_hz",
        )?;
        check(
            (1..=1000).contains(&self.points_per_decade),
            "points_per_decade",
            "must be in 1 … 1000",
        )?;
        Ok(())
    }

    /// The frequencies \[Hz\], log spaced, both ends included.
    pub fn frequencies(&self) -> Vec<f64> {
        let (a, b) = (self.f_min_hz.log10(), self.f_max_hz.log10());
        let n = ((b - a) * self.points_per_decade as f64 - 1e-9)
            .ceil()
            .max(1.0) as usize;
        (0..=n)
            .map(|i| {
                if i == n {
                    self.f_max_hz
                } else {
                    10f64.powf(a + (b - a) * i as f64 / n as f64)
                }
            })
            .collect()
    }
}

/// K at one frequency.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct DynStiffPoint {
    /// Frequency \[Hz\].
    pub freq_hz: f64,
    /// K(jω) \[N/m\] (real part: in-phase stiffness; imaginary part: damping, positive = dissipative).
    pub k: Complex,
    /// |K| \[N/m\].
    pub mag: f64,
    /// arg K \[deg\], (−180, 180]; 180 = negative static stiffness.
    pub phase_deg: f64,
}

/// A dynamic-stiffness sweep with its two limits.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DynamicStiffness {
    /// The sweep.
    pub points: Vec<DynStiffPoint>,
    /// K(0) of the linear model \[N/m\] (equals the curve's static stiffness; +∞ at a fold).
    pub k_static: f64,
    /// K(∞), the film's air spring (∂F/∂P0)·P0·A·B/V2 \[N/m\].
    pub k_film: f64,
}

/// The pressure subsystem with h as input: d(pressures)/dt = A·p + b·Δh + c·Δv.
struct Forced {
    a: [[f64; 2]; 2],
    b: [f64; 2],
    c: [f64; 2],
    /// Index of P0 in the pressure vector; the passive pad has only P0 (dimension 1).
    dim: usize,
    fc: f64,
}

impl Forced {
    fn new(params: &Params, point: &CurvePoint) -> Result<Self, DynamicsError> {
        let c = Circuit::new(params)?;
        let j = jacobian(&c, &State::at_rest(point));
        Ok(if point.zone == Zone::Passive {
            Forced {
                a: [[j[1][1], 0.0], [0.0, 0.0]],
                b: [j[1][2], 0.0],
                c: [j[1][3], 0.0],
                dim: 1,
                fc: c.fc,
            }
        } else {
            Forced {
                a: [[j[0][0], j[0][1]], [j[1][0], j[1][1]]],
                b: [j[0][2], j[1][2]],
                c: [j[0][3], j[1][3]],
                dim: 2,
                fc: c.fc,
            }
        })
    }

    /// K(jω) \[N/m\] at angular frequency `w` \[rad/s\].
    fn k(&self, w: f64) -> Complex {
        let jw = Complex::new(0.0, w);
        let rhs = |i: usize| Complex::new(self.b[i], 0.0) + jw * self.c[i];
        let dp0 = if self.dim == 1 {
            rhs(0) / (jw - Complex::new(self.a[0][0], 0.0))
        } else {
            // (jωI − A) z = rhs, by Cramer's rule; P0 is z[1].
            let m00 = jw - Complex::new(self.a[0][0], 0.0);
            let m01 = Complex::new(-self.a[0][1], 0.0);
            let m10 = Complex::new(-self.a[1][0], 0.0);
            let m11 = jw - Complex::new(self.a[1][1], 0.0);
            let det = m00 * m11 - m01 * m10;
            (m00 * rhs(1) - m10 * rhs(0)) / det
        };
        -(dp0 * self.fc)
    }

    /// K(0) = (∂F/∂P0)·(A⁻¹b)_P0 \[N/m\]; +∞ where A is singular (a fold, D = 0), as
    /// `CurvePoint::stiffness` reports it.
    fn k0(&self) -> f64 {
        let dp0 = if self.dim == 1 {
            Some(-self.b[0] / self.a[0][0])
        } else {
            solve(&self.a, &self.b).map(|z| -z[1])
        };
        match dp0 {
            Some(d) if d.is_finite() => -self.fc * d,
            _ => f64::INFINITY,
        }
    }
}

/// The film's air-spring stiffness K∞ = (∂F/∂P0)·P0·A·B/V2 \[N/m\] at `point`.
pub fn film_stiffness(params: &Params, point: &CurvePoint) -> Result<f64, DynamicsError> {
    let c = Circuit::new(params)?;
    Ok(c.fc * point.p0 * c.area / c.v2(point.h))
}

/// K(jω) \[N/m\] at `freq_hz` \[Hz\] about the equilibrium `point` of `params`.
pub fn dynamic_stiffness_at(
    params: &Params,
    point: &CurvePoint,
    freq_hz: f64,
) -> Result<Complex, DynamicsError> {
    if !(freq_hz >= 0.0 && freq_hz.is_finite()) {
        return Err(DynamicsError::Config {
            field: "freq_hz",
            rule: "must be ≥ 0 and finite",
        });
    }
    Ok(Forced::new(params, point)?.k(2.0 * PI * freq_hz))
}

/// The sweep of `cfg` about the equilibrium `point` of `params`, with K(0) and K(∞).
pub fn dynamic_stiffness(
    params: &Params,
    point: &CurvePoint,
    cfg: &DynStiffConfig,
) -> Result<DynamicStiffness, DynamicsError> {
    cfg.validate()?;
    let sys = Forced::new(params, point)?;
    let points = cfg
        .frequencies()
        .into_iter()
        .map(|f| {
            let k = sys.k(2.0 * PI * f);
            let phase = k.arg().to_degrees();
            DynStiffPoint {
                freq_hz: f,
                k,
                mag: k.abs(),
                phase_deg: if phase <= -180.0 { 180.0 } else { phase },
            }
        })
        .collect();
    Ok(DynamicStiffness {
        points,
        k_static: sys.k0(),
        k_film: film_stiffness(params, point)?,
    })
}
