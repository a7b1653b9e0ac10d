//! The steady charts: unstable stretches and the operating point.

use super::*;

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
        let (x, y) = chart_xy(kind, &scene, &f.start);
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
        let (hx, hy) = chart_xy(kind, &scene, &hover);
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
