//! Values outside a chart's range are marked, never silently clamped.
//! A marker beyond the axis sits at the edge with an arrow pointing out of the plot
//! and its true value as the label; a curve beyond the axis leaves the plot (it is
//! clipped at the frame, not squashed into the range).

use aeropad_charts::{
    chart_xy, render_svg, render_svg_layout, ChartKind, CurvePoint, Layout, Scene, Series,
    SteadyCurve, Theme,
};
use aeropad_model::{point_at_load, presets, solve_curve, CurveOptions};

mod common;
use common::{attr, hex, points, tags, texts};

const W: u32 = 640;
const H: u32 = 420;

fn has_text(svg: &str, want: &str) -> bool {
    texts(svg).iter().any(|t| t == want)
}

/// Filled triangles in `color` (the edge arrows).
fn arrows(svg: &str, color: &str) -> Vec<Vec<(i32, i32)>> {
    tags(svg, "polygon")
        .into_iter()
        .filter(|t| attr(t, "fill") == Some(color))
        .map(points)
        .filter(|p| p.len() == 3)
        .collect()
}

fn fig11_at_120_n() -> (SteadyCurve, CurvePoint) {
    let params = presets::preset("fig11").expect("fig11").params;
    let curve = solve_curve(&params, &CurveOptions::default()).expect("curve");
    let start = point_at_load(&params, 120.0).expect("equilibrium at 120 N");
    (curve, start)
}

fn scene(curve: SteadyCurve, operating: Option<CurvePoint>) -> Scene {
    Scene {
        series: vec![Series::new("fig11", 0, curve)],
        operating,
        ..Scene::default()
    }
}

#[test]
fn fig11_at_120_n_stiffness_marker_is_at_the_edge_with_an_arrow_and_minus_97() {
    let (curve, op) = fig11_at_120_n();
    let k = op.stiffness * 1e-6;
    assert_eq!(k.round(), -97.0, "the fig11 operating point: k = {k} N/µm");
    let sc = scene(curve, Some(op));
    let (svg, layout) = render_svg_layout(ChartKind::Stiffness, &sc, W, H).expect("render");
    assert!(layout.y.min > k, "the axis stops above k: {:?}", layout.y);
    assert!(has_text(&svg, "\u{2212}97"), "{:?}", texts(&svg));
    // One arrow in the operating colour, its tip on the bottom edge, pointing down.
    let ring = hex(Theme::LIGHT.operating);
    let a = arrows(&svg, &ring);
    assert_eq!(a.len(), 1, "{a:?}");
    let tip = a[0][0];
    let bottom = layout.plot.bottom;
    assert!((tip.1 - bottom).abs() <= 2, "tip {tip:?}, bottom {bottom}");
    assert!(a[0][1].1 < tip.1 && a[0][2].1 < tip.1, "points down: {a:?}");
    // On the load chart the same point is in range: no arrow, no value label.
    let svg = render_svg(ChartKind::Load, &sc, W, H).expect("load");
    assert!(arrows(&svg, &ring).is_empty());
    assert!(!has_text(&svg, "\u{2212}97"));
}

#[test]
fn hover_marker_beyond_the_gap_window_points_right_with_its_gap() {
    let (curve, op) = fig11_at_120_n();
    let mut wide = op;
    wide.h = 52.4e-6;
    let sc = Scene {
        marker: Some(wide),
        ..scene(curve, None)
    };
    let (svg, layout) = render_svg_layout(ChartKind::Load, &sc, W, H).expect("render");
    assert!(has_text(&svg, "52"), "{:?}", texts(&svg));
    let a = arrows(&svg, &hex(Theme::LIGHT.marker));
    assert_eq!(a.len(), 1, "{a:?}");
    let right = layout.plot.right;
    assert!(
        (a[0][0].0 - right).abs() <= 2,
        "tip on the right edge: {a:?}"
    );
    assert!(a[0][1].0 < a[0][0].0, "points right: {a:?}");
}

/// A stiffness curve of 20…40 N/µm every 0.25 µm with one spike to 900 N/µm at
/// 17.5 µm (0.7 % of the gap axis: the robust range leaves it out).
fn spiky() -> Scene {
    let (curve, _) = fig11_at_120_n();
    let mut pts: Vec<CurvePoint> = (0..=140)
        .map(|i| {
            let mut p = curve.points[0];
            p.h = (35.0 - 0.25 * i as f64) * 1e-6;
            p.stiffness = (20.0 + 20.0 * (i as f64 / 140.0)) * 1e6;
            p.fold = false;
            p
        })
        .collect();
    pts[70].stiffness = 900e6;
    let c = SteadyCurve {
        points: pts,
        b: None,
        c: None,
        folds: Vec::new(),
        ..SteadyCurve::default()
    };
    scene(c, None)
}

fn series_paths(svg: &str) -> Vec<Vec<(i32, i32)>> {
    let color = hex(Theme::LIGHT.series(0));
    tags(svg, "polyline")
        .into_iter()
        .filter(|t| attr(t, "stroke") == Some(color.as_str()))
        .map(points)
        .filter(|p| p.len() > 2)
        .collect()
}

fn inside(layout: &Layout, (x, y): (i32, i32)) -> bool {
    let r = layout.plot;
    x >= r.left - 1 && x <= r.right + 1 && y >= r.top - 1 && y <= r.bottom + 1
}

#[test]
fn a_curve_beyond_the_axis_leaves_the_plot_at_the_edge() {
    let sc = spiky();
    let (svg, layout) = render_svg_layout(ChartKind::Stiffness, &sc, W, H).expect("render");
    // The spike does not set the axis: it is far above its top.
    assert!(layout.y.max < 200.0, "{:?}", layout.y);
    let paths = series_paths(&svg);
    assert!(!paths.is_empty());
    let all: Vec<(i32, i32)> = paths.iter().flatten().copied().collect();
    assert!(
        all.iter().all(|&p| inside(&layout, p)),
        "clipped to the frame"
    );
    // The line runs up to the top edge on both sides of the spike (not squashed:
    // its neighbours are drawn at their true values).
    let top = layout.plot.top;
    let at_top = all.iter().filter(|p| (p.1 - top).abs() <= 1).count();
    assert!(
        at_top >= 2,
        "leaves and re-enters through the top: {at_top}"
    );
    for i in [60, 69, 71, 80] {
        let (x, y) = chart_xy(ChartKind::Stiffness, &sc, &sc.series[0].curve.points[i]);
        let (px, py) = layout.to_px(x, y);
        assert!(
            all.iter()
                .any(|&(qx, qy)| (qx - px).abs() <= 1 && (qy - py).abs() <= 1),
            "point {i} at its value ({px}, {py})"
        );
    }
}
