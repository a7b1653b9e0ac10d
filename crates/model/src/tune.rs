//! Tuning for quasi-static infinite stiffness: the membrane stiffness (for a given
//! x_n) or the preload x_n (for a given k_m) at which the S-bend of the load–gap
//! curve just vanishes: the two folds merge and min D over the regulation zone is 0.

use crate::error::SolveError;
use crate::params::{self, Params};
use crate::steady::{CurveOptions, Tracer, Zone};

/// Coarser than the display curve: tuning needs the sign structure of D, and the
/// minimum is then polished by a golden-section search in P1.
const TUNE_CURVE: CurveOptions = CurveOptions {
    h_min: 0.5e-6,
    h_max: 40e-6,
    min_points: 150,
    max_points: 1200,
};

/// Membrane opening \[m\] whose choked nozzle flow sets the scale of D in [`rel_d`]
/// (a physical reference length, not a unit conversion).
const REF_OPENING: f64 = 1e-6;

/// The least D of eq 24 over the regulation part of the curve, relative to ∂G/∂P1
/// there (dimensionless; negative = S-bend). `+∞` when the valve never regulates.
pub fn min_denominator(params: &Params) -> Result<f64, SolveError> {
    let tracer = Tracer::new(params)?;
    let curve = tracer.curve(&TUNE_CURVE)?;
    let pts = &curve.points;
    let reg: Vec<usize> = (0..pts.len())
        .filter(|&i| pts[i].zone != Zone::Bypass)
        .collect();
    let Some(&imin) = reg.iter().min_by(|&&i, &&j| {
        rel_d(pts[i].denominator, pts[i].p1, &tracer).total_cmp(&rel_d(
            pts[j].denominator,
            pts[j].p1,
            &tracer,
        ))
    }) else {
        return Ok(f64::INFINITY);
    };
    let first = reg[0];
    // Polish: golden section in u over the neighbours (inside the regulation zone).
    let lo = tracer.u_of_p1(pts[imin.saturating_sub(1).max(first)].p1);
    let hi = tracer.u_of_p1(pts[(imin + 1).min(pts.len() - 1)].p1);
    let guess = pts[imin].h;
    let d_at = |u: f64| -> f64 {
        match tracer.point_at_p1(tracer.p1_of_u(u), guess, Some(true)) {
            Ok(p) => rel_d(p.denominator, p.p1, &tracer),
            Err(_) => f64::INFINITY,
        }
    };
    let (mut a, mut b) = (hi.min(lo), hi.max(lo));
    let g = 0.5 * (5f64.sqrt() - 1.0);
    let (mut c, mut d) = (b - g * (b - a), a + g * (b - a));
    let (mut fc, mut fd) = (d_at(c), d_at(d));
    for _ in 0..60 {
        if (b - a).abs() < 1e-12 {
            break;
        }
        if fc < fd {
            b = d;
            d = c;
            fd = fc;
            c = b - g * (b - a);
            fc = d_at(c);
        } else {
            a = c;
            c = d;
            fc = fd;
            d = a + g * (b - a);
            fd = d_at(d);
        }
    }
    let at_node = rel_d(pts[imin].denominator, pts[imin].p1, &tracer);
    Ok(at_node.min(fc).min(fd))
}

/// D normalised by the pad's own ∂G/∂P1 scale: G/(Ps − Pa) at that point would need the
/// flow; use the supply span instead, which is constant along the curve.
fn rel_d(d: f64, _p1: f64, tracer: &Tracer) -> f64 {
    let p = &tracer.c.p;
    // Typical nozzle-flow sensitivity: choked flow of a 1 µm opening over the supply span.
    let scale = tracer.c.iso.kc * std::f64::consts::PI * p.dn * REF_OPENING * p.ps / (p.ps - p.pa);
    d / scale
}

/// Find where `f` (min D) changes from ≥ 0 (no S-bend) to < 0, scanning `grid` in order
/// from the no-S-bend end, then bisecting to 1e-9 relative. Returns the threshold's
/// no-S-bend side (f ≥ 0 there).
fn threshold(
    grid: &[f64],
    f: impl Fn(f64) -> Result<f64, SolveError>,
    what: &str,
) -> Result<f64, SolveError> {
    let mut prev: Option<(f64, f64)> = None;
    for &v in grid {
        let fv = f(v)?;
        if let Some((pv, fp)) = prev {
            if fp >= 0.0 && fv < 0.0 {
                let (mut ok, mut bad) = (pv, v);
                for _ in 0..60 {
                    let mid = 0.5 * (ok + bad);
                    if f(mid)? >= 0.0 {
                        ok = mid;
                    } else {
                        bad = mid;
                    }
                    if (ok - bad).abs() <= 1e-9 * ok.abs().max(1e-12) {
                        break;
                    }
                }
                // The no-S-bend side of the final bracket: at the returned value min D ≥ 0.
                return Ok(ok);
            }
        }
        prev = Some((v, fv));
    }
    let all_bend = grid.iter().all(|&v| f(v).map(|d| d < 0.0).unwrap_or(false));
    Err(SolveError::NoTuning {
        what: if all_bend {
            format!("the S-bend persists for every {what} in the allowed range")
        } else {
            format!("no {what} in the allowed range produces an S-bend to remove")
        },
    })
}

/// k_m \[N/m\] at which the S-bend just vanishes for the other parameters of `params`:
/// the softest membrane without one (to 1e-9 relative), approached from the stiff side.
pub fn km_for_infinite_stiffness(params: &Params) -> Result<f64, SolveError> {
    params.validate()?;
    let k = params::key("km").ok_or(SolveError::OutOfDomain { what: "km key" })?;
    // Log grid from stiff (no S-bend) to soft; work in ln k_m.
    let n = 24;
    let grid: Vec<f64> = (0..n)
        .map(|i| k.max.ln() + (k.min.ln() - k.max.ln()) * i as f64 / (n - 1) as f64)
        .collect();
    let f = |lnk: f64| {
        min_denominator(&Params {
            km: lnk.exp(),
            ..*params
        })
    };
    threshold(&grid, f, "membrane stiffness k_m").map(f64::exp)
}

/// x_n \[m\] at which the S-bend just vanishes for the other parameters of `params`:
/// the strongest preload without one, approached from the open side (a far stronger
/// preload that never lets the valve regulate has none either; that is not this one).
pub fn xn_for_infinite_stiffness(params: &Params) -> Result<f64, SolveError> {
    params.validate()?;
    let k = params::key("xn").ok_or(SolveError::OutOfDomain { what: "xn key" })?;
    // From the open end (x_n = max) towards strong preload, 2 µm apart.
    let n = ((k.max - k.min) / 2.0) as usize + 1;
    let grid: Vec<f64> = (0..n).map(|i| k.to_si(k.max - 2.0 * i as f64)).collect();
    let f = |xn: f64| min_denominator(&Params { xn, ..*params });
    threshold(&grid, f, "preload x_n")
}
