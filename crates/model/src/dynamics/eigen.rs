//! Small dense linear algebra for the dynamics: eigenvalues of a real N×N matrix
//! (balancing, Hessenberg reduction, Francis double-shift QR), a pivoted linear solve,
//! and the minimal complex arithmetic the dynamic stiffness needs.
//!
//! Written here rather than taken from `nalgebra`: the matrices are at most 4×4, the
//! three EISPACK routines (`balanc`, `elmhes`, `hqr`) are ~150 lines, and they avoid a
//! large generic dependency in the wasm bundle. Tests check the spectra against the
//! characteristic-polynomial invariants (trace, principal minors, determinant).

// Index loops mirror the EISPACK algorithms' subscripts; iterator forms would obscure them.
#![allow(clippy::needless_range_loop)]

use serde::{Deserialize, Serialize};
use std::ops::{Add, Div, Mul, Neg, Sub};

/// A complex number (an eigenvalue in 1/s, or a dynamic stiffness in N/m).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct Complex {
    /// Real part.
    pub re: f64,
    /// Imaginary part.
    pub im: f64,
}

impl Complex {
    /// `re + i·im`.
    pub const fn new(re: f64, im: f64) -> Self {
        Complex { re, im }
    }

    /// Modulus |z|.
    pub fn abs(self) -> f64 {
        self.re.hypot(self.im)
    }

    /// Argument in radians, (−π, π].
    pub fn arg(self) -> f64 {
        self.im.atan2(self.re)
    }
}

impl Add for Complex {
    type Output = Complex;
    fn add(self, o: Complex) -> Complex {
        Complex::new(self.re + o.re, self.im + o.im)
    }
}

impl Sub for Complex {
    type Output = Complex;
    fn sub(self, o: Complex) -> Complex {
        Complex::new(self.re - o.re, self.im - o.im)
    }
}

impl Mul for Complex {
    type Output = Complex;
    fn mul(self, o: Complex) -> Complex {
        Complex::new(
            self.re * o.re - self.im * o.im,
            self.re * o.im + self.im * o.re,
        )
    }
}

impl Mul<f64> for Complex {
    type Output = Complex;
    fn mul(self, s: f64) -> Complex {
        Complex::new(self.re * s, self.im * s)
    }
}

impl Div for Complex {
    type Output = Complex;
    fn div(self, o: Complex) -> Complex {
        // Smith's algorithm: no overflow for widely scaled operands.
        if o.re.abs() >= o.im.abs() {
            let r = o.im / o.re;
            let d = o.re + o.im * r;
            Complex::new((self.re + self.im * r) / d, (self.im - self.re * r) / d)
        } else {
            let r = o.re / o.im;
            let d = o.re * r + o.im;
            Complex::new((self.re * r + self.im) / d, (self.im * r - self.re) / d)
        }
    }
}

impl Neg for Complex {
    type Output = Complex;
    fn neg(self) -> Complex {
        Complex::new(-self.re, -self.im)
    }
}

/// The QR iteration did not converge (30 iterations on one eigenvalue), or the
/// matrix has a non-finite entry.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct EigenFailure;

/// Eigenvalues of a real square matrix, sorted by decreasing real part (the least damped
/// first); a complex pair appears as `(re, +im)`, `(re, −im)`.
pub fn eigenvalues<const N: usize>(a: &[[f64; N]; N]) -> Result<[Complex; N], EigenFailure> {
    if a.iter().flatten().any(|v| !v.is_finite()) {
        return Err(EigenFailure);
    }
    let mut m = *a;
    balance(&mut m);
    hessenberg(&mut m);
    let mut w = hqr(&mut m)?;
    // Descending by re, then by im: two stable passes, the last key first.
    crate::sort::by_key_descending(&mut w, |x| x.im);
    crate::sort::by_key_descending(&mut w, |x| x.re);
    Ok(w)
}

/// Largest real part of the spectrum (the spectral abscissa) \[same unit as the entries\].
pub fn spectral_abscissa<const N: usize>(a: &[[f64; N]; N]) -> Result<f64, EigenFailure> {
    Ok(eigenvalues(a)?[0].re)
}

