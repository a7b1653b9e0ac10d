//! The design map chart, rendered to SVG.

mod common;

use aeropad_charts::map::{
    MapScene, COLORBAR_LABEL, LEGEND_CURRENT, LEGEND_OPTIMUM, LEGEND_THRESHOLD,
};
use aeropad_charts::render_chart_svg;
use aeropad_model::design::{Class, FlatBand, GapRange, MapCell, MapSpec};
use common::{attr, tags, texts};

/// A synthetic 8 × 8 map: overcompensated left of column 3, none in the top row,
/// compensated elsewhere, band growing with the column.
fn scene() -> MapScene {
    let spec = MapSpec::new(8);
    let mut s = MapScene::new(spec);
    for j in 0..8 {
        for i in 0..8 {
            let class = if j == 7 {
                Class::Unregulated
            } else if i < 3 {
                Class::Overcompensated
            } else {
                Class::Compensated
            };
            let band = (j < 7).then_some(FlatBand {
                load_lo: 100.0,
                load_hi: 100.0 + 10.0 * i as f64,
                gaps: GapRange {
                    h_min: 5e-6,
                    h_max: 5.1e-6,
                },
            });
            s.cells[j * 8 + i] = Some(MapCell {
                km: spec.km(i),
                xn: spec.xn(j),
                class,
                reason: None,
                band,
            });
        }
    }
    s.threshold = (0..8).map(|j| (spec.xn(j), Some(spec.km(3)))).collect();
    s.current = Some((spec.km(5), spec.xn(2)));
    s.optimum = Some((spec.km(6), spec.xn(4)));
    s
}

fn fill_of(tag: &str) -> Option<String> {
    attr(tag, "fill").map(str::to_string)
}

#[test]
fn map_draws_cells_legend_and_colour_bar() {
    let (svg, layout) = render_chart_svg(&scene(), 640, 480).expect("drawn");
    let t = texts(&svg);
    for label in [
        "none",
        "compensated",
        "overcompensated",
        LEGEND_THRESHOLD,
        LEGEND_CURRENT,
        LEGEND_OPTIMUM,
        COLORBAR_LABEL,
    ] {
        assert!(t.iter().any(|x| x == label), "{label} missing: {t:?}");
    }
    assert!(t.iter().any(|x| x.contains("k_m")), "{t:?}");
    // The log k_m axis: 1-2-5 ticks within the slider range 5e4…6e5 N/m.
    for tick in ["50000", "100000", "200000", "500000"] {
        assert!(t.iter().any(|x| x == tick), "{tick} missing: {t:?}");
    }
    // Each cell is a filled rect; cells of different classes differ in colour.
    let rects = tags(&svg, "rect");
    let cell_fill = |i: usize, j: usize| {
        let (l, top, _, _) = layout.cell_rect(i, j);
        rects
            .iter()
            .find(|r| {
                attr(r, "x").and_then(|v| v.parse::<f64>().ok()) == Some(l.round())
                    && attr(r, "y").and_then(|v| v.parse::<f64>().ok()) == Some(top.round())
            })
            .and_then(|r| fill_of(r))
            .unwrap_or_else(|| panic!("no rect for cell ({i}, {j})"))
    };
    let (over, comp, none) = (cell_fill(1, 2), cell_fill(5, 2), cell_fill(5, 7));
    assert!(
        over != comp && comp != none && over != none,
        "{over} {comp} {none}"
    );
    // Shaded by band: a wider band is a stronger colour than a narrower one.
    assert_ne!(cell_fill(3, 2), cell_fill(7, 2));
    // Threshold, crosshair ring and optimum diamond are drawn.
    assert!(!tags(&svg, "polyline").is_empty());
    assert!(!tags(&svg, "circle").is_empty());
    assert!(!tags(&svg, "polygon").is_empty());
}

#[test]
fn pick_maps_pixels_to_cells_and_back() {
    let (_, layout) = render_chart_svg(&scene(), 640, 480).unwrap();
    for (i, j) in [(0, 0), (3, 5), (7, 7)] {
        let (l, t, r, b) = layout.cell_rect(i, j);
        assert_eq!(layout.pick(0.5 * (l + r), 0.5 * (t + b)), Some((i, j)));
    }
    // The centre of cell (i, j) is at the pixel of its (k_m, x_n).
    let spec = layout.spec;
    let (x, y) = layout.to_px(spec.km(4), spec.xn(6));
    assert_eq!(layout.pick(x, y), Some((4, 6)));
    let p = layout.plot;
    assert_eq!(layout.pick(p.left as f64 - 2.0, p.top as f64 + 5.0), None);
    assert_eq!(
        layout.pick(p.right as f64 - 2.0, p.bottom as f64 + 3.0),
        None
    );
}

#[test]
fn missing_cells_show_their_coarse_parent() {
    let full = scene();
    let mut partial = MapScene::new(full.spec);
    for (i, j) in [(0, 0), (4, 0), (0, 4), (4, 4)] {
        partial.cells[j * 8 + i] = full.cells[j * 8 + i].clone();
    }
    assert_eq!(partial.shown(6, 5), partial.cells[4 * 8 + 4].as_ref());
    assert_eq!(partial.shown(1, 3), partial.cells[0].as_ref());
    assert_eq!(partial.done(), 4);
    assert!(render_chart_svg(&partial, 640, 480).is_ok());
    let empty = MapScene::new(full.spec);
    assert!(empty.shown(3, 3).is_none());
    assert!(
        render_chart_svg(&empty, 640, 480).is_ok(),
        "an empty map still draws its axes"
    );
}

#[test]
fn bad_scenes_are_errors() {
    let mut s = scene();
    s.cells.pop();
    assert!(render_chart_svg(&s, 640, 480).is_err());
    let mut s = scene();
    s.scale = 0.0;
    assert!(render_chart_svg(&s, 640, 480).is_err());
    assert!(render_chart_svg(&scene(), 100, 60).is_err());
}

/// Writes the map of the default parameters to `$AEROPAD_MAP_SVG` (a preview, not a
/// check): `AEROPAD_MAP_SVG=/tmp/map.svg cargo test -p aeropad-charts --test map -- --ignored`.
#[test]
#[ignore]
fn preview_default_map() {
    use aeropad_model::design::{design, threshold_km, DesignRequest};
    use aeropad_model::Params;
    let p = Params::default();
    let spec = MapSpec::new(24);
    let mut s = MapScene::new(spec);
    let cells = spec.compute(&p, |_, _| true).unwrap().unwrap();
    s.cells = cells.into_iter().map(Some).collect();
    s.threshold = (0..24)
        .map(|j| (spec.xn(j), threshold_km(&p, spec.xn(j))))
        .collect();
    s.current = Some((p.km, p.xn));
    let d = design(&p, &DesignRequest::default()).unwrap();
    s.optimum = Some((d.km, d.xn));
    let (svg, _) = render_chart_svg(&s, 720, 540).unwrap();
    if let Ok(path) = std::env::var("AEROPAD_MAP_SVG") {
        std::fs::write(path, svg).unwrap();
    }
}
