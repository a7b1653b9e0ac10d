//! The design's load range is marked on the load chart (a band
//! labelled with the range between two dashed lines at F_lo and F_hi), and only there.

use aeropad_charts::{render_svg_layout, ChartKind, Scene, Series, Theme};
use aeropad_model::{solve_curve, CurveOptions, Params};

mod common;
use common::{attr, hex, points, tags, texts};

const W: u32 = 640;
const H: u32 = 420;

fn scene(load_range: Option<(f64, f64)>) -> Scene {
    let curve = solve_curve(&Params::default(), &CurveOptions::default()).expect("curve");
    Scene {
        series: vec![Series::new("defaults", 0, curve)],
        load_range,
        ..Scene::default()
    }
}

/// Horizontal polylines in `color` whose every vertex lies within 1 px of `y`.
fn horizontal_lines_at(svg: &str, color: &str, y: i32) -> usize {
    tags(svg, "polyline")
        .into_iter()
        .filter(|t| attr(t, "stroke") == Some(color))
        .map(points)
        .filter(|p| p.len() >= 2 && p.iter().all(|q| (q.1 - y).abs() <= 1))
        .count()
}

#[test]
fn the_load_chart_marks_the_design_range_with_a_label_and_two_lines() {
    let sc = scene(Some((150.0, 250.0)));
    let (svg, layout) = render_svg_layout(ChartKind::Load, &sc, W, H).expect("render");
    let all = texts(&svg);
    assert!(
        all.iter().any(|t| t == "design 150–250 N" || t == "design"),
        "{all:?}"
    );
    let color = hex(Theme::new(false).marker);
    for f in [150.0, 250.0] {
        let (_, y) = layout.to_px(layout.x.min, f);
        assert!(
            horizontal_lines_at(&svg, &color, y) >= 1,
            "a line at F = {f} N (y = {y} px)"
        );
    }
}

#[test]
fn no_range_or_an_empty_range_marks_nothing_and_other_charts_never() {
    let (plain, _) = render_svg_layout(ChartKind::Load, &scene(None), W, H).expect("render");
    let (empty, _) =
        render_svg_layout(ChartKind::Load, &scene(Some((250.0, 150.0))), W, H).expect("render");
    assert_eq!(plain, empty, "F_lo ≥ F_hi draws no band");
    for kind in [ChartKind::Flow, ChartKind::Stiffness, ChartKind::Membrane] {
        let (with, _) =
            render_svg_layout(kind, &scene(Some((150.0, 250.0))), W, H).expect("render");
        let (without, _) = render_svg_layout(kind, &scene(None), W, H).expect("render");
        assert_eq!(with, without, "{kind:?} shows no load range");
    }
    assert!(!texts(&plain).iter().any(|t| t.starts_with("design")));
}
