//! The 2-D Reynolds film (docs/MODEL.md, distributed film): grid convergence, the deep-groove limit, mass
//! balance, quarter = whole pad, a 1-D closed form, and the 2-D steady curves.

use aeropad_model::circuit::Circuit;
use aeropad_model::film2d::*;
use aeropad_model::params::AIR_CONSUMPTION;
use aeropad_model::*;
use std::time::Instant;

const P1: f64 = 0.45e6;
const H: f64 = 12e-6;

fn rel(a: f64, b: f64) -> f64 {
    ((a - b) / b).abs()
}

/// Cells 0.5, 0.25, 0.125 mm; the Richardson estimate from the two finest with the
/// observed order (2 for this second-order scheme when the ratio is not usable).
#[test]
fn grid_convergence_default_cell_within_half_a_percent_of_richardson() {
    let p = Params::default();
    let s: Vec<FieldSolution> = [0.5e-3, 0.25e-3, 0.125e-3]
        .iter()
        .map(|&c| solve_field(&p, P1, H, c).expect("solve"))
        .collect();
    for (name, f) in [
        (
            "F",
            (|s: &FieldSolution| s.load) as fn(&FieldSolution) -> f64,
        ),
        ("G", |s: &FieldSolution| s.flow),
    ] {
        let (c, m, fine) = (f(&s[0]), f(&s[1]), f(&s[2]));
        let ratio = (m - c) / (fine - m);
        let order = if ratio > 1.0 { ratio.log2() } else { 2.0 };
        let rich = fine + (fine - m) / (2f64.powf(order) - 1.0);
        println!("{name}: {c} {m} {fine} → Richardson {rich} (order {order:.2})");
        assert!(rel(m, rich) < 5e-3, "{name}: default {m} vs {rich}");
        // The three grids agree to well under a percent: the scheme converges.
        assert!(rel(c, fine) < 1e-2 && rel(m, fine) < 5e-3, "{name}");
    }
}

fn deep_groove() -> Params {
    Params {
        hg: 1e-3,
        wg: 2e-3,
        ..Params::default()
    }
}

#[test]
fn deep_groove_limit_loop_at_one_pressure() {
    let p = deep_groove();
    let c = Circuit::new(&p).expect("params");
    let s = solve_field(&p, P1, H, 0.25e-3).expect("solve");
    println!("L_2d {} p2s {} p2l {}", s.l_2d, s.p2_short, s.p2_long);
    assert!(s.l_2d > 0.999 && s.l_2d <= 1.0 + 1e-12, "L_2d = {}", s.l_2d);
    assert!(rel(s.p2_short, s.p2_long) < 1e-4);
    // Eq 9 and eq 13 at the same loop pressure: the 2-D land carries the corner flow
    // eq 9 ignores, and p (not p²) is concave across the land.
    let flow_ratio = s.flow / c.g3(s.p0_mean, H);
    let load_ratio = s.load / c.load(s.p0_mean);
    println!("flow 2-D / eq 9 = {flow_ratio}, load 2-D / eq 13 = {load_ratio}");
    assert!((1.05..1.15).contains(&flow_ratio), "{flow_ratio}");
    assert!((1.02..1.08).contains(&load_ratio), "{load_ratio}");
}

#[test]
fn mass_balance_orifices_equal_edge_outflow() {
    let p = Params::default();
    let film = Film2d::new(&p, 0.25e-3, false).expect("grid");
    for h in [2e-6, 5e-6, 12e-6, 30e-6] {
        let r = film.responses(h).expect("factor");
        for p1 in [0.15e6, 0.3e6, 0.5e6] {
            let s = film.solution(p1, &r).expect("solve");
            let err = rel(s.edge_outflow, s.flow);
            assert!(err <= 1e-9, "h {h} P1 {p1}: {err:e}");
            // And the orifice law holds at the pocket pressures.
            let c = &film.c;
            let g2s = c.g2(p1, s.p2_short, h).g;
            assert!(rel(g2s, s.g2_short) < 1e-9, "{g2s} vs {}", s.g2_short);
        }
    }
}

