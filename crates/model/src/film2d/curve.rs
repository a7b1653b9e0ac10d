//! The steady characteristic with the 2-D film in place of eq 9–10: the lumped
//! model's P1 sweep (for each P1 the gap where G_pad(P1, h) = G1(P1)), zones, folds
//! (sign changes of D) and the eq 24 stiffness from finite-difference partials of the
//! film. Dynamics stay lumped.
//!
//! Speed: the film's responses depend on h alone, so they are factored once per node of
//! a uniform grid in ln h (spacing [`LN_H_STEP`], filled lazily) and interpolated between
//! nodes (Catmull–Rom, C¹, on h³-scaled responses, which vary only through the ratio of
//! groove to land conductance); every gap solve and every partial then costs a few
//! 2-unknown Newton solves and no factorisation.

use super::response::{OrificeState, Responses};
use super::{Film, Film2d, Film2dError, DEFAULT_CELL};
use crate::error::SolveError;
use crate::linear::{partials_at_state, OperatingState};
use crate::params::Params;
use crate::steady::{solve_curve, CurveOptions, CurvePoint, SteadyCurve, Tracer, Zone};

/// Spacing of the cached factorisations in ln h.
pub const LN_H_STEP: f64 = 0.15;

/// The steady curve of `params` with the chosen film. `Film::Reynolds` uses the 2-D
/// film on the default 0.25 mm grid; the dynamics of either stay lumped.
pub fn curve_with_film(
    params: &Params,
    opts: &CurveOptions,
    film: Film,
) -> Result<SteadyCurve, Film2dError> {
    match film {
        Film::Lumped => Ok(solve_curve(params, opts)?),
        Film::Reynolds => FilmCurve::new(params, DEFAULT_CELL, opts)?.curve(opts),
    }
}

/// Traces curves with the 2-D film, caching the film's factorisations over h.
#[derive(Debug)]
pub struct FilmCurve {
    /// The film.
    pub film: Film2d,
    pub(super) tracer: Tracer,
    t0: f64,
    samples: Vec<Option<(Responses, [[f64; 2]; 2])>>,
}

impl FilmCurve {
    /// Validate and set up the cache for gaps 0.6 h_min … 2 h_max of `opts`.
    pub fn new(params: &Params, cell: f64, opts: &CurveOptions) -> Result<Self, Film2dError> {
        let film = Film2d::new(params, cell, false)?;
        let tracer = Tracer::new(params)?;
        let t0 = (0.6 * opts.h_min).ln() - LN_H_STEP;
        let t1 = (2.0 * opts.h_max).ln() + LN_H_STEP;
        let n = ((t1 - t0) / LN_H_STEP).ceil() as usize + 1;
        Ok(FilmCurve {
            film,
            tracer,
            t0,
            samples: vec![None; n],
        })
    }

    fn sample(&mut self, i: usize) -> Result<&(Responses, [[f64; 2]; 2]), SolveError> {
        if self.samples[i].is_none() {
            let h = (self.t0 + i as f64 * LN_H_STEP).exp();
            let r = self.film.responses(h).map_err(|e| match e {
                Film2dError::Solve(s) => s,
                _ => SolveError::OutOfDomain { what: "gap" },
            })?;
            // Scale by h³ (the land's conductance): what is left varies smoothly.
            let scaled = Responses {
                h,
                cols: r.cols.map(|c| c.iter().map(|v| v * h.powi(3)).collect()),
            };
            let m = scaled.pocket_matrix(&self.film.grid);
            self.samples[i] = Some((scaled, m));
        }
        Ok(self.samples[i].as_ref().expect("filled above"))
    }

