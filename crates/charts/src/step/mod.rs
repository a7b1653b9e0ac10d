//! The step-force lab: gap h(t), valve pressure P1(t), membrane–nozzle distance x(t)
//! and supply flow Q(t) after a load step, from a `Transient` of the model, drawn up to
//! an animation clock with a moving dot, the value before the step, the static
//! prediction for the new load, and explicit outcome notes (touchdown, lift-off,
//! instability, no equilibrium) so that a chart is never silently empty.

mod layers;

use layers::*;

use crate::axis::num;
use crate::axis::{widen_degenerate, AxisRange, AxisScale};
use crate::figure::{Axis, Dash, Figure, LegendEntry, Line, Marker, Note, RefLine, Shape, Swatch};
use crate::render::Render;
use crate::theme::Theme;
use crate::ChartError;
use aeropad_model::dynamics::{Outcome, Sample, Transient};
use aeropad_model::params::AIR_CONSUMPTION;
use aeropad_model::CurvePoint;
use plotters::style::RGBColor;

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
struct KindText {
    /// Short name: `gap`, `p1`, `x`, `flow`.
    name: &'static str,
    /// The canvas element id in the page.
    element_id: &'static str,
    /// Symbol of the quantity.
    symbol: &'static str,
    /// y-axis label (long, short).
    axis: (&'static str, &'static str),
    /// Title stem (long, short).
    title: (&'static str, &'static str),
    /// Unit shown after values.
    unit: &'static str,
    /// Decimals for a value in a label.
    decimals: usize,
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
    fn text(self) -> &'static KindText {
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

/// A force step with its sign: "+20 N", "−20 N".
fn signed_n(v: f64) -> String {
    if v >= 0.0 {
        format!("+{} N", num(v, 0))
    } else {
        format!("{} N", num(v, 0))
    }
}

/// The sample values at time `t` \[s\], linearly interpolated (clamped to the run).
fn value_at(kind: StepKind, gas_r: f64, samples: &[Sample], t: f64) -> f64 {
    let i = samples.partition_point(|s| s.t <= t);
    if i == 0 {
        return kind.of_sample(gas_r, &samples[0]);
    }
    if i >= samples.len() {
        return kind.of_sample(gas_r, &samples[samples.len() - 1]);
    }
    let (a, b) = (&samples[i - 1], &samples[i]);
    let w = if b.t > a.t {
        (t - a.t) / (b.t - a.t)
    } else {
        1.0
    };
    let (va, vb) = (kind.of_sample(gas_r, a), kind.of_sample(gas_r, b));
    va + w * (vb - va)
}

/// The time of the event that stopped the run \[s\], if any.
fn event_time(o: &Outcome) -> Option<f64> {
    match *o {
        Outcome::Touchdown { t } | Outcome::LiftOff { t } => Some(t),
        Outcome::Settled | Outcome::TimeUp => None,
    }
}

pub(crate) fn validate(scene: &StepScene) -> Result<(), ChartError> {
    scene.view().check_scale()?;
    if scene.transient.samples.is_empty() {
        return Err(ChartError::NoSamples);
    }
    if let Some(t) = scene.t_now_s {
        if t.is_nan() {
            return Err(ChartError::BadValue {
                field: "t_now_s",
                value: t,
                rule: "must be a number (it is clamped to the run)",
            });
        }
    }
    if let Some(d) = scene.duration_s {
        if !(d.is_finite() && d > 0.0) {
            return Err(ChartError::BadValue {
                field: "duration_s",
                value: d,
                rule: "must be positive and finite",
            });
        }
    }
    if let Some(h) = scene.h_contact_m {
        if !(h.is_finite() && h >= 0.0) {
            return Err(ChartError::BadValue {
                field: "h_contact_m",
                value: h,
                rule: "must be ≥ 0 and finite",
            });
        }
    }
    for s in &scene.transient.samples {
        if !s.t.is_finite() {
            return Err(ChartError::BadValue {
                field: "transient.samples[].t",
                value: s.t,
                rule: "sample times must be finite",
            });
        }
    }
    Ok(())
}
/// One step run as every part of its chart needs it: the clock, the event, the
/// prediction and the values in display units.
#[derive(Clone, Copy)]
struct Run<'a> {
    kind: StepKind,
    scene: &'a StepScene<'a>,
    theme: Theme,
    samples: &'a [Sample],
    outcome: Outcome,
    last: &'a Sample,
    t_end: f64,
    t_event: Option<f64>,
    x: AxisRange,
    now: Option<f64>,
    event_reached: bool,
    at_end: bool,
    contact_um: Option<f64>,
    predicted: Option<f64>,
    initial: f64,
    touchdown: bool,
    unit: &'static str,
    dec: usize,
    line_color: RGBColor,
    step: f64,
    load_before: f64,
    load_after: f64,
}

