//! The 2-D film's pressure map: the hover helper, the layout's pixel mapping and the
//! SVG it draws.

mod common;
use aeropad_charts::pressure::*;
use aeropad_charts::{draw_chart, render_chart_svg, ChartError};
use aeropad_model::film2d::solve_field;
use aeropad_model::Params;
use common::{attr, tags, texts};

fn map() -> PressureMap {
    let p = Params::default();
    let s = solve_field(&p, 0.45e6, 12e-6, 0.5e-3).expect("field");
    PressureMap {
        p_top_pa: Some(0.45e6),
        ..PressureMap::from_field(&s, &p)
    }
}

#[test]
fn pressure_at_nodes_midpoints_mirrors_and_outside() {
    let m = map();
    let d = m.cell_m;
    for (i, j) in [(0, 0), (45, 0), (0, 20), (30, 10), (60, 30)] {
        let want = m.p_pa[i * m.ny + j];
        let got = pressure_at(&m, i as f64 * d, j as f64 * d).expect("on pad");
        assert!((got - want).abs() <= 1e-9 * want, "({i}, {j})");
        // Mirrored quadrants read the same node.
        let mirrored = pressure_at(&m, -(i as f64) * d, -(j as f64) * d).expect("on pad");
        assert_eq!(mirrored, got);
    }
    // Bilinear: halfway between two nodes along x is their mean.
    let (a, b) = (m.p_pa[10 * m.ny + 5], m.p_pa[11 * m.ny + 5]);
    let mid = pressure_at(&m, 10.5 * d, 5.0 * d).expect("on pad");
    assert!((mid - 0.5 * (a + b)).abs() < 1e-9 * a);
    assert_eq!(pressure_at(&m, 0.031, 0.0), None);
    assert_eq!(pressure_at(&m, 0.0, -0.0151), None);
    // The edge is at ambient.
    assert_eq!(pressure_at(&m, 0.03, 0.0), Some(m.pa_pa));
}

#[test]
fn svg_has_heat_map_outlines_and_colour_bar_in_mpa() {
    let m = map();
    let (svg, layout) = render_pressure_svg(&m, 640, 360).expect("svg");
    let t = texts(&svg);
    assert!(t.iter().any(|s| s == "p [MPa]"), "{t:?}");
    for tick in ["0.20", "0.30", "0.40"] {
        assert!(t.iter().any(|s| s == tick), "tick {tick} in {t:?}");
    }
    // Four orifices outlined.
    assert_eq!(tags(&svg, "circle").len(), 4);
    // The heat map: many blocks, in more than a few colours.
    let rects = tags(&svg, "rect");
    assert!(rects.len() > 1000, "{} rects", rects.len());
    let mut fills: Vec<&str> = rects.iter().filter_map(|r| attr(r, "fill")).collect();
    fills.sort_unstable();
    fills.dedup();
    assert!(fills.len() > 20, "{} colours", fills.len());
    // The pad keeps its 2:1 aspect, and the layout maps its centre to (0, 0).
    let (l, top, r, b) = layout.pad_px;
    assert!(((r - l) / (b - top) - 2.0).abs() < 1e-9);
    let (x, y) = layout
        .to_xy(0.5 * (l + r), 0.5 * (top + b))
        .expect("centre");
    assert!(x.abs() < 1e-12 && y.abs() < 1e-12);
    let (x, y) = layout.to_xy(r, top).expect("corner");
    assert!((x - 0.03).abs() < 1e-12 && (y - 0.015).abs() < 1e-12);
    assert_eq!(layout.to_xy(l - 1.0, top), None);
}

#[test]
fn bad_maps_are_refused_with_the_field_named() {
    let mut m = map();
    m.p_pa.pop();
    assert!(matches!(
        render_pressure_svg(&m, 640, 360),
        Err(ChartError::GridShape { .. })
    ));
    let mut m = map();
    m.p_pa[3] = f64::NAN;
    assert!(matches!(
        render_pressure_svg(&m, 640, 360),
        Err(ChartError::BadValue { field: "p_pa", value, .. }) if value.is_nan()
    ));
    assert_eq!(pressure_at(&m, 0.0, 0.0), None);
    assert!(matches!(
        render_pressure_svg(&map(), 100, 60),
        Err(ChartError::AreaTooSmall { .. })
    ));
    let m = PressureMap {
        scale: 20.0,
        ..map()
    };
    assert_eq!(
        render_pressure_svg(&m, 640, 360).unwrap_err(),
        ChartError::BadScale(20.0)
    );
}

#[test]
fn the_pressure_map_is_a_chart_like_the_others() {
    let m = map();
    let (own, own_layout) = render_pressure_svg(&m, 640, 360).expect("svg");
    let (chart, chart_layout) = render_chart_svg(&m, 640, 360).expect("svg");
    assert_eq!(own, chart);
    assert_eq!(own_layout, chart_layout);
    // The same drawing on any backend: a canvas-sized SVG through draw_chart.
    let mut buf = String::new();
    {
        use plotters::prelude::*;
        let root = SVGBackend::with_string(&mut buf, (640, 360)).into_drawing_area();
        assert_eq!(draw_chart(&root, &m).expect("drawn"), own_layout);
    }
    assert_eq!(buf, own);
}

#[test]
fn ticks_are_round_and_inside() {
    let t = ticks_mpa(0.101325, 0.45);
    assert_eq!(t, vec![0.2, 0.3, 0.4]);
    assert!(ticks_mpa(0.1, 0.11).len() >= 2);
}
