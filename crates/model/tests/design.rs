//! The k_m × x_n design space — classes, flat band, map order, optimiser.

use aeropad_model::design::map::MAP_CURVE;
use aeropad_model::design::optimise::DESIGN_CURVE;
use aeropad_model::design::*;
use aeropad_model::steady::{CurvePoint, SteadyCurve, Zone};
use aeropad_model::*;

const UM: f64 = 1e-6;

fn with(km: f64, xn: f64) -> Params {
    Params {
        km,
        xn,
        ..Params::default()
    }
}

fn class_of(p: &Params) -> Classified {
    classify_traced(&solve_curve(p, &MAP_CURVE)).expect("traced or unresolved")
}

/// A hand-made curve through (load N, gap µm) points, ordered as given.
fn hand_curve(pts: &[(f64, f64)]) -> SteadyCurve {
    let points = pts
        .iter()
        .map(|&(load, h_um)| CurvePoint {
            p1: 2e5,
            p2: 1.5e5,
            p0: 1.2e5,
            h: h_um * UM,
            x: 1e-5,
            load,
            flow: 1e-5,
            stiffness: 1e7,
            k_passive: 1e7,
            k_valve: 0.0,
            denominator: 1.0,
            zone: Zone::Regulation,
            fold: false,
        })
        .collect();
    SteadyCurve {
        points,
        b: Some(0),
        c: None,
        folds: Vec::new(),
        ..SteadyCurve::default()
    }
}

#[test]
fn classes_either_side_of_the_threshold() {
    let xn = 0.0;
    let km_t = threshold_km(&Params::default(), xn).expect("a threshold at x_n = 0");
    let stiff = class_of(&with(3.0 * km_t, xn));
    assert_eq!(stiff.class, Class::Compensated, "k_m = 3 × threshold");
    assert_eq!(stiff.reason, None);
    let soft = class_of(&with(km_t / 3.0, xn));
    assert_eq!(soft.class, Class::Overcompensated, "k_m = threshold / 3");
    // Just either side of the threshold the class flips too (tune's own sign test),
    // here and at the default preload.
    for xn in [0.0, -20.0 * UM] {
        let km_t = threshold_km(&Params::default(), xn).unwrap();
        assert_eq!(class_of(&with(1.02 * km_t, xn)).class, Class::Compensated);
        assert_eq!(
            class_of(&with(0.98 * km_t, xn)).class,
            Class::Overcompensated
        );
    }
}

#[test]
fn never_leaving_bypass_is_none() {
    // A membrane far too stiff for the preload: the valve stays in by-pass.
    let stiff = class_of(&with(1e7, -20.0 * UM));
    assert_eq!(stiff.class, Class::Unregulated);
    assert_eq!(stiff.reason, Some(NoneReason::Bypass));
    // A preload so strong that the membrane never leaves x_bp at the default k_m.
    let preload = class_of(&with(1.8e5, -200.0 * UM));
    assert_eq!(preload.class, Class::Unregulated);
    assert_eq!(preload.reason, Some(NoneReason::Bypass));
    assert_eq!(Class::Unregulated.as_str(), "none");
}

#[test]
fn unresolved_curves_are_none_with_the_reason_other_errors_pass() {
    let unresolved: Result<SteadyCurve, SolveError> = Err(SolveError::Unresolved {
        what: "point B fell outside the traced range",
    });
    let c = classify_traced(&unresolved).unwrap();
    assert_eq!(c.class, Class::Unregulated);
    assert!(matches!(c.reason, Some(NoneReason::Unresolved(ref w)) if w.contains("point B")));
    let failed: Result<SteadyCurve, SolveError> =
        Err(SolveError::NoConvergence { what: "gap solve" });
    assert!(classify_traced(&failed).is_err());
}

