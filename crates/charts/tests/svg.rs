//! The charts rendered to SVG for real model curves (default parameters, the fig7
//! family) and for odd inputs: labels, legend, series paths, zones, markers, errors.

use aeropad_charts::{
    chart_xy, nearest, render_svg, render_svg_layout, ChartError, ChartKind, CurvePoint, Scene,
    Series, SteadyCurve, Theme, LEGEND_FOLD, LEGEND_NEGATIVE, LEGEND_PASSIVE,
};
use aeropad_model::{presets, solve_curve, solve_passive, CurveOptions, Params};
use std::sync::OnceLock;

mod common;
use common::{attr, has_fill, hex, tags, texts};

const W: u32 = 640;
const H: u32 = 420;

struct Fixtures {
    default: Scene,
    fig7: Scene,
}

fn fixtures() -> &'static Fixtures {
    static F: OnceLock<Fixtures> = OnceLock::new();
    F.get_or_init(|| {
        let opts = CurveOptions::default();
        let p = Params::default();
        let default = Scene {
            series: vec![Series {
                label: "default".into(),
                color: 0,
                curve: solve_curve(&p, &opts).expect("default curve"),
                primary: true,
            }],
            passive: Some(solve_passive(&p, &opts).expect("passive curve")),
            ..Scene::default()
        };
        let preset = presets::preset("fig7").expect("fig7 preset");
        let series = preset
            .family
            .iter()
            .enumerate()
            .map(|(i, m)| Series {
                label: m.label.clone(),
                color: i,
                curve: solve_curve(&m.params, &opts).expect("fig7 member"),
                primary: m.params == preset.params,
            })
            .collect();
        let fig7 = Scene {
            series,
            passive: Some(solve_passive(&preset.params, &opts).expect("passive curve")),
            ..Scene::default()
        };
        Fixtures { default, fig7 }
    })
}

/// Polylines (opaque) stroked in `color` with at least `min_points` vertices.
fn polylines_in(svg: &str, color: &str, min_points: usize) -> usize {
    tags(svg, "polyline")
        .into_iter()
        .filter(|t| attr(t, "stroke") == Some(color) && attr(t, "opacity") == Some("1"))
        .filter(|t| {
            attr(t, "points")
                .map(|p| p.split_whitespace().count())
                .unwrap_or(0)
                >= min_points
        })
        .count()
}

/// No attribute value is NaN or infinite.
fn finite_attributes(svg: &str) -> bool {
    !["NaN", "inf", "-inf"]
        .iter()
        .any(|bad| svg.contains(&format!("=\"{bad}")) || svg.contains(&format!("{bad},")))
}

fn svg(kind: ChartKind, scene: &Scene) -> String {
    render_svg(kind, scene, W, H).unwrap_or_else(|e| panic!("{kind:?}: {e}"))
}

#[test]
fn every_chart_has_axis_labels_with_units_and_a_title() {
    let want = [
        (ChartKind::Load, "gap h [µm]", "load capacity F [N]"),
        (ChartKind::Flow, "gap h [µm]", "air consumption Q [Nl/min]"),
        (
            ChartKind::Membrane,
            "valve pressure P1 (absolute) [MPa]",
            "membrane–nozzle distance x [µm]",
        ),
        (
            ChartKind::Stiffness,
            "gap h [µm]",
            "static stiffness k [N/µm]",
        ),
    ];
    for (kind, x, y) in want {
        let t = texts(&svg(kind, &fixtures().default));
        assert!(
            t.iter().any(|s| s == x),
            "{kind:?}: no x label {x:?} in {t:?}"
        );
        assert!(
            t.iter().any(|s| s == y),
            "{kind:?}: no y label {y:?} in {t:?}"
        );
        // Numeric tick labels on both axes (at least 3 numbers).
        let numbers = t
            .iter()
            .filter(|s| s.replace('\u{2212}', "-").parse::<f64>().is_ok())
            .count();
        assert!(numbers >= 6, "{kind:?}: only {numbers} tick labels");
        assert!(t.iter().any(|s| s.contains(" vs ")), "{kind:?}: no title");
    }
}

#[test]
fn legend_names_passive_pad_negative_stiffness_and_folds() {
    let f = fixtures();
    for kind in [ChartKind::Load, ChartKind::Flow, ChartKind::Stiffness] {
        let t = texts(&svg(kind, &f.default));
        for entry in [LEGEND_PASSIVE, LEGEND_NEGATIVE, LEGEND_FOLD, "default"] {
            assert!(
                t.iter().any(|s| s == entry),
                "{kind:?}: legend lacks {entry:?}"
            );
        }
    }
    // The passive pad has no membrane: neither its curve nor its entry on that chart.
    let membrane = svg(ChartKind::Membrane, &f.default);
    assert!(!texts(&membrane).iter().any(|s| s == LEGEND_PASSIVE));
    assert_eq!(polylines_in(&membrane, &hex(Theme::LIGHT.passive), 2), 0);
}

