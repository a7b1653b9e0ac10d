//! What a step chart shows: which quantity ([`StepKind`], with its names, units and
//! labels), the run and its clock ([`StepScene`]) and the static prediction.

use aeropad_model::dynamics::{Sample, Transient};
use aeropad_model::params::AIR_CONSUMPTION;
use aeropad_model::CurvePoint;

/// The four step-response charts.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum StepKind {
    /// Gap h \[µm\] vs time.
    Gap,
    /// Valve chamber pressure P1 \[MPa, absolute\] vs time.
    P1,
    /// Membrane–nozzle distance x \[µm\] vs time.
    X,
    /// Supply flow through the valve nozzle, G1 as Q \[Nl/min\], vs time.
    Flow,
}

/// What the page and the chart say about one step chart's quantity.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) struct KindText {
    /// Short name: `gap`, `p1`, `x`, `flow`.
    pub(super) name: &'static str,
    /// The canvas element id in the page.
    pub(super) element_id: &'static str,
    /// Symbol of the quantity.
    pub(super) symbol: &'static str,
    /// y-axis label (long, short).
    pub(super) axis: (&'static str, &'static str),
    /// Title stem (long, short).
    pub(super) title: (&'static str, &'static str),
    /// Unit shown after values.
    pub(super) unit: &'static str,
    /// Decimals for a value in a label.
    pub(super) decimals: usize,
}

/// A row of [`KIND_TEXT`], its fields in declaration order (as `q!` in
/// `aeropad-lessons`' quantity table).
macro_rules! kind_text {
    ($name:literal, $id:literal, $symbol:literal, $axis:expr, $title:expr, $unit:literal, $dec:literal) => {
        KindText {
            name: $name,
            element_id: $id,
            symbol: $symbol,
            axis: $axis,
            title: $title,
            unit: $unit,
            decimals: $dec,
        }
    };
}

/// One row per [`StepKind`], in [`StepKind::ALL`] order.
#[rustfmt::skip]
const KIND_TEXT: [KindText; 4] = [
    //         name    element_id         symbol axis (long, short)                                  title (long, short)                         unit      decimals
    kind_text!("gap",  "chart-step-gap",  "h",   ("gap h [µm]", "h [µm]"),                           ("Gap h(t)", "Gap h(t)"),                   "µm",     2),
    kind_text!("p1",   "chart-step-p1",   "P1",  ("valve pressure P1 (absolute) [MPa]", "P1 [MPa]"), ("Valve pressure P1(t)", "P1(t)"),          "MPa",    4),
    kind_text!("x",    "chart-step-x",    "x",   ("membrane–nozzle distance x [µm]", "x [µm]"),      ("Membrane–nozzle distance x(t)", "x(t)"),  "µm",     2),
    kind_text!("flow", "chart-step-flow", "Q",   ("supply flow Q [Nl/min]", "Q [Nl/min]"),           ("Supply flow Q(t)", "Q(t)"),               "Nl/min", 3),
];

impl StepKind {
    /// All step charts, in page order.
    pub const ALL: [StepKind; 4] = [StepKind::Gap, StepKind::P1, StepKind::X, StepKind::Flow];

