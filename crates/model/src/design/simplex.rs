//! Nelder–Mead simplex search on the unit square (Nelder & Mead 1965, with the usual
//! coefficients: reflection 1, expansion 2, contraction ½, shrink ½). Points are clamped
//! into the square. It needs no gradient and turns its simplex along a narrow valley,
//! which is what the gap-spread objective (a max − min, so kinked) has.

/// A point of the square and its objective value.
pub type Vertex = ([f64; 2], f64);

fn clamp(p: [f64; 2]) -> [f64; 2] {
    [p[0].clamp(0.0, 1.0), p[1].clamp(0.0, 1.0)]
}

fn lerp(a: [f64; 2], b: [f64; 2], t: f64) -> [f64; 2] {
    clamp([a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])])
}

/// Minimise `f` from `start` with a first simplex of side `size`, until the simplex is
/// smaller than `tol` (each side) or `budget` evaluations are spent. Returns the best
/// vertex.
pub fn nelder_mead(
    f: &mut impl FnMut([f64; 2]) -> f64,
    start: [f64; 2],
    size: f64,
    tol: f64,
    budget: usize,
) -> Vertex {
    let s0 = clamp(start);
    let s1 = clamp([s0[0] + size, s0[1]]);
    let s1 = if s1 == s0 {
        clamp([s0[0] - size, s0[1]])
    } else {
        s1
    };
    let s2 = clamp([s0[0], s0[1] + size]);
    let s2 = if s2 == s0 {
        clamp([s0[0], s0[1] - size])
    } else {
        s2
    };
    let mut simplex: Vec<Vertex> = [s0, s1, s2].into_iter().map(|p| (p, f(p))).collect();
    let mut used = 3;
    while used < budget {
        simplex.sort_by(|a, b| a.1.total_cmp(&b.1));
        let span = (1..3)
            .map(|i| {
                let d = [
                    simplex[i].0[0] - simplex[0].0[0],
                    simplex[i].0[1] - simplex[0].0[1],
                ];
                d[0].abs().max(d[1].abs())
            })
            .fold(0.0, f64::max);
        if span < tol {
            break;
        }
        let centre = lerp(simplex[0].0, simplex[1].0, 0.5);
        let worst = simplex[2];
        let reflected = lerp(worst.0, centre, 2.0);
        let fr = f(reflected);
        used += 1;
        if fr < simplex[0].1 {
            let expanded = lerp(worst.0, centre, 3.0);
            let fe = f(expanded);
            used += 1;
            simplex[2] = if fe < fr {
                (expanded, fe)
            } else {
                (reflected, fr)
            };
        } else if fr < simplex[1].1 {
            simplex[2] = (reflected, fr);
        } else {
            // Contract towards the better of the worst and its reflection.
            let (toward, ft) = if fr < worst.1 { (reflected, fr) } else { worst };
            let contracted = lerp(centre, toward, 0.5);
            let fc = f(contracted);
            used += 1;
            if fc < ft {
                simplex[2] = (contracted, fc);
            } else {
                let best = simplex[0].0;
                for v in simplex.iter_mut().skip(1) {
                    let p = lerp(best, v.0, 0.5);
                    *v = (p, f(p));
                    used += 1;
                }
            }
        }
    }
    simplex
        .into_iter()
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .unwrap_or((s0, f64::INFINITY))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn simplex_follows_a_narrow_diagonal_valley_to_its_floor() {
        // A valley along u = v (width ~1e-3 across it), floor value |u − 0.7| at the bottom.
        let mut calls = 0;
        let mut f = |p: [f64; 2]| {
            calls += 1;
            1e3 * (p[0] - p[1]).abs() + (p[0] - 0.7).abs()
        };
        let (x, fx) = nelder_mead(&mut f, [0.2, 0.25], 0.1, 1e-7, 2000);
        assert!(
            (x[0] - 0.7).abs() < 1e-4 && (x[1] - 0.7).abs() < 1e-4,
            "{x:?} {fx}"
        );
        assert!(calls <= 2000);
    }

    #[test]
    fn simplex_stays_in_the_square_and_within_budget() {
        let mut calls = 0;
        let mut f = |p: [f64; 2]| {
            calls += 1;
            assert!((0.0..=1.0).contains(&p[0]) && (0.0..=1.0).contains(&p[1]));
            -(p[0] + p[1])
        };
        let (x, _) = nelder_mead(&mut f, [0.9, 0.9], 0.3, 1e-9, 40);
        assert!(x[0] > 0.99 && x[1] > 0.99, "{x:?}");
        assert!(calls <= 41);
    }
}