#[test]
fn absent_features_are_dimmed_in_the_legend() {
    // fig7 x_n = 0 µm: regulation without overcompensation, so no negative stiffness and no fold.
    let f = fixtures();
    let plain = f
        .fig7
        .series
        .iter()
        .find(|s| s.curve.folds.is_empty())
        .expect("a member without fold")
        .clone();
    assert!(plain.curve.points.iter().all(|p| p.stiffness >= 0.0));
    let scene = Scene {
        series: vec![plain],
        ..Scene::default()
    };
    let svg_plain = svg(ChartKind::Load, &scene);
    let svg_fold = svg(ChartKind::Load, &f.default);
    let fill_of = |svg: &str, label: &str| -> String {
        let i = svg.find(&format!("{label}\n</text>")).expect("legend text");
        let start = svg[..i].rfind("<text").expect("text tag");
        let tag = &svg[start..i];
        format!(
            "{}/{}",
            attr(tag, "fill").unwrap_or(""),
            attr(tag, "opacity").unwrap_or("")
        )
    };
    assert_ne!(
        fill_of(&svg_plain, LEGEND_FOLD),
        fill_of(&svg_fold, LEGEND_FOLD)
    );
    assert_ne!(
        fill_of(&svg_plain, LEGEND_NEGATIVE),
        fill_of(&svg_fold, LEGEND_NEGATIVE)
    );
    assert_eq!(
        fill_of(&svg_fold, LEGEND_FOLD),
        fill_of(&svg_fold, "default")
    );
}

#[test]
fn family_draws_one_line_per_member_and_the_passive_pad_dashed() {
    let f = fixtures();
    assert_eq!(f.fig7.series.len(), 4);
    let theme = Theme::LIGHT;
    let load = svg(ChartKind::Load, &f.fig7);
    for s in &f.fig7.series {
        // The load curve is continuous: exactly one long polyline per member.
        let n = polylines_in(&load, &hex(theme.series(s.color)), 20);
        assert_eq!(n, 1, "member {:?}: {n} long polylines", s.label);
    }
    let texts = texts(&load);
    for s in &f.fig7.series {
        assert!(texts.contains(&s.label), "legend lacks {:?}", s.label);
    }
    // Dashed: many short pieces in the passive colour.
    let dashes = polylines_in(&load, &hex(theme.passive), 2);
    assert!(dashes > 30, "{dashes} passive dashes");
    // The stiffness chart breaks the lines at the folds (and at B): more pieces there.
    let stiff = svg(ChartKind::Stiffness, &f.fig7);
    for s in &f.fig7.series {
        let n = polylines_in(&stiff, &hex(theme.series(s.color)), 3);
        let expected_min = 1 + usize::from(!s.curve.folds.is_empty());
        assert!(n >= expected_min, "member {:?}: {n} pieces", s.label);
    }
}

#[test]
fn negative_stiffness_is_highlighted_and_folds_are_marked() {
    let f = fixtures();
    let theme = Theme::LIGHT;
    let red = hex(theme.negative);
    let fold = hex(theme.fold);
    for kind in ChartKind::ALL {
        let s = svg(kind, &f.default);
        let halos = tags(&s, "polyline")
            .into_iter()
            .filter(|t| {
                attr(t, "stroke") == Some(red.as_str()) && attr(t, "stroke-width") == Some("7")
            })
            .count();
        // One highlighted stretch in the curve, one in the legend swatch.
        assert!(halos >= 2, "{kind:?}: {halos} highlights");
        let diamonds = tags(&s, "polygon")
            .into_iter()
            .filter(|t| attr(t, "fill") == Some(fold.as_str()))
            .count();
        // The default curve has one fold, plus the legend symbol.
        assert_eq!(diamonds, 2, "{kind:?}: {diamonds} fold symbols");
    }
}

#[test]
fn zones_and_b_c_are_labelled() {
    let f = fixtures();
    for kind in ChartKind::ALL {
        let t = texts(&svg(kind, &f.default));
        assert!(t.iter().any(|s| s == "B"), "{kind:?}: no B");
        assert!(t.iter().any(|s| s == "C"), "{kind:?}: no C");
    }
    // The load chart's bands are wide enough for the full zone names.
    let t = texts(&svg(ChartKind::Load, &f.default));
    for z in ["by-pass", "regulation", "saturation"] {
        assert!(t.iter().any(|s| s == z), "load chart lacks zone label {z}");
    }
    // Three translucent bands in the zone colours.
    let load = svg(ChartKind::Load, &f.default);
    let theme = Theme::LIGHT;
    for c in theme.zones {
        assert!(has_fill(&load, "rect", c), "no band in {}", hex(c));
    }
}

