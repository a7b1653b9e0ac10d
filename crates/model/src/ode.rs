//! The four-state transient system y = (P1, P0, h, v) of MODEL.md §3/§6: mass balances
//! of the valve chamber (eq 11) and of the gap + grooves (eq 12), and the pad's motion
//! (eq 16). Shared by the paper's Euler procedure and the adaptive transient.

use crate::circuit::Circuit;
use crate::steady::CurvePoint;
use serde::{Deserialize, Serialize};

/// State of the pad and valve. SI: P1, P0 \[Pa\], h \[m\] (positive upward), v = dh/dt \[m/s\].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct State {
    /// Valve chamber pressure \[Pa\].
    pub p1: f64,
    /// Mean groove pressure \[Pa\].
    pub p0: f64,
    /// Gap \[m\].
    pub h: f64,
    /// Gap velocity \[m/s\] (positive = pad rising).
    pub v: f64,
}

impl State {
    /// At rest at a steady equilibrium.
    pub fn at_rest(p: &CurvePoint) -> Self {
        State {
            p1: p.p1,
            p0: p.p0,
            h: p.h,
            v: 0.0,
        }
    }
}

/// Time derivatives of the state and the algebraic quantities behind them.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rates {
    /// dP1/dt \[Pa/s\].
    pub dp1: f64,
    /// dP0/dt \[Pa/s\].
    pub dp0: f64,
    /// dh/dt \[m/s\].
    pub dh: f64,
    /// dv/dt \[m/s²\].
    pub dv: f64,
    /// Nozzle flow G1 \[kg/s\].
    pub g1: f64,
    /// Flow of one orifice G2 \[kg/s\].
    pub g2: f64,
    /// Film outflow G3 \[kg/s\].
    pub g3: f64,
    /// Orifice outlet pressure P2 = Pa + (P0 − Pa)/L(h), capped at P1 \[Pa\].
    pub p2: f64,
    /// Membrane–nozzle distance \[m\].
    pub x: f64,
    /// Load capacity F(P0) \[N\].
    pub load: f64,
}

/// Right-hand side at state `s` under external load `f_ext` \[N, pressing down\].
pub fn rates(c: &Circuit, s: &State, f_ext: f64) -> Rates {
    let p = &c.p;
    let rt = p.gas_r * p.temp;
    let (x, _) = c.x_of_p1(s.p1);
    let g1 = c.g1(s.p1, x).g;
    let p2 = c.p2_of_p0(s.p0, s.h).min(s.p1);
    let g2 = c.g2(s.p1, p2, s.h).g;
    let g3 = c.g3(s.p0, s.h);
    let load = c.load(s.p0);
    let v2 = c.v2(s.h);
    Rates {
        dp1: rt / p.v1 * (g1 - c.n * g2),
        dp0: (rt * (c.n * g2 - g3) - s.p0 * c.area * s.v) / v2,
        dh: s.v,
        dv: (load - f_ext) / p.mass,
        g1,
        g2,
        g3,
        p2,
        x,
        load,
    }
}
