//! Property checks of `Params::validate` → `steady::solve_curve` / `solve_passive` on
//! parameter sets decoded from fuzz bytes (any f64 per field: NaN, ±∞, subnormal, huge,
//! edges of each key's range, values inside it). Invalid sets must be refused naming a
//! key whose rule is really broken; valid sets must give a clean curve or a typed
//! non-parameter error. Used by the `params` fuzz target and the model's replay test.

use crate::reader::Reader;
use aeropad_model::params::{Key, ParamError, Params, KEYS};
use aeropad_model::{solve_curve, solve_passive, CurveOptions, SolveError, SteadyCurve, Zone};

/// SI values that break things: NaN, infinities, signed zeros, subnormals, extremes.
const SPECIAL: [f64; 12] = [
    f64::NAN,
    f64::INFINITY,
    f64::NEG_INFINITY,
    -0.0,
    0.0,
    5e-324,
    f64::MIN_POSITIVE,
    f64::MAX,
    -f64::MAX,
    1e300,
    -1e-300,
    f64::EPSILON,
];

/// The parameter set encoded by `data`: for each key of [`KEYS`] in order, 9 bytes: a
/// selector byte picks the default, raw f64 bits (SI), a special value, a value inside the key's
/// range (linear or log-uniform, display units), an edge of the range ± a little, or the
/// default scaled by a power of two. Missing bytes read as zero (= the default).
pub fn decode_params(data: &[u8]) -> Params {
    let mut r = Reader::new(data);
    let mut p = Params::default();
    for k in KEYS {
        let mode = r.u8() % 8;
        let payload = r.u64();
        let (lo, hi) = (k.min, k.max);
        let unit = (payload >> 11) as f64 / ((1u64 << 53) - 1) as f64;
        let si = match mode {
            0 => continue,
            1 if k.key == "n" => {
                p.n = payload as u32;
                continue;
            }
            1 => f64::from_bits(payload),
            2 => SPECIAL[(payload % SPECIAL.len() as u64) as usize],
            3 | 7 => k.to_si(lo + unit * (hi - lo)),
            4 if lo > 0.0 => k.to_si((lo.ln() + unit * (hi.ln() - lo.ln())).exp()),
            4 => k.to_si(lo + unit * unit * (hi - lo)),
            5 => {
                let slack = 1e-9 * hi.abs().max(lo.abs()).max(1.0);
                let edge = [
                    lo,
                    hi,
                    lo - slack,
                    hi + slack,
                    lo - 2.0 * slack,
                    hi + 2.0 * slack,
                ];
                k.to_si(edge[(payload % edge.len() as u64) as usize])
            }
            _ => (k.get)(&Params::default()) * 2f64.powf(f64::from(payload as i8) / 4.0),
        };
        (k.set)(&mut p, si);
    }
    p
}

/// Check every property on the parameter set decoded from `data`.
pub fn check_params(data: &[u8]) -> Result<(), String> {
    let p = decode_params(data);
    check_params_value(&p).map_err(|e| format!("{p:?}: {e}"))
}

