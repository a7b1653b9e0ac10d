//! Lesson messages: open a step (its state computed in the worker), step
//! on and back, reveal the answer, presenter mode, leave for the free app.

use crate::core::effects::{Effects, Render};
use crate::core::lab::Play;
use crate::core::model::Model;
use crate::core::msg::{ChartMsg, LessonMsg, Msg, PlayAction};
use crate::core::state::PageState;
use crate::core::worker::request::request;
use aeropad_lessons::{LessonLink, Library};
use aeropad_worker::lesson::{LessonAnswer, LessonRequest};
use aeropad_worker::protocol::{ToWorker, WorkerError};

/// Handle one lesson message.
pub(crate) fn lesson(m: &mut Model, msg: LessonMsg, fx: &mut Effects) {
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
                fx.timers
                    .push((0.0, Msg::Chart(ChartMsg::Play(PlayAction::Restart))));
            }
            fx.render(Render::Lesson);
        }
        LessonMsg::PlayStep => fx
            .timers
            .push((0.0, Msg::Chart(ChartMsg::Play(PlayAction::Restart)))),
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
pub(crate) fn on_ready(m: &mut Model, fx: &mut Effects) {
    m.lesson.worker_ready = true;
    if m.lesson.link.is_some() && m.lesson.answer.is_none() {
        post(m, fx);
    }
}

/// The worker's answer for lesson request `id`: show it and apply its state.
pub(crate) fn answered(m: &mut Model, fx: &mut Effects, id: u64, answer: LessonAnswer) {
    if m.lesson.pending != Some(id) {
        return;
    }
    m.lesson.pending = None;
    let restored = PageState::from_query(&answer.app_query);
    let pins = std::mem::take(&mut m.state.pins);
    let tolerance = std::mem::take(&mut m.state.tolerance);
    m.state = PageState {
        pins,
        tolerance,
        ..restored.state
    };
    m.lesson.answer = Some(answer);
    fx.render(Render::Controls { typing: None });
    fx.render(Render::Lesson);
    request(m, fx);
    if play_on(m) == Some(aeropad_lessons::Play::Open) {
        m.anim.clock.play = Play::Paused;
        fx.timers
            .push((0.0, Msg::Chart(ChartMsg::Play(PlayAction::Restart))));
    }
}

/// The worker could not compute the lesson step.
pub(crate) fn failed(m: &mut Model, fx: &mut Effects, error: &WorkerError) {
    m.lesson.pending = None;
    m.lesson.error = Some(format!(
        "Cannot compute this lesson step: {}",
        error.message
    ));
    fx.render(Render::Lesson);
}

#[cfg(test)]
mod tests;
