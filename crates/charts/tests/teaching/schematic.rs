//! The schematic: values, scales and colours, arrows that follow the flow, odd inputs.

use super::*;

fn schematic_svg(
    scene: &SchematicScene,
    w: u32,
    h: u32,
) -> (String, aeropad_charts::SchematicInfo) {
    render_chart_svg(scene, w, h).unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn schematic_of_the_operating_point_shows_values_scales_and_colours() {
    let f = fx();
    let sc = SchematicScene::from_point(&f.params, &f.start).expect("scene");
    let (svg, info) = schematic_svg(&sc, 760, 460);
    let t = texts(&svg);
    let p = &f.start;
    let nl_min = AIR_CONSUMPTION.from_si(&f.params, p.flow);
    for (name, value) in [
        ("P1", format!("{} MPa", num(p.p1 * 1e-6, 4))),
        ("P0", format!("{} MPa", num(p.p0 * 1e-6, 4))),
        ("x", format!("{} µm", num(p.x * 1e6, 2))),
        ("h", format!("{} µm", num(p.h * 1e6, 2))),
        ("Q = G1", format!("{} Nl/min", num(nl_min, 3))),
        ("G3", format!("{} Nl/min", num(nl_min, 3))),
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
    assert!(has_fill(&dark, "rect", Theme::DARK.background));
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
        match render_chart_svg(&bad, 760, 460) {
            Err(ChartError::BadValue { field: got, .. }) => assert_eq!(got, field),
            other => panic!("{field}: {:?}", other.map(|r| r.1)),
        }
    }
    assert!(matches!(
        render_chart_svg(&sc, 200, 150),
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
