//! Data lines to pixels, clipped to the plot rectangle (non-finite points break them).

use crate::axis::Layout;

/// Map a data polyline to pixels and clip it to the plot area: returns the visible
/// runs (sub-pixel coordinates). Non-finite points break the line.
pub(crate) fn clip_polyline(layout: &Layout, pts: &[(f64, f64)]) -> Vec<Vec<(f64, f64)>> {
    let r = &layout.plot;
    let rect = (r.left as f64, r.top as f64, r.right as f64, r.bottom as f64);
    let mut runs: Vec<Vec<(f64, f64)>> = Vec::new();
    let mut current: Vec<(f64, f64)> = Vec::new();
    let mut prev: Option<(f64, f64)> = None;
    let flush = |current: &mut Vec<(f64, f64)>, runs: &mut Vec<Vec<(f64, f64)>>| {
        if !current.is_empty() {
            runs.push(std::mem::take(current));
        }
    };
    for &(x, y) in pts {
        let p = if x.is_finite() && y.is_finite() {
            let q = layout.to_px_f(x, y);
            if q.0.is_finite() && q.1.is_finite() {
                Some(q)
            } else {
                None
            }
        } else {
            None
        };
        match (prev, p) {
            (_, None) => {
                flush(&mut current, &mut runs);
                prev = None;
            }
            (None, Some(q)) => {
                if inside(q, rect) {
                    current.push(q);
                }
                prev = Some(q);
            }
            (Some(a), Some(q)) => {
                match clip_segment(a, q, rect) {
                    Some((c0, c1)) => {
                        let continues = current.last().is_some_and(|l| {
                            (l.0 - c0.0).abs() < 1e-6 && (l.1 - c0.1).abs() < 1e-6
                        });
                        if !continues {
                            flush(&mut current, &mut runs);
                            current.push(c0);
                        }
                        current.push(c1);
                        // Leaving the area ends this run.
                        if !inside(q, rect) {
                            flush(&mut current, &mut runs);
                        }
                    }
                    None => flush(&mut current, &mut runs),
                }
                prev = Some(q);
            }
        }
    }
    flush(&mut current, &mut runs);
    runs
}

fn inside(p: (f64, f64), (x0, y0, x1, y1): (f64, f64, f64, f64)) -> bool {
    p.0 >= x0 && p.0 <= x1 && p.1 >= y0 && p.1 <= y1
}

/// Liang–Barsky clipping of segment a–b to the rectangle.
fn clip_segment(
    a: (f64, f64),
    b: (f64, f64),
    (x0, y0, x1, y1): (f64, f64, f64, f64),
) -> Option<((f64, f64), (f64, f64))> {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let mut t0: f64 = 0.0;
    let mut t1: f64 = 1.0;
    for (p, q) in [
        (-dx, a.0 - x0),
        (dx, x1 - a.0),
        (-dy, a.1 - y0),
        (dy, y1 - a.1),
    ] {
        if p == 0.0 {
            if q < 0.0 {
                return None;
            }
        } else {
            let t = q / p;
            if p < 0.0 {
                t0 = t0.max(t);
            } else {
                t1 = t1.min(t);
            }
        }
    }
    if t0 > t1 {
        return None;
    }
    Some((
        (a.0 + t0 * dx, a.1 + t0 * dy),
        (a.0 + t1 * dx, a.1 + t1 * dy),
    ))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::axis::AxisScale::Linear;
    use crate::test_util;

    fn layout() -> Layout {
        test_util::layout([0, 0, 100, 100], (0.0, 10.0, Linear), (0.0, 10.0, Linear))
    }

    #[test]
    fn clipping_cuts_at_the_frame_and_breaks_on_non_finite() {
        let l = layout();
        let runs = clip_polyline(
            &l,
            &[
                (5.0, 5.0),
                (5.0, 20.0),
                (6.0, 20.0),
                (6.0, 5.0),
                (f64::INFINITY, 1.0),
                (7.0, 5.0),
                (8.0, 5.0),
            ],
        );
        assert_eq!(runs.len(), 3, "{runs:?}");
        assert_eq!(runs[0], vec![(50.0, 50.0), (50.0, 0.0)]);
        assert_eq!(runs[1], vec![(60.0, 0.0), (60.0, 50.0)]);
        assert_eq!(runs[2], vec![(70.0, 50.0), (80.0, 50.0)]);
        // Huge values clip to the frame instead of overflowing.
        let runs = clip_polyline(&l, &[(5.0, 5.0), (5.0, 1e300)]);
        assert_eq!(runs, vec![vec![(50.0, 50.0), (50.0, 0.0)]]);
    }
}
