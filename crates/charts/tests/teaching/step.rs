//! The step-force lab charts: units, legend, prediction, the animation clock,
//! touchdown and no-equilibrium notes, odd inputs, phone and dark.

use super::*;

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
        let before = kind.of_sample(f.params.gas_r, &f.run.samples[0]);
        let after = kind.of_point(f.params.gas_r, &f.prediction);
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
    let (svg, layout) = render_svg_layout(StepKind::Gap, &scene, 640, 360).expect("render");
    let (_, py) = layout.to_px(0.0, f.prediction.h * 1e6);
    let dash_color = hex(Theme::LIGHT.text);
    let dashes = dashes_at(&svg, &dash_color, py);
    assert!(dashes > 20, "{dashes} dashes at y = {py}");
    // Without a prediction there is no such line; the legend keeps a (dimmed) entry.
    let none = StepScene {
        prediction: Prediction::Unknown,
        ..scene.clone()
    };
    let svg2 = step_svg(StepKind::Gap, &none);
    assert!(has_text(&svg2, "static prediction"));
    let at_prediction = dashes_at(&svg2, &dash_color, py);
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
    let (full_svg, layout) = render_svg_layout(StepKind::Gap, &whole, 640, 360).expect("whole");
    let mut last_end = i32::MIN;
    for t_ms in [2.0, 12.0, 30.0] {
        let scene = StepScene {
            t_now_s: Some(t_ms * 1e-3),
            ..whole.clone()
        };
        let (svg, l2) = render_svg_layout(StepKind::Gap, &scene, 640, 360).expect("mid");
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
        assert!(
            has_fill(&svg, "polygon", Theme::LIGHT.unstable),
            "{kind:?}: no touchdown marker"
        );
    }
    // The contact line on the gap chart: a solid red horizontal line at h_c.
    let (svg, layout) = render_svg_layout(StepKind::Gap, &scene, 640, 360).expect("render");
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
    let dur = StepScene {
        duration_s: Some(-1.0),
        ..base.clone()
    };
    for (kind, scene, want) in [
        (StepKind::Gap, &nan, "t_now_s"),
        (StepKind::P1, &dur, "duration_s"),
    ] {
        let got = render_svg_layout(kind, scene, 640, 360);
        assert!(
            matches!(got, Err(ChartError::BadValue { field, .. }) if field == want),
            "{want}: {:?}",
            got.map(|_| ())
        );
    }
    let scale = StepScene {
        scale: 0.0,
        ..base.clone()
    };
    assert_eq!(
        render_svg_layout(StepKind::X, &scale, 640, 360),
        Err(ChartError::BadScale(0.0))
    );
    assert!(matches!(
        render_svg_layout(StepKind::Flow, &base, 50, 40),
        Err(ChartError::AreaTooSmall { .. })
    ));
    let empty = Transient {
        samples: Vec::new(),
        ..f.run.clone()
    };
    assert_eq!(
        render_svg_layout(StepKind::Gap, &StepScene::new(&empty), 640, 360),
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
        let (svg, layout) = render_svg_layout(kind, &phone, 780, 560).expect("phone");
        assert!(
            layout.plot.width() > 500 && layout.plot.height() > 200,
            "{kind:?}"
        );
        assert!(texts(&svg).iter().any(|t| t.starts_with("prediction: ")));
        let (svg, _) = render_svg_layout(kind, &dark, 780, 560).expect("dark");
        assert!(has_fill(&svg, "rect", Theme::DARK.background));
    }
}

/// Two-point polylines (dashes) in `color` lying on the row `py` (±1 px).
fn dashes_at(svg: &str, color: &str, py: i32) -> usize {
    tags(svg, "polyline")
        .into_iter()
        .filter(|t| attr(t, "stroke") == Some(color))
        .filter(|t| {
            let p = points(t);
            p.len() == 2 && p.iter().all(|q| (q.1 - py).abs() <= 1)
        })
        .count()
}
