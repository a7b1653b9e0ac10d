//! What the four steady charts show at one moment ([`Scene`]: the curves, the passive
//! pad, the marked points, the stability flags, the gap window) and which of them is
//! drawn ([`ChartKind`]).

use aeropad_model::{CurvePoint, SteadyCurve};

/// The four steady charts of the page.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum ChartKind {
    /// Load capacity F \[N\] vs gap h \[µm\] (`#chart-load`).
    Load,
    /// Air consumption Q \[Nl/min\] vs gap h \[µm\] (`#chart-flow`).
    Flow,
    /// Membrane–nozzle distance x \[µm\] vs valve pressure P1 \[MPa\] (`#chart-membrane`).
    Membrane,
    /// Static stiffness k \[N/µm\] vs gap h \[µm\] (`#chart-stiffness`).
    Stiffness,
}

impl ChartKind {
    /// All charts, in page order.
    pub const ALL: [ChartKind; 4] = [
        ChartKind::Load,
        ChartKind::Flow,
        ChartKind::Membrane,
        ChartKind::Stiffness,
    ];

    /// Short name: `load`, `flow`, `membrane`, `stiffness`.
    pub fn name(self) -> &'static str {
        match self {
            ChartKind::Load => "load",
            ChartKind::Flow => "flow",
            ChartKind::Membrane => "membrane",
            ChartKind::Stiffness => "stiffness",
        }
    }

    /// The canvas element id in the page: `chart-load`, …
    pub fn element_id(self) -> &'static str {
        match self {
            ChartKind::Load => "chart-load",
            ChartKind::Flow => "chart-flow",
            ChartKind::Membrane => "chart-membrane",
            ChartKind::Stiffness => "chart-stiffness",
        }
    }

    /// The kind with this [`ChartKind::name`] or [`ChartKind::element_id`].
    pub fn from_name(name: &str) -> Option<ChartKind> {
        ChartKind::ALL
            .into_iter()
            .find(|k| k.name() == name || k.element_id() == name)
    }
}

/// One curve to draw.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    /// Legend text (empty: no legend entry), e.g. `x_n = −30 µm`.
    pub label: String,
    /// Palette index ([`crate::Theme::series`], cycled).
    pub color: usize,
    /// The traced characteristic (SI units).
    pub curve: SteadyCurve,
    /// The primary curve gets the zone bands, B and C, and the thickest line. If no
    /// series is flagged, the first one is primary.
    pub primary: bool,
}

impl Series {
    /// A series with palette colour `color`, not primary.
    pub fn new(label: impl Into<String>, color: usize, curve: SteadyCurve) -> Series {
        Series {
            label: label.into(),
            color,
            curve,
            primary: false,
        }
    }
}

/// Everything the four charts show at one moment.
#[derive(Debug, Clone, PartialEq)]
pub struct Scene {
    /// One curve, or a preset family (fig7: 4 curves, fig10: 3). Must not be empty.
    pub series: Vec<Series>,
    /// The passive pad (no valve), drawn dashed grey; not on the membrane chart.
    pub passive: Option<SteadyCurve>,
    /// Hovered (or picked) point, marked on every chart as a filled disc with dashed
    /// guides to the axes. Outside the axes (e.g. near a fold on the stiffness chart)
    /// it is drawn at the plot edge with an arrow pointing out and its true value.
    pub marker: Option<CurvePoint>,
    /// The operating point (the load the lab is set to), marked on every chart as a
    /// large ring with a crosshair, distinct from [`Scene::marker`]; outside the axes
    /// it gets the edge arrow and its true value likewise (k = −97 N/µm on an axis
    /// that stops at −35: an arrow on the bottom edge labelled "−97").
    pub operating: Option<CurvePoint>,
    /// Dynamic stability along the curves at one moving mass: the unstable stretches
    /// are overdrawn thick, dashed in [`crate::Theme::unstable`], on every chart.
    pub stability: Option<StabilityMarks>,
    /// Gap window \[µm\]: the h axis range, and the points that set the other ranges
    /// (the load, flow and stiffness axes follow the data inside it). Default (0, 40),
    /// the paper's; [`crate::gap_window_um`] picks it from the curves. Must satisfy
    /// 0 ≤ min < max.
    pub h_range_um: (f64, f64),
    /// A load range \[N\] to mark on the load chart (the design's F_lo–F_hi):
    /// a band labelled with it between two dashed lines. Ignored unless lo < hi, both
    /// finite; not drawn on the other charts.
    pub load_range: Option<(f64, f64)>,
    /// Dark theme.
    pub dark: bool,
    /// Backend pixels per CSS pixel (devicePixelRatio): scales lines, markers and
    /// text. Default 1; accepted range (0, 16].
    pub scale: f64,
    /// Draw the chart's title inside the drawing (useful in PNG exports). Default true.
    pub title: bool,
    /// Curves drawn thin and dashed in their series' colours for comparison (the
    /// lumped film's curves when [`Scene::series`] come from the 2-D film), with one
    /// legend entry [`LEGEND_COMPARISON`]. Not used for the axis ranges. Default empty.
    pub comparison: Vec<Series>,
    /// Gas constant R of the curves' parameters \[J/(kg K)\]: the air-consumption chart
    /// shows their mass flow in Nl/min of that gas (`params::AIR_CONSUMPTION`). Default
    /// the parameters' default (air).
    pub gas_r: f64,
    /// Measured points from a test rig (display units), drawn as open squares on the
    /// load and flow charts and, where P1 and x were measured, on the membrane chart.
    /// Not used for the axis ranges. Default empty.
    pub measured: Vec<crate::fit::MeasuredPoint>,
    /// A tolerance study's 5–95 % gap band over its load range, drawn on the load chart
    /// as a dashed outline with one legend entry. Not used for the axis ranges.
    /// Default none.
    pub gap_band: Option<crate::tolerance::GapBand>,
}

/// Legend text of [`Scene::comparison`].
pub const LEGEND_COMPARISON: &str = "lumped film (dashed)";

impl Default for Scene {
    fn default() -> Self {
        Scene {
            series: Vec::new(),
            passive: None,
            marker: None,
            operating: None,
            stability: None,
            h_range_um: (0.0, 40.0),
            load_range: None,
            dark: false,
            scale: 1.0,
            title: true,
            comparison: Vec::new(),
            gas_r: aeropad_model::Params::default().gas_r,
            measured: Vec::new(),
            gap_band: None,
        }
    }
}

/// Dynamic stability flags along the scene's curves, for one moving mass (from
/// `aeropad_model::dynamics::stability_along`).
#[derive(Debug, Clone, PartialEq)]
pub struct StabilityMarks {
    /// The moving mass M the flags hold for \[kg\] (named in the legend). Finite, > 0.
    pub mass_kg: f64,
    /// Per entry of [`Scene::series`], in order: `None` = not computed, or one flag per
    /// point of that curve (`true` = dynamically stable). Missing trailing entries
    /// count as `None`; a flag list of the wrong length is an error.
    pub series: Vec<Option<Vec<bool>>>,
    /// Flags for [`Scene::passive`] (same rules).
    pub passive: Option<Vec<bool>>,
}
