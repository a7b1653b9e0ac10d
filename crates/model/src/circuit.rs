//! The pneumatic circuit of MODEL.md §1/§3 as algebraic relations: membrane position
//! (eq 1–2), valve nozzle flow G1, orifice flow G2, film outflow G3 (eq 9), mean groove
//! pressure (eq 10) and load (eq 13). Steady solvers, linearisation, the paper's
//! procedure and the transient all evaluate the pad through this one type.

pub use crate::params::rho_anr;

use crate::error::SolveError;
use crate::flow::{Flow, Iso};
use crate::params::Params;
use std::f64::consts::PI;

/// ln(0.14) · 5 µm: L(h) = 1 − exp(LN_L / h) with h in metres.
const LN_L: f64 = -1.966_112_856_372_833 * 5e-6;

/// Precomputed constants of one parameter set. Cheap to build (no allocation).
#[derive(Debug, Clone, Copy)]
pub struct Circuit {
    /// The parameters this was built from.
    pub p: Params,
    /// Shared ISO 6358 constants.
    pub iso: Iso,
    /// Membrane area A_m \[m²\].
    pub am: f64,
    /// π µ d_n: Re_v = G1 / this.
    pub re_valve: f64,
    /// π µ d_p: Re_a = G2 / this.
    pub re_orifice: f64,
    /// G3 = c3 (P0² − Pa²) h³ \[kg/(s Pa² m³)\].
    pub c3: f64,
    /// F = fc (P0 − Pa) \[m²\].
    pub fc: f64,
    /// Groove volume V_g \[m³\].
    pub vg: f64,
    /// Pad area A·B \[m²\].
    pub area: f64,
    /// n as a float.
    pub n: f64,
}

impl Circuit {
    /// Build from validated parameters (validation is the caller's job: see [`Circuit::new`]).
    pub fn from_valid(p: &Params) -> Self {
        let rt = p.gas_r * p.temp;
        Circuit {
            p: *p,
            iso: Iso {
                kc: p.kt * 0.685 / rt.sqrt(),
                bc: p.bc,
            },
            am: p.membrane_area(),
            re_valve: PI * p.mu * p.dn,
            re_orifice: PI * p.mu * p.dp,
            c3: (p.sup_b / (p.pad_a - p.sup_a) + p.sup_a / (p.pad_b - p.sup_b)) / (6.0 * p.mu * rt),
            fc: (p.sup_a * p.sup_b
                + p.pad_a * p.pad_b
                + (p.pad_a * p.sup_b + p.sup_a * p.pad_b) / 2.0)
                / 3.0,
            vg: (p.sup_a + p.sup_b) * p.wg * p.hg,
            area: p.pad_a * p.pad_b,
            n: f64::from(p.n),
        }
    }

    /// Validate, then build.
    pub fn new(p: &Params) -> Result<Self, SolveError> {
        p.validate()?;
        Ok(Self::from_valid(p))
    }

    /// Free membrane–nozzle distance x_n + A_m (P1 − Pa)/k_m \[m\] (eq 1).
    pub fn x_free(&self, p1: f64) -> f64 {
        self.p.xn + self.am * (p1 - self.p.pa) / self.p.km
    }

    /// Membrane–nozzle distance (eq 2) \[m\] and whether the valve is regulating
    /// (`false` = by-pass, x pinned at x_bp).
    pub fn x_of_p1(&self, p1: f64) -> (f64, bool) {
        let xf = self.x_free(p1);
        if xf <= self.p.xbp {
            (self.p.xbp, false)
        } else {
            (xf, true)
        }
    }

    /// Valve pressure P1 at which the membrane leaves x_bp (point B) \[Pa\].
    pub fn p1_bypass_end(&self) -> f64 {
        self.p.pa + (self.p.xbp - self.p.xn) * self.p.km / self.am
    }

