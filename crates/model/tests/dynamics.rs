//! Dynamics of the valve-fed pad (MODEL.md §6): step transients, linear stability and
//! critical mass, stability along the curve, and the dynamic stiffness. Each test is
//! named after the claim it checks.

use aeropad_model::circuit::Circuit;
use aeropad_model::dynamics::{
    critical_mass, dynamic_stiffness, dynamic_stiffness_at, eigenvalues_at, film_stiffness,
    jacobian, jacobian_numeric, simulate, simulate_euler, stability_along, stability_at,
    step_response, CriticalMass, DynStiffConfig, DynamicsError, MassScan, Method, Outcome,
    Transient, TransientConfig,
};
use aeropad_model::ode::{rates, State};
use aeropad_model::presets::preset;
use aeropad_model::steady::{
    point_at_load, solve_curve, solve_passive, CurveOptions, CurvePoint, Zone,
};
use aeropad_model::Params;

fn fig11(mass: f64) -> Params {
    Params {
        mass,
        ..preset("fig11").expect("fig11 exists").params
    }
}

/// How many equilibria of the traced curve carry `load` (1 = the final state is unique).
fn equilibria_at(params: &Params, load: f64) -> usize {
    let c = solve_curve(params, &CurveOptions::default()).expect("curve");
    c.points
        .windows(2)
        .filter(|w| (w[0].load - load) * (w[1].load - load) <= 0.0)
        .count()
}

fn assert_finite(run: &Transient) {
    for s in &run.samples {
        for v in [
            s.t, s.h, s.v, s.p1, s.p0, s.p2, s.x, s.flow, s.load, s.f_ext,
        ] {
            assert!(v.is_finite(), "non-finite sample {s:?}");
        }
    }
}

#[test]
fn step_settles_at_the_static_solution_for_the_final_load() {
    // Default parameters: bypass → bypass, and regulation → saturation.
    for (load, step) in [(100.0, 50.0), (250.0, 50.0)] {
        let p = Params::default();
        assert_eq!(
            equilibria_at(&p, load + step),
            1,
            "final load {} must have one equilibrium",
            load + step
        );
        let (start, run) =
            step_response(&p, load, step, &TransientConfig::default()).expect("runs");
        let target = point_at_load(&p, load + step).expect("static point");
        assert_eq!(
            run.outcome,
            Outcome::Settled,
            "{load} + {step}: {:?}",
            run.stats
        );
        let end = run.samples.last().expect("samples");
        let rel = (end.h - target.h).abs() / target.h;
        assert!(
            rel < 1e-3,
            "{load} + {step} N: gap {} vs static {} (rel {rel:.2e})",
            end.h,
            target.h
        );
        // The pressures settle too, and the gap really moved (a test that cannot pass idle).
        assert!(
            (end.p1 - target.p1).abs() < 1e-3 * target.p1
                && (end.p0 - target.p0).abs() < 1e-3 * target.p0
        );
        assert!(
            (start.h - target.h).abs() > 0.2e-6,
            "the step must move the pad"
        );
        assert_eq!(run.samples.len(), TransientConfig::default().samples);
        assert_finite(&run);
    }
}

/// MODEL.md §6's teaching case. On `fig11` 120 N lies in the regulation zone past B and
/// before the fold (≈128 N), where the static stiffness is negative (−97 N/µm in this
/// model): removing 20 N first lifts the pad (the film alone is a positive spring), then
/// the valve closes and the pad settles lower. Linear stability at M = 0.5 kg says stable.
#[test]
fn fig11_negative_stiffness_point_first_lifts_then_settles_lower() {
    let p = fig11(0.5);
    let (start, run) = step_response(&p, 120.0, -20.0, &TransientConfig::default()).expect("runs");
    assert_eq!(start.zone, Zone::Regulation);
    assert!(
        start.stiffness < 0.0,
        "static stiffness at 120 N: {} N/m",
        start.stiffness
    );
    let st = stability_at(&p, &start, &MassScan::default()).expect("stability");
    assert!(st.stable, "eigenvalues {:?}", st.eigenvalues);
    assert_eq!(run.outcome, Outcome::Settled);
    let h0 = start.h;
    let (i_max, top) = run
        .samples
        .iter()
        .enumerate()
        .max_by(|a, b| a.1.h.total_cmp(&b.1.h))
        .expect("samples");
    let end = run.samples.last().expect("samples");
    assert!(
        top.h > h0 + 1e-6,
        "first lift: peak {} vs start {h0}",
        top.h
    );
    assert!(
        top.t < 0.01 && i_max > 0,
        "the lift comes first (peak at {} s)",
        top.t
    );
    assert!(end.h < h0 - 0.2e-6, "settles lower: {} vs {h0}", end.h);
    let target = point_at_load(&p, 100.0).expect("static point");
    assert!(
        (end.h - target.h).abs() < 1e-3 * target.h,
        "{} vs static {}",
        end.h,
        target.h
    );
    assert_finite(&run);
}

