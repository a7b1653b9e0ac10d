//! Aeropad's lessons: guided demos as plain data (`lessons/*.json`, format in
//! `lessons/README.md`), each step's state checked against the key table and its text
//! rendered from live model numbers. Pure Rust (no DOM): the page shows what this
//! crate renders, as text.
//!
//! - [`Library`]: the built-in lessons, lookup by name and step (typed errors)
//! - [`schema`]: [`Lesson`], [`Step`], [`StepState`] as serde reads them; [`format`]:
//!   the structural rules
//! - [`template`]: `{quantity:format}` text templates; [`quantities`]: the names
//! - [`compute`]: the quantities of a state, from the model; [`link`]: `?lesson=&step=`

#![warn(missing_docs)]

pub mod compute;
pub mod error;
pub mod format;
pub mod link;
pub mod quantities;
pub mod schema;
pub mod template;

pub use compute::{compute, quantities as quantities_at, resolve, Setup};
pub use error::{LessonError, StepError};
pub use format::{Expect, Lesson, Panel, Play, Question, Step, StepState, Tune};
pub use link::{LessonLink, LinkError};
pub use quantities::{quantity_info, Group, Kind, Quantities, Quantity, QUANTITIES};
pub use template::{Template, TemplateError};

use format::{step_templates, valid_name, valid_target, MAX_STEPS, MIN_STEPS};
use std::collections::BTreeSet;
use template::sentence_count;

/// The built-in lessons as `(file name, lesson)` pairs in postcard bytes, written by
/// `build.rs` from the files of [`schema::BUILTIN_FILES`].
const COMPILED: &[u8] = include_bytes!(concat!(env!("OUT_DIR"), "/builtin-lessons.postcard"));

/// The built-in lesson files, `(file name, JSON)`, in the order the panel lists them
/// ([`schema::BUILTIN_FILES`]; the page uses their compiled form, [`Library::builtin`]).
pub const BUILTIN: &[(&str, &str)] = &[
    (
        "why-a-valve.json",
        include_str!("../../../lessons/why-a-valve.json"),
    ),
    (
        "overcompensation.json",
        include_str!("../../../lessons/overcompensation.json"),
    ),
    ("tuning.json", include_str!("../../../lessons/tuning.json")),
];

/// A step's text, rendered: plain text, to be inserted as text (never as HTML).
#[derive(Debug, Clone, PartialEq, Eq, serde::Serialize)]
pub struct Rendered {
    /// The two or three sentences.
    pub text: String,
    /// The question, if the step asks one.
    pub question: Option<String>,
    /// Its answer.
    pub answer: Option<String>,
}

/// A set of lessons with unique names, each structurally valid.
#[derive(Debug, Clone, PartialEq)]
pub struct Library {
    lessons: Vec<Lesson>,
}

impl Library {
    /// The lessons of [`BUILTIN`], as the build script compiled them: their postcard
    /// bytes (`build.rs`) decoded and checked as [`parse_lesson`] checks a file. Equal to
    /// [`Library::from_files`] of [`BUILTIN`] (test
    /// `the_compiled_lessons_are_the_json_files`), without a JSON parser.
    pub fn builtin() -> Result<Self, LessonError> {
        let files: Vec<(String, Lesson)> =
            postcard::from_bytes(COMPILED).map_err(|e| LessonError::Parse {
                file: "the compiled built-in lessons".into(),
                message: e.to_string(),
            })?;
        Self::from_lessons(files.into_iter().map(|(file, l)| check_lesson(&file, l)))
    }

    /// Parse and check `(file name, JSON)` pairs (see [`parse_lesson`]).
    pub fn from_files(files: &[(&str, &str)]) -> Result<Self, LessonError> {
        Self::from_lessons(files.iter().map(|(file, json)| parse_lesson(file, json)))
    }

    /// Checked lessons with unique names, in order.
    fn from_lessons(
        checked: impl Iterator<Item = Result<Lesson, LessonError>>,
    ) -> Result<Self, LessonError> {
        let mut lessons: Vec<Lesson> = Vec::new();
        for l in checked {
            let l = l?;
            if lessons.iter().any(|o| o.name == l.name) {
                return Err(LessonError::Duplicate { name: l.name });
            }
            lessons.push(l);
        }
        Ok(Library { lessons })
    }

