//! The statistics against cases with known answers.

use aeropad_tolerance::normal::std_normal_quantile;
use aeropad_tolerance::stats::{quantile, sobol_indices, spearman, wilson, SobolIndices, Z95};
use rand_chacha::ChaCha8Rng;
use rand_core::{RngCore, SeedableRng};
use std::f64::consts::PI;

#[test]
fn wilson_interval_matches_newcombes_table() {
    // Newcombe (1998), Statistics in Medicine 17, 857–872, Table I, method 3 (4 d.p.).
    let cases = [
        (81, 263, 0.2553, 0.3662),
        (15, 148, 0.0624, 0.1605),
        (0, 20, 0.0, 0.1611),
        (1, 29, 0.0061, 0.1718),
    ];
    for (k, n, lo, hi) in cases {
        let (a, b) = wilson(k, n, Z95);
        assert!(
            (a - lo).abs() < 5e-5 && (b - hi).abs() < 5e-5,
            "{k}/{n}: {a} {b}"
        );
    }
    // All successes mirror none.
    let (a, b) = wilson(20, 20, Z95);
    assert!((a - (1.0 - 0.1611)).abs() < 5e-5 && b == 1.0);
    // The ends are exact at none and all.
    assert_eq!(wilson(0, 2000, Z95).0, 0.0);
    assert_eq!(wilson(2000, 2000, Z95).1, 1.0);
}

#[test]
fn quantiles_interpolate_between_order_statistics() {
    // Hyndman & Fan type 7 on 1 … 100: the p-quantile is 1 + 99 p.
    let x: Vec<f64> = (1..=100).map(f64::from).collect();
    for p in [0.0, 0.05, 0.5, 0.95, 1.0] {
        assert!(
            (quantile(&x, p).unwrap() - (1.0 + 99.0 * p)).abs() < 1e-12,
            "{p}"
        );
    }
    // R: quantile(c(1, 2, 4, 8), 0.25) is 1.75.
    assert!((quantile(&[1.0, 2.0, 4.0, 8.0], 0.25).unwrap() - 1.75).abs() < 1e-12);
    assert_eq!(quantile(&[], 0.5), None);
    assert_eq!(quantile(&[3.0], 0.95), Some(3.0));
}

#[test]
fn spearman_sees_monotone_relations_and_ties() {
    let x: Vec<f64> = (0..50).map(f64::from).collect();
    let cube: Vec<f64> = x.iter().map(|v| (v - 20.0).powi(3)).collect();
    assert!((spearman(&x, &cube).unwrap() - 1.0).abs() < 1e-12);
    let down: Vec<f64> = x.iter().map(|v| (-v).exp()).collect();
    assert!((spearman(&x, &down).unwrap() + 1.0).abs() < 1e-12);
    // A textbook case with ties: ρ = 1 − 6Σd²/(n(n²−1)) does not hold; Pearson of mid-ranks
    // of (1,2,2,3) and (1,3,2,4) = ranks (1, 2.5, 2.5, 4) and (1, 3, 2, 4): 0.9487.
    let r = spearman(&[1.0, 2.0, 2.0, 3.0], &[1.0, 3.0, 2.0, 4.0]).unwrap();
    assert!((r - 0.948_683_298).abs() < 1e-8, "{r}");
    assert_eq!(spearman(&[1.0, 1.0, 1.0], &[1.0, 2.0, 3.0]), None);
}

