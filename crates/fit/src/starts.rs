//! Start points of the multi-start search: the given parameters first, then a Halton
//! sequence (bases 2, 3, 5, …) shifted by a seeded random offset per dimension (a
//! Cranley–Patterson rotation), as fractions of each key's mapped range.
//!
//! The offset comes from SplitMix64 of the seed, written here so that a seed gives the
//! same starts whatever the version of a random-number crate.

/// Fractions are kept in \[MARGIN, 1 − MARGIN\]: at the very ends of a range the logistic
/// map is flat and Levenberg–Marquardt would start with a vanishing gradient.
pub const MARGIN: f64 = 0.05;

/// The first primes: one Halton base per fitted parameter (more keys reuse them with
/// a different offset, which still spreads the points).
const PRIMES: [u64; 12] = [2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37];

/// SplitMix64 (Steele, Lea & Flood 2014): a well-mixed 64-bit sequence from a seed.
fn splitmix64(state: &mut u64) -> u64 {
    *state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
    let mut z = *state;
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// The radical inverse of `i` in base `b` (the Halton coordinate), in \[0, 1).
fn radical_inverse(mut i: u64, b: u64) -> f64 {
    let (mut f, mut r) = (1.0, 0.0);
    while i > 0 {
        f /= b as f64;
        r += f * (i % b) as f64;
        i /= b;
    }
    r
}

/// `count` points in \[MARGIN, 1 − MARGIN\]^`dims` from `seed`, deterministic.
pub fn halton_fractions(count: usize, dims: usize, seed: u64) -> Vec<Vec<f64>> {
    let mut state = seed;
    let shift: Vec<f64> = (0..dims)
        .map(|_| (splitmix64(&mut state) >> 11) as f64 / (1u64 << 53) as f64)
        .collect();
    (1..=count as u64)
        .map(|i| {
            (0..dims)
                .map(|d| {
                    let u = (radical_inverse(i, PRIMES[d % PRIMES.len()]) + shift[d]).fract();
                    MARGIN + (1.0 - 2.0 * MARGIN) * u
                })
                .collect()
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn radical_inverse_reflects_the_digits() {
        assert_eq!(radical_inverse(1, 2), 0.5);
        assert_eq!(radical_inverse(6, 2), 0.375); // 110₂ → 0.011₂
        assert!((radical_inverse(5, 3) - 7.0 / 9.0).abs() < 1e-15); // 12₃ → 0.21₃
    }

    #[test]
    fn starts_are_seeded_and_spread_over_every_dimension() {
        let a = halton_fractions(8, 3, 7);
        assert_eq!(a, halton_fractions(8, 3, 7));
        assert_ne!(a, halton_fractions(8, 3, 8));
        for d in 0..3 {
            let mut halves = [0; 2];
            for p in &a {
                assert!((MARGIN..=1.0 - MARGIN).contains(&p[d]));
                halves[usize::from(p[d] > 0.5)] += 1;
            }
            // A low-discrepancy sequence puts points in both halves of every axis.
            assert!(halves[0] >= 2 && halves[1] >= 2, "{d}: {halves:?}");
        }
    }
}
