//! Flow through one restriction, ISO 6358 form (eq 3, 6), with the Reynolds-dependent
//! discharge coefficient of eq 4/7 solved as a scalar fixed point. Pure functions of
//! pressures (Pa) and areas (m²); results in kg/s.

use crate::error::SolveError;

/// Discharge coefficient Cd(Re) = 1.05 (1 − 0.3 e^(−0.005 Re)) \[-\].
pub fn cd(re: f64) -> f64 {
    1.05 * (1.0 - 0.3 * (-0.005 * re).exp())
}

/// dCd/dRe \[-\].
pub fn cd_prime(re: f64) -> f64 {
    1.05 * 0.3 * 0.005 * (-0.005 * re).exp()
}

/// The ISO 6358 flow function φ(r) of the pressure ratio r = Pd/Pu:
/// 1 when choked (r ≤ b_c), √(1 − ((r − b_c)/(1 − b_c))²) below 1, 0 at r ≥ 1.
pub fn phi(r: f64, bc: f64) -> f64 {
    phi_of_drop(1.0 - r, bc).0
}

/// dφ/dr (0 when choked; −∞ as r → 1, reported as −∞ at r ≥ 1).
pub fn dphi_dr(r: f64, bc: f64) -> f64 {
    phi_of_drop(1.0 - r, bc).1
}

/// φ and dφ/dr from the relative pressure drop d = (Pu − Pd)/Pu = 1 − r.
///
/// Written in d because near r = 1 (sub-µm gaps, open orifices) 1 − r is the
/// information: with δ = d/(1 − b_c), 1 − s² = δ(2 − δ) has no cancellation.
pub fn phi_of_drop(d: f64, bc: f64) -> (f64, f64) {
    let delta = d / (1.0 - bc);
    if delta >= 1.0 {
        (1.0, 0.0)
    } else if delta <= 0.0 {
        (0.0, f64::NEG_INFINITY)
    } else {
        let phi = (delta * (2.0 - delta)).sqrt();
        (phi, -(1.0 - delta) / ((1.0 - bc) * phi))
    }
}

/// Constants shared by every restriction of one circuit.
#[derive(Debug, Clone, Copy)]
pub struct Iso {
    /// K_T · 0.685 / √(R T) \[s/m\]: conductance per unit area at Cd = 1, times K_T.
    pub kc: f64,
    /// Critical pressure ratio b_c.
    pub bc: f64,
}

/// One evaluated restriction.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Flow {
    /// Mass flow G \[kg/s\].
    pub g: f64,
    /// Ψ = K_T · 0.685/√(RT) · A_eff · Pu · φ: the flow at Cd = 1 \[kg/s\].
    pub psi: f64,
    /// dG/dΨ including the Cd(Re(G)) feedback: Cd / (1 − Ψ Cd'/c) \[-\].
    pub m: f64,
    /// φ(Pd/Pu).
    pub phi: f64,
    /// dφ/dr at Pd/Pu.
    pub dphi: f64,
    /// Whether the Cd(Re(G)) fixed point met its tolerance within [`CD_MAX_STEPS`]
    /// Newton steps (always, in every test and sweep so far; see [`Flow::checked`]).
    pub converged: bool,
}

/// Most Newton steps of the Cd(Re(G)) fixed point. f(G) = G − Ψ Cd(G/c) is increasing
/// with Ψ Cd'/c < 1, so Newton from Cd = 1.05 converges in a handful of steps.
pub const CD_MAX_STEPS: usize = 50;

impl Flow {
    /// This flow, or the typed error that its Cd fixed point did not converge.
    pub fn checked(self) -> Result<Flow, SolveError> {
        if self.converged {
            Ok(self)
        } else {
            Err(SolveError::NoConvergence {
                what: "discharge coefficient Cd(Re) fixed point",
            })
        }
    }
}

