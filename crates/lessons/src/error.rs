//! Typed errors: every one names the lesson, the step, the field or the key at fault.

use crate::template::TemplateError;
use aeropad_model::params::ParamError;
use thiserror::Error;

/// What is wrong with one step.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum StepError {
    /// The preset is not one of the model's.
    #[error("unknown preset `{preset}` (known: {known})")]
    UnknownPreset {
        /// As written.
        preset: String,
        /// The known presets.
        known: String,
    },
    /// A parameter key is not in the key table.
    #[error("unknown parameter `{key}` (known: {known})")]
    UnknownKey {
        /// As written.
        key: String,
        /// The known keys.
        known: String,
    },
    /// A parameter breaks its key's rules or a cross-field rule.
    #[error(transparent)]
    Param(ParamError),
    /// A field of the state that is not a parameter.
    #[error("`{field}` {rule}")]
    Field {
        /// The field.
        field: &'static str,
        /// The rule broken.
        rule: &'static str,
    },
    /// A template does not parse or render.
    #[error("`{field}`: {source}")]
    Template {
        /// `text`, `question.ask` or `question.answer`.
        field: &'static str,
        /// What is wrong.
        source: TemplateError,
    },
    /// The model could not compute the state (after the parameters were valid).
    #[error("the model failed at this state: {what}")]
    Model {
        /// The model's message.
        what: String,
    },
    /// The operating load is not carried by the curve.
    #[error("`load_n` = {load_n} N is outside the curve's load span {min_n:.1} … {max_n:.1} N")]
    LoadOutOfRange {
        /// Requested load \[N\].
        load_n: f64,
        /// Smallest load on the curve \[N\].
        min_n: f64,
        /// Largest load on the curve \[N\].
        max_n: f64,
    },
    /// The target is not an element id the page has.
    #[error("`target` `{target}`: {rule}")]
    Target {
        /// As written.
        target: String,
        /// Why.
        rule: &'static str,
    },
    /// Rendered text with too few or too many sentences.
    #[error("`{field}` has {count} sentences; {rule}")]
    Sentences {
        /// The field.
        field: &'static str,
        /// Sentences counted.
        count: usize,
        /// The rule.
        rule: &'static str,
    },
    /// A condition of `expect` does not hold at the state.
    #[error("expect `{quantity}`: {rule}")]
    Expect {
        /// The quantity.
        quantity: String,
        /// What was expected and found.
        rule: String,
    },
}

/// What is wrong with a lesson, or which lesson or step was not found.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum LessonError {
    /// The file is not valid JSON of the lesson format.
    #[error("lesson file `{file}`: {message}")]
    Parse {
        /// File name.
        file: String,
        /// The parser's message (with line and column).
        message: String,
    },
    /// The name is not a valid link name.
    #[error("lesson name `{name}`: use 1–40 of a-z, 0-9 and -")]
    Name {
        /// As written.
        name: String,
    },
    /// The file is not called `<name>.json`.
    #[error("lesson `{name}` must be in `{name}.json`, not `{file}`")]
    FileName {
        /// The lesson's name.
        name: String,
        /// The file.
        file: String,
    },
    /// Two lessons share a name.
    #[error("two lessons are called `{name}`")]
    Duplicate {
        /// The name.
        name: String,
    },
    /// Not 4–8 steps.
    #[error("lesson `{lesson}` has {count} steps; a lesson has 4–8")]
    StepCount {
        /// The lesson.
        lesson: String,
        /// Its steps.
        count: usize,
    },
    /// No lesson of that name.
    #[error("unknown lesson `{name}` (known: {known})")]
    UnknownLesson {
        /// As asked for (truncated).
        name: String,
        /// The known lessons.
        known: String,
    },
    /// The lesson has no such step.
    #[error("lesson `{lesson}` has no step {step} (steps 1–{count})")]
    UnknownStep {
        /// The lesson.
        lesson: String,
        /// As asked for.
        step: usize,
        /// How many steps it has.
        count: usize,
    },
    /// A step is wrong.
    #[error("lesson `{lesson}`, step {step}: {source}")]
    InStep {
        /// The lesson.
        lesson: String,
        /// 1-based step number.
        step: usize,
        /// What is wrong.
        source: StepError,
    },
}
