//! Lesson messages (issue 14): open a step (its state computed in the worker), step
//! on and back, reveal the answer, presenter mode, leave for the free app.

use super::worker;
use crate::effects::{Effects, Render};
use crate::lab::Play;
use crate::model::Model;
use crate::msg::{LessonMsg, Msg, PlayAction};
use crate::state::PageState;
use aeropad_lessons::{LessonLink, Library};
use aeropad_worker::lesson::{LessonAnswer, LessonRequest};
use aeropad_worker::protocol::{ToWorker, WorkerError};

/// Handle one lesson message.
pub(super) fn lesson(m: &mut Model, msg: LessonMsg, fx: &mut Effects) {
    match msg {
        LessonMsg::Open(link) => open(m, fx, link),
        LessonMsg::LinkError(text) => {
            m.lesson.error = Some(text);
            fx.render(Render::Lesson);
        }
        LessonMsg::Next | LessonMsg::Prev => {
            let by = if msg == LessonMsg::Next { 1 } else { -1 };
            if let Some(link) = m.lesson.moved(by) {
                open(m, fx, link);
            }
        }
        LessonMsg::ShowAnswer => {
            m.lesson.answer_shown = true;
            if play_on(m) == Some(aeropad_lessons::Play::Answer) {
                fx.timers.push((0.0, Msg::Play(PlayAction::Restart)));
            }
            fx.render(Render::Lesson);
        }
        LessonMsg::PlayStep => fx.timers.push((0.0, Msg::Play(PlayAction::Restart))),
        LessonMsg::Presenter => {
            m.lesson.presenter = !m.lesson.presenter;
            write_lesson_url(m, fx);
            fx.render(Render::Lesson);
        }
        LessonMsg::Leave => {
            if m.lesson.link.take().is_some() {
                m.lesson.pending = None;
                m.lesson.presenter = false;
                fx.write_url = Some(m.state.to_query());
                fx.render(Render::Lesson);
            }
        }
    }
}

fn play_on(m: &Model) -> Option<aeropad_lessons::Play> {
    let l = m.lesson.link.as_ref()?;
    Some(Library::builtin().ok()?.step(&l.lesson, l.step).ok()?.play)
}

fn write_lesson_url(m: &Model, fx: &mut Effects) {
    if let Some(q) = m.lesson.query() {
        fx.write_url = Some(q);
    }
}

fn open(m: &mut Model, fx: &mut Effects, link: LessonLink) {
    if let Err(e) = m.lesson.open(link) {
        m.lesson.error = Some(e);
        fx.render(Render::Lesson);
        return;
    }
    write_lesson_url(m, fx);
    m.lesson.pending = None;
    if m.lesson.worker_ready {
        post(m, fx);
    }
    fx.render(Render::Lesson);
}

/// Post the lesson request of the step shown.
fn post(m: &mut Model, fx: &mut Effects) {
    let Some(l) = m.lesson.link.clone() else {
        return;
    };
    let id = m.lesson.next_id();
    m.lesson.pending = Some(id);
    fx.post.push(ToWorker::Lesson(LessonRequest {
        id,
        lesson: l.lesson,
        step: l.step,
    }));
}

/// The worker is ready: ask for the step shown, if its answer is missing.
pub(super) fn on_ready(m: &mut Model, fx: &mut Effects) {
    m.lesson.worker_ready = true;
    if m.lesson.link.is_some() && m.lesson.answer.is_none() {
        post(m, fx);
    }
}

/// The worker's answer for lesson request `id`: show it and apply its state.
pub(super) fn answered(m: &mut Model, fx: &mut Effects, id: u64, answer: LessonAnswer) {
    if m.lesson.pending != Some(id) {
        return;
    }
    m.lesson.pending = None;
    let restored = PageState::from_query(&answer.app_query);
    let pins = std::mem::take(&mut m.state.pins);
    m.state = PageState {
        pins,
        ..restored.state
    };
    m.lesson.answer = Some(answer);
    fx.render(Render::Controls { typing: None });
    fx.render(Render::Lesson);
    worker::request(m, fx);
    if play_on(m) == Some(aeropad_lessons::Play::Open) {
        m.anim.clock.play = Play::Paused;
        fx.timers.push((0.0, Msg::Play(PlayAction::Restart)));
    }
}

/// The worker could not compute the lesson step.
pub(super) fn failed(m: &mut Model, fx: &mut Effects, error: &WorkerError) {
    m.lesson.pending = None;
    m.lesson.error = Some(format!(
        "Cannot compute this lesson step: {}",
        error.message
    ));
    fx.render(Render::Lesson);
}

#[cfg(test)]
mod tests {
    use crate::effects::Render;
    use crate::model::Model;
    use crate::msg::{LessonMsg, Msg};
    use crate::schedule::Watchdog;
    use crate::state::PageState;
    use crate::update::update;
    use aeropad_lessons::{LessonLink, Library};
    use aeropad_worker::protocol::{FromWorker, ToWorker, PROTOCOL_VERSION};
    use aeropad_worker::{handle, Config};

    /// The worker's answer to `req`, delivered to the page.
    fn answer(m: &mut Model, req: &ToWorker) -> crate::effects::Effects {
        let msg = handle(req, Config::default(), &|| 0.0).expect("an answer");
        crate::update::tests::from_worker(m, msg)
    }

    #[test]
    fn a_step_is_computed_in_the_worker_and_sets_the_page_state() {
        let mut m = Model::new(PageState::default(), false, Watchdog::new(5000.0, 5000.0));
        let link = LessonLink::new("overcompensation", 2);
        let fx = update(&mut m, Msg::Lesson(LessonMsg::Open(link)));
        assert!(
            fx.post.is_empty(),
            "nothing is posted before the worker is ready"
        );
        assert_eq!(
            fx.write_url.as_deref(),
            Some("lesson=overcompensation&step=2")
        );
        update(&mut m, Msg::Start);
        let gen = m.worker_gen;
        let ready = Box::new(FromWorker::Ready {
            protocol: PROTOCOL_VERSION,
        });
        let fx = update(&mut m, Msg::Worker { gen, msg: ready });
        let req = fx
            .post
            .iter()
            .find(|p| matches!(p, ToWorker::Lesson(_)))
            .expect("the lesson request")
            .clone();
        let first = fx
            .solves()
            .next()
            .expect("the free app's first request")
            .clone();
        let fx = answer(&mut m, &req);
        assert!(fx.render.contains(&Render::Lesson));
        let (setup, _, r) = Library::builtin()
            .unwrap()
            .step("overcompensation", 2)
            .unwrap()
            .run()
            .unwrap();
        assert_eq!(m.state.params, setup.params);
        // The free app's first request (default state) is still in flight, so the
        // step's request waits (one in flight, one pending) and goes out after it.
        assert_eq!(m.scheduler.in_flight(), Some(first.id));
        assert!(
            fx.solves().next().is_none(),
            "one request in flight at a time"
        );
        assert!(m.scheduler.has_pending(), "the step's state is asked for");
        let fx = answer(&mut m, &ToWorker::Solve(first.clone()));
        let next = fx
            .solves()
            .next()
            .expect("the step's request, once the first is answered");
        assert_eq!(next.params, setup.params);
        assert!(next.id > first.id);
        assert_ne!(first.params, setup.params, "the step changes the state");
        assert_eq!(m.lesson.answer.as_ref().unwrap().text, r.text);
        let fx = update(&mut m, Msg::Lesson(LessonMsg::Leave));
        assert_eq!(fx.write_url, Some(m.state.to_query()));
        assert_eq!(m.lesson.link, None);
    }
}