#[test]
fn quarter_equals_whole_pad() {
    let p = Params::default();
    let q = Film2d::new(&p, 0.5e-3, false).expect("quarter");
    let f = Film2d::new(&p, 0.5e-3, true).expect("full");
    for h in [4e-6, 12e-6] {
        let sq = q.solution(P1, &q.responses(h).expect("q")).expect("q");
        let sf = f.solution(P1, &f.responses(h).expect("f")).expect("f");
        for (a, b) in [
            (sq.load, sf.load),
            (sq.flow, sf.flow),
            (sq.p2_short, sf.p2_short),
            (sq.p2_long, sf.p2_long),
            (sq.p0_mean, sf.p0_mean),
        ] {
            assert!(rel(a, b) < 1e-9, "{a} vs {b}");
        }
        // The field itself: the quarter's node (x, y) equals the whole pad's there.
        let (nxf, nyf) = sf.nodes;
        for (k, &pq) in sq.p.iter().enumerate().step_by(7) {
            let (x, y) = sq.xy(k);
            let i = ((x - sf.origin.0) / sf.cell).round() as usize;
            let j = ((y - sf.origin.1) / sf.cell).round() as usize;
            assert!(i < nxf && j < nyf);
            assert!(rel(pq, sf.p[i * nyf + j]) < 1e-9);
        }
    }
}

/// A long strip: A = 500 mm, a = 490 mm. Far from the corners and the pockets the land
/// across y is 1-D, u = p² linear from the groove to the edge, and the flux per unit
/// length is h³ (P0² − Pa²) / (24 µ R T (B − b)/2).
#[test]
fn long_strip_land_matches_the_1d_closed_form() {
    let p = Params {
        pad_a: 0.5,
        sup_a: 0.49,
        ..deep_groove()
    };
    let s = solve_field(&p, P1, H, 0.5e-3).expect("solve");
    let ny = s.nodes.1;
    let i = ((p.sup_a / 4.0) / s.cell).round() as usize;
    let jb = (p.sup_b / 2.0 / s.cell).round() as usize;
    let pa = p.pa;
    let u = |j: usize| s.p[i * ny + j].powi(2);
    let (u0, width) = (u(jb), (p.pad_b - p.sup_b) / 2.0);
    let mut worst: f64 = 0.0;
    for j in jb..ny - 1 {
        let y = j as f64 * s.cell - p.sup_b / 2.0;
        let exact = (u0 - (u0 - pa * pa) * y / width).sqrt();
        worst = worst.max(rel(s.p[i * ny + j] - pa, exact - pa));
    }
    assert_eq!(s.p[i * ny + ny - 1], pa);
    println!("worst relative error of p − Pa across the land: {worst:e}");
    assert!(worst < 1e-4, "{worst:e}");
    // Flux through the first land cell vs the closed form.
    let den = 24.0 * p.mu * p.gas_r * p.temp;
    let q_num = H.powi(3) / den * (u(jb + 1) - u(jb + 2)) / s.cell;
    let q_exact = H.powi(3) / den * (u0 - pa * pa) / width;
    assert!(rel(q_num, q_exact) < 1e-4, "{q_num} vs {q_exact}");
}

#[test]
fn bad_inputs_name_their_field() {
    let p = Params::default();
    let e = solve_field(&p, P1, H, 0.3e-3).unwrap_err();
    assert_eq!(e.field(), "cell_mm", "{e}");
    let e = solve_field(&p, P1, -1e-6, 0.25e-3).unwrap_err();
    assert_eq!(e.field(), "h");
    let e = solve_field(&Params { n: 3, ..p }, P1, H, 0.25e-3).unwrap_err();
    assert_eq!(e.field(), "n");
    let e = solve_field(&Params { sup_a: 0.1, ..p }, P1, H, 0.25e-3).unwrap_err();
    assert_eq!(e.field(), "sup_a");
}

#[test]
fn film_names_round_trip_through_serde() {
    for f in [Film::Lumped, Film::Reynolds] {
        let s = serde_json::to_string(&f).expect("json");
        assert_eq!(s, format!("\"{}\"", f.as_str()));
        assert_eq!(Film::parse(f.as_str()), Some(f));
    }
    assert_eq!(Film::default(), Film::Lumped);
}

