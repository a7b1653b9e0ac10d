//! Write the synthetic rig data under `tests/data/`: equilibria of a known parameter set
//! (the truth is in each file's comment lines) with seeded Gaussian noise.
//! Run: `cargo run -p aeropad-fit --example make_rig_data` (from the repository root).

use aeropad_fit::synth::{
    folded_truth, measurements, rig_sampling, rig_truth, sample_curve, to_csv, RIG_SD_FLOW,
    RIG_SD_H_UM,
};
use aeropad_fit::Quantity;
use aeropad_model::Params;
use rand::rngs::StdRng;
use rand::SeedableRng;
use rand_distr::{Distribution, Normal};
use std::path::Path;

/// One data set: file, truth, whether the flow is measured, stable points only, seed.
struct Set {
    file: &'static str,
    truth: Params,
    with_flow: bool,
    stable_only: bool,
    seed: u64,
}

fn write(dir: &Path, set: &Set) -> Result<(), Box<dyn std::error::Error>> {
    let points = sample_curve(&set.truth, &rig_sampling(set.stable_only))?;
    let mut rng = StdRng::seed_from_u64(set.seed);
    let gap = Normal::new(0.0, RIG_SD_H_UM)?;
    let flow = Normal::new(0.0, RIG_SD_FLOW)?;
    let data = measurements(&set.truth, &points, set.with_flow, |q| match q {
        Quantity::Gap => gap.sample(&mut rng),
        _ => flow.sample(&mut rng),
    });
    let t = &set.truth;
    let truth = format!(
        "truth: km = {} N/m, xn = {} um, xbp = {} um, other parameters the defaults",
        t.km,
        t.xn * 1e6,
        t.xbp * 1e6
    );
    let noise = format!(
        "noise: h_um sd {RIG_SD_H_UM}{}, seed {}; loads exact",
        if set.with_flow {
            format!(", flow_nl_min sd {RIG_SD_FLOW}")
        } else {
            String::new()
        },
        set.seed
    );
    let comments = [
        "Synthetic rig data made by the Aeropad model itself (cargo run -p aeropad-fit --example make_rig_data)",
        truth.as_str(),
        noise.as_str(),
    ];
    std::fs::write(dir.join(set.file), to_csv(&data, &comments))?;
    println!("{}: {} points", set.file, data.len());
    Ok(())
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../tests/data");
    std::fs::create_dir_all(&dir)?;
    let sets = [
        Set {
            file: "rig_gap_flow.csv",
            truth: rig_truth(),
            with_flow: true,
            stable_only: false,
            seed: 11,
        },
        Set {
            file: "rig_gap_only.csv",
            truth: rig_truth(),
            with_flow: false,
            stable_only: false,
            seed: 12,
        },
        Set {
            file: "rig_folded.csv",
            truth: folded_truth(),
            with_flow: true,
            stable_only: false,
            seed: 13,
        },
    ];
    for set in &sets {
        write(&dir, set)?;
    }
    Ok(())
}
