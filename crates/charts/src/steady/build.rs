//! What the layers of a steady chart share: the display coordinates of a point, the
//! scene checks, the curves a chart draws, its labels and title, the legend texts, and
//! [`Build`] (the parts of one figure). Apart from the layer order so that the layer
//! and range files use it without depending on the file that calls them.

use crate::render::Render;
use crate::theme::Theme;
use crate::{ChartError, ChartKind, Scene};
use aeropad_model::params::AIR_CONSUMPTION;
use aeropad_model::{CurvePoint, SteadyCurve, Zone};

/// Display coordinates of point `p` of `scene` in chart `kind`: µm, N, Nl/min (for the
/// scene's gas), MPa, N/µm. The stiffness is ±∞ at a fold (the caller clamps it to the
/// plot edge).
pub fn chart_xy(kind: ChartKind, scene: &Scene, p: &CurvePoint) -> (f64, f64) {
    match kind {
        ChartKind::Load => (p.h * 1e6, p.load),
        ChartKind::Flow => (p.h * 1e6, AIR_CONSUMPTION.from_si_gas(scene.gas_r, p.flow)),
        ChartKind::Membrane => (p.p1 * 1e-6, p.x * 1e6),
        ChartKind::Stiffness => (p.h * 1e6, p.stiffness * 1e-6),
    }
}

/// Whether point `p` is drawn in chart `kind` at all (the passive pad has no membrane).
pub(crate) fn shown(kind: ChartKind, p: &CurvePoint) -> bool {
    !(kind == ChartKind::Membrane && p.zone == Zone::Passive)
}

pub(crate) fn in_window(scene: &Scene, p: &CurvePoint) -> bool {
    let h = p.h * 1e6;
    h.is_finite() && h >= scene.h_range_um.0 && h <= scene.h_range_um.1
}

/// Checks the scene's own fields (not the curves, which may be anything).
pub(crate) fn validate(scene: &Scene) -> Result<(), ChartError> {
    if scene.series.is_empty() {
        return Err(ChartError::NoSeries);
    }
    let (lo, hi) = scene.h_range_um;
    if !(lo.is_finite() && hi.is_finite() && lo >= 0.0 && lo < hi) {
        return Err(ChartError::BadRange {
            axis: "h_range_um",
            min: lo,
            max: hi,
        });
    }
    scene.view().check_scale()?;
    if let Some(st) = &scene.stability {
        if !(st.mass_kg.is_finite() && st.mass_kg > 0.0) {
            return Err(ChartError::BadValue {
                field: "stability.mass_kg",
                value: st.mass_kg,
                rule: "must be positive and finite",
            });
        }
        if st.series.len() > scene.series.len() {
            return Err(ChartError::LengthMismatch {
                what: "stability.series (one entry per series)".into(),
                expected: scene.series.len(),
                got: st.series.len(),
            });
        }
        for (i, flags) in st.series.iter().enumerate() {
            if let Some(f) = flags {
                let n = scene.series[i].curve.points.len();
                if f.len() != n {
                    return Err(ChartError::LengthMismatch {
                        what: format!("stability.series[{i}]"),
                        expected: n,
                        got: f.len(),
                    });
                }
            }
        }
        if let Some(f) = &st.passive {
            let n = scene.passive.as_ref().map_or(0, |c| c.points.len());
            if f.len() != n {
                return Err(ChartError::LengthMismatch {
                    what: "stability.passive".into(),
                    expected: n,
                    got: f.len(),
                });
            }
        }
    }
    Ok(())
}

/// Index runs of `false` (unstable) flags; with `widen`, one more point on both sides
/// so the overlay joins the curve where stability changes.
pub(crate) fn unstable_runs(flags: &[bool], widen: bool) -> Vec<(usize, usize)> {
    runs_where(flags.len(), |i| !flags[i], widen)
}

/// Index runs (first, last) of the indices in 0..n where `hit` holds; with `widen`,
/// one more index on both sides (within 0..n).
pub(crate) fn runs_where(
    n: usize,
    hit: impl Fn(usize) -> bool,
    widen: bool,
) -> Vec<(usize, usize)> {
    let mut runs = Vec::new();
    let mut i = 0;
    while i < n {
        if hit(i) {
            let start = i;
            while i < n && hit(i) {
                i += 1;
            }
            if widen {
                runs.push((start.saturating_sub(1), i.min(n - 1)));
            } else {
                runs.push((start, i - 1));
            }
        } else {
            i += 1;
        }
    }
    runs
}