#[test]
fn band_on_a_hand_checked_curve() {
    // Gap falls 5 µm per 100 N, then 0.2 µm over 200 N, then 3.8 µm per 100 N. With
    // δ = 0.2 µm the window [4.8, 5.0] µm holds exactly 100…300 N; moving the window up
    // gains 1/0.05 N per µm on the left but loses 1/0.001 on the right (and down: gains
    // 1/0.038, loses 1/0.001), so [100, 300] N is the widest.
    let c = hand_curve(&[
        (0.0, 10.0),
        (100.0, 5.0),
        (200.0, 4.9),
        (300.0, 4.8),
        (400.0, 1.0),
    ]);
    let b = flat_band(&c, 0.2 * UM).expect("a band");
    assert!((b.load_lo - 100.0).abs() < 1e-6, "{b:?}");
    assert!((b.load_hi - 300.0).abs() < 1e-6, "{b:?}");
    assert!((b.gaps.h_max - 5.0 * UM).abs() < 1e-15 && (b.gaps.h_min - 4.8 * UM).abs() < 1e-15);
    assert!((b.h_mid() - 4.9 * UM).abs() < 1e-15);
    // A window of 0.1 µm: the best is half the flat stretch, 100 N wide.
    let half = flat_band(&c, 0.1 * UM).unwrap();
    assert!((half.width() - 100.0).abs() < 1e-6, "{half:?}");
    // A window of 1.2 µm: 100 N of flat stretch plus 1.0 µm of the steeper side
    // (1/0.038 × 1.0 = 26.3 N), beating 1/0.05 × 1.0 = 20 N on the other side.
    let wide = flat_band(&c, 1.2 * UM).unwrap();
    assert!(
        (wide.width() - (200.0 + 100.0 / 3.8)).abs() < 1e-6,
        "{wide:?}"
    );
    assert!(flat_band(&c, 0.0).is_none() && flat_band(&c, f64::NAN).is_none());
}

#[test]
fn gap_range_is_exact_on_segments() {
    let c = hand_curve(&[(0.0, 10.0), (100.0, 5.0), (200.0, 4.9), (300.0, 4.8)]);
    let g = gap_range(&c, 50.0, 250.0).unwrap();
    assert!((g.h_max - 7.5 * UM).abs() < 1e-15 && (g.h_min - 4.85 * UM).abs() < 1e-15);
    assert!(
        gap_range(&c, 250.0, 350.0).is_none(),
        "350 N is not carried"
    );
    assert!(gap_range(&c, -1.0, 10.0).is_none());
}

#[test]
fn an_s_bend_counts_every_branch() {
    // The load turns back between 200 and 150 N: at 175 N there are three gaps
    // (5.9375, 5.25 and 4.75 µm), so the spread over 160…190 N covers all three branches.
    let c = hand_curve(&[
        (0.0, 9.0),
        (200.0, 5.5),
        (150.0, 5.0),
        (250.0, 4.0),
        (400.0, 1.0),
    ]);
    let g = gap_range(&c, 175.0, 175.0).unwrap();
    assert!((g.h_max - h_lin(0.0, 9.0, 200.0, 5.5, 175.0) * UM).abs() < 1e-15);
    assert!((g.h_min - 4.75 * UM).abs() < 1e-15, "{g:?}");
    let mid = gap_range(&c, 160.0, 190.0).unwrap();
    assert!((mid.h_max - h_lin(0.0, 9.0, 200.0, 5.5, 160.0) * UM).abs() < 1e-15);
    assert!((mid.h_min - 4.6 * UM).abs() < 1e-15, "{mid:?}");
    // Flat band: brute force over a fine grid of (F1, F2) never beats it.
    for delta in [0.3, 1.0, 2.0] {
        let b = flat_band(&c, delta * UM).unwrap();
        assert!(b.gaps.spread() <= delta * UM * (1.0 + 1e-9), "{b:?}");
        let grid: Vec<f64> = (0..=400).map(|i| i as f64).collect();
        for (a, &f1) in grid.iter().enumerate() {
            for &f2 in &grid[a + 1..] {
                if f2 - f1 > b.width() + 1e-9 {
                    let s = gap_range(&c, f1, f2).unwrap().spread();
                    assert!(s > delta * UM, "[{f1}, {f2}] fits δ = {delta} µm: {b:?}");
                }
            }
        }
    }
}

fn h_lin(f0: f64, h0: f64, f1: f64, h1: f64, f: f64) -> f64 {
    h0 + (f - f0) / (f1 - f0) * (h1 - h0)
}

#[test]
fn band_of_a_traced_curve_holds_within_delta_and_no_wider_shift_fits() {
    let p = with(2.5e5, -20.0 * UM);
    let c = solve_curve(&p, &MAP_CURVE).unwrap();
    let delta = 0.2 * UM;
    let b = flat_band(&c, delta).expect("a band");
    assert!(
        b.width() > 0.0 && b.gaps.spread() <= delta * (1.0 + 1e-9),
        "{b:?}"
    );
    // Widening the band by 0.1 % at either end breaks the window.
    let w = 1e-3 * b.width();
    let (fmin, fmax) = c.load_span();
    for (lo, hi) in [(b.load_lo - w, b.load_hi), (b.load_lo, b.load_hi + w)] {
        if lo >= fmin && hi <= fmax {
            assert!(
                gap_range(&c, lo, hi).unwrap().spread() > delta,
                "[{lo}, {hi}]"
            );
        }
    }
}