/// Diagonal similarity that equalises row and column norms (EISPACK `balanc`, radix 2,
/// so it is exact in floating point). Leaves the eigenvalues unchanged.
fn balance<const N: usize>(a: &mut [[f64; N]; N]) {
    const RADIX: f64 = 2.0;
    const SQRDX: f64 = RADIX * RADIX;
    let mut done = false;
    let mut sweeps = 0;
    while !done && sweeps < 100 {
        done = true;
        sweeps += 1;
        for i in 0..N {
            let (mut r, mut c) = (0.0, 0.0);
            for j in 0..N {
                if j != i {
                    c += a[j][i].abs();
                    r += a[i][j].abs();
                }
            }
            if c == 0.0 || r == 0.0 {
                continue;
            }
            let s = c + r;
            let mut f = 1.0;
            let mut g = r / RADIX;
            while c < g {
                f *= RADIX;
                c *= SQRDX;
            }
            g = r * RADIX;
            while c > g {
                f /= RADIX;
                c /= SQRDX;
            }
            if (c + r) / f < 0.95 * s {
                done = false;
                let g = 1.0 / f;
                for j in 0..N {
                    a[i][j] *= g;
                }
                for row in a.iter_mut() {
                    row[i] *= f;
                }
            }
        }
    }
}

/// Reduction to upper Hessenberg form by stabilised elementary similarity transforms
/// (EISPACK `elmhes`); entries below the subdiagonal are zeroed.
fn hessenberg<const N: usize>(a: &mut [[f64; N]; N]) {
    for m in 1..N.saturating_sub(1) {
        let mut x = 0.0f64;
        let mut i = m;
        for (j, row) in a.iter().enumerate().skip(m) {
            if row[m - 1].abs() > x.abs() {
                x = row[m - 1];
                i = j;
            }
        }
        if i != m {
            a.swap(i, m);
            for row in a.iter_mut() {
                row.swap(i, m);
            }
        }
        if x != 0.0 {
            for i in m + 1..N {
                let mut y = a[i][m - 1];
                if y != 0.0 {
                    y /= x;
                    a[i][m - 1] = y;
                    for j in m..N {
                        a[i][j] -= y * a[m][j];
                    }
                    for row in a.iter_mut() {
                        row[m] += y * row[i];
                    }
                }
            }
        }
    }
    for (i, row) in a.iter_mut().enumerate() {
        for v in row.iter_mut().take(i.saturating_sub(1)) {
            *v = 0.0;
        }
    }
}

/// Eigenvalues of an upper Hessenberg matrix by the Francis double-shift QR iteration
/// with exceptional shifts (EISPACK `hqr`). Destroys `a`.
fn hqr<const N: usize>(a: &mut [[f64; N]; N]) -> Result<[Complex; N], EigenFailure> {
    let mut w = [Complex::default(); N];
    if N == 0 {
        return Ok(w);
    }
    let anorm = hessenberg_norm(a);
    let mut nn = N as isize - 1;
    let mut t = 0.0;
    while nn >= 0 {
        let mut its = 0;
        loop {
            let n = nn as usize;
            let l = small_subdiagonal(a, n, anorm);
            if l == n {
                // One root found.
                w[n] = Complex::new(a[n][n] + t, 0.0);
                nn -= 1;
            } else if l + 1 == n {
                // Two roots found.
                (w[n - 1], w[n]) = two_roots(a, n, t);
                nn -= 2;
            } else {
                // No roots yet: a double-shift QR sweep on rows l..=n.
                if its == 30 {
                    return Err(EigenFailure);
                }
                let mut shift = (a[n][n], a[n - 1][n - 1], a[n][n - 1] * a[n - 1][n]);
                if its == 10 || its == 20 {
                    shift = exceptional_shift(a, n, shift.0, &mut t);
                }
                its += 1;
                qr_sweep(a, l, n, shift);
            }
            // Continue on the same block while it is not yet split off.
            if nn < 0 || l + 1 >= nn as usize {
                break;
            }
        }
    }
    Ok(w)
}

