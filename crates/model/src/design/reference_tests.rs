//! The design search against a dense reference: a 200 × 200 grid over the slider ranges
//! (ln k_m, x_n), every node's curve traced once at the map's resolution and read for
//! all five load ranges, then the best nodes of each range polished at the design's
//! resolution. The grid runs on all cores (scoped threads).

use super::map::{MapSpec, MAP_CURVE};
use super::objective::{range_curve, range_spread};
use super::optimise::{design, DesignRequest, DESIGN_CURVE};
use super::simplex::nelder_mead;
use crate::params::Params;

const RANGES: [(f64, f64); 5] = [
    (80.0, 160.0),
    (150.0, 250.0),
    (250.0, 330.0),
    (50.0, 400.0),
    (200.0, 220.0),
];
const N: usize = 200;

/// Spread of every range at grid node k (row-major, x_n outer), +∞ where not carried.
fn node(p: &Params, spec: &MapSpec, k: usize) -> [f64; 5] {
    let last = (N - 1) as f64;
    let (u, v) = ((k % N) as f64 / last, (k / N) as f64 / last);
    let q = Params {
        km: spec.km_at(u),
        xn: spec.xn_at(v),
        ..*p
    };
    let mut out = [f64::INFINITY; 5];
    if let Ok(c) = range_curve(&q, 0.0, 0.0, &MAP_CURVE) {
        for (o, &(lo, hi)) in out.iter_mut().zip(&RANGES) {
            if let Some(g) = super::band::gap_range(&c.curve, lo, hi) {
                *o = g.spread();
            }
        }
    }
    out
}

fn grid(p: &Params) -> Vec<[f64; 5]> {
    let spec = MapSpec::new(1);
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
    let chunk = (N * N).div_ceil(threads);
    std::thread::scope(|s| {
        let handles: Vec<_> = (0..threads)
            .map(|t| {
                let spec = &spec;
                s.spawn(move || {
                    (t * chunk..((t + 1) * chunk).min(N * N))
                        .map(|k| node(p, spec, k))
                        .collect::<Vec<_>>()
                })
            })
            .collect();
        handles
            .into_iter()
            .flat_map(|h| h.join().expect("grid thread"))
            .collect()
    })
}

/// The reference optimum of range r: the three best nodes two cells apart, each
/// polished by a simplex at the design's resolution.
fn reference(p: &Params, g: &[[f64; 5]], r: usize) -> f64 {
    let spec = MapSpec::new(1);
    let (lo, hi) = RANGES[r];
    let mut order: Vec<usize> = (0..N * N).filter(|&k| g[k][r].is_finite()).collect();
    order.sort_by(|&a, &b| g[a][r].total_cmp(&g[b][r]));
    let mut starts: Vec<usize> = Vec::new();
    for k in order {
        let far = |s: &usize| (k % N).abs_diff(s % N).max((k / N).abs_diff(s / N)) >= 2;
        if starts.iter().all(far) {
            starts.push(k);
        }
        if starts.len() == 3 {
            break;
        }
    }
    let last = (N - 1) as f64;
    let mut f = |x: [f64; 2]| {
        let q = Params {
            km: spec.km_at(x[0]),
            xn: spec.xn_at(x[1]),
            ..*p
        };
        range_spread(&q, lo, hi, &DESIGN_CURVE)
    };
    starts
        .iter()
        .map(|&k| {
            let x0 = [(k % N) as f64 / last, (k / N) as f64 / last];
            let first = nelder_mead(&mut f, x0, 2.0 / last, 1e-5, 200);
            nelder_mead(&mut f, first.0, 1.0 / last, 1e-5, 150)
                .1
                .min(first.1)
        })
        .fold(f64::INFINITY, f64::min)
}

#[test]
fn design_is_within_one_percent_of_a_dense_reference_on_five_load_ranges() {
    let p = Params::default();
    let g = grid(&p);
    let mut worst: f64 = 0.0;
    for (r, &(lo, hi)) in RANGES.iter().enumerate() {
        let reference = reference(&p, &g, r);
        let req = DesignRequest {
            load_min: lo,
            load_max: hi,
            ..DesignRequest::default()
        };
        let d = design(&p, &req).expect("a design");
        let ratio = d.spread / reference;
        println!(
            "{lo}-{hi} N: found {:.4} µm (k_m {:.0} N/m, x_n {:.3} µm, {} curves), \
             reference {:.4} µm, ratio {ratio:.4}",
            d.spread * 1e6,
            d.km,
            d.xn * 1e6,
            d.curves,
            reference * 1e6
        );
        worst = worst.max(ratio);
    }
    assert!(worst <= 1.01, "found / reference up to {worst}");
}
