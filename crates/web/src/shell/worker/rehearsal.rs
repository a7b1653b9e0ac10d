//! The page's start and first answer, rehearsed in the model worker.
//!
//! V8 compiles a wasm function the first time it is called, on the thread that calls
//! it. The page's first answer was the load's longest task at 4× CPU (`scripts/
//! trace-load.mjs`): of its ~250 ms, 80–95 ms compiled the ~250 functions that decode
//! an answer, accept it and draw the charts. The page and its workers run one module,
//! whose compiled code the browser keeps once for all of them; so the model worker,
//! just before it posts its first curves, runs that same code on them ([`rehearse`]):
//! the page's decoding, its pure update, and every chart of the first answer drawn on
//! the page's backend type (its SVG side: the same chart code as the canvases, which
//! are the other side). The page then finds the code compiled. The drawings are thrown
//! away; nothing the page shows comes from here.
//!
//! The page's start is rehearsed too, earlier: the model worker starts with the page
//! (`web/boot.js`), and just after it says `Ready` it runs the pure part of the start
//! ([`rehearse_start`]) while the page is still building its elements. In seven traces
//! each at 4× CPU the page's first task then compiled 107–149 functions (57–75 KB of
//! body) instead of 227–258 (123–143 KB).

use crate::core::charts::canvases::CHARTS;
use crate::core::charts::dress::dress_scene;
use crate::core::effects::Effects;
use crate::core::model::Model;
use crate::core::msg::{Msg, WorkerMsg};
use crate::core::state::PageState;
use crate::core::update::update;
use crate::core::worker::schedule::Watchdog;
use crate::shell::lab;
use aeropad_charts::{render_chart_svg_beside, render_svg_beside, StepKind};
use aeropad_worker::js::{from_bytes, to_bytes};
use aeropad_worker::protocol::{Curves, FromWorker, PROTOCOL_VERSION};

/// The `L` side of the page's backend type ([`crate::shell::charts::root::PageBackend`]): its canvas.
type CanvasSide = crate::shell::charts::canvas::BatchedCanvas;

/// Size of the rehearsal's drawings \[px\] (what is compiled does not depend on it).
const SIZE: (u32, u32) = (400, 330);

/// Just after worker `name` said it is ready: the model worker (not a map or fit worker)
/// rehearses the page's start ([`rehearse_start`]). It starts with the page, which is
/// then still building its elements, so the page's own start finds that code compiled;
/// the page's first request comes after it.
pub fn after_ready(name: &str) {
    let fit = name == crate::core::fit::FIT_WORKER_NAME;
    if !name.starts_with(crate::shell::map::pool::MEMBER_NAME_PREFIX) && !fit {
        rehearse_start();
    }
}

/// The pure part of the page's start, on a default page: its link's state read and
/// written, its model, its update of `Msg::Start` and of the worker's `Ready` (which
/// asks for the first curves), the request encoded and the `Ready` decoded as the page
/// does. Returns whether the update asked for the first curves.
pub fn rehearse_start() -> bool {
    let restored = PageState::from_query(crate::core::lessons::free_query(REHEARSAL_QUERY));
    let mut m = Model::new(restored.state, false, Watchdog::default());
    let _ = m.state.to_query();
    update(&mut m, Msg::Start);
    let ready = FromWorker::Ready {
        protocol: PROTOCOL_VERSION,
    };
    let decoded = to_bytes(&ready).and_then(|bytes| from_bytes::<FromWorker>(&bytes));
    let Ok(ready) = decoded else { return false };
    let fx = from_worker(&mut m, ready);
    let encoded = fx.post.iter().map(to_bytes).all(|b| b.is_ok());
    encoded && fx.solves().next().is_some()
}

/// A link's query for [`rehearse_start`]: a number, an exponent and a preset read.
const REHEARSAL_QUERY: &str = "?km=1.5e5&xn=-20&preset=fig7";

/// The encoded first answer `answer` of the model worker, decoded as the page decodes it
/// and [`rehearse`]d (called by `aeropad_worker::serve::run` before it posts it).
#[cfg(target_arch = "wasm32")]
pub fn before_first_done(answer: &wasm_bindgen::JsValue) {
    use aeropad_worker::js::from_js;
    if let Ok(FromWorker::Done { curves, .. }) = from_js::<FromWorker>(answer.clone()) {
        rehearse(curves);
    }
}