#[test]
fn coarse_to_fine_gives_every_cell_once_and_starts_small() {
    for n in [1, 2, 5, 48, 64] {
        let levels = coarse_to_fine(n);
        let mut seen = vec![0u8; n * n];
        for &(i, j) in levels.iter().flatten() {
            seen[j * n + i] += 1;
        }
        assert!(seen.iter().all(|&s| s == 1), "n = {n}");
        // After each level every stride × stride block holds its parent cell.
        assert!(
            levels[0].len() <= 16,
            "n = {n}: first level {}",
            levels[0].len()
        );
    }
    assert_eq!(
        coarse_to_fine(48)[0].len(),
        4,
        "stride 32 over 48 cells: 2 × 2"
    );
}

#[test]
fn map_spec_spans_the_slider_ranges() {
    let s = MapSpec::new(48);
    let km = params::key("km").unwrap();
    let xn = params::key("xn").unwrap();
    assert_eq!(s.km_range, (km.slider.0, km.slider.1));
    assert!((s.xn_range.0 - xn.slider.0 * UM).abs() < 1e-18);
    assert!(s.km(0) > km.slider.0 && s.km(47) < km.slider.1);
    // Log axis: the centres are equally spaced in ln k_m.
    let r1 = s.km(1) / s.km(0);
    assert!((s.km(30) / s.km(29) - r1).abs() < 1e-12);
    assert!((s.xn(1) - s.xn(0) - 50.0 * UM / 48.0).abs() < 1e-15);
}

#[test]
fn map_cells_are_pure_and_the_map_can_stop() {
    let spec = MapSpec::new(4);
    let p = Params::default();
    let a = spec.cell(&p, 1, 2).unwrap();
    let b = spec.cell(&p, 1, 2).unwrap();
    assert_eq!(a, b);
    assert_eq!((a.km, a.xn), (spec.km(1), spec.xn(2)));
    let stopped = spec.compute(&p, |done, _| done < 3).unwrap();
    assert!(stopped.is_none());
    let all = spec.compute(&p, |_, _| true).unwrap().unwrap();
    assert_eq!(all.len(), 16);
    assert_eq!(all[2 * 4 + 1], a, "row-major: x_n outer, k_m inner");
}

fn brute_force_best(p: &Params, lo: f64, hi: f64, n: usize) -> (f64, f64, f64) {
    let spec = MapSpec::new(1);
    let mut best = (0.0, 0.0, f64::INFINITY);
    for j in 0..n {
        for i in 0..n {
            let (u, v) = (i as f64 / (n - 1) as f64, j as f64 / (n - 1) as f64);
            let (km, xn) = (spec.km_at(u), spec.xn_at(v));
            let s = spread_at(p, km, xn, lo, hi, &DESIGN_CURVE);
            if s < best.2 {
                best = (km, xn, s);
            }
        }
    }
    best
}

#[test]
fn optimiser_beats_a_finer_brute_force_grid() {
    let p = Params::default();
    for (lo, hi) in [(150.0, 250.0), (50.0, 120.0), (300.0, 420.0)] {
        let req = DesignRequest {
            load_min: lo,
            load_max: hi,
            ..DesignRequest::default()
        };
        let d = design(&p, &req).expect("a design");
        let (km, xn, s) = brute_force_best(&p, lo, hi, 25);
        println!(
            "{lo}-{hi} N: optimum k_m {:.0} x_n {:.2} µm spread {:.4} µm ({} curves); \
             25×25 grid best k_m {km:.0} x_n {:.2} µm spread {:.4} µm",
            d.km,
            d.xn / UM,
            d.spread / UM,
            d.curves,
            xn / UM,
            s / UM
        );
        assert!(d.spread <= s, "{lo}-{hi} N: {} > grid {}", d.spread, s);
        assert!(d.curves <= 400, "budget: {} curves", d.curves);
    }
}

