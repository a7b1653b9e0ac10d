//! Numerical edge cases: results are sane or a typed error.

use aeropad_model::circuit::Circuit;
use aeropad_model::*;

fn nearest_load(c: &SteadyCurve, h: f64) -> f64 {
    c.points
        .iter()
        .min_by(|a, b| (a.h - h).abs().total_cmp(&(b.h - h).abs()))
        .map(|p| p.load)
        .unwrap()
}

/// x_n far positive: the valve is always wide open, so the curve tends to the passive
/// pad from below, with no regulation zone and no fold.
#[test]
fn xn_far_positive_tends_to_the_passive_pad() {
    let base = Params::default();
    let passive = Circuit::new(&base)
        .unwrap()
        .pad_state(base.ps, 10e-6)
        .unwrap()
        .load;
    let mut last = 0.0;
    for xn in [20.0, 50.0, 100.0, 200.0] {
        let c = solve_curve(
            &Params {
                xn: xn * 1e-6,
                ..base
            },
            &CurveOptions::default(),
        )
        .unwrap();
        assert!(c.b.is_none() && c.folds.is_empty(), "x_n {xn}");
        assert!(c.points.iter().all(|p| p.zone != Zone::Bypass));
        let f = nearest_load(&c, 10e-6);
        assert!(
            f > last && f < passive * 1.002,
            "x_n {xn}: {f} vs passive {passive}"
        );
        last = f;
    }
    assert!(
        (passive - last) / passive < 0.01,
        "x_n = 200 µm within 1 % of the passive pad"
    );
}

/// k_m at both ends of its range: a membrane that never leaves by-pass, and one so soft
/// that regulation starts at once. Both give finite curves.
#[test]
fn membrane_stiffness_huge_and_tiny() {
    let curve = |km| {
        let p = Params {
            km,
            ..Params::default()
        };
        solve_curve(&p, &CurveOptions::default()).unwrap()
    };
    let hard = curve(1e7);
    assert!(hard.b.is_none() && hard.c.is_none());
    assert!(hard
        .points
        .iter()
        .all(|p| p.zone == Zone::Bypass && p.x == 12e-6));
    let soft = curve(1e4);
    assert!(
        soft.b.is_some_and(|b| b <= 5),
        "regulates from (almost) no load: {:?}",
        soft.b
    );
    for c in [&hard, &soft] {
        assert!(c
            .points
            .iter()
            .all(|p| p.load.is_finite() && (p.stiffness.is_finite() || p.fold)));
    }
}

/// Supply just above ambient (the smallest ratio the ranges allow): a weak but sane pad.
#[test]
fn supply_just_above_ambient() {
    let p = Params {
        ps: 0.15e6,
        pa: 120e3,
        ..Params::default()
    };
    let c = solve_curve(&p, &CurveOptions::default()).unwrap();
    let (_, max) = c.load_span();
    let bound = Circuit::new(&p).unwrap().load(p.ps);
    assert!(
        max > 0.9 * bound && max <= bound,
        "{max} vs eq 13 at P0 = Ps: {bound}"
    );
    assert!(c.count_in_window(&CurveOptions::default()) >= 400);
}

/// Micro gaps: loads approaching the largest any equilibrium carries, fc·(Ps − Pa),
/// give ever smaller gaps; the bound itself is a typed error, never NaN.
#[test]
fn micro_gaps_near_the_largest_load() {
    let p = Params::default();
    let fmax = Circuit::new(&p).unwrap().load(p.ps);
    let mut last_h = f64::INFINITY;
    for frac in [0.99, 0.999, 0.9999] {
        let pt = point_at_load(&p, frac * fmax).unwrap();
        assert!(
            pt.h < last_h && pt.h > 0.0 && pt.stiffness.is_finite(),
            "{frac}: {pt:?}"
        );
        last_h = pt.h;
    }
    assert!(last_h < 1.2e-6);
    assert!(matches!(
        point_at_load(&p, fmax),
        Err(SolveError::LoadOutOfRange { .. })
    ));
    let l = partials(&p, 0.5e6, 0.1e-6, 30e-6).unwrap();
    assert!(l.k.is_finite() && l.k > 0.0, "{l:?}");
}
