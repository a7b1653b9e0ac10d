//! One step run as every layer of its chart needs it ([`Run`]: the clock, the event, the
//! prediction and the values in display units), and the value of a run at a time.
//! Apart from the chart's layer order so that the layers use it without depending on
//! the file that calls them.

use super::scene::{Prediction, StepKind, StepScene};
use crate::axis::num;
use crate::axis::{widen_degenerate, AxisRange, AxisScale};
use crate::theme::Theme;
use crate::ChartError;
use aeropad_model::dynamics::{Outcome, Sample};
use plotters::style::RGBColor;

/// A force step with its sign: "+20 N", "−20 N".
pub(super) fn signed_n(v: f64) -> String {
    if v >= 0.0 {
        format!("+{} N", num(v, 0))
    } else {
        format!("{} N", num(v, 0))
    }
}

/// The sample values at time `t` \[s\], linearly interpolated (clamped to the run).
pub(super) fn value_at(kind: StepKind, gas_r: f64, samples: &[Sample], t: f64) -> f64 {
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

/// One step run as every part of its chart needs it: the clock, the event, the
/// prediction and the values in display units.
#[derive(Clone, Copy)]
pub(super) struct Run<'a> {
    pub(super) kind: StepKind,
    pub(super) scene: &'a StepScene<'a>,
    pub(super) theme: Theme,
    pub(super) samples: &'a [Sample],
    pub(super) outcome: Outcome,
    pub(super) last: &'a Sample,
    pub(super) t_end: f64,
    pub(super) t_event: Option<f64>,
    pub(super) x: AxisRange,
    pub(super) now: Option<f64>,
    pub(super) event_reached: bool,
    pub(super) at_end: bool,
    pub(super) contact_um: Option<f64>,
    pub(super) predicted: Option<f64>,
    pub(super) initial: f64,
    pub(super) touchdown: bool,
    pub(super) unit: &'static str,
    pub(super) dec: usize,
    pub(super) line_color: RGBColor,
    pub(super) step: f64,
    pub(super) load_before: f64,
    pub(super) load_after: f64,
}

impl<'a> Run<'a> {
    /// Whether the contact line joins the gap axis: when the pad touches down or comes
    /// within 4 h_c of it (otherwise it would squash the response into the top).
    pub(super) fn contact_shown(&self) -> bool {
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

    pub(super) fn new(kind: StepKind, scene: &'a StepScene<'a>) -> Result<Run<'a>, ChartError> {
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
