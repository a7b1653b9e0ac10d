//! The dynamic stiffness chart: both panels lined up, limits, odd inputs.

use super::*;

#[test]
fn dynamic_stiffness_chart_has_both_panels_lined_up_with_limits() {
    let f = fx();
    let scene = DynStiffScene::new(&f.sweep);
    let (svg, layout) = render_chart_svg(&scene, 640, 520).expect("render");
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
    let (svg, _) = render_chart_svg(&bare, 640, 520).expect("render");
    assert!(!texts(&svg).iter().any(|t| t.contains("static stiffness")));
    let fold = DynStiffScene {
        k_static: Some(f64::INFINITY),
        ..DynStiffScene::new(&f.sweep)
    };
    let (svg, _) = render_chart_svg(&fold, 640, 520).expect("fold");
    assert!(has_text(&svg, "static stiffness: infinite (fold)"));
    let nan = DynStiffScene {
        k_film: Some(f64::NAN),
        ..DynStiffScene::new(&f.sweep)
    };
    assert!(matches!(
        render_chart_svg(&nan, 640, 520),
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
        render_chart_svg(&empty, 640, 520).map(|_| ()),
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
        render_chart_svg(&zero_scene, 640, 520).map(|_| ()),
        Err(ChartError::NoSamples)
    );
    assert!(matches!(
        render_chart_svg(&DynStiffScene::new(&f.sweep), 120, 90),
        Err(ChartError::AreaTooSmall { .. })
    ));
    // One point, flat magnitude: drawn on a linear axis.
    let one = DynStiffScene {
        points: &f.sweep.points[..1],
        k_static: None,
        k_film: None,
        ..DynStiffScene::new(&f.sweep)
    };
    let (svg, l) = render_chart_svg(&one, 640, 520).expect("one point");
    assert!(finite_attributes(&svg));
    assert_eq!(l.magnitude.y.scale, aeropad_charts::AxisScale::Linear);
    // Phone size.
    let phone = DynStiffScene {
        scale: 2.0,
        ..DynStiffScene::new(&f.sweep)
    };
    let (svg, l) = render_chart_svg(&phone, 780, 900).expect("phone");
    assert!(l.phase.plot.height() > 150);
    assert!(texts(&svg)
        .iter()
        .any(|t| t.starts_with("static ") && t.contains("N/µm")));
}
