//! Linearised static stiffness (paper §2.2.3, eq 17–24): the six partial derivatives
//! of the pad and valve at an operating point, the denominator D and the two
//! contributions to k = −ΔF/Δh. Derivatives are analytic (implicit differentiation of
//! the inner balance and of the Cd fixed point), checked against finite differences.

use crate::circuit::Circuit;
use crate::error::SolveError;
use crate::flow::Flow;
use crate::params::Params;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// The linearisation at one operating point. SI units throughout
/// (the CLI prints the paper's units: N/µm, kg/(s µm)).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct Partials {
    /// ∂F/∂h at fixed P1 \[N/m\] (negative: the film is a spring).
    pub df_dh: f64,
    /// ∂F/∂P1 at fixed h \[N/Pa\].
    pub df_dp1: f64,
    /// ∂G/∂h of the pad flow at fixed P1 \[kg/(s m)\].
    pub dg_dh: f64,
    /// ∂G/∂P1 of the pad flow at fixed h \[kg/(s Pa)\].
    pub dg_dp1: f64,
    /// ∂G1/∂P1 of the nozzle flow at fixed x \[kg/(s Pa)\] (≤ 0).
    pub dg1_dp1: f64,
    /// ∂G1/∂x of the nozzle flow at fixed P1 \[kg/(s m)\].
    pub dg1_dx: f64,
    /// dx/dP1 = A_m/k_m while regulating, 0 in by-pass \[m/Pa\].
    pub dx_dp1: f64,
    /// D = ∂G/∂P1 − ∂G1/∂P1 − ∂G1/∂x · dx/dP1 \[kg/(s Pa)\]; 0 is infinite stiffness.
    pub denominator: f64,
    /// Passive contribution −∂F/∂h \[N/m\].
    pub k_passive: f64,
    /// Valve contribution ∂F/∂P1 · ∂G/∂h / D \[N/m\] (±∞ when D = 0).
    pub k_valve: f64,
    /// Static stiffness k = −ΔF/Δh = k_passive + k_valve \[N/m\]; positive = the gap closes under load.
    pub k: f64,
}

/// Where the partials are taken: a pad state whose P2 already solves the inner balance
/// n G2 = G3, and the valve's opening.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OperatingState {
    /// Feed (valve chamber) pressure \[Pa\].
    pub p1: f64,
    /// Orifice outlet pressure \[Pa\].
    pub p2: f64,
    /// Gap \[m\].
    pub h: f64,
    /// Membrane–nozzle distance \[m\].
    pub x: f64,
    /// Whether x follows P1 (false in by-pass: the A_m/k_m term drops out).
    pub regulating: bool,
}

impl OperatingState {
    /// The valve in by-pass at the supply pressure: the membrane rests at `x_bp`, so the
    /// pad is fed at `ps` as through a fixed restrictor (the passive pad).
    pub fn passive(ps: f64, p2: f64, h: f64, xbp: f64) -> OperatingState {
        OperatingState {
            p1: ps,
            p2,
            h,
            x: xbp,
            regulating: false,
        }
    }
}

/// Partials at `at`.
pub fn partials_at_state(c: &Circuit, at: &OperatingState) -> Partials {
    partials_with_valve(c, at, &c.g1(at.p1, at.x))
}

/// As [`partials_at_state`], with the nozzle flow `f1` = G1(P1, x) already evaluated
/// (the steady sweep has it: it is what the gap was solved for).
pub(crate) fn partials_with_valve(c: &Circuit, at: &OperatingState, f1: &Flow) -> Partials {
    let OperatingState {
        p1,
        p2,
        h,
        x,
        regulating,
    } = *at;
    let p = &c.p;
    let pa = p.pa;
    let kc = c.iso.kc;
    // Pad: E(P2; P1, h) = n G2 − G3 = 0 defines P2(P1, h).
    let f2 = c.g2(p1, p2, h);
    let aeff = c.orifice_area(h);
    let r = p2 / p1;
    let psi_p1 = kc * aeff * (f2.phi - r * f2.dphi);
    let psi_p2 = kc * aeff * f2.dphi;
    let psi_h = kc * PI * p.dp * p1 * f2.phi;
    let l = c.l_of_h(h);
    let dl = c.dl_dh(h);
    let p0 = c.p0_of_p2(p2, h);
    let h3 = h * h * h;
    let g3_p2 = c.c3 * 2.0 * p0 * l * h3;
    let g3_h = c.c3 * (2.0 * p0 * dl * (p2 - pa) * h3 + (p0 * p0 - pa * pa) * 3.0 * h * h);
    let nm = c.n * f2.m;
    let e_p2 = nm * psi_p2 - g3_p2;
    let dp2_dp1 = -(nm * psi_p1) / e_p2;
    let dp2_dh = -(nm * psi_h - g3_h) / e_p2;
    let dg_dp1 = g3_p2 * dp2_dp1;
    let dg_dh = g3_h + g3_p2 * dp2_dh;
    let df_dp1 = c.fc * l * dp2_dp1;
    let df_dh = c.fc * (dl * (p2 - pa) + l * dp2_dh);
    // Valve: G1(P1, x) from Ps.
    let dg1_dp1 = f1.m * kc * PI * p.dn * x * f1.dphi;
    let dg1_dx = f1.m * kc * PI * p.dn * p.ps * f1.phi;
    let dx_dp1 = if regulating { c.am / p.km } else { 0.0 };
    let denominator = dg_dp1 - dg1_dp1 - dg1_dx * dx_dp1;
    let k_passive = -df_dh;
    let k_valve = if denominator == 0.0 {
        f64::INFINITY
    } else {
        df_dp1 * dg_dh / denominator
    };
    Partials {
        df_dh,
        df_dp1,
        dg_dh,
        dg_dp1,
        dg1_dp1,
        dg1_dx,
        dx_dp1,
        denominator,
        k_passive,
        k_valve,
        k: k_passive + k_valve,
    }
}

/// Partials at an arbitrary (P1, h, x), in the order of [`OperatingState`]: solves
/// the pad's inner balance first.
/// The valve counts as regulating when x > x_bp (the paper's worked example has x = 30 µm).
pub fn partials(params: &Params, p1: f64, h: f64, x: f64) -> Result<Partials, SolveError> {
    let c = Circuit::new(params)?;
    if !(p1 > params.pa && p1 < params.ps) {
        return Err(SolveError::OutOfDomain {
            what: "P1 must lie strictly between Pa and Ps",
        });
    }
    if !(x > 0.0 && x.is_finite()) {
        return Err(SolveError::OutOfDomain {
            what: "x must be > 0",
        });
    }
    let s = c.pad_state(p1, h)?;
    let at = OperatingState {
        p1,
        p2: s.p2,
        h,
        x,
        regulating: x > params.xbp,
    };
    Ok(partials_at_state(&c, &at))
}

impl Partials {
    /// Eq 24 from this struct's six partial derivatives and dx/dP1 alone (the other
    /// fields are ignored): −∂F/∂h + ∂F/∂P1 · ∂G/∂h / D \[N/m\].
    pub fn eq24(&self) -> f64 {
        let d = self.dg_dp1 - self.dg1_dp1 - self.dg1_dx * self.dx_dp1;
        -self.df_dh + self.df_dp1 * self.dg_dh / d
    }
}
