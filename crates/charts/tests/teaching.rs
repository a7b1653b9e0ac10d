//! The teaching drawings (issue 5) rendered to SVG from real model runs on preset
//! `fig11` at its 120 N equilibrium with a −20 N step: the step-force lab charts with
//! their animation clock and outcome notes, the dynamic stiffness chart, the
//! schematic, and the operating point and unstable stretches on the steady charts.

use aeropad_charts::{
    chart_xy, legend_unstable, pressure_color, render_dynamic_stiffness_svg_layout,
    render_schematic_svg_info, render_step_svg_layout, render_svg, render_svg_layout, ChartError,
    ChartKind, CurvePoint, DynStiffScene, Prediction, Scene, SchematicScene, Series,
    StabilityMarks, StepKind, StepScene, Theme, LEGEND_OPERATING, NOTE_UNSTABLE,
};
use aeropad_model::dynamics::{
    dynamic_stiffness, stability_along, stability_at, step_response, DynStiffConfig,
    DynamicStiffness, MassScan, Outcome, Transient, TransientConfig,
};
use aeropad_model::{point_at_load, presets, solve_curve, CurveOptions, Params, SteadyCurve};
use std::sync::OnceLock;

mod common;
use common::{attr, hex, points, tags, texts};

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
    render_step_svg_layout(kind, scene, 640, 360)
        .unwrap_or_else(|e| panic!("{kind:?}: {e}"))
        .0
}

// ------------------------------------------------------------------ step charts

#[test]
fn fig11_step_settles_as_the_issue_describes() {
    // The charts below rely on this run: it lifts first, then settles lower (negative
    // static stiffness), and the model says the 0.5 kg equilibrium is stable.
    let f = fx();
    let h0 = f.run.samples[0].h;
    let max_h = f.run.samples.iter().map(|s| s.h).fold(0.0, f64::max);
    assert!(max_h > h0 * 1.1, "first lift: {max_h} vs {h0}");
    assert!(f.prediction.h < h0);
    assert!(
        stability_at(&f.params, &f.start, &MassScan::default())
            .expect("stability")
            .stable
    );
    assert!(matches!(f.heavy_run.outcome, Outcome::Touchdown { .. }));
}

#[test]
fn step_charts_have_units_title_legend_and_the_prediction() {
    let f = fx();
    let scene = step_scene(&f.run);
    let want = [
        (StepKind::Gap, "gap h [µm]", "h"),
        (StepKind::P1, "valve pressure P1 (absolute) [MPa]", "P1"),
        (StepKind::X, "membrane–nozzle distance x [µm]", "x"),
        (StepKind::Flow, "supply flow Q [Nl/min]", "Q"),
    ];
    for (kind, y_label, sym) in want {
        let svg = step_svg(kind, &scene);
        let t = texts(&svg);
        assert!(
            has_text(&svg, "time after the step t [ms]"),
            "{kind:?}: {t:?}"
        );
        assert!(has_text(&svg, y_label), "{kind:?}: no {y_label:?} in {t:?}");
        assert!(
            t.iter()
                .any(|s| s.contains("after a \u{2212}20 N step (120 → 100 N)")),
            "{kind:?}: title {t:?}"
        );
        assert!(has_text(&svg, &format!("response {sym}(t)")), "{kind:?}");
        // Before-the-step and predicted values, from the model's own numbers.
        let dec = match kind {
            StepKind::Gap | StepKind::X => 2,
            StepKind::P1 => 4,
            StepKind::Flow => 3,
        };
        let unit = kind.unit();
        let before = kind.of_sample(&f.run.samples[0]);
        let after = kind.of_point(&f.prediction);
        assert!(
            has_text(
                &svg,
                &format!("before the step (120 N): {} {unit}", num(before, dec))
            ),
            "{kind:?}: {t:?}"
        );
        assert!(
            has_text(
                &svg,
                &format!("static prediction at 100 N: {} {unit}", num(after, dec))
            ),
            "{kind:?}: {t:?}"
        );
        assert!(finite_attributes(&svg));
        // A settled, stable run: no warning notes.
        assert!(!t
            .iter()
            .any(|s| s.contains("touchdown") || s == NOTE_UNSTABLE));
    }
    // The gap chart names the contact height (dimmed: the run stays far from it).
    let gap = step_svg(StepKind::Gap, &scene);
    assert!(has_text(&gap, "contact h_c = 0.50 µm"));
}