fn uniforms(rng: &mut ChaCha8Rng, n: usize) -> Vec<f64> {
    (0..n)
        .map(|_| (rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64)
        .collect()
}

#[test]
fn sobol_indices_of_the_ishigami_function() {
    // f = sin x1 + 7 sin² x2 + 0.1 x3⁴ sin x1, x ~ U(−π, π)³ (Ishigami & Homma 1990):
    // S = (0.3139, 0.4424, 0), S_T = (0.5576, 0.4424, 0.2437).
    let f = |x: &[f64]| x[0].sin() + 7.0 * x[1].sin().powi(2) + 0.1 * x[2].powi(4) * x[0].sin();
    let n = 20_000;
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    let to_x = |u: Vec<f64>| {
        u.into_iter()
            .map(|v| PI * (2.0 * v - 1.0))
            .collect::<Vec<_>>()
    };
    let a: Vec<Vec<f64>> = (0..n).map(|_| to_x(uniforms(&mut rng, 3))).collect();
    let b: Vec<Vec<f64>> = (0..n).map(|_| to_x(uniforms(&mut rng, 3))).collect();
    let s = saltelli(&a, &b, f);
    let (first, total) = ([0.3139, 0.4424, 0.0], [0.5576, 0.4424, 0.2437]);
    for i in 0..3 {
        assert!((s.first[i] - first[i]).abs() < 0.03, "S{i} {:?}", s.first);
        assert!((s.total[i] - total[i]).abs() < 0.03, "ST{i} {:?}", s.total);
    }
}

#[test]
fn sobol_indices_of_a_linear_model_are_its_variance_shares() {
    // y = 1·x1 + 2·x2 + 3·x3, x uniform: S_i = S_Ti = c_i² / Σc² = (1, 4, 9)/14.
    let n = 20_000;
    let mut rng = ChaCha8Rng::seed_from_u64(11);
    let f = |x: &[f64]| x[0] + 2.0 * x[1] + 3.0 * x[2];
    let a: Vec<Vec<f64>> = (0..n).map(|_| uniforms(&mut rng, 3)).collect();
    let b: Vec<Vec<f64>> = (0..n).map(|_| uniforms(&mut rng, 3)).collect();
    let s = saltelli(&a, &b, f);
    for (i, c2) in [1.0, 4.0, 9.0].iter().enumerate() {
        assert!((s.first[i] - c2 / 14.0).abs() < 0.02, "{:?}", s.first);
        assert!((s.total[i] - c2 / 14.0).abs() < 0.02, "{:?}", s.total);
    }
    assert!(sobol_indices(&[1.0; 4], &[1.0; 4], &[vec![1.0; 4]]).is_none());
}

#[test]
fn normal_quantile_matches_known_points() {
    // Φ⁻¹ at points whose Φ is known to 16 digits.
    let cases = [
        (0.5, 0.0),
        (0.975, 1.959_963_984_540_054),
        (0.841_344_746_068_542_9, 1.0),
        (0.022_750_131_948_179_2, -2.0),
        (1e-10, -6.361_340_902_404_056),
        (1e-300, -37.047_096_299_361_2),
    ];
    for (p, x) in cases {
        let q = std_normal_quantile(p);
        assert!(
            (q - x).abs() < 1e-9 * x.abs().max(1.0),
            "Φ⁻¹({p}) = {q}, not {x}"
        );
    }
    // Symmetry.
    for p in [0.01, 0.2, 0.4] {
        assert!((std_normal_quantile(p) + std_normal_quantile(1.0 - p)).abs() < 1e-12);
    }
}

/// Saltelli's design on the sample matrices `a`, `b`: f on A, on B, and on each A_B^(i)
/// (A with column i taken from B), then the indices.
fn saltelli(a: &[Vec<f64>], b: &[Vec<f64>], f: impl Fn(&[f64]) -> f64) -> SobolIndices {
    let fa: Vec<f64> = a.iter().map(|x| f(x)).collect();
    let fb: Vec<f64> = b.iter().map(|x| f(x)).collect();
    let fab: Vec<Vec<f64>> = (0..a[0].len())
        .map(|i| {
            a.iter()
                .zip(b)
                .map(|(aj, bj)| {
                    let mut x = aj.clone();
                    x[i] = bj[i];
                    f(&x)
                })
                .collect()
        })
        .collect();
    sobol_indices(&fa, &fb, &fab).expect("the outputs vary")
}