impl Iso {
    /// Flow through area `area` \[m²\] from `pu` to `pd` \[Pa\]; `re_den` = π µ d \[kg/(m s)·m\]
    /// so that Re = G / re_den. Solves G = Ψ Cd(G/re_den) by Newton to a relative 1e-13.
    pub fn flow(&self, pu: f64, pd: f64, area: f64, re_den: f64) -> Flow {
        // Pu − Pd is exact when the two are close (Sterbenz), so no ratio is formed.
        let drop = if pu > 0.0 { (pu - pd) / pu } else { 0.0 };
        let (phi, dphi) = phi_of_drop(drop, self.bc);
        let psi = self.kc * area * pu * phi;
        if psi <= 0.0 {
            return Flow {
                g: 0.0,
                psi: 0.0,
                m: cd(0.0),
                phi,
                dphi,
                converged: true,
            };
        }
        // f(g) = g − Ψ Cd(g/c) is increasing (Ψ Cd'/c < 1 for every Re), so Newton
        // from the Cd = 1.05 guess converges monotonically in a few steps.
        let mut g = psi * cd(psi / re_den);
        let mut converged = false;
        for _ in 0..CD_MAX_STEPS {
            let re = g / re_den;
            let f = g - psi * cd(re);
            let fp = 1.0 - psi * cd_prime(re) / re_den;
            let step = f / fp;
            g -= step;
            if step.abs() <= 1e-14 * g.abs() {
                converged = true;
                break;
            }
        }
        let re = g / re_den;
        let m = cd(re) / (1.0 - psi * cd_prime(re) / re_den);
        Flow {
            g,
            psi,
            m,
            phi,
            dphi,
            converged,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn phi_closed_forms() {
        assert_eq!(phi(0.3, 0.528), 1.0);
        assert_eq!(phi(1.0, 0.528), 0.0);
        assert_eq!(phi(1.2, 0.528), 0.0);
        // Midway between b_c and 1: s = 0.5, φ = √0.75.
        let r = 0.528 + 0.5 * (1.0 - 0.528);
        assert!((phi(r, 0.528) - 0.75f64.sqrt()).abs() < 1e-15);
    }

    #[test]
    fn dphi_matches_finite_difference() {
        for r in [0.55, 0.7, 0.9, 0.99] {
            let h = 1e-7;
            let fd = (phi(r + h, 0.528) - phi(r - h, 0.528)) / (2.0 * h);
            assert!(
                (dphi_dr(r, 0.528) - fd).abs() < 1e-6 * fd.abs().max(1.0),
                "{r}"
            );
        }
    }

    #[test]
    fn fixed_point_is_solved() {
        let iso = Iso {
            kc: 1.036 * 0.685 / (287.0f64 * 293.0).sqrt(),
            bc: 0.528,
        };
        let c = std::f64::consts::PI * 1.81e-5 * 0.5e-3;
        for (pu, pd, area) in [
            (5.25e5, 4.5e5, 4.7e-8),
            (5.25e5, 1e5, 1e-9),
            (2e5, 1.99e5, 1e-7),
        ] {
            let f = iso.flow(pu, pd, area, c).checked().expect("converged");
            let cd_at = cd(f.g / c);
            assert!((f.g - f.psi * cd_at).abs() <= 1e-13 * f.g, "{pu} {pd}");
            // m is dG/dΨ: check by perturbing the area.
            let f2 = iso.flow(pu, pd, area * (1.0 + 1e-6), c);
            let fd = (f2.g - f.g) / (f2.psi - f.psi);
            assert!((fd - f.m).abs() < 1e-6, "{fd} vs {}", f.m);
        }
    }

    #[test]
    fn no_flow_backwards() {
        let iso = Iso {
            kc: 1e-3,
            bc: 0.528,
        };
        assert_eq!(iso.flow(1e5, 2e5, 1e-8, 1e-8).g, 0.0);
        assert_eq!(iso.flow(1e5, 1e5, 1e-8, 1e-8).g, 0.0);
    }

    #[test]
    fn unconverged_cd_is_a_typed_error() {
        let iso = Iso {
            kc: 1e-3,
            bc: 0.528,
        };
        let mut f = iso.flow(2e5, 1e5, 1e-8, 1e-8);
        assert!(f.converged && f.checked().is_ok());
        f.converged = false;
        assert!(matches!(
            f.checked(),
            Err(SolveError::NoConvergence { what }) if what.contains("Cd")
        ));
    }
}
