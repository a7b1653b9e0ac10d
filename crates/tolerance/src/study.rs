//! What a tolerance study is: the nominal parameters, a half-width per toleranced key,
//! the distribution, how many parts, the seed, the load range and the spec.

use crate::error::StudyError;
use aeropad_model::design::{check_request, DesignRequest};
use aeropad_model::params::{self, Key, Params, KEYS};
use serde::{Deserialize, Serialize};

/// The most samples a study takes (parts drawn or rows of a samples file).
pub const MAX_SAMPLES: usize = 1_000_000;

/// A tolerance half-width: absolute in the key's display unit, or a share of the nominal.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Width {
    /// Half-width in the key's SI unit (given in display units, converted once).
    Absolute(f64),
    /// Half-width as a fraction of |nominal| (`5%` is 0.05).
    Relative(f64),
}

/// One toleranced key: the part's value is nominal ± half-width.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Tolerance {
    /// The key of [`KEYS`], e.g. `km`.
    pub key: &'static str,
    /// The half-width.
    pub width: Width,
}

impl Tolerance {
    /// The table row of the key.
    pub fn table(&self) -> &'static Key {
        params::key(self.key).unwrap_or_else(|| unreachable!("tolerances hold table keys"))
    }

    /// The half-width in SI units around `nominal` (SI).
    pub fn half_width_si(&self, nominal: f64) -> f64 {
        match self.width {
            Width::Absolute(w) => w,
            Width::Relative(f) => f * nominal.abs(),
        }
    }

    /// The half-width in the key's display unit around the nominal of `params`.
    pub fn half_width_display(&self, params: &Params) -> f64 {
        let k = self.table();
        let w = self.half_width_si((k.get)(params));
        (k.from_si(w) - k.from_si(0.0)).abs()
    }

    /// Parse `KEY=HALF-WIDTH` (`km=5%`, `xn=1`, `dn=±0.01`): absolute in the key's display
    /// unit, or `%` of the nominal; a leading `±` is accepted. Checked against the table
    /// (unknown key, not a number, ≤ 0, a whole-number key) but not yet against a
    /// nominal: [`Study::check`] does that.
    pub fn parse(text: &str) -> Result<Tolerance, StudyError> {
        let syntax = || StudyError::Syntax {
            text: text.chars().take(40).collect(),
        };
        let (name, value) = text.split_once('=').ok_or_else(syntax)?;
        let name = name.trim();
        let key = params::key(name).ok_or_else(|| StudyError::UnknownKey {
            key: name.chars().take(40).collect(),
            known: KEYS.iter().map(|k| k.key).collect::<Vec<_>>().join(", "),
        })?;
        if key.integer {
            return Err(StudyError::WholeNumberKey { key: key.key });
        }
        let v = value.trim();
        let v = v.strip_prefix('±').unwrap_or(v).trim_start();
        let (number, relative) = match v.strip_suffix('%') {
            Some(n) => (n.trim_end(), true),
            None => (v, false),
        };
        let x = key.parse(number).map_err(|_| StudyError::NotANumber {
            key: key.key,
            text: number.chars().take(40).collect(),
        })?;
        if !(x > 0.0) {
            return Err(StudyError::NotPositive {
                key: key.key,
                value: x,
            });
        }
        let width = if relative {
            Width::Relative(x / 100.0)
        } else {
            Width::Absolute((key.to_si(x) - key.to_si(0.0)).abs())
        };
        Ok(Tolerance {
            key: key.key,
            width,
        })
    }
}

/// How a toleranced value is spread over nominal ± half-width.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Dist {
    /// Uniform over nominal ± half-width.
    #[default]
    Uniform,
    /// Normal with σ = half-width / 3 (not truncated: 0.27 % of the parts fall outside
    /// ± half-width); a value beyond the key's allowed range is clipped to it.
    Normal,
}

/// Where the parts come from.
#[derive(Debug, Clone, PartialEq, Default)]
pub enum Source {
    /// Drawn from the tolerances with the study's seed (the default).
    #[default]
    Draw,
    /// Given parameter sets (a samples file): no drawing, no Sobol indices; the
    /// sensitivity is ranked over the listed keys.
    Given {
        /// The keys that vary between the sets (the file's columns).
        keys: Vec<&'static str>,
        /// One full parameter set per part.
        sets: Vec<Params>,
    },
}

/// A tolerance study. SI units inside (loads in N, spec in m).
#[derive(Debug, Clone, PartialEq)]
pub struct Study {
    /// The nominal parameters.
    pub nominal: Params,
    /// The toleranced keys, in the order given (distinct).
    pub tolerances: Vec<Tolerance>,
    /// The distribution of every toleranced key.
    pub dist: Dist,
    /// Parts N (1 ..= [`MAX_SAMPLES`]); ignored for [`Source::Given`].
    pub samples: usize,
    /// Seed of the sample streams.
    pub seed: u64,
    /// Lower end of the load range \[N\].
    pub load_min: f64,
    /// Upper end \[N\].
    pub load_max: f64,
    /// The largest allowed gap spread over the range \[m\].
    pub spec: f64,
    /// Add the Saltelli design for first-order Sobol indices (N·(d + 2) evaluations
    /// instead of N; see [`crate::draw`]). Off: N evaluations, Spearman ranking only.
    pub sobol: bool,
    /// Where the parts come from.
    pub source: Source,
}

