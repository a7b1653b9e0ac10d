//! The inner solve of the P1 sweep: the one gap that carries a given flow.

use super::{Tracer, H_CAP, H_FLOOR};
use crate::circuit::PadState;
use crate::error::SolveError;
use crate::flow::cd;
use crate::roots::brent_with;

impl Tracer {
    /// The gap that carries total flow `g` \[kg/s\] from feed pressure `p1`: with G3 = g,
    /// P0 and P2 follow explicitly from h, and with n G2 = g so does Cd, leaving one
    /// increasing residual in ln h. Returns the pad's state at that gap (flow `g`).
    pub fn gap_for_flow(&self, p1: f64, g: f64, h_guess: f64) -> Result<PadState, SolveError> {
        let c = &self.c;
        let pa = c.p.pa;
        if !(g > 0.0) || !(p1 > pa) {
            return Err(SolveError::OutOfDomain {
                what: "gap solve needs a positive flow and P1 > Pa",
            });
        }
        let g2 = g / c.n;
        let cd_o = cd(g2 / c.re_orifice);
        // Gauge pressures (above Pa) throughout: at large gaps P1 − P2 is a few mPa on
        // top of ~1e5 Pa, and only gauge arithmetic keeps it to full precision.
        let p1g = p1 - pa;
        let gauge = |h: f64| {
            // P0² − Pa² = g / (c3 h³)  ⇒  P0 − Pa = that / (P0 + Pa), without cancellation.
            let x = g / (c.c3 * h * h * h);
            let p0g = x / ((pa * pa + x).sqrt() + pa);
            (p0g, p0g / c.l_of_h(h))
        };
        // r(h) = n G2(h)/g − 1, strictly increasing.
        let resid = |h: f64| {
            let (_, p2g) = gauge(h);
            if p2g >= p1g {
                return -1.0;
            }
            let (phi, _) = crate::flow::phi_of_drop((p1g - p2g) / p1, c.iso.bc);
            c.iso.kc * cd_o * c.orifice_area(h) * p1 * phi / g2 - 1.0
        };
        let ((lo, rlo), (hi, rhi)) = bracket_ln_h(&resid, h_guess)?;
        // Brent directly in h (not ln h): at sub-µm gaps the orifice runs at P2/P1 → 1,
        // where a 1e-15 change of ln h already moves n·G2 by 1e-9; an absolute tolerance
        // of a few ulps of h keeps the mass balance at the limit f64 allows.
        let h = brent_with(&mut { resid }, lo.exp(), rlo, hi.exp(), rhi, 0.0).map_err(|_| {
            SolveError::NoConvergence {
                what: "gap for the nozzle flow",
            }
        })?;
        let (p0g, p2g) = gauge(h);
        let p2 = pa + p2g;
        // A drop of a few ulps cannot be reported: the stored P2 would not reproduce n·G2.
        if p1 - p2 < 1e-12 * p1 {
            return Err(SolveError::OutOfDomain {
                what: "orifice pressure drop below double precision (P2 rounds to P1)",
            });
        }
        let p0 = pa + p0g;
        Ok(PadState {
            p1,
            p2,
            p0,
            h,
            g,
            load: c.load(p0),
        })
    }
}

/// A point (ln h, r(h)) of the residual.
type LnPoint = (f64, f64);

/// A bracket (ln h, r) below and above the root of the increasing residual `resid`,
/// around `h_guess` (1e-5 m if it is not a positive gap), widening geometrically;
/// refused when it leaves 1 nm … 1 mm.
fn bracket_ln_h(
    resid: &impl Fn(f64) -> f64,
    h_guess: f64,
) -> Result<(LnPoint, LnPoint), SolveError> {
    let guess = if h_guess.is_finite() && h_guess > 0.0 {
        h_guess
    } else {
        1e-5
    };
    let (mut lo, mut hi) = (guess.ln() - 0.05, guess.ln() + 0.05);
    let (mut rlo, mut rhi) = (resid(lo.exp()), resid(hi.exp()));
    let mut widen = 0.1;
    while rlo > 0.0 {
        hi = lo;
        rhi = rlo;
        lo -= widen;
        widen *= 2.0;
        if lo < H_FLOOR.ln() {
            return Err(SolveError::OutOfDomain {
                what: "gap below 1 nm: flow too small for the film",
            });
        }
        rlo = resid(lo.exp());
    }
    widen = 0.1;
    while rhi < 0.0 {
        lo = hi;
        rlo = rhi;
        hi += widen;
        widen *= 2.0;
        if hi > H_CAP.ln() {
            return Err(SolveError::OutOfDomain {
                what: "gap above 1 mm: load too small",
            });
        }
        rhi = resid(hi.exp());
    }
    Ok(((lo, rlo), (hi, rhi)))
}