    /// Interpolation stencil of gap h: first sample index and the four weights.
    fn stencil(&self, h: f64) -> Result<(usize, [f64; 4]), SolveError> {
        let x = (h.ln() - self.t0) / LN_H_STEP;
        let i = x.floor();
        if !(i >= 1.0 && (i as usize) + 2 < self.samples.len()) {
            return Err(SolveError::OutOfDomain {
                what: "gap outside the 2-D film's cached range",
            });
        }
        let s = x - i;
        let (s2, s3) = (s * s, s * s * s);
        let w = [
            0.5 * (-s + 2.0 * s2 - s3),
            0.5 * (2.0 - 5.0 * s2 + 3.0 * s3),
            0.5 * (s + 4.0 * s2 - 3.0 * s3),
            0.5 * (-s2 + s3),
        ];
        Ok((i as usize - 1, w))
    }

    /// Pocket matrix at gap h \[Pa² s/kg\], interpolated.
    fn pocket_matrix(&mut self, h: f64) -> Result<[[f64; 2]; 2], SolveError> {
        let (i0, w) = self.stencil(h)?;
        let mut m = [[0.0; 2]; 2];
        for (k, wk) in w.iter().enumerate() {
            let s = self.sample(i0 + k)?.1;
            for (row, srow) in m.iter_mut().zip(s) {
                for (v, sv) in row.iter_mut().zip(srow) {
                    *v += wk * sv / h.powi(3);
                }
            }
        }
        Ok(m)
    }

    /// The film's responses at gap h, interpolated.
    pub fn responses(&mut self, h: f64) -> Result<Responses, SolveError> {
        let (i0, w) = self.stencil(h)?;
        let n = self.film.grid.kind.len();
        let mut cols = [vec![0.0; n], vec![0.0; n]];
        for (k, wk) in w.iter().enumerate() {
            let s = &self.sample(i0 + k)?.0;
            for (c, sc) in cols.iter_mut().zip(&s.cols) {
                for (v, sv) in c.iter_mut().zip(sc) {
                    *v += wk * sv / h.powi(3);
                }
            }
        }
        Ok(Responses { h, cols })
    }

    /// Orifice state at (P1, h) from the interpolated pocket matrix.
    pub fn state(&mut self, p1: f64, h: f64) -> Result<OrificeState, SolveError> {
        let m = self.pocket_matrix(h)?;
        super::response::orifice_flows(&self.film.c, p1, h, &m)
    }

    /// (G_pad, F) at (P1, h) \[kg/s, N\].
    fn flow_load(&mut self, p1: f64, h: f64) -> Result<(f64, f64), SolveError> {
        let r = self.responses(h)?;
        self.flow_load_with(&r, p1)
    }

    /// (G_pad, F) at P1 with the responses `r` at their gap \[kg/s, N\].
    fn flow_load_with(&self, r: &Responses, p1: f64) -> Result<(f64, f64), SolveError> {
        let m = r.pocket_matrix(&self.film.grid);
        let s = super::response::orifice_flows(&self.film.c, p1, r.h, &m)?;
        Ok((Film2d::pad_flow(&s), self.film.load(r, &s)))
    }