impl Study {
    /// A drawn study with the defaults: uniform, 2000 parts, seed 1, Sobol on.
    pub fn new(nominal: Params, tolerances: Vec<Tolerance>, load: (f64, f64), spec: f64) -> Study {
        Study {
            nominal,
            tolerances,
            dist: Dist::Uniform,
            samples: 2000,
            seed: 1,
            load_min: load.0,
            load_max: load.1,
            spec,
            sobol: true,
            source: Source::Draw,
        }
    }

    /// Parts in the study: N drawn, or the given sets.
    pub fn parts(&self) -> usize {
        match &self.source {
            Source::Draw => self.samples,
            Source::Given { sets, .. } => sets.len(),
        }
    }

    /// Rows of the sampling design per part: d + 2 with Sobol (A, B, AB₁ … AB_d), else 1.
    pub fn stride(&self) -> usize {
        if self.sobol_design() {
            self.tolerances.len() + 2
        } else {
            1
        }
    }

    /// Whether the samples follow the Saltelli A/B/AB design.
    pub fn sobol_design(&self) -> bool {
        self.sobol && matches!(self.source, Source::Draw)
    }

    /// Evaluations in all: the indices [`crate::draw`] accepts are `0..total_samples()`.
    pub fn total_samples(&self) -> usize {
        self.parts() * self.stride()
    }

    /// The keys whose sensitivity is ranked: the toleranced ones, or a file's columns.
    pub fn varied_keys(&self) -> Vec<&'static str> {
        match &self.source {
            Source::Draw => self.tolerances.iter().map(|t| t.key).collect(),
            Source::Given { keys, .. } => keys.clone(),
        }
    }

    /// The load range as a design request (its `tol` is the spec).
    pub fn request(&self) -> DesignRequest {
        DesignRequest {
            load_min: self.load_min,
            load_max: self.load_max,
            tol: self.spec,
        }
    }

    /// Check every input (each stage calls it; cheap): nominal parameters, loads, spec,
    /// sample count, and each tolerance against its key's allowed range.
    pub fn check(&self) -> Result<(), StudyError> {
        self.nominal.validate()?;
        if !(self.spec.is_finite() && self.spec > 0.0) {
            return Err(StudyError::Spec {
                value_um: self.spec * 1e6,
            });
        }
        check_request(&self.nominal, &self.request())?;
        if let Source::Given { sets, .. } = &self.source {
            if sets.is_empty() || sets.len() > MAX_SAMPLES {
                return Err(crate::error::FileError::Rows {
                    rows: sets.len(),
                    max: MAX_SAMPLES,
                }
                .into());
            }
            return Ok(());
        }
        if self.samples == 0 || self.samples > MAX_SAMPLES {
            return Err(StudyError::Samples {
                value: self.samples,
                max: MAX_SAMPLES,
            });
        }
        if self.tolerances.is_empty() {
            return Err(StudyError::NoTolerance);
        }
        for (i, t) in self.tolerances.iter().enumerate() {
            if self.tolerances[..i].iter().any(|o| o.key == t.key) {
                return Err(StudyError::Repeated { key: t.key });
            }
            check_width(&self.nominal, t)?;
        }
        Ok(())
    }
}

/// nominal ± half-width must be a positive width inside the key's allowed range (the
/// check [`Study::check`] makes of each tolerance, for a form that checks one box).
pub fn check_tolerance(nominal: &Params, t: &Tolerance) -> Result<(), StudyError> {
    check_width(nominal, t)
}

/// nominal ± half-width must be a positive width inside the key's allowed range.
pub(crate) fn check_width(nominal: &Params, t: &Tolerance) -> Result<(), StudyError> {
    let k = t.table();
    if k.integer {
        return Err(StudyError::WholeNumberKey { key: k.key });
    }
    let x = (k.get)(nominal);
    let w = t.half_width_si(x);
    if !(w.is_finite() && w > 0.0) {
        return Err(StudyError::NotPositive {
            key: k.key,
            value: k.from_si(w) - k.from_si(0.0),
        });
    }
    let (lo, hi) = (k.from_si(x - w), k.from_si(x + w));
    let slack = 1e-9 * k.max.abs().max(k.min.abs()).max(1.0);
    if lo < k.min - slack || hi > k.max + slack {
        return Err(StudyError::TooLarge {
            key: k.key,
            lo,
            hi,
            min: k.min,
            max: k.max,
            unit: k.unit,
        });
    }
    Ok(())
}
