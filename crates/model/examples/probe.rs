use aeropad_model::*;
fn main() {
    let p = Params::default();
    let lin = partials(&p, 12e-6, 0.45e6, 30e-6).unwrap();
    println!("-dF/dh {:.4} N/um  dF/dP1 {:.4e}  dG/dh {:.4e} kg/s/um  dG/dP1 {:.4e} dG1/dP1 {:.4e} dG1/dx {:.4} D {:.4e} k {:.3} N/um",
      lin.k_passive*1e-6, lin.df_dp1, lin.dg_dh*1e-6, lin.dg_dp1, lin.dg1_dp1, lin.dg1_dx, lin.denominator, lin.k*1e-6);
    for xn in [0.0, -10.0, -20.0, -30.0] {
        let pp = Params { xn: xn*1e-6, ..p };
        let t = std::time::Instant::now();
        let c = solve_curve(&pp, &CurveOptions::default()).unwrap();
        let el = t.elapsed();
        println!("xn {xn}: {} pts ({} in window) B {:?} C {:?} folds {:?} in {:?}", c.points.len(), c.count_in_window(&CurveOptions::default()), c.b, c.c, c.folds, el);
        for (i, q) in c.points.iter().enumerate().step_by(c.points.len()/25) {
            println!("  {i:4} p1 {:.4} h {:7.3} F {:7.2} G {:6.2} Nl/min x {:6.2} k {:8.2} {:?}", q.p1*1e-6, q.h*1e6, q.load, q.flow_nl_min, q.x*1e6, q.stiffness*1e-6, q.zone);
        }
        for &i in &c.folds { let q=&c.points[i]; println!("  fold h {:.3} F {:.2}", q.h*1e6, q.load); }
    }
}
