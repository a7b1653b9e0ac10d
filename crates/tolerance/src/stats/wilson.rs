//! The Wilson score interval of a binomial proportion (Wilson 1927; Newcombe 1998,
//! method 3): unlike p ± z√(p(1−p)/n) it stays inside \[0, 1\] and is not empty at 0 or n.

/// z of a two-sided 95 % interval, Φ⁻¹(0.975).
pub const Z95: f64 = 1.959_963_984_540_054;

/// The Wilson interval (lo, hi) of `successes` out of `n` at normal quantile `z`;
/// (0, 1) for n = 0.
pub fn wilson(successes: usize, n: usize, z: f64) -> (f64, f64) {
    if n == 0 {
        return (0.0, 1.0);
    }
    let (k, n) = (successes as f64, n as f64);
    let p = k / n;
    let z2 = z * z;
    let centre = p + z2 / (2.0 * n);
    let half = z * (p * (1.0 - p) / n + z2 / (4.0 * n * n)).sqrt();
    let den = 1.0 + z2 / n;
    (
        ((centre - half) / den).max(0.0),
        ((centre + half) / den).min(1.0),
    )
}