#[test]
fn reported_spread_is_recomputed_from_the_curve() {
    let p = Params::default();
    let req = DesignRequest::default();
    let d = design(&p, &req).unwrap();
    let c = solve_curve(&with(d.km, d.xn), &DESIGN_CURVE).unwrap();
    let g = gap_range(&c, req.load_min, req.load_max).unwrap();
    assert_eq!(d.spread, g.spread());
    assert_eq!(d.meets_tolerance, d.spread <= req.tol);
    // The end gaps are equilibria of that curve at the two loads.
    let lo = steady::point_at_load(&with(d.km, d.xn), req.load_min).unwrap();
    assert!((lo.h - d.h_at_min).abs() < 1e-3 * d.h_at_min);
    assert!(d.h_at_min <= g.h_max + 1e-9 && d.h_at_max >= g.h_min - 1e-9);
    let secant = (req.load_max - req.load_min) / (d.h_at_min - d.h_at_max);
    assert_eq!(d.mean_stiffness, secant);
    assert!(d.flow_at_min > 0.0 && d.flow_at_max > 0.0);
}

#[test]
fn impossible_requests_name_the_field() {
    let p = Params::default();
    let req = |load_min, load_max, tol| DesignRequest {
        load_min,
        load_max,
        tol,
    };
    let field = |r: DesignRequest| design(&p, &r).unwrap_err().field().to_string();
    assert_eq!(field(req(250.0, 150.0, 0.2e-6)), "load_min");
    assert_eq!(field(req(200.0, 200.0, 0.2e-6)), "load_min");
    assert_eq!(field(req(f64::NAN, 200.0, 0.2e-6)), "load_min");
    assert_eq!(field(req(100.0, f64::INFINITY, 0.2e-6)), "load_max");
    assert_eq!(field(req(100.0, 200.0, 0.0)), "tol");
    let e = design(&p, &req(100.0, 1e5, 0.2e-6)).unwrap_err();
    assert_eq!(e.field(), "load_max");
    assert!(e.to_string().contains("largest load"), "{e}");
}

#[test]
fn threshold_line_separates_the_classes_along_each_row() {
    let spec = MapSpec::new(6);
    let p = Params::default();
    let line = spec.threshold(&p);
    assert_eq!(line.len(), 6);
    let mut checked = 0;
    for (j, &(xn, km_t)) in line.iter().enumerate() {
        assert_eq!(xn, spec.xn(j));
        let Some(km_t) = km_t else { continue };
        for i in 0..6 {
            let c = spec.cell(&p, i, j).unwrap();
            if c.class == Class::Unregulated || (c.km / km_t - 1.0).abs() < 0.05 {
                continue;
            }
            let want = if c.km < km_t {
                Class::Overcompensated
            } else {
                Class::Compensated
            };
            assert_eq!(
                c.class, want,
                "cell ({i}, {j}): k_m {} vs threshold {km_t}",
                c.km
            );
            checked += 1;
        }
    }
    assert!(checked >= 12, "only {checked} cells checked");
}

#[test]
fn band_of_traced_curves_is_at_least_a_brute_force_scan() {
    let delta = 0.2 * UM;
    for (km, xn) in [(2.5e5, -20.0 * UM), (1.2e5, 0.0), (5e4, -40.0 * UM)] {
        let c = solve_curve(&with(km, xn), &MAP_CURVE).unwrap();
        let b = flat_band(&c, delta).expect("a band");
        assert!(b.gaps.spread() <= delta * (1.0 + 1e-9), "{b:?}");
        // For each F1 on a fine grid, the largest F2 with spread ≤ δ (the spread only
        // grows with F2, so bisect); the band is at least as wide as every such interval.
        let (fmin, fmax) = c.load_span();
        let mut brute: f64 = 0.0;
        for k in 0..=2000 {
            let f1 = fmin + (fmax - fmin) * k as f64 / 2000.0;
            let fits = |f2: f64| gap_range(&c, f1, f2).is_some_and(|g| g.spread() <= delta);
            let (mut ok, mut no) = (f1, fmax);
            if fits(fmax) {
                ok = fmax;
            } else {
                for _ in 0..50 {
                    let mid = 0.5 * (ok + no);
                    if fits(mid) {
                        ok = mid;
                    } else {
                        no = mid;
                    }
                }
            }
            brute = brute.max(ok - f1);
        }
        assert!(
            b.width() >= brute * (1.0 - 1e-9),
            "k_m {km}, x_n {xn}: band {} N < scan {brute} N",
            b.width()
        );
    }
}
