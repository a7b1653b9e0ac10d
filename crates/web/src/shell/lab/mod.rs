//! The lab's canvases: the dynamic stiffness chart, and one animation frame (the four
//! step charts and the step readouts at the clock's time; the schematic at that time).

use crate::core::charts::canvases::{Canvas, Canvases};
use crate::core::fmt::sig;
use crate::core::lab;
use crate::core::model::Model;
use crate::shell::charts::root::{canvas_message, canvas_root};
use crate::shell::dom::set_text;
use crate::shell::ui::Ui;
use aeropad_charts::{ChartError, DynStiffScene, Prediction, SchematicScene, StepKind, StepScene};
use aeropad_model::dynamics::{DynamicStiffness, Transient};
use aeropad_model::query::format_number;
use aeropad_worker::protocol::{LabResult, Predicted};
use std::ops::Range;

/// The dynamic stiffness chart of the drawn lab.
pub fn dynstiff(ui: &Ui, m: &Model, dpr: f64) {
    let canvas = &ui.lab.dynstiff;
    let Some(l) = &m.lab else { return };
    match &l.dynamic_stiffness {
        Some(Ok(sweep)) => {
            let Some(root) = canvas_root(canvas, dpr) else {
                return;
            };
            let scene = dynstiff_scene(m, sweep, dpr);
            if let Err(e) = aeropad_charts::draw_chart(&root, &scene) {
                canvas_message(canvas, &e.to_string(), m.dark, dpr);
            }
        }
        Some(Err(e)) => {
            let text = format!("Dynamic stiffness: {}", e.message);
            canvas_message(canvas, &text, m.dark, dpr);
        }
        None => {}
    }
}

/// The dynamic stiffness chart's scene of `sweep` at `dpr`.
pub fn dynstiff_scene<'a>(m: &Model, sweep: &'a DynamicStiffness, dpr: f64) -> DynStiffScene<'a> {
    DynStiffScene {
        dark: m.dark,
        scale: dpr * m.lesson.chart_zoom(),
        ..DynStiffScene::new(sweep)
    }
}

/// The step charts `charts` (indices into [`StepKind::ALL`]) at the animation clock,
/// but for those in `skip` (far from the screen), and the lab's readouts and test hooks
/// (`data-step-state`, `data-step-t` on `#lab`).
pub fn frame(ui: &Ui, m: &Model, dpr: f64, charts: Range<usize>, skip: Canvases) {
    let Some(l) = &m.lab else { return };
    let charts: Vec<usize> = charts
        .filter(|i| !skip.contains(Canvas::Step(*i)))
        .collect();
    let lab_ui = &ui.lab;
    let t = m.anim.clock.t_s;
    let [time, gap_now, final_gap, predicted, outcome] = &lab_ui.step_ro;
    let _ = lab_ui
        .lab
        .set_attribute("data-step-state", m.anim.clock.play.as_str());
    let _ = lab_ui
        .lab
        .set_attribute("data-step-t", &format_number((t * 1e6).round() / 1e3));
    set_text(predicted, &prediction_text(l));
    let run = match &l.transient {
        Ok(run) => run,
        Err(e) => {
            for canvas in charts.iter().filter_map(|i| lab_ui.step_canvases.get(*i)) {
                let text = format!("Step response: {}", e.message);
                canvas_message(canvas, &text, m.dark, dpr);
            }
            for el in [time, gap_now, final_gap] {
                set_text(el, "—");
            }
            set_text(outcome, &format!("not computed: {}", e.message));
            return;
        }
    };
    step_charts(ui, m, l, run, dpr, &charts);
    set_text(time, &format!("{} ms", sig(t * 1e3, 3)));
    set_text(
        gap_now,
        &lab::value_at(&run.samples, t, |s| s.h)
            .map_or("—".into(), |h| format!("{} µm", sig(h * 1e6, 4))),
    );
    set_text(
        final_gap,
        &run.samples
            .last()
            .map_or("—".into(), |s| format!("{} µm", sig(s.h * 1e6, 4))),
    );
    let mut text = lab::outcome_text(&run.outcome);
    if unstable(l) {
        text.push_str("; the operating point is dynamically unstable");
    }
    set_text(outcome, &text);
}

