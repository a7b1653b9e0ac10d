//! Fits of data made by the model with known parameters: the truth lies in the 95 %
//! intervals (once, and in ≥ 90 % of 50 noisy repetitions), a folded curve is fitted
//! on both of its branches, a confounded pair is flagged, and the search is seeded.

use aeropad_fit::synth::{
    folded_truth, measurements, rig_sampling, rig_truth, sample_curve, RIG_SD_FLOW, RIG_SD_H_UM,
};
use aeropad_fit::{fit, parse_measurements, FitReport, FitSpec, Fitter, Measurements, Quantity};
use aeropad_model::Params;
use rand::rngs::StdRng;
use rand::SeedableRng;
use rand_distr::{Distribution, Normal};

fn rig(name: &str) -> Measurements {
    let path = format!("{}/../../tests/data/{name}", env!("CARGO_MANIFEST_DIR"));
    parse_measurements(&std::fs::read_to_string(path).expect("rig data")).expect("parses")
}

/// Display value of `key` in `p`.
fn display(p: &Params, key: &str) -> f64 {
    aeropad_model::params::key(key).unwrap().display(p)
}

/// Each fitted value, its interval and the truth; whether the truth is inside.
fn table(report: &FitReport, truth: &Params) -> Vec<bool> {
    report
        .fitted
        .0
        .iter()
        .map(|v| {
            let t = display(truth, v.key);
            let [lo, hi] = v.ci95.expect("interval");
            println!(
                "{:>4}: fitted {:>12.6} ± {:<10.4} 95 % [{:.6}, {:.6}] truth {t} {}",
                v.key,
                v.value,
                v.std_error.unwrap(),
                lo,
                hi,
                v.unit
            );
            lo <= t && t <= hi
        })
        .collect()
}

#[test]
fn rig_data_fit_recovers_the_truth_within_its_intervals() {
    let spec = FitSpec::parse("km,xn,xbp").unwrap();
    let r = fit(&Params::default(), &rig("rig_gap_flow.csv"), &spec).unwrap();
    print_starts("gap+flow", &r);
    println!("correlation {:?}", r.correlation);
    assert!(table(&r, &rig_truth()).iter().all(|&inside| inside));
    assert!(r.converged);
    // x_bp alone sets the by-pass zone and does not enter the regulation zone (eq 1–2),
    // so it is uncorrelated with k_m and x_n; those two trade off against each other
    // over the regulation zone (its x(P1) line is extrapolated to P1 = Pa for x_n).
    let corr = |a: usize, b: usize| r.correlation[a][b].unwrap();
    assert!(
        corr(0, 2).abs() < 0.1 && corr(1, 2).abs() < 0.1,
        "{:?}",
        r.correlation
    );
    assert!(corr(0, 1) > 0.5, "{:?}", r.correlation);
    assert_eq!(
        r.identifiable,
        corr(0, 1).abs() <= 0.99,
        "{:?}",
        r.correlation
    );
    // The noise estimates are near the generator's standard deviations.
    let sd_h = r.noise.get("h_um").unwrap();
    assert!(
        (0.5 * RIG_SD_H_UM..2.0 * RIG_SD_H_UM).contains(&sd_h),
        "{sd_h}"
    );
    let sd_q = r.noise.get("flow_nl_min").unwrap();
    assert!(
        (0.5 * RIG_SD_FLOW..2.0 * RIG_SD_FLOW).contains(&sd_q),
        "{sd_q}"
    );
}

#[test]
fn gap_and_load_only_data_reports_where_its_starts_ended() {
    let spec = FitSpec::parse("km,xn,xbp").unwrap();
    let r = fit(&Params::default(), &rig("rig_gap_only.csv"), &spec).unwrap();
    print_starts("gap only", &r);
    table(&r, &rig_truth());
    assert_eq!(r.starts, 8);
    assert_eq!(r.starts_at_best + r.starts_elsewhere + r.starts_failed, 8);
    assert!(r.starts_at_best >= 1 && r.converged);
}

