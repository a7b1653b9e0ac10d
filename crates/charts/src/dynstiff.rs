//! The dynamic stiffness chart: magnitude |K| \[N/µm\] and phase \[deg\] of
//! K(f) = −ΔF/Δh over frequency (log axis), as two stacked panels sharing the frequency
//! axis, with the static stiffness (low-frequency limit) and the film's air spring
//! (high-frequency limit) as reference lines.

use crate::axis::num;
use crate::axis::{widen_degenerate, AxisRange, AxisScale, Layout, PixelRect};
use crate::figure::{
    backend_err, paint_figure, plan_layout, Axis, Dash, Figure, LegendEntry, Line, Note, RefLine,
    Style, Swatch,
};
use crate::render::Render;
use crate::theme::Theme;
use crate::ChartError;
use aeropad_model::dynamics::{DynStiffPoint, DynamicStiffness};
use plotters::coord::Shift;
use plotters::drawing::DrawingArea;
use plotters::prelude::DrawingBackend;

/// What the dynamic stiffness chart shows.
///
/// Build with [`DynStiffScene::new`] (both limits from the sweep) and set fields with
/// `..DynStiffScene::new(&sweep)`.
#[derive(Debug, Clone, PartialEq)]
pub struct DynStiffScene<'a> {
    /// The sweep (SI: Hz, N/m, deg). Points with a non-positive or non-finite frequency
    /// or magnitude are skipped; at least one must remain.
    pub points: &'a [DynStiffPoint],
    /// Static stiffness k \[N/m\] (the low-frequency limit; may be negative, ±∞ at a
    /// fold): a dashed reference line at |k|. `None`: not drawn.
    pub k_static: Option<f64>,
    /// The film's air-spring stiffness K∞ \[N/m\] (the high-frequency limit): a dotted
    /// reference line. `None`: not drawn.
    pub k_film: Option<f64>,
    /// Dark theme.
    pub dark: bool,
    /// Backend pixels per CSS pixel (see [`crate::Scene::scale`]), in (0, 16].
    pub scale: f64,
    /// Draw the title inside the drawing.
    pub title: bool,
}

impl<'a> DynStiffScene<'a> {
    /// The sweep with both of its limits as reference lines.
    pub fn new(sweep: &'a DynamicStiffness) -> DynStiffScene<'a> {
        DynStiffScene {
            points: &sweep.points,
            k_static: Some(sweep.k_static),
            k_film: Some(sweep.k_film),
            dark: false,
            scale: 1.0,
            title: true,
        }
    }
}

/// Where the two panels of a drawn dynamic stiffness chart are, in backend px of the
/// whole drawing area (for hover: [`Layout::to_data`] gives frequency and value).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DynStiffLayout {
    /// Upper panel: |K| \[N/µm\] vs f \[Hz\].
    pub magnitude: Layout,
    /// Lower panel: phase \[deg\] vs f \[Hz\].
    pub phase: Layout,
}

/// Legend text of the magnitude line.
pub const LEGEND_MAGNITUDE: &str = "|K(f)|";
/// Legend text of the phase line.
pub const LEGEND_PHASE: &str = "phase of K(f)";

/// A stiffness in N/µm with 3 significant digits.
fn stiff(v: f64) -> String {
    let a = v.abs();
    let d = if a >= 100.0 {
        0
    } else if a >= 10.0 {
        1
    } else {
        2
    };
    num(v, d)
}

/// Phases unwrapped along frequency (no jumps of more than 180°), then shifted by a
/// multiple of 360° so that the highest frequency lies in (−180°, 180°]: K tends to
/// the (positive) film spring there, so its phase is near 0.
fn unwrapped_phase(points: &[&DynStiffPoint]) -> Vec<f64> {
    let mut out: Vec<f64> = Vec::with_capacity(points.len());
    for p in points {
        let mut v = p.phase_deg;
        if let Some(&prev) = out.last() {
            if v.is_finite() && prev.is_finite() {
                v -= 360.0 * ((v - prev) / 360.0).round();
            }
        }
        out.push(v);
    }
    if let Some(&end) = out.iter().rev().find(|v| v.is_finite()) {
        let shift = 360.0 * ((end - 180.0) / 360.0).ceil();
        for v in &mut out {
            *v -= shift;
        }
    }
    out
}

/// The sweep points that can be drawn (positive finite frequency, finite magnitude),
/// after checking the reference values.
fn drawable<'a>(scene: &DynStiffScene<'a>) -> Result<Vec<&'a DynStiffPoint>, ChartError> {
    scene.view().check_scale()?;
    for (field, v) in [("k_static", scene.k_static), ("k_film", scene.k_film)] {
        if let Some(v) = v {
            if v.is_nan() {
                return Err(ChartError::BadValue {
                    field,
                    value: v,
                    rule: "must be a number (±∞ marks a fold)",
                });
            }
        }
    }
    let pts: Vec<&DynStiffPoint> = scene
        .points
        .iter()
        .filter(|p| p.freq_hz.is_finite() && p.freq_hz > 0.0 && p.mag.is_finite() && p.mag >= 0.0)
        .collect();
    if pts.is_empty() {
        return Err(ChartError::NoSamples);
    }
    Ok(pts)
}

