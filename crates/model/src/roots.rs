//! Bracketed scalar root finding: Brent's method (the classic `zeroin`, Brent 1973,
//! ch. 4). Hand-written rather than taken from the `roots` crate, whose 0.0.8 Brent
//! evaluates f three times per iteration and failed to converge at ulp tolerances here
//! (measured: ARCHITECTURE.md, "Numerics").

/// Why a root was not found.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RootError {
    /// f(a) and f(b) have the same sign.
    NotBracketed,
    /// f returned NaN.
    NotANumber,
    /// The iteration limit was reached.
    NoConvergence,
}

/// A root of `f` in \[a, b\] (f(a)·f(b) ≤ 0) to within `tol + 4 ε |x|`.
/// Converges superlinearly on smooth f and never worse than bisection.
pub fn brent(mut f: impl FnMut(f64) -> f64, a: f64, b: f64, tol: f64) -> Result<f64, RootError> {
    let (fa, fb) = (f(a), f(b));
    brent_with(&mut f, a, fa, b, fb, tol)
}

/// As [`brent`], with f(a) and f(b) already known.
pub fn brent_with(
    f: &mut impl FnMut(f64) -> f64,
    a: f64,
    fa: f64,
    b: f64,
    fb: f64,
    tol: f64,
) -> Result<f64, RootError> {
    let (mut a, mut b, mut fa, mut fb) = (a, b, fa, fb);
    if fa.is_nan() || fb.is_nan() {
        return Err(RootError::NotANumber);
    }
    if fa == 0.0 {
        return Ok(a);
    }
    if fb == 0.0 {
        return Ok(b);
    }
    if fa.signum() == fb.signum() {
        return Err(RootError::NotBracketed);
    }
    let (mut c, mut fc) = (a, fa);
    let (mut d, mut e) = (b - a, b - a);
    for _ in 0..200 {
        if fb.signum() == fc.signum() {
            c = a;
            fc = fa;
            d = b - a;
            e = d;
        }
        if fc.abs() < fb.abs() {
            a = b;
            b = c;
            c = a;
            fa = fb;
            fb = fc;
            fc = fa;
        }
        let tol1 = 2.0 * f64::EPSILON * b.abs() + 0.5 * tol;
        let xm = 0.5 * (c - b);
        if xm.abs() <= tol1 || fb == 0.0 {
            return Ok(b);
        }
        (d, e) = next_step((a, fa), (b, fb), (c, fc), (xm, tol1), (d, e));
        a = b;
        fa = fb;
        b += if d.abs() > tol1 { d } else { tol1.copysign(xm) };
        fb = f(b);
        if fb.is_nan() {
            return Err(RootError::NotANumber);
        }
    }
    Err(RootError::NoConvergence)
}

/// Brent's next step and the one before it, (d, e): inverse quadratic interpolation
/// (secant when only two points differ) when it is safe and fast enough, else
/// bisection (d = e = xm, half the bracket [b, c]).
fn next_step(
    (a, fa): (f64, f64),
    (b, fb): (f64, f64),
    (c, fc): (f64, f64),
    (xm, tol1): (f64, f64),
    (d, e): (f64, f64),
) -> (f64, f64) {
    if !(e.abs() >= tol1 && fa.abs() > fb.abs()) {
        return (xm, xm);
    }
    let s = fb / fa;
    let (mut p, mut q);
    if a == c {
        p = 2.0 * xm * s;
        q = 1.0 - s;
    } else {
        let qq = fa / fc;
        let r = fb / fc;
        p = s * (2.0 * xm * qq * (qq - r) - (b - a) * (r - 1.0));
        q = (qq - 1.0) * (r - 1.0) * (s - 1.0);
    }
    if p > 0.0 {
        q = -q;
    } else {
        p = -p;
    }
    if 2.0 * p < (3.0 * xm * q - (tol1 * q).abs()).min((e * q).abs()) {
        (p / q, d)
    } else {
        (xm, xm)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn closed_forms() {
        let r = brent(|x| x * x - 2.0, 0.0, 2.0, 0.0).unwrap();
        assert!((r - 2f64.sqrt()).abs() <= 4.0 * f64::EPSILON);
        let r = brent(|x| x.cos() - x, 0.0, 1.0, 0.0).unwrap();
        assert!((r.cos() - r).abs() < 1e-15);
        // Steep, nearly singular: √ near the root, like φ(r) near r = 1.
        let r = brent(|x: f64| (1.0 - x).max(0.0).sqrt() - 1e-4, 0.0, 1.0, 0.0).unwrap();
        assert!((r - (1.0 - 1e-8)).abs() < 1e-15);
    }

    #[test]
    fn counts_evaluations() {
        let mut n = 0;
        brent(
            |x| {
                n += 1;
                x.exp() - 3.0
            },
            0.0,
            2.0,
            0.0,
        )
        .unwrap();
        assert!(n <= 12, "{n} evaluations");
    }

    #[test]
    fn errors() {
        assert_eq!(
            brent(|x| x * x + 1.0, -1.0, 1.0, 0.0),
            Err(RootError::NotBracketed)
        );
        assert_eq!(
            brent(|_| f64::NAN, -1.0, 1.0, 0.0),
            Err(RootError::NotANumber)
        );
        assert_eq!(brent(|x| x, 0.0, 1.0, 0.0), Ok(0.0));
    }
}
