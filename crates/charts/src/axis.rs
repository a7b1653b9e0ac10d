//! Axes: linear or log₁₀ scales, "nice" tick positions and their labels, and the
//! [`Layout`] a drawn chart returns, which maps data ↔ pixel coordinates for hover
//! and tap handling in the page.

use crate::ChartError;

/// How an axis maps data to position.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum AxisScale {
    /// Position proportional to the value.
    #[default]
    Linear,
    /// Position proportional to log₁₀ of the value (values ≤ 0 are not drawn).
    Log10,
}

impl AxisScale {
    /// The value in axis space (log₁₀ for [`AxisScale::Log10`]; NaN for values ≤ 0 there).
    pub fn forward(self, v: f64) -> f64 {
        match self {
            AxisScale::Linear => v,
            AxisScale::Log10 => {
                if v > 0.0 {
                    v.log10()
                } else {
                    f64::NAN
                }
            }
        }
    }

    /// Inverse of [`AxisScale::forward`].
    pub fn inverse(self, t: f64) -> f64 {
        match self {
            AxisScale::Linear => t,
            AxisScale::Log10 => 10f64.powf(t),
        }
    }
}

/// One data range on one axis, in display units.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AxisRange {
    /// Value at the left / bottom edge of the plot area.
    pub min: f64,
    /// Value at the right / top edge of the plot area.
    pub max: f64,
    /// Linear or logarithmic.
    pub scale: AxisScale,
}

impl AxisRange {
    /// A checked range: finite, `min < max`, and for a log axis `min > 0`.
    pub fn new(
        axis: &'static str,
        min: f64,
        max: f64,
        scale: AxisScale,
    ) -> Result<Self, ChartError> {
        let ok = min.is_finite()
            && max.is_finite()
            && min < max
            && (max - min).is_finite()
            && (scale == AxisScale::Linear || min > 0.0);
        if ok {
            Ok(AxisRange { min, max, scale })
        } else {
            Err(ChartError::BadRange { axis, min, max })
        }
    }

    /// Fraction 0…1 of the way from `min` to `max` (outside for values out of range,
    /// NaN for values a log axis cannot show).
    pub fn fraction(&self, v: f64) -> f64 {
        let (a, b) = (self.scale.forward(self.min), self.scale.forward(self.max));
        (self.scale.forward(v) - a) / (b - a)
    }

    /// The value at fraction `f` of the way from `min` to `max`.
    pub fn value_at(&self, f: f64) -> f64 {
        let (a, b) = (self.scale.forward(self.min), self.scale.forward(self.max));
        self.scale.inverse(a + f * (b - a))
    }

    /// Whether `v` lies in `[min, max]`.
    pub fn contains(&self, v: f64) -> bool {
        v >= self.min && v <= self.max
    }

    /// Tick positions for about `target` ticks, with their labels.
    pub fn ticks(&self, target: usize) -> Vec<(f64, String)> {
        match self.scale {
            AxisScale::Linear => linear_ticks(self.min, self.max, target),
            AxisScale::Log10 => log_ticks(self.min, self.max, target),
        }
    }
}

/// Pixel rectangle, in backend pixels, relative to the drawing area's top-left corner.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PixelRect {
    /// Left edge.
    pub left: i32,
    /// Top edge.
    pub top: i32,
    /// Right edge (exclusive of nothing: the frame is drawn on it).
    pub right: i32,
    /// Bottom edge.
    pub bottom: i32,
}

impl PixelRect {
    /// Width in pixels.
    pub fn width(&self) -> i32 {
        self.right - self.left
    }

    /// Height in pixels.
    pub fn height(&self) -> i32 {
        self.bottom - self.top
    }
}