/// Σ |a_ij| over the Hessenberg part (j ≥ i − 1): the scale of "small" in [`hqr`].
fn hessenberg_norm<const N: usize>(a: &[[f64; N]; N]) -> f64 {
    let mut anorm = 0.0;
    for (i, row) in a.iter().enumerate() {
        for v in row.iter().skip(i.saturating_sub(1)) {
            anorm += v.abs();
        }
    }
    anorm
}

/// The row l ≤ n of the last negligible subdiagonal element of the active block
/// (set to 0), or 0: where the block rows l..=n split off.
fn small_subdiagonal<const N: usize>(a: &mut [[f64; N]; N], n: usize, anorm: f64) -> usize {
    let mut l = n;
    while l > 0 {
        let mut s = a[l - 1][l - 1].abs() + a[l][l].abs();
        if s == 0.0 {
            s = anorm;
        }
        if a[l][l - 1].abs() <= f64::EPSILON * s {
            a[l][l - 1] = 0.0;
            break;
        }
        l -= 1;
    }
    l
}

/// The two eigenvalues (w_{n−1}, w_n) of the trailing 2 × 2 block, shifted back by `t`.
fn two_roots<const N: usize>(a: &[[f64; N]; N], n: usize, t: f64) -> (Complex, Complex) {
    let (mut x, y) = (a[n][n], a[n - 1][n - 1]);
    let ww = a[n][n - 1] * a[n - 1][n];
    let p = 0.5 * (y - x);
    let q = p * p + ww;
    let mut z = q.abs().sqrt();
    x += t;
    if q >= 0.0 {
        z = p + z.copysign(p);
        let lower = Complex::new(if z != 0.0 { x - ww / z } else { x + z }, 0.0);
        (Complex::new(x + z, 0.0), lower)
    } else {
        (Complex::new(x + p, z), Complex::new(x + p, -z))
    }
}

/// An exceptional shift after 10 and 20 fruitless sweeps: subtract `x` from the
/// diagonal (added to `t`) and return the shift (x, y, w) that breaks the cycle.
fn exceptional_shift<const N: usize>(
    a: &mut [[f64; N]; N],
    n: usize,
    x: f64,
    t: &mut f64,
) -> (f64, f64, f64) {
    *t += x;
    for (i, row) in a.iter_mut().enumerate().take(n + 1) {
        row[i] -= x;
    }
    let s = a[n][n - 1].abs() + a[n - 1][n - 2].abs();
    let x = 0.75 * s;
    (x, x, -0.4375 * s * s)
}

/// One double-shift QR sweep on rows l..=n with the shift (x, y, w): from the row m
/// where two consecutive subdiagonal elements are small, a chain of reflections.
fn qr_sweep<const N: usize>(a: &mut [[f64; N]; N], l: usize, n: usize, shift: (f64, f64, f64)) {
    let (m, pqr) = sweep_start(a, l, n, shift);
    for i in m..n - 1 {
        a[i + 2][i] = 0.0;
        if i != m {
            a[i + 2][i - 1] = 0.0;
        }
    }
    for k in m..n {
        francis_step(a, (l, m, n, k), pqr);
    }
}

/// The first row m ≥ l of the sweep (two consecutive small subdiagonal elements) and
/// the first column (p, q, r) of the double-shifted matrix there, scaled.
fn sweep_start<const N: usize>(
    a: &[[f64; N]; N],
    l: usize,
    n: usize,
    (x, y, ww): (f64, f64, f64),
) -> (usize, (f64, f64, f64)) {
    let mut m = n - 2;
    loop {
        let z = a[m][m];
        let rr = x - z;
        let ss = y - z;
        let mut p = (rr * ss - ww) / a[m + 1][m] + a[m][m + 1];
        let mut q = a[m + 1][m + 1] - z - rr - ss;
        let mut r = a[m + 2][m + 1];
        let s = p.abs() + q.abs() + r.abs();
        p /= s;
        q /= s;
        r /= s;
        if m == l {
            return (m, (p, q, r));
        }
        let u = a[m][m - 1].abs() * (q.abs() + r.abs());
        let v = p.abs() * (a[m - 1][m - 1].abs() + z.abs() + a[m + 1][m + 1].abs());
        if u <= f64::EPSILON * v {
            return (m, (p, q, r));
        }
        m -= 1;
    }
}

