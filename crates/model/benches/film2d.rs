//! The 2-D film: one solve (factorisation + responses + orifice Newton) at the default
//! 0.25 mm cell, P1 = 0.45 MPa, h = 12 µm, and one full 2-D curve (fig7, x_n = −30 µm).
//! Run: `cargo bench -p aeropad-model --bench film2d`.

use aeropad_model::film2d::{curve_with_film, solve_field, Film, DEFAULT_CELL};
use aeropad_model::*;
use criterion::{black_box, criterion_group, criterion_main, Criterion};
use std::time::Duration;

fn bench(c: &mut Criterion) {
    let p = Params::default();
    let mut g = c.benchmark_group("film2d");
    g.sample_size(20).measurement_time(Duration::from_secs(3));
    g.bench_function("solve_default_cell", |b| {
        b.iter(|| solve_field(black_box(&p), 0.45e6, 12e-6, DEFAULT_CELL).expect("solve"))
    });
    let mut fig7 = presets::preset("fig7").expect("preset").params;
    fig7.xn = -30e-6;
    g.sample_size(10).measurement_time(Duration::from_secs(10));
    g.bench_function("curve_fig7_reynolds", |b| {
        b.iter(|| {
            curve_with_film(black_box(&fig7), &CurveOptions::default(), Film::Reynolds)
                .expect("curve")
        })
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
