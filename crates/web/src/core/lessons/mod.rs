//! The lesson the page is in, as plain data: which lesson and step, the
//! worker's answer for it (text, numbers, state), whether the answer is shown and
//! presenter mode. The URL rule: with `lesson` in the query, `step` is the lesson's
//! step number (not the lab's load step) and `presenter=1` is presenter mode.

pub mod update;

use aeropad_lessons::{LessonLink, Library, Panel};
use aeropad_worker::lesson::LessonAnswer;

/// The query key of presenter mode.
pub const PRESENTER_KEY: &str = "presenter";
/// How much larger the charts draw their text and lines in presenter mode (a chart
/// then lays out as if it were this much smaller, at full resolution).
pub const PRESENTER_CHART_ZOOM: f64 = 1.5;
/// Lesson request ids start here, far above the solve requests' ids.
pub const LESSON_ID_BASE: u64 = 1 << 40;

/// What the lesson data says of the step shown.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct StepInfo {
    /// Steps of its lesson.
    pub count: usize,
    /// Its title.
    pub title: String,
    /// The id of the element it talks about.
    pub target: String,
    /// The panel it opens (shown beside the target in presenter mode).
    pub panel: Panel,
}

/// The page's lesson state (`link: None`: the free app).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct LessonState {
    /// The lesson and step shown.
    pub link: Option<LessonLink>,
    /// What the lesson data says of that step.
    pub info: StepInfo,
    /// The worker's answer for the step shown (`None`: computing).
    pub answer: Option<LessonAnswer>,
    /// The answer to the question is revealed.
    pub answer_shown: bool,
    /// Presenter mode.
    pub presenter: bool,
    /// The lesson request in flight.
    pub pending: Option<u64>,
    /// Lesson requests made so far.
    pub requests: u64,
    /// The worker is ready for requests.
    pub worker_ready: bool,
    /// What is wrong with the lesson link (shown as an alert with the list).
    pub error: Option<String>,
}

impl LessonState {
    /// The address bar's query inside a lesson (`None`: outside).
    pub fn query(&self) -> Option<String> {
        let l = self.link.as_ref()?;
        let mut q = format!("lesson={}&step={}", l.lesson, l.step);
        if self.presenter {
            q.push_str("&presenter=1");
        }
        Some(q)
    }

    /// Open step `link` of the built-in library: `Err` names the unknown lesson or step.
    pub fn open(&mut self, link: LessonLink) -> Result<(), String> {
        let lib = Library::builtin().map_err(|e| e.to_string())?;
        let (lesson, step) = lib.open(&link).map_err(|e| e.to_string())?;
        self.info = StepInfo {
            count: lesson.steps.len(),
            title: step.title.clone(),
            target: step.target.clone(),
            panel: step.state.panel,
        };
        self.link = Some(link);
        self.answer = None;
        self.answer_shown = false;
        self.error = None;
        Ok(())
    }

    /// The link `by` steps on (`None`: past either end, or outside a lesson).
    pub fn moved(&self, by: isize) -> Option<LessonLink> {
        let l = self.link.as_ref()?;
        let step = l.step.checked_add_signed(by)?;
        (1..=self.info.count)
            .contains(&step)
            .then(|| LessonLink::new(&l.lesson, step))
    }

    /// The charts' zoom: [`PRESENTER_CHART_ZOOM`] in presenter mode inside a lesson.
    pub fn chart_zoom(&self) -> f64 {
        if self.presenter && self.link.is_some() {
            PRESENTER_CHART_ZOOM
        } else {
            1.0
        }
    }

    /// A new lesson request id.
    pub fn next_id(&mut self) -> u64 {
        self.requests += 1;
        LESSON_ID_BASE + self.requests
    }
}

/// The id of the page element that holds `panel`.
pub fn panel_id(panel: Panel) -> &'static str {
    match panel {
        Panel::Charts => "charts",
        Panel::Point | Panel::Stability | Panel::Pins => "op-panel",
        Panel::Lab => "lab",
        Panel::Schematic => "dyn",
    }
}

