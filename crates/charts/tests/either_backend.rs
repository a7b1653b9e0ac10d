//! The page draws its canvases and its SVG downloads on one backend type,
//! `EitherBackend<Canvas, SVGBackend>`, so that each chart is compiled once. That is only
//! right if the pair hands every call on unchanged: a chart drawn on
//! `EitherBackend::Right(svg)` is, byte for byte, the chart drawn on `svg` itself.

use aeropad_charts::{draw, draw_chart, ChartKind, EitherBackend, Scene, SchematicScene, Series};
use aeropad_model::{solve_curve, solve_passive, CurveOptions, Params};
use plotters::prelude::{IntoDrawingArea, SVGBackend};

const SIZE: (u32, u32) = (640, 420);

/// The SVG document of `$body` drawn on `$root`, the backend `$wrap(svg)`.
macro_rules! svg_on {
    ($wrap:expr, $root:ident => $body:expr) => {{
        let mut buf = String::new();
        {
            let $root = $wrap(SVGBackend::with_string(&mut buf, SIZE)).into_drawing_area();
            $body;
            $root.present().expect("presents");
        }
        buf
    }};
}

/// The pair the test draws on: the right side SVG, the left side some other backend.
type Pair<'a> = EitherBackend<SVGBackend<'static>, SVGBackend<'a>>;

fn default_scene(p: &Params) -> Scene {
    let opts = CurveOptions::default();
    Scene {
        series: vec![Series {
            label: "default".into(),
            color: 0,
            curve: solve_curve(p, &opts).expect("default curve"),
            primary: true,
        }],
        passive: Some(solve_passive(p, &opts).expect("passive curve")),
        ..Scene::default()
    }
}

#[test]
fn a_steady_chart_on_the_pair_is_the_chart_on_svg() {
    let scene = default_scene(&Params::default());
    for kind in ChartKind::ALL {
        let plain = svg_on!(|b| b, root => draw(&root, kind, &scene).expect("draws"));
        let paired = svg_on!(Pair::Right, root => draw(&root, kind, &scene).expect("draws"));
        assert!(plain.len() > 1000, "{kind:?}: a real drawing");
        assert_eq!(plain, paired, "{kind:?}");
    }
}

#[test]
fn the_schematic_on_the_pair_is_the_schematic_on_svg() {
    let p = Params::default();
    let curve = solve_curve(&p, &CurveOptions::default()).expect("default curve");
    let point = &curve.points[curve.points.len() / 2];
    let scene = SchematicScene::from_point(&p, point).expect("a schematic");
    let plain = svg_on!(|b| b, root => draw_chart(&root, &scene).expect("draws"));
    let paired = svg_on!(Pair::Right, root => draw_chart(&root, &scene).expect("draws"));
    assert!(plain.contains("<text"), "labels drawn");
    assert_eq!(plain, paired);
}
