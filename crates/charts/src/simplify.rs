//! Fewer vertices for a polyline in backend pixels, none of them moved: the canvas
//! strokes a steady curve of ~570 points, many closer together than a pixel, and the
//! time a canvas takes to stroke a path grows with its vertices. A vertex is
//! dropped only when it lies within `tolerance` px of the simplified line
//! (Douglas–Peucker), so the drawing moves by less than that; the SVG output keeps
//! every point.

/// A point in backend px, as plotters' backends take it.
pub type Px = (i32, i32);

/// The tolerance the page's canvases use \[backend px\]: a quarter pixel, half of what
/// rounding the points to whole pixels already moves them.
pub const CANVAS_TOLERANCE_PX: f64 = 0.25;

/// The vertices of `points` to keep for a polyline that stays within `tolerance` px of
/// every original vertex; the first and the last are always kept. Paths of fewer than
/// three points are returned whole.
pub fn simplify(points: &[Px], tolerance: f64) -> Vec<Px> {
    if points.len() < 3 {
        return points.to_vec();
    }
    let mut keep = vec![false; points.len()];
    keep[0] = true;
    keep[points.len() - 1] = true;
    // Explicit stack of spans (first, last) whose inner points are not yet decided.
    let mut spans = vec![(0, points.len() - 1)];
    while let Some((a, b)) = spans.pop() {
        if b <= a + 1 {
            continue;
        }
        let (far, dist) = farthest(points, a, b);
        if dist > tolerance {
            keep[far] = true;
            spans.push((a, far));
            spans.push((far, b));
        }
    }
    points
        .iter()
        .zip(keep)
        .filter_map(|(p, k)| k.then_some(*p))
        .collect()
}

/// The inner point of `points[a..=b]` farthest from the segment a–b, and its distance.
fn farthest(points: &[Px], a: usize, b: usize) -> (usize, f64) {
    let (pa, pb) = (points[a], points[b]);
    let mut best = (a + 1, -1.0);
    for (i, &p) in points.iter().enumerate().take(b).skip(a + 1) {
        let d = distance_to_segment(p, pa, pb);
        if d > best.1 {
            best = (i, d);
        }
    }
    best
}

/// Distance from `p` to the segment `a`–`b` \[px\].
fn distance_to_segment(p: Px, a: Px, b: Px) -> f64 {
    let f = |q: Px| (f64::from(q.0), f64::from(q.1));
    let ((px, py), (ax, ay), (bx, by)) = (f(p), f(a), f(b));
    let (dx, dy) = (bx - ax, by - ay);
    let len2 = dx * dx + dy * dy;
    let t = if len2 > 0.0 {
        (((px - ax) * dx + (py - ay) * dy) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    let (cx, cy) = (ax + t * dx, ay + t * dy);
    ((px - cx).powi(2) + (py - cy).powi(2)).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    /// Distance from `p` to the nearest segment of the polyline `line`.
    fn distance_to_polyline(p: Px, line: &[Px]) -> f64 {
        line.windows(2)
            .map(|w| distance_to_segment(p, w[0], w[1]))
            .fold(f64::INFINITY, f64::min)
    }

    #[test]
    fn a_straight_run_keeps_its_two_ends() {
        let line: Vec<Px> = (0..100).map(|i| (i, 2 * i + 3)).collect();
        assert_eq!(
            simplify(&line, CANVAS_TOLERANCE_PX),
            vec![(0, 3), (99, 201)]
        );
    }

    #[test]
    fn a_corner_is_kept() {
        let line = [(0, 0), (5, 0), (10, 0), (10, 5), (10, 10)];
        assert_eq!(
            simplify(&line, CANVAS_TOLERANCE_PX),
            vec![(0, 0), (10, 0), (10, 10)]
        );
    }

    #[test]
    fn a_one_pixel_step_is_kept_at_a_quarter_pixel() {
        // The middle point is 1 px off the chord: far more than the tolerance.
        let line = [(0, 0), (10, 1), (20, 0)];
        assert_eq!(simplify(&line, CANVAS_TOLERANCE_PX), line.to_vec());
    }

    #[test]
    fn short_paths_are_returned_whole() {
        assert_eq!(simplify(&[(1, 2), (3, 4)], 10.0), vec![(1, 2), (3, 4)]);
        assert!(simplify(&[], 1.0).is_empty());
    }

    proptest! {
        /// Every dropped vertex lies within the tolerance of the simplified line, the
        /// ends stay, and the kept vertices are a subsequence of the original ones.
        #[test]
        fn every_vertex_stays_within_the_tolerance(
            steps in prop::collection::vec((-3i32..=3, -6i32..=6), 2..300),
            tolerance in 0.05f64..3.0,
        ) {
            let mut line = vec![(0, 0)];
            for (dx, dy) in steps {
                let last = *line.last().unwrap();
                line.push((last.0 + dx, last.1 + dy));
            }
            let kept = simplify(&line, tolerance);
            prop_assert_eq!(kept.first(), line.first());
            prop_assert_eq!(kept.last(), line.last());
            let mut rest = line.iter();
            for k in &kept {
                prop_assert!(rest.any(|p| p == k), "kept vertex {:?} out of order", k);
            }
            for &p in &line {
                let d = distance_to_polyline(p, &kept);
                prop_assert!(d <= tolerance + 1e-9, "vertex {:?} is {} px off", p, d);
            }
        }
    }
}
