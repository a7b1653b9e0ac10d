//! What the worker computes per slider move, natively, through the worker's own pure
//! entry point [`aeropad_worker::handle`], so the browser's [`Timings`] can be held
//! against the same work here ("the worker within 2× of native").
//!
//! Two pages: the default page (no preset) and the fig7 preset (its four-member
//! family). For each, the requests the page sends (`crates/web/src/app.rs`,
//! `App::request`):
//! - `drag`: curves only (a valve slider moved: no passive pad, no lab);
//! - `drag_pad`: curves and the passive pad (a pad slider moved);
//! - `idle`: everything, the lab included (sent once the drag pauses);
//!
//! `drag_bytes`: `drag` as the worker's message handler does it since protocol 12,
//! from the request's bytes to the answer's (decode, answer, encode: `aeropad_worker::js`);
//! and each part of `idle` alone: primary curve, family, passive curve, the operating
//! point, stability along the curve, stability at the operating point, the step
//! transient, the dynamic stiffness. After criterion, one line per page prints the
//! medians of the worker's own [`Timings`] (native clock) over a few requests.
//! Run: `cargo bench -p aeropad-worker --bench per_move` (about a minute).

use aeropad_model::dynamics::{
    dynamic_stiffness, simulate, stability_along, stability_at, DynStiffConfig, MassScan,
    TransientConfig,
};
use aeropad_model::ode::State;
use aeropad_model::params::Params;
use aeropad_model::presets::preset;
use aeropad_model::steady::{point_on_curve, solve_curve, solve_passive, CurveOptions, Tracer};
use aeropad_worker::js::{from_bytes, to_bytes};
use aeropad_worker::protocol::LabRequest;
use aeropad_worker::{handle, Config, FamilyMember, FromWorker, SolveRequest, Timings, ToWorker};
use criterion::{black_box, criterion_group, criterion_main, Criterion};
use std::time::{Duration, Instant};

/// One page setting: its primary parameters, family and the lab's load step.
struct Page {
    name: &'static str,
    params: Params,
    family: Vec<FamilyMember>,
    step_n: f64,
}

fn pages() -> Vec<Page> {
    let fig7 = preset("fig7").expect("fig7 exists");
    vec![
        Page {
            name: "default",
            params: Params::default(),
            family: Vec::new(),
            step_n: LabRequest::default().step_n,
        },
        Page {
            name: "fig7",
            params: fig7.params,
            family: fig7.family.into_iter().map(FamilyMember::from).collect(),
            step_n: fig7.step_n.unwrap_or(LabRequest::default().step_n),
        },
    ]
}

/// The request the page sends for `page` (as `App::request` builds it).
fn request(page: &Page, passive: bool, lab: bool) -> ToWorker {
    ToWorker::Solve(SolveRequest {
        family: page.family.clone(),
        passive,
        lab: lab.then_some(LabRequest {
            step_n: page.step_n,
            ..LabRequest::default()
        }),
        ..SolveRequest::new(1, page.params)
    })
}

fn now_ms(origin: Instant) -> impl Fn() -> f64 {
    move || origin.elapsed().as_secs_f64() * 1e3
}

/// Answer `msg` as the worker does; panics unless it is `Done`.
fn answer(msg: &ToWorker, clock: &dyn Fn() -> f64) -> Timings {
    match handle(msg, Config::default(), clock) {
        Some(FromWorker::Done { curves, .. }) => curves.timings,
        other => panic!("expected Done, got {other:?}"),
    }
}

fn whole_requests(c: &mut Criterion, page: &Page) {
    let clock = now_ms(Instant::now());
    let mut g = c.benchmark_group(format!("{}_request", page.name));
    g.sample_size(20)
        .measurement_time(Duration::from_secs(2))
        .warm_up_time(Duration::from_millis(500));
    for (label, passive, lab) in [
        ("drag", false, false),
        ("drag_pad", true, false),
        ("idle", true, true),
    ] {
        let msg = request(page, passive, lab);
        g.bench_function(label, |b| b.iter(|| answer(black_box(&msg), &clock)));
    }
    let bytes = to_bytes(&request(page, false, false)).expect("encodes");
    g.bench_function("drag_bytes", |b| {
        b.iter(|| {
            let msg: ToWorker = from_bytes(black_box(&bytes)).expect("decodes");
            let reply = handle(&msg, Config::default(), &clock).expect("an answer");
            to_bytes(&reply).expect("encodes").len()
        })
    });
    g.finish();
}

