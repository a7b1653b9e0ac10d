//! Sample results as one flat float64 array, so a chunk evaluated on a cluster worker
//! travels back as a single numpy buffer and reads back bit for bit. Per result:
//! `index, part, role, has_spread, spread, has_k, min_stiffness, pass, n, gaps[n]`
//! (role: −1 for A, −2 for B, k ≥ 0 for AB_k; indices are exact in f64 below 2⁵³).

use aeropad_tolerance::{Role, SampleResult};

const FIXED: usize = 9;

fn role_code(r: Role) -> f64 {
    match r {
        Role::A => -1.0,
        Role::B => -2.0,
        Role::Ab(k) => k as f64,
    }
}

/// The flat array of `results`.
pub fn encode(results: &[SampleResult]) -> Vec<f64> {
    let mut out = Vec::with_capacity(results.len() * (FIXED + 4));
    for r in results {
        out.extend([
            r.index as f64,
            r.part as f64,
            role_code(r.role),
            f64::from(u8::from(r.spread.is_some())),
            r.spread.unwrap_or(0.0),
            f64::from(u8::from(r.min_stiffness.is_some())),
            r.min_stiffness.unwrap_or(0.0),
            f64::from(u8::from(r.pass)),
            r.gaps.len() as f64,
        ]);
        out.extend(&r.gaps);
    }
    out
}

/// A non-negative whole number stored as f64.
fn count(v: f64) -> Result<usize, String> {
    if v >= 0.0 && v.fract() == 0.0 && v < 9.0e15 {
        Ok(v as usize)
    } else {
        Err(format!("{v} is not a count"))
    }
}

/// The results of a flat array made by [`encode`].
pub fn decode(flat: &[f64]) -> Result<Vec<SampleResult>, String> {
    let mut out = Vec::new();
    let mut rest = flat;
    while !rest.is_empty() {
        let head = rest.get(..FIXED).ok_or("a truncated sample result")?;
        let n = count(head[8])?;
        let gaps = rest
            .get(FIXED..FIXED + n)
            .ok_or("a truncated list of gaps")?;
        let role = if head[2] == -1.0 {
            Role::A
        } else if head[2] == -2.0 {
            Role::B
        } else {
            Role::Ab(count(head[2])?)
        };
        out.push(SampleResult {
            index: count(head[0])?,
            part: count(head[1])?,
            role,
            spread: (head[3] == 1.0).then_some(head[4]),
            min_stiffness: (head[5] == 1.0).then_some(head[6]),
            pass: head[7] == 1.0,
            gaps: gaps.to_vec(),
        });
        rest = &rest[FIXED + n..];
    }
    Ok(out)
}
