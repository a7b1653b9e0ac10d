//! The one error of every chart: why it could not be drawn (or described).

/// Why a chart could not be drawn.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ChartError {
    /// `Scene::series` is empty.
    #[error("nothing to draw: the scene has no series")]
    NoSeries,
    /// No drawable point has its gap inside `Scene::h_range_um`.
    #[error("{chart} chart: no finite point with the gap in {h_min_um}…{h_max_um} µm")]
    NoData {
        /// Chart name.
        chart: &'static str,
        /// Window lower end \[µm\].
        h_min_um: f64,
        /// Window upper end \[µm\].
        h_max_um: f64,
    },
    /// A range that is not finite, empty or reversed (`axis` names it: `h_range_um`,
    /// `x`, `y`).
    #[error("invalid {axis} range {min}…{max}: it must be finite with min < max")]
    BadRange {
        /// Which range.
        axis: &'static str,
        /// Lower end.
        min: f64,
        /// Upper end.
        max: f64,
    },
    /// `Scene::scale` outside (0, 16].
    #[error("invalid scale {0}: it must be a finite pixel ratio in (0, 16]")]
    BadScale(f64),
    /// The drawing area cannot hold a plot at this scale.
    #[error("drawing area {width}×{height} px is too small for a chart at scale {scale}")]
    AreaTooSmall {
        /// Width \[backend px\].
        width: u32,
        /// Height \[backend px\].
        height: u32,
        /// The scale asked for.
        scale: f64,
    },
    /// A step or dynamic-stiffness scene without any data point.
    #[error("nothing to draw: the run or sweep has no samples")]
    NoSamples,
    /// A scene value that is not usable (`field` names it, e.g. `t_now_s`, `mass_kg`).
    #[error("invalid {field}: {value} ({rule})")]
    BadValue {
        /// The field at fault.
        field: &'static str,
        /// Its value.
        value: f64,
        /// What it must satisfy.
        rule: &'static str,
    },
    /// A per-point list does not match its curve (`what` names it, e.g.
    /// `stability.series[0]`).
    #[error("{what} has {got} entries for a curve of {expected} points")]
    LengthMismatch {
        /// Which list.
        what: String,
        /// Points of the curve.
        expected: usize,
        /// Entries given.
        got: usize,
    },
    /// A grid of values (the pressure map's field) with fewer than 2 × 2 nodes, or
    /// not one value a node.
    #[error("pressure map: {len} values for a {nx} × {ny} grid")]
    GridShape {
        /// Values given.
        len: usize,
        /// Nodes along x.
        nx: usize,
        /// Nodes along y.
        ny: usize,
    },
    /// The model rejected the parameters a scene was built from.
    #[error("parameters: {0}")]
    Model(String),
    /// The drawing backend failed (canvas / SVG error text).
    #[error("drawing backend: {0}")]
    Backend(String),
}
