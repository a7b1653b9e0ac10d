//! A tolerance study of 2000 parts over 150–250 N (km ±5 %, xn ±1 µm, dn ±0.01 mm) on one
//! thread and on all threads, without and with the Saltelli design (2000 and 10 000
//! curves); then the yield-only study on one thread and on all threads in turn
//! (`AEROPAD_TOL_PAIRS` pairs, default 7), printing both medians and the median of the
//! pairs' ratios: on a shared machine the pairs hold the ratio when the load drifts
//! between criterion's groups.
//! Run: `cargo bench -p aeropad-tolerance --features parallel --bench tolerance`.

use aeropad_model::Params;
use aeropad_tolerance::{run, Study, Tolerance};
use criterion::{criterion_group, criterion_main, Criterion};
use std::time::{Duration, Instant};

fn study(sobol: bool) -> Study {
    let tols = ["km=5%", "xn=1", "dn=0.01"]
        .iter()
        .map(|t| Tolerance::parse(t).expect("tolerance"))
        .collect();
    let mut s = Study::new(Params::default(), tols, (150.0, 250.0), 0.6e-6);
    s.sobol = sobol;
    s
}

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("tolerance_2000_parts");
    g.sample_size(10)
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(10));
    let all = std::thread::available_parallelism().map_or(1, |n| n.get());
    for sobol in [false, true] {
        let s = study(sobol);
        for threads in [1, all] {
            let pool = pool(threads);
            let name = format!(
                "{}_{threads}_thread{}",
                if sobol { "with_sobol" } else { "yield_only" },
                if threads == 1 { "" } else { "s" }
            );
            g.bench_function(name, |b| {
                b.iter(|| pool.install(|| run(&s).expect("study")))
            });
        }
    }
    g.finish();
    paired(&study(false), all);
}

fn pool(threads: usize) -> rayon::ThreadPool {
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .expect("pool")
}

/// One thread and `all` threads in turn, `AEROPAD_TOL_PAIRS` times: medians and ratio.
fn paired(s: &Study, all: usize) {
    let pairs = std::env::var("AEROPAD_TOL_PAIRS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(7usize)
        .max(1);
    let (one, many) = (pool(1), pool(all));
    let time = |p: &rayon::ThreadPool| {
        let t = Instant::now();
        criterion::black_box(p.install(|| run(s).expect("study")));
        t.elapsed().as_secs_f64()
    };
    let median = |mut v: Vec<f64>| {
        v.sort_by(f64::total_cmp);
        v[v.len() / 2]
    };
    let (mut t1, mut tn) = (Vec::new(), Vec::new());
    for _ in 0..pairs {
        t1.push(time(&one));
        tn.push(time(&many));
    }
    let ratio = median(t1.iter().zip(&tn).map(|(a, b)| a / b).collect());
    println!(
        "yield only, {pairs} pairs in turn: 1 thread median {:.3} s, {all} threads median {:.3} s, speed-up {ratio:.2}x",
        median(t1),
        median(tn)
    );
}

criterion_group!(benches, bench);
criterion_main!(benches);