/// Frequency axis: the sweep's span (log).
fn freq_axis(pts: &[&DynStiffPoint]) -> Result<AxisRange, ChartError> {
    let (f0, f1) = pts.iter().fold((f64::INFINITY, 0.0_f64), |(a, b), p| {
        (a.min(p.freq_hz), b.max(p.freq_hz))
    });
    let (f0, f1) = if f1 > f0 {
        (f0, f1)
    } else {
        (f0 / 2.0, f0 * 2.0)
    };
    AxisRange::new("x", f0, f1, AxisScale::Log10)
}

/// The magnitude panel's data in N/µm: the sweep, |k_static| and K∞ when finite.
struct Magnitudes {
    mags: Vec<f64>,
    k_static: Option<f64>,
    k_film: Option<f64>,
}

/// Magnitude axis \[N/µm\]: the sweep and the finite reference values; log when it
/// spans more than a factor 4 (and nothing is zero), else linear.
fn magnitude_axis(
    scene: &DynStiffScene,
    pts: &[&DynStiffPoint],
) -> Result<(AxisRange, Magnitudes), ChartError> {
    let k_static = scene
        .k_static
        .filter(|k| k.is_finite())
        .map(|k| k.abs() * 1e-6);
    let k_film = scene
        .k_film
        .filter(|k| k.is_finite())
        .map(|k| k.abs() * 1e-6);
    let mags: Vec<f64> = pts.iter().map(|p| p.mag * 1e-6).collect();
    let all: Vec<f64> = mags
        .iter()
        .copied()
        .chain(k_static)
        .chain(k_film)
        .filter(|v| v.is_finite())
        .collect();
    let (lo, hi) = all
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
            (a.min(v), b.max(v))
        });
    let my = if lo > 0.0 && hi / lo > 4.0 {
        AxisRange::new("y", lo / 1.3, hi * 1.3, AxisScale::Log10)?
    } else {
        let (lo, hi) = widen_degenerate(lo.min(0.0), hi);
        AxisRange::new("y", lo, hi + 0.1 * (hi - lo), AxisScale::Linear)?
    };

    Ok((
        my,
        Magnitudes {
            mags,
            k_static,
            k_film,
        },
    ))
}

/// Phase axis \[deg\]: multiples of 45°; with the unwrapped phase.
fn phase_axis(pts: &[&DynStiffPoint]) -> Result<(AxisRange, Vec<f64>), ChartError> {
    let phase = unwrapped_phase(pts);
    let (plo, phi) = phase
        .iter()
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
            (a.min(v), b.max(v))
        });
    if !(plo.is_finite() && phi.is_finite()) {
        return Err(ChartError::NoSamples);
    }
    let py0 = ((plo - 8.0) / 45.0).floor() * 45.0;
    let py1 = ((phi + 8.0) / 45.0).ceil() * 45.0;
    Ok((AxisRange::new("y", py0, py1, AxisScale::Linear)?, phase))
}

/// The upper panel: |K| with the static and film references.
fn magnitude_figure(
    scene: &DynStiffScene,
    pts: &[&DynStiffPoint],
    (fx, my): (AxisRange, AxisRange),
    m: &Magnitudes,
) -> Figure {
    let theme = Theme::new(scene.dark);
    let (mags, k_static, k_film) = (&m.mags, m.k_static, m.k_film);
    let mag_color = theme.series(0);
    let mut mag = Figure::new(
        Axis::new(fx, "", None),
        Axis::new(my, "dynamic stiffness |K| [N/µm]", Some("|K| [N/µm]")),
    );
    if scene.title {
        mag.title = Some((
            "Dynamic stiffness K(f) = −ΔF/Δh: magnitude and phase".into(),
            "Dynamic stiffness K(f)".into(),
        ));
    }
    if let Some(k) = k_static {
        mag.ref_lines
            .push(RefLine::horizontal(k, theme.text, 0.8, 1.4, Dash::Dashed));
    }
    if let Some(k) = k_film {
        mag.ref_lines
            .push(RefLine::horizontal(k, theme.text, 0.8, 1.6, Dash::Dotted));
    }
    mag.lines.push(Line {
        points: pts.iter().zip(mags).map(|(p, &m)| (p.freq_hz, m)).collect(),
        color: mag_color,
        alpha: 1.0,
        width: 2.2,
        dash: Dash::Solid,
    });
    if scene.k_static.is_some_and(|k| k.is_infinite()) {
        mag.notes.push(Note {
            text: "static stiffness infinite (fold): K → ∞ as f → 0".into(),
            short_text: Some("k infinite at f → 0".into()),
            color: theme.text,
            near: None,
        });
    }

    mag
}