/// Where a drawn chart put its plot area and what data range it shows: what the page
/// needs to turn a pointer position into data coordinates and back. Pixel coordinates
/// are backend pixels of the drawing area passed to [`crate::draw`] (for a canvas
/// sized by devicePixelRatio: CSS px × scale), origin at its top-left corner, y down.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Layout {
    /// The plot area (inside the axes).
    pub plot: PixelRect,
    /// Horizontal data range, display units.
    pub x: AxisRange,
    /// Vertical data range, display units.
    pub y: AxisRange,
}

/// Pixel coordinates are clamped to this far outside the plot area, so that huge data
/// values never overflow i32 or reach the backend as nonsense.
const PX_LIMIT: f64 = 1.0e6;

impl Layout {
    /// Exact (sub-pixel) position of data point (x, y); NaN where a log axis cannot show
    /// the value; clamped to ±10⁶ px around the plot area for out-of-range values.
    pub fn to_px_f(&self, x: f64, y: f64) -> (f64, f64) {
        let r = &self.plot;
        let fx = self.x.fraction(x);
        let fy = self.y.fraction(y);
        let px = r.left as f64 + fx * r.width() as f64;
        let py = r.bottom as f64 - fy * r.height() as f64;
        (clamp_px(px), clamp_px(py))
    }

    /// Pixel position of data point (x, y), rounded; out-of-range values are clamped
    /// (see [`Layout::to_px_f`]) and unrepresentable ones (NaN) map to the plot's corner.
    pub fn to_px(&self, x: f64, y: f64) -> (i32, i32) {
        let (px, py) = self.to_px_f(x, y);
        let px = if px.is_nan() {
            self.plot.left as f64
        } else {
            px
        };
        let py = if py.is_nan() {
            self.plot.bottom as f64
        } else {
            py
        };
        (px.round() as i32, py.round() as i32)
    }

    /// Data coordinates (display units) of pixel (px, py).
    pub fn to_data(&self, px: i32, py: i32) -> (f64, f64) {
        self.to_data_f(px as f64, py as f64)
    }

    /// Data coordinates of a sub-pixel position.
    pub fn to_data_f(&self, px: f64, py: f64) -> (f64, f64) {
        let r = &self.plot;
        let fx = (px - r.left as f64) / r.width().max(1) as f64;
        let fy = (r.bottom as f64 - py) / r.height().max(1) as f64;
        (self.x.value_at(fx), self.y.value_at(fy))
    }

    /// Whether pixel (px, py) lies inside the plot area (frame included).
    pub fn contains(&self, px: i32, py: i32) -> bool {
        let r = &self.plot;
        px >= r.left && px <= r.right && py >= r.top && py <= r.bottom
    }
}

fn clamp_px(v: f64) -> f64 {
    if v.is_nan() {
        v
    } else {
        v.clamp(-PX_LIMIT, PX_LIMIT)
    }
}

/// Step of about `span / target`, rounded to the nearest (geometrically) of 1, 2, 2.5,
/// 5 or 10 × 10ⁿ.
pub(crate) fn nice_step(span: f64, target: usize) -> f64 {
    let raw = span / target.max(1) as f64;
    let mag = 10f64.powf(raw.log10().floor());
    let norm = raw / mag;
    let m = if norm < 1.45 {
        1.0
    } else if norm < 2.25 {
        2.0
    } else if norm < 3.5 {
        2.5
    } else if norm < 7.1 {
        5.0
    } else {
        10.0
    };
    m * mag
}

/// Ticks of a linear axis: multiples of a nice step inside `[lo, hi]`.
pub(crate) fn linear_ticks(lo: f64, hi: f64, target: usize) -> Vec<(f64, String)> {
    let span = hi - lo;
    if !(span.is_finite() && span > 0.0) {
        return Vec::new();
    }
    ticks_with_step(lo, hi, nice_step(span, target))
}