/// The adaptive solution is the limit of the paper's explicit Euler: at Δt = 1e-7 s the
/// gaps agree within 0.1 % at 10 sample times, and the difference is Euler's O(Δt) error
/// (it about halves from Δt = 2e-7 s to 1e-7 s).
#[test]
fn adaptive_run_and_fixed_step_euler_agree() {
    let p = fig11(0.5);
    let start = point_at_load(&p, 120.0).expect("start");
    let y0 = State::at_rest(&start);
    let cfg = TransientConfig {
        duration: 0.05,
        samples: 11,
        ..TransientConfig::default()
    };
    let adaptive = simulate(&p, &y0, 100.0, &cfg).expect("adaptive");
    let max_diff = |dt: f64| {
        let e = simulate_euler(&p, &y0, 100.0, dt, &cfg).expect("euler");
        assert_eq!(e.samples.len(), 11);
        e.samples
            .iter()
            .zip(&adaptive.samples)
            .map(|(a, b)| {
                assert!((a.t - b.t).abs() < 1e-15);
                (a.h - b.h).abs() / b.h
            })
            .fold(0.0, f64::max)
    };
    let d1 = max_diff(1e-7);
    assert!(d1 < 1e-3, "Euler 1e-7 s vs adaptive: {d1:.3e}");
    let d2 = max_diff(2e-7);
    let ratio = d2 / d1;
    assert!(
        (1.7..2.3).contains(&ratio),
        "first-order convergence: {d2:.3e} / {d1:.3e} = {ratio}"
    );
    // And the pad really moves over these samples (≈ 1 µm).
    let span = adaptive.samples.iter().map(|s| s.h).fold(0.0, f64::max)
        - adaptive
            .samples
            .iter()
            .map(|s| s.h)
            .fold(f64::INFINITY, f64::min);
    assert!(span > 1e-6, "{span}");
}

#[test]
fn rosenbrock_and_dormand_prince_agree() {
    let p = fig11(0.5);
    let start = point_at_load(&p, 120.0).expect("start");
    let y0 = State::at_rest(&start);
    let run = |method| {
        let cfg = TransientConfig {
            method,
            duration: 0.05,
            samples: 101,
            rtol: 1e-8,
            atol: State {
                p1: 1e-3,
                p0: 1e-3,
                h: 1e-13,
                v: 1e-11,
            },
            ..TransientConfig::default()
        };
        simulate(&p, &y0, 100.0, &cfg).expect("runs")
    };
    let (a, b) = (run(Method::Rosenbrock), run(Method::DormandPrince));
    for (x, y) in a.samples.iter().zip(&b.samples) {
        for (name, u, v) in [("h", x.h, y.h), ("p1", x.p1, y.p1)] {
            assert!((u - v).abs() < 1e-6 * v, "{name} at t {}: {u} vs {v}", x.t);
        }
    }
}