/// The lower panel: the phase with 0 and ±180° references.
fn phase_figure(
    scene: &DynStiffScene,
    pts: &[&DynStiffPoint],
    (fx, py): (AxisRange, AxisRange),
    phase: &[f64],
) -> Figure {
    let theme = Theme::new(scene.dark);
    let freq_label = "frequency f [Hz]";
    let phase_color = theme.series(2);
    let mut ph = Figure::new(
        Axis::new(fx, freq_label, Some("f [Hz]")),
        Axis {
            step: Some(45.0),
            ..Axis::new(py, "phase of K [deg]", Some("phase [deg]"))
        },
    );
    ph.ref_lines
        .push(RefLine::horizontal(0.0, theme.axis, 0.8, 1.0, Dash::Solid));
    for at in [-180.0, 180.0] {
        ph.ref_lines
            .push(RefLine::horizontal(at, theme.axis, 0.5, 1.0, Dash::Dotted));
    }
    ph.lines.push(Line {
        points: pts
            .iter()
            .zip(phase)
            .map(|(p, &v)| (p.freq_hz, v))
            .collect(),
        color: phase_color,
        alpha: 1.0,
        width: 2.2,
        dash: Dash::Solid,
    });
    ph
}

/// Legend under the lower panel, for both.
fn add_legend(scene: &DynStiffScene, k_film: Option<f64>, ph: &mut Figure) {
    let theme = Theme::new(scene.dark);
    let (mag_color, phase_color) = (theme.series(0), theme.series(2));
    let line = |color, width, dash| Swatch::Line { color, width, dash };
    ph.legend.push(LegendEntry {
        label: LEGEND_MAGNITUDE.into(),
        short_label: None,
        swatch: line(mag_color, 2.2, Dash::Solid),
        dimmed: false,
    });
    ph.legend.push(LegendEntry {
        label: LEGEND_PHASE.into(),
        short_label: Some("phase".into()),
        swatch: line(phase_color, 2.2, Dash::Solid),
        dimmed: false,
    });
    if let Some(k) = scene.k_static {
        let (label, short) = if k.is_infinite() {
            (
                "static stiffness: infinite (fold)".to_string(),
                "static: ∞".to_string(),
            )
        } else {
            let sign = if k < 0.0 { " (negative)" } else { "" };
            let short_sign = if k < 0.0 { " (k < 0)" } else { "" };
            (
                format!(
                    "static stiffness |k| = {} N/µm{sign}",
                    stiff(k.abs() * 1e-6)
                ),
                format!("static {} N/µm{short_sign}", stiff(k.abs() * 1e-6)),
            )
        };
        ph.legend.push(LegendEntry {
            label,
            short_label: Some(short),
            swatch: line(theme.text, 1.4, Dash::Dashed),
            dimmed: k.is_infinite(),
        });
    }
    if let Some(k) = k_film {
        ph.legend.push(LegendEntry {
            label: format!("film air spring K∞ = {} N/µm", stiff(k)),
            short_label: Some(format!("film K∞ {} N/µm", stiff(k))),
            swatch: line(theme.text, 1.6, Dash::Dotted),
            dimmed: false,
        });
    }
}

/// The two panel figures (magnitude, phase).
pub fn figures(scene: &DynStiffScene) -> Result<(Figure, Figure), ChartError> {
    let pts = drawable(scene)?;
    let fx = freq_axis(&pts)?;
    let (my, mags) = magnitude_axis(scene, &pts)?;
    let (py, phase) = phase_axis(&pts)?;
    let mag = magnitude_figure(scene, &pts, (fx, my), &mags);
    let mut ph = phase_figure(scene, &pts, (fx, py), &phase);
    add_legend(scene, mags.k_film, &mut ph);
    Ok((mag, ph))
}

fn offset(l: Layout, dy: i32) -> Layout {
    Layout {
        plot: PixelRect {
            top: l.plot.top + dy,
            bottom: l.plot.bottom + dy,
            ..l.plot
        },
        ..l
    }
}

/// Draw the dynamic stiffness chart on `root` (the whole area is used and cleared):
/// |K| above, phase below, both over the same frequency axis, lined up; the page
/// calls it through [`crate::draw_chart`].
pub(crate) fn draw_styled<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    scene: &DynStiffScene,
    style: &Style,
) -> Result<DynStiffLayout, ChartError> {
    let (mut mag, mut ph) = figures(scene)?;
    let (w, h) = root.dim_in_pixel();
    let too_small = || ChartError::AreaTooSmall {
        width: w,
        height: h,
        scale: style.scale,
    };
    if h < 4 {
        return Err(too_small());
    }
    // Split so that both plots get the same height, with one left margin for both.
    let mut split = h / 2;
    for _ in 0..2 {
        let a = plan_layout(&mag, style, w, split)?;
        let b = plan_layout(&ph, style, w, h - split)?;
        let left = a.plot.left.max(b.plot.left) as f64 / style.scale;
        mag.min_left = left;
        ph.min_left = left;
        let diff = b.plot.height() - a.plot.height();
        let next = split as i64 + diff as i64 / 2;
        split = next.clamp(1, h as i64 - 1) as u32;
    }
    let (upper, lower) = root.split_vertically(split);
    let magnitude = paint_figure(&upper, &mag, style)?;
    let phase = paint_figure(&lower, &ph, style)?;
    root.present().map_err(backend_err)?;
    Ok(DynStiffLayout {
        magnitude,
        phase: offset(phase, split as i32),
    })
}
