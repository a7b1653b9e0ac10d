//! 0.3 s of simulated time on `fig11` (M = 0.5 kg, 120 N → 100 N): the adaptive
//! integrators (Rosenbrock 4(3), the default, and Dormand–Prince 5(4)) against the
//! paper's fixed-step explicit Euler at Δt = 1e-7 s (3·10⁶ steps), and their ratio.
//! Run: `cargo bench -p aeropad-model --bench dynamics`.

use aeropad_model::dynamics::{simulate, simulate_euler, Method, TransientConfig};
use aeropad_model::ode::State;
use aeropad_model::*;
use criterion::{black_box, criterion_group, criterion_main, Criterion};
use std::time::{Duration, Instant};

fn bench(c: &mut Criterion) {
    let mut p = presets::preset("fig11").expect("preset").params;
    p.mass = 0.5;
    let start = point_at_load(&p, 120.0).expect("equilibrium at 120 N");
    let y0 = State::at_rest(&start);
    let f_ext = 100.0;
    let cfg = |method| TransientConfig {
        method,
        duration: 0.3,
        ..TransientConfig::default()
    };
    let (ros, dp) = (cfg(Method::Rosenbrock), cfg(Method::DormandPrince));
    let mut g = c.benchmark_group("fig11_step_0.3s");
    g.sample_size(20)
        .measurement_time(Duration::from_secs(3))
        .warm_up_time(Duration::from_secs(1));
    g.bench_function("rosenbrock", |b| {
        b.iter(|| simulate(black_box(&p), &y0, f_ext, &ros).expect("run"))
    });
    g.bench_function("dormand_prince", |b| {
        b.iter(|| simulate(black_box(&p), &y0, f_ext, &dp).expect("run"))
    });
    g.finish();

    // Euler takes a fraction of a second a run: time a few runs directly and report
    // medians of all three measured in this same process, and the ratios.
    let median = |mut v: Vec<f64>| {
        v.sort_by(f64::total_cmp);
        v[v.len() / 2]
    };
    let time = |runs: usize, f: &dyn Fn()| {
        median(
            (0..runs)
                .map(|_| {
                    let t = Instant::now();
                    f();
                    t.elapsed().as_secs_f64()
                })
                .collect(),
        )
    };
    let stats_r = simulate(&p, &y0, f_ext, &ros).expect("run").stats;
    let stats_d = simulate(&p, &y0, f_ext, &dp).expect("run").stats;
    let t_r = time(51, &|| {
        black_box(simulate(&p, &y0, f_ext, &ros).expect("run"));
    });
    let t_d = time(51, &|| {
        black_box(simulate(&p, &y0, f_ext, &dp).expect("run"));
    });
    let t_e = time(3, &|| {
        black_box(simulate_euler(&p, &y0, f_ext, 1e-7, &ros).expect("euler"));
    });
    println!(
        "fig11 0.3 s: rosenbrock median {:.3} ms ({} steps, {} rejected, {} rhs), dormand-prince {:.3} ms ({} steps, {} rejected, {} rhs, {} stability-limited), euler 1e-7 s median {:.1} ms over 3 runs; ratio euler/rosenbrock {:.0}x, euler/dormand-prince {:.0}x",
        t_r * 1e3,
        stats_r.accepted,
        stats_r.rejected,
        stats_r.rhs_evals,
        t_d * 1e3,
        stats_d.accepted,
        stats_d.rejected,
        stats_d.rhs_evals,
        stats_d.stiff_steps,
        t_e * 1e3,
        t_e / t_r,
        t_e / t_d
    );
}

criterion_group!(benches, bench);
criterion_main!(benches);