    /// All lessons, in list order.
    pub fn lessons(&self) -> &[Lesson] {
        &self.lessons
    }

    /// The lesson called `name`.
    pub fn get(&self, name: &str) -> Result<&Lesson, LessonError> {
        self.lessons
            .iter()
            .find(|l| l.name == name)
            .ok_or_else(|| LessonError::UnknownLesson {
                name: name.chars().take(40).collect(),
                known: self.names().join(", "),
            })
    }

    /// Step `step` (from 1) of lesson `name`.
    pub fn step(&self, name: &str, step: usize) -> Result<&Step, LessonError> {
        let l = self.get(name)?;
        step.checked_sub(1)
            .and_then(|i| l.steps.get(i))
            .ok_or_else(|| LessonError::UnknownStep {
                lesson: l.name.clone(),
                step,
                count: l.steps.len(),
            })
    }

    /// The lesson and step a link opens.
    pub fn open(&self, link: &LessonLink) -> Result<(&Lesson, &Step), LessonError> {
        Ok((self.get(&link.lesson)?, self.step(&link.lesson, link.step)?))
    }

    /// The lesson names.
    pub fn names(&self) -> Vec<&str> {
        self.lessons.iter().map(|l| l.name.as_str()).collect()
    }
}

/// Parse lesson file `file` and check its structure: name (and file name
/// `<name>.json`), 4–8 steps, and for each step its target's syntax, its templates and
/// expectations (known quantities, valid formats) and its state (every parameter by
/// [`aeropad_model::params::Key::check`], then the cross-field rules). Model numbers
/// are not computed here (see [`validate_step`]).
pub fn parse_lesson(file: &str, json: &str) -> Result<Lesson, LessonError> {
    let lesson: Lesson = serde_json::from_str(json).map_err(|e| LessonError::Parse {
        file: file.into(),
        message: e.to_string(),
    })?;
    check_lesson(file, lesson)
}

/// [`parse_lesson`]'s checks of a lesson read from file `file`.
fn check_lesson(file: &str, lesson: Lesson) -> Result<Lesson, LessonError> {
    if !valid_name(&lesson.name) {
        return Err(LessonError::Name { name: lesson.name });
    }
    let base = file.rsplit('/').next().unwrap_or(file);
    if base != format!("{}.json", lesson.name) {
        return Err(LessonError::FileName {
            name: lesson.name,
            file: file.into(),
        });
    }
    if !(MIN_STEPS..=MAX_STEPS).contains(&lesson.steps.len()) {
        return Err(LessonError::StepCount {
            lesson: lesson.name,
            count: lesson.steps.len(),
        });
    }
    for (i, s) in lesson.steps.iter().enumerate() {
        check_step(s).map_err(|source| LessonError::InStep {
            lesson: lesson.name.clone(),
            step: i + 1,
            source,
        })?;
    }
    Ok(lesson)
}

fn check_step(s: &Step) -> Result<(), StepError> {
    if !valid_target(&s.target) {
        return Err(StepError::Target {
            target: s.target.chars().take(64).collect(),
            rule: "an element id is letters, digits, - and _, starting with a letter",
        });
    }
    s.needs()?;
    s.state.check_numbers()?;
    s.state.base_params()?;
    Ok(())
}

impl Step {
    /// The groups of quantities its templates and expectations use.
    pub fn needs(&self) -> Result<BTreeSet<Group>, StepError> {
        let mut groups = BTreeSet::new();
        for (_, t) in step_templates(self)? {
            // Template::parse already checked every name.
            groups.extend(t.names().filter_map(|n| quantity_info(n).map(|q| q.group)));
        }
        for e in &self.expect {
            let q = quantity_info(&e.quantity).ok_or_else(|| StepError::Expect {
                quantity: e.quantity.clone(),
                rule: "is not a model quantity".into(),
            })?;
            let rule = match (q.kind, &e.is, e.min.or(e.max)) {
                (Kind::Number, None, Some(_)) => None,
                (Kind::Number, _, _) => Some("a number takes `min` and/or `max`"),
                (Kind::Word, Some(_), None) => None,
                (Kind::Word, _, _) => Some("a word takes `is`"),
            };
            if let Some(rule) = rule {
                return Err(StepError::Expect {
                    quantity: e.quantity.clone(),
                    rule: rule.into(),
                });
            }
            groups.insert(q.group);
        }
        Ok(groups)
    }