/// Run the page's handling of its first answer `curves` on a default page: its update,
/// and the drawing of its four steady charts and its lab's charts. Returns how many
/// charts were drawn.
pub fn rehearse(curves: Curves) -> usize {
    let mut m = Model::new(PageState::default(), false, Watchdog::default());
    if !accept_first(&mut m, curves) {
        return 0;
    }
    dress_scene(&mut m, 1.0);
    steady_charts(&m) + lab_charts(&m)
}

/// Start the page's update, let its worker say Ready and answer its first request with
/// `curves`; whether the update took them.
fn accept_first(m: &mut Model, curves: Curves) -> bool {
    update(m, Msg::Start);
    let ready = FromWorker::Ready {
        protocol: PROTOCOL_VERSION,
    };
    let Some(id) = from_worker(m, ready).solves().map(|r| r.id).next() else {
        return false;
    };
    from_worker(m, FromWorker::Done { id, curves });
    m.scene.is_some()
}

/// `msg` from the page's current worker, through the page's update.
fn from_worker(m: &mut Model, msg: FromWorker) -> Effects {
    let gen = m.worker_gen;
    let msg = Box::new(msg);
    update(m, Msg::Worker(WorkerMsg::Message { gen, msg }))
}

/// The four steady charts, as the page draws them.
fn steady_charts(m: &Model) -> usize {
    let Some(scene) = m.scene.as_ref() else {
        return 0;
    };
    let (w, h) = SIZE;
    let drawn = CHARTS
        .iter()
        .filter(|(kind, _, _)| render_svg_beside::<CanvasSide, _>(*kind, scene, w, h).is_ok());
    drawn.count()
}

/// The lab's charts of the first answer: the four step charts, the schematic and the
/// dynamic stiffness.
fn lab_charts(m: &Model) -> usize {
    let Some(l) = &m.lab else { return 0 };
    let (w, h) = SIZE;
    let mut drawn = 0;
    if let Ok(run) = &l.transient {
        let scene = lab::step_scene(m, l, run, 1.0);
        drawn += StepKind::ALL
            .into_iter()
            .filter(|kind| render_svg_beside::<CanvasSide, _>(*kind, &scene, w, h).is_ok())
            .count();
    }
    if let Ok(schematic) = lab::schematic_scene_now(m, l) {
        drawn += usize::from(render_chart_svg_beside::<CanvasSide, _>(&schematic, w, h).is_ok());
    }
    if let Some(Ok(sweep)) = &l.dynamic_stiffness {
        let scene = lab::dynstiff_scene(m, sweep, 1.0);
        drawn += usize::from(render_chart_svg_beside::<CanvasSide, _>(&scene, w, h).is_ok());
    }
    drawn
}

#[cfg(test)]
mod tests {
    use super::*;
    use aeropad_worker::protocol::{LabRequest, SolveRequest, ToWorker};
    use aeropad_worker::{handle, Config};

    /// The worker's answer to a first request for `req` with its lab.
    fn first_answer(mut req: SolveRequest) -> Curves {
        req.lab = Some(LabRequest {
            load_n: Some(120.0),
            ..LabRequest::default()
        });
        match handle(&ToWorker::Solve(req), Config::default(), &|| 0.0) {
            Some(FromWorker::Done { curves, .. }) => curves,
            other => panic!("expected Done, got {other:?}"),
        }
    }

    #[test]
    fn the_start_rehearsal_reaches_the_first_request() {
        assert!(rehearse_start());
    }

    #[test]
    fn the_rehearsal_draws_every_chart_of_the_first_answer() {
        // Four steady charts, four step charts, the schematic, the dynamic stiffness.
        let default = SolveRequest::new(1, aeropad_model::params::Params::default());
        assert_eq!(rehearse(first_answer(default)), 10);
    }

    #[test]
    fn the_rehearsal_takes_any_first_answer_the_default_page_would_not_ask_for() {
        // A link's first answer: a preset's family, or an unstable operating point
        // with marks at the charts' edges; the rehearsal's page is the default one.
        let fig7 = aeropad_model::presets::preset("fig7").expect("fig7");
        let mut family = SolveRequest::new(1, fig7.params);
        family.family = fig7.family.into_iter().map(Into::into).collect();
        assert_eq!(rehearse(first_answer(family)), 10);
        let fig11 = aeropad_model::presets::preset("fig11").expect("fig11");
        let unstable = SolveRequest::new(1, fig11.params);
        assert!(rehearse(first_answer(unstable)) >= 4);
    }
}
