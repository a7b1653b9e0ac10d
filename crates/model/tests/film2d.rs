//! The 2-D Reynolds film (FILM2D.md): grid convergence, the deep-groove limit, mass
//! balance, quarter = whole pad, a 1-D closed form, and the 2-D steady curves.

use aeropad_model::circuit::Circuit;
use aeropad_model::film2d::*;
use aeropad_model::*;
use std::time::Instant;

const P1: f64 = 0.45e6;
const H: f64 = 12e-6;

#[test]
fn scratch() {
    let p = Params::default();
    for cell in [0.5e-3, 0.25e-3, 0.125e-3] {
        let t = Instant::now();
        let s = solve_field(&p, P1, H, cell).expect("solve");
        println!(
            "cell {cell:e} F {} G {} p2s {} p2l {} L2d {} Lp {} out {} t {:?}",
            s.load, s.flow, s.p2_short, s.p2_long, s.l_2d, s.l_paper, s.edge_outflow, t.elapsed()
        );
    }
    let c = Circuit::new(&p).unwrap();
    let st = c.pad_state(P1, H).unwrap();
    println!("lumped F {} G {} p2 {}", st.load, st.g, st.p2);
}
