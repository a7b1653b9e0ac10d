//! Steady-state checks against closed forms, finite differences, the paper's worked
//! example (MODEL.md §4) and the paper's own time-stepping procedure (MODEL.md §5).

use aeropad_model::circuit::Circuit;
use aeropad_model::paper::{solve_curve_paper, PaperOptions};
use aeropad_model::steady::{point_on_curve, Tracer};
use aeropad_model::*;

fn curve(p: &Params) -> SteadyCurve {
    solve_curve(p, &CurveOptions::default()).expect("curve")
}

fn with_xn(xn_um: f64) -> Params {
    Params {
        xn: xn_um * 1e-6,
        ..Params::default()
    }
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// MODEL.md §4: plugging the paper's six partials into eq 24 gives 41.1 N/µm.
#[test]
fn worked_example_eq24_with_the_papers_partials_gives_41_1() {
    let p = Params::default();
    let paper = Partials {
        df_dh: -15.8e6,
        df_dp1: 6.61e-4,
        dg_dh: 1.25e-5 / 1e-6,
        dg_dp1: 3.15e-10,
        dg1_dp1: -2.42e-10,
        dg1_dx: 1.466,
        dx_dp1: p.membrane_area() / p.km,
        ..Partials::default()
    };
    let k = paper.eq24() * 1e-6;
    assert!((k - 41.1).abs() < 0.05, "eq 24 gave {k} N/µm");
}

/// MODEL.md §4: the model's own partials at h = 12 µm, P1 = 0.45 MPa, x = 30 µm are each
/// within 5 % of the paper's, and its stiffness within 2 % of 41.1 N/µm.
#[test]
fn worked_example_model_partials_match_the_paper() {
    let l = partials(&Params::default(), 0.45e6, 12e-6, 30e-6).unwrap();
    let checks = [
        ("-dF/dh [N/um]", -l.df_dh * 1e-6, 15.8),
        ("dF/dP1 [N/Pa]", l.df_dp1, 6.61e-4),
        ("dG/dh [kg/(s um)]", l.dg_dh * 1e-6, 1.25e-5),
        ("dG/dP1 [kg/(s Pa)]", l.dg_dp1, 3.15e-10),
        ("dG1/dP1 [kg/(s Pa)]", l.dg1_dp1, -2.42e-10),
        ("dG1/dx [kg/(s m)]", l.dg1_dx, 1.466),
    ];
    for (name, model, paper) in checks {
        assert!(
            rel(model, paper) < 0.05,
            "{name}: model {model:e}, paper {paper:e}"
        );
    }
    assert!(rel(l.k * 1e-6, 41.1) < 0.02, "k = {} N/µm", l.k * 1e-6);
    assert!((l.k - l.eq24()).abs() < 1e-9 * l.k);
}

/// The analytic partials agree with central differences of the pad and valve relations.
#[test]
fn partials_match_finite_differences() {
    let p = with_xn(-25.0);
    let c = Circuit::new(&p).unwrap();
    for (h, p1, x) in [
        (12e-6, 0.45e6, 30e-6),
        (5e-6, 0.5e6, 40e-6),
        (25e-6, 0.2e6, 12e-6),
    ] {
        let l = partials(&p, p1, h, x).unwrap();
        let st = |p1: f64, h: f64| c.pad_state(p1, h).unwrap();
        let (dh, dp) = (h * 1e-5, p1 * 1e-6);
        let fd_f_h = (st(p1, h + dh).load - st(p1, h - dh).load) / (2.0 * dh);
        let fd_f_p = (st(p1 + dp, h).load - st(p1 - dp, h).load) / (2.0 * dp);
        let fd_g_h = (st(p1, h + dh).g - st(p1, h - dh).g) / (2.0 * dh);
        let fd_g_p = (st(p1 + dp, h).g - st(p1 - dp, h).g) / (2.0 * dp);
        let fd_g1_p = (c.g1(p1 + dp, x).g - c.g1(p1 - dp, x).g) / (2.0 * dp);
        let fd_g1_x = (c.g1(p1, x * (1.0 + 1e-6)).g - c.g1(p1, x * (1.0 - 1e-6)).g) / (2e-6 * x);
        for (name, a, fd) in [
            ("dF/dh", l.df_dh, fd_f_h),
            ("dF/dP1", l.df_dp1, fd_f_p),
            ("dG/dh", l.dg_dh, fd_g_h),
            ("dG/dP1", l.dg_dp1, fd_g_p),
            ("dG1/dP1", l.dg1_dp1, fd_g1_p),
            ("dG1/dx", l.dg1_dx, fd_g1_x),
        ] {
            let tol = 1e-5 * fd.abs().max(1e-30) + 1e-22;
            assert!(
                (a - fd).abs() <= tol,
                "{name} at h={h}: analytic {a:e} vs fd {fd:e}"
            );
        }
    }
}

/// Mass balance G1 = n·G2 = G3 at every point, each flow evaluated forward from the
/// reported state (not from the solver's internals), to a relative 1e-9.
#[test]
fn mass_balance_holds_at_every_point() {
    let mut sets: Vec<Params> = presets::NAMES
        .iter()
        .flat_map(|n| {
            presets::preset(n)
                .unwrap()
                .family
                .into_iter()
                .map(|m| m.params)
        })
        .collect();
    sets.push(Params::default());
    for p in sets {
        let c = Circuit::new(&p).unwrap();
        for pt in &curve(&p).points {
            let b = pt.balance(&c);
            // Within 1e-9 where the stored state resolves it; at sub-µm gaps the rounding
            // of P2 alone (`b.conditioning`) is larger, and that much more is allowed.
            assert!(b.error < 1e-9 + 4.0 * b.conditioning, "{pt:?}: {b:?}");
            if pt.h >= 1e-6 {
                assert!(b.error < 1e-9, "above 1 µm the plain bound holds: {pt:?}");
            }
            let g1 = b.g1;
            assert!(rel(pt.flow, g1) < 1e-12);
            assert!(rel(c.p0_of_p2(pt.p2, pt.h), pt.p0) < 1e-12);
            assert_eq!(pt.x, c.x_of_p1(pt.p1).0, "eq 2");
        }
    }
}

/// MODEL.md §5: the fast P1 sweep and the paper's force stepping agree at equal load
/// (gap within 0.5 % or 0.02 µm) on fig7 with x_n = −30 µm.
#[test]
fn fast_and_paper_solvers_agree_on_fig7_xn_minus_30() {
    let p = with_xn(-30.0);
    let paper = solve_curve_paper(
        &p,
        &PaperOptions {
            delta_f: 40.0,
            ..PaperOptions::default()
        },
    )
    .unwrap();
    assert!(
        paper.points.len() >= 10,
        "paper gave {} points",
        paper.points.len()
    );
    let tracer = Tracer::new(&p).unwrap();
    let fast = curve(&p);
    let mut regulating = 0;
    for q in &paper.points {
        let f = point_on_curve(&tracer, &fast, q.load).unwrap();
        let dh = (f.h - q.h).abs();
        assert!(
            dh <= 0.005 * q.h || dh <= 0.02e-6,
            "at {} N: fast {} µm, paper {} µm",
            q.load,
            f.h * 1e6,
            q.h * 1e6
        );
        regulating += usize::from(q.zone == Zone::Regulation);
    }
    assert!(
        regulating >= 1,
        "the comparison must cover the regulation zone"
    );
}

/// The passive pad: load falls strictly as the gap opens, stiffness positive.
#[test]
fn passive_load_falls_monotonically_with_gap() {
    let c = solve_passive(&Params::default(), &CurveOptions::default()).unwrap();
    assert!(c.points.len() >= 400);
    for w in c.points.windows(2) {
        // Points run from large gap to small gap.
        assert!(w[1].h < w[0].h && w[1].load > w[0].load, "{:?}", w);
    }
    assert!(c
        .points
        .iter()
        .all(|p| p.stiffness > 0.0 && p.zone == Zone::Passive));
}

#[test]
fn curve_is_resolved_ordered_and_zoned() {
    let opts = CurveOptions::default();
    for xn in [0.0, -10.0, -20.0, -30.0] {
        let c = curve(&with_xn(xn));
        assert!(
            c.count_in_window(&opts) >= 400,
            "xn {xn}: {}",
            c.count_in_window(&opts)
        );
        assert!(
            c.points.windows(2).all(|w| w[1].p1 > w[0].p1),
            "ordered by P1"
        );
        // Zones in order bypass → regulation → saturation, with B and C at the changes.
        let rank = |z: Zone| z as u8;
        assert!(c
            .points
            .windows(2)
            .all(|w| rank(w[1].zone) >= rank(w[0].zone)));
        let (b, cc) = (c.b.unwrap(), c.c.unwrap());
        assert!(b <= cc);
        assert_eq!(c.points[b].zone, Zone::Regulation);
        assert!(b == 0 || c.points[b - 1].zone == Zone::Bypass);
        // C is the air-consumption peak from B on.
        let peak = c.points[b..].iter().map(|p| p.flow).fold(0.0, f64::max);
        assert_eq!(c.points[cc].flow, peak);
        // Every value finite except the stiffness exactly at flagged folds.
        for p in &c.points {
            assert_eq!(p.non_finite(), None, "{p:?}");
            assert_eq!(p.stiffness.is_finite(), !p.fold, "{p:?}");
        }
        for &i in &c.folds {
            assert!(c.points[i].fold && c.points[i].stiffness.is_infinite());
            assert!(
                c.points[i].denominator.abs()
                    < 1e-6 * c.points[i - 1].denominator.abs().max(1e-20) * 1e3
            );
        }
    }
}

/// k = −dF/dh along the curve equals the slope between neighbouring points.
#[test]
fn stiffness_is_the_slope_of_the_load_curve() {
    let c = curve(&with_xn(-30.0));
    let mut checked = 0;
    for w in c.points.windows(3) {
        let (a, m, b) = (w[0], w[1], w[2]);
        if a.zone != b.zone || m.fold || a.fold || b.fold || (b.h - a.h).abs() < 1e-12 {
            continue;
        }
        let fd = -(b.load - a.load) / (b.h - a.h);
        // Second-order accurate on a non-uniform grid only where the slope is moderate.
        if fd.abs() < 5e8 && m.stiffness.abs() < 5e8 {
            assert!(
                (fd - m.stiffness).abs() < 0.03 * m.stiffness.abs() + 2e5,
                "h {} µm: fd {fd:e} vs {:e}",
                m.h * 1e6,
                m.stiffness
            );
            checked += 1;
        }
    }
    assert!(checked > 300, "{checked}");
}

/// MODEL.md §7 fig7: regulation appears as x_n goes negative; negative stiffness at −20
/// and −30 µm; none without preload. The by-pass zone widens and the air consumption
/// falls as x_n decreases (paper §3.1).
#[test]
fn fig7_shapes() {
    let curves: Vec<_> = [0.0, -10.0, -20.0, -30.0]
        .iter()
        .map(|&x| curve(&with_xn(x)))
        .collect();
    let negative = |c: &SteadyCurve| c.points.iter().any(|p| p.stiffness < 0.0 && p.h >= 0.5e-6);
    assert!(!negative(&curves[0]), "x_n = 0 must not overcompensate");
    assert!(negative(&curves[2]) && negative(&curves[3]));
    let h_b: Vec<f64> = curves.iter().map(|c| c.points[c.b.unwrap()].h).collect();
    assert!(
        h_b.windows(2).all(|w| w[1] < w[0]),
        "B moves to smaller gaps: {h_b:?}"
    );
    let q_peak: Vec<f64> = curves.iter().map(|c| c.points[c.c.unwrap()].flow).collect();
    assert!(
        q_peak.windows(2).all(|w| w[1] < w[0]),
        "peak consumption falls: {q_peak:?}"
    );
}

/// MODEL.md §7 fig10: a stiffer membrane removes the S-bend and lowers the consumption.
#[test]
fn fig10_stiffer_membrane_removes_the_s_bend() {
    let fam = presets::preset("fig10").unwrap().family;
    let curves: Vec<_> = fam.iter().map(|m| curve(&m.params)).collect();
    assert!(!curves[0].folds.is_empty(), "k_m 1.5e5 has an S-bend");
    assert!(curves[2].folds.is_empty(), "k_m 3e5 has none");
    let q_peak: Vec<f64> = curves.iter().map(|c| c.points[c.c.unwrap()].flow).collect();
    assert!(q_peak.windows(2).all(|w| w[1] < w[0]), "{q_peak:?}");
}

/// Tuning: just below the tuned k_m the curve folds, just above it does not.
#[test]
fn tuned_km_is_where_the_s_bend_vanishes() {
    let p = with_xn(-25.0);
    let km = tune::km_for_infinite_stiffness(&p).unwrap();
    assert!(km > 1.5e5 && km < 3.5e5, "{km}");
    assert!(!curve(&Params { km: km * 0.99, ..p }).folds.is_empty());
    assert!(curve(&Params { km: km * 1.01, ..p }).folds.is_empty());
    assert!(tune::min_denominator(&Params { km, ..p }).unwrap().abs() < 1e-3);
}

#[test]
fn tuned_xn_is_where_the_s_bend_vanishes() {
    let p = Params::default();
    let xn = tune::xn_for_infinite_stiffness(&p).unwrap();
    assert!(xn < 0.0 && xn > -20e-6, "{xn}");
    assert!(curve(&Params {
        xn: xn + 0.2e-6,
        ..p
    })
    .folds
    .is_empty());
    assert!(!curve(&Params {
        xn: xn - 0.2e-6,
        ..p
    })
    .folds
    .is_empty());
}

#[test]
fn point_at_load_carries_exactly_that_load() {
    let p = presets::preset("fig11").unwrap().params;
    for load in [20.0, 120.0, 300.0] {
        let pt = point_at_load(&p, load).unwrap();
        assert!((pt.load - load).abs() < 1e-9 * load, "{load}: {}", pt.load);
    }
    let err = point_at_load(&p, 1e5).unwrap_err();
    assert!(matches!(err, SolveError::LoadOutOfRange { .. }), "{err}");
}

#[test]
fn invalid_parameters_are_typed_errors() {
    let p = Params {
        sup_a: 0.07,
        ..Params::default()
    };
    match solve_curve(&p, &CurveOptions::default()) {
        Err(SolveError::Param(e)) => assert_eq!(e.key(), "sup_a"),
        other => panic!("{other:?}"),
    }
}
