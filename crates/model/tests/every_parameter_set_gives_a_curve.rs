//! Every valid parameter set gives a curve. Where the characteristic lies
//! outside the paper's 0.5–40 µm the curve carries its own window; where it is
//! degenerate it carries a [`CurveNote`] whose sentence says which zone the valve stays in.

use aeropad_model::circuit::Circuit;
use aeropad_model::steady::{CurveNote, GapWindow};
use aeropad_model::*;

fn with(f: impl FnOnce(&mut Params)) -> Params {
    let mut p = Params::default();
    f(&mut p);
    p.validate().expect("a valid set");
    p
}

/// The curve is finite, mass-balanced and resolved over its own window (or empty with
/// the sentence that says why).
fn check(p: &Params) -> SteadyCurve {
    let opts = CurveOptions::default();
    let curve = solve_curve(p, &opts).expect("every valid set gives a curve");
    if let Some(note) = &curve.note {
        let s = note.to_string();
        assert!(s.len() > 40 && !s.contains("NaN"), "{s}");
    }
    if curve.points.is_empty() {
        assert_eq!(curve.note, Some(CurveNote::PadNeverLifts));
        return curve;
    }
    let c = Circuit::new(p).unwrap();
    for pt in &curve.points {
        assert!(pt.is_finite_except_fold(), "{pt:?}");
        let b = pt.balance(&c);
        assert!(b.error < 1e-9 + 4.0 * b.conditioning, "{b:?}");
    }
    let w = curve.window;
    let inside = curve.points.iter().filter(|q| w.contains(q.h)).count();
    assert!(inside >= opts.min_points, "{inside} points in {w:?}");
    curve
}

#[test]
fn presets_keep_the_paper_window_and_no_note() {
    for name in ["fig7", "fig10", "fig11"] {
        let c = check(&presets::preset(name).unwrap().params);
        assert_eq!(c.window, GapWindow::default(), "{name}");
        assert_eq!(c.note, None, "{name}");
    }
}

/// Sets the sweep refused before (seed 0x5EED_AE20_0000_0001, "too few points in the
/// gap window"): the pattern of all of them is one by-pass node at almost no load, then
/// gaps above 1 mm once the valve opens, then the whole characteristic. The tracer used
/// to stop at the first unresolvable node.
fn refused_before(ps: f64, km: f64, dm: f64, dp: f64, n: u32, wg: f64, hg: f64) -> Params {
    with(|p| {
        p.ps = ps;
        p.km = km;
        p.dm = dm;
        p.dp = dp;
        p.n = n;
        p.wg = wg;
        p.hg = hg;
    })
}

#[test]
fn soft_large_membrane() {
    // k_m = 11 kN/m on a 22 mm membrane: the valve opens at a few kPa.
    let p = Params {
        ps: 242689.14749336758,
        pa: 97801.1558406908,
        gas_r: 137.48783542112315,
        temp: 293.4030223804933,
        mu: 6.724724222552542e-6,
        kt: 0.9990123256468909,
        bc: 0.1074399857247951,
        dn: 0.0009200595629737148,
        dm: 0.021943354442473136,
        s: 0.0004920816660012338,
        km: 11059.538550687783,
        xn: -6.160557309943724e-5,
        xbp: 7.703573221396833e-7,
        v1: 5.708171965926619e-7,
        pad_a: 0.06332991415887032,
        pad_b: 0.4412508366441091,
        sup_a: 0.014284945564536489,
        sup_b: 0.008108752793126615,
        n: 14,
        dp: 0.00024659710428041653,
        wg: 5.865434566980888e-5,
        hg: 0.0009628299417375871,
        mass: 0.15914433649570836,
        h_contact: 1.0216958588651572e-6,
    };
    let c = check(&p);
    assert!(
        matches!(c.note, Some(CurveNote::BypassOffCurve { .. })),
        "{:?}",
        c.note
    );
    assert!(c.points.iter().all(|q| q.zone != Zone::Bypass));
    assert!(c.note.unwrap().to_string().contains("no by-pass zone"));
    // The same kind of set on paper defaults: the softest, largest membrane allowed.
    let soft = check(&with(|p| {
        p.km = 1e4;
        p.dm = 50e-3;
    }));
    assert!(soft.points.iter().any(|q| q.zone == Zone::Regulation));
}