#[test]
fn folded_curve_data_is_fitted_through_its_fold() {
    let data = rig("rig_folded.csv");
    // The data cross the S-bend: somewhere the gap rises with the load.
    let h = &data.series_of(Quantity::Gap).unwrap().values;
    assert!(
        h.windows(2).any(|w| w[1] > w[0] + 3.0 * RIG_SD_H_UM),
        "{h:?}"
    );
    let spec = FitSpec::parse("km,xn,xbp").unwrap();
    let start = Params {
        km: 2.2e5,
        xn: -16e-6,
        ..Params::default()
    };
    let r = fit(&start, &data, &spec).unwrap();
    println!(
        "folded: starts {} at best {} elsewhere {} failed {}",
        r.starts, r.starts_at_best, r.starts_elsewhere, r.starts_failed
    );
    assert!(r.rows.iter().all(|row| row.on_curve && row.branches >= 1));
    assert!(table(&r, &folded_truth()).iter().all(|&inside| inside));
    let rms = r.residual_rms.get("h_um").unwrap();
    assert!(rms < 2.0 * RIG_SD_H_UM, "{rms}");
}

#[test]
fn membrane_stiffness_and_diameter_are_flagged_as_confounded() {
    let spec = FitSpec::parse("km,dm").unwrap().with_starts(2);
    // x_n and x_bp at their true values, so that only the membrane is unknown.
    let start = Params {
        km: 2e5,
        dm: 7e-3,
        ..rig_truth()
    };
    let r = fit(&start, &rig("rig_gap_flow.csv"), &spec).unwrap();
    assert!(!r.identifiable);
    assert_eq!(r.confounded, [["km", "dm"]]);
    let why = r.explanation.unwrap();
    assert!(why.contains("A_m/k_m"), "{why}");
    // Only their ratio A_m/k_m is determined: it equals the truth's.
    let am_over_km = |p: &Params| p.membrane_area() / p.km;
    let ratio = am_over_km(&r.params) / am_over_km(&rig_truth());
    assert!((ratio - 1.0).abs() < 0.05, "{ratio}");
}

#[test]
fn the_same_seed_gives_the_same_fit_and_start_by_start_equals_fit() {
    let data = rig("rig_gap_only.csv");
    let spec = FitSpec::parse("km,xn").unwrap().with_starts(3).with_seed(5);
    let a = fit(&Params::default(), &data, &spec).unwrap();
    let mut f = Fitter::new(&Params::default(), &data, &spec).unwrap();
    let outcomes: Vec<_> = (0..f.start_count()).map(|i| f.step_start(i)).collect();
    let b = f.finish().unwrap();
    assert_eq!(a, b);
    assert_eq!(a.start_outcomes, outcomes);
    let other = fit(&Params::default(), &data, &spec.clone().with_seed(6)).unwrap();
    assert_ne!(a.start_outcomes[1].start, other.start_outcomes[1].start);
}

/// Synthetic rig data of the truth with noise from `seed`.
fn noisy(seed: u64) -> Measurements {
    let truth = rig_truth();
    let points = sample_curve(&truth, &rig_sampling(false)).unwrap();
    let mut rng = StdRng::seed_from_u64(seed);
    let (h, q) = (
        Normal::new(0.0, RIG_SD_H_UM).unwrap(),
        Normal::new(0.0, RIG_SD_FLOW).unwrap(),
    );
    measurements(&truth, &points, true, |k| match k {
        Quantity::Gap => h.sample(&mut rng),
        _ => q.sample(&mut rng),
    })
}

#[test]
fn intervals_cover_the_truth_in_at_least_90_percent_of_repetitions() {
    // One start from the defaults (a good start: the full multi-start search is the
    // other tests' subject); 50 noise seeds.
    let spec = FitSpec::parse("km,xn,xbp").unwrap().with_starts(1);
    let truth = rig_truth();
    let reps = 50;
    let mut covered = [0usize; 3];
    for seed in 0..reps {
        let r = fit(&Params::default(), &noisy(1000 + seed), &spec).unwrap();
        for (k, v) in r.fitted.0.iter().enumerate() {
            let [lo, hi] = v.ci95.expect("interval");
            let t = display(&truth, v.key);
            covered[k] += usize::from(lo <= t && t <= hi);
        }
    }
    println!("coverage of 95 % intervals over {reps} repetitions (km, xn, xbp): {covered:?}");
    for c in covered {
        assert!(c * 10 >= reps as usize * 9, "{covered:?}");
    }
}

/// Where each start of a fit ended (seen with `cargo test -- --nocapture`).
fn print_starts(data: &str, r: &FitReport) {
    println!(
        "{data}: starts {} at best {} elsewhere {} failed {}",
        r.starts, r.starts_at_best, r.starts_elsewhere, r.starts_failed
    );
    for o in &r.start_outcomes {
        println!(
            "  start {:?} → {:?} ssr {:.9} converged {} evals {}",
            o.start, o.end, o.ssr, o.converged, o.evaluations
        );
    }
}