#[test]
fn marker_is_drawn_where_the_layout_says_when_set() {
    let f = fixtures();
    let curve = &f.default.series[0].curve;
    let m = *curve
        .points
        .iter()
        .min_by(|a, b| (a.load - 300.0).abs().total_cmp(&(b.load - 300.0).abs()))
        .expect("points");
    let with = Scene {
        marker: Some(m),
        ..f.default.clone()
    };
    let marker_fill = hex(Theme::LIGHT.marker);
    for kind in ChartKind::ALL {
        let (s, layout) = render_svg_layout(kind, &with, W, H).expect("render");
        let (x, y) = chart_xy(kind, &with, &m);
        let (px, py) = layout.to_px(x, y);
        assert!(layout.contains(px, py), "{kind:?}: marker outside the plot");
        let hit = tags(&s, "circle").into_iter().any(|t| {
            attr(t, "fill") == Some(marker_fill.as_str())
                && attr(t, "cx")
                    .and_then(|v| v.parse::<i32>().ok())
                    .is_some_and(|cx| (cx - px).abs() <= 1)
                && attr(t, "cy")
                    .and_then(|v| v.parse::<i32>().ok())
                    .is_some_and(|cy| (cy - py).abs() <= 1)
        });
        assert!(hit, "{kind:?}: no marker circle at ({px}, {py})");
        let without = svg(kind, &f.default);
        assert!(!tags(&without, "circle")
            .iter()
            .any(|t| attr(t, "fill") == Some(marker_fill.as_str())));
    }
}

#[test]
fn nearest_finds_the_point_under_the_pointer() {
    let f = fixtures();
    let curve = &f.default.series[0].curve;
    let target = curve
        .points
        .iter()
        .position(|p| p.load > 400.0)
        .expect("a point above 400 N");
    for kind in ChartKind::ALL {
        let (_, layout) = render_svg_layout(kind, &f.default, W, H).expect("render");
        let (x, y) = chart_xy(kind, &f.default, &curve.points[target]);
        let (px, py) = layout.to_px_f(x, y);
        let hit = nearest(kind, &f.default, &layout, px, py).expect("a hit");
        assert!(hit.distance_px < 1.0, "{kind:?}: {hit:?}");
        let (hx, hy) = chart_xy(kind, &f.default, &hit.point);
        let (qx, qy) = layout.to_px_f(hx, hy);
        assert!((qx - px).abs() < 1.0 && (qy - py).abs() < 1.0);
        // to_data inverts to_px.
        let (dx, _) = layout.to_data_f(px, py);
        assert!(
            (dx - x).abs() <= 1e-9 * x.abs().max(1.0),
            "{kind:?}: {dx} vs {x}"
        );
    }
}

#[test]
fn drawn_coordinates_stay_inside_the_area_and_are_numbers() {
    let f = fixtures();
    for scene in [&f.default, &f.fig7] {
        for kind in ChartKind::ALL {
            let s = svg(kind, scene);
            assert!(finite_attributes(&s), "{kind:?}: non-finite in SVG");
            for t in tags(&s, "polyline") {
                for pair in attr(t, "points").unwrap_or("").split_whitespace() {
                    let (x, y) = pair.split_once(',').expect("x,y");
                    let (x, y): (i32, i32) = (x.parse().expect("x"), y.parse().expect("y"));
                    assert!(
                        (0..=W as i32).contains(&x) && (0..=H as i32).contains(&y),
                        "{kind:?}: point {x},{y}"
                    );
                }
            }
        }
    }
}

#[test]
fn phone_size_at_scale_two_and_dark_theme_render() {
    let f = fixtures();
    let phone = Scene {
        scale: 2.0,
        ..f.fig7.clone()
    };
    let dark = Scene {
        dark: true,
        ..f.default.clone()
    };
    for kind in ChartKind::ALL {
        // 390 × 280 CSS px at devicePixelRatio 2.
        let (s, layout) = render_svg_layout(kind, &phone, 780, 560).expect("phone render");
        assert!(
            layout.plot.width() > 500 && layout.plot.height() > 200,
            "{kind:?}: {:?}",
            layout.plot
        );
        let t = texts(&s);
        assert!(
            t.iter().any(|s| s == "negative stiffness"),
            "{kind:?}: short legend label"
        );
        // Lines scale with the pixel ratio: the primary series is 4 px wide at scale 2.
        let primary = f.fig7.series.iter().find(|s| s.primary).expect("primary");
        let c = hex(Theme::LIGHT.series(primary.color));
        assert!(
            tags(&s, "polyline")
                .iter()
                .any(|t| attr(t, "stroke") == Some(c.as_str())
                    && attr(t, "stroke-width") == Some("4"))
        );
        let d = svg(kind, &dark);
        assert!(
            has_fill(&d, "rect", Theme::DARK.background),
            "{kind:?}: dark background"
        );
    }
}

