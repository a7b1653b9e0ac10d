//! What a drag's moves leave for its pause (the address bar's tests are in
//! `tests.rs`, the lab's and the field's too).

use crate::core::effects::{Effects, Render};
use crate::core::model::Model;
use crate::core::msg::{Msg, ParamMsg, WorkerMsg};
use crate::core::update::tests::{answer, key_index, only_solve, started};
use crate::core::update::update;
use crate::core::worker::schedule::SETTLE_MS;

fn describes(fx: &Effects) -> bool {
    fx.render.contains(&Render::Descriptions)
}

#[test]
fn the_chart_descriptions_wait_for_a_drag_to_pause() {
    let (mut m, first) = started();
    // The page's first curves come with their lab.
    let fx = answer(&mut m, &first);
    assert!(describes(&fx), "the complete first answer is described");
    let km = key_index("km");
    let mut last = m.now_ms + 5000.0;
    for i in 0..5 {
        // A move every 16 ms; its curves come back 6 ms later.
        last += 16.0;
        m.now_ms = last;
        let value = 1.2e5 + 1.0e4 * f64::from(i);
        let req = only_solve(&update(
            &mut m,
            Msg::Param(ParamMsg::Range { key: km, value }),
        ));
        m.now_ms += 6.0;
        let fx = answer(&mut m, &req);
        assert!(fx.draw.steady, "each move's curves are drawn");
        assert!(!describes(&fx), "a move's curves are not described");
    }
    // A pause timer that fires while the drag goes on describes nothing.
    m.now_ms = last + 0.5 * SETTLE_MS;
    assert!(
        !describes(&update(&mut m, Msg::Worker(WorkerMsg::Settled))),
        "not paused yet"
    );
    // The pause: the drawn curves are described, then their complete answer.
    m.now_ms = last + SETTLE_MS;
    let fx = update(&mut m, Msg::Worker(WorkerMsg::Settled));
    assert!(
        describes(&fx),
        "the drag's last curves are described at the pause"
    );
    let fx = answer(&mut m, &only_solve(&fx));
    assert!(describes(&fx), "and their complete answer");
    // Nothing new to describe: a second pause timer writes nothing.
    m.now_ms += SETTLE_MS;
    assert!(!describes(&update(&mut m, Msg::Worker(WorkerMsg::Settled))));
}

#[test]
fn a_slider_move_shows_only_its_own_control() {
    let (mut m, first) = started();
    answer(&mut m, &first);
    let km = key_index("km");
    let slide = |m: &mut Model, value| update(m, Msg::Param(ParamMsg::Range { key: km, value }));
    let all = |fx: &Effects| {
        fx.render
            .iter()
            .any(|r| matches!(r, Render::Controls { .. }))
    };
    let fx = slide(&mut m, 1.4e5);
    assert!(
        fx.render.contains(&Render::ControlValue(km)),
        "{:?}",
        fx.render
    );
    assert!(!all(&fx), "not the other 23 controls");
    // A move that leaves a preset (its buttons and text change) shows them all.
    update(&mut m, Msg::Param(ParamMsg::Preset("fig10")));
    let fx = slide(&mut m, 1.1e5);
    assert_eq!(m.state.preset, None, "the preset is left");
    assert!(all(&fx), "{:?}", fx.render);
}