#[test]
fn touchdown_is_reported_as_an_outcome() {
    // 120 N + 600 N exceeds the pad's largest load (≈ 560 N): no equilibrium, contact.
    let p = fig11(0.5);
    let cfg = TransientConfig {
        duration: 1e-3,
        samples: 101,
        ..TransientConfig::default()
    };
    let (_, run) = step_response(&p, 120.0, 600.0, &cfg).expect("touchdown is not an error");
    let Outcome::Touchdown { t } = run.outcome else {
        panic!("expected touchdown, got {:?}", run.outcome);
    };
    assert!(t > 0.0 && t < 1e-3, "{t}");
    let last = run.samples.last().expect("samples");
    assert_eq!(last.t, t, "the last row is the contact");
    assert_eq!(last.h, p.h_contact);
    assert!(last.v < 0.0, "falling at contact");
    assert_eq!(run.last.h, p.h_contact);
    // Rows before the contact are the uniform grid, all above the contact height.
    let dt = cfg.duration / (cfg.samples - 1) as f64;
    for (i, s) in run.samples[..run.samples.len() - 1].iter().enumerate() {
        assert!((s.t - i as f64 * dt).abs() < 1e-15 && s.h > p.h_contact);
    }
    assert!(run.samples.len() > 5 && run.samples.len() < cfg.samples);
    assert_finite(&run);
    // The fixed-step baseline sees the same contact time.
    let y0 = State::at_rest(&point_at_load(&p, 120.0).expect("start"));
    let e = simulate_euler(&p, &y0, 720.0, 1e-8, &cfg).expect("euler");
    match e.outcome {
        Outcome::Touchdown { t: te } => assert!((te - t).abs() < 1e-3 * t, "{te} vs {t}"),
        o => panic!("euler: {o:?}"),
    }
}

/// Removing all the load (or pulling) lets the pad fly off: the run stops where the gap
/// passes `lift_off_gap` (1 mm), with the same conventions as touchdown.
#[test]
fn lift_off_is_reported_as_an_outcome() {
    let p = fig11(0.5);
    for (step, method) in [
        (-120.0, Method::Rosenbrock),
        (-150.0, Method::DormandPrince),
    ] {
        let cfg = TransientConfig {
            method,
            ..TransientConfig::default()
        };
        let (_, run) = step_response(&p, 120.0, step, &cfg).expect("lift-off is not an error");
        let Outcome::LiftOff { t } = run.outcome else {
            panic!("step {step}: expected lift-off, got {:?}", run.outcome);
        };
        let last = run.samples.last().expect("samples");
        assert!(
            t > 0.0 && last.t == t && last.h == cfg.lift_off_gap && last.v > 0.0,
            "{last:?}"
        );
        assert!(run.samples[..run.samples.len() - 1]
            .iter()
            .all(|s| s.h < cfg.lift_off_gap));
        assert_finite(&run);
    }
}

/// A start already at the contact height is a touchdown at t = 0, never NaN.
#[test]
fn touchdown_at_the_start_is_immediate() {
    let p = fig11(0.5);
    let start = point_at_load(&p, 120.0).expect("start");
    let mut y0 = State::at_rest(&start);
    y0.h = p.h_contact;
    let run = simulate(&p, &y0, 120.0, &TransientConfig::default()).expect("runs");
    assert_eq!(run.outcome, Outcome::Touchdown { t: 0.0 });
    assert_eq!(run.samples.len(), 1);
    assert_finite(&run);
}

fn max_rel_mismatch(a: &[[f64; 4]; 4], b: &[[f64; 4]; 4]) -> f64 {
    let mut worst: f64 = 0.0;
    for r in 0..4 {
        // Compare each entry with the row's largest entry scaled to state units.
        let scale = [1e5, 1e5, 1e-5, 1e-3];
        let row_max = (0..4)
            .map(|k| (b[r][k] * scale[k]).abs())
            .fold(0.0, f64::max);
        for k in 0..4 {
            worst = worst.max(((a[r][k] - b[r][k]) * scale[k]).abs() / row_max);
        }
    }
    worst
}

