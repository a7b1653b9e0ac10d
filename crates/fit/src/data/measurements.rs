//! A parsed measurement file: the load per row and the measured series.

use serde::Serialize;

/// A measured quantity the model predicts (the load is the independent variable).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Quantity {
    /// Gap h \[µm\].
    Gap,
    /// Air consumption Q \[Nl/min\] (ANR, the gas of the parameters).
    Flow,
    /// Valve chamber pressure P1, absolute \[MPa\] (`p1_mpa`) or \[Pa\] (`p1_pa`).
    P1,
    /// Membrane–nozzle distance x \[µm\].
    X,
}

impl Quantity {
    /// Every predicted quantity, in the order a report lists them.
    pub const ALL: [Quantity; 4] = [Quantity::Gap, Quantity::Flow, Quantity::P1, Quantity::X];

    /// Whether a measured value must be ≥ 0: an absolute pressure (the gap must even
    /// be > 0). A measured flow near zero may read slightly negative (a meter's offset
    /// or noise) and x is a signed position, so those are not checked.
    pub fn non_negative(self) -> bool {
        matches!(self, Quantity::P1)
    }
}

/// One measured column: its name in the file, its unit and scale, values and
/// (optionally) per-row standard deviations, in the file's unit.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Series {
    /// What it measures.
    pub quantity: Quantity,
    /// Column name as in the file (`h_um`, `p1_pa`, …): also the key of its residual RMS.
    pub column: &'static str,
    /// Display unit (`µm`, `Nl/min`, `MPa`, `Pa`).
    pub unit: &'static str,
    /// Display value = SI value × this (1e6 for µm, 1e-6 for MPa, 1 for Pa); for the
    /// flow, whose display unit depends on the gas, 1 (it is converted by the model's
    /// [`aeropad_model::params::AIR_CONSUMPTION`]).
    pub per_si: f64,
    /// Measured values (display unit), one per row.
    pub values: Vec<f64>,
    /// Standard deviations (display unit) from `<column>_sd`, if the file has them.
    pub sd: Option<Vec<f64>>,
}

/// A parsed measurement file.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Measurements {
    /// Measured external loads \[N\], one per row.
    pub load: Vec<f64>,
    /// Their standard deviations \[N\] (`load_n_sd`), if given.
    pub load_sd: Option<Vec<f64>>,
    /// The measured outputs: the gap first, then those of the optional columns present.
    pub series: Vec<Series>,
    /// Columns of the header that were not used (named in the warning).
    pub ignored: Vec<String>,
}

impl Measurements {
    /// Number of operating points (data rows).
    pub fn len(&self) -> usize {
        self.load.len()
    }

    /// Whether there are no rows.
    pub fn is_empty(&self) -> bool {
        self.load.is_empty()
    }

    /// Number of residuals of a fit: rows × measured output columns.
    pub fn residual_count(&self) -> usize {
        self.len() * self.series.len()
    }

    /// The series of `quantity`, if measured.
    pub fn series_of(&self, quantity: Quantity) -> Option<&Series> {
        self.series.iter().find(|s| s.quantity == quantity)
    }

    /// Human-readable warnings (one line each): the ignored columns.
    pub fn warnings(&self) -> Vec<String> {
        if self.ignored.is_empty() {
            Vec::new()
        } else {
            vec![format!(
                "ignored column{} not used by the fit: {}",
                if self.ignored.len() == 1 { "" } else { "s" },
                self.ignored.join(", ")
            )]
        }
    }
}