/// Legend text of the unstable overlay for moving mass `mass_kg`.
pub fn legend_unstable(mass_kg: f64) -> String {
    format!("dynamically unstable at M = {} kg", format_mass(mass_kg))
}

/// Legend text of the operating point marker.
pub const LEGEND_OPERATING: &str = "operating point";

/// A mass for people: up to 3 significant digits, no trailing zeros.
pub(super) fn format_mass(m: f64) -> String {
    let digits = if m >= 100.0 {
        0
    } else if m >= 10.0 {
        1
    } else if m >= 1.0 {
        2
    } else {
        3
    };
    let s = format!("{m:.digits$}");
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}

/// Index of the primary series (the first flagged one, else the first).
pub(crate) fn primary_index(scene: &Scene) -> usize {
    scene.series.iter().position(|s| s.primary).unwrap_or(0)
}

/// All curves of the scene drawn in this chart, with their series index (None = passive).
pub(crate) fn curves(kind: ChartKind, scene: &Scene) -> Vec<(Option<usize>, &SteadyCurve)> {
    let mut v: Vec<(Option<usize>, &SteadyCurve)> = scene
        .series
        .iter()
        .enumerate()
        .map(|(i, s)| (Some(i), &s.curve))
        .collect();
    if kind != ChartKind::Membrane {
        if let Some(p) = &scene.passive {
            v.push((None, p));
        }
    }
    v
}

/// Axis labels: (long, short).
pub(crate) fn labels(
    kind: ChartKind,
) -> ((&'static str, &'static str), (&'static str, &'static str)) {
    const GAP: (&str, &str) = ("gap h [µm]", "h [µm]");
    match kind {
        ChartKind::Load => (GAP, ("load capacity F [N]", "F [N]")),
        ChartKind::Flow => (GAP, ("air consumption Q [Nl/min]", "Q [Nl/min]")),
        ChartKind::Membrane => (
            ("valve pressure P1 (absolute) [MPa]", "P1 [MPa]"),
            ("membrane–nozzle distance x [µm]", "x [µm]"),
        ),
        ChartKind::Stiffness => (GAP, ("static stiffness k [N/µm]", "k [N/µm]")),
    }
}

pub(crate) fn title(kind: ChartKind) -> (&'static str, &'static str) {
    match kind {
        ChartKind::Load => ("Load capacity F vs gap h", "Load vs gap"),
        ChartKind::Flow => ("Air consumption Q vs gap h", "Air flow vs gap"),
        ChartKind::Membrane => (
            "Membrane–nozzle distance x vs valve pressure P1",
            "Membrane vs P1",
        ),
        ChartKind::Stiffness => ("Static stiffness k vs gap h", "Stiffness vs gap"),
    }
}

/// Width of the dynamically-unstable overlay \[CSS px\].
pub const UNSTABLE_WIDTH: f64 = 4.0;

/// Legend texts (stable: the tests and the page may look for them).
pub const LEGEND_PASSIVE: &str = "passive pad (no valve)";
/// Legend text of the negative-stiffness highlight.
pub const LEGEND_NEGATIVE: &str = "negative stiffness (overcompensation)";
/// Legend text of the fold markers.
pub const LEGEND_FOLD: &str = "fold: infinite stiffness";

/// Which highlights the data have (their legend entries are dimmed otherwise).
#[derive(Debug, Clone, Copy)]
pub(crate) struct Highlights {
    pub(crate) negative: bool,
    pub(crate) fold: bool,
    pub(crate) unstable: bool,
}

/// What the parts of one steady figure share.
pub(crate) struct Build<'a> {
    pub(crate) kind: ChartKind,
    pub(crate) scene: &'a Scene,
    pub(crate) theme: Theme,
    /// Index of the primary series.
    pub(crate) primary: usize,
    /// More than one series (a preset family).
    pub(crate) family: bool,
    /// Height of the y axis (display units), to tell jumps through infinity.
    pub(crate) y_span: f64,
    /// Series indices in drawing order (primary last).
    pub(crate) order: Vec<usize>,
}

impl Build<'_> {
    /// Line width of series `i` \[CSS px\].
    pub(crate) fn line_w(&self, i: usize) -> f64 {
        if !self.family || i == self.primary {
            2.2
        } else {
            1.6
        }
    }
}