fn check_params_value(p: &Params) -> Result<(), String> {
    let own_rule = |k: &Key| k.check(k.display(p));
    match p.validate() {
        Err(e) => {
            let k = KEYS
                .iter()
                .find(|k| k.key == e.key())
                .ok_or_else(|| format!("rejection {e:?} names a key outside KEYS"))?;
            match &e {
                ParamError::NotFinite { .. }
                | ParamError::OutOfRange { .. }
                | ParamError::NotInteger { .. } => {
                    if own_rule(k).is_ok() {
                        return Err(format!(
                            "rejected by {e:?}, but `{}` passes its own check",
                            k.key
                        ));
                    }
                }
                ParamError::Inconsistent { key, .. } => {
                    if let Some(bad) = KEYS.iter().find(|k| own_rule(k).is_err()) {
                        return Err(format!(
                            "cross-field {e:?} reported before `{}`'s own error",
                            bad.key
                        ));
                    }
                    let broken = match *key {
                        "ps" => !(p.pa < p.ps),
                        "sup_a" => !(p.sup_a < p.pad_a),
                        "sup_b" => !(p.sup_b < p.pad_b),
                        _ => false,
                    };
                    if !broken {
                        return Err(format!("{e:?}, but that rule holds"));
                    }
                }
                _ => return Err(format!("validate returned a parser-only error {e:?}")),
            }
            if e.to_string().is_empty() {
                return Err(format!("{e:?} has an empty message"));
            }
            // The solvers refuse the same set with the same key.
            for (name, r) in [
                ("solve_curve", solve_curve(p, &CurveOptions::default())),
                ("solve_passive", solve_passive(p, &CurveOptions::default())),
            ] {
                match r {
                    Err(SolveError::Param(e2)) if e2.key() == e.key() => {}
                    Err(other) => return Err(format!("{name}: invalid set ({e}) gave {other:?}")),
                    Ok(_) => return Err(format!("{name} accepted an invalid set ({e})")),
                }
            }
        }
        Ok(()) => {
            if let Some(k) = KEYS
                .iter()
                .find(|k| own_rule(k).is_err() || !(k.get)(p).is_finite())
            {
                return Err(format!(
                    "validate accepted `{}` = {} (SI)",
                    k.key,
                    (k.get)(p)
                ));
            }
            if !(p.pa < p.ps && p.sup_a < p.pad_a && p.sup_b < p.pad_b) {
                return Err("validate accepted a broken cross-field rule".into());
            }
            match solve_curve(p, &CurveOptions::default()) {
                Ok(c) => check_curve(p, &c, false).map_err(|e| format!("solve_curve: {e}"))?,
                Err(e) => check_solve_error(&e).map_err(|e| format!("solve_curve: {e}"))?,
            }
            match solve_passive(p, &CurveOptions::default()) {
                Ok(c) => check_curve(p, &c, true).map_err(|e| format!("solve_passive: {e}"))?,
                Err(e) => check_solve_error(&e).map_err(|e| format!("solve_passive: {e}"))?,
            }
        }
    }
    Ok(())
}

/// A valid set may fail to solve, but with a typed, non-parameter error that says why.
fn check_solve_error(e: &SolveError) -> Result<(), String> {
    match e {
        SolveError::Param(pe) => Err(format!("valid set refused as a parameter error {pe:?}")),
        e if e.to_string().is_empty() => Err(format!("{e:?} has an empty message")),
        _ => Ok(()),
    }
}

/// A traced curve: finite everywhere except ±∞ stiffness exactly at flagged folds,
/// ordered by P1, pressures ordered Pa ≤ P0 ≤ P2 ≤ P1 ≤ Ps, consistent indices.
fn check_curve(p: &Params, c: &SteadyCurve, passive: bool) -> Result<(), String> {
    if c.points.is_empty() {
        return Err("Ok curve without points".into());
    }
    let n = c.points.len();
    for (name, i) in [("b", c.b), ("c", c.c)] {
        if i.is_some_and(|i| i >= n) {
            return Err(format!("index {name} = {i:?} beyond {n} points"));
        }
    }
    let flagged: Vec<usize> = (0..n).filter(|&i| c.points[i].fold).collect();
    if flagged != c.folds {
        return Err(format!("folds {:?} but fold flags at {flagged:?}", c.folds));
    }
    let le = |a: f64, b: f64| a <= b + 1e-9 * b.abs().max(a.abs());
    for (i, q) in c.points.iter().enumerate() {
        // NaN nowhere; ±∞ only in the stiffness and the valve's share, at a flagged fold.
        if let Some((name, v)) = q.non_finite() {
            return Err(format!("point {i}: {name} = {v} (fold = {})", q.fold));
        }
        if q.fold && q.stiffness.is_finite() {
            return Err(format!(
                "point {i}: fold with finite stiffness {}",
                q.stiffness
            ));
        }
        if !(le(p.pa, q.p0) && le(q.p0, q.p2) && le(q.p2, q.p1) && le(q.p1, p.ps)) {
            return Err(format!(
                "point {i}: pressures not ordered Pa ≤ P0 ≤ P2 ≤ P1 ≤ Ps: {} {} {} {} {}",
                p.pa, q.p0, q.p2, q.p1, p.ps
            ));
        }
        if !(q.h > 0.0 && q.flow >= 0.0) {
            return Err(format!("point {i}: h = {}, flow = {}", q.h, q.flow));
        }
        if i > 0 && q.p1 < c.points[i - 1].p1 {
            return Err(format!("point {i}: P1 decreases"));
        }
        let zone_ok = if passive {
            q.zone == Zone::Passive && q.x == 0.0
        } else {
            q.zone != Zone::Passive && le(p.xbp, q.x)
        };
        if !zone_ok {
            return Err(format!("point {i}: zone {:?} with x = {}", q.zone, q.x));
        }
    }
    Ok(())
}