    /// Valve nozzle flow G1 from Ps into the chamber at P1, opening x \[kg/s\].
    pub fn g1(&self, p1: f64, x: f64) -> Flow {
        self.iso
            .flow(self.p.ps, p1, PI * self.p.dn * x, self.re_valve)
    }

    /// Effective area of one orifice, π d_p h + w_g h_g \[m²\] (eq 7).
    pub fn orifice_area(&self, h: f64) -> f64 {
        PI * self.p.dp * h + self.p.wg * self.p.hg
    }

    /// Flow through one orifice, P1 → P2, at gap h \[kg/s\] (eq 6–8).
    pub fn g2(&self, p1: f64, p2: f64, h: f64) -> Flow {
        self.iso.flow(p1, p2, self.orifice_area(h), self.re_orifice)
    }

    /// Film outflow G3 at mean groove pressure P0 and gap h \[kg/s\] (eq 9).
    pub fn g3(&self, p0: f64, h: f64) -> f64 {
        self.c3 * (p0 * p0 - self.p.pa * self.p.pa) * h * h * h
    }

    /// L(h) = 1 − 0.14^(5/h\[µm\]) (eq 10).
    pub fn l_of_h(&self, h: f64) -> f64 {
        -(LN_L / h).exp_m1()
    }

    /// dL/dh \[1/m\] (negative).
    pub fn dl_dh(&self, h: f64) -> f64 {
        (LN_L / h).exp() * LN_L / (h * h)
    }

    /// Mean groove pressure P0 from the orifice outlet pressure P2 (eq 10) \[Pa\].
    pub fn p0_of_p2(&self, p2: f64, h: f64) -> f64 {
        self.p.pa + self.l_of_h(h) * (p2 - self.p.pa)
    }

    /// Orifice outlet pressure from P0: Pa + (P0 − Pa)/L(h) \[Pa\] (not capped).
    pub fn p2_of_p0(&self, p0: f64, h: f64) -> f64 {
        self.p.pa + (p0 - self.p.pa) / self.l_of_h(h)
    }

    /// Load capacity F (eq 13) \[N\].
    pub fn load(&self, p0: f64) -> f64 {
        self.fc * (p0 - self.p.pa)
    }

    /// Volume V2 = A B h + V_g \[m³\].
    pub fn v2(&self, h: f64) -> f64 {
        self.area * h + self.vg
    }

    /// The pad alone fed at P1 with gap h: solves the inner balance n G2 = G3 for P2.
    pub fn pad_state(&self, p1: f64, h: f64) -> Result<PadState, SolveError> {
        let pa = self.p.pa;
        if !(p1 > pa) || !(h > 0.0) || !h.is_finite() {
            return Err(SolveError::OutOfDomain {
                what: "pad state needs P1 > Pa and h > 0",
            });
        }
        // E(P2) = n G2 − G3 decreases strictly from E(Pa) > 0 to E(P1) < 0.
        let e = |p2: f64| self.n * self.g2(p1, p2, h).g - self.g3(self.p0_of_p2(p2, h), h);
        let p2 = crate::roots::brent(e, pa, p1, 0.0).map_err(|_| SolveError::NoConvergence {
            what: "inner balance n·G2 = G3",
        })?;
        let p0 = self.p0_of_p2(p2, h);
        Ok(PadState {
            p1,
            p2,
            p0,
            h,
            g: self.g3(p0, h),
            load: self.load(p0),
        })
    }
}

/// The pad's state at a feed pressure and gap.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PadState {
    /// Feed (valve chamber) pressure \[Pa\].
    pub p1: f64,
    /// Orifice outlet pressure \[Pa\].
    pub p2: f64,
    /// Mean groove pressure \[Pa\].
    pub p0: f64,
    /// Gap \[m\].
    pub h: f64,
    /// Pad air consumption n G2 = G3 \[kg/s\].
    pub g: f64,
    /// Load capacity \[N\].
    pub load: f64,
}