/// Ticks of a linear axis at the multiples of `step` inside `[lo, hi]` (empty if the
/// step is not positive and finite, or would give more than 200 ticks).
pub(crate) fn ticks_with_step(lo: f64, hi: f64, step: f64) -> Vec<(f64, String)> {
    if !(step.is_finite() && step > 0.0 && lo.is_finite() && hi.is_finite()) {
        return Vec::new();
    }
    let first = (lo / step - 1e-9).ceil();
    let last = (hi / step + 1e-9).floor();
    if !(first.is_finite() && last.is_finite()) || last - first > 200.0 {
        return Vec::new();
    }
    let n = (last - first).max(-1.0) as i64;
    (0..=n)
        .map(|i| {
            let v = (first + i as f64) * step;
            // Snap −0 and rounding dust to an exact zero.
            let v = if v.abs() < step * 1e-9 { 0.0 } else { v };
            (v, format_tick(v, step))
        })
        .collect()
}

/// Ticks of a log axis: decades, with 2 and 5 between them when the range is short.
pub(crate) fn log_ticks(lo: f64, hi: f64, target: usize) -> Vec<(f64, String)> {
    if !(lo > 0.0 && hi > lo && hi.is_finite()) {
        return Vec::new();
    }
    let (d0, d1) = (lo.log10().floor() as i32, hi.log10().ceil() as i32);
    if d1 - d0 > 300 {
        return Vec::new();
    }
    let decades = (d1 - d0).max(1) as usize;
    // 1, 2, 5 in every decade when that many ticks fall inside the range and fit.
    let inside_125 = (d0..=d1)
        .flat_map(|d| [1.0, 2.0, 5.0].map(|m| m * 10f64.powi(d)))
        .filter(|v| *v >= lo * (1.0 - 1e-9) && *v <= hi * (1.0 + 1e-9))
        .count();
    let mantissas: &[f64] = if decades * 3 <= target || inside_125 <= target + 1 {
        &[1.0, 2.0, 5.0]
    } else {
        &[1.0]
    };
    // Thin out decades when there are many more than wanted.
    let every = decades.div_ceil(target.max(1)).max(1) as i32;
    let mut out = Vec::new();
    for d in d0..=d1 {
        if mantissas.len() == 1 && (d - d0) % every != 0 {
            continue;
        }
        for &m in mantissas {
            let v = m * 10f64.powi(d);
            if v >= lo * (1.0 - 1e-9) && v <= hi * (1.0 + 1e-9) {
                out.push((v, format_log_tick(v)));
            }
        }
    }
    if out.len() < 2 {
        return linear_ticks(lo, hi, target);
    }
    out
}

/// U+2212 MINUS SIGN: typographically correct negative numbers.
const MINUS: char = '\u{2212}';

/// `v` with `d` decimals and a true minus sign; ±∞ as "∞" / "−∞".
pub(crate) fn num(v: f64, d: usize) -> String {
    if v.is_infinite() {
        return if v > 0.0 { "∞" } else { "\u{2212}∞" }.to_string();
    }
    format!("{v:.d$}").replace('-', &MINUS.to_string())
}

/// Label of a tick at `v` on an axis with tick step `step`: just enough decimals,
/// an exponent for very large or very small magnitudes, and a true minus sign.
pub fn format_tick(v: f64, step: f64) -> String {
    if v == 0.0 {
        return "0".to_string();
    }
    let mag = v.abs().max(step.abs());
    let s = if mag >= 1e6 || step.abs() < 1e-4 {
        // Mantissa digits: enough to tell neighbouring ticks apart.
        let e = v.abs().log10().floor();
        let digits = (e - step.abs().log10().floor()).clamp(0.0, 6.0) as usize;
        let s = format!("{:.*e}", digits, v);
        trim_exponent(&s)
    } else {
        let decimals = decimals_of(step);
        format!("{:.*}", decimals, v)
    };
    s.replace('-', &MINUS.to_string())
}

/// Decimals needed to print multiples of `step` exactly (step = m × 10ⁿ, m ∈ {1, 2, 2.5, 5}).
fn decimals_of(step: f64) -> usize {
    let mut d = 0usize;
    let mut s = step.abs();
    while d < 10 && (s - s.round()).abs() > 1e-9 * s.max(1.0) {
        s *= 10.0;
        d += 1;
    }
    d
}