/// The schematic at the animation clock (at the operating point when the step
/// response could not be computed).
pub fn schematic_now(ui: &Ui, m: &Model, dpr: f64) {
    let Some(l) = &m.lab else { return };
    schematic(ui, m, schematic_scene_now(m, l), dpr);
}

/// The schematic's scene of lab `l` at the animation clock (at the operating point when
/// the step response could not be computed).
pub fn schematic_scene_now(m: &Model, l: &LabResult) -> Result<SchematicScene, ChartError> {
    match &l.transient {
        Ok(run) => schematic_scene(m, l, run),
        Err(_) => SchematicScene::from_point(&m.lab_params, &l.operating),
    }
}

fn prediction_text(l: &LabResult) -> String {
    match l.prediction {
        Predicted::Steady(p) => {
            format!("{} µm at F + ΔF = {} N", sig(p.h * 1e6, 4), sig(p.load, 4))
        }
        Predicted::NoEquilibrium => format!(
            "no equilibrium at F + ΔF = {} N",
            sig(l.load_n + l.step_n, 4)
        ),
    }
}

/// The step charts' scene of the run `run` of lab `l` at the animation clock, at `dpr`.
pub fn step_scene<'a>(m: &Model, l: &LabResult, run: &'a Transient, dpr: f64) -> StepScene<'a> {
    let prediction = match l.prediction {
        Predicted::Steady(p) => Prediction::Steady(p),
        Predicted::NoEquilibrium => Prediction::NoEquilibrium,
    };
    StepScene {
        t_now_s: Some(m.anim.clock.t_s),
        prediction,
        unstable: unstable(l),
        dark: m.dark,
        scale: dpr * m.lesson.chart_zoom(),
        gas_r: m.lab_params.gas_r,
        ..StepScene::new(run)
    }
}

/// Whether the lab's operating point is dynamically unstable.
fn unstable(l: &LabResult) -> bool {
    l.stability.as_ref().is_ok_and(|s| !s.stable)
}

/// The step charts `charts` of the run `run` of lab `l`.
fn step_charts(ui: &Ui, m: &Model, l: &LabResult, run: &Transient, dpr: f64, charts: &[usize]) {
    if charts.is_empty() {
        return;
    }
    let scene = step_scene(m, l, run, dpr);
    let canvases = ui.lab.step_canvases.iter().zip(StepKind::ALL);
    for (i, (canvas, kind)) in canvases.enumerate() {
        if !charts.contains(&i) {
            continue;
        }
        let Some(root) = canvas_root(canvas, dpr) else {
            continue;
        };
        if let Err(e) = aeropad_charts::draw(&root, kind, &scene) {
            canvas_message(canvas, &e.to_string(), m.dark, dpr);
        }
    }
}

/// The schematic at the clock's sample, with fixed scales over the whole run, so the
/// drawing does not jump while it plays.
pub fn schematic_scene(
    m: &Model,
    l: &LabResult,
    run: &Transient,
) -> Result<SchematicScene, ChartError> {
    let scene = match lab::sample_at(&run.samples, m.anim.clock.t_s) {
        Some(s) => SchematicScene::from_sample(&m.lab_params, s),
        None => SchematicScene::from_point(&m.lab_params, &l.operating),
    };
    let flow_ref = run
        .samples
        .iter()
        .map(|s| s.flow)
        .fold(l.operating.flow, f64::max);
    let h_top = run
        .samples
        .iter()
        .map(|s| s.h)
        .fold(l.operating.h, f64::max);
    scene.map(|sc| SchematicScene {
        flow_ref: (flow_ref > 0.0 && flow_ref.is_finite()).then_some(flow_ref),
        h_max: sc.h_max.max(1.25 * h_top),
        ..sc
    })
}

/// Draw the schematic; a canvas that is not laid out is skipped (not an error).
fn schematic(ui: &Ui, m: &Model, scene: Result<SchematicScene, ChartError>, dpr: f64) {
    let canvas = &ui.lab.schematic;
    let Some(root) = canvas_root(canvas, dpr) else {
        return;
    };
    let result = scene.and_then(|sc| {
        let sc = SchematicScene {
            dark: m.dark,
            scale: dpr * m.lesson.chart_zoom(),
            ..sc
        };
        aeropad_charts::draw_chart(&root, &sc).map(|_| ())
    });
    if let Err(e) = result {
        canvas_message(canvas, &format!("Schematic: {e}"), m.dark, dpr);
    }
}