    /// Render the text (2–3 sentences), question (1–2) and answer (1–3) with `q`.
    pub fn render(&self, q: &Quantities) -> Result<Rendered, StepError> {
        let mut out = Rendered {
            text: String::new(),
            question: None,
            answer: None,
        };
        for (field, t) in step_templates(self)? {
            let s = t
                .render(q)
                .map_err(|source| StepError::Template { field, source })?;
            let (lo, hi, rule) = match field {
                "text" => (2, 3, "a step says two or three"),
                "question.ask" => (1, 2, "a question is one or two"),
                _ => (1, 3, "an answer is one to three"),
            };
            let count = sentence_count(&s);
            if !(lo..=hi).contains(&count) {
                return Err(StepError::Sentences { field, count, rule });
            }
            match field {
                "text" => out.text = s,
                "question.ask" => out.question = Some(s),
                _ => out.answer = Some(s),
            }
        }
        Ok(out)
    }

    /// Everything the page shows at this step, computed here: the concrete state (its
    /// parameters, tuned if asked; [`Setup::app_query`] for leaving the lesson), the
    /// quantities its text uses, and the rendered text.
    pub fn run(&self) -> Result<(Setup, Quantities, Rendered), StepError> {
        let setup = resolve(&self.state)?;
        let q = compute(&setup, &self.needs()?)?;
        let r = self.render(&q)?;
        Ok((setup, q, r))
    }

    /// Check the step's `expect` conditions against `q`.
    pub fn check_expect(&self, q: &Quantities) -> Result<(), StepError> {
        for e in &self.expect {
            let fail = |rule: String| StepError::Expect {
                quantity: e.quantity.clone(),
                rule,
            };
            if let Some(want) = &e.is {
                let got = q.words.get(&e.quantity).map(String::as_str);
                if got != Some(want.as_str()) {
                    return Err(fail(format!("expected `{want}`, found {got:?}")));
                }
                continue;
            }
            let v = q
                .number(&e.quantity)
                .ok_or_else(|| fail("has no value at this state".into()))?;
            if e.min.is_some_and(|m| v < m) || e.max.is_some_and(|m| v > m) {
                return Err(fail(format!(
                    "{v} is outside [{}, {}]",
                    e.min.unwrap_or(f64::NEG_INFINITY),
                    e.max.unwrap_or(f64::INFINITY)
                )));
            }
        }
        Ok(())
    }
}

/// Check `step` fully at its state: compute the quantities it uses, render every
/// template (no missing quantity, every number finite), check `expect`, and check
/// that its target is an element the page has (`is_page_id`). Returns the quantities
/// and the rendered text.
pub fn validate_step(
    step: &Step,
    is_page_id: &dyn Fn(&str) -> bool,
) -> Result<(Quantities, Rendered), StepError> {
    if !is_page_id(&step.target) {
        return Err(StepError::Target {
            target: step.target.clone(),
            rule: "the page has no element with this id",
        });
    }
    let (_, q, r) = step.run()?;
    step.check_expect(&q)?;
    Ok((q, r))
}

impl Lesson {
    /// [`validate_step`] for every step, naming the step that fails.
    pub fn validate(
        &self,
        is_page_id: &dyn Fn(&str) -> bool,
    ) -> Result<Vec<(Quantities, Rendered)>, LessonError> {
        self.steps
            .iter()
            .enumerate()
            .map(|(i, s)| {
                validate_step(s, is_page_id).map_err(|source| LessonError::InStep {
                    lesson: self.name.clone(),
                    step: i + 1,
                    source,
                })
            })
            .collect()
    }
}