#[test]
fn the_prediction_is_a_dashed_line_at_the_predicted_value() {
    let f = fx();
    let scene = step_scene(&f.run);
    let (svg, layout) = render_step_svg_layout(StepKind::Gap, &scene, 640, 360).expect("render");
    let (_, py) = layout.to_px(0.0, f.prediction.h * 1e6);
    let dash_color = hex(Theme::LIGHT.text);
    let dashes = tags(&svg, "polyline")
        .into_iter()
        .filter(|t| attr(t, "stroke") == Some(dash_color.as_str()))
        .filter(|t| {
            let p = points(t);
            p.len() == 2 && p.iter().all(|q| (q.1 - py).abs() <= 1)
        })
        .count();
    assert!(dashes > 20, "{dashes} dashes at y = {py}");
    // Without a prediction there is no such line; the legend keeps a (dimmed) entry.
    let none = StepScene {
        prediction: Prediction::Unknown,
        ..scene.clone()
    };
    let svg2 = step_svg(StepKind::Gap, &none);
    assert!(has_text(&svg2, "static prediction"));
    let at_prediction = tags(&svg2, "polyline")
        .into_iter()
        .filter(|t| attr(t, "stroke") == Some(dash_color.as_str()))
        .filter(|t| {
            let p = points(t);
            p.len() == 2 && p.iter().all(|q| (q.1 - py).abs() <= 1)
        })
        .count();
    assert_eq!(at_prediction, 0);
}

#[test]
fn the_clock_draws_a_partial_trajectory_with_a_moving_dot() {
    let f = fx();
    let whole = step_scene(&f.run);
    let blue = hex(Theme::LIGHT.series(0));
    let right_end = |svg: &str| {
        polylines(svg, &blue, "2")
            .iter()
            .flat_map(|t| points(t))
            .map(|p| p.0)
            .max()
            .unwrap_or(i32::MIN)
    };
    let (full_svg, layout) =
        render_step_svg_layout(StepKind::Gap, &whole, 640, 360).expect("whole");
    let mut last_end = i32::MIN;
    for t_ms in [2.0, 12.0, 30.0] {
        let scene = StepScene {
            t_now_s: Some(t_ms * 1e-3),
            ..whole.clone()
        };
        let (svg, l2) = render_step_svg_layout(StepKind::Gap, &scene, 640, 360).expect("mid");
        assert_eq!(
            l2, layout,
            "the axes must not move while the animation plays"
        );
        assert_ne!(svg, full_svg);
        let end = right_end(&svg);
        let (px_now, _) = layout.to_px(t_ms, 0.0);
        assert!(
            (end - px_now).abs() <= 1,
            "{t_ms} ms: line ends at {end}, clock at {px_now}"
        );
        assert!(end > last_end);
        last_end = end;
        // The dot sits on the interpolated value, labelled with it.
        let i = f.run.samples.partition_point(|s| s.t <= t_ms * 1e-3);
        let (a, b) = (&f.run.samples[i - 1], &f.run.samples[i]);
        let w = (t_ms * 1e-3 - a.t) / (b.t - a.t);
        let v = (a.h + w * (b.h - a.h)) * 1e6;
        let (dx, dy) = layout.to_px(t_ms, v);
        assert!(
            tags(&svg, "circle")
                .iter()
                .any(|c| attr(c, "fill") == Some(blue.as_str())
                    && int_attr(c, "cx").is_some_and(|x| (x - dx).abs() <= 1)
                    && int_attr(c, "cy").is_some_and(|y| (y - dy).abs() <= 1)),
            "{t_ms} ms: no dot at ({dx}, {dy})"
        );
        assert!(has_text(&svg, &format!("{} µm", num(v, 2))), "{t_ms} ms");
    }
    // The whole run reaches the end of the axis; a clock past the end is the end.
    let (px_end, _) = layout.to_px(f.run.samples.last().expect("samples").t * 1e3, 0.0);
    assert!((right_end(&full_svg) - px_end).abs() <= 1);
    let late = StepScene {
        t_now_s: Some(10.0),
        ..whole.clone()
    };
    assert!((right_end(&step_svg(StepKind::Gap, &late)) - px_end).abs() <= 1);
    let early = StepScene {
        t_now_s: Some(-1.0),
        ..whole.clone()
    };
    let svg = step_svg(StepKind::Gap, &early);
    let (x0, _) = layout.to_px(0.0, 0.0);
    assert!(
        right_end(&svg) <= x0 + 1,
        "clock before the step shows the start only"
    );
}

