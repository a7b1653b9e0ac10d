//! One loop over sample indices for every stage that runs many parts.

/// `f(0) … f(n − 1)` in order: over rayon's threads with `parallel`, serial without.
/// The results do not depend on the number of threads.
pub(crate) fn map_indices<T: Send>(n: usize, f: impl Fn(usize) -> T + Sync + Send) -> Vec<T> {
    #[cfg(feature = "parallel")]
    {
        use rayon::prelude::*;
        (0..n).into_par_iter().map(f).collect()
    }
    #[cfg(not(feature = "parallel"))]
    {
        (0..n).map(f).collect()
    }
}
