//! Envelope (sky-line) Cholesky factorisation of a sparse symmetric positive definite
//! matrix, for the 2-D film's five-point stencil.
//!
//! Why our own and not a crate: with the nodes numbered column by column (y fastest,
//! the pad's short side), the film matrix at the default 0.25 mm cell has 7 200
//! unknowns and an envelope of 60 below the diagonal; the dense band costs
//! n·b²/2 ≈ 13 M multiply–adds: one whole solve (factorisation, pocket responses,
//! orifice Newton) measured 9.3 ms median natively (`cargo bench -p aeropad-model
//! --bench film2d`, on a loaded 2-core machine), and the whole solver is ~100 lines with no dependency. `faer`
//! (the well-kept sparse Cholesky in Rust) brings its SIMD/gemm stack (`faer`,
//! `gemm-*`, `pulp`, `dyn-stack`, `reborrow`, …) into the worker's wasm bundle, where
//! it could not use its SIMD paths anyway; at this size its supernodal ordering would
//! save little over a band whose width is the short side of a 60 × 120 grid.

/// A symmetric matrix stored by rows within its envelope: row k holds columns
/// `first[k] ..= k`.
#[derive(Debug, Clone)]
pub struct Envelope {
    first: Vec<usize>,
    start: Vec<usize>,
    vals: Vec<f64>,
}

impl Envelope {
    /// An all-zero matrix whose row k may hold entries from column `first[k]` to k.
    pub fn new(first: Vec<usize>) -> Self {
        let mut start = Vec::with_capacity(first.len() + 1);
        let mut acc = 0;
        for (k, &f) in first.iter().enumerate() {
            debug_assert!(f <= k);
            start.push(acc);
            acc += k - f + 1;
        }
        start.push(acc);
        Envelope {
            first,
            start,
            vals: vec![0.0; acc],
        }
    }

    /// Order of the matrix.
    pub fn len(&self) -> usize {
        self.first.len()
    }

    /// True for a 0 × 0 matrix.
    pub fn is_empty(&self) -> bool {
        self.first.is_empty()
    }

    fn at(&self, row: usize, col: usize) -> usize {
        self.start[row] + col - self.first[row]
    }

    /// Add `v` to entry (i, j) and (j, i); (i, j) must lie in the envelope.
    pub fn add(&mut self, i: usize, j: usize, v: f64) {
        let (r, c) = if i >= j { (i, j) } else { (j, i) };
        let k = self.at(r, c);
        self.vals[k] += v;
    }

    /// Factor in place into L Lᵀ (L lower, same envelope). Fails on a non-positive pivot.
    pub fn factor(mut self) -> Result<Cholesky, usize> {
        let n = self.len();
        for k in 0..n {
            let fk = self.first[k];
            let sk = self.start[k];
            for j in fk..k {
                let fj = self.first[j];
                let sj = self.start[j];
                let m0 = fk.max(fj);
                let mut s = self.vals[sk + j - fk];
                let rk = &self.vals[sk + m0 - fk..sk + j - fk];
                let rj = &self.vals[sj + m0 - fj..sj + j - fj];
                s -= dot(rk, rj);
                let djj = self.vals[sj + j - fj];
                self.vals[sk + j - fk] = s / djj;
            }
            let row = &self.vals[sk..sk + k - fk];
            let d = self.vals[sk + k - fk] - dot(row, row);
            if !(d > 0.0) {
                return Err(k);
            }
            self.vals[sk + k - fk] = d.sqrt();
        }
        Ok(Cholesky { m: self })
    }
}

/// Dot product with four independent partial sums: a single running sum is bound by
/// the latency of floating-point addition (the factorisation ran ~3× slower with it).
fn dot(a: &[f64], b: &[f64]) -> f64 {
    let n = a.len().min(b.len());
    let (a, b) = (&a[..n], &b[..n]);
    let mut acc = [0.0; 4];
    let (ca, cb) = (a.chunks_exact(4), b.chunks_exact(4));
    let (ra, rb) = (ca.remainder(), cb.remainder());
    for (x, y) in ca.zip(cb) {
        for ((s, xv), yv) in acc.iter_mut().zip(x).zip(y) {
            *s += xv * yv;
        }
    }
    let tail: f64 = ra.iter().zip(rb).map(|(x, y)| x * y).sum();
    (acc[0] + acc[1]) + (acc[2] + acc[3]) + tail
}

/// The factor L of [`Envelope::factor`].
#[derive(Debug, Clone)]
pub struct Cholesky {
    m: Envelope,
}

impl Cholesky {
    /// Solve A x = b in place.
    pub fn solve(&self, b: &mut [f64]) {
        let m = &self.m;
        let n = m.len();
        // L y = b (rows).
        for k in 0..n {
            let (fk, sk) = (m.first[k], m.start[k]);
            let row = &m.vals[sk..sk + k - fk];
            let s = dot(row, &b[fk..k]);
            b[k] = (b[k] - s) / m.vals[sk + k - fk];
        }
        // Lᵀ x = y (columns of Lᵀ are rows of L).
        for k in (0..n).rev() {
            let (fk, sk) = (m.first[k], m.start[k]);
            b[k] /= m.vals[sk + k - fk];
            let xk = b[k];
            for (a, x) in m.vals[sk..sk + k - fk].iter().zip(&mut b[fk..k]) {
                *x -= a * xk;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn solves_a_tridiagonal_system_exactly() {
        // −x_{k−1} + 2 x_k − x_{k+1} = b_k with x = k (k = 1..n, zero ends) gives b = 0
        // except b_n = n + 1.
        let n = 50;
        let mut a = Envelope::new((0..n).map(|k: usize| k.saturating_sub(1)).collect());
        for k in 0..n {
            a.add(k, k, 2.0);
            if k > 0 {
                a.add(k, k - 1, -1.0);
            }
        }
        let l = a.factor().expect("spd");
        let mut b = vec![0.0; n];
        b[n - 1] = (n + 1) as f64;
        l.solve(&mut b);
        for (k, x) in b.iter().enumerate() {
            assert!((x - (k + 1) as f64).abs() < 1e-11, "{k}: {x}");
        }
    }

    #[test]
    fn rejects_an_indefinite_matrix() {
        let mut a = Envelope::new(vec![0, 0]);
        a.add(0, 0, 1.0);
        a.add(1, 1, 1.0);
        a.add(1, 0, 2.0);
        assert_eq!(a.factor().err(), Some(1));
    }
}