#[test]
fn touchdown_is_annotated_once_the_clock_reaches_it() {
    let f = fx();
    let Outcome::Touchdown { t: t_td } = f.heavy_run.outcome else {
        panic!("heavy run must touch down: {:?}", f.heavy_run.outcome);
    };
    // The equilibrium does not depend on the mass: the same starting point.
    let unstable = !stability_at(&f.heavy, &f.start, &MassScan::default())
        .expect("stability")
        .stable;
    assert!(unstable, "50 kg on fig11 is dynamically unstable");
    let scene = StepScene {
        unstable,
        ..step_scene(&f.heavy_run)
    };
    let note = format!("touchdown at t = {} ms", num(t_td * 1e3, 2));
    for kind in StepKind::ALL {
        let svg = step_svg(kind, &scene);
        assert!(has_text(&svg, &note), "{kind:?}: {:?}", texts(&svg));
        assert!(has_text(&svg, NOTE_UNSTABLE), "{kind:?}");
        // The event: a red diamond.
        let red = hex(Theme::LIGHT.unstable);
        assert!(
            tags(&svg, "polygon")
                .iter()
                .any(|p| attr(p, "fill") == Some(red.as_str())),
            "{kind:?}: no touchdown marker"
        );
    }
    // The contact line on the gap chart: a solid red horizontal line at h_c.
    let (svg, layout) = render_step_svg_layout(StepKind::Gap, &scene, 640, 360).expect("render");
    let (_, py) = layout.to_px(0.0, f.params.h_contact * 1e6);
    let red = hex(Theme::LIGHT.unstable);
    assert!(tags(&svg, "polyline").iter().any(|t| {
        attr(t, "stroke") == Some(red.as_str()) && {
            let p = points(t);
            p.len() == 2
                && p.iter().all(|q| (q.1 - py).abs() <= 1)
                && p[1].0 - p[0].0 == layout.plot.width()
        }
    }));
    // Before the clock reaches the touchdown there is no note yet.
    let before = StepScene {
        t_now_s: Some(t_td * 0.5),
        ..scene.clone()
    };
    let svg = step_svg(StepKind::Gap, &before);
    assert!(!texts(&svg).iter().any(|t| t.starts_with("touchdown")));
    assert!(
        has_text(&svg, NOTE_UNSTABLE),
        "instability is shown throughout"
    );
}

#[test]
fn a_step_without_equilibrium_says_so() {
    let f = fx();
    let big = 1200.0;
    assert!(point_at_load(&f.params, LOAD + big).is_err());
    let (_, run) = step_response(&f.params, LOAD, big, &cfg()).expect("big step");
    let scene = StepScene {
        prediction: Prediction::NoEquilibrium,
        ..StepScene::new(&run)
    };
    for kind in StepKind::ALL {
        let svg = step_svg(kind, &scene);
        assert!(
            has_text(&svg, "no equilibrium at F + ΔF = 1320 N"),
            "{kind:?}: {:?}",
            texts(&svg)
        );
        assert!(has_text(&svg, "static prediction: none at 1320 N"));
    }
}

#[test]
fn step_chart_odd_inputs_are_errors_not_panics() {
    let f = fx();
    let base = step_scene(&f.run);
    let nan = StepScene {
        t_now_s: Some(f64::NAN),
        ..base.clone()
    };
    assert!(matches!(
        render_step_svg_layout(StepKind::Gap, &nan, 640, 360),
        Err(ChartError::BadValue {
            field: "t_now_s",
            ..
        })
    ));
    let dur = StepScene {
        duration_s: Some(-1.0),
        ..base.clone()
    };
    assert!(matches!(
        render_step_svg_layout(StepKind::P1, &dur, 640, 360),
        Err(ChartError::BadValue {
            field: "duration_s",
            ..
        })
    ));
    let scale = StepScene {
        scale: 0.0,
        ..base.clone()
    };
    assert_eq!(
        render_step_svg_layout(StepKind::X, &scale, 640, 360),
        Err(ChartError::BadScale(0.0))
    );
    assert!(matches!(
        render_step_svg_layout(StepKind::Flow, &base, 50, 40),
        Err(ChartError::AreaTooSmall { .. })
    ));
    let empty = Transient {
        samples: Vec::new(),
        ..f.run.clone()
    };
    assert_eq!(
        render_step_svg_layout(StepKind::Gap, &StepScene::new(&empty), 640, 360),
        Err(ChartError::NoSamples)
    );
    // A run stopped at t = 0 (one sample) and a sample with NaN values still draw.
    let one = Transient {
        samples: vec![f.run.samples[0]],
        outcome: Outcome::Touchdown { t: 0.0 },
        ..f.run.clone()
    };
    let svg = step_svg(StepKind::Gap, &StepScene::new(&one));
    assert!(finite_attributes(&svg));
    assert!(has_text(&svg, "touchdown at t = 0.00 ms"));
    let mut odd = f.run.clone();
    odd.samples[10].h = f64::NAN;
    odd.samples[11].p1 = f64::INFINITY;
    for kind in StepKind::ALL {
        let svg = step_svg(kind, &StepScene::new(&odd));
        assert!(finite_attributes(&svg), "{kind:?}");
    }
}