/// "1.50e7" → "1.5e7", "1.0e-5" → "1e−5".
fn trim_exponent(s: &str) -> String {
    match s.split_once('e') {
        Some((m, e)) => {
            let m = if m.contains('.') {
                m.trim_end_matches('0').trim_end_matches('.')
            } else {
                m
            };
            format!("{m}e{e}")
        }
        None => s.to_string(),
    }
}

fn format_log_tick(v: f64) -> String {
    if (1e-3..1e6).contains(&v) {
        let s = format!("{v:.3}");
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        trim_exponent(&format!("{v:.0e}")).replace('-', &MINUS.to_string())
    }
}

/// `[lo, hi]` widened so that a flat or single-valued data set still gets a usable
/// axis: ±10 % of the value, or ±1 around zero.
pub(crate) fn widen_degenerate(lo: f64, hi: f64) -> (f64, f64) {
    let mag = lo.abs().max(hi.abs());
    if hi - lo > mag * 1e-9 {
        (lo, hi)
    } else if mag > 0.0 {
        let d = mag * 0.1;
        (lo - d, hi + d)
    } else {
        (-1.0, 1.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn linear_ticks_are_round_and_inside() {
        let t = linear_ticks(0.0, 40.0, 5);
        let v: Vec<f64> = t.iter().map(|p| p.0).collect();
        assert_eq!(v, vec![0.0, 10.0, 20.0, 30.0, 40.0]);
        let labels: Vec<&str> = t.iter().map(|p| p.1.as_str()).collect();
        assert_eq!(labels, vec!["0", "10", "20", "30", "40"]);
        let t = linear_ticks(-0.35, 0.72, 5);
        assert!(t.iter().all(|(v, _)| (-0.35..=0.72).contains(v)));
        assert_eq!(t.first().map(|p| p.1.as_str()), Some("\u{2212}0.2"));
    }

    #[test]
    fn tick_labels_use_exponents_for_huge_values() {
        let t = linear_ticks(0.0, 3e12, 4);
        assert!(t.len() >= 3);
        assert_eq!(t[1].1, "1e12");
        assert!(linear_ticks(1.0, 1.0, 5).is_empty());
        assert!(linear_ticks(0.0, f64::INFINITY, 5).is_empty());
    }

    #[test]
    fn log_ticks_are_decades() {
        let t = log_ticks(1.0, 1e4, 6);
        let labels: Vec<&str> = t.iter().map(|p| p.1.as_str()).collect();
        assert_eq!(labels, vec!["1", "10", "100", "1000", "10000"]);
        let t = log_ticks(3.0, 30.0, 6);
        assert!(t.iter().any(|p| p.1 == "5"), "{t:?}");
    }

    #[test]
    fn layout_round_trips() {
        let l = crate::test_util::layout(
            [50, 10, 450, 310],
            (0.0, 40.0, AxisScale::Linear),
            (1.0, 1000.0, AxisScale::Log10),
        );
        assert_eq!(l.to_px(0.0, 1.0), (50, 310));
        assert_eq!(l.to_px(40.0, 1000.0), (450, 10));
        assert_eq!(l.to_px(20.0, 10f64.powf(1.5)), (250, 160));
        let (x, y) = l.to_data(250, 160);
        assert!((x - 20.0).abs() < 1e-9 && (y.log10() - 1.5).abs() < 1e-9);
        assert!(l.contains(50, 10) && !l.contains(49, 100));
        // Huge and infinite values are clamped, not overflowed.
        assert_eq!(l.to_px(1e300, f64::INFINITY).0, 1_000_000);
        assert!(AxisRange::new("y", 0.0, 1.0, AxisScale::Log10).is_err());
        assert!(AxisRange::new("y", 1.0, 1.0, AxisScale::Linear).is_err());
    }
}
