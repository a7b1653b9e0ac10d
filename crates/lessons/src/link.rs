//! The lesson part of a link: `?lesson=<name>&step=<n>` (n from 1; no `step` is step 1).
//! With `lesson` in the query, `step` is the lesson's step number, not the lab's load
//! step of the free app (a lesson's state sets the lab's step itself).

use crate::format::valid_name;
use aeropad_model::query::{percent_decode, percent_encode};
use thiserror::Error;

/// The query key naming the lesson.
pub const LESSON_KEY: &str = "lesson";
/// The query key of the step number (inside a lesson).
pub const STEP_KEY: &str = "step";
/// Most digits of a step number in a link (a lesson has at most 8 steps; a larger
/// number is an unknown step of the library, a longer text a bad link).
pub const MAX_STEP_TEXT: usize = 3;

/// A lesson and one of its steps, as in a link.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct LessonLink {
    /// Lesson name.
    pub lesson: String,
    /// Step number, from 1.
    pub step: usize,
}

/// Why the lesson part of a link is unusable.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
pub enum LinkError {
    /// `lesson` is not a valid lesson name.
    #[error("`lesson`: `{name}` is not a lesson name")]
    BadName {
        /// As given (truncated).
        name: String,
    },
    /// `step` is not a whole number from 1.
    #[error("`step`: `{text}` is not a step number (1, 2, …)")]
    BadStep {
        /// As given (truncated).
        text: String,
    },
    /// A key is given twice.
    #[error("`{key}` is given more than once")]
    Repeated {
        /// The key.
        key: &'static str,
    },
}

impl LessonLink {
    /// Step `step` (from 1) of lesson `lesson`.
    pub fn new(lesson: &str, step: usize) -> LessonLink {
        LessonLink {
            lesson: lesson.into(),
            step,
        }
    }

    /// The lesson link in `query` (with or without `?`): `Ok(None)` if it has no
    /// `lesson` key (the free app); other keys are ignored.
    pub fn parse(query: &str) -> Result<Option<Self>, LinkError> {
        let query = query.strip_prefix('?').unwrap_or(query);
        let (mut lesson, mut step) = (None, None);
        for pair in query.split('&').filter(|s| !s.is_empty()) {
            let (k, v) = pair.split_once('=').unwrap_or((pair, ""));
            let slot = match percent_decode(k).as_str() {
                LESSON_KEY => (&mut lesson, LESSON_KEY),
                STEP_KEY => (&mut step, STEP_KEY),
                _ => continue,
            };
            if slot.0.is_some() {
                return Err(LinkError::Repeated { key: slot.1 });
            }
            *slot.0 = Some(percent_decode(v));
        }
        let Some(name) = lesson else {
            return Ok(None);
        };
        if !valid_name(&name) {
            return Err(LinkError::BadName {
                name: name.chars().take(40).collect(),
            });
        }
        let step = match step {
            None => 1,
            Some(t) => {
                let ok = !t.is_empty()
                    && t.len() <= MAX_STEP_TEXT
                    && t.bytes().all(|b| b.is_ascii_digit());
                match t.parse::<usize>() {
                    Ok(n) if ok && n >= 1 => n,
                    _ => {
                        return Err(LinkError::BadStep {
                            text: t.chars().take(20).collect(),
                        })
                    }
                }
            }
        };
        Ok(Some(LessonLink { lesson: name, step }))
    }

    /// `lesson=<name>&step=<n>` (no leading `?`).
    pub fn to_query(&self) -> String {
        format!(
            "{LESSON_KEY}={}&{STEP_KEY}={}",
            percent_encode(&self.lesson),
            self.step
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_and_formats() {
        assert_eq!(
            LessonLink::parse("?lesson=overcompensation&step=3"),
            Ok(Some(LessonLink::new("overcompensation", 3)))
        );
        assert_eq!(
            LessonLink::parse("step=2&lesson=tuning"),
            Ok(Some(LessonLink::new("tuning", 2)))
        );
        assert_eq!(
            LessonLink::parse("lesson=tuning"),
            Ok(Some(LessonLink::new("tuning", 1)))
        );
        // The free app's `step` (the lab's load step) without a lesson is not ours.
        assert_eq!(LessonLink::parse("?preset=fig11&step=-20"), Ok(None));
        assert_eq!(LessonLink::parse(""), Ok(None));
        let l = LessonLink::new("why-a-valve", 4);
        assert_eq!(l.to_query(), "lesson=why-a-valve&step=4");
        assert_eq!(LessonLink::parse(&l.to_query()), Ok(Some(l)));
    }

    #[test]
    fn bad_links_name_the_key() {
        for bad in ["0", "-1", "1.5", "", "x", "1e2", "9999", "+2"] {
            assert!(
                matches!(
                    LessonLink::parse(&format!("lesson=tuning&step={bad}")),
                    Err(LinkError::BadStep { .. })
                ),
                "{bad}"
            );
        }
        assert!(matches!(
            LessonLink::parse("lesson=%3Cscript%3E"),
            Err(LinkError::BadName { name }) if name == "<script>"
        ));
        assert_eq!(
            LessonLink::parse("lesson=a&lesson=b"),
            Err(LinkError::Repeated { key: "lesson" })
        );
    }

    proptest::proptest! {
        /// Any query: never a panic, and an accepted link formats back to itself.
        #[test]
        fn any_query_is_handled(q in ".{0,80}") {
            if let Ok(Some(l)) = LessonLink::parse(&q) {
                proptest::prop_assert_eq!(LessonLink::parse(&l.to_query()), Ok(Some(l)));
            }
        }
    }
}