#[test]
fn analytic_jacobian_matches_central_differences() {
    let mut states: Vec<(Params, State)> = Vec::new();
    for (p, load) in [
        (fig11(0.5), 120.0),
        (fig11(0.5), 20.0),
        (Params::default(), 300.0),
        (Params::default(), 210.0),
    ] {
        states.push((p, State::at_rest(&point_at_load(&p, load).expect("point"))));
    }
    // Off equilibrium and moving (the squeeze term), as in a transient.
    let (p, mut s) = states[0];
    s.v = -2e-3;
    s.h *= 0.9;
    s.p0 *= 1.05;
    states.push((p, s));
    for (p, s) in &states {
        let c = Circuit::new(p).expect("valid");
        let a = jacobian(&c, s);
        let n = jacobian_numeric(&c, s, 1e-6);
        let m = max_rel_mismatch(&a, &n);
        assert!(m < 1e-6, "state {s:?}: mismatch {m:.2e}\n{a:?}\n{n:?}");
    }
}

#[test]
fn jacobian_predicts_a_directional_change_of_the_rates() {
    let p = Params::default();
    let c = Circuit::new(&p).expect("valid");
    let s = State::at_rest(&point_at_load(&p, 250.0).expect("point"));
    let j = jacobian(&c, &s);
    let dir = [300.0, -200.0, 5e-9, 1e-4];
    let eps = 1e-3;
    let shift = |k: f64| State {
        p1: s.p1 + k * dir[0],
        p0: s.p0 + k * dir[1],
        h: s.h + k * dir[2],
        v: s.v + k * dir[3],
    };
    let (rp, rm) = (
        rates(&c, &shift(eps), 250.0),
        rates(&c, &shift(-eps), 250.0),
    );
    let fd = [
        rp.dp1 - rm.dp1,
        rp.dp0 - rm.dp0,
        rp.dh - rm.dh,
        rp.dv - rm.dv,
    ]
    .map(|d| d / (2.0 * eps));
    for r in 0..4 {
        let lin: f64 = (0..4).map(|k| j[r][k] * dir[k]).sum();
        assert!(
            (lin - fd[r]).abs() <= 1e-5 * fd[r].abs().max(1e-12),
            "row {r}: {lin} vs {}",
            fd[r]
        );
    }
}

/// The pad fed straight from Ps (P1 ≡ Ps, the 3-state system) has no valve lag: every
/// equilibrium of its curve is stable for every mass from 0.1 to 50 kg.
#[test]
fn passive_pad_is_stable_for_every_mass_from_0_1_to_50_kg() {
    for base in [Params::default(), fig11(0.5)] {
        let curve = solve_passive(&base, &CurveOptions::default()).expect("passive curve");
        for i in 0..=12 {
            let mass = 0.1 * (500.0f64).powf(i as f64 / 12.0);
            let p = Params { mass, ..base };
            let flags = stability_along(&p, &curve).expect("stability");
            assert_eq!(flags.len(), curve.points.len());
            assert!(
                flags.iter().all(|s| *s),
                "mass {mass} kg: unstable passive point"
            );
        }
        // Three eigenvalues, all in the left half plane, and no critical mass.
        let mid = curve.points[curve.points.len() / 2];
        assert_eq!(mid.zone, Zone::Passive);
        let w = eigenvalues_at(&base, &mid).expect("eigenvalues");
        assert_eq!(w.len(), 3);
        assert!(matches!(
            critical_mass(&base, &mid, &MassScan::default()).expect("scan"),
            CriticalMass::StableForAll { .. }
        ));
    }
}

