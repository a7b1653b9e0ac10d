//! Jacobian ∂ẏ/∂y of the four-state system y = (P1, P0, h, v) of [`crate::ode::rates`]:
//! analytic (chain rule through the ISO 6358 flows, whose Cd(Re) feedback enters as
//! `Flow::m` = dG/dΨ), and by central differences for cross-checking. Row/column order
//! is (P1, P0, h, v); entries are SI (1/s, Pa/m, m/s per Pa, …).

use crate::circuit::Circuit;
use crate::ode::{rates, State};
use std::f64::consts::PI;

/// A 4×4 Jacobian, rows = d(P1, P0, h, v)/dt, columns = (P1, P0, h, v).
pub type Jacobian = [[f64; 4]; 4];

/// Typical magnitudes of the states \[Pa, Pa, m, m/s\]: used to scale tolerances and
/// difference steps.
pub const STATE_SCALE: [f64; 4] = [1e5, 1e5, 1e-5, 1e-3];

/// The state as an array in the Jacobian's order.
pub fn to_array(s: &State) -> [f64; 4] {
    [s.p1, s.p0, s.h, s.v]
}

/// The array back as a state.
pub fn from_array(y: &[f64; 4]) -> State {
    State {
        p1: y[0],
        p0: y[1],
        h: y[2],
        v: y[3],
    }
}

/// Analytic Jacobian of [`rates`] at `s` (independent of the external load).
///
/// One-sided conventions at the model's kinks: at the by-pass boundary x_free = x_bp the
/// membrane counts as pinned (as `Circuit::x_of_p1` does), and where an orifice carries
/// no flow (P2 capped at P1) its derivatives are those of the no-flow side (zero).
pub fn jacobian(c: &Circuit, s: &State) -> Jacobian {
    let p = &c.p;
    let rt = p.gas_r * p.temp;
    let kc = c.iso.kc;
    let (p1, p0, h, v) = (s.p1, s.p0, s.h, s.v);
    // Valve nozzle, Ps → P1 through π d_n x: Ψ1 = kc π d_n x Ps φ(P1/Ps).
    let (x, regulating) = c.x_of_p1(p1);
    let dx_dp1 = if regulating { c.am / p.km } else { 0.0 };
    let f1 = c.g1(p1, x);
    let g1_p1 = if f1.psi > 0.0 {
        f1.m * kc * PI * p.dn * (x * f1.dphi + p.ps * f1.phi * dx_dp1)
    } else {
        0.0
    };
    // Orifice outlet pressure and one orifice, P1 → P2 through A2(h).
    let l = c.l_of_h(h);
    let p2_free = c.p2_of_p0(p0, h);
    let capped = p2_free >= p1;
    let p2 = p2_free.min(p1);
    let (dp2_dp0, dp2_dh) = if capped {
        (0.0, 0.0)
    } else {
        (1.0 / l, -(p0 - p.pa) * c.dl_dh(h) / (l * l))
    };
    let f2 = c.g2(p1, p2, h);
    let (g2_p1, g2_p0, g2_h) = if f2.psi > 0.0 {
        let a2 = c.orifice_area(h);
        let r = p2 / p1;
        let d_p1 = f2.m * kc * a2 * (f2.phi - r * f2.dphi);
        let d_p2 = f2.m * kc * a2 * f2.dphi;
        let d_h = f2.m * kc * PI * p.dp * p1 * f2.phi;
        (d_p1, d_p2 * dp2_dp0, d_h + d_p2 * dp2_dh)
    } else {
        (0.0, 0.0, 0.0)
    };
    let g2 = f2.g;
    // Film outflow and volume.
    let h3 = h * h * h;
    let g3 = c.g3(p0, h);
    let g3_p0 = 2.0 * c.c3 * p0 * h3;
    let g3_h = 3.0 * c.c3 * (p0 * p0 - p.pa * p.pa) * h * h;
    let v2 = c.v2(h);
    let n = c.n;
    let k1 = rt / p.v1;
    let num0 = rt * (n * g2 - g3) - p0 * c.area * v;
    [
        [
            k1 * (g1_p1 - n * g2_p1),
            -k1 * n * g2_p0,
            -k1 * n * g2_h,
            0.0,
        ],
        [
            rt * n * g2_p1 / v2,
            (rt * (n * g2_p0 - g3_p0) - c.area * v) / v2,
            rt * (n * g2_h - g3_h) / v2 - num0 * c.area / (v2 * v2),
            -p0 * c.area / v2,
        ],
        [0.0, 0.0, 0.0, 1.0],
        [0.0, c.fc / p.mass, 0.0, 0.0],
    ]
}

/// Jacobian of [`rates`] by central differences, step `rel`·max(|y_i|, STATE_SCALE_i)
/// per state (1e-6 is a good choice away from the model's kinks).
pub fn jacobian_numeric(c: &Circuit, s: &State, rel: f64) -> Jacobian {
    let y = to_array(s);
    let mut j = [[0.0; 4]; 4];
    for col in 0..4 {
        let d = rel * y[col].abs().max(STATE_SCALE[col]);
        let (mut yp, mut ym) = (y, y);
        yp[col] += d;
        ym[col] -= d;
        let rp = rates(c, &from_array(&yp), 0.0);
        let rm = rates(c, &from_array(&ym), 0.0);
        let dp = [rp.dp1, rp.dp0, rp.dh, rp.dv];
        let dm = [rm.dp1, rm.dp0, rm.dh, rm.dv];
        for row in 0..4 {
            j[row][col] = (dp[row] - dm[row]) / (2.0 * d);
        }
    }
    j
}

/// The passive pad's 3×3 Jacobian over (P0, h, v), with the orifices fed at P1 ≡ `s.p1`
/// (= Ps for the pad without a valve): the full Jacobian without the P1 row and column.
pub fn passive_jacobian(c: &Circuit, s: &State) -> [[f64; 3]; 3] {
    let j = jacobian(c, s);
    std::array::from_fn(|r| std::array::from_fn(|k| j[r + 1][k + 1]))
}
