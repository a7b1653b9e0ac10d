//! The lesson files' types, as serde reads them (one JSON file per lesson in
//! `lessons/`, documented for teachers in `lessons/README.md`). This file uses nothing
//! but serde and std, because the lessons crate's build script includes it too
//! (`build.rs`): it reads the built-in JSON files at build time and writes them as
//! postcard bytes, which [`crate::Library::builtin`] decodes, so the site's wasm carries
//! no JSON parser. The checks and methods are in [`crate::format`].

use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// The built-in lesson files in `lessons/`, in the order the panel lists them.
pub const BUILTIN_FILES: [&str; 3] = ["why-a-valve.json", "overcompensation.json", "tuning.json"];

/// A lesson: what the lessons panel lists and `?lesson=<name>` opens.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Lesson {
    /// Link name: lower-case letters, digits and `-` (the file is `lessons/<name>.json`).
    pub name: String,
    /// Title shown in the list and on top of each step.
    pub title: String,
    /// One or two sentences for the list.
    pub summary: String,
    /// The steps, 4–8, in order (`step=1` is the first).
    pub steps: Vec<Step>,
}

/// One step of a lesson.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Step {
    /// Short heading of the step.
    pub title: String,
    /// The whole state of the app at this step.
    pub state: StepState,
    /// Id of the page element to highlight (e.g. `chart-load`, `km`, `find-infinite`).
    pub target: String,
    /// Two or three sentences; a template with named model quantities.
    pub text: String,
    /// A question for the class, with its answer revealed on a click.
    pub question: Option<Question>,
    /// When the page plays the step-force lab's animation.
    #[serde(default)]
    pub play: Play,
    /// Conditions the step's fixed words rely on, checked at test time (e.g. "rises"
    /// needs `dh_um` > 0).
    #[serde(default)]
    pub expect: Vec<Expect>,
}

/// A question and its answer, both templates.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Question {
    /// The question (one or two sentences).
    pub ask: String,
    /// The answer, revealed on a click (one to three sentences).
    pub answer: String,
}

/// When the lab's animation plays.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Play {
    /// Never (the default).
    #[default]
    Never,
    /// As soon as the step opens.
    Open,
    /// When the answer is revealed (it is the answer).
    Answer,
}

/// The panel the page opens (shows, scrolls to) at a step.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Panel {
    /// The steady charts only (the default).
    #[default]
    Charts,
    /// The operating point: its readout of eq 24 (k, the pad's and the valve's shares,
    /// D, zone) and "Find infinite stiffness".
    Point,
    /// The step-force lab.
    Lab,
    /// The operating point's stability readout (eigenvalues, critical mass).
    Stability,
    /// The live schematic of valve and pad (with the dynamic stiffness).
    Schematic,
    /// The pinned configurations.
    Pins,
}

/// Which parameter "Find infinite stiffness" tunes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Tune {
    /// The membrane stiffness k_m, for the state's x_n.
    Km,
    /// The preload x_n, for the state's k_m.
    Xn,
}

/// The whole state of the app at a step. Parameters are the preset's (or the
/// defaults), then `params` by key of the key table in its display units (the moving
/// mass is the `mass` key, kg), then, if `tune` is set, "Find infinite stiffness".
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct StepState {
    /// Preset (`fig7`, `fig10`, `fig11`): its parameters and its family of curves.
    pub preset: Option<String>,
    /// Overrides by key, display units (e.g. `{"km": 150000, "mass": 0.8}`).
    pub params: BTreeMap<String, f64>,
    /// Press "Find infinite stiffness" for this parameter after the overrides.
    pub tune: Option<Tune>,
    /// Operating load \[N\] (`None`: the middle of the curve's load span, as the page).
    pub load_n: Option<f64>,
    /// The lab's load step \[N\] (`None`: the preset's, else −20 N).
    pub step_n: Option<f64>,
    /// The lab's run \[ms\] (`None`: 60 ms).
    pub run_ms: Option<f64>,
    /// Panel to open.
    pub panel: Panel,
}

/// A condition on a quantity at the step's state: a number's bounds or a word's value.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Expect {
    /// Quantity name.
    pub quantity: String,
    /// The number is at least this.
    pub min: Option<f64>,
    /// The number is at most this.
    pub max: Option<f64>,
    /// The word is this.
    pub is: Option<String>,
}