#[test]
fn heavy_mass_on_fig11_is_unstable_and_the_critical_mass_lies_between() {
    let light = fig11(0.5);
    let heavy = fig11(5.0);
    let point = point_at_load(&light, 120.0).expect("point");
    let scan = MassScan::default();
    let st_light = stability_at(&light, &point, &scan).expect("stability");
    let st_heavy = stability_at(&heavy, &point, &scan).expect("stability");
    assert!(
        st_light.stable && !st_heavy.stable,
        "{:?} / {:?}",
        st_light.eigenvalues,
        st_heavy.eigenvalues
    );
    let CriticalMass::Crossing {
        mass_kg,
        frequency_hz,
        stable_below,
    } = st_light.critical_mass
    else {
        panic!("expected a crossing: {:?}", st_light.critical_mass);
    };
    assert!(
        stable_below && mass_kg > 0.5 && mass_kg < 5.0,
        "critical mass {mass_kg}"
    );
    assert!(frequency_hz > 10.0, "{frequency_hz} Hz");
    // The equilibrium does not depend on M; the critical mass does not depend on the
    // mass the parameters carry.
    assert_eq!(st_heavy.critical_mass, st_light.critical_mass);
    // Just below: stable; just above: unstable, with the least-damped pair near the axis.
    let below = eigenvalues_at(&fig11(mass_kg * (1.0 - 1e-4)), &point).expect("eig");
    let above = eigenvalues_at(&fig11(mass_kg * (1.0 + 1e-4)), &point).expect("eig");
    assert!(
        below[0].re < 0.0 && above[0].re > 0.0,
        "{:?} / {:?}",
        below[0],
        above[0]
    );
    assert!(
        (above[0].im.abs() / (2.0 * std::f64::consts::PI) - frequency_hz).abs()
            < 1e-2 * frequency_hz
    );
    // The note says what the number means.
    assert!(st_light.critical_mass.note().contains("unstable above"));
}

/// The linear verdict is what the nonlinear transient does: at M = 2 kg the 120 N point is
/// unstable and a 1 N nudge grows into a large oscillation instead of settling.
#[test]
fn an_unstable_equilibrium_does_not_settle_in_the_transient() {
    let p = fig11(2.0);
    let (start, run) = step_response(
        &p,
        120.0,
        -1.0,
        &TransientConfig {
            duration: 0.1,
            ..TransientConfig::default()
        },
    )
    .expect("runs");
    assert!(
        !stability_at(&p, &start, &MassScan::default())
            .expect("stability")
            .stable
    );
    assert_ne!(run.outcome, Outcome::Settled);
    let swing = |from: f64, to: f64| {
        let hs: Vec<f64> = run
            .samples
            .iter()
            .filter(|s| s.t >= from && s.t <= to)
            .map(|s| s.h)
            .collect();
        hs.iter().cloned().fold(f64::MIN, f64::max) - hs.iter().cloned().fold(f64::MAX, f64::min)
    };
    let (early, late) = (swing(0.0, 0.01), swing(0.09, 0.1));
    assert!(
        late > 10.0 * early,
        "oscillation must grow: {early:.3e} → {late:.3e} m"
    );
}

#[test]
fn stability_along_the_curve_matches_pointwise_eigenvalues() {
    let p = fig11(0.5);
    let curve = solve_curve(&p, &CurveOptions::default()).expect("curve");
    let flags = stability_along(&p, &curve).expect("flags");
    assert_eq!(flags.len(), curve.points.len());
    for i in (0..curve.points.len()).step_by(37) {
        let w = eigenvalues_at(&p, &curve.points[i]).expect("eig");
        assert_eq!(flags[i], w.iter().all(|z| z.re < 0.0), "point {i}");
    }
    // At 0.5 kg there are both stable and unstable stretches; at 0.1 kg none is unstable.
    assert!(flags.iter().any(|s| *s) && flags.iter().any(|s| !*s));
    let light = stability_along(&fig11(0.1), &curve).expect("flags");
    assert!(light.iter().all(|s| *s));
}

