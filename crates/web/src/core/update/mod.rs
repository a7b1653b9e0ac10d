//! The one place where the page's logic runs: [`update`] takes the [`Model`] and one
//! [`Msg`] and returns the [`Effects`] to apply. Pure (no DOM, time from
//! [`Model::now_ms`]); tested natively in `tests/`.
//!
//! Each feature's messages are handled in its own room of [`crate::core`]:
//! [`controls`] (parameters, presets, the lab's inputs, pins), [`charts`] (picking,
//! frames, the animation), [`worker`] (requests, answers, supervision; `accept`: an
//! answer becomes the drawn scene), [`film`] (the pressure map's field requests and
//! hover), [`map`] (the design map) and [`lessons`].

pub mod drawn;
pub mod redraw;
#[cfg(test)]
pub(crate) mod tests;
pub mod timer;
pub mod url;

use crate::core::charts::canvases::Canvas;
use crate::core::charts::dress::dress_scene;
use crate::core::effects::{Effects, Export};
use crate::core::model::Model;
use crate::core::msg::{ChartMsg, Msg};
use crate::core::{charts, controls, film, lessons, map, worker};
use url::{url_due, write_url};

/// What the shell reads from its surroundings for each message.
#[derive(Debug, Clone, Copy)]
pub struct Env {
    /// The time \[ms\] (`performance.now()`).
    pub now_ms: f64,
    /// The device's pixel ratio.
    pub dpr: f64,
}

/// [`update`] at time and pixel ratio `env`.
pub fn update_at(m: &mut Model, env: Env, msg: Msg) -> Effects {
    m.now_ms = env.now_ms;
    m.dpr = env.dpr;
    update(m, msg)
}

/// Handle one message: change `m`, say what the page must do.
pub fn update(m: &mut Model, msg: Msg) -> Effects {
    let mut fx = Effects::default();
    // Printing paints the far canvases too.
    let printing = matches!(msg, Msg::Print);
    if matches!(msg, Msg::Chart(ChartMsg::Resized | ChartMsg::Theme(_))) {
        m.map.dirty = true;
        if m.tol.result.is_some() {
            fx.tol.push(crate::core::tolerance::TolFx::Charts);
        }
    }
    match msg {
        Msg::Map(msg) => map::update::map(m, msg, &mut fx),
        Msg::Start => worker::request::start(m, &mut fx),
        Msg::Param(p) => controls::parameters(m, p, &mut fx),
        Msg::Film(v) => {
            if let Some(f) = aeropad_model::film2d::Film::parse(&v) {
                m.state.film = f;
                worker::request::state_changed(m, &mut fx);
            }
        }
        Msg::Lab(l) => controls::lab(m, l, &mut fx),
        Msg::Chart(c) => charts::charts(m, c, &mut fx),
        Msg::Print => fx.draw = crate::core::charts::near::print_all(&m.near, &mut m.after_steady),
        Msg::PressurePointer(at) => film::update::pointer(m, &mut fx, at),
        Msg::UrlDue => {
            m.url_settle.fired(m.now_ms);
            url_due(m, &mut fx);
        }
        Msg::CopyLink => {
            write_url(m, &mut fx);
            fx.export = Some(Export::CopyLink);
        }
        Msg::ExportCsv => fx.export = Some(Export::Csv),
        Msg::ExportPng(n) => fx.export = Some(Export::Png(n)),
        Msg::Classroom(c) => crate::core::classroom::update::update(m, c, &mut fx),
        Msg::Worker(w) => worker::worker(m, w, &mut fx),
        Msg::Lesson(l) => lessons::update::lesson(m, l, &mut fx),
        Msg::Fit(f) => crate::core::fit::update::fit(m, f, &mut fx),
        Msg::Tolerance(t) => crate::core::tolerance::update::tolerance(m, t, &mut fx),
    }
    map::update::sync(m, &mut fx);
    crate::core::classroom::update::after_answer(m, &mut fx);
    crate::core::charts::near::defer_far(&mut m.near, &mut fx.draw, printing);
    let d = &fx.draw;
    if d.steady || d.steady_part.is_some() || matches!(d.revive, Some(Canvas::Steady(_))) {
        dress_scene(m, m.dpr);
    }
    fx
}