/// The interpolated (cached) film of the curve against a fresh factorisation halfway
/// between two cached gaps.
#[test]
fn cached_film_matches_a_fresh_factorisation() {
    let p = Params::default();
    let opts = CurveOptions::default();
    let mut fc = FilmCurve::new(&p, DEFAULT_CELL, &opts).expect("setup");
    for h in [1.3e-6, 7.7e-6, 21e-6] {
        let r = fc.responses(h).expect("cached");
        let a = fc.film.solution(P1, &r).expect("a");
        let b = fc
            .film
            .solution(P1, &fc.film.responses(h).expect("f"))
            .expect("b");
        assert!(rel(a.load, b.load) < 1e-4, "{h}: {} vs {}", a.load, b.load);
        assert!(rel(a.flow, b.flow) < 1e-4, "{h}: {} vs {}", a.flow, b.flow);
    }
}

fn check_like_lumped(params: &Params, what: &str) {
    let opts = CurveOptions::default();
    let t = Instant::now();
    let two = curve_with_film(params, &opts, Film::Reynolds).expect(what);
    let dt = t.elapsed();
    let one = curve_with_film(params, &opts, Film::Lumped).expect(what);
    println!(
        "{what}: {} points in {dt:?}, folds {:?} (lumped {:?}), B {:?} C {:?}",
        two.points.len(),
        two.folds.len(),
        one.folds.len(),
        two.b.is_some(),
        two.c.is_some()
    );
    assert!(
        two.points.iter().all(|p| p.is_finite_except_fold()),
        "{what}"
    );
    assert!(
        two.points.windows(2).all(|w| w[1].p1 > w[0].p1),
        "{what}: P1 order"
    );
    let (f, l) = (two.points[0], *two.points.last().expect("points"));
    assert!(
        f.h > l.h && f.load < l.load,
        "{what}: load rises, gap falls"
    );
    assert_eq!(two.b.is_some(), one.b.is_some(), "{what}: point B");
    assert_eq!(two.c.is_some(), one.c.is_some(), "{what}: point C");
    let rank = |z: Zone| match z {
        Zone::Bypass => 0,
        Zone::Regulation => 1,
        Zone::Saturation => 2,
        Zone::Passive => 3,
    };
    assert!(two
        .points
        .windows(2)
        .all(|w| rank(w[0].zone) <= rank(w[1].zone)));
    for &i in &two.folds {
        assert!(two.points[i].stiffness.is_infinite());
    }
}

#[test]
fn reynolds_curves_are_finite_and_ordered_like_the_lumped_ones() {
    for name in presets::NAMES {
        let pre = presets::preset(name).expect("preset");
        check_like_lumped(&pre.params, name);
        if *name == "fig7" {
            for m in &pre.family {
                check_like_lumped(&m.params, &format!("{name} {}", m.label));
            }
        }
    }
}

/// The comparison table of the docs: `cargo test -p aeropad-model --release --test
/// film2d table -- --nocapture`.
#[test]
fn table_lumped_vs_reynolds_at_045_mpa() {
    let p = Params::default();
    let c = Circuit::new(&p).expect("params");
    let film = Film2d::new(&p, DEFAULT_CELL, false).expect("grid");
    println!("| h µm | F lumped N | F 2-D N | G lumped Nl/min | G 2-D Nl/min | L paper | L 2-D |");
    println!("|---|---|---|---|---|---|---|");
    let mut last = f64::INFINITY;
    for h_um in [3.0, 4.0, 5.0, 6.0, 8.0, 10.0, 12.0, 15.0, 20.0, 25.0, 30.0] {
        let h = h_um * 1e-6;
        let t = Instant::now();
        let s = film
            .solution(P1, &film.responses(h).expect("f"))
            .expect("s");
        let dt = t.elapsed();
        let l = c.pad_state(P1, h).expect("lumped");
        println!(
            "| {h_um} | {:.1} | {:.1} | {:.3} | {:.3} | {:.3} | {:.3} |  ({dt:?})",
            l.load,
            s.load,
            AIR_CONSUMPTION.from_si(&p, l.g),
            AIR_CONSUMPTION.from_si(&p, s.flow),
            s.l_paper,
            s.l_2d
        );
        assert!(s.load < last, "load falls with h");
        last = s.load;
        assert!(s.l_2d > 0.0 && s.l_2d < 1.0);
    }
}
