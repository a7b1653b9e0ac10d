//! Moving the readout's point without a pointer: keyboard steps along a curve, and
//! keeping the point in place (same gap) when the curves are recomputed. (The pointer
//! pick itself is [`aeropad_charts::nearest`], in pixel space through the chart layout.)

use aeropad_model::steady::SteadyCurve;

/// Index of the point of `curve` whose gap is nearest `h` \[m\] (to keep a readout on
/// the "same place" when the curve is recomputed).
pub fn nearest_gap(curve: &SteadyCurve, h: f64) -> Option<usize> {
    curve
        .points
        .iter()
        .enumerate()
        .filter(|(_, p)| p.h.is_finite())
        .min_by(|(_, a), (_, b)| (a.h - h).abs().total_cmp(&(b.h - h).abs()))
        .map(|(i, _)| i)
}

/// Step `by` points from `index` along a curve of `len` points, clamped to its ends.
pub fn step(index: usize, by: isize, len: usize) -> usize {
    if len == 0 {
        return 0;
    }
    index.saturating_add_signed(by).min(len - 1)
}

#[cfg(test)]
mod tests {
    use super::*;
    use aeropad_model::params::Params;
    use aeropad_model::steady::{solve_curve, CurveOptions};

    #[test]
    fn gap_and_steps() {
        let c = solve_curve(&Params::default(), &CurveOptions::default()).unwrap();
        let i = nearest_gap(&c, c.points[200].h).unwrap();
        assert_eq!(c.points[i].h, c.points[200].h);
        assert_eq!(step(5, -10, 100), 0);
        assert_eq!(step(5, 10, 100), 15);
        assert_eq!(step(95, 10, 100), 99);
        assert_eq!(step(0, 1, 0), 0);
    }
}
