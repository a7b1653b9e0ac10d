//! The weighted residuals of a parameter set: for each data row and each measured
//! column, (measured − predicted) / σ, with σ² = σ_col² + (dq/dF · σ_F)² when the load
//! has an uncertainty (`load_n_sd`: the effective-variance method, Orear 1982), where
//! dq/dF is the slope of the quantity along the curve at the equilibrium.

use crate::bounds::Bound;
use crate::data::Measurements;
use crate::predict::{slope_of, value_of, window_for, ModelCurve, Prediction};
use aeropad_model::{CurveOptions, Params};
use nalgebra::DVector;

/// Weighted residual of every row where no curve could be traced at all (the pad never
/// lifts, or invalid parameters): far above any fit, so a step there is rejected.
pub const PENALTY: f64 = 1e4;

/// The data, the fixed parameters and the current weights of a fit.
#[derive(Debug, Clone)]
pub struct Problem {
    /// Fixed parameters (the fitted keys are overwritten).
    pub base: Params,
    /// The fitted keys with their bounds, in fit order.
    pub bounds: Vec<Bound>,
    /// The measurements.
    pub data: Measurements,
    /// Column standard deviations per series and row (display units).
    pub sigma: Vec<Vec<f64>>,
    /// Whether the load's uncertainty enters a series' weights (false where that
    /// series' noise is estimated from its residuals, which then holds all the scatter).
    pub load_into: Vec<bool>,
    /// Curve resolution for this data.
    pub opts: CurveOptions,
}

/// The evaluation of one parameter set: predictions per row (None if no curve).
#[derive(Debug, Clone)]
pub struct Evaluation {
    /// The parameters.
    pub params: Params,
    /// One prediction per row; `None` when no curve could be traced.
    pub rows: Option<Vec<Prediction>>,
}

impl Problem {
    /// A problem with first-pass weights: given `_sd` where present, else 1 % of the
    /// column's root mean square (scale-free; replaced by the estimate from residuals).
    pub fn new(base: Params, bounds: Vec<Bound>, data: Measurements) -> Problem {
        let n = data.len();
        let sigma = data
            .series
            .iter()
            .map(|s| match &s.sd {
                Some(sd) => sd.clone(),
                None => vec![first_pass_sigma(&s.values); n],
            })
            .collect();
        let load_into = data.series.iter().map(|s| s.sd.is_some()).collect();
        let gaps = &data.series[0].values;
        let per_si = data.series[0].per_si;
        let h_min = gaps.iter().copied().fold(f64::INFINITY, f64::min) / per_si;
        let h_max = gaps.iter().copied().fold(0.0, f64::max) / per_si;
        Problem {
            base,
            bounds,
            opts: window_for(h_min, h_max),
            data,
            sigma,
            load_into,
        }
    }

    /// Number of fitted parameters.
    pub fn dims(&self) -> usize {
        self.bounds.len()
    }

    /// Number of residuals.
    pub fn len(&self) -> usize {
        self.data.residual_count()
    }

    /// The parameters with the fitted keys at display values `theta`.
    pub fn params_at(&self, theta: &[f64]) -> Params {
        let mut p = self.base;
        for (b, &t) in self.bounds.iter().zip(theta) {
            (b.key.set)(&mut p, b.key.to_si(t));
        }
        p
    }

    /// Display values of unbounded coordinates `z`.
    pub fn theta_of(&self, z: &[f64]) -> Vec<f64> {
        self.bounds
            .iter()
            .zip(z)
            .map(|(b, &z)| b.theta(z))
            .collect()
    }

    /// Trace the curve of `theta` and predict every row.
    pub fn evaluate(&self, theta: &[f64]) -> Evaluation {
        let params = self.params_at(theta);
        let rows = params
            .validate()
            .ok()
            .and_then(|()| ModelCurve::trace(&params, &self.opts).ok())
            .filter(|c| !c.is_empty())
            .and_then(|c| {
                let gap = &self.data.series[0];
                (0..self.data.len())
                    .map(|r| c.at(self.data.load[r], gap.values[r] / gap.per_si))
                    .collect::<Option<Vec<_>>>()
            });
        Evaluation { params, rows }
    }

    /// Raw residuals measured − predicted (display units), series-major per row:
    /// index `row × series + s`. `None` without a curve.
    pub fn raw_residuals(&self, ev: &Evaluation) -> Option<Vec<f64>> {
        let rows = ev.rows.as_ref()?;
        let mut out = Vec::with_capacity(self.len());
        for (r, pred) in rows.iter().enumerate() {
            for s in &self.data.series {
                out.push(s.values[r] - value_of(s, &ev.params, &pred.point));
            }
        }
        Some(out)
    }

    /// Weighted residuals of `ev` (the [`PENALTY`] vector without a curve).
    pub fn weighted(&self, ev: &Evaluation) -> DVector<f64> {
        let Some(raw) = self.raw_residuals(ev) else {
            return DVector::from_element(self.len(), PENALTY);
        };
        let rows = ev.rows.as_ref().expect("raw residuals imply rows");
        let ns = self.data.series.len();
        DVector::from_fn(self.len(), |i, _| {
            let (r, s) = (i / ns, i % ns);
            raw[i] / self.sigma_eff(s, r, &ev.params, &rows[r])
        })
    }

    /// Weighted residuals at display values `theta`.
    pub fn weighted_at(&self, theta: &[f64]) -> DVector<f64> {
        self.weighted(&self.evaluate(theta))
    }

    /// The effective standard deviation of series `s` at row `r`.
    fn sigma_eff(&self, s: usize, r: usize, params: &Params, pred: &Prediction) -> f64 {
        let sigma = self.sigma[s][r];
        match (&self.data.load_sd, self.load_into[s]) {
            (Some(sd_f), true) => {
                let slope = slope_of(&self.data.series[s], params, pred);
                (sigma * sigma + (slope * sd_f[r]).powi(2)).sqrt()
            }
            _ => sigma,
        }
    }
}

/// 1 % of the root mean square of `values` (1e-12 for an all-zero column).
fn first_pass_sigma(values: &[f64]) -> f64 {
    let ms = values.iter().map(|v| v * v).sum::<f64>() / values.len().max(1) as f64;
    (0.01 * ms.sqrt()).max(1e-12)
}
