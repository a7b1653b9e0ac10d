//! Lesson messages through `update`: the worker's real answers open a step and set
//! the page's state.

use crate::core::effects::Render;
use crate::core::model::Model;
use crate::core::msg::{LessonMsg, Msg, WorkerMsg};
use crate::core::state::PageState;
use crate::core::update::update;
use crate::core::worker::schedule::Watchdog;
use aeropad_lessons::{LessonLink, Library};
use aeropad_worker::protocol::{FromWorker, ToWorker, PROTOCOL_VERSION};
use aeropad_worker::{handle, Config};

/// The worker's answer to `req`, delivered to the page.
fn answer(m: &mut Model, req: &ToWorker) -> crate::core::effects::Effects {
    let msg = handle(req, Config::default(), &|| 0.0).expect("an answer");
    crate::core::update::tests::from_worker(m, msg)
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
    let fx = update(&mut m, Msg::Worker(WorkerMsg::Message { gen, msg: ready }));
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
