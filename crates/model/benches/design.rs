//! One design for 150–250 N at the defaults, and map cells (a 12 × 12 map and
//! one cell). Run: `cargo bench -p aeropad-model --bench design`. Kept short: few samples.

use aeropad_model::design::{design, DesignRequest, MapSpec};
use aeropad_model::Params;
use criterion::{black_box, criterion_group, criterion_main, Criterion};
use std::time::Duration;

fn bench(c: &mut Criterion) {
    let p = Params::default();
    let mut g = c.benchmark_group("design");
    g.sample_size(10)
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(3));
    let req = DesignRequest::default();
    g.bench_function("design_150_250_n", |b| {
        b.iter(|| design(black_box(&p), &req).expect("design"))
    });
    let spec = MapSpec::new(48);
    g.bench_function("map_cell", |b| {
        b.iter(|| spec.cell(black_box(&p), 30, 20).expect("cell"))
    });
    let small = MapSpec::new(12);
    g.bench_function("map_12x12", |b| {
        b.iter(|| small.compute(black_box(&p), |_, _| true).expect("map"))
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