#[test]
fn step_charts_render_on_a_phone_and_in_the_dark() {
    let f = fx();
    let phone = StepScene {
        scale: 2.0,
        t_now_s: Some(0.01),
        ..step_scene(&f.run)
    };
    let dark = StepScene {
        dark: true,
        ..phone.clone()
    };
    for kind in StepKind::ALL {
        let (svg, layout) = render_step_svg_layout(kind, &phone, 780, 560).expect("phone");
        assert!(
            layout.plot.width() > 500 && layout.plot.height() > 200,
            "{kind:?}"
        );
        assert!(texts(&svg).iter().any(|t| t.starts_with("prediction: ")));
        let (svg, _) = render_step_svg_layout(kind, &dark, 780, 560).expect("dark");
        let bg = hex(Theme::DARK.background);
        assert!(tags(&svg, "rect")
            .iter()
            .any(|t| attr(t, "fill") == Some(bg.as_str())));
    }
}

// ------------------------------------------------------------------ dynamic stiffness

#[test]
fn dynamic_stiffness_chart_has_both_panels_lined_up_with_limits() {
    let f = fx();
    let scene = DynStiffScene::new(&f.sweep);
    let (svg, layout) = render_dynamic_stiffness_svg_layout(&scene, 640, 520).expect("render");
    for label in [
        "dynamic stiffness |K| [N/µm]",
        "phase of K [deg]",
        "frequency f [Hz]",
        "|K(f)|",
        "phase of K(f)",
    ] {
        assert!(has_text(&svg, label), "no {label:?} in {:?}", texts(&svg));
    }
    // fig11 at 120 N: negative static stiffness.
    assert!(f.sweep.k_static < 0.0);
    let ks = f.sweep.k_static.abs() * 1e-6;
    let kf = f.sweep.k_film * 1e-6;
    let fmt = |v: f64| {
        num(
            v,
            if v >= 100.0 {
                0
            } else if v >= 10.0 {
                1
            } else {
                2
            },
        )
    };
    assert!(has_text(
        &svg,
        &format!("static stiffness |k| = {} N/µm (negative)", fmt(ks))
    ));
    assert!(has_text(
        &svg,
        &format!("film air spring K∞ = {} N/µm", fmt(kf))
    ));
    // Log frequency ticks over 1 Hz … 100 kHz.
    for tick in ["1", "10", "100", "1000", "10000", "100000"] {
        assert!(has_text(&svg, tick), "tick {tick}");
    }
    let (m, p) = (layout.magnitude, layout.phase);
    assert_eq!((m.plot.left, m.plot.right), (p.plot.left, p.plot.right));
    assert!(m.plot.bottom < p.plot.top, "{m:?} above {p:?}");
    assert!((m.plot.height() - p.plot.height()).abs() <= 4);
    assert_eq!(m.y.scale, aeropad_charts::AxisScale::Log10);
    // Both limits are reference lines across the magnitude panel.
    for k in [ks, kf] {
        let (_, py) = m.to_px(1.0, k);
        assert!(
            tags(&svg, "polyline").iter().any(|t| {
                let q = points(t);
                q.len() == 2 && q.iter().all(|v| (v.1 - py).abs() <= 1) && q[0].0 != q[1].0
            }),
            "no reference line at |K| = {k}"
        );
    }
    // The curves: the magnitude line goes through the first sweep point.
    let first = f.sweep.points[0];
    let (px, py) = m.to_px(first.freq_hz, first.mag * 1e-6);
    let blue = hex(Theme::LIGHT.series(0));
    assert!(polylines(&svg, &blue, "2")
        .iter()
        .flat_map(|t| points(t))
        .any(|q| (q.0 - px).abs() <= 1 && (q.1 - py).abs() <= 1));
}