/// The reflection of the sweep at column `k` (rows k..k+2): from (p, q, r) at k = m,
/// from the bulge below the subdiagonal after; applied to the rows and the columns.
fn francis_step<const N: usize>(
    a: &mut [[f64; N]; N],
    (l, m, n, k): (usize, usize, usize, usize),
    (mut p, mut q, mut r): (f64, f64, f64),
) {
    let mut x = 0.0;
    if k != m {
        p = a[k][k - 1];
        q = a[k + 1][k - 1];
        r = if k + 1 != n { a[k + 2][k - 1] } else { 0.0 };
        x = p.abs() + q.abs() + r.abs();
        if x != 0.0 {
            p /= x;
            q /= x;
            r /= x;
        }
    }
    let s = (p * p + q * q + r * r).sqrt().copysign(p);
    if s == 0.0 {
        return;
    }
    if k == m {
        if l != m {
            a[k][k - 1] = -a[k][k - 1];
        }
    } else {
        a[k][k - 1] = -s * x;
    }
    p += s;
    let (x, y, z) = (p / s, q / s, r / s);
    q /= p;
    r /= p;
    // Row modification.
    for j in k..=n {
        let mut pp = a[k][j] + q * a[k + 1][j];
        if k + 1 != n {
            pp += r * a[k + 2][j];
            a[k + 2][j] -= pp * z;
        }
        a[k + 1][j] -= pp * y;
        a[k][j] -= pp * x;
    }
    // Column modification.
    let mmin = if n < k + 3 { n } else { k + 3 };
    for row in a.iter_mut().take(mmin + 1).skip(l) {
        let mut pp = x * row[k] + y * row[k + 1];
        if k + 1 != n {
            pp += z * row[k + 2];
            row[k + 2] -= pp * r;
        }
        row[k + 1] -= pp * q;
        row[k] -= pp;
    }
}

/// An LU factorisation with partial pivoting, for repeated solves with one matrix.
#[derive(Debug, Clone, Copy)]
pub struct Lu<const N: usize> {
    lu: [[f64; N]; N],
    perm: [usize; N],
}

impl<const N: usize> Lu<N> {
    /// Factor `a`; `None` if it is singular (a pivot below 1e-300) or not finite.
    pub fn new(a: &[[f64; N]; N]) -> Option<Self> {
        let mut lu = *a;
        let mut perm: [usize; N] = std::array::from_fn(|i| i);
        for col in 0..N {
            let piv = (col..N).max_by(|&i, &j| lu[i][col].abs().total_cmp(&lu[j][col].abs()))?;
            if !(lu[piv][col].abs() > 1e-300) || !lu[piv][col].is_finite() {
                return None;
            }
            lu.swap(piv, col);
            perm.swap(piv, col);
            for i in col + 1..N {
                let f = lu[i][col] / lu[col][col];
                lu[i][col] = f;
                for j in col + 1..N {
                    lu[i][j] -= f * lu[col][j];
                }
            }
        }
        Some(Lu { lu, perm })
    }

    /// Solve `a x = b`.
    pub fn solve(&self, b: &[f64; N]) -> [f64; N] {
        let mut x: [f64; N] = std::array::from_fn(|i| b[self.perm[i]]);
        for i in 0..N {
            for j in 0..i {
                x[i] -= self.lu[i][j] * x[j];
            }
        }
        for i in (0..N).rev() {
            for j in i + 1..N {
                x[i] -= self.lu[i][j] * x[j];
            }
            x[i] /= self.lu[i][i];
        }
        x
    }
}

