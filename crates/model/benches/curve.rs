//! One full fig7 curve (x_n = −30 µm) by the fast P1 sweep and by the paper's
//! procedure (explicit Euler, Δt = 1e-7 s, ΔF = 10 N), and their ratio.
//! Run: `cargo bench -p aeropad-model --bench curve`.

use aeropad_model::paper::{solve_curve_paper, PaperOptions};
use aeropad_model::*;
use criterion::{black_box, criterion_group, criterion_main, Criterion};
use std::time::{Duration, Instant};

fn fig7() -> Params {
    let mut p = presets::preset("fig7").expect("preset").params;
    p.xn = -30e-6;
    p
}

fn bench(c: &mut Criterion) {
    let p = fig7();
    let opts = CurveOptions::default();
    let mut g = c.benchmark_group("fig7_curve");
    g.sample_size(100).measurement_time(Duration::from_secs(5));
    g.bench_function("fast_p1_sweep", |b| {
        b.iter(|| solve_curve(black_box(&p), &opts).expect("curve"))
    });
    g.bench_function("fast_passive", |b| {
        b.iter(|| solve_passive(black_box(&p), &opts).expect("curve"))
    });
    g.finish();

    // The paper's procedure takes seconds a curve: time a few runs directly and report
    // medians of both methods measured in this same process, and their ratio.
    let median = |mut v: Vec<f64>| {
        v.sort_by(f64::total_cmp);
        v[v.len() / 2]
    };
    let paper_opts = PaperOptions::default();
    let runs = std::env::var("AEROPAD_PAPER_RUNS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(3);
    let mut paper_s = Vec::new();
    let mut points = 0;
    for _ in 0..runs {
        let t = Instant::now();
        let c = solve_curve_paper(black_box(&p), &paper_opts).expect("paper curve");
        paper_s.push(t.elapsed().as_secs_f64());
        points = c.points.len();
    }
    let fast_s = median(
        (0..201)
            .map(|_| {
                let t = Instant::now();
                black_box(solve_curve(&p, &opts).expect("curve"));
                t.elapsed().as_secs_f64()
            })
            .collect(),
    );
    let fast_points = solve_curve(&p, &opts).expect("curve").points.len();
    let paper_med = median(paper_s);
    println!(
        "fig7 x_n=-30um: fast median {:.3} ms ({} points), paper median {:.3} s over {runs} runs ({} points, dF = {} N), ratio {:.0}x",
        fast_s * 1e3,
        fast_points,
        paper_med,
        points,
        paper_opts.delta_f,
        paper_med / fast_s
    );
}

criterion_group!(benches, bench);
criterion_main!(benches);
