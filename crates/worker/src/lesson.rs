//! A lesson step, computed in the worker (issue 14): the tuning lesson's quantities take
//! ~0.7 s natively, so the page never computes them on its main thread. The answer
//! carries the rendered text (plain text, inserted with `textContent`), the numbers it
//! was rendered from, and the free app's query of the step's state.

use crate::error::{ErrorKind, WorkerError};
use aeropad_lessons::Library;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// Longest lesson name a request may carry \[characters\].
pub const MAX_LESSON_NAME: usize = 64;

/// Compute step `step` (from 1) of built-in lesson `lesson`.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct LessonRequest {
    /// Request id, echoed in the answer.
    pub id: u64,
    /// The lesson's name.
    pub lesson: String,
    /// The step number, from 1.
    pub step: usize,
}

/// A step's text and state, computed.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LessonAnswer {
    /// The lesson's name.
    pub lesson: String,
    /// The step number, from 1.
    pub step: usize,
    /// The step's two or three sentences (plain text).
    pub text: String,
    /// Its question and the answer, if it asks one.
    pub question: Option<Question>,
    /// The numbers the text was rendered from, by quantity name.
    pub numbers: BTreeMap<String, f64>,
    /// The words the text was rendered from (zone, stable, …).
    pub words: BTreeMap<String, String>,
    /// The free app's query at the step's state (no `?`; see `Setup::app_query`).
    pub app_query: String,
}

/// A step's question and its answer (plain text).
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct Question {
    /// The question.
    pub text: String,
    /// Its answer.
    pub answer: String,
}

fn lesson_error(message: String) -> WorkerError {
    WorkerError {
        kind: ErrorKind::Solve,
        key: None,
        member: None,
        message,
    }
}

/// Run the step: resolve its state, compute its quantities, render its text.
pub fn run_lesson(req: &LessonRequest) -> Result<LessonAnswer, WorkerError> {
    if req.lesson.chars().count() > MAX_LESSON_NAME {
        return Err(WorkerError::protocol(format!(
            "a lesson name is at most {MAX_LESSON_NAME} characters"
        )));
    }
    let lib = Library::builtin().map_err(|e| lesson_error(e.to_string()))?;
    let step = lib
        .step(&req.lesson, req.step)
        .map_err(|e| lesson_error(e.to_string()))?;
    let (setup, q, r) = step
        .run()
        .map_err(|e| lesson_error(format!("lesson `{}` step {}: {e}", req.lesson, req.step)))?;
    Ok(LessonAnswer {
        lesson: req.lesson.clone(),
        step: req.step,
        text: r.text,
        // A lesson's question always comes with its answer (the format requires both).
        question: r
            .question
            .zip(r.answer)
            .map(|(text, answer)| Question { text, answer }),
        numbers: q.numbers,
        words: q.words,
        app_query: setup.app_query(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::compute::{handle, Config};
    use crate::protocol::{FromWorker, ToWorker};

    fn ask(lesson: &str, step: usize) -> FromWorker {
        let req = LessonRequest {
            id: 9,
            lesson: lesson.into(),
            step,
        };
        handle(&ToWorker::Lesson(req), Config::default(), &|| 0.0).expect("an answer")
    }

    #[test]
    fn worker_renders_the_step_it_was_asked_for() {
        let lib = Library::builtin().unwrap();
        let l = &lib.lessons()[0];
        let FromWorker::Lesson { id, answer } = ask(&l.name, 1) else {
            panic!("not a lesson answer");
        };
        assert_eq!(id, 9);
        let (setup, q, r) = l.steps[0].run().unwrap();
        assert_eq!(answer.text, r.text);
        assert_eq!(answer.numbers, q.numbers);
        assert_eq!(answer.app_query, setup.app_query());
        assert!(!answer.text.is_empty());
    }

    #[test]
    fn worker_names_an_unknown_lesson_or_step() {
        let FromWorker::Failed { id, error } = ask("no-such-lesson", 1) else {
            panic!("an unknown lesson must fail");
        };
        assert_eq!(id, Some(9));
        assert!(
            error.message.contains("no-such-lesson"),
            "{}",
            error.message
        );
        let lib = Library::builtin().unwrap();
        let name = &lib.lessons()[0].name;
        let FromWorker::Failed { error, .. } = ask(name, 99) else {
            panic!("an unknown step must fail");
        };
        assert!(error.message.contains("99"), "{}", error.message);
    }

    #[test]
    fn lesson_messages_cross_the_json_boundary() {
        let FromWorker::Lesson { answer, .. } = ask("overcompensation", 1) else {
            panic!("not a lesson answer");
        };
        let json = serde_json::to_string(&FromWorker::Lesson {
            id: 1,
            answer: answer.clone(),
        })
        .unwrap();
        let back: FromWorker = serde_json::from_str(&json).unwrap();
        assert_eq!(back, FromWorker::Lesson { id: 1, answer });
    }
}