/// K(jω) of the forced gap. ω → 0: the static stiffness of the curve, which the steady
/// solver computes independently from eq 24. ω → ∞: the gas trapped in V2 = A B h + V_g
/// with the orifice and film flows frozen; the squeeze term of eq 12 gives
/// P0 dV2 + V2 dP0 = 0, so ΔP0 = −P0·A·B·Δh/V2 and K∞ = (∂F/∂P0)·P0·A·B/V2.
#[test]
fn dynamic_stiffness_tends_to_static_stiffness_and_to_the_film_air_spring() {
    let p = fig11(0.5);
    let cases: Vec<CurvePoint> = vec![
        point_at_load(&p, 120.0).expect("negative stiffness point"),
        point_at_load(&p, 250.0).expect("saturation point"),
        point_at_load(&p, 40.0).expect("bypass point"),
        solve_passive(&p, &CurveOptions::default())
            .expect("passive")
            .points[150],
    ];
    for pt in &cases {
        let d = dynamic_stiffness(&p, pt, &DynStiffConfig::default()).expect("sweep");
        assert!(
            (d.k_static - pt.stiffness).abs() < 1e-6 * pt.stiffness.abs(),
            "{} vs {}",
            d.k_static,
            pt.stiffness
        );
        let low = dynamic_stiffness_at(&p, pt, 1e-4).expect("low");
        assert!(
            (low.re - pt.stiffness).abs() < 1e-4 * pt.stiffness.abs(),
            "{:?} vs {}",
            low,
            pt.stiffness
        );
        let c = Circuit::new(&p).expect("valid");
        let k_inf = c.fc * pt.p0 * p.pad_a * p.pad_b
            / (p.pad_a * p.pad_b * pt.h + (p.sup_a + p.sup_b) * p.wg * p.hg);
        assert!((d.k_film - k_inf).abs() < 1e-12 * k_inf);
        assert_eq!(film_stiffness(&p, pt).expect("film"), d.k_film);
        let high = dynamic_stiffness_at(&p, pt, 1e8).expect("high");
        assert!(
            (high.abs() - k_inf).abs() < 1e-3 * k_inf,
            "{:?} vs {k_inf}",
            high
        );
        // The sweep: 1 Hz … 100 kHz, 20 points a decade, ends included.
        assert_eq!(d.points.len(), 101);
        assert_eq!(d.points[0].freq_hz, 1.0);
        assert_eq!(d.points[100].freq_hz, 1e5);
        for q in &d.points {
            assert!(q.mag.is_finite() && q.phase_deg > -180.0 && q.phase_deg <= 180.0);
        }
    }
    // The negative-stiffness point: K(0) < 0 (phase → ±180°), yet K → the positive film spring.
    let d = dynamic_stiffness(&p, &cases[0], &DynStiffConfig::default()).expect("sweep");
    assert!(d.k_static < 0.0 && d.points[0].phase_deg.abs() > 150.0);
    assert!(d.points[100].k.re > 0.0 && d.points[100].phase_deg.abs() < 10.0);
}

#[test]
fn bad_settings_name_their_field() {
    let p = fig11(0.5);
    let field = |e: DynamicsError| e.field().map(str::to_owned);
    let bad = TransientConfig {
        duration: -1.0,
        ..TransientConfig::default()
    };
    assert_eq!(
        field(step_response(&p, 120.0, -20.0, &bad).unwrap_err()).as_deref(),
        Some("duration")
    );
    let bad = TransientConfig {
        samples: 1,
        ..TransientConfig::default()
    };
    assert_eq!(
        field(step_response(&p, 120.0, -20.0, &bad).unwrap_err()).as_deref(),
        Some("samples")
    );
    assert_eq!(
        field(step_response(&p, 120.0, f64::NAN, &TransientConfig::default()).unwrap_err())
            .as_deref(),
        Some("step")
    );
    let bad_params = Params { mass: -1.0, ..p };
    let e = step_response(&bad_params, 120.0, -20.0, &TransientConfig::default()).unwrap_err();
    assert_eq!(e.field(), Some("mass"), "{e}");
    let scan = MassScan {
        hi_kg: 0.001,
        ..MassScan::default()
    };
    let pt = point_at_load(&p, 120.0).expect("point");
    assert_eq!(
        field(critical_mass(&p, &pt, &scan).unwrap_err()).as_deref(),
        Some("hi_kg")
    );
    let cfg = DynStiffConfig {
        points_per_decade: 0,
        ..DynStiffConfig::default()
    };
    assert_eq!(
        field(dynamic_stiffness(&p, &pt, &cfg).unwrap_err()).as_deref(),
        Some("points_per_decade")
    );
    // A load no equilibrium carries is a solver error, not a panic.
    assert!(matches!(
        step_response(&p, 5000.0, -20.0, &TransientConfig::default()),
        Err(DynamicsError::Solve(_))
    ));
}
