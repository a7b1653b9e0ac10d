//! A tolerance study of 2000 parts over 150–250 N (km ±5 %, xn ±1 µm, dn ±0.01 mm) on one
//! thread and on all threads, without and with the Saltelli design (2000 and 10 000
//! curves). Run: `cargo bench -p aeropad-tolerance --features parallel --bench tolerance`.

use aeropad_model::Params;
use aeropad_tolerance::{run, Study, Tolerance};
use criterion::{criterion_group, criterion_main, Criterion};
use std::time::Duration;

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
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .expect("pool");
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
}

criterion_group!(benches, bench);
criterion_main!(benches);
