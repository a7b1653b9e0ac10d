//! The teaching drawings rendered to SVG from real model runs on preset
//! `fig11` at its 120 N equilibrium with a −20 N step: the step-force lab charts with
//! their animation clock and outcome notes, the dynamic stiffness chart, the
//! schematic, and the operating point and unstable stretches on the steady charts.

use aeropad_charts::{
    chart_xy, legend_unstable, pressure_color, render_chart_svg, render_svg, render_svg_layout,
    ChartError, ChartKind, CurvePoint, DynStiffScene, Prediction, Scene, SchematicScene, Series,
    StabilityMarks, StepKind, StepScene, Theme, LEGEND_OPERATING, NOTE_UNSTABLE,
};
use aeropad_model::dynamics::{
    dynamic_stiffness, stability_along, stability_at, step_response, DynStiffConfig,
    DynamicStiffness, MassScan, Outcome, Transient, TransientConfig,
};
use aeropad_model::params::AIR_CONSUMPTION;
use aeropad_model::{point_at_load, presets, solve_curve, CurveOptions, Params, SteadyCurve};
use std::sync::OnceLock;

#[path = "../common/mod.rs"]
mod common;
mod dynstiff;
mod schematic;
mod steady;
mod step;

use common::{attr, has_fill, hex, points, tags, texts};

const LOAD: f64 = 120.0;
const STEP: f64 = -20.0;

struct Fixtures {
    params: Params,
    curve: SteadyCurve,
    start: CurvePoint,
    run: Transient,
    prediction: CurvePoint,
    sweep: DynamicStiffness,
    /// The same step with a 50 kg moving mass: unstable, ends in touchdown.
    heavy: Params,
    heavy_run: Transient,
}

fn cfg() -> TransientConfig {
    TransientConfig {
        duration: 0.06,
        ..TransientConfig::default()
    }
}

fn fx() -> &'static Fixtures {
    static F: OnceLock<Fixtures> = OnceLock::new();
    F.get_or_init(|| {
        let params = presets::preset("fig11").expect("fig11").params;
        let curve = solve_curve(&params, &CurveOptions::default()).expect("curve");
        let (start, run) = step_response(&params, LOAD, STEP, &cfg()).expect("step");
        let prediction = point_at_load(&params, LOAD + STEP).expect("equilibrium at 100 N");
        let sweep = dynamic_stiffness(&params, &start, &DynStiffConfig::default()).expect("sweep");
        let heavy = Params {
            mass: 50.0,
            ..params
        };
        let (_, heavy_run) = step_response(&heavy, LOAD, STEP, &cfg()).expect("heavy step");
        Fixtures {
            params,
            curve,
            start,
            run,
            prediction,
            sweep,
            heavy,
            heavy_run,
        }
    })
}

// ------------------------------------------------------------------ SVG helpers

fn int_attr(tag: &str, name: &str) -> Option<i32> {
    attr(tag, name).and_then(|v| v.parse().ok())
}

fn has_text(svg: &str, want: &str) -> bool {
    texts(svg).iter().any(|t| t == want)
}

fn finite_attributes(svg: &str) -> bool {
    !["NaN", "inf"]
        .iter()
        .any(|bad| svg.contains(&format!("=\"{bad}")) || svg.contains(&format!("{bad},")))
}

/// "−20" style numbers, as the charts print them.
fn num(v: f64, d: usize) -> String {
    format!("{v:.d$}").replace('-', "\u{2212}")
}

/// Polylines stroked in `color` with this stroke width.
fn polylines<'a>(svg: &'a str, color: &str, width: &str) -> Vec<&'a str> {
    tags(svg, "polyline")
        .into_iter()
        .filter(|t| attr(t, "stroke") == Some(color) && attr(t, "stroke-width") == Some(width))
        .collect()
}

fn step_scene(run: &Transient) -> StepScene<'_> {
    StepScene {
        prediction: Prediction::Steady(fx().prediction),
        h_contact_m: Some(fx().params.h_contact),
        ..StepScene::new(run)
    }
}

fn step_svg(kind: StepKind, scene: &StepScene) -> String {
    render_svg_layout(kind, scene, 640, 360)
        .unwrap_or_else(|e| panic!("{kind:?}: {e}"))
        .0
}