#[test]
fn tiny_orifices() {
    // One 0.09 mm orifice fed through a soft 5.4 mm membrane.
    let p = Params {
        ps: 968207.9495216222,
        pa: 86684.69367013942,
        gas_r: 155.71294162797474,
        temp: 221.9134463930114,
        mu: 1.2989677309072952e-5,
        kt: 0.7095592600030722,
        bc: 0.44248595438723387,
        dn: 0.0015881797749137947,
        dm: 0.00540317688223646,
        s: 0.001037299481507581,
        km: 16012.529784077857,
        xn: -1.7012678796845165e-5,
        xbp: 1.0054765011331698e-6,
        v1: 3.5310582810928526e-9,
        pad_a: 0.029998096373727245,
        pad_b: 0.06980071847107001,
        sup_a: 0.0010149518221071522,
        sup_b: 0.001794066477678289,
        n: 1,
        dp: 9.129881317185595e-5,
        wg: 4.554182814618888e-5,
        hg: 0.00038920745780778276,
        mass: 0.023556078745646466,
        h_contact: 4.4346005654715315e-6,
    };
    check(&p);
    // The smallest orifices the key table allows, on paper defaults.
    let c = check(&refused_before(
        0.525e6, 1e4, 50e-3, 0.05e-3, 1, 0.01e-3, 0.001e-3,
    ));
    assert!(!c.points.is_empty() || c.note.is_some());
}

#[test]
fn tiny_grooves() {
    // 1.4 µm deep grooves, two 0.16 mm orifices.
    let p = Params {
        ps: 1255572.9946235984,
        pa: 59474.845163487014,
        gas_r: 251.5917795465712,
        temp: 364.61708152050784,
        mu: 3.773905962957985e-5,
        kt: 0.8925608710241141,
        bc: 0.6317034418063812,
        dn: 0.00037493366310653695,
        dm: 0.012890796365942684,
        s: 1.301808093729165e-5,
        km: 32762.58457903601,
        xn: -0.0001528054852985323,
        xbp: 1.2806604572930278e-5,
        v1: 7.988689725437978e-5,
        pad_a: 0.12897495152522176,
        pad_b: 0.009125203115425373,
        sup_a: 0.006930827265168746,
        sup_b: 0.004343490782055781,
        n: 2,
        dp: 0.00016373566013356853,
        wg: 0.0009998981993614444,
        hg: 1.4234347038408185e-6,
        mass: 56.62235648739431,
        h_contact: 1.271113866948856e-7,
    };
    let c = check(&p);
    assert!(c.points.iter().any(|q| q.zone == Zone::Regulation));
    check(&refused_before(
        1.5e6, 1e4, 50e-3, 0.05e-3, 1, 0.01e-3, 0.001e-3,
    ));
}

#[test]
fn valve_that_never_regulates_is_a_fixed_restrictor() {
    // Preload so strong that the membrane would leave x_bp only above the supply.
    let p = with(|p| p.xn = -200e-6);
    let c = check(&p);
    assert!(c.points.iter().all(|q| q.zone == Zone::Bypass) && c.b.is_none());
    let note = c.note.expect("a note");
    assert_eq!(note.only_zone(), Some(Zone::Bypass));
    let s = note.to_string();
    assert!(
        s.contains("by-pass") && s.contains("fixed restrictor"),
        "{s}"
    );
}

#[test]
fn window_follows_a_characteristic_that_lies_elsewhere() {
    // Ask for 2–3 mm: no equilibrium gap is that large (the tracer stops at 1 mm).
    let opts = CurveOptions {
        h_min: 2e-3,
        h_max: 3e-3,
        ..CurveOptions::default()
    };
    let c = solve_curve(&presets::preset("fig11").unwrap().params, &opts).unwrap();
    let Some(CurveNote::WindowMoved { window, requested }) = c.note else {
        panic!("{:?}", c.note)
    };
    assert_eq!(requested, GapWindow::of(&opts));
    assert_eq!(c.window, window);
    assert!(window.h_max <= 1e-3 && window.h_min > 0.0);
    let inside = c.points.iter().filter(|q| window.contains(q.h)).count();
    assert!(inside >= opts.min_points, "{inside}");
    assert!(c.note.unwrap().to_string().contains("drawn over"));
}
