//! The gap window of the steady charts, chosen from the curves: the paper's 0–40 µm
//! whenever the valve's regulation region lies inside it (every preset), otherwise a
//! nice range from 0 that covers the characteristic, so a pad whose valve regulates
//! at 60 µm, or never regulates, is still drawn where its curve is.

use aeropad_model::{SteadyCurve, Zone};

/// The paper's gap window \[µm\] (Ghodsiyeh 2019, figs. 7–11).
pub const PAPER_GAP_WINDOW_UM: (f64, f64) = (0.0, 40.0);

/// Share of the largest load below which a point no longer counts as part of the
/// characteristic (the load tail of a wide gap is not worth the axis).
const LOAD_TAIL: f64 = 0.02;

/// Head room above the characteristic's largest gap.
const HEAD_ROOM: f64 = 1.1;

/// The gap window \[µm\] for [`crate::Scene::h_range_um`] from the curves to draw:
/// [`PAPER_GAP_WINDOW_UM`] if every curve's regulation region (its
/// [`Zone::Regulation`] points, B and C) lies inside it, else `(0, top)` with `top`
/// a nice number (1, 2, 2.5, 5 × 10ⁿ) above both the regulation region and the gaps
/// that carry at least 2 % of the curve's largest load. Curves without a finite point
/// leave the paper's window.
pub fn gap_window_um<'a>(curves: impl IntoIterator<Item = &'a SteadyCurve>) -> (f64, f64) {
    let mut regulation_top: f64 = 0.0;
    let mut load_top: f64 = 0.0;
    for c in curves {
        regulation_top = regulation_top.max(regulation_top_um(c));
        load_top = load_top.max(loaded_top_um(c));
    }
    if regulation_top > 0.0 && regulation_top <= PAPER_GAP_WINDOW_UM.1 {
        return PAPER_GAP_WINDOW_UM;
    }
    let top = regulation_top.max(load_top);
    if !(top > 0.0 && top.is_finite()) {
        return PAPER_GAP_WINDOW_UM;
    }
    (0.0, nice_ceil(HEAD_ROOM * top))
}

fn h_um(c: &SteadyCurve, i: usize) -> Option<f64> {
    let h = c.points.get(i)?.h * 1e6;
    h.is_finite().then_some(h)
}

/// Largest gap \[µm\] of the regulation region (0 when there is none).
fn regulation_top_um(c: &SteadyCurve) -> f64 {
    let zone = c
        .points
        .iter()
        .enumerate()
        .filter(|(_, p)| p.zone == Zone::Regulation)
        .map(|(i, _)| i);
    zone.chain(c.b)
        .chain(c.c)
        .filter_map(|i| h_um(c, i))
        .fold(0.0, f64::max)
}

/// Largest gap \[µm\] that still carries [`LOAD_TAIL`] of the curve's largest load.
fn loaded_top_um(c: &SteadyCurve) -> f64 {
    let max_load = c
        .points
        .iter()
        .map(|p| p.load)
        .filter(|f| f.is_finite())
        .fold(0.0, f64::max);
    c.points
        .iter()
        .filter(|p| p.load.is_finite() && p.load >= LOAD_TAIL * max_load && max_load > 0.0)
        .map(|p| p.h * 1e6)
        .filter(|h| h.is_finite())
        .fold(0.0, f64::max)
}

/// The smallest of 1, 2, 2.5, 5 × 10ⁿ that is ≥ `v` (v > 0, finite).
pub(crate) fn nice_ceil(v: f64) -> f64 {
    let e = 10f64.powf(v.log10().floor());
    [1.0, 2.0, 2.5, 5.0, 10.0]
        .into_iter()
        .map(|m| m * e)
        .find(|&n| n >= v * (1.0 - 1e-12))
        .unwrap_or(10.0 * e)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_util::{self, point};

    /// A curve's points: (h [µm], zone, load [N]).
    type Points<'a> = &'a [(f64, Zone, f64)];

    /// A curve with points at gaps (µm), zones and loads as given (B, C left out).
    fn curve(pts: Points) -> SteadyCurve {
        let mut c = test_util::curve(pts.iter().map(|&(h, z, f)| point(h, z, f, 1.0)).collect());
        (c.b, c.c) = (None, None);
        c
    }

    #[test]
    fn nice_ceil_steps_through_1_2_2_5_5() {
        assert_eq!(nice_ceil(3.0), 5.0);
        assert_eq!(nice_ceil(40.0), 50.0);
        assert_eq!(nice_ceil(21.0), 25.0);
        assert_eq!(nice_ceil(100.0), 100.0);
        assert_eq!(nice_ceil(0.7), 1.0);
    }

    #[test]
    fn the_window_keeps_the_paper_unless_the_curve_lies_beyond_it() {
        use Zone::{Bypass, Regulation, Saturation};
        // (what, the window, one curve's points)
        #[rustfmt::skip]
        let cases: [(&str, (f64, f64), Points); 4] = [
            ("regulation inside the paper's window keeps 0 to 40", PAPER_GAP_WINDOW_UM,
             &[(60.0, Bypass, 5.0), (12.0, Bypass, 200.0), (10.0, Regulation, 300.0), (8.0, Saturation, 500.0)]),
            // 1.1 × 90 µm (loaded above 2 % of 500 N) = 99 → 100.
            ("regulation beyond 40 µm widens the window to a nice top", (0.0, 100.0),
             &[(90.0, Bypass, 50.0), (62.0, Regulation, 300.0), (30.0, Saturation, 500.0)]),
            // By-pass only (a fixed restrictor): the load falls below 2 % of 400 N past 70 µm.
            ("a valve that never regulates gets the loaded gaps", (0.0, 100.0),
             &[(150.0, Bypass, 1.0), (70.0, Bypass, 9.0), (20.0, Bypass, 400.0)]),
            ("and a narrow one the loaded gaps too", (0.0, 5.0),
             &[(4.0, Saturation, 10.0), (2.0, Saturation, 90.0)]),
        ];
        for (what, window, pts) in cases {
            assert_eq!(gap_window_um([&curve(pts)]), window, "{what}");
        }
    }

    #[test]
    fn a_family_takes_the_widest_member_and_empty_curves_keep_the_paper() {
        let inside = curve(&[(10.0, Zone::Regulation, 300.0)]);
        let wide = curve(&[(45.0, Zone::Regulation, 300.0)]);
        assert_eq!(gap_window_um([&inside, &wide]), (0.0, 50.0));
        assert_eq!(gap_window_um([&curve(&[])]), PAPER_GAP_WINDOW_UM);
    }
}