fn parts(c: &mut Criterion, page: &Page) {
    let p = page.params;
    let opts = CurveOptions::default();
    let curve = solve_curve(&p, &opts).expect("primary curve");
    let (lo, hi) = curve.load_span();
    let load = 0.5 * (lo + hi);
    let tracer = Tracer::new(&p).expect("tracer");
    let operating = point_on_curve(&tracer, &curve, load).expect("operating point");
    let tcfg = TransientConfig {
        duration: LabRequest::default().duration_s,
        samples: LabRequest::default().samples,
        ..TransientConfig::default()
    };
    let y0 = State::at_rest(&operating);
    let mut g = c.benchmark_group(format!("{}_part", page.name));
    g.sample_size(20)
        .measurement_time(Duration::from_secs(2))
        .warm_up_time(Duration::from_millis(500));
    g.bench_function("primary_curve", |b| {
        b.iter(|| solve_curve(black_box(&p), &opts).expect("curve"))
    });
    if !page.family.is_empty() {
        g.bench_function("family_curves", |b| {
            b.iter(|| {
                for m in &page.family {
                    black_box(solve_curve(&m.params, &opts).expect("member"));
                }
            })
        });
    }
    g.bench_function("passive_curve", |b| {
        b.iter(|| solve_passive(black_box(&p), &opts).expect("passive"))
    });
    g.bench_function("operating_point", |b| {
        b.iter(|| point_on_curve(&tracer, &curve, black_box(load)).expect("point"))
    });
    g.bench_function("stability_along_curve", |b| {
        b.iter(|| stability_along(black_box(&p), &curve).expect("along"))
    });
    g.bench_function("stability_at_point", |b| {
        b.iter(|| stability_at(black_box(&p), &operating, &MassScan::default()).expect("at"))
    });
    g.bench_function("lab_transient", |b| {
        b.iter(|| simulate(black_box(&p), &y0, load + page.step_n, &tcfg).expect("transient"))
    });
    g.bench_function("dynamic_stiffness", |b| {
        b.iter(|| {
            dynamic_stiffness(black_box(&p), &operating, &DynStiffConfig::default()).expect("K")
        })
    });
    g.finish();
    println!(
        "{}: primary curve {} points, passive {} points",
        page.name,
        curve.points.len(),
        solve_passive(&p, &opts).expect("passive").points.len()
    );
}

/// Minimum and median of the worker's own timings (what the browser's worker posts) over
/// `runs` requests. On a loaded machine the minimum is the steadier figure.
fn report_timings(page: &Page, runs: usize) {
    let clock = now_ms(Instant::now());
    for (label, passive, lab) in [("drag", false, false), ("idle", true, true)] {
        let msg = request(page, passive, lab);
        let t: Vec<Timings> = (0..runs).map(|_| answer(&msg, &clock)).collect();
        let m = |f: fn(&Timings) -> f64| {
            let mut v: Vec<f64> = t.iter().map(f).collect();
            v.sort_by(f64::total_cmp);
            format!("{:.3}/{:.3}", v[0], v[v.len() / 2])
        };
        println!(
            "{} {label}: worker Timings (native, min/median of {runs}) [ms] total {} = primary {} + family {} + passive {} + lab {}",
            page.name,
            m(|t| t.total_ms),
            m(|t| t.primary_ms),
            m(|t| t.family_ms),
            m(|t| t.passive_ms),
            m(|t| t.lab_ms),
        );
    }
}

fn bench(c: &mut Criterion) {
    for page in pages() {
        whole_requests(c, &page);
        parts(c, &page);
        report_timings(&page, 21);
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