impl<'a> Run<'a> {
    /// Whether the contact line joins the gap axis: when the pad touches down or comes
    /// within 4 h_c of it (otherwise it would squash the response into the top).
    fn contact_shown(&self) -> bool {
        let min_gap_um = self
            .samples
            .iter()
            .map(|s| s.h * 1e6)
            .fold(f64::INFINITY, f64::min);
        self.kind == StepKind::Gap
            && self
                .contact_um
                .is_some_and(|hc| self.touchdown || min_gap_um <= 4.0 * hc)
    }

    fn new(kind: StepKind, scene: &'a StepScene<'a>) -> Result<Run<'a>, ChartError> {
        let theme = Theme::new(scene.dark);
        let samples = &scene.transient.samples;
        let outcome = scene.transient.outcome;
        let first = &samples[0];
        let last = &samples[samples.len() - 1];
        let t_end = last.t.max(first.t);
        let t_event = event_time(&outcome);

        // Time axis [ms]: the whole run, fixed while the animation plays.
        let axis_end_s = match scene.duration_s {
            Some(d) => d,
            None if t_event.is_some() => t_end * 1.04,
            None => t_end,
        };
        let (t0, t1) = widen_degenerate(0.0_f64.min(first.t) * 1e3, axis_end_s * 1e3);
        let t1 = if t1 > t0 { t1 } else { t0 + 1.0 };
        let x = AxisRange::new("x", t0, t1, AxisScale::Linear)?;

        // Clock.
        let now = scene.t_now_s.map(|t| t.clamp(first.t, t_end));
        let event_reached = match (t_event, now) {
            (Some(te), Some(tn)) => tn >= te,
            (Some(_), None) => true,
            _ => false,
        };
        let at_end = now.is_none_or(|tn| tn >= t_end);

        let contact_um = match (scene.h_contact_m, outcome) {
            (Some(h), _) => Some(h * 1e6),
            (None, Outcome::Touchdown { .. }) => Some(last.h * 1e6),
            _ => None,
        };
        let predicted = match scene.prediction {
            Prediction::Steady(p) => Some(kind.of_point(scene.gas_r, &p)).filter(|v| v.is_finite()),
            _ => None,
        };
        let initial = kind.of_sample(scene.gas_r, first);
        let touchdown = matches!(outcome, Outcome::Touchdown { .. });
        let (load_before, load_after) = (first.load, first.f_ext);
        Ok(Run {
            kind,
            scene,
            theme,
            samples,
            outcome,
            last,
            t_end,
            t_event,
            x,
            now,
            event_reached,
            at_end,
            contact_um,
            predicted,
            initial,
            touchdown,
            load_before,
            load_after,
            unit: kind.unit(),
            dec: kind.text().decimals,
            line_color: theme.series(0),
            step: load_after - load_before,
        })
    }
}

/// The value axis: every sample (not only the drawn ones: the axis must not move while
/// the animation plays), the initial value, the prediction, the contact line.
fn value_range(r: &Run<'_>) -> Result<AxisRange, ChartError> {
    let Run {
        kind,
        samples,
        contact_um,
        predicted,
        ..
    } = *r;
    let mut values: Vec<f64> = samples
        .iter()
        .map(|s| kind.of_sample(r.scene.gas_r, s))
        .filter(|v| v.is_finite())
        .collect();
    values.extend(predicted);
    if r.contact_shown() {
        values.extend(contact_um);
    }
    if values.is_empty() {
        return Err(ChartError::NoSamples);
    }
    let (lo, hi) = values
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
            (a.min(v), b.max(v))
        });
    let (lo, hi) = widen_degenerate(lo, hi);
    let m = 0.1 * (hi - lo);
    let (mut y0, y1) = (lo - m, hi + m);
    if kind == StepKind::Gap && lo >= 0.0 {
        // A gap is never negative: do not show room below zero.
        y0 = y0.max(0.0);
    }
    AxisRange::new("y", y0, y1, AxisScale::Linear)
}

/// The figure of step chart `kind`.
pub fn figure(kind: StepKind, scene: &StepScene) -> Result<Figure, ChartError> {
    validate(scene)?;
    let r = Run::new(kind, scene)?;
    let y = value_range(&r)?;
    let (yl, ys) = kind.text().axis;
    let mut fig = Figure::new(
        Axis::new(r.x, "time after the step t [ms]", Some("t [ms]")),
        Axis::new(y, yl, Some(ys)),
    );
    add_title(&r, &mut fig);
    add_refs(&r, &mut fig);
    add_trajectory(&r, &mut fig);
    add_notes(&r, &mut fig);
    add_legend(&r, &mut fig);
    Ok(fig)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_kind_reads_its_own_row_of_the_text_table() {
        for (i, kind) in StepKind::ALL.into_iter().enumerate() {
            assert_eq!(kind as usize, i);
            assert_eq!(StepKind::from_name(kind.name()), Some(kind));
            assert_eq!(kind.element_id(), format!("chart-step-{}", kind.name()));
        }
        let names = StepKind::ALL.map(StepKind::name);
        assert_eq!(names, ["gap", "p1", "x", "flow"]);
        assert_eq!(StepKind::Flow.unit(), "Nl/min");
        assert_eq!(StepKind::P1.text().symbol, "P1");
    }
}