/// Solve `a x = b` by Gaussian elimination with partial pivoting. `None` if singular
/// (a pivot below 1e-300) or the result is not finite.
pub fn solve<const N: usize>(a: &[[f64; N]; N], b: &[f64; N]) -> Option<[f64; N]> {
    let x = Lu::new(a)?.solve(b);
    x.iter().all(|v| v.is_finite()).then_some(x)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// e_k(λ) = sum of the k×k principal minors of `a`, for a 4×4 matrix.
    fn invariants(a: &[[f64; 4]; 4]) -> [f64; 4] {
        let det2 = |i: usize, j: usize| a[i][i] * a[j][j] - a[i][j] * a[j][i];
        let det3 = |i: usize, j: usize, k: usize| {
            a[i][i] * (a[j][j] * a[k][k] - a[j][k] * a[k][j])
                - a[i][j] * (a[j][i] * a[k][k] - a[j][k] * a[k][i])
                + a[i][k] * (a[j][i] * a[k][j] - a[j][j] * a[k][i])
        };
        let tr = a[0][0] + a[1][1] + a[2][2] + a[3][3];
        let mut e2 = 0.0;
        for i in 0..4 {
            for j in i + 1..4 {
                e2 += det2(i, j);
            }
        }
        let e3 = det3(1, 2, 3) + det3(0, 2, 3) + det3(0, 1, 3) + det3(0, 1, 2);
        // Determinant by cofactors along row 0.
        let minor = |c: usize| {
            let cols: Vec<usize> = (0..4).filter(|&k| k != c).collect();
            let m = |r: usize, k: usize| a[r][cols[k]];
            m(1, 0) * (m(2, 1) * m(3, 2) - m(2, 2) * m(3, 1))
                - m(1, 1) * (m(2, 0) * m(3, 2) - m(2, 2) * m(3, 0))
                + m(1, 2) * (m(2, 0) * m(3, 1) - m(2, 1) * m(3, 0))
        };
        let det = a[0][0] * minor(0) - a[0][1] * minor(1) + a[0][2] * minor(2) - a[0][3] * minor(3);
        [tr, e2, e3, det]
    }

    fn elementary(w: &[Complex; 4]) -> [Complex; 4] {
        let mut e = [Complex::default(); 4];
        e[0] = w.iter().fold(Complex::default(), |s, &z| s + z);
        for i in 0..4 {
            for j in i + 1..4 {
                e[1] = e[1] + w[i] * w[j];
                for k in j + 1..4 {
                    e[2] = e[2] + w[i] * w[j] * w[k];
                }
            }
        }
        e[3] = w[0] * w[1] * w[2] * w[3];
        e
    }

    /// Deterministic pseudo-random numbers in [−1, 1) (xorshift).
    fn rng(seed: &mut u64) -> f64 {
        *seed ^= *seed << 13;
        *seed ^= *seed >> 7;
        *seed ^= *seed << 17;
        (*seed >> 11) as f64 / (1u64 << 52) as f64 - 1.0
    }

    #[test]
    fn spectra_match_the_characteristic_polynomial() {
        let mut seed = 0x9e37_79b9_7f4a_7c15u64;
        for trial in 0..500 {
            let mut a = [[0.0; 4]; 4];
            // Badly scaled rows/columns, as in the pad's Jacobian (Pa, m, m/s).
            let scales = [1e5, 1e5, 1e-5, 1e-2];
            for i in 0..4 {
                for j in 0..4 {
                    a[i][j] = rng(&mut seed) * 1e3 * scales[i] / scales[j];
                }
            }
            let w = eigenvalues(&a).expect("converges");
            let e = elementary(&w);
            let inv = invariants(&a);
            for k in 0..4 {
                // det(λI − A) = λ⁴ − e₁λ³ + e₂λ² − e₃λ + e₄: the elementary symmetric
                // functions of the spectrum equal the sums of the principal minors.
                let scale = (1e3f64).powi(k as i32 + 1) * 10.0;
                assert!(
                    (e[k].re - inv[k]).abs() <= 1e-9 * scale,
                    "trial {trial} k {k}: {:?} vs {}",
                    e[k],
                    inv[k]
                );
                assert!(
                    e[k].im.abs() <= 1e-9 * scale,
                    "trial {trial} k {k}: imaginary {:?}",
                    e[k]
                );
            }
            // Sorted, and pairs conjugate.
            for i in 0..3 {
                assert!(w[i].re >= w[i + 1].re);
            }
        }
    }

    #[test]
    fn known_spectrum_by_similarity() {
        // Block diagonal with −1 ± 100i, −3, −2e4, hidden by a fixed similarity.
        let d = [
            [-1.0, 100.0, 0.0, 0.0],
            [-100.0, -1.0, 0.0, 0.0],
            [0.0, 0.0, -3.0, 0.0],
            [0.0, 0.0, 0.0, -2e4],
        ];
        let s = [
            [1.0, 2.0, 0.0, 1.0],
            [0.0, 1.0, 3.0, 0.0],
            [1.0, 0.0, 1.0, 0.5],
            [0.0, 1.0, 0.0, 2.0],
        ];
        let mut sd = [[0.0; 4]; 4];
        for i in 0..4 {
            for j in 0..4 {
                sd[i][j] = (0..4).map(|k| s[i][k] * d[k][j]).sum();
            }
        }
        // a = S D S⁻¹, column by column: a e_j = S D (S⁻¹ e_j).
        let mut a = [[0.0; 4]; 4];
        for j in 0..4 {
            let mut e = [0.0; 4];
            e[j] = 1.0;
            let col = solve(&s, &e).expect("regular");
            for i in 0..4 {
                a[i][j] = (0..4).map(|k| sd[i][k] * col[k]).sum();
            }
        }
        let w = eigenvalues(&a).expect("converges");
        let want = [
            Complex::new(-1.0, 100.0),
            Complex::new(-1.0, -100.0),
            Complex::new(-3.0, 0.0),
            Complex::new(-2e4, 0.0),
        ];
        for (got, want) in w.iter().zip(want) {
            assert!(
                (*got - want).abs() < 1e-9 * want.abs().max(1.0),
                "{got:?} vs {want:?}"
            );
        }
    }

    #[test]
    fn small_sizes_and_failures() {
        let w = eigenvalues(&[[0.0, 1.0], [-4.0, 0.0]]).expect("2x2");
        assert!(
            (w[0].re).abs() < 1e-15 && (w[0].im - 2.0).abs() < 1e-14,
            "{w:?}"
        );
        let w = eigenvalues(&[[5.0]]).expect("1x1");
        assert_eq!(w[0], Complex::new(5.0, 0.0));
        assert_eq!(
            eigenvalues(&[[f64::NAN, 0.0], [0.0, 1.0]]),
            Err(EigenFailure)
        );
        assert_eq!(solve(&[[1.0, 2.0], [2.0, 4.0]], &[1.0, 1.0]), None);
        let x = solve(&[[0.0, 2.0], [3.0, 1.0]], &[4.0, 5.0]).expect("regular");
        assert!((x[0] - 1.0).abs() < 1e-15 && (x[1] - 2.0).abs() < 1e-15);
        // Pivoting across three rows; check A x = b.
        let a = [[1e-3, 2.0, 3.0], [4.0, 5.0, 6.0], [7.0, 8.0, 10.0]];
        let b = [1.0, -2.0, 0.5];
        let x = solve(&a, &b).expect("regular");
        for i in 0..3 {
            let r: f64 = (0..3).map(|j| a[i][j] * x[j]).sum::<f64>() - b[i];
            assert!(r.abs() < 1e-13, "row {i}: {r}");
        }
    }

    #[test]
    fn complex_division() {
        let a = Complex::new(3.0, -4.0);
        let b = Complex::new(1e-200, 2e-200);
        let q = a / b;
        let back = q * b;
        assert!((back - a).abs() < 1e-14 * a.abs(), "{back:?}");
        assert!((Complex::new(0.0, 1.0).arg() - std::f64::consts::FRAC_PI_2).abs() < 1e-16);
    }
}
