//! The step-force lab: gap h(t), valve pressure P1(t), membrane–nozzle distance x(t)
//! and supply flow Q(t) after a load step, from a `Transient` of the model, drawn up to
//! an animation clock with a moving dot, the value before the step, the static
//! prediction for the new load, and explicit outcome notes (touchdown, lift-off,
//! instability, no equilibrium) so that a chart is never silently empty.

//!
//! Files: this one the scene checks, the value axis and the order of the layers;
//! `scene` what a step chart shows, `run` one run in display units, `layers` each layer.

mod layers;
mod run;
mod scene;

use layers::*;
use run::Run;
pub use scene::{Prediction, StepKind, StepScene, LEGEND_RESPONSE, NOTE_UNSTABLE};

use crate::axis::{widen_degenerate, AxisRange, AxisScale};
use crate::figure::{Axis, Figure};
use crate::view::Render;
use crate::ChartError;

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
