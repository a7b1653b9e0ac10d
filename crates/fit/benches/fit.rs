//! A 16-point, 3-parameter fit (k_m, x_n, x_bp) with 8 starts on the synthetic rig data
//! (gap and flow), from the defaults. Target: ≤ 2 s native.
//! Run: `cargo bench -p aeropad-fit --bench fit`.

use aeropad_fit::{fit, parse_measurements, FitSpec};
use aeropad_model::Params;
use criterion::{black_box, criterion_group, criterion_main, Criterion};
use std::time::Duration;

const RIG: &str = include_str!("../../../tests/data/rig_gap_flow.csv");

fn bench(c: &mut Criterion) {
    let data = parse_measurements(RIG).expect("rig data");
    let spec = FitSpec::parse("km,xn,xbp").expect("keys").with_starts(8);
    let params = Params::default();
    let mut g = c.benchmark_group("fit");
    g.sample_size(10).measurement_time(Duration::from_secs(20));
    g.bench_function("rig_16_points_3_params_8_starts", |b| {
        b.iter(|| fit(black_box(&params), &data, &spec).expect("fit"))
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
