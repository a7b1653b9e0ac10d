//! Print every quantity at a step state, for writing a lesson:
//! `cargo run --release -p aeropad-lessons --example quantities -- '{"preset":"fig11","load_n":120}'`
//! (the argument is a step's `state` object; tuning thresholds are included only with
//! `--tune`, as they take a second or so).

use aeropad_lessons::{quantities_at, Group, StepState};
use std::collections::BTreeSet;
use std::process::ExitCode;

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let tune = args.iter().any(|a| a == "--tune");
    let Some(json) = args.iter().find(|a| !a.starts_with("--")) else {
        eprintln!("usage: quantities '<state JSON>' [--tune]");
        return ExitCode::from(2);
    };
    let state: StepState = match serde_json::from_str(json) {
        Ok(s) => s,
        Err(e) => {
            eprintln!("state: {e}");
            return ExitCode::from(2);
        }
    };
    let mut groups: BTreeSet<Group> = [
        Group::Params,
        Group::Point,
        Group::Curve,
        Group::Stability,
        Group::Lab,
        Group::Passive,
    ]
    .into();
    if tune {
        groups.extend([Group::TuneKm, Group::TuneXn]);
    }
    match quantities_at(&state, &groups) {
        Ok(q) => {
            for (k, v) in q.numbers.iter().filter(|(k, _)| !k.starts_with("p_")) {
                println!("{k} = {v}");
            }
            for (k, v) in &q.words {
                println!("{k} = {v}");
            }
            for (k, v) in &q.unavailable {
                println!("{k}: unavailable ({v})");
            }
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("{e}");
            ExitCode::from(1)
        }
    }
}
