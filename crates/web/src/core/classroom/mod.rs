//! The classroom features' pure logic: embed mode (`?embed=1`), the
//! "Open in Aeropad" link and the `<iframe>` snippet, the "Show as table" toggles, the
//! polite announcement of the operating point after a slider stops moving, and which
//! chart an SVG download is for. The DOM side is `shell::classroom`.

use crate::core::lab::n_per_um;
use aeropad_charts::{ChartKind, StepKind};
use aeropad_model::CurvePoint;

pub mod text;
pub mod update;

/// The query key of embed mode (`?embed=1`).
pub const EMBED_KEY: &str = "embed";

/// Size of the iframe in the embed snippet \[CSS px\] (the four charts and two sliders).
pub const EMBED_SIZE: (u32, u32) = (800, 900);

/// Every chart that can be downloaded as SVG.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SvgChart {
    /// A steady chart.
    Steady(ChartKind),
    /// A chart of the step-force lab.
    Step(StepKind),
    /// The dynamic stiffness chart.
    DynStiff,
    /// The schematic at the operating point.
    Schematic,
    /// The design map.
    Map,
    /// The pressure map.
    Pressure,
}

impl SvgChart {
    /// The file name stem, e.g. `load`, `step-gap`, `dynstiff`, `schematic`.
    pub fn name(self) -> String {
        match self {
            SvgChart::Steady(k) => k.name().to_string(),
            SvgChart::Step(k) => format!("step-{}", step_name(k)),
            SvgChart::DynStiff => "dynstiff".into(),
            SvgChart::Schematic => "schematic".into(),
            SvgChart::Map => "map".into(),
            SvgChart::Pressure => "pressure".into(),
        }
    }

    /// The download's file name: `aeropad-<name>.svg`.
    pub fn file_name(self) -> String {
        format!("aeropad-{}.svg", self.name())
    }

    /// Every chart, steady ones first.
    pub fn all() -> Vec<SvgChart> {
        ChartKind::ALL
            .into_iter()
            .map(SvgChart::Steady)
            .chain(StepKind::ALL.into_iter().map(SvgChart::Step))
            .chain([
                SvgChart::DynStiff,
                SvgChart::Schematic,
                SvgChart::Map,
                SvgChart::Pressure,
            ])
            .collect()
    }
}

fn step_name(k: StepKind) -> &'static str {
    match k {
        StepKind::Gap => "gap",
        StepKind::P1 => "p1",
        StepKind::X => "x",
        StepKind::Flow => "flow",
    }
}

/// A chart with a text description (`#desc-<name>`, its canvas's `aria-describedby`)
/// and a "Show as table" view (`#table-toggle-<name>`, `#table-<name>`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Described {
    /// A steady chart.
    Steady(ChartKind),
    /// The design map.
    Map,
    /// The pressure map.
    Pressure,
}

impl Described {
    /// Every such chart: the steady ones in page order, then the pressure map and the
    /// design map.
    pub const ALL: [Described; 6] = [
        Described::Steady(ChartKind::Load),
        Described::Steady(ChartKind::Flow),
        Described::Steady(ChartKind::Membrane),
        Described::Steady(ChartKind::Stiffness),
        Described::Pressure,
        Described::Map,
    ];

    /// The name in its elements' ids: `load`, …, `pressure`, `map`.
    pub fn name(self) -> &'static str {
        match self {
            Described::Steady(k) => k.name(),
            Described::Map => "map",
            Described::Pressure => "pressure",
        }
    }
}

/// A classroom message (one `Msg::Classroom` variant carries it).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ClassMsg {
    /// "Copy embed code" was pressed.
    CopyEmbed,
    /// A chart's "Show as table" toggle (index in [`Described::ALL`]).
    ToggleTable(usize),
    /// An SVG download button.
    ExportSvg(SvgChart),
    /// A slider stopped moving (its `change` event).
    Settled,
}

/// What the DOM side must do for the classroom features.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum ClassEffect {
    /// Copy the embed snippet of the current state.
    CopyEmbed,
    /// Show the tables whose flag is set (and refresh their rows).
    Tables,
    /// Download this chart as SVG.
    Svg(SvgChart),
    /// Say this in the polite live region.
    Announce(String),
}

/// The classroom part of the page's state.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct ClassState {
    /// Which charts show their table, in [`Described::ALL`] order.
    pub tables: [bool; Described::ALL.len()],
    /// A slider stopped moving while the answer was not in yet: announce when it is.
    pub announce_pending: bool,
}

/// Whether a query string (with or without `?`) asks for embed mode (`embed=1`,
/// `embed=true` or a bare `embed`).
pub fn embed_requested(query: &str) -> bool {
    query
        .trim_start_matches('?')
        .split('&')
        .filter_map(|pair| {
            let (k, v) = pair.split_once('=').unwrap_or((pair, "1"));
            (k == EMBED_KEY).then_some(v)
        })
        .any(|v| matches!(v, "1" | "true"))
}

/// `base` (the page's address without query or hash) with `query` (no `?`).
pub fn page_href(base: &str, query: &str) -> String {
    if query.is_empty() {
        base.to_string()
    } else {
        format!("{base}?{query}")
    }
}

/// `query` (no `?`, the state's) with `embed=1` in front.
pub fn embed_query(query: &str) -> String {
    if query.is_empty() {
        format!("{EMBED_KEY}=1")
    } else {
        format!("{EMBED_KEY}=1&{query}")
    }
}

/// Text safe inside a double-quoted HTML attribute.
fn attr_escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('"', "&quot;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// The `<iframe>` snippet that embeds the page at `base` with the state `query`.
pub fn embed_snippet(base: &str, query: &str) -> String {
    let (w, h) = EMBED_SIZE;
    format!(
        "<iframe src=\"{}\" title=\"Aeropad\" width=\"{w}\" height=\"{h}\"></iframe>",
        attr_escape(&page_href(base, &embed_query(query)))
    )
}

/// The live region's sentence for the operating point `p`.
pub fn announcement(p: &CurvePoint) -> String {
    let k = if p.fold || !p.stiffness.is_finite() {
        "infinite (fold)".to_string()
    } else {
        n_per_um(p.stiffness)
    };
    format!(
        "Operating point: gap {} µm, stiffness {k}.",
        crate::core::fmt::sig(p.h * 1e6, 3)
    )
}

#[cfg(test)]
mod tests;
