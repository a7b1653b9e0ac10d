//! One Levenberg–Marquardt run in the unbounded coordinates z, by the
//! `levenberg-marquardt` crate (MINPACK's lmder: trust region with variable scaling
//! from the Jacobian's column norms). Its Jacobian is by forward differences in z with
//! step [`DZ`].

use crate::problem::Problem;
use levenberg_marquardt::{LeastSquaresProblem, LevenbergMarquardt};
use nalgebra::{DMatrix, DVector, Dyn, Owned};
use std::cell::Cell;

/// Forward-difference step in z. dθ = θ'(z)·DZ is at most 1.7e-6 relative for a log
/// key over three decades (θ' ≤ ln(hi/lo)/4) and 1e-6 × range/4 for a linear one: far
/// above the model's rounding (its equilibria are solved to f64 resolution, ~1e-14),
/// far below the curvature scale of the residuals.
pub const DZ: f64 = 1e-6;

/// Most residual evaluations of one run, per (parameter + 1).
const PATIENCE: usize = 60;

/// The problem in z, as the crate wants it.
struct InZ<'a> {
    problem: &'a Problem,
    z: DVector<f64>,
    r: DVector<f64>,
    evaluations: Cell<usize>,
}

impl InZ<'_> {
    fn residuals_at(&self, z: &DVector<f64>) -> DVector<f64> {
        self.evaluations.set(self.evaluations.get() + 1);
        self.problem
            .weighted_at(&self.problem.theta_of(z.as_slice()))
    }
}

impl LeastSquaresProblem<f64, Dyn, Dyn> for InZ<'_> {
    type ResidualStorage = Owned<f64, Dyn>;
    type JacobianStorage = Owned<f64, Dyn, Dyn>;
    type ParameterStorage = Owned<f64, Dyn>;

    fn set_params(&mut self, z: &DVector<f64>) {
        self.z.copy_from(z);
        self.r = self.residuals_at(z);
    }

    fn params(&self) -> DVector<f64> {
        self.z.clone()
    }

    fn residuals(&self) -> Option<DVector<f64>> {
        Some(self.r.clone())
    }

    fn jacobian(&self) -> Option<DMatrix<f64>> {
        let (m, p) = (self.r.len(), self.z.len());
        let mut j = DMatrix::zeros(m, p);
        for k in 0..p {
            let mut z = self.z.clone();
            z[k] += DZ;
            let col = (self.residuals_at(&z) - &self.r) / DZ;
            j.set_column(k, &col);
        }
        Some(j)
    }
}

/// Where a run ended.
#[derive(Debug, Clone)]
pub struct RunEnd {
    /// End point in z.
    pub z: Vec<f64>,
    /// Weighted SSR there.
    pub ssr: f64,
    /// Stopped on a convergence test.
    pub converged: bool,
    /// Residual evaluations spent.
    pub evaluations: usize,
}

/// Minimise the weighted SSR of `problem` from `z0`.
pub fn run(problem: &Problem, z0: &[f64]) -> RunEnd {
    let z0 = DVector::from_column_slice(z0);
    let mut start = InZ {
        problem,
        z: z0.clone(),
        r: DVector::zeros(problem.len()),
        evaluations: Cell::new(0),
    };
    start.set_params(&z0);
    let (end, report) = LevenbergMarquardt::new()
        .with_patience(PATIENCE)
        .minimize(start);
    let converged =
        report.termination.was_successful() && end.r.iter().all(|&r| r != crate::problem::PENALTY);
    RunEnd {
        z: end.z.as_slice().to_vec(),
        ssr: end.r.norm_squared(),
        converged,
        evaluations: end.evaluations.get(),
    }
}