fn point(h_um: f64, load: f64, k_n_per_um: f64) -> CurvePoint {
    let mut p = fixtures().default.series[0].curve.points[0];
    p.h = h_um * 1e-6;
    p.load = load;
    p.stiffness = k_n_per_um * 1e6;
    p.fold = false;
    p
}

fn scene_of(points: Vec<CurvePoint>) -> Scene {
    let curve = SteadyCurve {
        points,
        b: None,
        c: None,
        folds: Vec::new(),
        ..SteadyCurve::default()
    };
    Scene {
        series: vec![Series::new("odd", 0, curve)],
        ..Scene::default()
    }
}

#[test]
fn odd_inputs_give_typed_errors_not_panics() {
    let empty = Scene::default();
    for kind in ChartKind::ALL {
        assert_eq!(render_svg(kind, &empty, W, H), Err(ChartError::NoSeries));
        assert!(matches!(
            render_svg(kind, &scene_of(Vec::new()), W, H),
            Err(ChartError::NoData { .. })
        ));
    }
    let ok = scene_of(vec![point(10.0, 100.0, 20.0), point(5.0, 300.0, 40.0)]);
    let bad_range = Scene {
        h_range_um: (40.0, 0.0),
        ..ok.clone()
    };
    assert!(matches!(
        render_svg(ChartKind::Load, &bad_range, W, H),
        Err(ChartError::BadRange {
            axis: "h_range_um",
            ..
        })
    ));
    let bad_nan = Scene {
        h_range_um: (0.0, f64::NAN),
        ..ok.clone()
    };
    assert!(matches!(
        render_svg(ChartKind::Load, &bad_nan, W, H),
        Err(ChartError::BadRange { .. })
    ));
    let bad_scale = Scene {
        scale: 0.0,
        ..ok.clone()
    };
    assert_eq!(
        render_svg(ChartKind::Load, &bad_scale, W, H),
        Err(ChartError::BadScale(0.0))
    );
    assert!(matches!(
        render_svg(ChartKind::Load, &ok, 60, 50),
        Err(ChartError::AreaTooSmall { .. })
    ));
    assert!(matches!(
        render_svg(ChartKind::Load, &ok, 0, 0),
        Err(ChartError::AreaTooSmall { .. })
    ));
    // Every point outside the gap window.
    let far = scene_of(vec![point(100.0, 1.0, 1.0), point(120.0, 0.5, 1.0)]);
    assert!(matches!(
        render_svg(ChartKind::Load, &far, W, H),
        Err(ChartError::NoData { chart: "load", .. })
    ));
    // Only infinite stiffness: nothing finite to scale the stiffness axis by.
    let inf = scene_of(vec![
        point(10.0, 100.0, f64::INFINITY),
        point(9.0, 110.0, f64::NEG_INFINITY),
    ]);
    assert!(matches!(
        render_svg(ChartKind::Stiffness, &inf, W, H),
        Err(ChartError::NoData { .. })
    ));
    // A message names the problem.
    assert!(ChartError::BadRange {
        axis: "h_range_um",
        min: 40.0,
        max: 0.0
    }
    .to_string()
    .contains("h_range_um"));
}

#[test]
fn odd_but_drawable_inputs_render() {
    // A single point, all-equal values, huge values: drawn, with finite ticks.
    let single = scene_of(vec![point(10.0, 100.0, 20.0)]);
    let flat = scene_of(vec![point(10.0, 100.0, 0.0); 5]);
    let huge = scene_of(vec![
        point(10.0, 1e300, 1e300),
        point(5.0, 3e300, -1e300),
        point(1.0, 1e299, 5e299),
    ]);
    for scene in [&single, &flat, &huge] {
        for kind in ChartKind::ALL {
            let s = render_svg(kind, scene, W, H).unwrap_or_else(|e| panic!("{kind:?}: {e}"));
            assert!(finite_attributes(&s));
        }
    }
    let t = texts(&render_svg(ChartKind::Load, &huge, W, H).expect("huge"));
    assert!(
        t.iter().any(|s| s.contains("e300")),
        "exponent tick labels: {t:?}"
    );
    // A lone point is still visible (a dot in the series colour).
    let s = render_svg(ChartKind::Load, &single, W, H).expect("single");
    assert!(has_fill(&s, "circle", Theme::LIGHT.series(0)));
}
