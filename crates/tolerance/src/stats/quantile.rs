//! Sample quantiles by linear interpolation between order statistics (Hyndman & Fan
//! 1996, type 7: R's and NumPy's default).

/// The `p`-quantile (p in \[0, 1\]) of `sorted` (ascending, finite); `None` if empty.
pub fn quantile(sorted: &[f64], p: f64) -> Option<f64> {
    let n = sorted.len();
    if n == 0 || !(0.0..=1.0).contains(&p) {
        return None;
    }
    let h = (n - 1) as f64 * p;
    let lo = h.floor() as usize;
    let hi = (lo + 1).min(n - 1);
    Some(sorted[lo] + (h - lo as f64) * (sorted[hi] - sorted[lo]))
}
