//! Parameter sweep: random valid parameter sets, every key log-uniform over its
//! allowed range (uniform for x_n, which changes sign), through the steady solver.
//! Checks: no panic, no NaN/∞ except flagged fold stiffness, mass balance at every point,
//! and no refusal at all: every valid set gives a curve, degenerate ones with
//! a [`CurveNote`]. Reports refusals and notes by kind, and the slowest curve.
//!
//! The default run takes a few thousand sets; the full sweep is
//! `AEROPAD_SWEEP_N=100000 cargo test --release -p aeropad-model --test sweep -- --nocapture`.

use aeropad_model::circuit::Circuit;
use aeropad_model::params::KEYS;
use aeropad_model::*;
use std::collections::BTreeMap;
use std::time::Instant;

/// SplitMix64: deterministic, dependency-free.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }
}

fn random_params(rng: &mut Rng) -> Params {
    loop {
        let mut p = Params::default();
        for k in KEYS {
            let u = rng.next();
            let v = if k.integer {
                (k.min + (u * (k.max - k.min + 1.0)).floor()).min(k.max)
            } else if k.min > 0.0 {
                (k.min.ln() + u * (k.max.ln() - k.min.ln())).exp()
            } else {
                k.min + u * (k.max - k.min)
            };
            p.set_display(k, v.clamp(k.min, k.max))
                .expect("inside the range");
        }
        if p.validate().is_ok() {
            return p;
        }
    }
}

#[test]
fn random_valid_parameters_never_break_the_steady_solver() {
    let n: usize = std::env::var("AEROPAD_SWEEP_N")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(3000);
    let mut rng = Rng(0x5EED_AE20_0000_0001);
    // Refusals by kind: count and the first parameter set that gave it.
    let mut errors: BTreeMap<String, (usize, Params)> = BTreeMap::new();
    let mut notes: BTreeMap<String, usize> = BTreeMap::new();
    let (mut ok, mut points, mut worst_balance) = (0usize, 0usize, 0f64);
    let mut slowest = (0f64, Params::default());
    for _ in 0..n {
        let p = random_params(&mut rng);
        let t = Instant::now();
        let result = solve_curve(&p, &CurveOptions::default());
        let dt = t.elapsed().as_secs_f64();
        if dt > slowest.0 {
            slowest = (dt, p);
        }
        match result {
            Ok(curve) => {
                ok += 1;
                if let Some(note) = &curve.note {
                    *notes.entry(note.kind().to_string()).or_default() += 1;
                }
                let c = Circuit::new(&p).unwrap();
                for pt in &curve.points {
                    points += 1;
                    assert!(pt.is_finite_except_fold(), "{p:?}\n{pt:?}");
                    let b = pt.balance(&c);
                    assert!(
                        b.error < 1e-9 + 4.0 * b.conditioning,
                        "{b:?}\n{p:?}\n{pt:?}"
                    );
                    if b.conditioning < 1e-11 {
                        worst_balance = worst_balance.max(b.error);
                    }
                }
            }
            Err(SolveError::Param(e)) => panic!("valid parameters rejected: {e}\n{p:?}"),
            Err(e) => {
                let kind = format!("{e}");
                let kind = kind.split(':').next().unwrap_or("").to_string();
                errors.entry(kind).or_insert((0, p)).0 += 1;
            }
        }
    }
    println!(
        "sweep: {n} parameter sets, {ok} curves ({points} points), worst well-conditioned balance {worst_balance:.2e}, slowest curve {:.2} ms",
        slowest.0 * 1e3
    );
    for (kind, count) in &notes {
        println!("  curve with a note ({count}×): {kind}");
    }
    for (kind, (count, example)) in &errors {
        println!("  refused ({count}×): {kind}\n    e.g. {example:?}");
    }
    println!("  slowest: {:?}", slowest.1);
    let refused: usize = errors.values().map(|(c, _)| c).sum();
    assert_eq!(refused, 0, "every valid set gives a curve");
    assert_eq!(ok, n);
}