#[test]
fn dynamic_stiffness_without_limits_and_odd_inputs() {
    let f = fx();
    let bare = DynStiffScene {
        k_static: None,
        k_film: None,
        ..DynStiffScene::new(&f.sweep)
    };
    let (svg, _) = render_dynamic_stiffness_svg_layout(&bare, 640, 520).expect("render");
    assert!(!texts(&svg).iter().any(|t| t.contains("static stiffness")));
    let fold = DynStiffScene {
        k_static: Some(f64::INFINITY),
        ..DynStiffScene::new(&f.sweep)
    };
    let (svg, _) = render_dynamic_stiffness_svg_layout(&fold, 640, 520).expect("fold");
    assert!(has_text(&svg, "static stiffness: infinite (fold)"));
    let nan = DynStiffScene {
        k_film: Some(f64::NAN),
        ..DynStiffScene::new(&f.sweep)
    };
    assert!(matches!(
        render_dynamic_stiffness_svg_layout(&nan, 640, 520),
        Err(ChartError::BadValue {
            field: "k_film",
            ..
        })
    ));
    let empty = DynStiffScene {
        points: &[],
        ..DynStiffScene::new(&f.sweep)
    };
    assert_eq!(
        render_dynamic_stiffness_svg_layout(&empty, 640, 520).map(|_| ()),
        Err(ChartError::NoSamples)
    );
    let mut zero = f.sweep.points.clone();
    for p in &mut zero {
        p.freq_hz = 0.0;
    }
    let zero_scene = DynStiffScene {
        points: &zero,
        ..DynStiffScene::new(&f.sweep)
    };
    assert_eq!(
        render_dynamic_stiffness_svg_layout(&zero_scene, 640, 520).map(|_| ()),
        Err(ChartError::NoSamples)
    );
    assert!(matches!(
        render_dynamic_stiffness_svg_layout(&DynStiffScene::new(&f.sweep), 120, 90),
        Err(ChartError::AreaTooSmall { .. })
    ));
    // One point, flat magnitude: drawn on a linear axis.
    let one = DynStiffScene {
        points: &f.sweep.points[..1],
        k_static: None,
        k_film: None,
        ..DynStiffScene::new(&f.sweep)
    };
    let (svg, l) = render_dynamic_stiffness_svg_layout(&one, 640, 520).expect("one point");
    assert!(finite_attributes(&svg));
    assert_eq!(l.magnitude.y.scale, aeropad_charts::AxisScale::Linear);
    // Phone size.
    let phone = DynStiffScene {
        scale: 2.0,
        ..DynStiffScene::new(&f.sweep)
    };
    let (svg, l) = render_dynamic_stiffness_svg_layout(&phone, 780, 900).expect("phone");
    assert!(l.phase.plot.height() > 150);
    assert!(texts(&svg)
        .iter()
        .any(|t| t.starts_with("static ") && t.contains("N/µm")));
}

// ------------------------------------------------------------------ schematic