    /// This kind's row of [`KIND_TEXT`].
    pub(super) fn text(self) -> &'static KindText {
        &KIND_TEXT[self as usize]
    }

    /// Short name: `gap`, `p1`, `x`, `flow`.
    pub fn name(self) -> &'static str {
        self.text().name
    }

    /// A canvas element id for the page: `chart-step-gap`, …
    pub fn element_id(self) -> &'static str {
        self.text().element_id
    }

    /// The kind with this [`StepKind::name`] or [`StepKind::element_id`].
    pub fn from_name(name: &str) -> Option<StepKind> {
        StepKind::ALL
            .into_iter()
            .find(|k| k.name() == name || k.element_id() == name)
    }

    /// This chart's quantity of a sample, in display units (µm, MPa, µm, Nl/min of the
    /// gas of constant `gas_r`).
    pub fn of_sample(self, gas_r: f64, s: &Sample) -> f64 {
        self.pick(gas_r, s.h, s.p1, s.x, s.flow)
    }

    /// This chart's quantity at a steady point, in display units.
    pub fn of_point(self, gas_r: f64, p: &CurvePoint) -> f64 {
        self.pick(gas_r, p.h, p.p1, p.x, p.flow)
    }

    /// This chart's one of gap h \[m\], P1 \[Pa\], x \[m\] and flow \[kg/s\], in display units.
    fn pick(self, gas_r: f64, h: f64, p1: f64, x: f64, flow: f64) -> f64 {
        match self {
            StepKind::Gap => h * 1e6,
            StepKind::P1 => p1 * 1e-6,
            StepKind::X => x * 1e6,
            StepKind::Flow => AIR_CONSUMPTION.from_si_gas(gas_r, flow),
        }
    }

    /// Unit shown after values.
    pub fn unit(self) -> &'static str {
        self.text().unit
    }
}

/// The static solution for the load after the step, F + ΔF.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum Prediction {
    /// Not computed: no prediction line, no note.
    #[default]
    Unknown,
    /// The steady point carrying F + ΔF (e.g. `aeropad_model::point_at_load`): drawn as
    /// a dashed horizontal line at its value of each chart's quantity.
    Steady(CurvePoint),
    /// No equilibrium carries F + ΔF: the charts say "no equilibrium at F + ΔF = … N".
    NoEquilibrium,
}

/// Everything the four step charts show at one moment of the animation.
///
/// Build with [`StepScene::new`] and set fields with `..StepScene::new(&run)`.
#[derive(Debug, Clone, PartialEq)]
pub struct StepScene<'a> {
    /// The run: its uniformly resampled `samples` (SI) and its `outcome`.
    pub transient: &'a Transient,
    /// Animation clock \[s since the step\]: the trajectory is drawn up to here (linearly
    /// interpolated between samples) with a dot at its end and a faint time cursor.
    /// `None` draws the whole run without a dot. Finite values are clamped to the run;
    /// NaN is an error.
    pub t_now_s: Option<f64>,
    /// Static prediction for the new load.
    pub prediction: Prediction,
    /// The equilibrium at the operating point is dynamically unstable at the current
    /// mass (from `aeropad_model::dynamics::stability_at`): adds "unstable: oscillation
    /// grows" to every chart.
    pub unstable: bool,
    /// Contact height h_c \[m\] drawn on the gap chart. `None`: on touchdown the run's
    /// last gap is used (the run stops at h = h_c), otherwise no contact line.
    pub h_contact_m: Option<f64>,
    /// End of the time axis \[s\]; `None` = the last sample (the configured duration, or
    /// the event that stopped the run, plus 4 %). Must exceed 0.
    pub duration_s: Option<f64>,
    /// Dark theme.
    pub dark: bool,
    /// Backend pixels per CSS pixel (see [`crate::Scene::scale`]), in (0, 16].
    pub scale: f64,
    /// Draw the title inside the drawing.
    pub title: bool,
    /// Gas constant R of the run's parameters \[J/(kg K)\]: the flow chart shows Nl/min
    /// of that gas (see [`crate::Scene::gas_r`]).
    pub gas_r: f64,
}

impl<'a> StepScene<'a> {
    /// The whole run, no prediction, light theme, scale 1, with title.
    pub fn new(transient: &'a Transient) -> StepScene<'a> {
        StepScene {
            transient,
            t_now_s: None,
            prediction: Prediction::Unknown,
            unstable: false,
            h_contact_m: None,
            duration_s: None,
            dark: false,
            scale: 1.0,
            title: true,
            gas_r: aeropad_model::Params::default().gas_r,
        }
    }
}

/// Legend text of the trajectory line.
pub const LEGEND_RESPONSE: &str = "response";
/// Note text of an unstable operating point.
pub const NOTE_UNSTABLE: &str = "unstable: oscillation grows";