/// The free app's part of the page's query: none inside a lesson (there `step` is the
/// lesson's step number and the state comes from the lesson), else all of it.
pub fn free_query(query: &str) -> &str {
    match LessonLink::parse(query) {
        Ok(None) => query,
        _ => "",
    }
}

/// Presenter mode in `query` (`presenter=1`).
pub fn presenter_in(query: &str) -> bool {
    query
        .trim_start_matches('?')
        .split('&')
        .any(|p| p == "presenter=1")
}

/// The lesson key a keyboard key means (→/PageDown next, ←/PageUp previous, Escape
/// leave), unless the user types in a field (`tag`: the event target's tag name).
pub fn lesson_key(key: &str, tag: &str) -> Option<crate::core::msg::LessonMsg> {
    use crate::core::msg::LessonMsg;
    if matches!(tag, "INPUT" | "SELECT" | "TEXTAREA" | "CANVAS") {
        return None;
    }
    match key {
        "ArrowRight" | "PageDown" => Some(LessonMsg::Next),
        "ArrowLeft" | "PageUp" => Some(LessonMsg::Prev),
        "Escape" => Some(LessonMsg::Leave),
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::core::msg::LessonMsg;

    #[test]
    fn lesson_url_carries_lesson_step_and_presenter() {
        let mut s = LessonState::default();
        assert_eq!(s.query(), None);
        s.open(LessonLink::new("overcompensation", 2)).unwrap();
        assert_eq!(s.query().unwrap(), "lesson=overcompensation&step=2");
        assert_eq!(s.chart_zoom(), 1.0);
        s.presenter = true;
        assert_eq!(s.chart_zoom(), PRESENTER_CHART_ZOOM);
        let q = s.query().unwrap();
        assert!(presenter_in(&q));
        assert_eq!(
            LessonLink::parse(&q).unwrap(),
            Some(LessonLink::new("overcompensation", 2))
        );
    }

    #[test]
    fn step_is_the_lessons_inside_a_lesson() {
        assert_eq!(free_query("?step=-30&km=1"), "?step=-30&km=1");
        assert_eq!(free_query("?lesson=tuning&step=2"), "");
        assert_eq!(free_query("?lesson=bad%20name"), "");
    }

    #[test]
    fn unknown_lesson_or_step_is_named() {
        let mut s = LessonState::default();
        let e = s.open(LessonLink::new("nope", 1)).unwrap_err();
        assert!(e.contains("nope"), "{e}");
        let e = s.open(LessonLink::new("tuning", 42)).unwrap_err();
        assert!(e.contains("42"), "{e}");
        assert_eq!(s.link, None);
    }

    #[test]
    fn steps_move_within_the_lesson() {
        let mut s = LessonState::default();
        s.open(LessonLink::new("why-a-valve", 1)).unwrap();
        assert_eq!(s.moved(-1), None);
        assert_eq!(s.moved(1), Some(LessonLink::new("why-a-valve", 2)));
        s.open(LessonLink::new("why-a-valve", s.info.count))
            .unwrap();
        assert_eq!(s.moved(1), None);
    }

    #[test]
    fn every_panel_is_an_element_of_the_page() {
        let html = include_str!("../../../../../index.html");
        for p in [
            Panel::Charts,
            Panel::Point,
            Panel::Lab,
            Panel::Stability,
            Panel::Schematic,
            Panel::Pins,
        ] {
            let id = format!(" id=\"{}\"", panel_id(p));
            assert!(html.contains(&id), "{p:?}: no element{id}");
        }
    }

    #[test]
    fn keys_step_but_not_while_typing() {
        assert_eq!(lesson_key("PageDown", "BODY"), Some(LessonMsg::Next));
        assert_eq!(lesson_key("ArrowLeft", "BUTTON"), Some(LessonMsg::Prev));
        assert_eq!(lesson_key("Escape", "DIV"), Some(LessonMsg::Leave));
        assert_eq!(lesson_key("ArrowRight", "INPUT"), None);
        assert_eq!(lesson_key("x", "BODY"), None);
    }
}
