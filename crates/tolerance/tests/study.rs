//! The three stages on the model: the same spread as the design search, the same answer
//! for any split of the work, the design layout, and every bad input refused by name.

use aeropad_model::design::{spread_at, DESIGN_CURVE};
use aeropad_model::Params;
use aeropad_tolerance::*;

fn tol(texts: &[&str]) -> Vec<Tolerance> {
    texts.iter().map(|t| Tolerance::parse(t).unwrap()).collect()
}

fn study(parts: usize) -> Study {
    let mut s = Study::new(
        Params::default(),
        tol(&["km=5%", "xn=1", "dn=0.01"]),
        (150.0, 250.0),
        0.6e-6,
    );
    s.samples = parts;
    s.seed = 42;
    s
}

#[test]
fn each_sample_spread_is_the_design_searchs_spread_at_that_point() {
    let s = study(4);
    let samples = draw(&s, 0..s.total_samples()).unwrap();
    let results = evaluate(&s, &samples);
    for (set, r) in samples.iter().zip(&results) {
        let p = &set.params;
        let d = spread_at(p, p.km, p.xn, s.load_min, s.load_max, &DESIGN_CURVE);
        assert_eq!(r.spread.unwrap_or(f64::INFINITY), d, "sample {}", set.index);
        assert_eq!(r.pass, d <= s.spec);
    }
}

#[test]
fn any_split_of_the_samples_gives_the_same_report() {
    let s = study(12);
    let total = s.total_samples();
    let whole = evaluate(&s, &draw(&s, 0..total).unwrap());
    // Uneven chunks, evaluated in reverse order and reported shuffled.
    let mut pieces = Vec::new();
    for r in [47..total, 13..47, 0..1, 1..13] {
        pieces.extend(evaluate(&s, &draw(&s, r).unwrap()));
    }
    let a = summarise(&s, &whole).unwrap();
    let b = summarise(&s, &pieces).unwrap();
    assert_eq!(a, b);
    // And over rayon pools of one and two threads.
    let on = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        pool.install(|| {
            use rayon::prelude::*;
            let r: Vec<SampleResult> = (0..total)
                .into_par_iter()
                .flat_map_iter(|i| evaluate(&s, &draw(&s, i..i + 1).unwrap()))
                .collect();
            summarise(&s, &r).unwrap()
        })
    };
    assert_eq!(on(1), a);
    assert_eq!(on(2), a);
    assert_eq!(run(&s).unwrap().report, a);
}

#[cfg(feature = "parallel")]
#[test]
fn run_is_the_same_on_one_and_two_threads() {
    let s = study(10);
    let on = |threads: usize| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
            .install(|| run(&s).unwrap())
    };
    let (one, two) = (on(1), on(2));
    assert_eq!(one.report.yield_share, two.report.yield_share);
    assert_eq!(one.report.gap_band, two.report.gap_band);
    assert_eq!(one, two);
}

#[test]
fn samples_follow_the_saltelli_layout_within_their_tolerances() {
    let s = study(50);
    let d = s.tolerances.len();
    let all = draw(&s, 0..s.total_samples()).unwrap();
    assert_eq!(all.len(), 50 * (d + 2));
    let keys: Vec<_> = s.tolerances.iter().map(|t| t.table()).collect();
    let v = |p: &Params, k: usize| (keys[k].get)(p);
    for g in all.chunks(d + 2) {
        let (a, b) = (&g[0].params, &g[1].params);
        assert_eq!((g[0].role, g[1].role), (Role::A, Role::B));
        for (k, ab) in g[2..].iter().enumerate() {
            assert_eq!(ab.role, Role::Ab(k));
            for j in 0..d {
                let want = if j == k { v(b, j) } else { v(a, j) };
                assert_eq!(v(&ab.params, j), want);
            }
        }
    }
    // Uniform within nominal ± half-width; different streams differ.
    let nominal = Params::default();
    for x in &all {
        assert!((x.params.km / nominal.km - 1.0).abs() <= 0.05 + 1e-12);
        assert!((x.params.xn - nominal.xn).abs() <= 1e-6 + 1e-15);
        assert!((x.params.dn - nominal.dn).abs() <= 1e-5 + 1e-15);
        assert_eq!(x.params.ps, nominal.ps);
    }
    assert_ne!(all[0].params.km, all[5].params.km);
    // Without the Sobol design the A rows are the same parts.
    let mut plain = s.clone();
    plain.sobol = false;
    let a_rows = draw(&plain, 0..50).unwrap();
    for (g, x) in a_rows.iter().enumerate() {
        assert_eq!(x.params, all[g * (d + 2)].params);
    }
}

#[test]
fn normal_draws_spread_a_third_of_the_tolerance() {
    let mut s = study(4000);
    s.sobol = false;
    s.dist = Dist::Normal;
    s.tolerances = tol(&["xn=3"]);
    let xs: Vec<f64> = draw(&s, 0..4000)
        .unwrap()
        .iter()
        .map(|x| (x.params.xn - s.nominal.xn) * 1e6)
        .collect();
    let mean = xs.iter().sum::<f64>() / 4000.0;
    let sd = (xs.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / 3999.0).sqrt();
    // σ = 1 µm; the standard error of the s.d. of 4000 draws is about 0.011.
    assert!(mean.abs() < 0.06 && (sd - 1.0).abs() < 0.05, "{mean} {sd}");
    assert!(xs.iter().any(|x| x.abs() > 3.0), "not truncated at ±3σ");
}