    /// The gap that carries flow `g` from feed pressure `p1`, bracketed around `guess`.
    fn gap_for_flow(&mut self, p1: f64, g: f64, guess: f64) -> Result<f64, SolveError> {
        // The cached range of ln h (the stencil needs a sample either side).
        let lim_lo = self.t0 + LN_H_STEP * (1.0 + 1e-9);
        let lim_hi = self.t0 + LN_H_STEP * ((self.samples.len() - 3) as f64 + 1.0 - 1e-9);
        let outside = SolveError::OutOfDomain {
            what: "the gap for this flow is outside the 2-D film's cached range",
        };
        let mut resid = |t: f64| -> Result<f64, SolveError> {
            Ok(Film2d::pad_flow(&self.state(p1, t.exp())?) / g - 1.0)
        };
        let t = if guess.is_finite() && guess > 0.0 {
            guess.ln()
        } else {
            (1e-5f64).ln()
        };
        let t = t.clamp(lim_lo + 0.05, lim_hi - 0.05);
        let (mut lo, mut hi) = (t - 0.05, t + 0.05);
        let (mut rlo, mut rhi) = (resid(lo)?, resid(hi)?);
        let mut widen = 0.1;
        while rlo > 0.0 {
            if lo <= lim_lo {
                return Err(outside);
            }
            (hi, rhi) = (lo, rlo);
            lo = (lo - widen).max(lim_lo);
            widen *= 2.0;
            rlo = resid(lo)?;
        }
        widen = 0.1;
        while rhi < 0.0 {
            if hi >= lim_hi {
                return Err(outside);
            }
            (lo, rlo) = (hi, rhi);
            hi = (hi + widen).min(lim_hi);
            widen *= 2.0;
            rhi = resid(hi)?;
        }
        let mut err = None;
        let t = crate::roots::brent_with(
            &mut |t: f64| match resid(t) {
                Ok(v) => v,
                Err(e) => {
                    err = Some(e);
                    f64::NAN
                }
            },
            lo,
            rlo,
            hi,
            rhi,
            1e-13,
        )
        .map_err(|_| SolveError::NoConvergence {
            what: "gap for the nozzle flow (2-D film)",
        })?;
        if let Some(e) = err {
            return Err(e);
        }
        Ok(t.exp())
    }

    /// The equilibrium at valve pressure `p1` (`regulating` overrides eq 2 as in the
    /// lumped sweep).
    pub fn point_at_p1(
        &mut self,
        p1: f64,
        h_guess: f64,
        regulating: Option<bool>,
    ) -> Result<CurvePoint, SolveError> {
        let c = self.film.c;
        let (x, reg) = c.x_of_p1(p1);
        let reg = regulating.unwrap_or(reg);
        let g1 = c.g1(p1, x).g;
        let h = self.gap_for_flow(p1, g1, h_guess)?;
        let r = self.responses(h)?;
        let s = super::response::orifice_flows(&c, p1, h, &r.pocket_matrix(&self.film.grid))?;
        let load = self.film.load(&r, &s);
        let p0 = self.film.p0_mean(&r, &s);
        let p2 = 0.5 * (s.p2[0] + s.p2[1]);
        // Central differences: 1e-4 in ln h, 1e-6 relative in P1.
        let eh = 1e-4f64;
        let (gp, fp) = self.flow_load(p1, h * eh.exp())?;
        let (gm, fm) = self.flow_load(p1, h * (-eh).exp())?;
        let dh = h * (eh.exp() - (-eh).exp());
        let dp = 1e-6 * p1;
        let (gpp, fpp) = self.flow_load_with(&r, p1 + dp)?;
        let (gpm, fpm) = self.flow_load_with(&r, p1 - dp)?;
        let (dg_dh, df_dh) = ((gp - gm) / dh, (fp - fm) / dh);
        let (dg_dp1, df_dp1) = ((gpp - gpm) / (2.0 * dp), (fpp - fpm) / (2.0 * dp));
        let at = OperatingState {
            p1,
            p2: p2.min(p1),
            h,
            x,
            regulating: reg,
        };
        let valve = partials_at_state(&c, &at);
        let denominator = dg_dp1 - valve.dg1_dp1 - valve.dg1_dx * valve.dx_dp1;
        let k_valve = if denominator == 0.0 {
            f64::INFINITY
        } else {
            df_dp1 * dg_dh / denominator
        };
        let pt = CurvePoint {
            p1,
            p2,
            p0,
            h,
            x,
            load,
            flow: g1,
            stiffness: -df_dh + k_valve,
            k_passive: -df_dh,
            k_valve,
            denominator,
            zone: if reg { Zone::Regulation } else { Zone::Bypass },
            fold: false,
        };
        if !pt.is_finite_except_fold() {
            return Err(SolveError::OutOfDomain {
                what: "2-D film point not resolvable in double precision",
            });
        }
        Ok(pt)
    }
}