fn schematic_svg(
    scene: &SchematicScene,
    w: u32,
    h: u32,
) -> (String, aeropad_charts::SchematicInfo) {
    render_schematic_svg_info(scene, w, h).unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn schematic_of_the_operating_point_shows_values_scales_and_colours() {
    let f = fx();
    let sc = SchematicScene::from_point(&f.params, &f.start).expect("scene");
    let (svg, info) = schematic_svg(&sc, 760, 460);
    let t = texts(&svg);
    let p = &f.start;
    for (name, value) in [
        ("P1", format!("{} MPa", num(p.p1 * 1e-6, 4))),
        ("P0", format!("{} MPa", num(p.p0 * 1e-6, 4))),
        ("x", format!("{} µm", num(p.x * 1e6, 2))),
        ("h", format!("{} µm", num(p.h * 1e6, 2))),
        ("Q = G1", format!("{} Nl/min", num(p.flow_nl_min, 3))),
        ("G3", format!("{} Nl/min", num(p.flow_nl_min, 3))),
    ] {
        assert!(t.contains(&name.to_string()), "no {name:?} in {t:?}");
        assert!(t.contains(&value), "no {value:?} in {t:?}");
    }
    assert!(t.contains(&format!("F = {} N", num(LOAD, 0))));
    assert!(t.contains(&"pressure (absolute) [MPa]".to_string()));
    // The exaggeration factors are printed.
    assert!(
        info.membrane_factor > 1.0 && info.gap_factor > 10.0,
        "{info:?}"
    );
    let fmt = |f: f64| {
        if f >= 10.0 || f.fract() == 0.0 {
            format!("×{f:.0}")
        } else {
            format!("×{f}")
        }
    };
    assert!(
        t.iter()
            .any(|s| s.contains(&format!("gap h {}", fmt(info.gap_factor)))),
        "{t:?}"
    );
    assert!(
        t.iter()
            .any(|s| s.contains(&format!("deflection {}", fmt(info.membrane_factor)))),
        "{t:?}"
    );
    assert!(!info.gap_clipped);
    // Pressures as colour: the chamber in P1's colour, the supply in Ps's, the film at P0.
    let frac = |v: f64| (v - f.params.pa) / (f.params.ps - f.params.pa);
    for (what, v) in [("P1", p.p1), ("Ps", f.params.ps), ("P0", p.p0)] {
        let c = hex(pressure_color(frac(v)));
        let n = tags(&svg, "polygon")
            .into_iter()
            .chain(tags(&svg, "rect"))
            .filter(|e| attr(e, "fill") == Some(c.as_str()))
            .count();
        assert!(n >= 1, "nothing drawn in {what}'s colour {c}");
    }
    assert!(finite_attributes(&svg));
}

/// The G1 arrow is the first polygon in the arrow colour; its vertical extent is its
/// thickness (it points right).
fn g1_thickness(svg: &str, dark: bool) -> i32 {
    let arrow = if dark { "#FB923C" } else { "#C2410C" };
    let g1 = tags(svg, "polygon")
        .into_iter()
        .find(|p| attr(p, "fill") == Some(arrow))
        .expect("a G1 arrow");
    let ys: Vec<i32> = points(g1).iter().map(|q| q.1).collect();
    // Shaft: the first two vertices are its top edge, the last its bottom edge.
    (ys[ys.len() - 1] - ys[0]).abs()
}

#[test]
fn schematic_arrows_scale_with_the_flow_and_samples_differ_from_steady() {
    let f = fx();
    let steady = SchematicScene {
        flow_ref: Some(2.0 * f.start.flow),
        ..SchematicScene::from_point(&f.params, &f.start).expect("scene")
    };
    let more = SchematicScene {
        g1: 2.0 * steady.g1,
        ..steady
    };
    let (a, _) = schematic_svg(&steady, 760, 460);
    let (b, _) = schematic_svg(&more, 760, 460);
    let (ta, tb) = (g1_thickness(&a, false), g1_thickness(&b, false));
    assert!(
        tb >= 2 * ta - 1 && tb <= 2 * ta + 1,
        "G1 arrow {ta} px, doubled flow {tb} px"
    );
    // A transient sample: G2 and G3 from the circuit differ from G1 while the film
    // fills, so the drawing and its readout differ from the steady one.
    let s = f.run.samples[20];
    let moving = SchematicScene::from_sample(&f.params, &s).expect("sample");
    assert!(
        (moving.g3 - moving.g1).abs() > 1e-3 * moving.g1,
        "{moving:?}"
    );
    let (c, _) = schematic_svg(&moving, 760, 460);
    assert_ne!(a, c);
    assert!(texts(&c).contains(&format!("{} µm", num(s.h * 1e6, 2))));
    assert!(texts(&c).contains(&format!("F = {} N", num(LOAD + STEP, 0))));
}

#[test]
fn schematic_at_touchdown_phone_and_dark() {
    let f = fx();
    let last = *f.heavy_run.samples.last().expect("samples");
    let td = SchematicScene::from_sample(&f.heavy, &last).expect("touchdown");
    let (svg, _) = schematic_svg(&td, 760, 460);
    assert!(has_text(&svg, "touchdown: the pad sits on the guideway"));
    // The squeezed film can exceed the supply pressure: said on the colour bar.
    if last.p0 > f.params.ps {
        assert!(has_text(&svg, "P0 > Ps"));
    }
    let sc = SchematicScene::from_point(&f.params, &f.start).expect("scene");
    let (phone, _) = schematic_svg(&SchematicScene { scale: 2.0, ..sc }, 780, 920);
    assert!(has_text(&phone, "Valve and pad (schematic)"));
    assert!(texts(&phone).iter().any(|t| t.starts_with("gap h ×")));
    // Nothing leaves the drawing.
    for t in tags(&phone, "polygon")
        .into_iter()
        .chain(tags(&phone, "polyline"))
    {
        for (x, y) in points(t) {
            assert!((0..=780).contains(&x) && (0..=920).contains(&y), "{x},{y}");
        }
    }
    let (dark, _) = schematic_svg(&SchematicScene { dark: true, ..sc }, 760, 460);
    assert!(tags(&dark, "rect")
        .iter()
        .any(|t| attr(t, "fill") == Some(hex(Theme::DARK.background).as_str())));
    assert!(g1_thickness(&dark, true) > 0);
}

#[test]
fn schematic_odd_inputs_are_errors_not_panics() {
    let f = fx();
    let sc = SchematicScene::from_point(&f.params, &f.start).expect("scene");
    let cases: [(SchematicScene, &str); 6] = [
        (SchematicScene { p1: f64::NAN, ..sc }, "p1"),
        (SchematicScene { ps: sc.pa, ..sc }, "ps"),
        (SchematicScene { h: -1e-6, ..sc }, "h"),
        (
            SchematicScene {
                flow_ref: Some(0.0),
                ..sc
            },
            "flow_ref",
        ),
        (
            SchematicScene {
                pad_length: 0.0,
                ..sc
            },
            "pad_length",
        ),
        (
            SchematicScene {
                groove_length: 1.0,
                ..sc
            },
            "groove_length",
        ),
    ];
    for (bad, field) in cases {
        match render_schematic_svg_info(&bad, 760, 460) {
            Err(ChartError::BadValue { field: got, .. }) => assert_eq!(got, field),
            other => panic!("{field}: {:?}", other.map(|r| r.1)),
        }
    }
    assert!(matches!(
        render_schematic_svg_info(&sc, 200, 150),
        Err(ChartError::AreaTooSmall { .. })
    ));
    let bad_params = Params {
        ps: 0.0,
        ..f.params
    };
    assert!(matches!(
        SchematicScene::from_point(&bad_params, &f.start),
        Err(ChartError::Model(_))
    ));
    // Extreme but allowed sizes: drawn, finite, inside the area.
    for (w, h) in [(300, 300), (1600, 300), (300, 1200), (2400, 1600)] {
        let (svg, _) = schematic_svg(&sc, w, h);
        assert!(finite_attributes(&svg), "{w}×{h}");
        for t in tags(&svg, "polygon")
            .into_iter()
            .chain(tags(&svg, "polyline"))
        {
            for (x, y) in points(t) {
                assert!(
                    (0..=w as i32).contains(&x) && (0..=h as i32).contains(&y),
                    "{w}×{h}: {x},{y}"
                );
            }
        }
    }
    // No flow at all, a huge gap, pressures outside Pa…Ps: drawn, flagged, finite.
    let odd = SchematicScene {
        g1: 0.0,
        g2: 0.0,
        g3: 0.0,
        h: 1e-3,
        p1: 2.0 * sc.ps,
        p0: 0.5 * sc.pa,
        ..sc
    };
    let (svg, info) = schematic_svg(&odd, 760, 460);
    assert!(info.gap_clipped);
    assert!(has_text(&svg, "h off scale ↑"));
    assert!(has_text(&svg, "P1 > Ps") && has_text(&svg, "P0 < Pa"));
    assert!(finite_attributes(&svg));
}

// ------------------------------------------------------------------ steady charts

fn fig11_scene(stability: Option<StabilityMarks>, operating: Option<CurvePoint>) -> Scene {
    Scene {
        series: vec![Series {
            label: "fig11".into(),
            color: 0,
            curve: fx().curve.clone(),
            primary: true,
        }],
        stability,
        operating,
        ..Scene::default()
    }
}

#[test]
fn unstable_stretches_are_overdrawn_with_the_mass_in_the_legend() {
    let f = fx();
    let heavy = Params {
        mass: 2.0,
        ..f.params
    };
    let flags = stability_along(&heavy, &f.curve).expect("flags");
    let n_unstable = flags.iter().filter(|s| !**s).count();
    assert!(n_unstable > 0 && n_unstable < flags.len(), "{n_unstable}");
    let marks = StabilityMarks {
        mass_kg: 2.0,
        series: vec![Some(flags.clone())],
        passive: None,
    };
    let scene = fig11_scene(Some(marks), None);
    let red = hex(Theme::LIGHT.unstable);
    for kind in ChartKind::ALL {
        let svg = render_svg(kind, &scene, 640, 420).expect("render");
        assert!(has_text(&svg, &legend_unstable(2.0)), "{kind:?}");
        assert_eq!(legend_unstable(2.0), "dynamically unstable at M = 2 kg");
        // Many dashes in the overlay colour (plus the legend swatch).
        let dashes = polylines(&svg, &red, "4").len();
        assert!(dashes > 10, "{kind:?}: {dashes} unstable dashes");
    }
    // All stable: no overlay, the legend entry is dimmed.
    let calm = fig11_scene(
        Some(StabilityMarks {
            mass_kg: 0.05,
            series: vec![Some(vec![true; flags.len()])],
            passive: None,
        }),
        None,
    );
    let svg = render_svg(ChartKind::Load, &calm, 640, 420).expect("calm");
    assert!(has_text(&svg, "dynamically unstable at M = 0.05 kg"));
    assert!(
        polylines(&svg, &red, "4").len() <= 3,
        "only the legend swatch"
    );
    // Wrong length or mass: typed errors.
    let short = fig11_scene(
        Some(StabilityMarks {
            mass_kg: 2.0,
            series: vec![Some(vec![true; 3])],
            passive: None,
        }),
        None,
    );
    assert!(matches!(
        render_svg(ChartKind::Load, &short, 640, 420),
        Err(ChartError::LengthMismatch { expected, got: 3, .. }) if expected == flags.len()
    ));
    let no_passive = fig11_scene(
        Some(StabilityMarks {
            mass_kg: 2.0,
            series: Vec::new(),
            passive: Some(vec![true]),
        }),
        None,
    );
    assert!(matches!(
        render_svg(ChartKind::Flow, &no_passive, 640, 420),
        Err(ChartError::LengthMismatch { .. })
    ));
    let bad_mass = fig11_scene(
        Some(StabilityMarks {
            mass_kg: f64::NAN,
            series: Vec::new(),
            passive: None,
        }),
        None,
    );
    assert!(matches!(
        render_svg(ChartKind::Load, &bad_mass, 640, 420),
        Err(ChartError::BadValue {
            field: "stability.mass_kg",
            ..
        })
    ));
}

#[test]
fn operating_point_is_a_ring_distinct_from_the_hover_marker() {
    let f = fx();
    let hover = f.curve.points[f.curve.points.len() / 3];
    let scene = Scene {
        marker: Some(hover),
        ..fig11_scene(None, Some(f.start))
    };
    let ring = hex(Theme::LIGHT.operating);
    for kind in ChartKind::ALL {
        let (svg, layout) = render_svg_layout(kind, &scene, 640, 420).expect("render");
        assert!(has_text(&svg, LEGEND_OPERATING), "{kind:?}");
        let (x, y) = chart_xy(kind, &f.start);
        let (mut px, mut py) = layout.to_px(x, y);
        // Outside the axis (k = −97 N/µm on the stiffness chart) it sits on the edge.
        let r = layout.plot;
        px = px.clamp(r.left, r.right);
        py = py.clamp(r.top, r.bottom);
        let rings: Vec<&str> = tags(&svg, "circle")
            .into_iter()
            .filter(|c| attr(c, "fill") == Some("none") && attr(c, "stroke") == Some(ring.as_str()))
            .filter(|c| int_attr(c, "r").is_some_and(|r| r >= 7))
            .collect();
        assert!(
            rings.iter().any(|c| {
                int_attr(c, "cx").is_some_and(|cx| (cx - px).abs() <= 12)
                    && int_attr(c, "cy").is_some_and(|cy| (cy - py).abs() <= 12)
            }),
            "{kind:?}: no ring near ({px}, {py}): {rings:?}"
        );
        // The hover marker is still a filled disc.
        let (hx, hy) = chart_xy(kind, &hover);
        let (hpx, hpy) = layout.to_px(hx, hy);
        let marker = hex(Theme::LIGHT.marker);
        if layout.contains(hpx, hpy) {
            assert!(tags(&svg, "circle").iter().any(|c| {
                attr(c, "fill") == Some(marker.as_str())
                    && int_attr(c, "cx").is_some_and(|cx| (cx - hpx).abs() <= 1)
            }));
        }
    }
    // Without an operating point: no ring, no legend entry.
    let svg = render_svg(ChartKind::Load, &fig11_scene(None, None), 640, 420).expect("plain");
    assert!(!has_text(&svg, LEGEND_OPERATING));
    assert!(!tags(&svg, "circle")
        .iter()
        .any(|c| attr(c, "fill") == Some("none") && int_attr(c, "r").is_some_and(|r| r >= 7)));
}