#[test]
fn report_counts_are_consistent() {
    let s = study(30);
    let r = run(&s).unwrap().report;
    assert_eq!(r.parts, 30);
    assert_eq!(r.evaluations, 150);
    assert!(r.yield_ci95[0] <= r.yield_share && r.yield_share <= r.yield_ci95[1]);
    assert_eq!(r.spread_um.count + r.no_equilibrium.count, 30);
    assert!(r.gap_band.load_n.len() >= 20);
    let band = &r.gap_band;
    for j in 0..band.load_n.len() {
        if let (Some(a), Some(b), Some(c)) = (band.h05_um[j], band.h50_um[j], band.h95_um[j]) {
            assert!(a <= b && b <= c);
        }
    }
    assert_eq!(r.sensitivity.len(), 3);
    let json = serde_json::to_value(&r).unwrap();
    for field in [
        "yield",
        "yield_ci95",
        "spread_um",
        "gap_band",
        "no_equilibrium",
        "sensitivity",
    ] {
        assert!(json.get(field).is_some(), "{field}");
    }
}

#[test]
fn bad_tolerances_are_refused_by_name() {
    let field = |t: &str| Tolerance::parse(t).unwrap_err();
    assert!(matches!(field("bogus=1"), StudyError::UnknownKey { .. }));
    assert!(matches!(field("km"), StudyError::Syntax { .. }));
    assert!(matches!(
        field("km=-5%"),
        StudyError::NotPositive { key: "km", .. }
    ));
    assert!(matches!(
        field("xn=±-1"),
        StudyError::NotPositive { key: "xn", .. }
    ));
    assert!(matches!(
        field("xn=0"),
        StudyError::NotPositive { key: "xn", .. }
    ));
    assert!(matches!(
        field("xn=NaN"),
        StudyError::NotANumber { key: "xn", .. }
    ));
    assert!(matches!(
        field("n=1"),
        StudyError::WholeNumberKey { key: "n" }
    ));
    assert_eq!(
        Tolerance::parse("xn=±1").unwrap(),
        Tolerance::parse("xn=1").unwrap()
    );
    assert_eq!(
        Tolerance::parse("km=5%").unwrap().width,
        Width::Relative(0.05)
    );
    let check = |f: &dyn Fn(&mut Study)| {
        let mut s = study(10);
        f(&mut s);
        s.check().unwrap_err()
    };
    let e = check(&|s| s.tolerances = tol(&["dn=3"]));
    assert!(matches!(e, StudyError::TooLarge { key: "dn", .. }), "{e}");
    assert_eq!(e.field(), "tol");
    let e = check(&|s| s.tolerances = tol(&["xn=1", "xn=2"]));
    assert!(matches!(e, StudyError::Repeated { key: "xn" }));
    assert_eq!(check(&|s| s.samples = 0).field(), "samples");
    assert_eq!(check(&|s| s.samples = MAX_SAMPLES + 1).field(), "samples");
    assert_eq!(check(&|s| s.spec = 0.0).field(), "spec");
    assert_eq!(check(&|s| s.spec = f64::NAN).field(), "spec");
    assert_eq!(check(&|s| s.load_max = s.load_min).field(), "load_min");
    assert_eq!(check(&|s| s.load_max = 1e6).field(), "load_max");
    assert_eq!(check(&|s| s.tolerances.clear()).field(), "tol");
    let s = study(2);
    assert!(matches!(
        draw(&s, 0..11),
        Err(StudyError::Range { total: 10, .. })
    ));
}

#[test]
fn samples_files_name_the_bad_row_and_column() {
    let p = Params::default();
    let Source::Given { keys, sets } =
        parse_samples_csv(&p, "km,xn\n2e5,-13\n\n2.1e5,-14\n").unwrap()
    else {
        panic!("given")
    };
    assert_eq!(keys, ["km", "xn"]);
    assert_eq!(sets.len(), 2);
    assert_eq!((sets[1].km, sets[1].xn), (2.1e5, -14e-6));
    let err = |t: &str| parse_samples_csv(&p, t).unwrap_err();
    assert!(matches!(
        err("km,bogus\n1,2\n"),
        FileError::UnknownColumn { .. }
    ));
    assert!(matches!(
        err("km,km\n1,2\n"),
        FileError::RepeatedColumn { .. }
    ));
    assert!(matches!(err(""), FileError::Empty));
    assert!(matches!(err("km\n"), FileError::Rows { rows: 0, .. }));
    let e = err("km,xn\n2e5,-13\n2e5,abc\n");
    assert!(
        matches!(
            e,
            FileError::Value {
                row: 2,
                column: 2,
                ..
            }
        ),
        "{e}"
    );
    let e = err("km,xn\n1e9,-13\n");
    assert!(
        matches!(
            e,
            FileError::Value {
                row: 1,
                column: 1,
                ..
            }
        ),
        "{e}"
    );
    assert!(matches!(
        err("km,xn\n2e5\n"),
        FileError::Width { row: 1, .. }
    ));
    // A file's rows are the parts; per-part records carry its columns.
    let mut s = study(1);
    s.source = parse_samples_csv(&p, "km,xn\n2e5,-13\n2.2e5,-13.7\n").unwrap();
    let run = run(&s).unwrap();
    assert_eq!(run.report.parts, 2);
    let recs = part_records(&s, &run.results);
    assert_eq!(recs[1].values, [2.2e5, -13.7]);
    let mut csv = Vec::new();
    write_parts_csv(&s, &recs, &mut csv).unwrap();
    let csv = String::from_utf8(csv).unwrap();
    assert!(
        csv.starts_with("part,km,xn,spread_um,min_stiffness_n_per_um,pass\n"),
        "{csv}"
    );
}
